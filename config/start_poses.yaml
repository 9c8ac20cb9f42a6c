# Start postures of the start-state mix (sim.start.mix: {NAME: weight, ...}; docs/training.md,
# "Stand-up aids"). root_pitch: rad about world y (-pi/2: on the back, +pi/2: face down, 0: upright);
# joints: rad by name (the others at neutral). Each start perturbs the posture, every angle uniform
# within a share of its range around the posture (joint_range_fraction here, else the scenario's
# start.joint_range_fraction, 0.3), and drops the body 2 mm above the ground, where it settles.
# The postures on their feet or knees take less noise: at 0.3 of each range (hip_y +-0.4 rad, knees
# bent up to 0.39 rad, ankles +-0.24 rad) a standing start is already falling at its first step.
# Sign conventions of humanoid.yaml: hip_y < 0 swings the thigh forward, knee > 0 bends it,
# ankle_y > 0 points the toes down.
supine: {root_pitch: -1.5708}
prone: {root_pitch: 1.5708}
kneel:                        # on both knees, thighs near vertical, shins on the ground
  root_pitch: 0.0
  joint_range_fraction: 0.1
  joints: {l_hip_y: -0.2, r_hip_y: -0.2, l_knee: 1.7, r_knee: 1.7, l_ankle_y: 0.7, r_ankle_y: 0.7}
half_kneel:                   # the left foot planted in front (thigh level, shin upright), the right knee down
  root_pitch: 0.0
  joint_range_fraction: 0.1
  joints: {l_hip_y: -1.5, l_knee: 1.5, l_ankle_y: 0.0, r_hip_y: -0.2, r_knee: 1.7, r_ankle_y: 0.7}
crouch:                       # a deep squat on both feet, the trunk leaning forward
  root_pitch: 0.5
  joint_range_fraction: 0.1
  joints: {l_hip_y: -1.9, r_hip_y: -1.9, l_knee: 2.2, r_knee: 2.2, l_ankle_y: -0.6, r_ankle_y: -0.6, abdomen_y: 0.3}
stand: {root_pitch: 0.0, joint_range_fraction: 0.05}   # upright, joints at neutral
# Feet-first rungs between lying and standing (docs/experiments.md, standup_full72_d1 and d2; the
# foot lies flat when root_pitch + hip_y + knee + ankle_y is about 0):
squat_shallow:                # knees bent 0.9 rad, the hips over the heels (passes `stand` as it starts)
  root_pitch: 0.15
  joint_range_fraction: 0.1
  joints: {l_hip_y: -0.5, r_hip_y: -0.5, l_knee: 0.9, r_knee: 0.9, l_ankle_y: -0.55, r_ankle_y: -0.55}
squat_mid:                    # knees bent 1.6 rad, the hips over the ankles
  root_pitch: 0.3
  joint_range_fraction: 0.1
  joints: {l_hip_y: -1.1, r_hip_y: -1.1, l_knee: 1.6, r_knee: 1.6, l_ankle_y: -0.8, r_ankle_y: -0.8}
sit:                          # on the seat, knees up, feet flat near it, the pelvis reclined and the trunk bent forward
  root_pitch: -0.5            # (held at this posture it sits: pelvis origin 0.25 m, torso within 30 deg of upright)
  joint_range_fraction: 0.1
  joints: {l_hip_y: -2.0, r_hip_y: -2.0, l_knee: 2.5, r_knee: 2.5, l_ankle_y: 0.0, r_ankle_y: 0.0, abdomen_y: 0.8}
