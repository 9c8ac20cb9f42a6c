# Scenario grasp_hand_quick_std037 (v15, a trial; stopped after 21 minutes on seed 2 with its training success at 0.22-0.23 where v13 on that seed had 0.37-0.40, also below it per env-step, so not kept: docs/training.md, v15): grasp_hand_quick (v13) with the Gaussian head's log std starting at -1.0 (std 0.37 in action units, torque / tau_max) instead of -0.5 (0.61). Torque control puts the exploration noise straight on the torques, and with the log std at v13's small adaptive rate the std stays near where it starts all hour (entropy 24 -> 20); two of v13's four seeds failed with the palm far from the object
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_std037   (or: make train SCENARIO=grasp_hand_quick_std037)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_std037 checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_std037
base: config/scenarios/grasp_hand_quick_v4ppo.yaml   # v13 as these runs had it (32 envs; grasp_hand_quick is v17 since 2026-12-19)
trainer:
  ppo: {init_log_std: -1.0}
