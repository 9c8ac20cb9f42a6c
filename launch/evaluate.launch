<!-- Evaluate a checkpoint on its scenario: mean actions for `episodes` episodes, then the pass rate
     of every milestone of the scenario's reward graph, the success rate, the total reward, the
     pelvis height and the contact penetration on the console and in <run_dir>/evaluation.{md,yaml}.
     roslaunch humanoid_skills evaluate.launch scenario:=reach_quick checkpoint:=models/reach_quick.pt
     Zero-shot (an object the policy never saw; config/objects.yaml names them):
     roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick checkpoint:=models/grasp_hand_quick.pt object:=sphere
     scripts/report fills the paper's tables from such run directories. -->
<launch>
  <arg name="scenario" default="" doc="a file name of config/scenarios/ without .yaml (or give scenario_file)"/>
  <arg name="scenario_file" default="$(find humanoid_skills)/config/scenarios/$(arg scenario).yaml"/>
  <arg name="checkpoint" doc="a policy checkpoint (.pt with its .pt.yaml sidecar)"/>
  <arg name="episodes" default="64"/>
  <arg name="run_dir" default=""/>
  <arg name="seed" default="1001" doc="sim seed (other than training's)"/>
  <arg name="object" default="" doc="evaluate on this object instead of the scenario's (zero-shot); empty: the scenario's"/>
  <include file="$(find humanoid_skills)/launch/train_worker.launch">
    <arg name="ns" value="sim"/>
    <arg name="scenario_file" value="$(arg scenario_file)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="object" value="$(arg object)"/>
    <arg name="evaluation" value="true"/>
  </include>
  <arg name="features_bag" default="" doc="record the worker's features and feature_description into this bag (scripts/grasp_phase_scores.sh reads it); empty: off"/>
  <node if="$(eval features_bag != '')" pkg="rosbag" type="record" name="record_features" output="log"
        args="-O $(arg features_bag) /sim/features /sim/feature_description"/>
  <arg name="best_png" default="" doc="write the frame of env 0's highest best_score to this PNG (render_node); empty: off"/>
  <arg name="best_score" default="finger_object_proximity" doc="a score of feature_description, or success"/>
  <arg name="robot" default="full72" doc="robot variant drawn for best_png (the scenario's)"/>
  <include if="$(eval best_png != '')" file="$(find humanoid_skills)/launch/view.launch">
    <arg name="pipeline" value="false"/>
    <arg name="rviz" value="false"/>
    <arg name="ns" value="sim"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="object" value="$(eval object if object != '' else 'cube')"/>
    <arg name="publish_every" value="1000000"/>
    <arg name="markers_every" value="0"/>
    <arg name="best_png" value="$(arg best_png)"/>
    <arg name="best_score" value="$(arg best_score)"/>
  </include>
  <node clear_params="true" pkg="humanoid_skills" type="trainer_node" name="evaluator" output="screen" required="true">
    <param name="scenario_file" value="$(arg scenario_file)"/>
    <rosparam param="workers">[sim]</rosparam>
    <param name="mode" value="evaluate"/>
    <param name="checkpoint" value="$(arg checkpoint)"/>
    <param name="eval_episodes" value="$(arg episodes)"/>
    <param name="run_dir" value="$(arg run_dir)"/>
    <param name="command" value="$(eval 'roslaunch humanoid_skills evaluate.launch ' + ('scenario:=' + scenario if scenario != '' else 'scenario_file:=' + scenario_file) + ' checkpoint:=' + checkpoint + ' episodes:=' + str(episodes) + ' seed:=' + str(seed) + ('' if object == '' else ' object:=' + object))"/>
  </node>
</launch>
