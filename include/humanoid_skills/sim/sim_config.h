#pragma once
/// SimConfig: every parameter of the simulation (config/sim.yaml), validated in one place.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <cmath>
#include <string>
#include <vector>

namespace humanoid_skills::sim {

struct ContactConfig {
  /// m, overlap ODE leaves uncorrected (bodies rest this far inside each other). PhysX's rest
  /// offset 0 (docs/method.md §2) maps to a small layer that keeps resting contacts from chattering.
  double surface_layer = 0.0005;
  /// m, PhysX's contact offset (docs/method.md §2): contacts are generated this far before two bodies touch,
  /// so a fast finger stops at the surface instead of entering it. ODE finds contacts only where
  /// geoms overlap, so spheres and capsules (exactly) are inflated by it for collision and each
  /// contact is then a speculative one (normal velocity >= -gap / dt) until the gap closes.
  double contact_offset = 0.01;
  double max_correcting_vel = 5.0;   ///< m/s, ODE contact_max_correcting_vel (depenetration speed cap)
  double bounce = 0.0;               ///< restitution in [0, 1]
  double bounce_velocity = 0.5;      ///< m/s, below this no bounce (bounce threshold)
  double friction = 1.0;             ///< Coulomb coefficient before randomization
  double stiffness = 2.0e6;          ///< N/m per contact point; soft ERP/CFM follow at dt (contactErpCfm)
  double damping = 2.0e3;            ///< N s/m per contact point
  int max_contacts = 8;              ///< contact points per geom pair
  /// A capsule on a box gets a point at each end of its segment too (ODE's collider gives one).
  bool capsule_box_end_points = true;
};

/// Domain randomization (docs/method.md §2). The paper writes N(mean, variance): std = sqrt(variance).
struct RandomizationConfig {
  bool enabled = true;
  double observation_noise_variance = 0.001;  ///< per step, added to joint position/velocity
  double action_noise_variance = 0.0075;      ///< per step, in action units (x tau_max)
  double gravity_variance = 0.175;            ///< per episode, per axis, m/s^2
  double mass_scale_min = 0.75, mass_scale_max = 1.25;          ///< per episode, per link
  double friction_scale_min = 0.85, friction_scale_max = 1.15;  ///< per episode, per env
  double damping_scale_min = 0.8, damping_scale_max = 1.2;      ///< per episode, per joint
  double joint_limit_variance = 0.005;        ///< per episode, per limit, rad
};

/// A start posture of the start-state mix (docs/training.md "Stand-up aids"): the root pitched by
/// `root_pitch` (rad about world y: -pi/2 supine, +pi/2 prone, 0 upright) and these joint angles
/// (rad, by joint name; the others at neutral), perturbed by joint_range_fraction like any start.
/// The start-mix entry that draws states the env itself reached in earlier episodes (a reverse
/// curriculum's starts, docs/training.md "Stand-up aids") instead of a posture of the poses file.
inline constexpr const char* kOwnStartPose = "own";

struct StartPose {
  std::string name;
  double weight = 0;                 ///< share of the episodes that start in it (normalised over the mix)
  double root_pitch = 0;
  std::vector<std::pair<std::string, double>> joints;
  /// The start's joint noise for this posture (start_poses.yaml key `joint_range_fraction`): each
  /// angle uniform within this share of its range around the posture; < 0: start.joint_range_fraction.
  double joint_range_fraction = -1;
};

/// An upward assist force on one link while it is upright (HoST's pulling force): F = fraction x
/// robot weight, applied where the link's z axis has a world-z component >= upright_cos. `fraction`
/// is the start value; sim_node's set_assist service changes it at a step boundary (the trainer's
/// curriculum). 0: off (evaluation, the paper's rows).
struct AssistConfig {
  std::string link = "torso";
  double fraction = 0.0;
  double upright_cos = 0.5;
};

struct SimConfig {
  int num_envs = 8;
  int num_threads = 2;
  int thread_spin_us = 200;           ///< pool threads poll this long for the next step before sleeping
  bool fixed_chunks = false;          ///< one fixed chunk of envs per pool thread (benchmarks only)
  std::uint64_t seed = 1;             ///< env i draws from seed + i
  double dt = 0.005;                  ///< s
  int solver_iterations = 4;          ///< QuickStep iterations
  /// Adaptive solver work: an env whose deepest contact overlap (of the state it steps from)
  /// exceeds deep_contact_depth takes deep_contact_iterations for that step (0: off). Keeps
  /// squeezed and impacting contacts within millimetres at little cost where nothing presses.
  int deep_contact_iterations = 32;
  double deep_contact_depth = 0.002;  ///< m
  /// Also take deep_contact_iterations for a step in which a speculative contact is predicted to
  /// close (an impact); false leaves impacts to the step refinement.
  bool deep_contact_on_impact = false;
  double solver_sor = 1.3;            ///< QuickStep successive over-relaxation factor (ODE's default 1.3)
  int substeps = 1;                   ///< physics steps of dt / substeps per control step dt
  /// Step refinement: a physics step after which a contact overlaps deeper than refine_depth is
  /// undone (every body of the env restored) and taken again as refine_substeps steps of h / n
  /// with deep_contact_iterations (0: off). Bounds single-step impacts where they happen.
  double refine_depth = 0.004;        ///< m
  int refine_substeps = 4;
  int episode_length = 3000;          ///< steps; an env resets itself after this many (0: never)
  /// A training aid: env e's first episode starts with its clock at e x episode_length / num_envs,
  /// so it ends that much early and the envs' episodes stay spread over the episode instead of
  /// starting and ending together (one rollout then holds every phase of an episode). Ignored with
  /// training_aids false (evaluation) and with episode_length 0.
  bool stagger_episodes = false;
  double erp = 0.2, cfm = 1e-5;       ///< world ERP and CFM
  double stop_erp = 0.2, stop_cfm = 1e-5;  ///< joint-limit ERP and CFM (stiff stops)
  Eigen::Vector3d gravity{0, 0, -9.81};
  std::string robot_urdf = "urdf/humanoid_full72.urdf";  ///< relative to the package root
  std::string robot_yaml = "config/robots/humanoid.yaml";   ///< empty: plain URDF (fixtures)
  std::string robot_variant;          ///< empty: from the URDF robot name
  std::string object_urdf = "urdf/objects/cube.urdf";      ///< empty: no object
  double object_distance_min = 0.6, object_distance_max = 1.0;  ///< m from the anchor's ground projection
  double object_bearing_min = -M_PI, object_bearing_max = M_PI;  ///< rad, world yaw of the anchor -> object line
  std::string object_anchor = "pelvis";  ///< robot link the object is placed around (e.g. r_palm)
  bool ground = true;
  bool supine_start = true;           ///< lie on the back (floating base only)
  bool fix_root = false;              ///< pin the root link to the world where it starts (arm-only presets)
  double joint_range_fraction = 0.3;  ///< start angles: uniform, this share of the range
  /// Non-empty: each episode starts in one of these postures, drawn by weight (supine_start is then
  /// unused); the postures are the named entries of start_poses_file.
  std::vector<StartPose> start_mix;
  /// Which reached states the `own` entry keeps: the root link's origin at least own_min_height m
  /// above the ground and its z axis within acos(own_upright_cos) of vertical (0 and -1: any state).
  double own_min_height = 0.0;
  double own_upright_cos = -1.0;
  std::string start_poses_file = "config/start_poses.yaml";  ///< relative to the package root
  AssistConfig assist;
  /// Torque-limit scale (the strength curriculum, docs/training.md "Stand-up aids"): every joint's
  /// command and limit are this many times the robot YAML's; the trainer lowers it via set_strength.
  double strength = 1.0;
  /// The share of the domain randomization withheld (the calm curriculum, docs/training.md "Stand-up
  /// aids"): every randomized quantity's spread around its nominal value x (1 - calm), the episode's
  /// draws (masses, friction, damping, joint limits, gravity) at its reset and the per-step noises at
  /// once; 1: nominal physics, 0: all of it. The trainer lowers it via set_calm.
  double calm = 0.0;
  /// false (evaluate.launch): the training aids are off whatever the scenario says: every episode
  /// starts as start.supine says (no start_mix), the assist force is 0, the strength 1 and the calm 0
  /// (set_assist, set_strength and set_calm refuse other values).
  bool training_aids = true;
  /// Non-empty: only these joints (names or groups: all, body, fingers, left_fingers,
  /// right_fingers) move. A link with none of them between it and the root is frozen: a
  /// kinematic body that stays where the episode starts, its joint out of the solver, its
  /// contacts with the ground skipped. Needs fix_root (or a fixed base).
  std::vector<std::string> moving_joints;
  double joint_stiffness = 0.0;       ///< N m/rad toward the neutral pose (before randomization)
  double hold_damping = 1.0;          ///< N m s/rad added while an env holds (no valid command)
  double max_position = 100.0;        ///< m; beyond: reset, flagged out of bounds
  double max_linear_velocity = 50.0;  ///< m/s
  double max_angular_velocity = 400.0;  ///< rad/s
  ContactConfig contact;
  RandomizationConfig randomization;

  /// s, the length of one physics (sub)step: dt / substeps.
  double physicsStep() const { return dt / substeps; }
  /// Reads a config node (missing keys keep their defaults) and validates it. A key that is neither
  /// SimConfig's nor in `other_keys` (what the node reads beside it, e.g. sim_node's runner params)
  /// is refused with the nearest known key named. Throws ConfigError naming `where.key` and the fix.
  static SimConfig fromYaml(const YAML::Node& node, const std::string& where,
                            const std::vector<std::string>& other_keys = {});
  /// The config as fromYaml reads it (every key, start.mix without its postures' contents): a
  /// run can keep what it ran, and a test checks that config/sim.yaml states exactly the defaults.
  YAML::Node toYaml() const;
  /// The top-level keys fromYaml reads.
  static const std::vector<std::string>& keys();
  /// The keys sim_node reads beside them from the same params (ros_bridge::SimRunnerParams and the
  /// scenario plumbing), listed here so that a ROS-free test can check config/sim.yaml whole.
  static const std::vector<std::string>& runnerKeys();
  /// Throws ConfigError on an out-of-range value.
  void validate(const std::string& where) const;
};

/// Fills each posture of `mix` (names and weights from start.mix) from the postures file (YAML:
/// NAME: {root_pitch, joints: {joint: rad}}). Throws ConfigError naming the file and the postures
/// it has for a name it lacks.
void loadStartPoses(const std::string& file, std::vector<StartPose>& mix);

}  // namespace humanoid_skills::sim
