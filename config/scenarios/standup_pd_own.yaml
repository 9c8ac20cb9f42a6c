# Scenario standup_pd_own: standup_pd_supine with a share of the episodes started from states the policy itself reached (start.mix own, docs/training.md "Stand-up aids"): 70 % supine, 30 % own states (its kneels, once it kneels), so that the last stage, kneel to stand, is practised from where the policy gets to. Evaluation: supine, 1 x, no aids.
# Train: roslaunch humanoid_skills train.launch scenario:=standup_pd_own   (or: make train SCENARIO=standup_pd_own)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=standup_pd_own checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: standup_pd_own
base: config/scenarios/standup_pd_supine.yaml
sim:
  start: {mix: {supine: 0.7, own: 0.3}}
