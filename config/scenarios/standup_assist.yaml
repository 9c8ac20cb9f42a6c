# Scenario standup_assist: standup_quick with the stand-up aids (docs/training.md, "Stand-up aids"): a start-state mix (half of the episodes supine, the rest prone, kneeling, crouching or standing), start credit in the reward graph (a start that already kneels or stands earns the later milestones' rewards), and an upward assist force on the torso while it is upright, 0.6 x body weight at the start and lowered by 0.05 whenever half of 64 ended episodes stand at their end (HoST's schedule on the stand milestone). Evaluation turns every aid off (evaluate.launch: supine starts, no force).
# Train: roslaunch humanoid_skills train.launch scenario:=standup_assist   (or: make train SCENARIO=standup_assist)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=standup_assist checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: standup_assist
base: config/scenarios/standup_quick.yaml
sim:
  start: {mix: {supine: 0.5, prone: 0.1, kneel: 0.2, crouch: 0.1, stand: 0.1}}   # postures of config/start_poses.yaml
  assist: {link: torso, upright_cos: 0.5}   # the force acts while the torso's z axis is within 60 deg of vertical
features:
  start_credit: true
trainer:
  assist: {start: 0.6, step: 0.05, floor: 0.0, milestone: stand, pass_rate: 0.5, min_episodes: 64}
