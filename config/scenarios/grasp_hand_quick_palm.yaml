# Scenario grasp_hand_quick_palm: grasp_hand_quick_v6 with the palm in the gate of the grasp scores (config/reward/grasp_hand_palm.yaml, docs/training.md v7); it evaluated below grasp_hand_quick_v6 in two 60-min runs (0.45 and 0.32 against 0.74 and 0.29)
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_palm   (or: make train SCENARIO=grasp_hand_quick_palm)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_palm checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_palm
base: config/scenarios/grasp_hand_quick_v6.yaml
features:
  reward_graph: config/reward/grasp_hand_palm.yaml
