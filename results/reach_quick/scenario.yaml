# Scenario resolved from /work/main/models/reach_quick.scenario.yaml (its base: chain merged); read like any scenario file.
name: reach_quick
sim:
  num_envs: 64
  episode_length: &1 200
  lockstep_timeout: 60.0
  min_state_subscribers: 4
  robot: {urdf: urdf/humanoid_full72.urdf}
  object: {urdf: urdf/objects/cube.urdf, anchor: r_shoulder_x_link, distance: [0.25, 0.45], bearing: [-2.4, -0.75]}
  start: {supine: true, fix_root: true, joint_range_fraction: 0.2}
features:
  representation: none
  degree: 6
  alpha: 10.0
  reward_graph: config/reward/reach.yaml
composer:
  composition: &2 config/compositions/train_right_arm.yaml
  decoupling: config/decoupling.yaml
  decoupling_schedule: none
  policy_timeout: 60.0
pose_policy:
  composition: *2
  policy: rest
trainer:
  composition: *2
  policy: reach_arm
  episode_length: *1
  observation: [z_root, q_root, o_links:own, q_joints:own, qd_joints:own, a_proc:own, progress]
  success: [hand_object_proximity]
  network: {hidden: [128, 128]}
  ppo: {num_steps: 32, update_epochs: 5, num_minibatches: 4, learning_rate: 3.0e-4, init_log_std: -1.0, desired_kl: 0.02}
  budget: {minutes: 15}
  checkpoint_every: 10
  keep_last: 3
  torch_threads: 2
  seed: 1
