# Scenario grasp_chwsc6_d5: the paper's grasp ablation CHWSC(6), D(5) (group decoupling); full humanoid, supine start, paper-size network
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_chwsc6_d5   (or: make train SCENARIO=grasp_chwsc6_d5)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_chwsc6_d5 checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_chwsc6_d5
base: config/scenarios/grasp_chwsc6_d1.yaml
composer:
  decoupling_schedule: group    # individual (D(1)) | group (D(5)) | none (No D)
