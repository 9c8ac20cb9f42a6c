<!-- One sim worker of a training run: sim_node + feature_node + composer_node + the pose policy of
     the joints the trained policy does not own, all configured by one scenario file. Start more
     workers (other namespaces, other machines with machine:=NAME) and list them in the trainer's
     `workers` param to merge their rollouts. -->
<launch>
  <arg name="ns" default="sim" doc="worker namespace"/>
  <arg name="scenario_file" doc="config/scenarios/NAME.yaml (absolute or relative to the package)"/>
  <arg name="seed" default="1" doc="sim seed; give each worker its own"/>
  <arg name="machine" default="" doc="a roslaunch machine name to run this worker on (empty: this one)"/>
  <arg name="output" default="log"/>
  <arg name="object" default="" doc="simulate this object of config/objects.yaml instead of the scenario's (sim and features both); empty: the scenario's"/>
  <group if="$(eval object != '')">
    <rosparam ns="$(arg ns)/scenario_overrides" subst_value="true">
      sim: {object: {urdf: urdf/objects/$(arg object).urdf}}
      features: {object: $(arg object)}
    </rosparam>
  </group>
  <arg name="pose_in_composer" default="false" doc="true: the pose policy of the other joints (policy 'rest' of the training compositions) runs inside composer_node, not as its own node"/>
  <group if="$(arg pose_in_composer)">
    <rosparam ns="$(arg ns)/scenario_overrides">sim: {min_state_subscribers: 3}</rosparam>
  </group>
  <arg name="nodelets" default="false" doc="true: the four as nodelets in one manager (zero-copy among them; the trainer still reads over TCP)"/>
  <group ns="$(arg ns)" unless="$(arg nodelets)">
    <node pkg="humanoid_skills" type="sim_node" name="sim_node" output="$(arg output)" required="true" machine="$(arg machine)">
      <rosparam command="load" file="$(find humanoid_skills)/config/sim.yaml"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="tf_rate" value="0.0"/>
      <param name="scenario_file" value="$(arg scenario_file)"/>
    </node>
    <node pkg="humanoid_skills" type="feature_node" name="feature_node" output="$(arg output)" required="true" machine="$(arg machine)">
      <rosparam command="load" file="$(find humanoid_skills)/config/features.yaml"/>
      <param name="scenario_file" value="$(arg scenario_file)"/>
    </node>
    <node pkg="humanoid_skills" type="composer_node" name="composer_node" output="$(arg output)" required="true" machine="$(arg machine)">
      <param name="scenario_file" value="$(arg scenario_file)"/>
      <param name="hosted_policies" value="$(eval 'rest' if pose_in_composer else '')"/>
    </node>
    <node unless="$(arg pose_in_composer)" pkg="humanoid_skills" type="policy_node" name="pose_policy" output="$(arg output)" required="true" machine="$(arg machine)">
      <param name="mode" value="pose"/>
      <param name="scenario_section" value="pose_policy"/>
      <param name="scenario_file" value="$(arg scenario_file)"/>
    </node>
  </group>
  <group ns="$(arg ns)" if="$(arg nodelets)">
    <node pkg="nodelet" type="nodelet" name="worker_manager" args="manager" output="$(arg output)" required="true" machine="$(arg machine)">
      <param name="num_worker_threads" value="4"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="sim_node" args="load humanoid_skills/SimNodelet worker_manager" output="$(arg output)" required="true" machine="$(arg machine)">
      <rosparam command="load" file="$(find humanoid_skills)/config/sim.yaml"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="tf_rate" value="0.0"/>
      <param name="scenario_file" value="$(arg scenario_file)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="feature_node" args="load humanoid_skills/FeatureNodelet worker_manager" output="$(arg output)" required="true" machine="$(arg machine)">
      <rosparam command="load" file="$(find humanoid_skills)/config/features.yaml"/>
      <param name="scenario_file" value="$(arg scenario_file)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="composer_node" args="load humanoid_skills/ComposerNodelet worker_manager" output="$(arg output)" required="true" machine="$(arg machine)">
      <param name="scenario_file" value="$(arg scenario_file)"/>
      <param name="hosted_policies" value="$(eval 'rest' if pose_in_composer else '')"/>
    </node>
    <node unless="$(arg pose_in_composer)" pkg="nodelet" type="nodelet" name="pose_policy" args="load humanoid_skills/PolicyNodelet worker_manager" output="$(arg output)" required="true" machine="$(arg machine)">
      <param name="mode" value="pose"/>
      <param name="scenario_section" value="pose_policy"/>
      <param name="scenario_file" value="$(arg scenario_file)"/>
    </node>
  </group>
</launch>
