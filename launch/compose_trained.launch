<!-- The composed pipeline with the trained policies of models/: sim + features + the one-hand grasp
     policy (models/grasp_hand_quick.pt) with a pose policy on the other joints, then, per env when
     its grasp meets the docs/method.md §4 criterion, the same grasp policy on the right fingers, the stand-up
     policy (models/standup_quick.pt) on the body and a pose policy on the left fingers
     (config/composed_trained.yaml, config/compositions/composed_trained.yaml).
     Usage: roslaunch humanoid_skills compose_trained.launch num_envs:=8 max_steps:=3000 -->
<launch>
  <arg name="ns" default="sim"/>
  <arg name="num_envs" default="8"/>
  <arg name="max_steps" default="0"/>
  <arg name="summary_csv" default=""/>
  <arg name="seed" default="1" doc="sim seed"/>
  <arg name="config" default="$(find humanoid_skills)/config/composed_trained.yaml" doc="the run's sections per node"/>
  <arg name="policy_timeout" default="0.2" doc="s the composer waits for a step's actions"/>
  <include file="$(find humanoid_skills)/launch/sim.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="num_envs" value="$(arg num_envs)"/>
    <arg name="object" value="cube_small"/>
    <arg name="max_steps" value="$(arg max_steps)"/>
    <arg name="summary_csv" value="$(arg summary_csv)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="scenario_file" value="$(arg config)"/>
  </include>
  <include file="$(find humanoid_skills)/launch/features.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="object" value="cube_small"/>
    <arg name="scenario_file" value="$(arg config)"/>
  </include>
  <group ns="$(arg ns)">
    <node pkg="humanoid_skills" type="policy_node" name="grasp_hand_policy" output="screen">
      <param name="scenario_file" value="$(arg config)"/>
      <param name="scenario_section" value="grasp_hand"/>
    </node>
    <node pkg="humanoid_skills" type="policy_node" name="grasp_rest_policy" output="screen">
      <param name="scenario_file" value="$(arg config)"/>
      <param name="scenario_section" value="grasp_rest"/>
    </node>
    <node pkg="humanoid_skills" type="policy_node" name="grasp_fingers_policy" output="screen">
      <param name="scenario_file" value="$(arg config)"/>
      <param name="scenario_section" value="grasp_fingers"/>
    </node>
    <node pkg="humanoid_skills" type="policy_node" name="standup_body_policy" output="screen">
      <param name="scenario_file" value="$(arg config)"/>
      <param name="scenario_section" value="standup_body"/>
    </node>
    <node pkg="humanoid_skills" type="policy_node" name="rest_fingers_policy" output="screen">
      <param name="scenario_file" value="$(arg config)"/>
      <param name="scenario_section" value="rest_fingers"/>
    </node>
    <node pkg="humanoid_skills" type="composer_node" name="composer_node" output="screen" required="true">
      <param name="num_envs" value="$(arg num_envs)"/>
      <param name="policy_timeout" value="$(arg policy_timeout)"/>
      <param name="scenario_file" value="$(arg config)"/>
    </node>
  </group>
</launch>
