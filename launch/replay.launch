<!-- Re-scores and re-renders a recorded experiment without the simulator: the bag's states, joint
     states, policy actions and descriptions are played into feature_node (features recomputed),
     composer_node in dry-run mode (switch decisions recomputed, its command on dry_run/command) and
     render_node (image, optional video). The bag's own features and command are not played; the
     robot, the object and the env count are the recorded sim's (its sim_description in the bag).
     roslaunch humanoid_skills replay.launch bag:=output/run.bag video:=output/replay.avi -->
<launch>
  <arg name="ns" default="sim"/>
  <arg name="bag"/>
  <arg name="representation" default="chwsc"/>
  <arg name="reward_graph" default="config/reward/grasp.yaml"/>
  <arg name="composition" default="config/composition.yaml"/>
  <arg name="video" default=""/>
  <arg name="rate" default="1.0" doc="rosbag play rate"/>
  <include file="$(find humanoid_skills)/launch/sim.launch">
    <arg name="sim" value="false"/>
    <arg name="features" value="true"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="representation" value="$(arg representation)"/>
    <arg name="reward_graph" value="$(arg reward_graph)"/>
  </include>
  <group ns="$(arg ns)">
    <node clear_params="true" pkg="humanoid_skills" type="composer_node" name="composer_node" output="screen">
      <param name="composition" value="$(arg composition)"/>
      <param name="dry_run" value="true"/>
    </node>
  </group>
  <include file="$(find humanoid_skills)/launch/view.launch">
    <arg name="pipeline" value="false"/>
    <arg name="rviz" value="false"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="video" value="$(arg video)"/>
    <arg name="publish_every" value="1"/>
  </include>
  <!-- scripts/play_bag: rosbag play after a check; a bag cut short is reindexed into a copy, an unreadable one fails -->
  <node pkg="humanoid_skills" type="play_bag" name="play" output="screen" required="true"
        args="--delay=3 --rate=$(arg rate) $(arg bag) --topics /$(arg ns)/state /$(arg ns)/state_joints /$(arg ns)/sim_description /$(arg ns)/policies/grasp_all/action /$(arg ns)/policies/grasp_fingers/action /$(arg ns)/policies/standup_body/action"/>
</launch>
