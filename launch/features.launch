<!-- feature_node: subscribes ns/state, publishes ns/features (BatchFeatures, same step id) and the
     latched ns/feature_description. Use the same robot and object as the sim. -->
<launch>
  <arg name="ns" default="sim"/>
  <arg name="config" default="$(find humanoid_skills)/config/features.yaml"/>
  <arg name="robot" default="full72" doc="full72 | passive32 | nofingers32"/>
  <arg name="object" default="cube"/>
  <arg name="representation" default="chwsc" doc="chwsc | unconvoluted | none"/>
  <arg name="degree" default="6"/>
  <arg name="alpha" default="20.0"/>
  <arg name="reward_graph" default="config/reward/grasp.yaml"/>
  <arg name="scenario_file" default="" doc="a file whose section of this node is written over these params (config/composed_trained.yaml)"/>
  <arg name="num_threads" default="2" doc="threads of the feature batch (same result for any count)"/>
  <group ns="$(arg ns)">
    <node pkg="humanoid_skills" type="feature_node" name="feature_node" output="screen" required="true">
      <rosparam command="load" file="$(arg config)"/>
      <param name="robot_urdf" value="urdf/humanoid_$(arg robot).urdf"/>
      <param name="object" value="$(arg object)"/>
      <param name="representation" value="$(arg representation)"/>
      <param name="degree" value="$(arg degree)"/>
      <param name="alpha" value="$(arg alpha)"/>
      <param name="reward_graph" value="$(arg reward_graph)"/>
      <param name="num_threads" value="$(arg num_threads)"/>
      <param name="scenario_file" value="$(arg scenario_file)"/>
    </node>
  </group>
</launch>
