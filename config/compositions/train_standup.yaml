# Training composition of the stand-up experiments: the stand-up policy owns the 32 body joints,
# a pose policy keeps the fingers in a light grip (none on the finger-less variants).
policies:
  standup_body: {claims: [body]}
  rest:         {claims: [others]}
initial: [standup_body, rest]
watchdog_steps: 20
hold_damping: 2.0
blend_steps: 0
rules: []
