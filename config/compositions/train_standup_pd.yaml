# Training composition of the PD stand-up trials: train_standup.yaml with the stand-up policy's
# actions as PD targets over each joint's range (action_mode pd_range, docs/control.md "Action
# modes"); the fingers' pose policy stays in torque.
policies:
  standup_body: {claims: [body], action_mode: pd_range}
  rest:         {claims: [others]}
initial: [standup_body, rest]
watchdog_steps: 20
hold_damping: 2.0
blend_steps: 0
rules: []
