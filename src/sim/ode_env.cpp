#include "humanoid_skills/sim/ode_env.h"

#include <algorithm>
#include <cmath>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/sim/ode_random.h"

namespace humanoid_skills::sim {
namespace {

using model::Shape;

constexpr int kContactFeedbackPool = 512;

Eigen::Isometry3d bodyToLink(const dBodyID b, const model::MassProperties& mp) {
  const dReal* p = dBodyGetPosition(b);
  const dReal* q = dBodyGetQuaternion(b);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  t.translation() = Eigen::Vector3d(p[0], p[1], p[2]) - t.linear() * mp.com;
  return t;
}

void setBodyFromLink(dBodyID b, const Eigen::Isometry3d& link, const model::MassProperties& mp) {
  const Eigen::Vector3d c = link * mp.com;
  dBodySetPosition(b, c.x(), c.y(), c.z());
  const Eigen::Quaterniond q(link.linear());
  const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(b, dq);
  dBodySetLinearVel(b, 0, 0, 0);
  dBodySetAngularVel(b, 0, 0, 0);
}

// Lowest world z of one shape placed at `frame` (link frame in the world).
double shapeLowestZ(const Shape& s, const Eigen::Isometry3d& frame) {
  const Eigen::Isometry3d t = frame * s.pose;
  const Eigen::Vector3d c = t.translation();
  const Eigen::Vector3d axis = t.linear().col(2);
  switch (s.type) {
    case Shape::Type::Sphere:
      return c.z() - s.radius;
    case Shape::Type::Capsule:
      return c.z() - std::abs(axis.z()) * s.length / 2 - s.radius;
    case Shape::Type::Cylinder:
      return c.z() - std::abs(axis.z()) * s.length / 2 -
             s.radius * std::sqrt(std::max(0.0, 1 - axis.z() * axis.z()));
    case Shape::Type::Box: {
      double z = 1e9;
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d corner((i & 1 ? 0.5 : -0.5) * s.size.x(), (i & 2 ? 0.5 : -0.5) * s.size.y(),
                                     (i & 4 ? 0.5 : -0.5) * s.size.z());
        z = std::min(z, (t * corner).z());
      }
      return z;
    }
    case Shape::Type::Convex: {
      double z = 1e9;
      for (const auto& v : s.vertices) z = std::min(z, (t * v).z());
      return z;
    }
  }
  return c.z();
}

// Sets a body's mass from link mass properties scaled by `scale` (inertia about the centre of
// mass, link axes; the body frame sits at the centre of mass). False if ODE rejects the inertia.
bool setBodyMass(dBodyID b, const model::MassProperties& mp, double scale) {
  dMass m;
  const Eigen::Matrix3d in = mp.inertia * scale;
  dMassSetParameters(&m, mp.mass * scale, 0, 0, 0, in(0, 0), in(1, 1), in(2, 2), in(0, 1), in(0, 2), in(1, 2));
  if (!dMassCheck(&m)) return false;
  dBodySetMass(b, &m);
  return true;
}

bool finite3(const dReal* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
double norm3(const dReal* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

}  // namespace

OdeEnv::OdeEnv(const model::RobotModel& robot, const model::RobotModel* object,
               const SimConfig& config, std::uint64_t seed)
    : robot_(robot), object_(object), cfg_(config), rng_(seed), noise_(rng_()),
      ode_seed_(static_cast<unsigned long>(seed * 2654435761ULL) & 0xffffffffUL), gravity_(config.gravity) {
  world_ = dWorldCreate();
  // Each world gets its own (self-threaded) threading implementation: ODE's default one is
  // shared by all worlds and asserts when two worlds step at the same time on two threads.
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  dWorldSetGravity(world_, cfg_.gravity.x(), cfg_.gravity.y(), cfg_.gravity.z());
  dWorldSetERP(world_, cfg_.erp);
  dWorldSetCFM(world_, cfg_.cfm);
  dWorldSetQuickStepNumIterations(world_, cfg_.solver_iterations);
  dWorldSetQuickStepW(world_, cfg_.solver_sor);
  dWorldSetContactSurfaceLayer(world_, cfg_.contact.surface_layer);
  dWorldSetContactMaxCorrectingVel(world_, cfg_.contact.max_correcting_vel);
  setStepLength(cfg_.physicsStep());
  dWorldSetAutoDisableFlag(world_, 0);
  robot_space_ = dSimpleSpaceCreate(nullptr);
  scene_space_ = dSimpleSpaceCreate(nullptr);
  dSpaceSetCleanup(robot_space_, 1);
  dSpaceSetCleanup(scene_space_, 1);
  contact_group_ = dJointGroupCreate(0);
  if (cfg_.ground) ground_ = dCreatePlane(scene_space_, 0, 0, 1, 0);
  contact_feedback_.resize(kContactFeedbackPool);
  contact_buffer_.resize(cfg_.contact.max_contacts);

  object_anchor_ = object_ ? robot_.linkIndex(cfg_.object_anchor) : 0;
  if (object_anchor_ < 0) {
    throw ConfigError("object.anchor: '" + cfg_.object_anchor + "' is not a link of " + robot_.name() +
                      " (e.g. pelvis, r_palm)");
  }
  moving_ = robot_.movingJoints();
  actuated_slot_.assign(moving_.size(), -1);
  const auto& act = robot_.actuatedJoints();
  for (std::size_t k = 0; k < moving_.size(); ++k) {
    auto it = std::find(act.begin(), act.end(), moving_[k]);
    if (it != act.end()) actuated_slot_[k] = static_cast<int>(it - act.begin());
  }
  segment_of_link_.assign(robot_.links().size(), -1);
  for (std::size_t s = 0; s < robot_.fingerSegments().size(); ++s) {
    segment_of_link_[robot_.fingerSegments()[s].link] = static_cast<int>(s);
  }
  segment_force_.assign(robot_.fingerSegments().size(), Eigen::Vector3d::Zero());
  segment_object_force_.assign(robot_.fingerSegments().size(), Eigen::Vector3d::Zero());
  step_force_ = segment_force_;
  step_object_force_ = segment_object_force_;
  ft_feedback_.resize(robot_.ftSensorLinks().size());
  applied_effort_.assign(moving_.size(), 0.0);
  command_effort_.assign(moving_.size(), 0.0);
  applied_command_.assign(robot_.actuatedJoints().size(), 0.0);
  pd_target_.assign(moving_.size(), 0.0);
  pd_on_.assign(moving_.size(), 0);
  pd_motor_.assign(moving_.size(), 0);
  pd_drive_.assign(moving_.size(), 0.0);
  pd_torque_.assign(moving_.size(), 0.0);
  neutral_.resize(moving_.size());
  for (std::size_t k = 0; k < moving_.size(); ++k) {
    const auto& j = robot_.joints()[moving_[k]];
    neutral_[k] = std::clamp(0.0, j.lower, j.upper);
  }
  double total_weight = 0;
  for (const auto& p : cfg_.training_aids ? cfg_.start_mix : std::vector<StartPose>{}) {
    if (p.name == kOwnStartPose) own_pose_ = static_cast<int>(pose_joints_.size());
    std::vector<std::pair<int, double>> js;
    for (const auto& [name, angle] : p.joints) {
      const int j = robot_.jointIndex(name);
      const auto it = std::find(moving_.begin(), moving_.end(), j);
      if (j < 0 || it == moving_.end()) {
        throw ConfigError("start.mix: posture '" + p.name + "' sets joint '" + name + "', which " + robot_.name() +
                          " does not have (" + cfg_.start_poses_file + ")");
      }
      js.emplace_back(static_cast<int>(it - moving_.begin()), angle);
    }
    pose_joints_.push_back(std::move(js));
    total_weight += p.weight;
    pose_cdf_.push_back(total_weight);
  }
  for (auto& c : pose_cdf_) c /= total_weight;
  assist_fraction_ = cfg_.training_aids ? cfg_.assist.fraction : 0.0;
  strength_ = cfg_.training_aids ? cfg_.strength : 1.0;
  calm_ = cfg_.training_aids ? cfg_.calm : 0.0;
  assist_link_ = robot_.linkIndex(cfg_.assist.link);
  if (assist_link_ < 0 && assist_fraction_ > 0) {
    throw ConfigError("assist.link: '" + cfg_.assist.link + "' is not a link of " + robot_.name() + " (e.g. torso, pelvis)");
  }
  buildRobot();
  motor_cfm_.resize(moving_.size());
  for (std::size_t k = 0; k < moving_.size(); ++k) motor_cfm_[k] = dJointGetHingeParam(joints_[moving_[k]], dParamCFM);
  freezeLinks();
  if (object_) buildObject();
  reset(ResetReason::Initial);
}

OdeEnv::~OdeEnv() {
  if (end_sphere_) dGeomDestroy(end_sphere_);
  dJointGroupDestroy(contact_group_);
  dSpaceDestroy(robot_space_);
  dSpaceDestroy(scene_space_);
  dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
  dWorldDestroy(world_);
  // A step that ended in a PhysicsFault left its job in the threading implementation, whose
  // destructor would then assert: that small object is left unfreed instead.
  if (!faulted_) dThreadingFreeImplementation(threading_);
}

double OdeEnv::marginOf(const Shape& s) const {
  return s.type == Shape::Type::Sphere || s.type == Shape::Type::Capsule ? cfg_.contact.contact_offset : 0.0;
}

dGeomID OdeEnv::createGeom(const Shape& s, double margin) {
  switch (s.type) {
    case Shape::Type::Box:
      return dCreateBox(nullptr, s.size.x(), s.size.y(), s.size.z());
    case Shape::Type::Sphere:
      return dCreateSphere(nullptr, s.radius + margin);
    case Shape::Type::Capsule:
      return dCreateCapsule(nullptr, s.radius + margin, s.length);
    case Shape::Type::Cylinder:
      return dCreateCylinder(nullptr, s.radius, s.length);
    case Shape::Type::Convex: {
      auto data = std::make_unique<ConvexData>();
      for (const auto& v : s.vertices) {
        data->points.insert(data->points.end(), {v.x(), v.y(), v.z()});
      }
      for (const auto& t : s.triangles) {
        const Eigen::Vector3d n =
            (s.vertices[t[1]] - s.vertices[t[0]]).cross(s.vertices[t[2]] - s.vertices[t[0]]).normalized();
        data->planes.insert(data->planes.end(), {n.x(), n.y(), n.z(), n.dot(s.vertices[t[0]])});
        data->polygons.insert(data->polygons.end(),
                              {3u, static_cast<unsigned>(t[0]), static_cast<unsigned>(t[1]),
                               static_cast<unsigned>(t[2])});
      }
      dGeomID g = dCreateConvex(nullptr, data->planes.data(), static_cast<unsigned>(s.triangles.size()),
                                data->points.data(), static_cast<unsigned>(s.vertices.size()),
                                data->polygons.data());
      convex_data_.push_back(std::move(data));
      return g;
    }
  }
  return nullptr;
}

dBodyID OdeEnv::createLinkBody(const model::Link& l, const std::string& source, dSpaceID space, int link,
                               int segment) {
  dBodyID b = dBodyCreate(world_);
  if (!setBodyMass(b, l.mass, 1.0)) {
    throw ConfigError(source + ": link '" + l.name + "' has an invalid inertia (not positive definite); fix its <inertial>");
  }
  for (const auto& s : l.shapes) {
    const double margin = marginOf(s);
    dGeomID g = createGeom(s, margin);
    dGeomSetBody(g, b);
    const Eigen::Vector3d off = s.pose.translation() - l.mass.com;
    dGeomSetOffsetPosition(g, off.x(), off.y(), off.z());
    const Eigen::Quaterniond q(s.pose.linear());
    const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
    dGeomSetOffsetQuaternion(g, dq);
    dSpaceAdd(space, g);
    auto info = std::make_unique<GeomInfo>();
    info->link = link;
    info->segment = segment;
    info->margin = margin;
    dGeomSetData(g, info.get());
    geom_info_.push_back(std::move(info));
  }
  return b;
}

void OdeEnv::buildRobot() {
  const auto& links = robot_.links();
  const auto frames = robot_.forwardKinematics(std::vector<double>(moving_.size(), 0.0));
  bodies_.assign(links.size(), nullptr);
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (i == 0 && robot_.fixedBase()) continue;
    bodies_[i] = createLinkBody(links[i], robot_.source(), robot_space_, static_cast<int>(i), segment_of_link_[i]);
  }
  placeBodies(frames, robot_, bodies_);
  // Joints created at q = 0: ODE measures hinge angles from this configuration.
  joints_.assign(robot_.joints().size(), nullptr);
  for (std::size_t k = 0; k < robot_.joints().size(); ++k) {
    const auto& j = robot_.joints()[k];
    dBodyID child = bodies_[j.child_link];
    dBodyID parent = bodies_[j.parent_link];  // null for the world root
    dJointID jid;
    if (j.type == model::Joint::Type::Fixed) {
      jid = dJointCreateFixed(world_, nullptr);
      dJointAttach(jid, child, parent);
      dJointSetFixed(jid);
    } else {
      jid = dJointCreateHinge(world_, nullptr);
      dJointAttach(jid, child, parent);
      const Eigen::Isometry3d& f = frames[j.child_link];
      const Eigen::Vector3d axis = f.linear() * j.axis;
      dJointSetHingeAnchor(jid, f.translation().x(), f.translation().y(), f.translation().z());
      dJointSetHingeAxis(jid, axis.x(), axis.y(), axis.z());
      dJointSetHingeParam(jid, dParamStopERP, cfg_.stop_erp);
      dJointSetHingeParam(jid, dParamStopCFM, cfg_.stop_cfm);
      hinges_.push_back(jid);
      dJointSetHingeParam(jid, dParamBounce, 0.0);
    }
    joints_[k] = jid;
  }
  const auto& ft = robot_.ftSensorLinks();
  for (std::size_t s = 0; s < ft.size(); ++s) {
    dJointSetFeedback(joints_[robot_.links()[ft[s]].parent_joint], &ft_feedback_[s]);
  }
}

void OdeEnv::freezeLinks() {
  const auto& links = robot_.links();
  const auto& joints = robot_.joints();
  frozen_link_.assign(links.size(), 0);
  frozen_joint_.assign(moving_.size(), 0);
  const auto& names = cfg_.moving_joints;
  if (names.empty()) return;
  const std::string where = "start.moving_joints";
  if (!cfg_.fix_root && !robot_.fixedBase()) {
    throw ConfigError(where + ": frozen links stay where the episode starts, so a floating robot needs "
                      "start.fix_root: true as well (or leave moving_joints empty)");
  }
  std::vector<char> moves(joints.size(), 0);
  for (const auto& claim : names) {
    bool any = false;
    for (int k : moving_) {
      if (model::claimCovers(claim, joints[k])) moves[k] = any = true;
    }
    if (!any && !model::isJointGroupClaim(claim)) {
      throw ConfigError(where + ": '" + claim + "' is neither a joint group (all, body, fingers, left_fingers, "
                        "right_fingers) nor a moving joint of " + robot_.name());
    }
  }
  // A link moves when a listed joint lies between it and the root (joint order is parent first,
  // as in forwardKinematics).
  std::vector<char> free(links.size(), 0);
  for (std::size_t k = 0; k < joints.size(); ++k) {
    free[joints[k].child_link] = moves[k] || free[joints[k].parent_link];
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (!free[i] && bodies_[i]) {
      frozen_link_[i] = 1;
      dBodySetKinematic(bodies_[i]);
    }
  }
  for (std::size_t k = 0; k < joints.size(); ++k) {
    if (!frozen_link_[joints[k].child_link]) continue;
    dJointDisable(joints_[k]);
    const auto it = std::find(moving_.begin(), moving_.end(), static_cast<int>(k));
    if (it != moving_.end()) frozen_joint_[it - moving_.begin()] = 1;
  }
}

void OdeEnv::buildObject() {
  if (object_->links().size() != 1) {
    throw ConfigError(object_->source() + ": an object URDF must have exactly one link");
  }
  object_bodies_ = {createLinkBody(object_->links()[0], object_->source(), scene_space_, -1, -1)};
}

void OdeEnv::placeBodies(const std::vector<Eigen::Isometry3d>& frames, const model::RobotModel& m,
                         const std::vector<dBodyID>& bodies) {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i]) setBodyFromLink(bodies[i], frames[i], m.links()[i].mass);
  }
}

double OdeEnv::lowestPoint(const model::RobotModel& m, const std::vector<Eigen::Isometry3d>& frames) const {
  double z = 1e9;
  for (std::size_t i = 0; i < m.links().size(); ++i) {
    for (const auto& s : m.links()[i].shapes) z = std::min(z, shapeLowestZ(s, frames[i]));
  }
  return z;
}

void OdeEnv::applyMasses() {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (bodies_[i] && !frozen_link_[i]) setBodyMass(bodies_[i], robot_.links()[i].mass, mass_scale_[i]);
  }
  if (object_) setBodyMass(object_bodies_[0], object_->links()[0].mass, mass_scale_.back());
  robot_mass_ = 0;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (bodies_[i] && !frozen_link_[i]) {
      dMass m;
      dBodyGetMass(bodies_[i], &m);
      robot_mass_ += m.mass;
    }
  }
}

void OdeEnv::reset(ResetReason reason) {
  const auto& rc = cfg_.randomization;
  const bool rnd = rc.enabled;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng_); };
  // The calm aid narrows every spread around its nominal value; the draws are the same.
  const double spread = 1.0 - calm_;
  auto scaled = [&](double lo, double hi) { return 1.0 + spread * (uniform(lo, hi) - 1.0); };

  // Domain randomization (docs/method.md §2), drawn once per episode.
  const std::size_t nj = moving_.size();
  damping_.resize(nj);
  stiffness_.resize(nj);
  lower_.resize(nj);
  upper_.resize(nj);
  const double limit_std = std::sqrt(rc.joint_limit_variance);
  for (std::size_t k = 0; k < nj; ++k) {
    const auto& j = robot_.joints()[moving_[k]];
    const double scale_d = rnd ? scaled(rc.damping_scale_min, rc.damping_scale_max) : 1.0;
    const double scale_k = rnd ? scaled(rc.damping_scale_min, rc.damping_scale_max) : 1.0;
    damping_[k] = j.damping * scale_d;
    stiffness_[k] = cfg_.joint_stiffness * scale_k;
    double lo = j.lower, hi = j.upper;
    if (rnd && limit_std > 0 && j.upper - j.lower < 1e6) {
      lo += spread * limit_std * normal(rng_);
      hi += spread * limit_std * normal(rng_);
      if (hi < lo + 1e-3) hi = lo + 1e-3;
    }
    lower_[k] = lo;
    upper_[k] = hi;
  }
  mass_scale_.assign(robot_.links().size() + 1, 1.0);
  if (rnd) {
    for (auto& s : mass_scale_) s = scaled(rc.mass_scale_min, rc.mass_scale_max);
  }
  friction_ = cfg_.contact.friction * (rnd ? scaled(rc.friction_scale_min, rc.friction_scale_max) : 1.0);
  gravity_ = cfg_.gravity;
  if (rnd && rc.gravity_variance > 0) {
    for (int a = 0; a < 3; ++a) gravity_[a] += spread * std::sqrt(rc.gravity_variance) * normal(rng_);
  }
  dWorldSetGravity(world_, gravity_.x(), gravity_.y(), gravity_.z());
  applyMasses();

  // Start pose: random joint angles within joint_range_fraction of each range around neutral (or
  // around the posture drawn from start_mix).
  std::vector<double> centre = neutral_;
  double root_pitch = cfg_.supine_start ? -M_PI / 2 : 0.0;  // supine: the pelvis's x axis up, the head along -x
  double noise_fraction = cfg_.joint_range_fraction;
  start_pose_ = -1;
  if (!pose_cdf_.empty()) {
    const double u = unit(rng_);
    start_pose_ = static_cast<int>(std::lower_bound(pose_cdf_.begin(), pose_cdf_.end(), u) - pose_cdf_.begin());
    start_pose_ = std::min(start_pose_, static_cast<int>(pose_cdf_.size()) - 1);
    root_pitch = cfg_.start_mix[start_pose_].root_pitch;
    if (cfg_.start_mix[start_pose_].joint_range_fraction >= 0) noise_fraction = cfg_.start_mix[start_pose_].joint_range_fraction;
    for (const auto& [k, angle] : pose_joints_[start_pose_]) centre[k] = angle;
  }
  // `own`: one of the states this env reached, as it was (no joint noise), at rest; with none kept
  // yet the episode starts supine.
  const OwnState* own = nullptr;
  if (start_pose_ >= 0 && start_pose_ == own_pose_) {
    if (own_states_.empty()) root_pitch = -M_PI / 2;
    else own = &own_states_[static_cast<std::size_t>(unit(rng_) * own_states_.size()) % own_states_.size()];
  }
  std::vector<double> q(nj);
  for (std::size_t k = 0; k < nj; ++k) {
    const double range = std::min(upper_[k] - lower_[k], 2 * M_PI);
    const double half = 0.5 * noise_fraction * range;
    q[k] = own ? std::clamp(own->q[k], lower_[k], upper_[k]) : std::clamp(centre[k] + uniform(-half, half), lower_[k], upper_[k]);
  }
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  if (own) {
    root.linear() = own->root.linear();
    root.translation().z() = own->root.translation().z();
  } else if (!robot_.fixedBase() && root_pitch != 0.0) {
    root.linear() = Eigen::AngleAxisd(root_pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  }
  placeRobot(q, root);
  if (!robot_.fixedBase() && cfg_.ground) {
    // Lift so that the lowest collision point touches the ground.
    auto frames = robot_.forwardKinematics(q);
    for (auto& f : frames) f = root * f;
    root.translation().z() += -lowestPoint(robot_, frames) + 0.002;
    placeRobot(q, root);
  }

  if (cfg_.fix_root && !robot_.fixedBase() && bodies_[0] && !frozen_link_[0]) {
    if (!root_fix_) root_fix_ = dJointCreateFixed(world_, nullptr);
    dJointAttach(root_fix_, bodies_[0], nullptr);
    dJointSetFixed(root_fix_);
  }

  if (object_) {
    const double bearing = uniform(cfg_.object_bearing_min, cfg_.object_bearing_max);
    const double dist = uniform(cfg_.object_distance_min, cfg_.object_distance_max);
    const double yaw = uniform(0.0, 2 * M_PI);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d anchor = linkPose(object_anchor_).translation();
    pose.translation() = Eigen::Vector3d(anchor.x() + dist * std::cos(bearing),
                                         anchor.y() + dist * std::sin(bearing), 0.0);
    if (cfg_.ground) pose.translation().z() = -lowestPoint(*object_, {pose}) + 0.001;
    setBodyFromLink(object_bodies_[0], pose, object_->links()[0].mass);
  }
  generateContacts();
  std::fill(applied_effort_.begin(), applied_effort_.end(), 0.0);
  std::fill(applied_command_.begin(), applied_command_.end(), 0.0);
  for (auto& f : segment_force_) f.setZero();
  for (auto& f : segment_object_force_) f.setZero();
  for (auto& f : ft_feedback_) f = dJointFeedback{};
  episode_step_ = 0;
  episode_start_ = true;
  reset_reason_ = reason;
  held_ = false;
}

void OdeEnv::setJointPositions(const std::vector<double>& q, const Eigen::Isometry3d& root) {
  placeRobot(q, root);
  generateContacts();
}

void OdeEnv::placeRobot(const std::vector<double>& q, const Eigen::Isometry3d& root) {
  auto frames = robot_.forwardKinematics(q);
  for (auto& f : frames) f = root * f;
  placeBodies(frames, robot_, bodies_);
  for (std::size_t k = 0; k < moving_.size(); ++k) {
    dJointID j = joints_[moving_[k]];
    dJointSetHingeParam(j, dParamLoStop, lower_.empty() ? robot_.joints()[moving_[k]].lower : lower_[k]);
    dJointSetHingeParam(j, dParamHiStop, upper_.empty() ? robot_.joints()[moving_[k]].upper : upper_[k]);
  }
}

void OdeEnv::setLinkLinearVelocity(int link, const Eigen::Vector3d& v) {
  if (!bodies_[link]) return;
  dBodySetLinearVel(bodies_[link], v.x(), v.y(), v.z());
  generateContacts();
}

void OdeEnv::setLinkAngularVelocity(int link, const Eigen::Vector3d& w) {
  if (!bodies_[link]) return;
  dBodySetAngularVel(bodies_[link], w.x(), w.y(), w.z());
}

void OdeEnv::setObjectPose(const Eigen::Isometry3d& pose) {
  if (!object_) return;
  setBodyFromLink(object_bodies_[0], pose, object_->links()[0].mass);
  generateContacts();
}

std::vector<double> OdeEnv::jointPositions() const {
  std::vector<double> q(moving_.size());
  for (std::size_t k = 0; k < moving_.size(); ++k) q[k] = dJointGetHingeAngle(joints_[moving_[k]]);
  return q;
}

Eigen::Isometry3d OdeEnv::linkPose(int link) const {
  if (!bodies_[link]) return Eigen::Isometry3d::Identity();
  return bodyToLink(bodies_[link], robot_.links()[link].mass);
}

Eigen::Vector3d OdeEnv::linkLinearVelocity(int link) const {
  if (!bodies_[link]) return Eigen::Vector3d::Zero();
  const dReal* v = dBodyGetLinearVel(bodies_[link]);
  return {v[0], v[1], v[2]};
}

void OdeEnv::nearCallback(void* data, dGeomID o1, dGeomID o2) {
  static_cast<OdeEnv*>(data)->collide(o1, o2);
}

void OdeEnv::collide(dGeomID o1, dGeomID o2) {
  dBodyID b1 = dGeomGetBody(o1), b2 = dGeomGetBody(o2);
  if (b1 == b2) return;  // same body, or two static geoms
  // A frozen (kinematic) link against the ground or another frozen link: nothing can move.
  if ((!b1 || dBodyIsKinematic(b1)) && (!b2 || dBodyIsKinematic(b2))) return;
  int n = dCollide(o1, o2, static_cast<int>(contact_buffer_.size()), &contact_buffer_[0].geom, sizeof(dContact));
  // ODE's capsule-box collider returns one point, so a finger segment lying on a face of the cube
  // would pivot about it: add a point at each end of the capsule's segment (its end spheres against
  // the box), unless an existing point is already there.
  if (cfg_.contact.capsule_box_end_points) n = addCapsuleEndContacts(o1, o2, std::max(n, 0));
  if (n <= 0) return;
  const auto* i1 = static_cast<const GeomInfo*>(dGeomGetData(o1));
  const auto* i2 = static_cast<const GeomInfo*>(dGeomGetData(o2));
  const int seg1 = i1 ? i1->segment : -1, seg2 = i2 ? i2->segment : -1;
  // Robot geoms carry link >= 0; the object's carry link -1; the ground has no data.
  const bool robot = (i1 && i1->link >= 0) || (i2 && i2->link >= 0);
  const bool ground = o1 == ground_ || o2 == ground_;
  const int kind = static_cast<int>(robot ? (ground ? ContactKind::RobotGround : ContactKind::RobotObject)
                                          : ContactKind::ObjectGround);
  // Inflated geoms (contact_offset) report their overlap; the bodies' own is that minus the margins.
  const double margin = (i1 ? i1->margin : 0.0) + (i2 ? i2->margin : 0.0);
  for (int k = 0; k < n; ++k) {
    dContact& c = contact_buffer_[k];
    const double depth = c.geom.depth - margin;
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    if (depth >= 0) {
      c.geom.depth = depth;
      ++contact_points_[kind];
      penetration_[kind] = std::max(penetration_[kind], depth);
    } else {
      // Speculative contact (PhysX's contact offset): the bodies are `-depth` apart; the row lets
      // them close that gap within the step (normal velocity >= -gap / dt) and no further.
      c.geom.depth = 0;
      c.surface.mode |= dContactMotionN;
      c.surface.motionN = depth / h_;
      // An impact within the coming step (approach faster than the gap closes): the solver needs
      // the extra work to stop it at the surface.
      if (!impact_) {
        dVector3 v1 = {0, 0, 0}, v2 = {0, 0, 0};
        const dReal* p = c.geom.pos;
        if (b1) dBodyGetPointVel(b1, p[0], p[1], p[2], v1);
        if (b2) dBodyGetPointVel(b2, p[0], p[1], p[2], v2);
        const dReal* nn = c.geom.normal;  // points into body 1
        const double approach = (v2[0] - v1[0]) * nn[0] + (v2[1] - v1[1]) * nn[1] + (v2[2] - v1[2]) * nn[2];
        if (approach * h_ > -depth) impact_ = true;
      }
    }
    if (cfg_.contact.bounce > 0) c.surface.mode |= dContactBounce;
    c.surface.mu = friction_;
    c.surface.bounce = cfg_.contact.bounce;
    c.surface.bounce_vel = cfg_.contact.bounce_velocity;
    c.surface.soft_erp = soft_erp_;
    c.surface.soft_cfm = soft_cfm_;
    dJointID j = dJointCreateContact(world_, contact_group_, &c);
    dJointAttach(j, b1, b2);
    // Finger-segment contacts keep their joint feedback to sum the contact force.
    if ((seg1 >= 0 || seg2 >= 0) && contact_feedback_used_ < kContactFeedbackPool) {
      dJointFeedback* fb = &contact_feedback_[contact_feedback_used_++];
      dJointSetFeedback(j, fb);
      // The other body is the object when its geom carries data with no robot link (the ground has none).
      const bool object2 = i2 && i2->link < 0, object1 = i1 && i1->link < 0;
      if (seg1 >= 0) contact_records_.push_back({seg1, true, object2, fb});
      if (seg2 >= 0) contact_records_.push_back({seg2, false, object1, fb});
    }
  }
}

int OdeEnv::addCapsuleEndContacts(dGeomID o1, dGeomID o2, int n) {
  const int c1 = dGeomGetClass(o1), c2 = dGeomGetClass(o2);
  const bool cap_first = c1 == dCapsuleClass && c2 == dBoxClass;
  if (!cap_first && !(c2 == dCapsuleClass && c1 == dBoxClass)) return n;
  dGeomID cap = cap_first ? o1 : o2, box = cap_first ? o2 : o1;
  dReal radius, length;
  dGeomCapsuleGetParams(cap, &radius, &length);
  const dReal* p = dGeomGetPosition(cap);
  const dReal* r = dGeomGetRotation(cap);  // row-major 3x4; the capsule's axis is its local z
  if (!end_sphere_) end_sphere_ = dCreateSphere(nullptr, radius);
  dGeomSphereSetRadius(end_sphere_, radius);
  for (const double side : {-0.5, 0.5}) {
    if (n >= static_cast<int>(contact_buffer_.size())) break;
    dGeomSetPosition(end_sphere_, p[0] + side * length * r[2], p[1] + side * length * r[6], p[2] + side * length * r[10]);
    dContactGeom g;
    const int m = cap_first ? dCollide(end_sphere_, box, 1, &g, sizeof(dContactGeom))
                            : dCollide(box, end_sphere_, 1, &g, sizeof(dContactGeom));
    if (m <= 0) continue;
    bool near = false;
    for (int k = 0; k < n && !near; ++k) {
      const dReal* q = contact_buffer_[k].geom.pos;
      const double d2 = (q[0] - g.pos[0]) * (q[0] - g.pos[0]) + (q[1] - g.pos[1]) * (q[1] - g.pos[1]) +
                        (q[2] - g.pos[2]) * (q[2] - g.pos[2]);
      near = d2 < 0.25 * radius * radius;
    }
    if (near) continue;
    g.g1 = o1;
    g.g2 = o2;
    contact_buffer_[n++].geom = g;
  }
  return n;
}

double OdeEnv::pdTorque(std::size_t k, double extra) const {
  const auto& j = robot_.joints()[moving_[k]];
  const dJointID jid = joints_[moving_[k]];
  const double tau = j.kp * (pd_target_[k] - dJointGetHingeAngle(jid)) - j.kd * dJointGetHingeAngleRate(jid) + extra;
  // The strength curriculum scales the torque limit, not the gains: strength x the PD torque would
  // raise kp and kd by the same factor (docs/simulation.md "PD gains").
  const double limit = strength_ * j.effort;
  return std::clamp(tau, -limit, limit);
}

void OdeEnv::step(const double* effort, const double* pd_target, const std::uint8_t* pd_mask) {
  const auto& joints = robot_.joints();
  const auto& rc = cfg_.randomization;
  const double action_std = rc.enabled ? (1.0 - calm_) * std::sqrt(rc.action_noise_variance) : 0.0;
  held_ = effort == nullptr;
  // The commanded part of each torque: clamped command + action noise (docs/method.md §2), held over
  // the substeps; a PD joint keeps only the noise here and its target (physicsStep applies the PD).
  for (std::size_t k = 0; k < moving_.size(); ++k) {
    double tau = 0.0;
    const int slot = actuated_slot_[k];
    pd_on_[k] = 0;
    if (!frozen_joint_[k] && slot >= 0 && effort) {
      const auto& j = joints[moving_[k]];
      const double noise = action_std > 0 ? action_std * j.effort * noise_() : 0.0;
      if (pd_mask && pd_target && pd_mask[slot]) {
        pd_on_[k] = 1;
        pd_target_[k] = pd_target[slot];
        applied_command_[slot] = pdTorque(k, 0.0);
        tau = noise;
      } else {
        const double cmd = effort[slot];
        applied_command_[slot] = strength_ * std::clamp(cmd, -j.effort, j.effort);
        tau = strength_ * std::clamp(cmd + noise, -j.effort, j.effort);
      }
    } else if (slot >= 0) {
      applied_command_[slot] = 0.0;
    }
    command_effort_[k] = tau;
  }
  for (auto& f : segment_force_) f.setZero();
  for (auto& f : segment_object_force_) f.setZero();
  assist_force_ = 0;
  for (int sub = 0; sub < cfg_.substeps; ++sub) physicsStep(cfg_.physicsStep(), 1.0 / cfg_.substeps, true);
  // A PD joint's command as applied: its PD torque in the last physics step, before the noise.
  for (std::size_t k = 0; k < moving_.size(); ++k) {
    if (pd_on_[k]) applied_command_[actuated_slot_[k]] = pd_torque_[k];
  }
  ++episode_step_;
  if (own_pose_ >= 0 && episode_step_ % kOwnRecordEvery == 0 && checkState() == ResetReason::None && ownStateKept()) {
    OwnState s{jointPositions(), linkPose(0)};
    if (own_states_.size() < static_cast<std::size_t>(kOwnCapacity)) own_states_.push_back(std::move(s));
    else own_states_[own_next_] = std::move(s);
    own_next_ = (own_next_ + 1) % kOwnCapacity;
  }
}

std::vector<OdeEnv::OwnState> OdeEnv::ownStateRing() const {
  // Full ring: own_next_ is the oldest; filling: they are in order from 0.
  std::vector<OwnState> out;
  out.reserve(own_states_.size());
  const std::size_t n = own_states_.size(), first = n < static_cast<std::size_t>(kOwnCapacity) ? 0 : own_next_;
  for (std::size_t i = 0; i < n; ++i) out.push_back(own_states_[(first + i) % n]);
  return out;
}

void OdeEnv::setOwnStateRing(std::vector<OwnState> states) {
  const std::size_t nj = robot_.movingJoints().size();
  for (std::size_t i = 0; i < states.size(); ++i) {
    bool finite = states[i].root.matrix().allFinite();
    for (double v : states[i].q) finite = finite && std::isfinite(v);
    if (states[i].q.size() != nj || !finite) {
      throw ConfigError("own start state " + std::to_string(i) + ": " + std::to_string(states[i].q.size()) +
                        " joint angles for " + std::to_string(nj) + " moving joints" + (finite ? "" : ", or not finite") +
                        " (saved by a run of another robot?)");
    }
  }
  if (states.size() > static_cast<std::size_t>(kOwnCapacity)) {
    states.erase(states.begin(), states.end() - kOwnCapacity);
  }
  own_states_ = std::move(states);
  own_next_ = own_states_.size() % kOwnCapacity;
}

bool OdeEnv::ownStateKept() const {
  const Eigen::Isometry3d root = linkPose(0);
  return root.translation().z() >= cfg_.own_min_height && root.linear()(2, 2) >= cfg_.own_upright_cos;
}

void OdeEnv::physicsStep(double h, double weight, bool refinable) {
  const auto& joints = robot_.joints();
  const bool refine = refinable && cfg_.refine_depth > 0;
  const unsigned long seed_before = ode_seed_;
  if (refine) saveBodies();
  // The assist force: fraction x the robot's weight (its randomized masses and gravity).
  dBodyID assist_body = assist_fraction_ > 0 && assist_link_ >= 0 && !frozen_link_[assist_link_] ? bodies_[assist_link_] : nullptr;
  double assist = 0;
  if (assist_body && dBodyGetRotation(assist_body)[10] >= cfg_.assist.upright_cos) {  // R(2, 2): the link's z axis, world z
    assist = assist_fraction_ * robot_mass_ * std::abs(gravity_.z());
    dBodyAddForce(assist_body, 0, 0, assist);
  }
  // Torques: the command plus damping and stiffness at this step's state.
  for (std::size_t k = 0; k < moving_.size(); ++k) {
    if (frozen_joint_[k]) {
      applied_effort_[k] = 0.0;
      continue;
    }
    dJointID jid = joints_[moving_[k]];
    const auto& j = joints[moving_[k]];
    // PD through the hinge motor (docs/simulation.md "PD gains"): a velocity row of CFM 1 / kd toward
    // v* = (kp (q* - q) + noise) / kd makes the solver apply kd (v* - qd') = kp (q* - q) - kd qd' +
    // noise, qd' the velocity the step ends with, bounded by the torque limit. The damping is then
    // implicit and stays stable on the light connector links of 3-joint chains and on the fingers,
    // where kd qd taken at the step's start chatters between +-tau_max. At a stop ODE turns a motor
    // into a constant push of its whole bound, so a joint within 0.01 rad of a limit (a straight knee)
    // takes the PD torque explicitly.
    double angle = 0.0;
    const bool was_motor = pd_motor_[k];
    pd_motor_[k] = 0;
    if (pd_on_[k] && j.kd > 0) {
      angle = dJointGetHingeAngle(jid);
      pd_motor_[k] = angle > lower_[k] + kPdStopMargin && angle < upper_[k] - kPdStopMargin;
    }
    const double command = pd_motor_[k] ? 0.0 : pd_on_[k] ? pdTorque(k, command_effort_[k]) : command_effort_[k];
    if (pd_on_[k] && !pd_motor_[k]) pd_torque_[k] = pdTorque(k, 0.0);
    double tau = command - damping_[k] * dJointGetHingeAngleRate(jid);
    // The angle costs an atan2: read it only when a spring needs it.
    if (stiffness_[k] != 0.0) tau -= stiffness_[k] * (dJointGetHingeAngle(jid) - neutral_[k]);
    if (pd_motor_[k]) {
      pd_drive_[k] = j.kp * (pd_target_[k] - angle) + command_effort_[k];
      dJointSetHingeParam(jid, dParamVel, pd_drive_[k] / j.kd);
      dJointSetHingeParam(jid, dParamFMax, strength_ * j.effort);
      dJointSetHingeParam(jid, dParamCFM, 1.0 / j.kd);
    } else {
      // Hold: the joint motor brakes toward zero velocity (implicit, stable for light links).
      const double brake = held_ ? cfg_.hold_damping * std::max(j.effort, 0.05) : 0.0;
      dJointSetHingeParam(jid, dParamVel, 0.0);
      dJointSetHingeParam(jid, dParamFMax, brake);
      if (was_motor) dJointSetHingeParam(jid, dParamCFM, motor_cfm_[k]);  // back from a motor-driven PD step
    }
    dJointAddHingeTorque(jid, tau);
    applied_effort_[k] = tau;
  }
  // The contacts of this state were generated at the end of the last step or by the reset.
  const int deep_iterations = std::max(cfg_.solver_iterations, cfg_.deep_contact_iterations);
  const bool deep = cfg_.deep_contact_iterations > 0 &&
                    (!refinable || (impact_ && cfg_.deep_contact_on_impact) || deepestPenetration() > cfg_.deep_contact_depth);
  dWorldSetQuickStepNumIterations(world_, deep ? deep_iterations : cfg_.solver_iterations);
  setSolverStep(h);
  setOdeRandomState(ode_seed_);
  dWorldQuickStep(world_, h);
  ode_seed_ = odeRandomState();
  // The motor-driven PD's torque, from the velocity the step reached (the motor row's force).
  for (std::size_t k = 0; k < moving_.size(); ++k) {
    if (!pd_motor_[k]) continue;
    const auto& j = joints[moving_[k]];
    const double limit = strength_ * j.effort;
    const double rate = dJointGetHingeAngleRate(joints_[moving_[k]]);
    applied_effort_[k] += std::clamp(pd_drive_[k] - j.kd * rate, -limit, limit);
    pd_torque_[k] = std::clamp(pd_drive_[k] - command_effort_[k] - j.kd * rate, -limit, limit);
  }
  // Finger contact force of this step (read before the contacts are regenerated).
  for (auto& f : step_force_) f.setZero();
  for (auto& f : step_object_force_) f.setZero();
  for (const auto& r : contact_records_) {
    const dReal* f = r.finger_is_body1 ? r.feedback->f1 : r.feedback->f2;
    step_force_[r.segment] += Eigen::Vector3d(f[0], f[1], f[2]);
    if (r.with_object) step_object_force_[r.segment] += Eigen::Vector3d(f[0], f[1], f[2]);
  }
  generateContacts();
  if (refine && deepestPenetration() > cfg_.refine_depth) {
    // Undo the step and take it again in n shorter ones from the same state, each with the deep
    // iterations; the contacts of the end state are then generated for the normal step length.
    restoreBodies();
    ode_seed_ = seed_before;
    ++refined_steps_;
    const int n = cfg_.refine_substeps;
    setStepLength(h / n);
    generateContacts();
    for (int k = 0; k < n; ++k) physicsStep(h / n, weight / n, false);
    setStepLength(h);
    generateContacts();
    return;
  }
  deep_steps_ += deep ? 1 : 0;
  assist_force_ += assist * weight;
  for (std::size_t s = 0; s < segment_force_.size(); ++s) {
    segment_force_[s] += weight * step_force_[s];
    segment_object_force_[s] += weight * step_object_force_[s];
  }
}

double OdeEnv::jointSeparation() const {
  double worst = 0.0;
  dVector3 a, b;
  for (dJointID j : hinges_) {
    dJointGetHingeAnchor(j, a);
    dJointGetHingeAnchor2(j, b);
    worst = std::max(worst, (Eigen::Map<const Eigen::Vector3d>(a) - Eigen::Map<const Eigen::Vector3d>(b)).norm());
  }
  return worst;
}

double OdeEnv::deepestPenetration() const { return *std::max_element(penetration_.begin(), penetration_.end()); }

void OdeEnv::setStepLength(double h) {
  h_ = h;
  const ContactErpCfm soft = contactErpCfm(cfg_.contact.stiffness, cfg_.contact.damping, h);
  soft_erp_ = soft.erp;
  soft_cfm_ = soft.cfm;
}

void OdeEnv::setSolverStep(double h) {
  if (h == solver_h_) return;
  solver_h_ = h;
  const ContactErpCfm world = rescaleErpCfm(cfg_.erp, cfg_.cfm, cfg_.physicsStep(), h);
  dWorldSetERP(world_, world.erp);
  dWorldSetCFM(world_, world.cfm);
  const ContactErpCfm stop = rescaleErpCfm(cfg_.stop_erp, cfg_.stop_cfm, cfg_.physicsStep(), h);
  for (dJointID j : hinges_) {
    dJointSetHingeParam(j, dParamStopERP, stop.erp);
    dJointSetHingeParam(j, dParamStopCFM, stop.cfm);
  }
}

void OdeEnv::saveBodies() {
  snapshot_.clear();
  auto save = [&](dBodyID b) {
    if (!b) return;
    BodySnapshot s;
    std::copy_n(dBodyGetPosition(b), 3, s.p);
    std::copy_n(dBodyGetQuaternion(b), 4, s.q);
    std::copy_n(dBodyGetLinearVel(b), 3, s.v);
    std::copy_n(dBodyGetAngularVel(b), 3, s.w);
    snapshot_.push_back(s);
  };
  for (dBodyID b : bodies_) save(b);
  for (dBodyID b : object_bodies_) save(b);
}

void OdeEnv::restoreBodies() {
  std::size_t i = 0;
  auto restore = [&](dBodyID b) {
    if (!b) return;
    const BodySnapshot& s = snapshot_[i++];
    dBodySetPosition(b, s.p[0], s.p[1], s.p[2]);
    dBodySetQuaternion(b, s.q);
    dBodySetLinearVel(b, s.v[0], s.v[1], s.v[2]);
    dBodySetAngularVel(b, s.w[0], s.w[1], s.w[2]);
    // A step leaves accumulated forces at zero; the refined steps add their own.
    dBodySetForce(b, 0, 0, 0);
    dBodySetTorque(b, 0, 0, 0);
  };
  for (dBodyID b : bodies_) restore(b);
  for (dBodyID b : object_bodies_) restore(b);
}

void OdeEnv::generateContacts() {
  // Contacts: robot vs ground/object, object vs ground.
  dJointGroupEmpty(contact_group_);
  contact_feedback_used_ = 0;
  contact_records_.clear();
  penetration_.fill(0.0);
  contact_points_.fill(0);
  impact_ = false;
  dSpaceCollide2(reinterpret_cast<dGeomID>(robot_space_), reinterpret_cast<dGeomID>(scene_space_), this,
                 &OdeEnv::nearCallback);
  dSpaceCollide(scene_space_, this, &OdeEnv::nearCallback);
}

ResetReason OdeEnv::checkState() const {
  auto check = [&](dBodyID b) {
    if (!b) return ResetReason::None;
    const dReal* p = dBodyGetPosition(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    const dReal* q = dBodyGetQuaternion(b);
    if (!finite3(p) || !finite3(v) || !finite3(w) || !finite3(q) || !std::isfinite(q[3])) {
      return ResetReason::NonFinite;
    }
    if (norm3(p) > cfg_.max_position || norm3(v) > cfg_.max_linear_velocity ||
        norm3(w) > cfg_.max_angular_velocity) {
      return ResetReason::OutOfBounds;
    }
    return ResetReason::None;
  };
  ResetReason worst = ResetReason::None;
  for (dBodyID b : bodies_) {
    const ResetReason r = check(b);
    if (r == ResetReason::NonFinite) return r;
    if (r != ResetReason::None) worst = r;
  }
  for (dBodyID b : object_bodies_) {
    const ResetReason r = check(b);
    if (r == ResetReason::NonFinite) return r;
    if (r != ResetReason::None) worst = r;
  }
  // Joint angles and rates follow from finite body poses and velocities.
  return worst;
}

void OdeEnv::writeState(BatchStateData& out, int e) {
  const int nl = out.num_links, nj = out.num_joints, nf = out.num_finger_segments, ns = out.num_ft_sensors;
  const auto& links = robot_.links();
  for (int l = 0; l < nl; ++l) {
    float* pose = &out.link_pose[(e * nl + l) * 7];
    float* tw = &out.link_twist[(e * nl + l) * 6];
    if (!bodies_[l]) {
      std::fill(pose, pose + 7, 0.f);
      pose[3] = 1.f;
      std::fill(tw, tw + 6, 0.f);
      continue;
    }
    const Eigen::Isometry3d t = bodyToLink(bodies_[l], links[l].mass);
    const Eigen::Quaterniond q(t.linear());
    pose[0] = static_cast<float>(t.translation().x());
    pose[1] = static_cast<float>(t.translation().y());
    pose[2] = static_cast<float>(t.translation().z());
    pose[3] = static_cast<float>(q.w());
    pose[4] = static_cast<float>(q.x());
    pose[5] = static_cast<float>(q.y());
    pose[6] = static_cast<float>(q.z());
    const dReal* v = dBodyGetLinearVel(bodies_[l]);
    const dReal* w = dBodyGetAngularVel(bodies_[l]);
    // Velocity of the link origin: v_com + w x (origin - com).
    const Eigen::Vector3d wv(w[0], w[1], w[2]);
    const Eigen::Vector3d vo = Eigen::Vector3d(v[0], v[1], v[2]) + wv.cross(-(t.linear() * links[l].mass.com));
    for (int a = 0; a < 3; ++a) {
      tw[a] = static_cast<float>(vo[a]);
      tw[3 + a] = static_cast<float>(wv[a]);
    }
  }
  const auto& rc = cfg_.randomization;
  const double obs_std = rc.enabled ? (1.0 - calm_) * std::sqrt(rc.observation_noise_variance) : 0.0;
  for (int k = 0; k < nj; ++k) {
    double q = dJointGetHingeAngle(joints_[moving_[k]]);
    double qd = dJointGetHingeAngleRate(joints_[moving_[k]]);
    if (obs_std > 0) {
      q += obs_std * noise_();
      qd += obs_std * noise_();
    }
    out.joint_position[e * nj + k] = static_cast<float>(q);
    out.joint_velocity[e * nj + k] = static_cast<float>(qd);
    out.joint_effort[e * nj + k] = static_cast<float>(applied_effort_[k]);
  }
  const int na = out.num_actuated;
  for (int a = 0; a < na; ++a) {
    const double limit = robot_.joints()[robot_.actuatedJoints()[a]].effort;
    out.applied_effort[e * na + a] = static_cast<float>(applied_command_[a]);
    out.applied_action[e * na + a] = limit > 0 ? static_cast<float>(applied_command_[a] / limit) : 0.f;
  }
  for (int s = 0; s < nf; ++s) {
    for (int a = 0; a < 3; ++a) {
      out.finger_contact_force[(e * nf + s) * 3 + a] = static_cast<float>(segment_force_[s][a]);
      out.finger_object_force[(e * nf + s) * 3 + a] = static_cast<float>(segment_object_force_[s][a]);
    }
  }
  const auto& ft = robot_.ftSensorLinks();
  for (int s = 0; s < ns; ++s) {
    const Eigen::Matrix3d r = linkPose(ft[s]).linear();
    const dJointFeedback& fb = ft_feedback_[s];
    const Eigen::Vector3d f = r.transpose() * Eigen::Vector3d(fb.f1[0], fb.f1[1], fb.f1[2]);
    const Eigen::Vector3d t = r.transpose() * Eigen::Vector3d(fb.t1[0], fb.t1[1], fb.t1[2]);
    for (int a = 0; a < 3; ++a) {
      out.ft_sensor[(e * ns + s) * 6 + a] = static_cast<float>(f[a]);
      out.ft_sensor[(e * ns + s) * 6 + 3 + a] = static_cast<float>(t[a]);
    }
  }
  float* op = &out.object_pose[e * 7];
  float* ot = &out.object_twist[e * 6];
  if (object_) {
    const Eigen::Isometry3d t = bodyToLink(object_bodies_[0], object_->links()[0].mass);
    const Eigen::Quaterniond q(t.linear());
    const float vals[7] = {float(t.translation().x()), float(t.translation().y()), float(t.translation().z()),
                           float(q.w()), float(q.x()), float(q.y()), float(q.z())};
    std::copy(vals, vals + 7, op);
    const dReal* v = dBodyGetLinearVel(object_bodies_[0]);
    const dReal* w = dBodyGetAngularVel(object_bodies_[0]);
    for (int a = 0; a < 3; ++a) {
      ot[a] = static_cast<float>(v[a]);
      ot[3 + a] = static_cast<float>(w[a]);
    }
  } else {
    std::fill(op, op + 7, 0.f);
    op[3] = 1.f;
    std::fill(ot, ot + 6, 0.f);
  }
  for (int k = 0; k < kNumContactKinds; ++k) {
    out.penetration[e * kNumContactKinds + k] = static_cast<float>(penetration_[k]);
    out.contact_points[e * kNumContactKinds + k] = static_cast<std::uint16_t>(std::min(contact_points_[k], 65535));
  }
  out.episode_step[e] = static_cast<std::uint32_t>(episode_step_);
  out.episode_start[e] = episode_start_ ? 1 : 0;
  out.reset_reason[e] = static_cast<std::uint8_t>(episode_start_ ? reset_reason_ : ResetReason::None);
  out.held[e] = held_ ? 1 : 0;
  out.assist_force[e] = static_cast<float>(assist_force_);
  out.start_pose[e] = static_cast<std::int16_t>(start_pose_);
  episode_start_ = false;
}

}  // namespace humanoid_skills::sim
