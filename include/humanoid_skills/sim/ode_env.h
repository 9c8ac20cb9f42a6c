#pragma once
/// OdeEnv: one simulated env (robot + optional object + ground) in its own ODE world, space and
/// contact group (docs/method.md §9, rule 8). The RobotModel is shared and immutable; everything mutable lives
/// here.
#include <ode/ode.h>

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "humanoid_skills/model/robot_model.h"
#include "humanoid_skills/sim/batch_state.h"
#include "humanoid_skills/sim/contact_model.h"
#include "humanoid_skills/sim/fast_normal.h"
#include "humanoid_skills/sim/sim_config.h"

namespace humanoid_skills::sim {

class OdeEnv {
 public:
  /// `object` may be null (no object). Throws ConfigError on geometry ODE cannot build.
  OdeEnv(const model::RobotModel& robot, const model::RobotModel* object, const SimConfig& config,
         std::uint64_t seed);
  ~OdeEnv();
  OdeEnv(const OdeEnv&) = delete;
  OdeEnv& operator=(const OdeEnv&) = delete;

  /// Starts a new episode: randomization drawn, supine start with random joint angles, object at
  /// a random bearing. The next written state carries episode_start = 1 and `reason`.
  void reset(ResetReason reason);
  /// One physics step. `effort` holds one torque per actuated joint (N m), or is null to hold
  /// (joints brake toward zero velocity). Torques are clamped to the joint limits. Where `pd_mask`
  /// (per actuated joint, or null) is 1, the joint instead follows the PD target `pd_target` (rad):
  /// every physics step (substeps and refined steps included) it gets clamp(kp (q* - q) - kd qd +
  /// action noise, +-tau_max), kp and kd from the robot model (robot YAML `pd:`).
  void step(const double* effort, const double* pd_target = nullptr, const std::uint8_t* pd_mask = nullptr);
  /// Checks the state: returns None, NonFinite or OutOfBounds.
  ResetReason checkState() const;
  /// Writes this env's row of every array of `out`.
  void writeState(BatchStateData& out, int env) ;

  int episodeStep() const { return episode_step_; }
  /// Moves the current episode's clock (the next written state carries it): EnvBatch's
  /// stagger_episodes starts env e's first episode part-way through.
  void setEpisodeStep(int step) { episode_step_ = step; }
  /// The assist force's fraction of the robot's weight from the next step on (AssistConfig).
  void setAssistFraction(double fraction) { assist_fraction_ = fraction; }
  double assistFraction() const { return assist_fraction_; }
  /// The torque-limit scale from the next step on (SimConfig::strength): the applied torque of every
  /// joint is this many times what the command gives at the robot's own limits.
  void setStrength(double scale) { strength_ = scale; }
  /// The share of the domain randomization withheld (SimConfig::calm): the per-step noises at once,
  /// the episode's draws from its next reset.
  void setCalm(double calm) { calm_ = calm; }
  double strength() const { return strength_; }
  /// N, the upward assist force applied in the last step (mean over its substeps; 0 while the link
  /// is not upright or the assist is off).
  double assistForce() const { return assist_force_; }
  /// m: in the current state, the widest gap of any hinge between its anchor on the child body and
  /// its anchor on the parent (zero for an exact joint; ODE's iterative solver and ERP hold joints
  /// only approximately, most loosely across the light connector links of the multi-DoF joints).
  double jointSeparation() const;
  /// The start-mix posture of the current episode (index into SimConfig::start_mix; -1 without a mix).
  int startPose() const { return start_pose_; }
  /// States kept for the `own` start posture (0 when the mix has none).
  std::size_t ownStates() const { return own_states_.size(); }
  /// One state of the `own` ring: moving-joint angles (rad) and the root link's pose.
  struct OwnState {
    std::vector<double> q;
    Eigen::Isometry3d root;
  };
  static constexpr int kOwnRecordEvery = 25, kOwnCapacity = 64;
  /// rad: a PD joint this close to a limit takes its PD torque explicitly (ODE pushes a motor at a stop by its whole bound).
  static constexpr double kPdStopMargin = 0.01;
  /// The `own` ring, oldest first (a trainer keeps it in its training state; a rebuilt env takes it over).
  std::vector<OwnState> ownStateRing() const;
  /// Replaces the ring with `states` (oldest first; beyond kOwnCapacity the newest are kept).
  /// Throws ConfigError when a state's angles are not one per moving joint or are not finite.
  void setOwnStateRing(std::vector<OwnState> states);
  /// Sets joint positions directly (tests): moving-joint order, velocities zeroed.
  void setJointPositions(const std::vector<double>& q, const Eigen::Isometry3d& root_pose);
  /// Sets a link body's linear velocity (tests); contacts are regenerated for the new motion.
  void setLinkLinearVelocity(int link, const Eigen::Vector3d& v);
  /// A step of this env ended in a PhysicsFault: the destructor leaves ODE's threading object,
  /// which still holds the interrupted job, unfreed.
  void markFaulted() { faulted_ = true; }
  /// Sets a link body's angular velocity (tests: a NaN makes ODE fail the step).
  void setLinkAngularVelocity(int link, const Eigen::Vector3d& w);
  /// Places the object (its link frame) at rest (benchmarks, tests); no-op without an object.
  void setObjectPose(const Eigen::Isometry3d& pose);
  /// Joint positions (rad) of the moving joints, exact (no observation noise).
  std::vector<double> jointPositions() const;
  /// Root link pose in the world (the link frame, not the centre of mass).
  Eigen::Isometry3d linkPose(int link) const;
  Eigen::Vector3d linkLinearVelocity(int link) const;
  dWorldID world() const { return world_; }
  /// Deepest overlap (m) of the contacts of `kind` (ContactKind) in the current state, and their
  /// number of contact points (0: no contact of that kind, depth 0).
  double penetration(int kind) const { return penetration_[kind]; }
  int contactPoints(int kind) const { return contact_points_[kind]; }
  /// (Sub)steps since construction that took deep_contact_iterations.
  std::uint64_t deepContactSteps() const { return deep_steps_; }
  /// Physics steps since construction that were undone and taken again finer (refine_depth).
  std::uint64_t refinedSteps() const { return refined_steps_; }
  /// Randomized per-episode joint limits (moving-joint order).
  const std::vector<double>& lowerLimits() const { return lower_; }
  const std::vector<double>& upperLimits() const { return upper_; }

 private:
  struct GeomInfo {
    int link = -1;     ///< robot link, -1 for object/ground
    int segment = -1;  ///< finger segment index, -1 if none
    double margin = 0; ///< m the geom is inflated by for contact generation (contact.contact_offset)
  };
  struct ConvexData {
    std::vector<dReal> planes, points;
    std::vector<unsigned int> polygons;
  };
  struct ContactRecord {
    int segment;
    bool finger_is_body1;
    bool with_object;  ///< the other body is the object (not the ground)
    dJointFeedback* feedback;
  };

  static void nearCallback(void* data, dGeomID o1, dGeomID o2);
  /// Collides the current state: contact joints for the next step and the penetration measure of
  /// this state (contacts are generated at the end of each step, so they describe the published
  /// state; reset and setJointPositions regenerate them).
  void generateContacts();
  /// Deepest overlap of any kind in the current state.
  double deepestPenetration() const;
  /// Sets the physics step length the next contacts are generated for (speculative rows, soft ERP/CFM).
  void setStepLength(double h);
  /// The world's and every stop's ERP / CFM for a physics step of h: config erp / cfm and
  /// stop_erp / stop_cfm describe spring-dampers at the physics step dt / substeps, kept at shorter
  /// (refined) steps (rescaleErpCfm).
  void setSolverStep(double h);
  /// The PD torque of moving joint k toward its target at the current state, plus `extra`, clamped to tau_max.
  double pdTorque(std::size_t k, double extra) const;
  /// Whether the current state is one the `own` start entry keeps (start.own_min_height, own_upright_cos).
  bool ownStateKept() const;
  /// One physics step of length h carrying `weight` of the control step (forces are averaged by
  /// it); `refinable`: it may be undone and split (refine_depth).
  void physicsStep(double h, double weight, bool refinable);
  /// Every body's position, orientation and velocities (robot and object), to undo a step.
  void saveBodies();
  void restoreBodies();
  /// contact.capsule_box_end_points: up to two more points of a capsule-box pair; returns the new count.
  int addCapsuleEndContacts(dGeomID o1, dGeomID o2, int n);
  void collide(dGeomID o1, dGeomID o2);
  /// The ODE geom of a shape; spheres and capsules inflated by `margin` (their exact Minkowski sum).
  dGeomID createGeom(const model::Shape& shape, double margin);
  /// contact.contact_offset for a shape ODE can inflate exactly (sphere, capsule), else 0.
  double marginOf(const model::Shape& shape) const;
  /// A body with the link's mass and collision geoms (added to `space`, tagged link / segment).
  dBodyID createLinkBody(const model::Link& link, const std::string& source, dSpaceID space, int link_index,
                         int segment);
  void buildRobot();
  /// start.moving_joints: marks the frozen links and joints, makes their bodies kinematic and
  /// takes their joints out of the solver.
  void freezeLinks();
  void buildObject();
  /// Poses every link for joint positions q (moving-joint order) under `root`; velocities zeroed,
  /// randomized stops set. No collision (reset collides once, after the object is placed).
  void placeRobot(const std::vector<double>& q, const Eigen::Isometry3d& root);
  void placeBodies(const std::vector<Eigen::Isometry3d>& link_frames, const model::RobotModel& m,
                   const std::vector<dBodyID>& bodies);
  double lowestPoint(const model::RobotModel& m, const std::vector<Eigen::Isometry3d>& frames) const;
  void applyMasses();

  const model::RobotModel& robot_;
  const model::RobotModel* object_;
  const SimConfig& cfg_;
  std::mt19937_64 rng_;
  FastNormal noise_;  ///< per-step observation and action noise (seeded from rng_)
  unsigned long ode_seed_;

  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
  dSpaceID robot_space_ = nullptr, scene_space_ = nullptr;
  dJointGroupID contact_group_ = nullptr;
  dGeomID ground_ = nullptr;
  std::vector<dBodyID> bodies_;        ///< per robot link (null: the "world" root of a fixed base)
  std::vector<dJointID> joints_;       ///< per robot joint
  dJointID root_fix_ = nullptr;        ///< start.fix_root: pins the root body where the episode starts
  int object_anchor_ = 0;              ///< robot link the object is placed around
  std::vector<dBodyID> object_bodies_; ///< per object link (one)
  std::vector<std::unique_ptr<GeomInfo>> geom_info_;
  std::vector<std::unique_ptr<ConvexData>> convex_data_;
  std::vector<int> moving_;            ///< joint indices of moving joints
  std::vector<char> frozen_link_;      ///< per link: kinematic (start.moving_joints)
  std::vector<char> frozen_joint_;     ///< per moving joint: its child link is frozen
  std::vector<int> actuated_slot_;     ///< per moving joint: index into the command, or -1
  std::vector<int> segment_of_link_;   ///< per link: finger segment index or -1
  std::vector<dJointFeedback> ft_feedback_;
  std::vector<dJointFeedback> contact_feedback_;  ///< pool, reused every step
  std::vector<ContactRecord> contact_records_;
  std::vector<dContact> contact_buffer_;
  int contact_feedback_used_ = 0;
  double soft_erp_ = 0, soft_cfm_ = 0;  ///< from contact.stiffness / damping at dt
  std::array<double, kNumContactKinds> penetration_{};
  std::array<int, kNumContactKinds> contact_points_{};
  std::uint64_t deep_steps_ = 0, refined_steps_ = 0;
  double h_ = 0;  ///< s, the step length the current contacts were generated for
  double solver_h_ = 0;  ///< s, the step length the world's and the stops' ERP / CFM are set for
  std::vector<dJointID> hinges_;  ///< the hinge joints (stops)
  struct BodySnapshot {
    dReal p[3], q[4], v[3], w[3];
  };
  std::vector<BodySnapshot> snapshot_;  ///< saveBodies: robot bodies then object bodies (null ones skipped)
  std::vector<Eigen::Vector3d> step_force_, step_object_force_;  ///< this physics step's finger forces
  bool impact_ = false;
  dGeomID end_sphere_ = nullptr;  ///< scratch sphere (in no space) for capsule end contacts  ///< a speculative contact closes within the coming step

  // Per-episode randomization.
  std::vector<double> damping_, stiffness_, lower_, upper_, neutral_;
  std::vector<double> mass_scale_;  ///< per robot link, then the object
  /// start_mix: per posture, (moving-joint index, angle); and the cumulative weights.
  std::vector<std::vector<std::pair<int, double>>> pose_joints_;
  std::vector<double> pose_cdf_;
  int start_pose_ = -1;
  /// The `own` start posture: states this env reached in its episodes (joint angles and root pose,
  /// one every kOwnRecordEvery steps, a ring of kOwnCapacity), drawn at a reset that picks `own`.
  int own_pose_ = -1;                 ///< index of `own` in the start mix (-1: not in it)
  std::vector<OwnState> own_states_;
  std::size_t own_next_ = 0;
  int assist_link_ = -1;
  double assist_fraction_ = 0, assist_force_ = 0;
  double strength_ = 1.0;
  double calm_ = 0.0;
  double robot_mass_ = 0;  ///< kg of the moving robot bodies (this episode's randomized masses; applyMasses)
  double friction_ = 1.0;
  Eigen::Vector3d gravity_;

  // Per-step.
  std::vector<double> applied_effort_;      ///< per moving joint, N m (last substep)
  std::vector<double> command_effort_;      ///< per moving joint, N m: clamped command + action noise
  std::vector<double> applied_command_;     ///< per actuated joint, N m: clamped command before noise (0: held/frozen;
                                            ///< a PD joint: its PD torque in the last physics step)
  std::vector<double> pd_target_;           ///< per moving joint, rad: the PD target of this step
  std::vector<std::uint8_t> pd_on_;         ///< per moving joint: 1 where this step follows pd_target_
  std::vector<std::uint8_t> pd_motor_;      ///< per moving joint: 1 where this physics step drives the PD by the hinge motor
  std::vector<double> pd_drive_;            ///< per moving joint, N m: kp (q* - q) + noise at this physics step's start
  std::vector<double> pd_torque_;           ///< per moving joint, N m: the PD torque of the last physics step, before noise
  std::vector<double> motor_cfm_;           ///< per moving joint: its hinge motor's CFM as created (restored off PD)
  std::vector<Eigen::Vector3d> segment_force_;
  std::vector<Eigen::Vector3d> segment_object_force_;  ///< the part of segment_force_ from contacts with the object
  int episode_step_ = 0;
  bool episode_start_ = true;
  ResetReason reset_reason_ = ResetReason::Initial;
  bool held_ = false;
  bool faulted_ = false;
};

}  // namespace humanoid_skills::sim
