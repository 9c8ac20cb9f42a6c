# grasp_hand_quick_palmgate: config/reward/grasp_hand.yaml with the three grasp scores gated by the
# palm alone. Each has one enforced edge, from hand-object proximity, with edge passing score 0.4
# (the palm point within ~4.6 cm of the surface); the alignment edges are removed, so alignment is
# a side milestone of the palm (its reward as before) and no longer opens the grasp rewards. The
# levels follow (SPEC §5): the grasp scores are level 2 (weight 4), contact fraction level 3 (9).
# Measured on the two v9 best.pt checkpoints (128 evaluation episodes each, bench/grasp_phase_scores.py
# --score hand_object_proximity, docs/training.md, v10): I(h) is above 0.4 in 95-99 % of the steps
# that meet the grasp criterion and in 21-33 % of the failing late steps with the palm far
# (I(h) < 0.5); alignment, the gate of grasp_hand.yaml, passes in 98 % of episodes whatever the
# palm does, so there the grasp rewards could grow from a reach of the fingers alone. v7
# (grasp_hand_palm.yaml) added the palm to the alignment gate instead (a sum) and was worse.
# Tried in two 60-min runs: 0.63 and 0.63, below grasp_hand.yaml's good run (docs/training.md, v10); kept as the record.
w: 2.0
alpha: 20.0
arm_length: 0.55
milestones:
  - {name: hand_object_proximity,     passing_score: 0.85}   # level 1
  - {name: interior_normal_alignment, passing_score: 0.50}   # 2
  - {name: finger_object_proximity,   passing_score: 0.70}   # 2
  - {name: object_finger_proximity,   passing_score: 0.50}   # 2
  - {name: encapsulation,             passing_score: 0.40}   # 2
  - {name: contact_fraction,          passing_score: 0.20}   # 3
edges:
  - {from: hand_object_proximity,     to: interior_normal_alignment, type: non_enforced}
  - {from: hand_object_proximity,     to: finger_object_proximity,   type: enforced, passing_score: 0.4}
  - {from: hand_object_proximity,     to: object_finger_proximity,   type: enforced, passing_score: 0.4}
  - {from: hand_object_proximity,     to: encapsulation,             type: enforced, passing_score: 0.4}
  - {from: finger_object_proximity,   to: contact_fraction,          type: enforced}
  - {from: object_finger_proximity,   to: contact_fraction,          type: enforced}
  - {from: encapsulation,             to: contact_fraction,          type: enforced}
