# grasp_hand_quick_align: config/reward/grasp_hand.yaml with the enforced edges from interior-normal
# alignment to the three grasp scores passing at 0.2 instead of alignment's 0.5. Measured on the
# two v8 best.pt checkpoints (128 evaluation episodes each, docs/training.md, v9): while a grasp
# succeeds, alignment is 0.35-0.45 at the median and above 0.5 in only 25-35 % of the steps (the
# closed fingers no longer all face the nearest face), so at 0.5 the grasp scores are rewarded
# mostly on the approach and hardly in the grasp itself; above 0.2 are 75-94 % of the success
# steps and 29-36 % of the failing late steps with the palm far (I(h) < 0.5). The milestone's
# own passing score (its pass rate, the non-enforced reading) stays 0.5.
# Tried in two 60-min runs: 0.70 and 0.46, within the seeds' spread of grasp_hand.yaml (docs/training.md, v9); kept as the record.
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
  - {from: interior_normal_alignment, to: finger_object_proximity,   type: enforced, passing_score: 0.2}
  - {from: interior_normal_alignment, to: object_finger_proximity,   type: enforced, passing_score: 0.2}
  - {from: interior_normal_alignment, to: encapsulation,             type: enforced, passing_score: 0.2}
  - {from: finger_object_proximity,   to: contact_fraction,          type: enforced}
  - {from: object_finger_proximity,   to: contact_fraction,          type: enforced}
  - {from: encapsulation,             to: contact_fraction,          type: enforced}
