# Scenario resolved from /work/main/models/grasp_hand_quick.scenario.yaml (its base: chain merged); read like any scenario file.
name: grasp_hand_quick
sim:
  num_envs: 64
  episode_length: &1 200
  lockstep_timeout: 60.0
  min_state_subscribers: 4
  robot: {urdf: urdf/humanoid_full72.urdf}
  object: {urdf: urdf/objects/cube_small.urdf, anchor: r_palm, distance: [0.08, 0.15], bearing: [-2.4, -0.75]}
  start: {supine: true, fix_root: true, joint_range_fraction: 0.2, moving_joints: [r_shoulder_x, r_shoulder_y, r_shoulder_z, r_elbow, r_wrist_x, r_wrist_y, r_wrist_z, right_fingers]}
features:
  representation: chwsc
  degree: 6
  reward_graph: config/reward/grasp_hand.yaml
composer:
  composition: &2 config/compositions/train_right_hand.yaml
  decoupling: config/decoupling_quick.yaml
  decoupling_schedule: individual
  policy_timeout: 60.0
pose_policy:
  composition: *2
  policy: rest
trainer:
  composition: *2
  policy: grasp_hand
  episode_length: *1
  observation: [z_root, q_root, o_links:own, f_fingers:own, chwsc, q_joints:own, qd_joints:own, a_proc:own, progress]
  success: [grasp_success]
  network: {hidden: [256, 128]}
  ppo: {num_steps: 32, update_epochs: 5, num_minibatches: 4, learning_rate: 3.0e-4, clip_vloss: false, critic_learning_rate: 3.0e-4, log_std_learning_rate: 0}
  budget: {minutes: 60}
  checkpoint_every: 10
  keep_last: 3
  torch_threads: 1
  seed: 2
