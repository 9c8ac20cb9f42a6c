# Scenario standup_pd_strength: standup_pd with the strength curriculum (docs/training.md "Stand-up aids", after Tao et al. 2022): the torque limits start at 1.6 x the robot's and are lowered by 0.1 (not below 1) whenever half of 64 ended episodes stand at their end, the scale observed by the policy (component strength). Evaluation runs at 1 x.
# Train: roslaunch humanoid_skills train.launch scenario:=standup_pd_strength   (or: make train SCENARIO=standup_pd_strength)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=standup_pd_strength checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: standup_pd_strength
base: config/scenarios/standup_pd.yaml
trainer:
  observation: [z_root, q_root, v_root, w_root, o_links, q_joints, qd_joints, a_proc, progress, strength]
  strength: {start: 1.6, step: 0.1, floor: 1.0, milestone: stand, pass_rate: 0.5, min_episodes: 64}
