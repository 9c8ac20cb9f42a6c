# The stand-up reward graph of standup_full72 / passive32 / nofingers32 (docs/method.md §5 and
# docs/training.md "Stand-up aids"): standup.yaml with what the stand-up trials on this machine
# needed (docs/experiments.md, the standup_pd50 and standup_full72 rows):
# - a tall kneel after the kneel: `kneel` passes on all fours (the first posture a body gets to
#   from prone), `tall_kneel` only with the torso upright and the thighs near vertical (a sit or
#   all fours does not pass it), so the way up is paid step by step;
# - level multipliers L^3 (w 3): kneel 8, tall kneel 27, stand 64, walk 125 against 1 for lying prone;
# - the tall_kneel -> stand edge opens at a score of 0.3 (the milestone itself passes at 0.6), so
#   the stand reward's gate max(tall_kneel) - 0.3 is about 0.6 from a good kneel;
# - a second way into the stand: the root `head_up` and the edge head_up -> stand opening at 0.6, so
#   that a rise which never kneels tall (from a crouch, a squat or a sit, feet first) is paid too;
#   with tall_kneel -> stand alone a crouch start's stand term was gated to 0, and only the walk
#   term (125 x (stand - 0.8) x walk) paid its standing (docs/experiments.md, standup_full72_d1).
w: 3.0
standing_head_height: 1.32   # m, head link origin when standing (pelvis 0.88 m + 0.44 m)
kneel_pelvis_height: 0.45    # m, pelvis height when kneeling upright
foot_ground_height: 0.15     # m, an ankle (foot origin) at most this high is on the ground (0.06 standing)
knee_clear_height: 0.15      # m, knees (shin origins) above this are off the ground (0.44 standing)
walk_speed: 0.5              # m/s forward target
heading: [1.0, 0.0]          # walking direction in the ground plane (world)
milestones:
  - {name: head_up,     passing_score: 0.90}   # the head's superior axis up (root)
  - {name: rolled_over, passing_score: 0.75}   # prone: anterior axis of the root points down
  - {name: kneel,       passing_score: 0.60}   # pelvis at kneeling height, knees down (all fours too)
  - {name: tall_kneel,  passing_score: 0.60}   # ... and the torso and thighs upright
  - {name: stand,       passing_score: 0.80}   # head above 0.85 x standing height, torso upright, both feet down, knees up
  - {name: walk,        passing_score: 0.50}   # forward speed toward the heading, times stand
edges:
  - {from: rolled_over, to: kneel,      type: non_enforced}
  - {from: kneel,       to: tall_kneel, type: non_enforced}
  - {from: tall_kneel,  to: stand,      type: non_enforced, passing_score: 0.30}
  - {from: head_up,     to: stand,      type: non_enforced, passing_score: 0.60}
  - {from: stand,       to: walk,       type: enforced}     # keep standing while walking
