# Scenario standup_full72: the stand-up of the full72 body (the 32 body joints learn; the 40 finger
# joints are held by the scripted rest pose, as in the composed run), with the recipe the stand-up
# trials on this machine arrived at (docs/training.md "Stand-up aids", docs/experiments.md):
# - PD targets over each joint's range (action_mode pd_range; a SPEC deviation, docs/control.md),
#   a 20 ms control step over 5 ms physics steps, 6 s (300-step) episodes;
# - reward graph standup_rise.yaml (roll over -> kneel -> tall kneel (torso and thighs upright) ->
#   stand -> walk, L^3 levels, tall kneel -> stand opening at 0.3);
# - start mix: supine 0.3, the env's own upright states 0.3, kneel 0.1, half-kneel 0.15, crouch 0.05,
#   stand 0.1, with start credit;
# - strength 1.6 x lowered by 0.1 to 1 whenever half of 64 ended supine-start episodes kneel (all
#   fours counts) at their end;
# - assist 0.4 x body weight on the torso while it is within 45 deg of vertical, lowered by 0.05
#   whenever 0.2 of 64 ended supine-start episodes stand at their end.
# The curricula count the supine starts alone (start_pose): the kneeling, half-kneeling and standing
# starts pass kneel or stand without having got there from the floor.
# Evaluation turns every aid off: supine starts with random joints, 1 x strength, no force.
# Train: make train SCENARIO=standup_full72   (RESUME=<run dir> continues; budget 180 min in all)
# Evaluate: make evaluate SCENARIO=standup_full72 CHECKPOINT=<run>/best.pt
# Each section is written over the defaults of one node's private params (see docs/training.md).
name: standup_full72
sim:
  num_envs: 32
  dt: 0.02                     # s, control step ...
  substeps: 4                  # ... over 4 physics steps of 5 ms (the PD target held over them)
  solver_iterations: 8         # with erp 0.5 at the 5 ms step: the body's joints (3 hinges through
  erp: 0.5                     # 0.2 kg connectors) stay within ~6 mm of their anchors when standing;
                               # 4 iterations at erp 0.2 let them part by 1.7-4 cm (docs/simulation.md)
  episode_length: &episode 300 # 6 s
  lockstep_timeout: 60.0       # s; PPO updates pause the loop
  min_state_subscribers: 4     # feature_node, composer_node, the pose policy, trainer_node
  robot: {urdf: urdf/humanoid_full72.urdf}
  object: {urdf: urdf/objects/cube.urdf, anchor: pelvis, distance: [0.6, 1.0]}
  start:
    supine: true
    fix_root: false
    mix: {supine: 0.3, own: 0.3, kneel: 0.1, half_kneel: 0.15, crouch: 0.05, stand: 0.1}
    own_min_height: 0.38       # m: the own ring keeps the policy's kneels and crouches, not lying states
    own_upright_cos: 0.7
  assist: {link: torso, upright_cos: 0.7}
features:
  representation: none
  degree: 6
  reward_graph: config/reward/standup_rise.yaml
  start_credit: true
composer:
  composition: &composition config/compositions/train_standup_pd.yaml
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
  observation: [z_root, q_root, v_root, w_root, o_links, q_joints, qd_joints, a_proc, progress, strength]
  success: [stand]
  network: {hidden: [256, 128]}
  ppo: {num_steps: 32, update_epochs: 5, num_minibatches: 4, learning_rate: 3.0e-4}
  strength: {start: 1.6, step: 0.1, floor: 1.0, milestone: kneel, pass_rate: 0.5, min_episodes: 64, start_pose: supine}
  assist: {start: 0.4, step: 0.05, floor: 0.0, milestone: stand, pass_rate: 0.2, min_episodes: 64, start_pose: supine}
  budget: {minutes: 180}
  checkpoint_every: 10
  keep_last: 3
  torch_threads: 1             # 1: a busy 2-core machine makes 2 OpenMP threads ~10x slower on a small net (docs/training.md)
  seed: 1
