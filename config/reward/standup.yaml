# The stand-up reward graph (docs/method.md §5: roll over -> kneel -> stand -> walk).
w: 2.0
standing_head_height: 1.32   # m, head link origin when standing (pelvis 0.88 m + 0.44 m)
kneel_pelvis_height: 0.45    # m, pelvis height when kneeling upright
foot_ground_height: 0.15     # m, an ankle (foot origin) at most this high is on the ground (0.06 standing)
knee_clear_height: 0.15      # m, knees (shin origins) above this are off the ground (0.44 standing)
walk_speed: 0.5              # m/s forward target
heading: [1.0, 0.0]          # walking direction in the ground plane (world)
milestones:
  - {name: rolled_over, passing_score: 0.75}   # prone: anterior axis of the root points down
  - {name: kneel,       passing_score: 0.60}
  - {name: stand,       passing_score: 0.80}   # head above 0.85 x standing height, torso upright, both feet down, knees up
  - {name: walk,        passing_score: 0.50}   # forward speed toward the heading, times stand
edges:
  - {from: rolled_over, to: kneel, type: non_enforced}
  - {from: kneel,       to: stand, type: non_enforced}
  - {from: stand,       to: walk,  type: enforced}     # keep standing while walking
