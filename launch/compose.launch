<!-- The composed pipeline: sim + features + the grasp and stand-up policies + the composer, in
     lock-step. Policies: `pose` (scripted PD, config/policies/pose.yaml) or `checkpoint` (a trained
     policy; pass its file). The composer is the only writer of ns/command. -->
<launch>
  <arg name="ns" default="sim"/>
  <arg name="num_envs" default="8"/>
  <arg name="robot" default="full72"/>
  <arg name="object" default="cube"/>
  <arg name="grasp_policy" default="pose" doc="pose | checkpoint"/>
  <arg name="standup_policy" default="pose" doc="pose | checkpoint"/>
  <arg name="grasp_all_checkpoint" default="" doc="checkpoint of the grasp policy on all joints (mode checkpoint)"/>
  <arg name="grasp_fingers_checkpoint" default="" doc="checkpoint of the grasp policy on the fingers"/>
  <arg name="standup_checkpoint" default="" doc="checkpoint of the stand-up policy (body joints)"/>
  <arg name="max_steps" default="0"/>
  <arg name="summary_csv" default=""/>
  <arg name="composition" default="config/composition.yaml"/>
  <arg name="pose_in_composer" default="false" doc="true: the pose policies run inside composer_node (hosted_policies), not as policy nodes"/>
  <arg name="policy_timeout" default="0.2" doc="s the composer waits for a step's actions"/>
  <arg name="seed" default="1" doc="sim seed"/>
  <arg name="sim_threads" default="2" doc="threads of the sim's env pool"/>
  <arg name="feature_threads" default="2" doc="threads of feature_node's batch"/>
  <include file="$(find humanoid_skills)/launch/sim.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="num_envs" value="$(arg num_envs)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="object" value="$(arg object)"/>
    <arg name="max_steps" value="$(arg max_steps)"/>
    <arg name="summary_csv" value="$(arg summary_csv)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="num_threads" value="$(arg sim_threads)"/>
  </include>
  <include file="$(find humanoid_skills)/launch/features.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="object" value="$(arg object)"/>
    <arg name="num_threads" value="$(arg feature_threads)"/>
  </include>
  <group ns="$(arg ns)">
    <node if="$(eval not pose_in_composer or grasp_policy != 'pose')" pkg="humanoid_skills" type="policy_node" name="grasp_all_policy" output="screen">
      <param name="policy" value="grasp_all"/>
      <param name="mode" value="$(arg grasp_policy)"/>
      <param name="checkpoint" value="$(arg grasp_all_checkpoint)"/>
      <param name="composition" value="$(arg composition)"/>
      <param name="robot_urdf" value="urdf/humanoid_$(arg robot).urdf"/>
    </node>
    <node if="$(eval not pose_in_composer or grasp_policy != 'pose')" pkg="humanoid_skills" type="policy_node" name="grasp_fingers_policy" output="screen">
      <param name="policy" value="grasp_fingers"/>
      <param name="mode" value="$(arg grasp_policy)"/>
      <param name="checkpoint" value="$(arg grasp_fingers_checkpoint)"/>
      <param name="composition" value="$(arg composition)"/>
      <param name="robot_urdf" value="urdf/humanoid_$(arg robot).urdf"/>
    </node>
    <node if="$(eval not pose_in_composer or standup_policy != 'pose')" pkg="humanoid_skills" type="policy_node" name="standup_body_policy" output="screen">
      <param name="policy" value="standup_body"/>
      <param name="mode" value="$(arg standup_policy)"/>
      <param name="checkpoint" value="$(arg standup_checkpoint)"/>
      <param name="composition" value="$(arg composition)"/>
      <param name="robot_urdf" value="urdf/humanoid_$(arg robot).urdf"/>
    </node>
    <node pkg="humanoid_skills" type="composer_node" name="composer_node" output="screen" required="true">
      <param name="num_envs" value="$(arg num_envs)"/>
      <param name="composition" value="$(arg composition)"/>
      <param name="policy_timeout" value="$(arg policy_timeout)"/>
      <param name="hosted_policies" value="$(eval ' '.join((['grasp_all', 'grasp_fingers'] if grasp_policy == 'pose' else []) + (['standup_body'] if standup_policy == 'pose' else [])) if pose_in_composer else '')"/>
      <param name="robot_urdf" value="urdf/humanoid_$(arg robot).urdf"/>
    </node>
  </group>
</launch>
