# The scenario models/reach_quick.pt ships with: the resolved scenario of the run that trained it (from its run
# directory, or for standup_quick, whose run directory is not kept, config/scenarios/standup_quick.yaml
# as committed). make demo and make evaluate evaluate the model on this file.
name: reach_quick
sim:
  num_envs: &1 64
  episode_length: &2 200
  lockstep_timeout: 60.0
  min_state_subscribers: 4
  robot: {urdf: &3 urdf/humanoid_full72.urdf}
  object: {urdf: urdf/objects/cube.urdf, anchor: r_shoulder_x_link, distance: [0.25, 0.45], bearing: [-2.4, -0.75]}
  start: {supine: true, fix_root: true, joint_range_fraction: 0.2}
features:
  representation: none
  degree: 6
  alpha: 10.0
  reward_graph: config/reward/reach.yaml
composer:
  composition: &4 config/compositions/train_right_arm.yaml
  decoupling: config/decoupling.yaml
  decoupling_schedule: none
  policy_timeout: 60.0
pose_policy:
  composition: *4
  policy: rest
trainer:
  composition: *4
  policy: reach_arm
  episode_length: *2
  observation: [z_root, q_root, o_links:own, q_joints:own, qd_joints:own, a_proc:own, progress]
  success: [hand_object_proximity]
  network: {hidden: [128, 128]}
  ppo: {num_steps: 32, update_epochs: 5, num_minibatches: 4, learning_rate: 3.0e-4, init_log_std: -1.0, desired_kl: 0.02}
  budget: {minutes: 15}
  checkpoint_every: 10
  keep_last: 3
  torch_threads: 2
  seed: 1
