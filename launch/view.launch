<!-- RViz view of a composed run: the robot (robot_description + the sim's TF of env tf_env = 0),
     the object (object_description), render_node's markers (finger segments coloured by I(f),
     link origins coloured by the policy that owns their joint, owner legend) and its image with
     the score bars (config/view.rviz).
     roslaunch humanoid_skills view.launch                      (starts compose.launch too)
     roslaunch humanoid_skills view.launch pipeline:=false      (a pipeline already running in ns)
     roslaunch humanoid_skills view.launch rviz:=false          (markers and image only, headless)
     A bag: run replay.launch with it, then view.launch pipeline:=false (TF comes from the sim
     only, so from a bag RViz shows the markers and image, not the robot model). -->
<launch>
  <arg name="ns" default="sim"/>
  <arg name="pipeline" default="true" doc="true: start compose.launch here; false: view what runs in ns"/>
  <arg name="rviz" default="true" doc="false: no RViz window (markers and image are still published)"/>
  <arg name="num_envs" default="8"/>
  <arg name="robot" default="full72"/>
  <arg name="object" default="cube"/>
  <arg name="max_steps" default="0"/>
  <arg name="publish_every" default="5" doc="image and markers every N states"/>
  <include if="$(arg pipeline)" file="$(find humanoid_skills)/launch/compose.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="num_envs" value="$(arg num_envs)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="object" value="$(arg object)"/>
    <arg name="max_steps" value="$(arg max_steps)"/>
  </include>
  <!-- env 0: the env the sim publishes as TF (sim.yaml tf_env) -->
  <include file="$(find humanoid_skills)/launch/render.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="env" value="0"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="object" value="$(arg object)"/>
    <arg name="publish_every" value="$(arg publish_every)"/>
  </include>
  <node if="$(arg rviz)" ns="$(arg ns)" pkg="rviz" type="rviz" name="rviz" args="-d $(find humanoid_skills)/config/view.rviz"/>
</launch>
