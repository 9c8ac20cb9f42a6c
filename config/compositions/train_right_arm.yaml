# Training composition of reach_quick: the trained policy owns the right arm; a pose policy the rest.
policies:
  reach_arm: {claims: [r_shoulder_x, r_shoulder_y, r_shoulder_z, r_elbow, r_wrist_x, r_wrist_y, r_wrist_z]}
  rest:      {claims: [others]}
initial: [reach_arm, rest]
watchdog_steps: 20
hold_damping: 2.0
blend_steps: 0
rules: []
