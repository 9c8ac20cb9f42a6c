# Scenario standup_passive32: the paper's stand-up experiment on the passive32 variant (stand and walk, reward graph standup.yaml)
# Train: roslaunch humanoid_skills train.launch scenario:=standup_passive32   (or: make train SCENARIO=standup_passive32)
# Evaluate: roslaunch humanoid_skills evaluate.launch scenario:=standup_passive32 checkpoint:=<run>/best.pt
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: standup_passive32
base: config/scenarios/standup_full72.yaml
sim:
  robot: {urdf: urdf/humanoid_passive32.urdf}
