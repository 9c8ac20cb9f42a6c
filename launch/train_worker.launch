<!-- Sim workers of a training run. One worker: sim_node + feature_node + composer_node + the pose
     policy of the joints the trained policy does not own, all configured by one scenario file. Start
     more (other namespaces, other machines with machine:=NAME) and list them in the trainer's
     `workers` param to merge their rollouts. objects:=a,b,c starts one worker per object instead
     (namespaces sim_a, sim_b, ...; sim seeds seed, seed + 100, ...), which train.launch uses. -->
<launch>
  <arg name="ns" default="sim" doc="worker namespace (one worker)"/>
  <arg name="scenario_file" doc="config/scenarios/NAME.yaml (absolute or relative to the package)"/>
  <arg name="seed" default="1" doc="sim seed; give each worker its own"/>
  <arg name="machine" default="" doc="a roslaunch machine name to run this worker on (empty: this one)"/>
  <arg name="output" default="log"/>
  <arg name="object" default="" doc="simulate this object of config/objects.yaml instead of the scenario's (sim and features both); empty: the scenario's"/>
  <arg name="objects" default="" doc="comma-separated objects, no spaces, each once: one worker per object (ns and object are then ignored)"/>
  <arg name="index" default="0" doc="objects: k of the list's first object in the whole list (seed + 100 k)"/>
  <arg name="pose_in_composer" default="false" doc="true: the pose policy of the other joints (policy 'rest' of the training compositions) runs inside composer_node, not as its own node"/>
  <arg name="evaluation" default="false" doc="true: the sim's training aids off (no start-state mix, no assist force), whatever the scenario says"/>
  <arg name="manager" default="" doc="a nodelet manager (started in the worker's namespace) for the worker's nodes; zero-copy among them, the trainer still reads over TCP; empty: processes"/>
  <arg name="manager_threads" default="4"/>
  <arg name="one" value="$(eval objects == '')"/>
  <arg name="head" value="$(eval objects.split(',')[0])"/>
  <arg name="rest" value="$(eval ','.join(objects.split(',')[1:]))"/>
  <arg name="pkg" value="$(eval 'nodelet' if manager else 'humanoid_skills')"/>
  <arg name="load" value="$(eval ('load humanoid_skills/') if manager else '')"/>
  <!-- objects:=a,b,c: this file for a alone, then for b,c -->
  <include unless="$(arg one)" file="$(find humanoid_skills)/launch/train_worker.launch">
    <arg name="ns" value="sim_$(arg head)"/>
    <arg name="object" value="$(arg head)"/>
    <arg name="scenario_file" value="$(arg scenario_file)"/>
    <arg name="seed" value="$(eval int(seed) + 100 * int(index))"/>
    <arg name="machine" value="$(arg machine)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="pose_in_composer" value="$(arg pose_in_composer)"/>
    <arg name="evaluation" value="$(arg evaluation)"/>
  </include>
  <include if="$(eval rest != '')" file="$(find humanoid_skills)/launch/train_worker.launch">
    <arg name="objects" value="$(arg rest)"/>
    <arg name="index" value="$(eval int(index) + 1)"/>
    <arg name="scenario_file" value="$(arg scenario_file)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="machine" value="$(arg machine)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="pose_in_composer" value="$(arg pose_in_composer)"/>
    <arg name="evaluation" value="$(arg evaluation)"/>
  </include>
  <group if="$(eval one and object != '')">
    <rosparam ns="$(arg ns)/scenario_overrides" subst_value="true">
      sim: {object: {urdf: urdf/objects/$(arg object).urdf}}
    </rosparam>
  </group>
  <group if="$(eval one and evaluation)">
    <rosparam ns="$(arg ns)/scenario_overrides">sim: {training_aids: false}</rosparam>
  </group>
  <group if="$(eval one and pose_in_composer)">
    <rosparam ns="$(arg ns)/scenario_overrides">sim: {min_state_subscribers: 3}</rosparam>
  </group>
  <group ns="$(arg ns)" if="$(arg one)">
    <node clear_params="true" if="$(eval manager != '')" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="$(arg output)" required="true" machine="$(arg machine)">
      <param name="num_worker_threads" value="$(arg manager_threads)"/>
    </node>
    <node clear_params="true" pkg="$(arg pkg)" type="$(eval 'nodelet' if manager else 'sim_node')" args="$(eval (load + 'SimNodelet ' + manager) if manager else '')" name="sim_node" output="$(arg output)" required="true" machine="$(arg machine)">
      <rosparam command="load" file="$(find humanoid_skills)/config/sim.yaml"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="tf_rate" value="0.0"/>
      <param name="scenario_file" value="$(arg scenario_file)"/>
    </node>
    <node clear_params="true" pkg="$(arg pkg)" type="$(eval 'nodelet' if manager else 'feature_node')" args="$(eval (load + 'FeatureNodelet ' + manager) if manager else '')" name="feature_node" output="$(arg output)" required="true" machine="$(arg machine)">
      <rosparam command="load" file="$(find humanoid_skills)/config/features.yaml"/>
      <param name="scenario_file" value="$(arg scenario_file)"/>
    </node>
    <node clear_params="true" pkg="$(arg pkg)" type="$(eval 'nodelet' if manager else 'composer_node')" args="$(eval (load + 'ComposerNodelet ' + manager) if manager else '')" name="composer_node" output="$(arg output)" required="true" machine="$(arg machine)">
      <param name="scenario_file" value="$(arg scenario_file)"/>
      <param name="hosted_policies" value="$(eval 'rest' if pose_in_composer else '')"/>
    </node>
    <node clear_params="true" unless="$(arg pose_in_composer)" pkg="$(arg pkg)" type="$(eval 'nodelet' if manager else 'policy_node')" args="$(eval (load + 'PolicyNodelet ' + manager) if manager else '')" name="pose_policy" output="$(arg output)" required="true" machine="$(arg machine)">
      <param name="mode" value="pose"/>
      <param name="scenario_section" value="pose_policy"/>
      <param name="scenario_file" value="$(arg scenario_file)"/>
    </node>
  </group>
</launch>
