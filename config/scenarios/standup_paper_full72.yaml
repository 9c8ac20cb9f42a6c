# Scenario standup_paper_full72: the paper's stand-up experiment on the full72 variant at its own scale (torque actions, 5 ms control step, 3000-step episodes, the paper-size network, no training aids; reward graph standup.yaml). Far beyond a 2-core machine: the trainable stand-up is standup_full72
# Train: roslaunch humanoid_skills train.launch scenario:=standup_paper_full72   (or: make train SCENARIO=standup_paper_full72)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=standup_paper_full72 checkpoint:=<run>/best.pt
# Each section is written over the defaults of one node's private params (see docs/training.md).
name: standup_paper_full72
sim:
  num_envs: 64
  episode_length: &episode 3000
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
  success: [walk]
  network: {hidden: [1600, 800, 400, 200]}
  ppo: {num_steps: 32, update_epochs: 5, num_minibatches: 4}
  budget: {minutes: 0, iterations: 5000}   # the paper's scale; far beyond a 2-core machine
  checkpoint_every: 10
  keep_last: 3
  torch_threads: 2
  seed: 1
