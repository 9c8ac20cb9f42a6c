# reach_quick: one dense milestone, the best hand's ISDF I(h) = exp(-alpha d) at the palm point
# (level 1, so the reward per step is I(h) itself). Passing 0.6: the palm point within ~25 mm.
w: 2.0
alpha: 20.0
arm_length: 0.55
milestones:
  - {name: hand_object_proximity, passing_score: 0.6}
edges: []
