# grasp_hand_quick_palm: config/reward/grasp_hand.yaml with the palm's distance in the gate of the
# three grasp scores. Each of them also has an enforced edge from hand-object proximity (edge
# passing score 0.3, i.e. the palm point within ~6 cm of the surface), so its gate is
# (alignment - 0.5) + (I(h) - 0.3), both clipped at 0 (SPEC §5 sums a node's incoming edges). The
# levels are unchanged (the longest path to a grasp score still runs through alignment). Without
# it a policy can earn the grasp rewards by reaching with its fingers alone, the palm 5 cm or more
# from the object (alignment passes whatever the palm does; docs/training.md, v7).
# Tried in two 60-min runs: below grasp_hand.yaml (docs/training.md, v7); kept as the record.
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
  - {from: hand_object_proximity,     to: finger_object_proximity,   type: enforced, passing_score: 0.3}
  - {from: hand_object_proximity,     to: object_finger_proximity,   type: enforced, passing_score: 0.3}
  - {from: hand_object_proximity,     to: encapsulation,             type: enforced, passing_score: 0.3}
  - {from: finger_object_proximity,   to: contact_fraction,          type: enforced}
  - {from: object_finger_proximity,   to: contact_fraction,          type: enforced}
  - {from: encapsulation,             to: contact_fraction,          type: enforced}
