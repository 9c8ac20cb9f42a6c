# Scenario grasp_chwsc6_no_d: the paper's grasp ablation CHWSC(6), No D; full humanoid, supine start, paper-size network
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_chwsc6_no_d   (or: make train SCENARIO=grasp_chwsc6_no_d)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_chwsc6_no_d checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_chwsc6_no_d
base: config/scenarios/grasp_chwsc6_d1.yaml
composer:
  decoupling_schedule: none
