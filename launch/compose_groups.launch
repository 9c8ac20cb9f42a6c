<!-- The composed pipeline split into two env groups that step independently: two lock-step loops
     (namespaces $(arg ns)0 and $(arg ns)1, each sim + features + pose policies + composer, as
     processes or as nodelets in one manager per group). While one group's state goes through
     features, policies and composer, the other group's physics runs, so the cores do not wait on
     the serial chain of one loop (docs/benchmarks.md, bench/loop_throughput.sh).
     Usage: roslaunch humanoid_skills compose_groups.launch num_envs:=32 manager:=humanoid_manager max_steps:=2000 -->
<launch>
  <arg name="ns" default="group" doc="namespace prefix: the groups are NS0 and NS1"/>
  <arg name="num_envs" default="32" doc="envs per group"/>
  <arg name="manager" default="" doc="a name: each group's nodes as nodelets in a manager of that name in its namespace; empty: processes"/>
  <arg name="sim_threads" default="1" doc="threads of each group's env pool"/>
  <arg name="feature_threads" default="1" doc="threads of each group's feature batch (1: two groups already keep both cores busy; 2 made the nodelet groups 0.8x as fast, docs/benchmarks.md)"/>
  <arg name="pose_in_composer" default="false" doc="true: each group's pose policies run inside its composer_node"/>
  <arg name="robot" default="full72"/>
  <arg name="object" default="cube"/>
  <arg name="max_steps" default="0"/>
  <arg name="summary_prefix" default="" doc="NS0.csv and NS1.csv progress rows are written with this path prefix; empty: none"/>

  <include file="$(find humanoid_skills)/launch/pipeline.launch">
    <arg name="ns" value="$(arg ns)0"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="num_envs" value="$(arg num_envs)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="object" value="$(arg object)"/>
    <arg name="max_steps" value="$(arg max_steps)"/>
    <arg name="summary_csv" value="$(eval (summary_prefix + ns + '0.csv') if summary_prefix else '')"/>
    <arg name="seed" value="1"/>
    <arg name="sim_threads" value="$(arg sim_threads)"/>
    <arg name="feature_threads" value="$(arg feature_threads)"/>
    <arg name="pose_in_composer" value="$(arg pose_in_composer)"/>
  </include>
  <include file="$(find humanoid_skills)/launch/pipeline.launch">
    <arg name="ns" value="$(arg ns)1"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="num_envs" value="$(arg num_envs)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="object" value="$(arg object)"/>
    <arg name="max_steps" value="$(arg max_steps)"/>
    <arg name="summary_csv" value="$(eval (summary_prefix + ns + '1.csv') if summary_prefix else '')"/>
    <arg name="seed" value="2"/>
    <arg name="sim_threads" value="$(arg sim_threads)"/>
    <arg name="feature_threads" value="$(arg feature_threads)"/>
    <arg name="pose_in_composer" value="$(arg pose_in_composer)"/>
  </include>
</launch>
