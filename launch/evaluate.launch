<!-- Evaluate a checkpoint on its scenario: mean actions for eval_episodes episodes, then the
     paper's columns (finger-object proximity, object-finger proximity, encapsulation pass rates,
     success rate, total reward) on the console and in <run_dir>/evaluation.{md,yaml}.
     roslaunch humanoid_skills evaluate.launch scenario:=reach_quick checkpoint:=models/reach_quick.pt -->
<launch>
  <arg name="scenario" default="" doc="a file name of config/scenarios/ without .yaml (or give scenario_file)"/>
  <arg name="scenario_file" default="$(find humanoid_skills)/config/scenarios/$(arg scenario).yaml"/>
  <arg name="checkpoint" doc="a policy checkpoint (.pt with its .pt.yaml sidecar)"/>
  <arg name="episodes" default="64"/>
  <arg name="run_dir" default=""/>
  <arg name="seed" default="1001" doc="sim seed (other than training's)"/>
  <include file="$(find humanoid_skills)/launch/train_worker.launch">
    <arg name="ns" value="sim"/>
    <arg name="scenario_file" value="$(arg scenario_file)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <node pkg="humanoid_skills" type="trainer_node" name="evaluator" output="screen" required="true">
    <param name="scenario_file" value="$(arg scenario_file)"/>
    <rosparam param="workers">[sim]</rosparam>
    <param name="mode" value="evaluate"/>
    <param name="checkpoint" value="$(arg checkpoint)"/>
    <param name="eval_episodes" value="$(arg episodes)"/>
    <param name="run_dir" value="$(arg run_dir)"/>
  </node>
</launch>
