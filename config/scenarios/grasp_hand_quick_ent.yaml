# Scenario grasp_hand_quick_ent (v8, a trial; two 60-min runs evaluated at 0.41 and 0.76, a mean within the seeds' spread of grasp_hand_quick_v6's, so not kept: docs/training.md): grasp_hand_quick_v6 with an entropy bonus, trainer.ppo.ent_coef 1e-3, against the log-std shrinking at a steady ~0.075 per 5 min in every v6/v7 run (docs/training.md). Otherwise: 2-core preset: pinned supine body, the right arm and hand (27 joints) grasp a 6 cm cube 8-15 cm from the palm; grasp part of the reward graph, 200-step episodes, decoupling windows scaled
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_ent   (or: make train SCENARIO=grasp_hand_quick_ent)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_ent checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_ent
base: config/scenarios/grasp_hand_quick_v6.yaml
trainer:
  ppo: {ent_coef: 1.0e-3}       # v8: the entropy bonus (d entropy / d log std = 1 per joint) against a steady pull of about this size from the policy loss (docs/training.md)
