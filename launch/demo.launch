<!-- The main job (for now): a bounded, headless lock-step run of the simulation driven by seeded
     random torques, with feature_node scoring every state; the first steps recorded to a bag and a
     progress summary to CSV.
     make demo runs it and prints env-steps/s and where the output went. -->
<launch>
  <arg name="output_dir" doc="directory for demo.bag and summary.csv"/>
  <arg name="num_envs" default="8"/>
  <arg name="max_steps" default="3000"/>
  <arg name="record_steps" default="200" doc="BatchState messages written to the bag"/>
  <include file="$(find humanoid_skills)/launch/sim.launch">
    <arg name="num_envs" value="$(arg num_envs)"/>
    <arg name="max_steps" value="$(arg max_steps)"/>
    <arg name="summary_csv" value="$(arg output_dir)/summary.csv"/>
  </include>
  <include file="$(find humanoid_skills)/launch/features.launch"/>
  <group ns="sim">
    <node pkg="humanoid_skills" type="random_command_node" name="random_command_node" output="screen">
      <param name="seed" value="1"/>
      <param name="fraction" value="0.3"/>
    </node>
  </group>
  <node pkg="rosbag" type="record" name="record" output="log"
        args="-O $(arg output_dir)/demo.bag --limit=$(arg record_steps) /sim/state /sim/sim_description /sim/command /sim/features /sim/feature_description"/>
</launch>
