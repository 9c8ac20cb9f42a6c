# Training composition of the stand-up scenarios: the stand-up policy's actions are PD targets
# around the neutral (standing) pose (action_mode pd_pose, docs/control.md "Action modes": a = 0
# holds the joint at 0 rad, a = +-1 reaches its limits), so the untrained policy stands straight
# instead of folding into the middle of every range as pd_range does; the fingers' pose policy
# stays in torque.
policies:
  standup_body: {claims: [body], action_mode: pd_pose}
  rest:         {claims: [others]}
initial: [standup_body, rest]
watchdog_steps: 20
hold_damping: 2.0
blend_steps: 0
rules: []
