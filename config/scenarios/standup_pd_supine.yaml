# Scenario standup_pd_supine: standup_quick (supine starts only, no assist force, no start credit) with the stand-up policy's actions as PD targets over each joint's range (action_mode pd_range) and the strength curriculum (docs/training.md "Stand-up aids"): the torque limits start at 1.6 x the robot's and are lowered by 0.1 (not below 1) whenever half of 64 ended episodes kneel at their end; the policy observes the scale. Evaluation: supine, 1 x, no aids.
# Train: roslaunch humanoid_skills train.launch scenario:=standup_pd_supine   (or: make train SCENARIO=standup_pd_supine)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=standup_pd_supine checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: standup_pd_supine
base: config/scenarios/standup_quick.yaml
composer: {composition: config/compositions/train_standup_pd.yaml}
pose_policy: {composition: config/compositions/train_standup_pd.yaml}
trainer:
  composition: config/compositions/train_standup_pd.yaml
  observation: [z_root, q_root, v_root, w_root, o_links, q_joints, qd_joints, a_proc, progress, strength]
  strength: {start: 1.6, step: 0.1, floor: 1.0, milestone: kneel, pass_rate: 0.5, min_episodes: 64}
