# Scenario grasp_hand_quick_v4ppo_none: the ablation arm of grasp_hand_quick_v4ppo (v13) without a representation, everything else the same (one 60-min run, seed 1: 0.74 against CHWSC(6)'s 0.86 (best.pt), with 14.4 M env-steps against 17.6 M; seeds 2 and 4 ran as grasp_hand_quick_none: docs/training.md, v13); it resolves to the same run as grasp_hand_quick_none since grasp_hand_quick carries v13's settings
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_v4ppo_none   (or: make train SCENARIO=grasp_hand_quick_v4ppo_none)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_v4ppo_none checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_v4ppo_none
base: config/scenarios/grasp_hand_quick_v4ppo.yaml
features:
  representation: none
trainer:
  observation: [z_root, q_root, o_links:own, f_fingers:own, q_joints:own, qd_joints:own, a_proc:own, progress]   # the base's without chwsc
