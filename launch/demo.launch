<!-- The main job: a bounded, headless run of the composed pipeline in lock-step (sim + features +
     the grasp and stand-up policies + composer): trained:=true runs the trained policies of models/
     (pipeline.launch trained:=true); otherwise pipeline.launch with `pose` grasp policies and the stand-up
     policy a checkpoint when standup_policy:=checkpoint.
     The first steps' states are recorded to demo_states.bag, every step's features and ownership
     events to demo.bag, a progress summary to CSV. make demo runs it and prints
     env-steps/s and where the output went. -->
<launch>
  <arg name="output_dir" doc="directory for demo.bag and summary.csv"/>
  <arg name="num_envs" default="8"/>
  <arg name="max_steps" default="3000"/>
  <arg name="seed" default="1" doc="sim seed (start states and object placements)"/>
  <arg name="record_steps" default="200" doc="BatchState messages written to the bag"/>
  <arg name="standup_policy" default="pose" doc="pose | checkpoint (scripts/demo.sh: checkpoint when models/standup_quick.pt exists)"/>
  <arg name="standup_checkpoint" default="$(find humanoid_skills)/models/standup_quick.pt"/>
  <arg name="trained" default="false" doc="true: pipeline.launch trained:=true, the grasp and stand-up policies of models/ with their switch rule (scripts/demo.sh: when both models exist)"/>
  <arg name="composed_config" default="$(find humanoid_skills)/config/composed_trained.yaml" doc="trained:=true: the composed run's sections per node (a file with base: config/composed_trained.yaml can name other checkpoints)"/>
  <include if="$(arg trained)" file="$(find humanoid_skills)/launch/pipeline.launch">
    <arg name="trained" value="true"/>
    <arg name="num_envs" value="$(arg num_envs)"/>
    <arg name="max_steps" value="$(arg max_steps)"/>
    <arg name="summary_csv" value="$(arg output_dir)/summary.csv"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="config" value="$(arg composed_config)"/>
  </include>
  <include unless="$(arg trained)" file="$(find humanoid_skills)/launch/pipeline.launch">
    <arg name="num_envs" value="$(arg num_envs)"/>
    <arg name="standup_policy" value="$(arg standup_policy)"/>
    <arg name="standup_checkpoint" value="$(arg standup_checkpoint)"/>
    <arg name="max_steps" value="$(arg max_steps)"/>
    <arg name="summary_csv" value="$(arg output_dir)/summary.csv"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <include file="$(find humanoid_skills)/launch/view.launch">
    <arg name="pipeline" value="false"/>
    <arg name="rviz" value="false"/>
    <arg name="object" value="$(eval 'cube_small' if trained else 'cube')"/>
    <arg name="video" value="$(arg output_dir)/env0.avi"/>
    <!-- every 10th state (20 frames per sim second): render_node keeps up with the loop -->
    <arg name="frame_every" value="10"/>
    <arg name="publish_every" value="10"/>
    <arg name="fps" value="20"/>
    <arg name="png_every" value="500"/>
    <arg name="png_dir" value="$(arg output_dir)/frames"/>
  </include>
  <!-- the first record_steps states and commands; every step's features and every switch (the
       report's milestone curve and switch table) -->
  <node pkg="rosbag" type="record" name="record" output="log"
        args="-O $(arg output_dir)/demo_states.bag --limit=$(arg record_steps) /sim/state /sim/sim_description /sim/command"/>
  <node pkg="rosbag" type="record" name="record_features" output="log"
        args="-O $(arg output_dir)/demo.bag /sim/features /sim/feature_description /sim/owner_map /sim/ownership_switch /sim/sim_description"/>
</launch>
