# Scenario resolved from /work/main/models/standup_quick.scenario.yaml (its base: chain merged); read like any scenario file.
name: standup_quick
sim:
  num_envs: 32
  episode_length: &1 400
  lockstep_timeout: 60.0
  min_state_subscribers: 4
  robot: {urdf: urdf/humanoid_full72.urdf}
  object: {urdf: urdf/objects/cube.urdf, anchor: pelvis, distance: [0.6, 1.0]}
  start: {supine: true, fix_root: false}
features:
  representation: none
  degree: 6
  reward_graph: config/reward/standup.yaml
composer:
  composition: &2 config/compositions/train_standup.yaml
  decoupling: config/decoupling.yaml
  decoupling_schedule: none
  policy_timeout: 60.0
pose_policy:
  composition: *2
  policy: rest
trainer:
  composition: *2
  policy: standup_body
  episode_length: *1
  observation: [z_root, q_root, v_root, w_root, o_links, q_joints, qd_joints, a_proc, progress]
  success: [stand]
  network: {hidden: [256, 128]}
  ppo: {num_steps: 32, update_epochs: 5, num_minibatches: 4, learning_rate: 3.0e-4}
  budget: {minutes: 60}
  checkpoint_every: 10
  keep_last: 3
  torch_threads: 1
  seed: 1
