<!-- sim_node (and, with features:=true, feature_node): N humanoid envs in ODE. sim_node publishes
     state, state_joints, sim_description (latched), TF and joint_states of env tf_env, and
     robot_description; takes command; serves reset_envs. feature_node subscribes state and
     publishes features and the latched feature_description.
     manager:=NAME runs them as nodelets in that manager (started here unless start_manager:=false);
     empty: separate processes.
     roslaunch humanoid_skills sim.launch mode:=free_run num_envs:=4
     roslaunch humanoid_skills sim.launch features:=true manager:=humanoid_manager -->
<launch>
  <arg name="ns" default="sim" doc="namespace of this sim worker (topics: ns/state, ns/command, ...)"/>
  <arg name="manager" default="" doc="a nodelet manager to load into (empty: separate processes)"/>
  <arg name="start_manager" default="true" doc="with manager: start it here"/>
  <arg name="manager_threads" default="4" doc="worker threads of a manager started here"/>
  <arg name="config" default="$(find humanoid_skills)/config/sim.yaml" doc="sim parameter file"/>
  <arg name="mode" default="lockstep" doc="lockstep | free_run"/>
  <arg name="num_envs" default="8"/>
  <arg name="num_threads" default="2" doc="threads of the sim's env pool"/>
  <arg name="seed" default="1"/>
  <arg name="robot" default="full72" doc="full72 | passive32 | nofingers32"/>
  <arg name="object" default="cube" doc="cube sphere cuboid cylinder tetrahedron octahedron icosahedron torus cube_small"/>
  <arg name="real_time_factor" default="1.0" doc="free_run only; 0 = as fast as possible"/>
  <arg name="max_steps" default="0" doc="stop after this many steps; 0 = never"/>
  <arg name="summary_csv" default="" doc="write progress rows here"/>
  <arg name="scenario_file" default="" doc="a file whose sim / features sections are written over these params"/>
  <arg name="output" default="screen"/>
  <arg name="sim" default="true" doc="false: no sim_node (feature_node alone, e.g. on a bag's states)"/>
  <arg name="features" default="false" doc="true: feature_node too"/>
  <arg name="feature_config" default="$(find humanoid_skills)/config/features.yaml"/>
  <arg name="representation" default="chwsc" doc="chwsc | unconvoluted | none"/>
  <arg name="degree" default="6"/>
  <arg name="alpha" default="20.0"/>
  <arg name="reward_graph" default="config/reward/grasp.yaml"/>
  <arg name="feature_threads" default="2" doc="threads of the feature batch (same result for any count)"/>
  <arg name="load" value="$(eval 'load humanoid_skills/' if manager else '')"/>
  <group ns="$(arg ns)">
    <node clear_params="true" if="$(eval manager != '' and start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="$(arg output)" required="true">
      <param name="num_worker_threads" value="$(arg manager_threads)"/>
    </node>
    <node clear_params="true" if="$(arg sim)" pkg="$(eval 'nodelet' if manager else 'humanoid_skills')" type="$(eval 'nodelet' if manager else 'sim_node')"
          args="$(eval (load + 'SimNodelet ' + manager) if manager else '')" name="sim_node" output="$(arg output)" required="true">
      <rosparam command="load" file="$(arg config)"/>
      <param name="mode" value="$(arg mode)"/>
      <param name="num_envs" value="$(arg num_envs)"/>
      <param name="num_threads" value="$(arg num_threads)"/>
      <param name="scenario_file" value="$(arg scenario_file)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="robot/urdf" value="urdf/humanoid_$(arg robot).urdf"/>
      <param name="object/urdf" value="urdf/objects/$(arg object).urdf"/>
      <param name="real_time_factor" value="$(arg real_time_factor)"/>
      <param name="max_steps" value="$(arg max_steps)"/>
      <param name="summary_csv" value="$(arg summary_csv)"/>
    </node>
    <node clear_params="true" if="$(arg features)" pkg="$(eval 'nodelet' if manager else 'humanoid_skills')" type="$(eval 'nodelet' if manager else 'feature_node')"
          args="$(eval (load + 'FeatureNodelet ' + manager) if manager else '')" name="feature_node" output="$(arg output)" required="true">
      <rosparam command="load" file="$(arg feature_config)"/>
      <param name="representation" value="$(arg representation)"/>
      <param name="degree" value="$(arg degree)"/>
      <param name="alpha" value="$(arg alpha)"/>
      <param name="reward_graph" value="$(arg reward_graph)"/>
      <param name="num_threads" value="$(arg feature_threads)"/>
      <param name="scenario_file" value="$(arg scenario_file)"/>
    </node>
  </group>
</launch>
