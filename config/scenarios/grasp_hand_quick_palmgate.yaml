# Scenario grasp_hand_quick_palmgate (v10, a trial; two 60-min runs evaluated at 0.63 and 0.63, the palm near in both, the fingers then limit; below grasp_hand_quick_v6's good run, so not kept: docs/training.md): grasp_hand_quick_v6 with the three grasp scores gated by the palm alone (config/reward/grasp_hand_palmgate.yaml: enforced edges from hand-object proximity passing at 0.4, no alignment edges)
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_palmgate   (or: make train SCENARIO=grasp_hand_quick_palmgate)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_palmgate checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_palmgate
base: config/scenarios/grasp_hand_quick_v6.yaml
features:
  reward_graph: config/reward/grasp_hand_palmgate.yaml
