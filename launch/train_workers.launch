<!-- The sim workers of a run over several objects (train.launch objects:=): one
     launch/train_worker.launch per object, namespace sim_OBJECT, sim seed seed + 100 k for the k-th;
     includes itself for the rest of the list. -->
<launch>
  <arg name="objects" doc="comma-separated objects of config/objects.yaml, no spaces, each once"/>
  <arg name="index" default="0" doc="k of the list's first object in the whole list"/>
  <arg name="scenario_file"/>
  <arg name="seed" default="1"/>
  <arg name="output" default="log"/>
  <arg name="nodelets" default="false"/>
  <arg name="pose_in_composer" default="false"/>
  <arg name="head" value="$(eval objects.split(',')[0])"/>
  <arg name="rest" value="$(eval ','.join(objects.split(',')[1:]))"/>
  <include file="$(find humanoid_skills)/launch/train_worker.launch">
    <arg name="ns" value="sim_$(arg head)"/>
    <arg name="object" value="$(arg head)"/>
    <arg name="scenario_file" value="$(arg scenario_file)"/>
    <arg name="seed" value="$(eval int(seed) + 100 * int(index))"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="pose_in_composer" value="$(arg pose_in_composer)"/>
  </include>
  <include if="$(eval rest != '')" file="$(find humanoid_skills)/launch/train_workers.launch">
    <arg name="objects" value="$(arg rest)"/>
    <arg name="index" value="$(eval int(index) + 1)"/>
    <arg name="scenario_file" value="$(arg scenario_file)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="pose_in_composer" value="$(arg pose_in_composer)"/>
  </include>
</launch>
