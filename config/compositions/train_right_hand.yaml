# Training composition of grasp_hand_quick: the trained policy owns the right arm and the right
# hand's 20 finger joints (decoupling applies to them); a pose policy the rest.
policies:
  grasp_hand: {claims: [r_shoulder_x, r_shoulder_y, r_shoulder_z, r_elbow, r_wrist_x, r_wrist_y, r_wrist_z, right_fingers]}
  rest:       {claims: [others]}
initial: [grasp_hand, rest]
watchdog_steps: 20
hold_damping: 2.0
blend_steps: 0
rules: []
