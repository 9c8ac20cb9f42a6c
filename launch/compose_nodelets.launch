<!-- The composed pipeline as nodelets in one manager (zero-copy between sim, features, policies
     and composer). Same parameters as compose.launch. -->
<launch>
  <arg name="ns" default="sim"/>
  <arg name="num_envs" default="8"/>
  <arg name="robot" default="full72"/>
  <arg name="object" default="cube"/>
  <arg name="max_steps" default="0"/>
  <arg name="summary_csv" default=""/>
  <arg name="composition" default="config/composition.yaml"/>
  <arg name="pose_in_composer" default="false" doc="true: the pose policies run inside composer_node (hosted_policies), not as policy nodes"/>
  <arg name="policy_timeout" default="0.2"/>
  <arg name="manager" default="humanoid_manager"/>
  <arg name="manager_threads" default="4" doc="worker threads of the nodelet manager (callbacks of the nodelets)"/>
  <arg name="seed" default="1" doc="sim seed"/>
  <arg name="sim_threads" default="2" doc="threads of the sim's env pool"/>
  <arg name="feature_threads" default="2" doc="threads of feature_node's batch"/>
  <group ns="$(arg ns)">
    <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen" required="true">
      <param name="num_worker_threads" value="$(arg manager_threads)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="sim_node" args="load humanoid_skills/SimNodelet $(arg manager)" output="screen">
      <rosparam command="load" file="$(find humanoid_skills)/config/sim.yaml"/>
      <param name="num_envs" value="$(arg num_envs)"/>
      <param name="robot/urdf" value="urdf/humanoid_$(arg robot).urdf"/>
      <param name="object/urdf" value="urdf/objects/$(arg object).urdf"/>
      <param name="max_steps" value="$(arg max_steps)"/>
      <param name="summary_csv" value="$(arg summary_csv)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="num_threads" value="$(arg sim_threads)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="feature_node" args="load humanoid_skills/FeatureNodelet $(arg manager)" output="screen">
      <rosparam command="load" file="$(find humanoid_skills)/config/features.yaml"/>
      <param name="robot_urdf" value="urdf/humanoid_$(arg robot).urdf"/>
      <param name="object" value="$(arg object)"/>
      <param name="num_threads" value="$(arg feature_threads)"/>
    </node>
    <node unless="$(arg pose_in_composer)" pkg="nodelet" type="nodelet" name="grasp_all_policy" args="load humanoid_skills/PolicyNodelet $(arg manager)">
      <param name="policy" value="grasp_all"/>
      <param name="composition" value="$(arg composition)"/>
      <param name="robot_urdf" value="urdf/humanoid_$(arg robot).urdf"/>
    </node>
    <node unless="$(arg pose_in_composer)" pkg="nodelet" type="nodelet" name="grasp_fingers_policy" args="load humanoid_skills/PolicyNodelet $(arg manager)">
      <param name="policy" value="grasp_fingers"/>
      <param name="composition" value="$(arg composition)"/>
      <param name="robot_urdf" value="urdf/humanoid_$(arg robot).urdf"/>
    </node>
    <node unless="$(arg pose_in_composer)" pkg="nodelet" type="nodelet" name="standup_body_policy" args="load humanoid_skills/PolicyNodelet $(arg manager)">
      <param name="policy" value="standup_body"/>
      <param name="composition" value="$(arg composition)"/>
      <param name="robot_urdf" value="urdf/humanoid_$(arg robot).urdf"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="composer_node" args="load humanoid_skills/ComposerNodelet $(arg manager)" output="screen">
      <param name="num_envs" value="$(arg num_envs)"/>
      <param name="composition" value="$(arg composition)"/>
      <param name="policy_timeout" value="$(arg policy_timeout)"/>
      <param name="hosted_policies" value="$(eval 'grasp_all grasp_fingers standup_body' if pose_in_composer else '')"/>
      <param name="robot_urdf" value="urdf/humanoid_$(arg robot).urdf"/>
    </node>
  </group>
</launch>
