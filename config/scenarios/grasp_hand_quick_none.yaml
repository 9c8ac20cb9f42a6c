# Scenario grasp_hand_quick_none: the ablation of grasp_hand_quick (v17 since 2026-12-19, 64 envs: four 60-min runs evaluated at 0.83, 0.88, 0.86 and 0.86 (best.pt, seeds 1-4; mean 0.86) against CHWSC(6)'s 0.86, 0.86, 0.81 and 0.90 (mean 0.86); the v13 none runs are grasp_hand_quick_v4ppo_none's, and the v6-v12 runs of this name were of v6's PPO settings: docs/training.md); 2-core preset: pinned supine body, the right arm and hand (27 joints) grasp a 6 cm cube 8-15 cm from the palm; grasp part of the reward graph, 200-step episodes, decoupling windows scaled
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_none   (or: make train SCENARIO=grasp_hand_quick_none)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_none checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_none
base: config/scenarios/grasp_hand_quick.yaml
features:
  representation: none
trainer:
  observation: [z_root, q_root, o_links:own, f_fingers:own, q_joints:own, qd_joints:own, a_proc:own, progress]   # the base's without chwsc
