<!-- Seeing a run: render_node (one env drawn to ns/image, an MJPG video, PNGs and RViz markers:
     finger segments coloured by I(f), link origins by the policy that owns their joint) and RViz
     (config/view.rviz: the robot from robot_description and the sim's TF of env tf_env = 0, the
     object, the markers and the image).
     roslaunch humanoid_skills view.launch                                   (starts pipeline.launch too)
     roslaunch humanoid_skills view.launch pipeline:=false                   (a pipeline already running in ns)
     roslaunch humanoid_skills view.launch pipeline:=false rviz:=false video:=output/env0.avi png_every:=100
                                                                            (render only: video and PNGs, headless)
     A bag: run replay.launch with it (TF comes from the sim only, so from a bag RViz shows the
     markers and image, not the robot model). -->
<launch>
  <arg name="ns" default="sim"/>
  <arg name="pipeline" default="true" doc="true: start pipeline.launch here; false: view what runs in ns"/>
  <arg name="rviz" default="true" doc="false: no RViz window (render_node still publishes and writes)"/>
  <arg name="manager" default="" doc="pipeline:=true: its nodelet manager (empty: processes)"/>
  <arg name="num_envs" default="8"/>
  <arg name="max_steps" default="0"/>
  <arg name="env" default="0" doc="the env drawn"/>
  <arg name="robot" default="full72"/>
  <arg name="object" default="cube"/>
  <arg name="video" default="" doc="AVI file to write (empty: none)"/>
  <arg name="frame_every" default="5" doc="a video frame every N states (5 at dt 5 ms: 40 fps of sim time)"/>
  <arg name="publish_every" default="5" doc="an image on ns/image every N states"/>
  <arg name="fps" default="40" doc="video frame rate (40 with frame_every 5 at dt 5 ms: real time)"/>
  <arg name="png_every" default="0" doc="a PNG every N states (0: none)"/>
  <arg name="png_dir" default="output/frames"/>
  <arg name="markers_every" default="$(arg publish_every)" doc="RViz markers (ns/markers) every N states (0: none)"/>
  <arg name="frame_id" default="world" doc="frame of the markers (the sim's world_frame)"/>
  <arg name="best_png" default="" doc="keep the frame of the env's highest best_score in this PNG (empty: off)"/>
  <arg name="best_score" default="finger_object_proximity" doc="a score name of feature_description, or success"/>
  <arg name="scenario_file" default="" doc="optional: its `render` section overrides these params"/>
  <include if="$(arg pipeline)" file="$(find humanoid_skills)/launch/pipeline.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="num_envs" value="$(arg num_envs)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="object" value="$(arg object)"/>
    <arg name="max_steps" value="$(arg max_steps)"/>
  </include>
  <group ns="$(arg ns)">
    <node clear_params="true" pkg="humanoid_skills" type="render_node" name="render_node" output="screen">
      <param name="env" value="$(arg env)"/>
      <param name="object_urdf" value="urdf/objects/$(arg object).urdf"/>
      <param name="video" value="$(arg video)"/>
      <param name="frame_every" value="$(arg frame_every)"/>
      <param name="publish_every" value="$(arg publish_every)"/>
      <param name="fps" value="$(arg fps)"/>
      <param name="png_every" value="$(arg png_every)"/>
      <param name="png_dir" value="$(arg png_dir)"/>
      <param name="markers_every" value="$(arg markers_every)"/>
      <param name="frame_id" value="$(arg frame_id)"/>
      <param name="best_png" value="$(arg best_png)"/>
      <param name="best_score" value="$(arg best_score)"/>
      <param name="scenario_file" value="$(arg scenario_file)"/>
    </node>
    <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find humanoid_skills)/config/view.rviz"/>
  </group>
</launch>
