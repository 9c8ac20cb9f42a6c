# Scenario standup_pd: standup_assist with the stand-up policy's actions as PD targets over each joint's range (action_mode pd_range: a = -1 / 0 / 1 is the joint's lower limit / middle / upper limit; the sim applies clamp(kp (q* - q) - kd qd, +-tau_max) every physics step, gains from config/robots/humanoid.yaml pd:). A deviation from SPEC's torque actions (docs/control.md "Action modes"); its checkpoints carry action_mode: pd_range and run only in a composition that says so.
# Train: roslaunch humanoid_skills train.launch scenario:=standup_pd   (or: make train SCENARIO=standup_pd)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=standup_pd checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: standup_pd
base: config/scenarios/standup_assist.yaml
composer: {composition: config/compositions/train_standup_pd.yaml}
pose_policy: {composition: config/compositions/train_standup_pd.yaml}
trainer: {composition: config/compositions/train_standup_pd.yaml}
