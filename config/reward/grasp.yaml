# The grasp reward graph (docs/method.md §5; paper Table "Reward functions", levels 1..9).
# Milestones: name (see src/reward/milestones.cpp for the expressions) and passing score; an
# edge's passing score defaults to its parent's. Edge types: enforced (A = r_i,t - p) keeps the
# prerequisite required; non_enforced (A = max over the episode of r_i - p) keeps it once reached.
w: 2.0                  # level multiplier L^w
alpha: 20.0             # head-object proximity: exp(-alpha (|o_object - o_head| - L_arm)^2)
arm_length: 0.55        # L_arm, m
milestones:
  - {name: roll_over_halfway,         passing_score: 0.85}   # level 1
  - {name: rolled_over,               passing_score: 0.75}   # 2
  - {name: head_up,                   passing_score: 0.75}   # 3
  - {name: head_object_alignment,     passing_score: 0.75}   # 4
  - {name: head_object_proximity,     passing_score: 0.75}   # 5
  - {name: hand_object_proximity,     passing_score: 0.85}   # 6
  - {name: interior_normal_alignment, passing_score: 0.50}   # 7
  - {name: finger_object_proximity,   passing_score: 0.70}   # 8
  - {name: object_finger_proximity,   passing_score: 0.50}   # 8
  - {name: encapsulation,             passing_score: 0.40}   # 8
  - {name: contact_fraction,          passing_score: 0.20}   # 9
edges:
  - {from: roll_over_halfway,     to: rolled_over,               type: non_enforced}
  - {from: rolled_over,           to: head_up,                   type: non_enforced}
  - {from: head_up,               to: head_object_alignment,     type: non_enforced}
  - {from: head_object_alignment, to: head_object_proximity,     type: non_enforced}
  - {from: head_object_proximity, to: hand_object_proximity,     type: non_enforced}
  - {from: hand_object_proximity, to: interior_normal_alignment, type: non_enforced}
  # The pre-grasp must be held during the grasp (dashed arrows in the paper's figure).
  - {from: interior_normal_alignment, to: finger_object_proximity, type: enforced}
  - {from: interior_normal_alignment, to: object_finger_proximity, type: enforced}
  - {from: interior_normal_alignment, to: encapsulation,           type: enforced}
  - {from: finger_object_proximity,   to: contact_fraction,        type: enforced}
  - {from: object_finger_proximity,   to: contact_fraction,        type: enforced}
  - {from: encapsulation,             to: contact_fraction,        type: enforced}
