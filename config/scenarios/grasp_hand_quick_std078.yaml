# Scenario grasp_hand_quick_std078 (v16, a trial; four 60-min runs evaluated at 0.79, 0.89, 0.77, 0.48 (best.pt, seeds 1-4; last 0.63, 0.91, 0.84, 0.57) where v13 gave 0.86, 0.66, 0.78, 0.58 (last 0.84, 0.59, 0.74, 0.55): level within the seeds' spread, not promoted: docs/training.md, v15 and v16): grasp_hand_quick (v13) with the Gaussian head's log std starting at -0.25 (std 0.78 in action units, torque / tau_max) instead of -0.5 (0.61). Torque control puts the exploration noise straight on the torques, and with the log std at v13's small adaptive rate the std stays near where it starts all hour (entropy 24 -> 20); two of v13's four seeds failed with the palm far from the object
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_std078   (or: make train SCENARIO=grasp_hand_quick_std078)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_std078 checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_std078
base: config/scenarios/grasp_hand_quick_v4ppo.yaml   # v13 as these runs had it (32 envs; grasp_hand_quick is v17 since 2026-12-19)
trainer:
  ppo: {init_log_std: -0.25}
