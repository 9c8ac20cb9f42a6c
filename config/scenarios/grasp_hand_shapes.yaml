# Scenario grasp_hand_shapes: grasp_hand_quick over three objects at once, one sim worker each (the 6 cm cube, the 12 cm sphere, the torus; 22 envs per worker, 66 per tick), so that the policy has to grasp shapes it must tell apart; the unseen objects (cylinder, polyhedra) test what carries over. The ablation grasp_hand_shapes_none drops CHWSC (docs/training.md, Several objects).
# Train: roslaunch humanoid_skills train.launch scenario:=grasp_hand_shapes objects:=cube_small,sphere,torus   (or: make train SCENARIO=grasp_hand_shapes OBJECTS=cube_small,sphere,torus)
# Evaluate per object: roslaunch humanoid_skills evaluate.launch scenario:=grasp_hand_shapes checkpoint:=<run>/best.pt object:=sphere
# Written over its base (base: below): only what differs from it (docs/training.md, Scenarios).
name: grasp_hand_shapes
base: config/scenarios/grasp_hand_quick.yaml
sim:
  num_envs: 22                 # per worker: 3 x 22 = 66 envs per tick, near grasp_hand_quick's 64
trainer:
  worker_objects: [cube_small, sphere, torus]   # one sim worker per object, in this order (train.launch objects:=); trainer_node refuses other workers
