# Scenario grasp_hand_quick (v17): 2-core preset: pinned supine body, the right arm and hand (27 joints, the rest of the body frozen) grasp a 6 cm cube 8-15 cm from the palm; grasp part of the reward graph, 200-step episodes, decoupling windows scaled by 1/20; PPO with 5 update epochs and the log std at the actor's adaptive rate (v13's four 60-min runs on the AMD VM evaluated at 0.86, 0.66, 0.78, 0.58; v6, with 3 epochs and the log std at its own rate, is kept as grasp_hand_quick_v6: docs/training.md, v13); 64 envs per tick since v17 (four 60-min runs evaluated at 0.86, 0.86, 0.81 and 0.90 (best.pt, seeds 1-4); v13 with its 32 envs is grasp_hand_quick_v4ppo: docs/training.md, v17)
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick   (or: make train SCENARIO=grasp_hand_quick)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick checkpoint:=<run>/best.pt
# Each section is written over the defaults of one node's private params (see docs/training.md).
name: grasp_hand_quick
sim:
  num_envs: 64          # v17: PPO batches of 64 x 32 = 2048 and twice the env-steps per tick of the loop (v6-v16 had 32: docs/training.md, v17)
  episode_length: &episode 200
  lockstep_timeout: 60.0       # s; PPO updates pause the loop
  min_state_subscribers: 4     # feature_node, composer_node, the pose policy, trainer_node
  robot: {urdf: urdf/humanoid_full72.urdf}
  object: {urdf: urdf/objects/cube_small.urdf, anchor: r_palm, distance: [0.08, 0.15], bearing: [-2.4, -0.75]}   # outward of the right side (left is +y)
  start: {supine: true, fix_root: true, joint_range_fraction: 0.2,
          moving_joints: [r_shoulder_x, r_shoulder_y, r_shoulder_z, r_elbow, r_wrist_x, r_wrist_y, r_wrist_z, right_fingers]}   # the trained joints; the rest of the body is frozen where it starts (docs/training.md, v6)
features:
  representation: chwsc
  degree: 6
  reward_graph: config/reward/grasp_hand.yaml
composer:
  composition: &composition config/compositions/train_right_hand.yaml
  decoupling: config/decoupling_quick.yaml
  decoupling_schedule: individual   # individual (D(1)) | group (D(5)) | none (No D)
  policy_timeout: 60.0
pose_policy:                   # the scripted policy of the joints the trained one does not own
  composition: *composition
  policy: rest
trainer:
  composition: *composition
  policy: grasp_hand
  episode_length: *episode
  observation: [z_root, q_root, o_links:own, f_fingers:own, chwsc, q_joints:own, qd_joints:own, a_proc:own, progress]
  success: [grasp_success]
  network: {hidden: [256, 128]}
  ppo: {num_steps: 32, update_epochs: 5, num_minibatches: 4, learning_rate: 3.0e-4,   # 5 passes over each batch (v13; v6 had 3: grasp_hand_quick_v6, docs/training.md)
        clip_vloss: false,      # returns here are in the hundreds: a value clip of +-0.2 per update (CleanRL's, made for normalised rewards) holds the critic back (docs/training.md)
        critic_learning_rate: 3.0e-4,   # the critic in its own Adam group at a fixed rate: the KL-adaptive rate (1e-6..1e-5 here) starved it (docs/training.md)
        log_std_learning_rate: 0}       # the log std in the actor's Adam group at the adaptive rate (v13): four 60-min runs evaluated at 0.86, 0.66, 0.78, 0.58 against v6's (own rate 3e-4) 0.74, 0.29 (docs/training.md, v13)
  budget: {minutes: 60}
  checkpoint_every: 10
  keep_last: 3
  torch_threads: 1             # 1: a busy 2-core machine makes 2 OpenMP threads ~10x slower on this small net (docs/training.md)
  seed: 1
