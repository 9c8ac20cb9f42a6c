# Scenario grasp_neither: the paper's grasp ablation Neither (no CHWSC, no decoupling); full humanoid, supine start, paper-size network
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_neither   (or: make train SCENARIO=grasp_neither)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_neither checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_neither
base: config/scenarios/grasp_chwsc6_d1.yaml
features:
  representation: none
composer:
  decoupling_schedule: none
