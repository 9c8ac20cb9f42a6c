# Scenario reach_quick: 2-core preset: pinned supine body, the right arm (7 joints) brings the palm to a cube 25-45 cm from the right shoulder (all within reach, bench/reach_targets) in 1 s; dense reward I(h)
# Train: roslaunch humanoid_skills train.launch scenario:=reach_quick   (or: make train SCENARIO=reach_quick)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=reach_quick checkpoint:=<run>/best.pt
# Each section is written over the defaults of one node's private params (see docs/training.md).
name: reach_quick
sim:
  num_envs: 64
  episode_length: &episode 200
  lockstep_timeout: 60.0       # s; PPO updates pause the loop
  min_state_subscribers: 4     # feature_node, composer_node, the pose policy, trainer_node
  robot: {urdf: urdf/humanoid_full72.urdf}
  object: {urdf: urdf/objects/cube.urdf, anchor: r_shoulder_x_link, distance: [0.25, 0.45], bearing: [-2.4, -0.75]}   # outward of the right side (left is +y), all within the arm's reach (bench/reach_targets)
  start: {supine: true, fix_root: true, joint_range_fraction: 0.2}
features:
  representation: none
  degree: 6
  alpha: 10.0                  # 1/m: a wider ISDF, so I(h) still has a slope 25 cm away
  reward_graph: config/reward/reach.yaml
composer:
  composition: &composition config/compositions/train_right_arm.yaml
  decoupling: config/decoupling.yaml
  decoupling_schedule: none   # individual (D(1)) | group (D(5)) | none (No D)
  policy_timeout: 60.0
pose_policy:                   # the scripted policy of the joints the trained one does not own
  composition: *composition
  policy: rest
trainer:
  composition: *composition
  policy: reach_arm
  episode_length: *episode
  observation: [z_root, q_root, o_links:own, q_joints:own, qd_joints:own, a_proc:own, progress]   # ":own": the arm's joints and links and the object (51 inputs)
  success: [hand_object_proximity]
  network: {hidden: [128, 128]}
  ppo: {num_steps: 32, update_epochs: 5, num_minibatches: 4, learning_rate: 3.0e-4, init_log_std: -1.0, desired_kl: 0.02}
  budget: {minutes: 15}
  checkpoint_every: 10
  keep_last: 3
  torch_threads: 2
  seed: 1
