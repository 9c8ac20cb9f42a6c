# Scenario grasp_hand_quick_palmgate_kl (v12, a trial; stopped after 20 minutes with its training success flat at 0.06-0.09 where both v10 runs had reached 0.26-0.37, so not kept: docs/training.md): grasp_hand_quick_palmgate (v10: the three grasp scores gated by the palm alone) with the KL target of the adaptive actor rate doubled, trainer.ppo.desired_kl 0.02 (config/ppo.yaml: 0.01). In both v10 runs the approximate KL of each update sat at 0.019-0.022, at the rule's upper bound (2 x desired_kl), and the actor's rate fell 4e-5 -> 5-8e-6 over the hour while the success rate was still rising (docs/results/grasp_hand_quick_palmgate_v10_seed*_amd.csv): the KL target, not the data, set the actor's pace
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_quick_palmgate_kl   (or: make train SCENARIO=grasp_hand_quick_palmgate_kl)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_quick_palmgate_kl checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_quick_palmgate_kl
base: config/scenarios/grasp_hand_quick_palmgate.yaml
trainer:
  ppo: {desired_kl: 0.02}       # the adaptive rate now falls only above an approximate KL of 0.04 (docs/training.md, v12)
