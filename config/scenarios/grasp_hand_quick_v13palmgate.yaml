# Scenario grasp_hand_quick_v13palmgate (v14, a trial; one 60-min run, seed 2, evaluated at 0.36 (best.pt) on 12.1 M env-steps, below v13 (0.66) and v10 (0.63) on that seed, also per sample, so not kept: docs/training.md, v14): grasp_hand_quick (v13) with v10's palm gate (config/reward/grasp_hand_palmgate.yaml: the three grasp scores gated by hand-object proximity passing at 0.4, no alignment edges). Two of v13's four seeds failed with the palm far; on v6's update the palm gate brought the palm near on both seeds, and v13's update gave the fastest starts
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_v13palmgate   (or: make train SCENARIO=grasp_hand_quick_v13palmgate)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_v13palmgate checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_v13palmgate
base: config/scenarios/grasp_hand_quick_v4ppo.yaml   # v13 as these runs had it (32 envs; grasp_hand_quick is v17 since 2026-12-19)
features:
  reward_graph: config/reward/grasp_hand_palmgate.yaml
