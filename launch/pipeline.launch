<!-- The composed pipeline in lock-step: sim + features + policies + the composer (the only writer
     of ns/command). One file for every form of it:
     - policies: with trained:=false, the grasp and stand-up policies of config/composition.yaml, each
       `pose` (scripted PD, config/policies/pose.yaml) or `checkpoint` (pass its file); with
       trained:=true, the trained composition `config` (default config/composed_trained.yaml: the
       one-hand grasp policy of models/ with a pose policy on the other joints, then per env on
       grasp success the same policy on the right fingers, the stand-up policy of models/ on the
       body and a pose policy on the left fingers), each node reading its section of that file;
     - manager:=NAME: every node a nodelet in that manager (zero-copy among them); empty: processes;
     - pose_in_composer:=true: the pose policies run inside composer_node (hosted_policies).
     roslaunch humanoid_skills pipeline.launch num_envs:=8 max_steps:=3000
     roslaunch humanoid_skills pipeline.launch trained:=true manager:=humanoid_manager -->
<launch>
  <arg name="ns" default="sim"/>
  <arg name="manager" default="" doc="a nodelet manager (started here) to run every node in; empty: separate processes"/>
  <arg name="manager_threads" default="4" doc="worker threads of the nodelet manager"/>
  <arg name="trained" default="false" doc="true: the trained composition of `config`"/>
  <arg name="config" default="$(find humanoid_skills)/config/composed_trained.yaml" doc="trained:=true: the run's sections per node"/>
  <arg name="num_envs" default="8"/>
  <arg name="robot" default="full72"/>
  <arg name="object" default="$(eval 'cube_small' if trained else 'cube')"/>
  <arg name="grasp_policy" default="pose" doc="trained:=false: pose | checkpoint"/>
  <arg name="standup_policy" default="pose" doc="trained:=false: pose | checkpoint"/>
  <arg name="grasp_all_checkpoint" default="" doc="checkpoint of the grasp policy on all joints (mode checkpoint)"/>
  <arg name="grasp_fingers_checkpoint" default="" doc="checkpoint of the grasp policy on the fingers"/>
  <arg name="standup_checkpoint" default="" doc="checkpoint of the stand-up policy (body joints)"/>
  <arg name="composition" default="config/composition.yaml" doc="trained:=false: the composition file"/>
  <arg name="pose_in_composer" default="false" doc="trained:=false: the pose policies inside composer_node, not as policy nodes"/>
  <arg name="policy_timeout" default="0.2" doc="s the composer waits for a step's actions"/>
  <arg name="max_steps" default="0"/>
  <arg name="summary_csv" default=""/>
  <arg name="seed" default="1" doc="sim seed"/>
  <arg name="sim_threads" default="2" doc="threads of the sim's env pool"/>
  <arg name="feature_threads" default="2" doc="threads of feature_node's batch"/>
  <arg name="output" default="screen"/>
  <arg name="evaluate_dir" default="" doc="a folder: composed_eval_node follows one episode per env and writes evaluation.yaml and episodes.csv there; the run then ends"/>
  <arg name="evaluate_steps" default="$(arg max_steps)" doc="steps composed_eval_node follows (0: until every env's first episode has ended)"/>
  <arg name="evaluate_ends_run" default="true" doc="false: the run goes on after composed_eval_node has written its files (a test that reads a bag of the run afterwards)"/>
  <arg name="pkg" value="$(eval 'nodelet' if manager else 'humanoid_skills')"/>
  <arg name="policy_type" value="$(eval 'nodelet' if manager else 'policy_node')"/>
  <arg name="policy_args" value="$(eval ('load humanoid_skills/PolicyNodelet ' + manager) if manager else '')"/>
  <include file="$(find humanoid_skills)/launch/sim.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="manager_threads" value="$(arg manager_threads)"/>
    <arg name="num_envs" value="$(arg num_envs)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="object" value="$(arg object)"/>
    <arg name="max_steps" value="$(arg max_steps)"/>
    <arg name="summary_csv" value="$(arg summary_csv)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="num_threads" value="$(arg sim_threads)"/>
    <arg name="features" value="true"/>
    <arg name="feature_threads" value="$(arg feature_threads)"/>
    <arg name="scenario_file" value="$(eval config if trained else '')"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <group ns="$(arg ns)" unless="$(arg trained)">
    <node clear_params="true" if="$(eval not pose_in_composer or grasp_policy != 'pose')" pkg="$(arg pkg)" type="$(arg policy_type)" args="$(arg policy_args)" name="grasp_all_policy" output="$(arg output)">
      <param name="policy" value="grasp_all"/>
      <param name="mode" value="$(arg grasp_policy)"/>
      <param name="checkpoint" value="$(arg grasp_all_checkpoint)"/>
      <param name="composition" value="$(arg composition)"/>
    </node>
    <node clear_params="true" if="$(eval not pose_in_composer or grasp_policy != 'pose')" pkg="$(arg pkg)" type="$(arg policy_type)" args="$(arg policy_args)" name="grasp_fingers_policy" output="$(arg output)">
      <param name="policy" value="grasp_fingers"/>
      <param name="mode" value="$(arg grasp_policy)"/>
      <param name="checkpoint" value="$(arg grasp_fingers_checkpoint)"/>
      <param name="composition" value="$(arg composition)"/>
    </node>
    <node clear_params="true" if="$(eval not pose_in_composer or standup_policy != 'pose')" pkg="$(arg pkg)" type="$(arg policy_type)" args="$(arg policy_args)" name="standup_body_policy" output="$(arg output)">
      <param name="policy" value="standup_body"/>
      <param name="mode" value="$(arg standup_policy)"/>
      <param name="checkpoint" value="$(arg standup_checkpoint)"/>
      <param name="composition" value="$(arg composition)"/>
    </node>
    <node clear_params="true" pkg="$(arg pkg)" type="$(eval 'nodelet' if manager else 'composer_node')" args="$(eval ('load humanoid_skills/ComposerNodelet ' + manager) if manager else '')" name="composer_node" output="$(arg output)" required="true">
      <param name="composition" value="$(arg composition)"/>
      <param name="policy_timeout" value="$(arg policy_timeout)"/>
      <param name="hosted_policies" value="$(eval ' '.join((['grasp_all', 'grasp_fingers'] if grasp_policy == 'pose' else []) + (['standup_body'] if standup_policy == 'pose' else [])) if pose_in_composer else '')"/>
    </node>
  </group>
  <group ns="$(arg ns)" if="$(eval trained and standup_checkpoint != '')">
    <rosparam ns="scenario_overrides" subst_value="true">standup_body: {checkpoint: $(arg standup_checkpoint)}</rosparam>
  </group>
  <group ns="$(arg ns)" if="$(eval evaluate_dir != '' and trained)">
    <!-- state 0 waits for the evaluator too (config/composed_trained.yaml waits for 7 subscribers) -->
    <rosparam ns="scenario_overrides">sim: {min_state_subscribers: 8}</rosparam>
  </group>
  <group ns="$(arg ns)" if="$(eval evaluate_dir != '')">
    <node clear_params="true" pkg="humanoid_skills" type="composed_eval_node" name="composed_eval" output="$(arg output)" required="$(arg evaluate_ends_run)">
      <param name="run_dir" value="$(arg evaluate_dir)"/>
      <param name="max_steps" value="$(arg evaluate_steps)"/>
      <param name="about" value="$(eval 'roslaunch humanoid_skills pipeline.launch trained:=true num_envs:=' + str(num_envs) + ' max_steps:=' + str(max_steps) + ' seed:=' + str(seed) + ' standup_checkpoint:=' + standup_checkpoint + ' evaluate_dir:=' + evaluate_dir)"/>
    </node>
  </group>
  <group ns="$(arg ns)" if="$(arg trained)">
    <node clear_params="true" pkg="$(arg pkg)" type="$(arg policy_type)" args="$(arg policy_args)" name="grasp_hand_policy" output="$(arg output)">
      <param name="scenario_file" value="$(arg config)"/>
      <param name="scenario_section" value="grasp_hand"/>
    </node>
    <node clear_params="true" pkg="$(arg pkg)" type="$(arg policy_type)" args="$(arg policy_args)" name="grasp_rest_policy" output="$(arg output)">
      <param name="scenario_file" value="$(arg config)"/>
      <param name="scenario_section" value="grasp_rest"/>
    </node>
    <node clear_params="true" pkg="$(arg pkg)" type="$(arg policy_type)" args="$(arg policy_args)" name="grasp_fingers_policy" output="$(arg output)">
      <param name="scenario_file" value="$(arg config)"/>
      <param name="scenario_section" value="grasp_fingers"/>
    </node>
    <node clear_params="true" pkg="$(arg pkg)" type="$(arg policy_type)" args="$(arg policy_args)" name="standup_body_policy" output="$(arg output)">
      <param name="scenario_file" value="$(arg config)"/>
      <param name="scenario_section" value="standup_body"/>
    </node>
    <node clear_params="true" pkg="$(arg pkg)" type="$(arg policy_type)" args="$(arg policy_args)" name="rest_fingers_policy" output="$(arg output)">
      <param name="scenario_file" value="$(arg config)"/>
      <param name="scenario_section" value="rest_fingers"/>
    </node>
    <node clear_params="true" pkg="$(arg pkg)" type="$(eval 'nodelet' if manager else 'composer_node')" args="$(eval ('load humanoid_skills/ComposerNodelet ' + manager) if manager else '')" name="composer_node" output="$(arg output)" required="true">
      <param name="policy_timeout" value="$(arg policy_timeout)"/>
      <param name="scenario_file" value="$(arg config)"/>
    </node>
  </group>
</launch>
