# sim_node parameters (loaded into the node's private namespace by launch/sim.launch).
# Every key is optional; the values here are the defaults of SimConfig / SimRunnerParams, stated for
# reference (the structs hold them; test_sim Config.TheShippedSimYamlStatesExactlyTheDefaults fails
# when this file and SimConfig differ). Override in a scenario, not here.
# Units: s, m, kg, rad, N m. Paths are relative to the package root.

# --- batch and solver (docs/method.md §2) ---
num_envs: 8              # envs stepped per BatchState
num_threads: 2           # worker threads of the env thread pool (incl. the sim loop thread)
thread_spin_us: 200      # us pool threads poll for the next step before sleeping (raw stepping
                         # wants ~1000; in lock-step the wait is for other nodes, so keep it short)
fixed_chunks: false      # true: each pool thread steps one fixed block of num_envs / num_threads envs
                         # (the earlier scheme; false hands out blocks of ~num_envs / (16 threads)
                         # from a shared counter, so a thread that wakes late or draws slow envs
                         # takes fewer; bench/sim_throughput compares the two)
seed: 1                  # env i draws from seed + i: same seed and config -> identical trajectories
dt: 0.005                # s, physics step = control step
solver_iterations: 4     # ODE QuickStep iterations (paper: 4 position iterations)
deep_contact_iterations: 32  # ... this many instead for an env stepping from a state whose deepest contact
deep_contact_depth: 0.002    # m overlap exceeds this, or with an impact due in the step (0 iterations: off;
                             # docs/simulation.md "Contacts": 4 iterations let squeezed fingers sink 2-4 cm)
deep_contact_on_impact: false # also for a step with a predicted impact (false: left to the refinement below)
solver_sor: 1.3          # QuickStep over-relaxation (ODE's default)
refine_depth: 0.004          # m: a step after which a contact overlaps deeper is undone and taken again as
refine_substeps: 4           # this many steps of dt / n with the deep iterations (0 depth: off; docs/simulation.md)
substeps: 1              # physics steps of dt / substeps per control step
episode_length: 3000     # steps (15 s); an env resets itself at the end (0: never)
stagger_episodes: false  # a training aid: env e's first episode starts at step e x episode_length / num_envs
                         # (episodes spread over the rollouts instead of all envs resetting together)
erp: 0.2                 # world error reduction parameter
cfm: 1.0e-5              # world constraint force mixing
gravity: [0.0, 0.0, -9.81]
ground: true

robot:
  urdf: urdf/humanoid_full72.urdf      # or humanoid_passive32.urdf, humanoid_nofingers32.urdf
  yaml: config/robots/humanoid.yaml    # the description the URDF was generated from (checked)
  variant: ""                          # empty: taken from the URDF robot name
object:
  urdf: urdf/objects/cube.urdf         # any of urdf/objects/*.urdf; "" for no object
  distance: [0.6, 1.0]                 # m from the anchor link's ground projection ...
  bearing: [-3.141592653589793, 3.141592653589793]   # ... at a uniformly random world yaw in this range (rad)
  anchor: pelvis                       # link the object is placed around (r_palm: next to the right hand)

start:
  supine: true                # lie on the back at episode start
  fix_root: false             # pin the root link to the world where it starts (arm/hand-only presets)
  moving_joints: []           # non-empty: only these joints move (names or groups: all, body, fingers,
                              # left_fingers, right_fingers); links with none of them between them and
                              # the root are frozen where the episode starts (kinematic, out of the
                              # solver, no ground contact). Needs fix_root. Empty: every joint moves
  joint_range_fraction: 0.3   # start angles uniform within this share of each joint range around neutral
  # mix: {supine: 0.5, kneel: 0.5}   # a training aid: each episode's posture drawn by weight (unset: supine as above)
  poses_file: config/start_poses.yaml   # the postures mix names
  own_min_height: 0.0         # the mix entry `own` keeps only reached states with the root this high (m; 0: any)
  own_upright_cos: -1.0       # ... and the root's z axis within acos(this) of vertical (-1: any)

# Training aids (docs/training.md "Stand-up aids"); evaluate.launch sets training_aids: false.
training_aids: true
strength: 1.0                 # torque-limit scale: commands and limits x this (the strength curriculum sets it, set_strength)
calm: 0.0                     # share of the domain randomization withheld (the calm curriculum sets it, set_calm; docs/training.md)
assist:                       # an upward force of fraction x body weight on `link` while it is upright
  link: torso
  fraction: 0.0               # the start value (0: off); the trainer's assist curriculum sets it (set_assist)
  upright_cos: 0.5            # applied while the link's z axis has a world-z component >= this

joint:
  stiffness: 0.0       # N m/rad spring toward the neutral pose (randomized with damping)
  hold_damping: 1.0    # hold (no valid command): joints brake toward zero velocity with up to this x tau_max
  stop_erp: 0.2        # joint-limit stops
  stop_cfm: 1.0e-5

contact:                     # docs/simulation.md "Contacts": why these values, and what they measure
  contact_offset: 0.01       # m, contacts start this far before bodies touch (PhysX contact offset; spheres and capsules)
  surface_layer: 0.0005      # m, overlap left uncorrected: bodies rest ~0.5 mm inside each other (PhysX rest offset 0)
  max_correcting_vel: 5.0    # m/s, cap on the speed at which ODE pushes overlapping bodies apart (0.2 let fingers sink cm deep)
  bounce: 0.0                # restitution
  bounce_velocity: 0.5       # m/s (paper: bounce threshold)
  friction: 1.0
  stiffness: 2.0e6           # N/m per contact point (spring) ...
  damping: 2.0e3             # N s/m per contact point (damper); soft ERP 0.83 / CFM 8.3e-5 at dt 0.005
  max_contacts: 8            # contact points per geom pair (box on plane 4, capsule on plane 2)
  capsule_box_end_points: true   # a capsule on a box also gets a point at each segment end (ODE's collider gives 1)

bounds:                      # beyond these an env is reset and flagged out of bounds
  position: 100.0            # m
  linear_velocity: 50.0      # m/s
  angular_velocity: 400.0    # rad/s

randomization:               # docs/method.md §2; the paper's N(mean, variance): std = sqrt(variance)
  enabled: true
  observation_noise_variance: 0.001    # per step, on published joint position and velocity
  action_noise_variance: 0.0075        # per step, in action units (times tau_max)
  gravity_variance: 0.175              # per episode, per axis
  mass_scale: [0.75, 1.25]             # per episode, per link and the object
  friction_scale: [0.85, 1.15]         # per episode, per env
  damping_stiffness_scale: [0.8, 1.2]  # per episode, per joint
  joint_limit_variance: 0.005          # per episode, per stop

# --- node (sim_node / SimNodelet) ---
mode: lockstep             # lockstep: wait for the BatchCommand of each step; free_run: timer
lockstep_timeout: 1.0      # s; then hold with damping, warn, and step on
startup_wait: 5.0          # lockstep: s to wait for a state subscriber and a command publisher before state 0
min_state_subscribers: 1   # lockstep: ... and this many subscribers of state + state_joints (train.launch: features, composer, pose policy, trainer)
real_time_factor: 1.0      # free_run: sim time / wall time; 0 = as fast as possible
max_steps: 0               # stop after this many steps (and shut the node down); 0 = run forever
tf_env: 0                  # env published as TF, joint_states and robot_description for RViz
tf_rate: 30.0              # Hz (wall clock); 0 = off
world_frame: world
summary_csv: ""            # progress rows (env-steps/s, pelvis height, counters, shares of wall time waiting for the command / stepping / publishing); written as .partial, renamed at exit
report_period: 5.0         # s between console progress lines
