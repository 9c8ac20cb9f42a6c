# grasp_hand_quick: the grasp part of config/reward/grasp.yaml (its levels 6..9 as 1..4) for a
# hand on a pinned body next to the object: reach, pre-grasp alignment, the three grasp scores
# (enforced on the pre-grasp), contact fraction.
w: 2.0
alpha: 20.0
arm_length: 0.55
milestones:
  - {name: hand_object_proximity,     passing_score: 0.85}   # level 1
  - {name: interior_normal_alignment, passing_score: 0.50}   # 2
  - {name: finger_object_proximity,   passing_score: 0.70}   # 3
  - {name: object_finger_proximity,   passing_score: 0.50}   # 3
  - {name: encapsulation,             passing_score: 0.40}   # 3
  - {name: contact_fraction,          passing_score: 0.20}   # 4
edges:
  - {from: hand_object_proximity,     to: interior_normal_alignment, type: non_enforced}
  - {from: interior_normal_alignment, to: finger_object_proximity,   type: enforced}
  - {from: interior_normal_alignment, to: object_finger_proximity,   type: enforced}
  - {from: interior_normal_alignment, to: encapsulation,             type: enforced}
  - {from: finger_object_proximity,   to: contact_fraction,          type: enforced}
  - {from: object_finger_proximity,   to: contact_fraction,          type: enforced}
  - {from: encapsulation,             to: contact_fraction,          type: enforced}
