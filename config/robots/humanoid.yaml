# humanoid_skills: the ONE source of dimensions for every humanoid variant (docs/method.md §1).
# src/tools/generate_urdf reads this file and writes urdf/humanoid_<variant>.urdf; the model library
# (RobotModel) reads it again for groups, finger segments, hand points and sensor sites, and checks
# that the URDF it loads agrees with it.
#
# Frames: standing zero pose, x forward, y left, z up. Every link frame sits at its parent joint and
# is aligned with the pelvis frame at zero joint angles. Units: m, kg, rad, N m, N m s/rad.
# Side-mirrored chains are written for the LEFT side; the right side mirrors y (positions and
# directions y -> -y, rotation axes (x, y, z) -> (-x, y, -z)), so a joint angle means the mirrored
# motion on both sides.
name: humanoid
height: 1.5           # m, approximate standing height (documentation; checked in the model test)
L_hand: 0.18          # m, characteristic hand length used by curvature matching (docs/method.md §4)
L_arm: 0.55           # m, arm length used by the head-object proximity milestone (docs/method.md §5)
root_link: pelvis
head_link: head
standing_pelvis_height: 0.88   # m, pelvis centre above ground in the zero pose

defaults:
  connector_mass: 0.2          # kg, intermediate link of a multi-DoF joint (e.g. hip_x -> hip_z)
  connector_radius: 0.04       # m, its inertia is that of a solid sphere of this radius
  min_inertia: 4.0e-5          # kg m^2, floor on each principal inertia (keeps light fingers stable at dt 0.005)
  # Armature: each joint adds effort / max_joint_acceleration (kg m^2) to its child link's inertia,
  # so that one 5 ms step of saturating torque moves a light link by at most ~0.02 rad past a stop.
  max_joint_acceleration: 1500   # rad/s^2
  body_damping: 0.5            # N m s/rad on actuated body joints
  finger_damping: 0.005        # N m s/rad on actuated finger joints
  passive_finger_damping: 0.005  # N m s/rad on the unactuated finger joints of passive32

# Rigid links of the body. Shapes: box {size, center}, sphere {radius, center},
# capsule {from, to, radius} (segment end points in the link frame).
links:
  pelvis:    {shape: capsule, from: [0, 0.08, 0], to: [0, -0.08, 0], radius: 0.08, mass: 6.5}
  torso:     {shape: capsule, from: [0, 0, 0.06], to: [0, 0, 0.26], radius: 0.1, mass: 11.0}
  head:      {shape: sphere, center: [0, 0, 0.09], radius: 0.09, mass: 4.0}
  upper_arm: {shape: capsule, from: [0, 0, -0.03], to: [0, 0, -0.23], radius: 0.04, mass: 1.6}
  forearm:   {shape: capsule, from: [0, 0, -0.03], to: [0, 0, -0.21], radius: 0.033, mass: 1.0}
  palm:      {shape: box, center: [0, 0, -0.055], size: [0.08, 0.025, 0.09], mass: 0.35}
  thigh:     {shape: capsule, from: [0, 0, -0.04], to: [0, 0, -0.33], radius: 0.055, mass: 5.0}
  shin:      {shape: capsule, from: [0, 0, -0.04], to: [0, 0, -0.33], radius: 0.045, mass: 2.8}
  foot:      {shape: box, center: [0.04, 0, -0.035], size: [0.2, 0.09, 0.05], mass: 0.9}

# Body joint chains in the fixed actuated-joint order (body joints 0..31). A chain of k joints between
# two links creates k-1 connector links. effort = torque limit tau_max.
chains:
  - {parent: pelvis, child: torso, origin: [0, 0, 0.08], mirror: false, joints: [
      {name: abdomen_x, axis: [1, 0, 0], lower: -0.6, upper: 0.6, effort: 150},
      {name: abdomen_y, axis: [0, 1, 0], lower: -0.8, upper: 1.2, effort: 150},
      {name: abdomen_z, axis: [0, 0, 1], lower: -0.8, upper: 0.8, effort: 100}]}
  - {parent: torso, child: head, origin: [0, 0, 0.36], mirror: false, joints: [
      {name: neck_x, axis: [1, 0, 0], lower: -0.6, upper: 0.6, effort: 30},
      {name: neck_y, axis: [0, 1, 0], lower: -0.8, upper: 0.8, effort: 30},
      {name: neck_z, axis: [0, 0, 1], lower: -1.2, upper: 1.2, effort: 30}]}
  - {parent: torso, child: upper_arm, origin: [0, 0.19, 0.30], mirror: true, joints: [
      {name: shoulder_x, axis: [1, 0, 0], lower: -0.5, upper: 2.8, effort: 60},
      {name: shoulder_y, axis: [0, 1, 0], lower: -2.8, upper: 1.0, effort: 60},
      {name: shoulder_z, axis: [0, 0, 1], lower: -1.4, upper: 1.4, effort: 40}]}
  - {parent: upper_arm, child: forearm, origin: [0, 0, -0.26], mirror: true, joints: [
      {name: elbow, axis: [0, -1, 0], lower: 0.0, upper: 2.5, effort: 40}]}
  - {parent: forearm, child: palm, origin: [0, 0, -0.24], mirror: true, joints: [
      {name: wrist_x, axis: [1, 0, 0], lower: -0.6, upper: 0.6, effort: 10},
      {name: wrist_y, axis: [0, 1, 0], lower: -1.2, upper: 1.2, effort: 10},
      {name: wrist_z, axis: [0, 0, 1], lower: -1.5, upper: 1.5, effort: 10}]}
  - {parent: pelvis, child: thigh, origin: [0, 0.09, -0.06], mirror: true, joints: [
      {name: hip_x, axis: [1, 0, 0], lower: -0.5, upper: 0.8, effort: 200},
      {name: hip_z, axis: [0, 0, 1], lower: -0.8, upper: 0.8, effort: 150},
      {name: hip_y, axis: [0, 1, 0], lower: -2.2, upper: 0.5, effort: 200}]}
  - {parent: thigh, child: shin, origin: [0, 0, -0.38], mirror: true, joints: [
      {name: knee, axis: [0, 1, 0], lower: 0.0, upper: 2.6, effort: 200}]}
  - {parent: shin, child: foot, origin: [0, 0, -0.38], mirror: true, joints: [
      {name: ankle_y, axis: [0, 1, 0], lower: -0.9, upper: 0.7, effort: 60},
      {name: ankle_x, axis: [1, 0, 0], lower: -0.4, upper: 0.4, effort: 40}]}

# Force-torque sensor sites (docs/method.md §7): the wrench of the joint between each link and its parent.
ft_sensors: [l_thigh, r_thigh, l_upper_arm, r_upper_arm]

# The hand (left side; the right hand mirrors it). Every finger joint's child link is one finger
# segment: a capsule from the joint along the finger direction. Its sample point f is the segment
# centre and its inward normal n_f the finger's palm-side direction, both in the segment's link frame.
hand:
  link: palm
  palm_point: [0.0, -0.0125, -0.055]    # h: centre of the palm face, palm link frame
  palm_normal: [0, -1, 0]               # palm-side direction of the left palm
  segment_radius: 0.008
  segment_mass: 0.02
  fingers:   # order = finger joint order (thumb, index, middle, ring, little; proximal to distal)
    - name: thumb
      base: [0.035, -0.012, -0.03]
      direction: [0.7071068, 0, -0.7071068]
      inward_normal: [-0.7071068, 0, -0.7071068]
      joints:
        - {name: cmc_abd,  axis: [-0.7071068, 0, -0.7071068], lower: -0.3, upper: 1.2, effort: 0.5, length: 0.02}
        - {name: cmc_flex, axis: [0, -1, 0], lower: -0.5, upper: 0.8, effort: 0.5, length: 0.04}
        - {name: mcp,      axis: [0, 1, 0], lower: -0.2, upper: 1.2, effort: 0.4, length: 0.03}
        - {name: ip,       axis: [0, 1, 0], lower: -0.2, upper: 1.4, effort: 0.3, length: 0.025}
    - name: index
      base: [0.03, 0, -0.1]
      direction: [0, 0, -1]
      inward_normal: [0, -1, 0]
      joints: &long_finger
        - {name: mcp_abd,  axis: [0, 1, 0], lower: -0.35, upper: 0.35, effort: 0.3, length: 0.012}
        - {name: mcp_flex, axis: [-1, 0, 0], lower: -0.3, upper: 1.6, effort: 0.5, length: 0.04}
        - {name: pip,      axis: [-1, 0, 0], lower: 0.0, upper: 1.8, effort: 0.3, length: 0.026}
        - {name: dip,      axis: [-1, 0, 0], lower: 0.0, upper: 1.4, effort: 0.2, length: 0.02}
    - {name: middle, base: [0.01, 0, -0.1], direction: [0, 0, -1], inward_normal: [0, -1, 0], joints: *long_finger}
    - {name: ring, base: [-0.01, 0, -0.1], direction: [0, 0, -1], inward_normal: [0, -1, 0], joints: *long_finger}
    - name: little
      base: [-0.03, 0, -0.1]
      direction: [0, 0, -1]
      inward_normal: [0, -1, 0]
      joints:
        - {name: mcp_abd,  axis: [0, 1, 0], lower: -0.35, upper: 0.35, effort: 0.3, length: 0.01}
        - {name: mcp_flex, axis: [-1, 0, 0], lower: -0.3, upper: 1.6, effort: 0.4, length: 0.032}
        - {name: pip,      axis: [-1, 0, 0], lower: 0.0, upper: 1.8, effort: 0.25, length: 0.02}
        - {name: dip,      axis: [-1, 0, 0], lower: 0.0, upper: 1.4, effort: 0.15, length: 0.016}

# PD-target actions (a policy whose composition entry says action_mode: pd_target; docs/control.md
# "Action modes"): the sim turns a target q* into torque = clamp(kp (q* - q) - kd qd, +-effort) every
# physics step. Gains scale with each joint's torque limit: kp = kp_per_effort x effort saturates at an
# error of 1 / kp_per_effort rad. pd_target: q* = q + action_scale x a; pd_range: q* spans [lower, upper].
# The damping is implicit (the hinge motor, docs/simulation.md "PD gains"): taken explicitly at the
# step's start, kd 0.1 x effort made abdomen_x, both hip_x and the fingers chatter between +-tau_max in
# a still stand (a 0.2 kg connector of a 3-joint chain feels the kd of both its joints).
# kp 2 x effort cannot hold the standing pose (two ankles give 240 N m/rad against m g h ~ 410 N m/rad):
# it falls in 3-4 s even with a converged solver; 5 x effort holds it.
pd:
  kp_per_effort: 5.0     # 1/rad
  kd_per_effort: 0.2     # s/rad
  action_scale: 0.5      # rad per action unit
  joints: {}             # per-joint overrides, e.g. {l_knee: {kp: 300, kd: 10, scale: 0.5}}

# Variants (docs/method.md §1), all generated from the dimensions above.
#   fingers: actuated | passive (joints present, effort 0, passive damping) | absent (rigid palm)
variants:
  full72:      {fingers: actuated, actuated_joints: 72}
  passive32:   {fingers: passive,  actuated_joints: 32}
  nofingers32: {fingers: absent,   actuated_joints: 32}
