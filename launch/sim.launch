<!-- sim_node alone: N humanoid envs in ODE. Publishes state, sim_description (latched), TF and
     joint_states of env tf_env, and robot_description; takes command; serves reset_envs.
     Example: roslaunch humanoid_skills sim.launch mode:=free_run num_envs:=4 -->
<launch>
  <arg name="ns" default="sim" doc="namespace of this sim worker (topics: ns/state, ns/command, ...)"/>
  <arg name="config" default="$(find humanoid_skills)/config/sim.yaml" doc="sim parameter file"/>
  <arg name="mode" default="lockstep" doc="lockstep | free_run"/>
  <arg name="num_envs" default="8"/>
  <arg name="num_threads" default="2"/>
  <arg name="seed" default="1"/>
  <arg name="robot" default="full72" doc="full72 | passive32 | nofingers32"/>
  <arg name="object" default="cube" doc="cube sphere cuboid cylinder tetrahedron octahedron icosahedron torus"/>
  <arg name="real_time_factor" default="1.0" doc="free_run only; 0 = as fast as possible"/>
  <arg name="max_steps" default="0" doc="stop after this many steps; 0 = never"/>
  <arg name="summary_csv" default="" doc="write progress rows here"/>
  <arg name="scenario_file" default="" doc="a file whose section of this node is written over these params (config/composed_trained.yaml)"/>
  <arg name="output" default="screen"/>
  <group ns="$(arg ns)">
    <node pkg="humanoid_skills" type="sim_node" name="sim_node" output="$(arg output)" required="true">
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
  </group>
</launch>
