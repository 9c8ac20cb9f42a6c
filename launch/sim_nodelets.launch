<!-- The same sim as a nodelet in a manager (zero-copy to other nodelets in that manager). -->
<launch>
  <arg name="ns" default="sim"/>
  <arg name="config" default="$(find humanoid_skills)/config/sim.yaml"/>
  <arg name="mode" default="lockstep"/>
  <arg name="num_envs" default="8"/>
  <arg name="num_threads" default="2"/>
  <arg name="robot" default="full72"/>
  <arg name="object" default="cube"/>
  <arg name="manager" default="humanoid_manager"/>
  <arg name="start_manager" default="true"/>
  <group ns="$(arg ns)">
    <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen" required="true"/>
    <node pkg="nodelet" type="nodelet" name="sim_node" args="load humanoid_skills/SimNodelet $(arg manager)" output="screen">
      <rosparam command="load" file="$(arg config)"/>
      <param name="mode" value="$(arg mode)"/>
      <param name="num_envs" value="$(arg num_envs)"/>
      <param name="num_threads" value="$(arg num_threads)"/>
      <param name="robot/urdf" value="urdf/humanoid_$(arg robot).urdf"/>
      <param name="object/urdf" value="urdf/objects/$(arg object).urdf"/>
    </node>
  </group>
</launch>
