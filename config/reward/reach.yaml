# reach_quick: one dense milestone, the best hand's ISDF I(h) = exp(-alpha d) at the palm point
# (level 1, so the reward per step is I(h) itself). With reach_quick's alpha = 10 / m, passing 0.75
# means the palm point within 29 mm of the object's surface.
w: 2.0
alpha: 20.0
arm_length: 0.55
milestones:
  - {name: hand_object_proximity, passing_score: 0.75}
edges: []
