# Scenario grasp_hand_quick_palmgate_ent (v11, a trial; two 60-min runs evaluated at 0.58 and 0.53, below v10 on both seeds, so not kept: docs/training.md): grasp_hand_quick_palmgate (v10: the three grasp scores gated by the palm alone) with v8's entropy bonus, trainer.ppo.ent_coef 1e-3. v10 brought the palm near in both seeds and then plateaued at 0.5-0.65 with the policy's entropy falling 23 -> 4-5 (fingers lying on the cube, encapsulation low); v8's bonus held the entropy at 24-27 and its good seed reached 0.76 (docs/training.md, v8 and v10)
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_palmgate_ent   (or: make train SCENARIO=grasp_hand_quick_palmgate_ent)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_palmgate_ent checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_palmgate_ent
base: config/scenarios/grasp_hand_quick_palmgate.yaml
trainer:
  ppo: {ent_coef: 1.0e-3}       # v8's bonus (d entropy / d log std = 1 per joint), against the std shrinking under the palm gate (docs/training.md, v11)
