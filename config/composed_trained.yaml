# The composed run with the trained policies of models/ (launch/pipeline.launch trained:=true; the main job,
# scripts/demo.sh, uses it when both models are there). Sections are written over the private params
# of one node each, like a scenario file (docs/training.md); policy sections are named by
# policy_node's scenario_section. The ownership and switch rule: config/compositions/composed_trained.yaml.
name: composed_trained
sim:
  # The grasp policy's training placement (grasp_hand_quick): a 6 cm cube 8-15 cm outward of the
  # right palm of the supine body; the root is free, so that the body can rise after the grasp.
  object: {urdf: urdf/objects/cube_small.urdf, anchor: r_palm, distance: [0.08, 0.15], bearing: [-2.4, -0.75]}
  start: {supine: true, fix_root: false, joint_range_fraction: 0.2}
  min_state_subscribers: 7     # step 0 waits for feature_node, composer_node and the 5 policy nodes
features:
  representation: chwsc        # the grasp policy reads CHWSC(6); the stand-up policy reads none of it
  degree: 6
  reward_graph: config/reward/grasp.yaml
composer:
  composition: &composition config/compositions/composed_trained.yaml
  decoupling: config/decoupling_quick.yaml   # the grasp policy's training windows (start at step 40)
  decoupling_schedule: individual
grasp_hand:
  policy: grasp_hand
  composition: *composition
  mode: checkpoint
  checkpoint: models/grasp_hand_quick.pt
  episode_length: 200          # its `progress` input as in training (t / 200)
grasp_fingers:
  policy: grasp_fingers        # the same network; only its right-finger outputs are used
  composition: *composition
  mode: checkpoint
  checkpoint: models/grasp_hand_quick.pt
  episode_length: 200
standup_body:
  policy: standup_body
  composition: *composition
  mode: checkpoint
  checkpoint: models/standup_quick.pt
  episode_length: 400          # its training episodes (standup_quick)
grasp_rest:
  policy: grasp_rest
  composition: *composition
  mode: pose
rest_fingers:
  policy: rest_fingers
  composition: *composition
  mode: pose
