<!-- Train one scenario with PPO: one sim worker (launch/train_worker.launch) and trainer_node.
     roslaunch humanoid_skills train.launch scenario:=reach_quick
     roslaunch humanoid_skills train.launch scenario:=reach_quick resume:=output/runs/reach_quick_<time>
     A new run from a model's weights: ... scenario:=standup_full72 init:=models/standup_full72.pt
     Several objects, one sim worker each (train_worker.launch objects:=...: namespaces sim_OBJECT, merged into one rollout):
     roslaunch humanoid_skills train.launch scenario:=grasp_hand_shapes objects:=cube_small,sphere,torus
     Outputs: the run directory (progress.csv, checkpoints/, best.pt, state.pt, scenario.yaml). -->
<launch>
  <arg name="scenario" default="" doc="a file name of config/scenarios/ without .yaml (or give scenario_file)"/>
  <arg name="scenario_file" default="$(find humanoid_skills)/config/scenarios/$(arg scenario).yaml"/>
  <arg name="resume" default="" doc="a run directory to continue (weights, optimiser, normaliser, counters, RNG)"/>
  <arg name="init" default="" doc="a checkpoint (.pt) a new run starts from: its weights and normaliser, with a fresh optimiser, counters and curricula (not with resume)"/>
  <arg name="run_dir" default="" doc="where to write the run (default output/runs/NAME_TIME)"/>
  <arg name="seed" default="1" doc="sim seed of the worker"/>
  <arg name="minutes" default="0" doc="override the scenario's time budget (total over resumes); 0: the scenario's"/>
  <arg name="iterations" default="0" doc="override the scenario's iteration budget (total); 0: the scenario's"/>
  <arg name="output" default="log" doc="screen: show every node's log on the console"/>
  <arg name="pose_in_composer" default="false" doc="true: the worker's pose policy runs inside composer_node"/>
  <arg name="manager" default="" doc="a nodelet manager name: each worker's sim, features, composer and pose policy as nodelets in one manager"/>
  <arg name="objects" default="" doc="comma-separated objects of config/objects.yaml (no spaces, each once): one sim worker per object (namespace sim_OBJECT, sim seed seed + 100 k for the k-th), merged into one rollout; empty: one worker 'sim' with the scenario's object"/>
  <include if="$(eval objects == '')" file="$(find humanoid_skills)/launch/train_worker.launch">
    <arg name="ns" value="sim"/>
    <arg name="scenario_file" value="$(arg scenario_file)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="pose_in_composer" value="$(arg pose_in_composer)"/>
  </include>
  <include unless="$(eval objects == '')" file="$(find humanoid_skills)/launch/train_worker.launch">
    <arg name="objects" value="$(arg objects)"/>
    <arg name="scenario_file" value="$(arg scenario_file)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="pose_in_composer" value="$(arg pose_in_composer)"/>
  </include>
  <node clear_params="true" pkg="humanoid_skills" type="trainer_node" name="trainer_node" output="screen" required="true">
    <param name="scenario_file" value="$(arg scenario_file)"/>
    <rosparam param="workers" subst_value="true">$(eval '[sim]' if objects == '' else '[sim_' + objects.replace(',', ', sim_') + ']')</rosparam>
    <param name="resume" value="$(arg resume)"/>
    <param name="init_checkpoint" value="$(arg init)"/>
    <param name="run_dir" value="$(arg run_dir)"/>
    <param name="budget_minutes" value="$(arg minutes)" type="double"/>
    <param name="budget_iterations" value="$(arg iterations)" type="int"/>
  </node>
</launch>
