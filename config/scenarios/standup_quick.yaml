# Scenario standup_quick: 2-core preset: the 32 body joints of the full72 robot rise from supine (reward graph standup.yaml), 400-step episodes, small network
# Train: roslaunch humanoid_skills train.launch scenario:=standup_quick   (or: make train SCENARIO=standup_quick)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=standup_quick checkpoint:=<run>/best.pt
# Each section is written over the defaults of one node's private params (see docs/training.md).
name: standup_quick
sim:
  num_envs: 32
  episode_length: &episode 400
  lockstep_timeout: 60.0       # s; PPO updates pause the loop
  min_state_subscribers: 4     # feature_node, composer_node, the pose policy, trainer_node
  robot: {urdf: urdf/humanoid_full72.urdf}
  object: {urdf: urdf/objects/cube.urdf, anchor: pelvis, distance: [0.6, 1.0]}
  start: {supine: true, fix_root: false}
features:
  representation: none
  degree: 6
  reward_graph: config/reward/standup.yaml
composer:
  composition: &composition config/compositions/train_standup.yaml
  decoupling: config/decoupling.yaml
  decoupling_schedule: none   # individual (D(1)) | group (D(5)) | none (No D)
  policy_timeout: 60.0
pose_policy:                   # the scripted policy of the joints the trained one does not own
  composition: *composition
  policy: rest
trainer:
  composition: *composition
  policy: standup_body
  episode_length: *episode
  observation: [z_root, q_root, v_root, w_root, o_links, q_joints, qd_joints, a_proc, progress]
  success: [stand]
  network: {hidden: [256, 128]}
  ppo: {num_steps: 32, update_epochs: 5, num_minibatches: 4, learning_rate: 3.0e-4}
  budget: {minutes: 60}
  checkpoint_every: 10
  keep_last: 3
  torch_threads: 1             # 1: a busy 2-core machine makes 2 OpenMP threads ~10x slower on a small net (docs/training.md)
  seed: 1
