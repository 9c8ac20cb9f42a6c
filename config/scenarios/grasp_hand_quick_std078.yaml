# Scenario grasp_hand_quick_std078 (v16, a trial; two 60-min runs: seed 2 evaluated at 0.89 / 0.91 (best.pt / last) where v13 gave 0.66 / 0.59, seed 4 at 0.48 / 0.57 where v13 gave 0.58 / 0.55; not promoted: docs/training.md, v15 and v16): grasp_hand_quick (v13) with the Gaussian head's log std starting at -0.25 (std 0.78 in action units, torque / tau_max) instead of -0.5 (0.61). Torque control puts the exploration noise straight on the torques, and with the log std at v13's small adaptive rate the std stays near where it starts all hour (entropy 24 -> 20); two of v13's four seeds failed with the palm far from the object
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_std078   (or: make train SCENARIO=grasp_hand_quick_std078)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_std078 checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_std078
base: config/scenarios/grasp_hand_quick.yaml
trainer:
  ppo: {init_log_std: -0.25}
