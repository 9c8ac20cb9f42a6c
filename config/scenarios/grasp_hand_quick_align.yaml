# Scenario grasp_hand_quick_align (v9, a trial; two 60-min runs evaluated at 0.70 and 0.46, a mean within the seeds' spread of grasp_hand_quick_v6's, so not kept: docs/training.md): grasp_hand_quick_v6 with the alignment edges of the grasp scores passing at 0.2 (config/reward/grasp_hand_align.yaml)
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_align   (or: make train SCENARIO=grasp_hand_quick_align)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_align checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_align
base: config/scenarios/grasp_hand_quick_v6.yaml
features:
  reward_graph: config/reward/grasp_hand_align.yaml
