# Scenario grasp_chwsc3_d1: the paper's grasp ablation CHWSC(3), D(1) (individual decoupling); full humanoid, supine start, paper-size network
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_chwsc3_d1   (or: make train SCENARIO=grasp_chwsc3_d1)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_chwsc3_d1 checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_chwsc3_d1
base: config/scenarios/grasp_chwsc6_d1.yaml
features:
  degree: 3
