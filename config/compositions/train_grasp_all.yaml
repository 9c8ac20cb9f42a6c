# Training composition of the paper's grasp experiments: the grasp policy owns all 72 joints (no
# switch while it trains); `rest` claims what is left, nothing here, and stays idle.
policies:
  grasp_all: {claims: [all]}
  rest:      {claims: [others]}
initial: [grasp_all, rest]
watchdog_steps: 20
hold_damping: 2.0
blend_steps: 0
rules: []
