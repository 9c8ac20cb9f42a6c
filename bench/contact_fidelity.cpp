// bench/contact_fidelity: how far bodies sink into each other, ODE (config/sim.yaml contacts) next
// to the same URDF in MuJoCo (its default soft contacts), in one run, on three scenes:
//   supine  the full72 body in its neutral pose dropped 2 mm onto the ground, held by a PD on its
//           start pose, resting 3 s (pelvis, knees, hands on the ground);
//   kneel   the body upright on its knees (knees 90 deg, shins flat), held by the same PD, 3 s;
//   grip_6cm / grip_12cm  the pelvis pinned, the right arm placed so that the open right hand
//           faces down 5 mm above a cube resting on the ground; the fingers close with full torque
//           (0.4 s after the start), then a shoulder joint lifts the hand (from 1.4 s), 3 s in all.
// Per scene and engine: the per-step deepest overlap of each contact kind (robot-object,
// robot-ground, object-ground; p50 / p99 / max over the steps with such a contact, from 0.25 s on),
// the resting heights (pelvis, knees, palms at the end), the lowest cube centre while the cube
// still rested (before the lift) against its half edge, and the cube's rise by the end.
// Last, raw stepping (8 envs, 1 thread, random torques) with the earlier contacts (surface layer
// 1 cm, max correcting velocity 0.2 m/s, ERP 0.2 / CFM 1e-4, 4 points per pair) against today's.
//
// Usage: contact_fidelity [--seconds S] [--rounds R] [--package-root DIR]
//   trials of other ODE contacts in the scenes (and one more throughput row with them):
//   [--layer M] [--offset M] [--max-correcting-vel M/S] [--stiffness N/M] [--damping NS/M] [--points N] [--iterations N]
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "mujoco_humanoid.h"
#include "ode_rate.h"
#include "humanoid_skills/sim/contact_model.h"
#include "humanoid_skills/sim/env_batch.h"

using namespace humanoid_skills;

namespace {

constexpr double kDt = 0.005;
constexpr int kSteps = 600;      // 3 s
constexpr int kSkip = 50;        // the first 0.25 s (the drop) is not summarised
constexpr int kCloseStep = 80;   // grip: fingers close
constexpr int kLiftStep = 280;   // grip: the lift starts
constexpr int kLiftSteps = 200;
sim::ContactConfig gContact;     // the ODE contacts of the scenes (config defaults; --layer etc. override)
bool gContactOverridden = false; // a contact flag was given
int gIterations = 4;
double kAnkle = -0.9;             // kneel: ankle_y (plantar flexion lays the feet along the shins)

struct Scene {
  std::string name;
  bool grip = false;
  double cube_edge = 0.12;
  double cube_mass = 0.5184;
};

// What a scene leaves behind, per engine.
struct Result {
  sim::PenetrationStats pen;
  double pelvis_z = 0, knee_z = 0, palm_z = 0;  // at the end (knees, palms: mean of both sides)
  double cube_low = 1e9;                        // lowest cube centre while it rests (m)
  double cube_rise = 0;                         // cube centre z at the end minus at the start
  std::string note;
};

// The start of a scene, written by the ODE side and copied into MuJoCo.
struct Start {
  std::vector<double> q;            // moving-joint order
  Eigen::Isometry3d root, cube;
  std::vector<char> pinned;         // per moving joint: held kinematically (grip: the rest of the body)
  std::vector<char> closing;        // per moving joint: a finger flexion joint that closes the grip
  int lift_joint = -1;              // moving-joint index of the lifting shoulder joint
  double lift_sign = 1;
};

// PD toward `target` (kp = 10 tau_max per rad, kd = 0.1 tau_max per rad/s), clamped to tau_max;
// closing joints get +tau_max from kCloseStep on; the lift joint's target ramps 0.8 rad.
std::vector<double> script(const Start& st, const std::vector<double>& limits, const std::vector<double>& q,
                           const std::vector<double>& qd, int step) {
  std::vector<double> tau(q.size(), 0.0);
  for (std::size_t k = 0; k < q.size(); ++k) {
    double target = st.q[k];
    if (static_cast<int>(k) == st.lift_joint && step >= kLiftStep) {
      target += st.lift_sign * 0.8 * std::min(1.0, (step - kLiftStep) / double(kLiftSteps));
    }
    double t = limits[k] * (10.0 * (target - q[k]) - 0.1 * qd[k]);
    if (st.closing[k] && step >= kCloseStep) t = limits[k];
    tau[k] = std::clamp(t, -limits[k], limits[k]);
  }
  return tau;
}

const std::vector<std::string> kRightArm = {"r_shoulder_x", "r_shoulder_y", "r_shoulder_z", "r_elbow",
                                            "r_wrist_x", "r_wrist_y", "r_wrist_z"};

bool isRightArm(const model::Joint& j) {
  return std::find(kRightArm.begin(), kRightArm.end(), j.name) != kRightArm.end();
}
bool isRightFinger(const model::Joint& j) { return model::claimCovers("right_fingers", j); }
// The finger joints that close the grip: every right-finger joint but the abductions.
bool isFlexion(const model::Joint& j) { return isRightFinger(j) && j.name.find("_abd") == std::string::npos; }

sim::SimConfig sceneConfig(const Scene& sc) {
  sim::SimConfig c;
  c.num_envs = 1;
  c.num_threads = 1;
  c.episode_length = 0;
  c.randomization.enabled = false;
  c.joint_range_fraction = 0.0;
  c.contact = gContact;
  c.solver_iterations = gIterations;
  c.object_urdf = sc.cube_edge < 0.1 ? "urdf/objects/cube_small.urdf" : "urdf/objects/cube.urdf";
  if (sc.grip) {
    c.fix_root = true;
    c.moving_joints = kRightArm;
    c.moving_joints.push_back("right_fingers");
  }
  return c;
}

// Grip: an arm pose (random search over the 7 arm joints with forward kinematics) in which the
// right palm faces down with the fingers horizontal, 5 mm above a cube resting on the ground
// (3 cm toward the fingertips) clear of the rest of the body: the fingers close over its sides.
bool gripPose(const model::RobotModel& robot, const Scene& sc, Start& st) {
  const auto& moving = robot.movingJoints();
  const model::HandPoint* palm = nullptr;
  for (const auto& h : robot.hands()) {
    if (h.side == model::Side::Right) palm = &h;
  }
  const int middle = robot.linkIndex("r_middle_mcp_flex_link");
  if (!palm || middle < 0) return false;
  std::vector<int> arm;
  for (std::size_t k = 0; k < moving.size(); ++k) {
    if (isRightArm(robot.joints()[moving[k]])) arm.push_back(static_cast<int>(k));
  }
  const double half = sc.cube_edge / 2;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  double best = 1e9;
  std::vector<double> q = st.q, best_q;
  Eigen::Vector3d best_c;
  for (int it = 0; it < 40000; ++it) {
    for (int k : arm) {
      const auto& j = robot.joints()[moving[k]];
      q[k] = j.lower + (j.upper - j.lower) * u(rng);
    }
    const auto f = robot.forwardKinematics(q);
    const Eigen::Isometry3d pw = st.root * f[palm->link];
    const Eigen::Vector3d h = pw * palm->point, n = pw.linear() * palm->normal;
    const Eigen::Vector3d fd = ((st.root * f[middle]).translation() - pw.translation()).normalized();
    const Eigen::Vector3d c = h + n * (half + 0.005) + fd * 0.03;  // under the fingers' closing arc
    double score = std::abs(n.z() + 1) + std::abs(fd.z()) + 20 * std::abs(c.z() - half);
    if (score >= best) continue;
    // Clear of the body: every link origin but the palm's and the fingers' well away from the
    // cube, and the arm above the ground.
    bool clear = true;
    for (std::size_t l = 0; l < f.size() && clear; ++l) {
      const std::string& ln = robot.links()[l].name;
      const Eigen::Vector3d o = (st.root * f[l]).translation();
      const int pj = robot.links()[l].parent_joint;
      const bool hand = static_cast<int>(l) == palm->link || (pj >= 0 && isRightFinger(robot.joints()[pj]));
      const bool arm = !hand && pj >= 0 && isRightArm(robot.joints()[pj]);
      if (arm && o.z() < 0.06) clear = false;
      if (hand && o.z() < 0.015) clear = false;
      if (!hand && ln.rfind("r_wrist", 0) != 0 && (o - c).norm() < 1.8 * half + 0.12) clear = false;
    }
    if (!clear) continue;
    best = score;
    best_q = q;
    best_c = c;
  }
  if (best_q.empty()) return false;
  st.q = best_q;
  st.cube = Eigen::Isometry3d::Identity();
  st.cube.translation() = Eigen::Vector3d(best_c.x(), best_c.y(), half + 0.0005);
  // The lift: the shoulder joint and sign that raise the palm most per radian.
  const double z0 = (st.root * robot.forwardKinematics(st.q)[palm->link]).translation().z();
  double rise = 0;
  for (std::size_t k = 0; k < moving.size(); ++k) {
    if (robot.joints()[moving[k]].name.rfind("r_shoulder", 0) != 0) continue;
    for (const double s : {1.0, -1.0}) {
      std::vector<double> qq = st.q;
      qq[k] += s * 0.3;
      const double z = (st.root * robot.forwardKinematics(qq)[palm->link]).translation().z();
      if (z - z0 > rise) {
        rise = z - z0;
        st.lift_joint = static_cast<int>(k);
        st.lift_sign = s;
      }
    }
  }
  return true;
}

// Resting heights from link world poses.
template <class Pose>
void heights(const model::RobotModel& robot, Pose pose, Result& r) {
  r.pelvis_z = pose(0).z();
  r.knee_z = 0.5 * (pose(robot.linkIndex("l_shin")).z() + pose(robot.linkIndex("r_shin")).z());
  r.palm_z = 0.5 * (pose(robot.linkIndex("l_palm")).z() + pose(robot.linkIndex("r_palm")).z());
}

Result runOde(const Scene& sc, sim::EnvBatch* b, Start& st) {
  Result r;
  sim::OdeEnv& env = b->env(0);
  const auto& robot = b->robot();
  const auto& moving = robot.movingJoints();
  st.q = env.jointPositions();
  st.root = env.linkPose(0);
  st.pinned.assign(moving.size(), 0);
  st.closing.assign(moving.size(), 0);
  if (sc.name == "kneel") {
    auto set = [&](const std::string& n, double v) {
      for (std::size_t k = 0; k < moving.size(); ++k) {
        if (robot.joints()[moving[k]].name == n) st.q[k] = v;
      }
    };
    // Sitting on the heels: thighs 59 deg forward of vertical, knees folded to 2.55 rad, so the shins
    // lie flat behind the knees and the pelvis sits above them; the torso stays upright.
    for (const char* side : {"l_", "r_"}) {
      set(std::string(side) + "hip_y", -1.0);
      set(std::string(side) + "knee", 2.55);
      set(std::string(side) + "ankle_y", kAnkle);
    }
    // Upright, lifted so that the lowest point is 2 mm above the ground (as a reset does).
    Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
    up.translation().z() = 2.0;
    env.setJointPositions(st.q, up);
    double low = 1e9;
    for (int i = 0; i < 4000; ++i) {  // find the height by lowering until a contact appears
      up.translation().z() = 2.0 - i * 0.0005;
      env.setJointPositions(st.q, up);
      if (env.contactPoints(static_cast<int>(sim::ContactKind::RobotGround)) > 0) {
        low = up.translation().z() + 0.0025;
        break;
      }
    }
    up.translation().z() = low;
    env.setJointPositions(st.q, up);
    st.root = up;
  }
  if (sc.grip) {
    if (!gripPose(robot, sc, st)) {
      r.note = "no arm pose found";
      return r;
    }
    for (std::size_t k = 0; k < moving.size(); ++k) {
      const auto& j = robot.joints()[moving[k]];
      st.pinned[k] = !isRightArm(j) && !isRightFinger(j);
      st.closing[k] = isFlexion(j);
    }
    env.setJointPositions(st.q, st.root);
    env.setObjectPose(st.cube);
  } else {
    // The cube rests on the ground 1 m to the left of the pelvis, clear of the body.
    st.cube = Eigen::Isometry3d::Identity();
    st.cube.translation() = Eigen::Vector3d(st.root.translation().x(), st.root.translation().y() + 1.0, sc.cube_edge / 2 + 0.0005);
    env.setObjectPose(st.cube);
  }
  std::vector<double> limits;
  for (int j : moving) limits.push_back(robot.joints()[j].effort);
  const double cube_z0 = b->state().object_pose[2];
  std::vector<float> cmd(moving.size());
  for (int step = 0; step < kSteps; ++step) {
    const auto q = env.jointPositions();
    std::vector<double> qd(q.size());
    for (std::size_t k = 0; k < q.size(); ++k) qd[k] = b->state().joint_velocity[k];
    const auto tau = script(st, limits, q, qd, step);
    for (std::size_t k = 0; k < tau.size(); ++k) cmd[k] = static_cast<float>(tau[k]);
    b->setCommand(cmd.data(), cmd.size());
    b->step();
    const auto& s = b->state();
    if (step >= kSkip) r.pen.addBatch(s.penetration.data(), s.contact_points.data(), 1);
    if (step < (sc.grip ? kLiftStep : kSteps)) r.cube_low = std::min(r.cube_low, double(s.object_pose[2]));
  }
  r.cube_rise = b->state().object_pose[2] - cube_z0;
  heights(robot, [&](int l) { return env.linkPose(l).translation(); }, r);
  return r;
}

// MuJoCo: the same start, script and measures. Pinned joints and the pinned root are set back to
// the start after every step (ODE makes those links kinematic).
Result runMujoco(const Scene& sc, const std::string& root, const Start& st, const model::RobotModel& robot) {
  Result r;
  mjModel* m = bench::loadMujocoHumanoid(root, r.note, sc.cube_edge, sc.cube_mass);
  if (!m) return r;
  mjData* d = mj_makeData(m);
  const auto& moving = robot.movingJoints();
  std::vector<int> qadr, dadr;
  for (int j : moving) {
    const int id = mj_name2id(m, mjOBJ_JOINT, robot.joints()[j].name.c_str());
    qadr.push_back(m->jnt_qposadr[id]);
    dadr.push_back(m->jnt_dofadr[id]);
  }
  const int pel = mj_name2id(m, mjOBJ_JOINT, "pelvis_free"), cub = mj_name2id(m, mjOBJ_JOINT, "cube_free");
  auto setFree = [&](int jid, const Eigen::Isometry3d& t) {
    double* p = d->qpos + m->jnt_qposadr[jid];
    const Eigen::Quaterniond q(t.linear());
    const double v[7] = {t.translation().x(), t.translation().y(), t.translation().z(), q.w(), q.x(), q.y(), q.z()};
    std::copy(v, v + 7, p);
    std::fill(d->qvel + m->jnt_dofadr[jid], d->qvel + m->jnt_dofadr[jid] + 6, 0.0);
  };
  setFree(pel, st.root);
  setFree(cub, st.cube);
  for (std::size_t k = 0; k < moving.size(); ++k) d->qpos[qadr[k]] = st.q[k];
  mj_forward(m, d);
  std::vector<double> limits;
  for (int j : moving) limits.push_back(robot.joints()[j].effort);
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  const int cube_body = mj_name2id(m, mjOBJ_BODY, "cube");
  const double cube_z0 = d->qpos[m->jnt_qposadr[cub] + 2];
  std::vector<double> q(moving.size()), qd(moving.size());
  for (int step = 0; step < kSteps; ++step) {
    for (std::size_t k = 0; k < moving.size(); ++k) {
      q[k] = d->qpos[qadr[k]];
      qd[k] = d->qvel[dadr[k]];
    }
    const auto tau = script(st, limits, q, qd, step);
    for (std::size_t k = 0; k < moving.size(); ++k) d->qfrc_applied[dadr[k]] = tau[k];
    mj_step(m, d);
    if (sc.grip) {
      setFree(pel, st.root);
      for (std::size_t k = 0; k < moving.size(); ++k) {
        if (!st.pinned[k]) continue;
        d->qpos[qadr[k]] = st.q[k];
        d->qvel[dadr[k]] = 0;
      }
      mj_forward(m, d);
    }
    if (step >= kSkip) {
      double depth[sim::kNumContactKinds] = {0, 0, 0};
      std::uint16_t count[sim::kNumContactKinds] = {0, 0, 0};
      for (int i = 0; i < d->ncon; ++i) {
        const mjContact& c = d->contact[i];
        const bool ground = c.geom1 == floor || c.geom2 == floor;
        const bool cube = m->geom_bodyid[c.geom1] == cube_body || m->geom_bodyid[c.geom2] == cube_body;
        const int kind = static_cast<int>(cube && ground ? sim::ContactKind::ObjectGround
                                          : cube         ? sim::ContactKind::RobotObject
                                                         : sim::ContactKind::RobotGround);
        depth[kind] = std::max(depth[kind], -c.dist);
        ++count[kind];
      }
      for (int k = 0; k < sim::kNumContactKinds; ++k) r.pen.add(k, depth[k], count[k]);
    }
    if (step < (sc.grip ? kLiftStep : kSteps)) r.cube_low = std::min(r.cube_low, d->qpos[m->jnt_qposadr[cub] + 2]);
  }
  r.cube_rise = d->qpos[m->jnt_qposadr[cub] + 2] - cube_z0;
  heights(robot, [&](int l) {
    const int id = mj_name2id(m, mjOBJ_BODY, robot.links()[l].name.c_str());
    return Eigen::Vector3d(d->xpos[3 * id], d->xpos[3 * id + 1], d->xpos[3 * id + 2]);
  }, r);
  mj_deleteData(d);
  mj_deleteModel(m);
  return r;
}

void printRow(const std::string& scene, const char* engine, const Result& r, double half) {
  if (!r.note.empty()) {
    std::printf("| %s | %s | %s |\n", scene.c_str(), engine, r.note.c_str());
    return;
  }
  std::printf("| %s | %s |", scene.c_str(), engine);
  for (int k = 0; k < sim::kNumContactKinds; ++k) {
    if (r.pen.count(k) == 0) {
      std::printf(" - |");
    } else {
      std::printf(" %.2f / %.2f / %.2f |", 1e3 * r.pen.quantile(k, 0.5), 1e3 * r.pen.quantile(k, 0.99), 1e3 * r.pen.max(k));
    }
  }
  std::printf(" %.3f | %.3f | %.3f | %+.1f | %+.1f |\n", r.pelvis_z, r.knee_z, r.palm_z, 1e3 * (r.cube_low - half),
              1e3 * r.cube_rise);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 2.0;
  int rounds = 3;
  std::string root = HS_PACKAGE_ROOT;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--ankle")) kAnkle = std::atof(argv[i + 1]);
    for (const char* flag : {"--layer", "--offset", "--max-correcting-vel", "--stiffness", "--damping", "--points"}) {
      if (!std::strcmp(argv[i], flag)) gContactOverridden = true;
    }
    if (!std::strcmp(argv[i], "--layer")) gContact.surface_layer = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--offset")) gContact.contact_offset = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--max-correcting-vel")) gContact.max_correcting_vel = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--stiffness")) gContact.stiffness = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--damping")) gContact.damping = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--points")) gContact.max_contacts = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--iterations")) gIterations = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--rounds")) rounds = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--package-root")) root = argv[i + 1];
  }
  const std::vector<Scene> scenes = {{"supine"}, {"kneel"}, {"grip_6cm", true, 0.06, 0.0648}, {"grip_12cm", true, 0.12, 0.5184}};
  const sim::ContactConfig& k = gContact;
  const auto soft = sim::contactErpCfm(k.stiffness, k.damping, kDt);
  std::printf("contact_fidelity: ODE contacts surface layer %.1f mm, max correcting vel %.2f m/s, stiffness %.3g N/m, "
              "damping %.3g N s/m (ERP %.3f, CFM %.2e), %d points per pair; MuJoCo 2.2 default soft contacts\n\n",
              1e3 * k.surface_layer, k.max_correcting_vel, k.stiffness, k.damping, soft.erp, soft.cfm, k.max_contacts);
  std::printf("penetration mm, p50 / p99 / max over the steps with a contact of the kind (from 0.25 s); heights m at "
              "3 s; cube low: lowest centre while resting minus half edge (mm); rise: cube centre at 3 s minus start (mm)\n\n");
  std::printf("| scene | engine | robot-object | robot-ground | object-ground | pelvis z | knees z | palms z | cube low | cube rise |\n"
              "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::vector<std::pair<double, double>> p99;  // (ODE, MuJoCo) worst kind per scene
  for (const auto& sc : scenes) {
    std::fprintf(stderr, "scene %s ...\n", sc.name.c_str());
    Start st;
    const auto batch = sim::EnvBatch::create(sceneConfig(sc), root);
    const Result ode = runOde(sc, batch.get(), st);
    Result mj;
    if (ode.note.empty()) mj = runMujoco(sc, root, st, batch->robot());
    else mj.note = "not run (no ODE start)";
    printRow(sc.name, "ODE", ode, sc.cube_edge / 2);
    printRow(sc.name, "MuJoCo", mj, sc.cube_edge / 2);
    double wo = 0, wm = 0;
    for (int kk = 0; kk < sim::kNumContactKinds; ++kk) {
      wo = std::max(wo, ode.pen.quantile(kk, 0.99));
      wm = std::max(wm, mj.pen.quantile(kk, 0.99));
    }
    p99.push_back({wo, wm});
  }
  std::printf("\n| scene | ODE worst-kind p99 mm | MuJoCo worst-kind p99 mm | ODE / MuJoCo |\n|---|---:|---:|---:|\n");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    std::printf("| %s | %.2f | %.2f | %.2fx |\n", scenes[i].name.c_str(), 1e3 * p99[i].first, 1e3 * p99[i].second,
                p99[i].second > 0 ? p99[i].first / p99[i].second : NAN);
  }

  // The cost of the contacts: today's against the earlier ones, interleaved rounds, 8 envs, 1 thread.
  sim::SimConfig now;
  now.num_threads = 1;
  now.num_envs = 8;
  sim::SimConfig before = now;
  before.contact.surface_layer = 0.01;
  before.contact.max_correcting_vel = 0.2;
  before.contact.stiffness = 0.2 / (kDt * 1e-4);   // ERP 0.2, CFM 1e-4
  before.contact.damping = (1 - 0.2) / 1e-4;
  before.contact.max_contacts = 4;
  before.contact.contact_offset = 0;     // contacts only on overlap
  before.deep_contact_iterations = 0;    // 4 iterations always
  before.refine_depth = 0;               // no step refinement
  sim::SimConfig unrefined = now;
  unrefined.refine_depth = 0;
  sim::SimConfig on_impact = now;
  on_impact.deep_contact_on_impact = true;
  sim::SimConfig trial = now;  // the scenes' contacts, where --layer, --offset etc. changed them
  trial.contact = gContact;
  const bool overridden = gContactOverridden;
  std::vector<double> rb, rn, ru, ri, rt;
  for (int i = 0; i < rounds; ++i) {
    std::fprintf(stderr, "throughput round %d/%d ...\n", i + 1, rounds);
    rb.push_back(bench::configRate(before, root, seconds));
    rn.push_back(bench::configRate(now, root, seconds));
    ru.push_back(bench::configRate(unrefined, root, seconds));
    ri.push_back(bench::configRate(on_impact, root, seconds));
    if (overridden) rt.push_back(bench::configRate(trial, root, seconds));
  }
  std::printf("\n| contacts (8 envs, 1 thread, median of %d x %.1f s) | env-steps/s | ratio |\n|---|---:|---:|\n", rounds, seconds);
  std::printf("| earlier (1 cm layer, 0.2 m/s, ERP 0.2 / CFM 1e-4, 4 points, no offset, 4 iterations) | %.0f | 1.00 |\n", median(rb));
  std::printf("| today without the step refinement (refine_depth 0) | %.0f | %.2fx |\n", median(ru), median(ru) / median(rb));
  std::printf("| today, with the deep iterations on every predicted impact too (deep_contact_on_impact true) | %.0f | %.2fx |\n", median(ri), median(ri) / median(rb));
  std::printf("| today (config/sim.yaml) | %.0f | %.2fx |\n", median(rn), median(rn) / median(rb));
  if (overridden) std::printf("| the scenes' contacts of this run (command-line overrides) | %.0f | %.2fx |\n", median(rt), median(rt) / median(rb));
  std::printf("\ntargets: p99 <= 5 mm and max <= 10 mm per kind; ODE p99 within 2x of MuJoCo's; today >= 15000 env-steps/s\n");
  return 0;
}
