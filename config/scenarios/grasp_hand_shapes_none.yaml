# Scenario grasp_hand_shapes_none: the ablation of grasp_hand_shapes without a representation (no CHWSC): the same three objects, workers, envs and budget (docs/training.md, Several objects).
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_shapes_none objects:=cube_small,sphere,torus
# Evaluate per object: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_shapes_none checkpoint:=<run>/best.pt object:=sphere
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_shapes_none
base: config/scenarios/grasp_hand_shapes.yaml
features:
  representation: none
trainer:
  observation: [z_root, q_root, o_links:own, f_fingers:own, q_joints:own, qd_joints:own, a_proc:own, progress]   # grasp_hand_quick's without chwsc
