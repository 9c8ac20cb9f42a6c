#include "humanoid_skills/reward/milestones.h"

#include <algorithm>
#include <cmath>

#include "humanoid_skills/common/pose_array.h"

namespace humanoid_skills::reward {
namespace {

using features::EnvFeatures;
using Vec3 = Eigen::Vector3d;

// Best hand's value of a score (the scores do not prefer a hand; paper, Conclusions).
double bestHand(const MilestoneInput& in, int score) {
  if (!in.features) return 0.0;
  return std::max(in.features->scores[0][score], in.features->scores[1][score]);
}

double rollOverHalfway(const MilestoneInput& in, const MilestoneParams&) { return in.root.linear()(2, 1); }
double rolledOver(const MilestoneInput& in, const MilestoneParams&) { return -in.root.linear()(2, 0); }
double headUp(const MilestoneInput& in, const MilestoneParams&) { return in.head.linear()(2, 2); }
double headObjectAlignment(const MilestoneInput& in, const MilestoneParams&) {
  const Vec3 d = in.object_position - in.head.translation();
  const double n = d.norm();
  return n > 1e-9 ? in.head.linear().col(0).dot(d / n) : 0.0;
}
double headObjectProximity(const MilestoneInput& in, const MilestoneParams& p) {
  const double e = (in.object_position - in.head.translation()).norm() - p.arm_length;
  return std::exp(-p.alpha * e * e);
}
double handObjectProximity(const MilestoneInput& in, const MilestoneParams&) {
  return bestHand(in, features::kHandObjectProximity);
}
double interiorNormalAlignment(const MilestoneInput& in, const MilestoneParams&) {
  return bestHand(in, features::kInteriorNormalAlignment);
}
double fingerObjectProximity(const MilestoneInput& in, const MilestoneParams&) {
  return bestHand(in, features::kFingerObjectProximity);
}
double objectFingerProximity(const MilestoneInput& in, const MilestoneParams&) {
  return bestHand(in, features::kObjectFingerProximity);
}
double encapsulation(const MilestoneInput& in, const MilestoneParams&) { return bestHand(in, features::kEncapsulation); }
double contactFraction(const MilestoneInput& in, const MilestoneParams&) {
  return bestHand(in, features::kContactFraction);
}
// Stand-up graph (roll -> kneel -> stand -> walk).
double kneel(const MilestoneInput& in, const MilestoneParams& p) {
  const double dz = in.root.translation().z() - p.kneel_pelvis_height;
  double knees = 0.0;
  for (const Vec3& k : in.knees) knees += std::exp(-20.0 * std::max(0.0, k.z() - 0.08));
  knees = in.knees.empty() ? 0.0 : knees / in.knees.size();
  const double upright = p.kneel_upright ? std::max(0.0, in.torso.linear()(2, 2)) : 1.0;
  double thighs = 1.0;
  if (p.kneel_thighs_upright) {
    thighs = 0.0;
    const Vec3 lateral = in.root.linear().col(1);  // the hips' offset from the pelvis lies along it
    for (const Vec3& k : in.knees) {
      Vec3 u = in.root.translation() - k;
      u -= u.dot(lateral) * lateral;
      const double n = u.norm();
      thighs += n > 1e-9 ? std::pow(std::max(0.0, u.z() / n), 4) : 0.0;
    }
    thighs = in.knees.empty() ? 0.0 : thighs / in.knees.size();
  }
  return std::exp(-20.0 * dz * dz) * knees * upright * thighs;
}
// Kneeling tall: the kneel with the torso and the thighs upright whatever the graph's keys say, so
// that a graph can hold the plain kneel (on all fours too) and this one as its next milestone.
double tallKneel(const MilestoneInput& in, const MilestoneParams& p) {
  MilestoneParams q = p;
  q.kneel_upright = q.kneel_thighs_upright = true;
  return kneel(in, q);
}
// Standing: the head high, the torso upright, both feet on the ground and the knees off it (a
// kneeling body holds its head near 0.85 x standing height too, but on its knees). The head factor
// runs from 0 at a quarter of the standing height to 1 at the standing height and is 0.8 (the stand
// graphs' passing score) at 0.85 of it, so that a pass needs the head above 0.85 x standing height
// whatever the other factors; a deep squat with the feet down and the torso upright does not pass.
double stand(const MilestoneInput& in, const MilestoneParams& p) {
  const double h = std::clamp((in.head.translation().z() / p.standing_head_height - 0.25) / 0.75, 0.0, 1.0);
  double feet = 0.0, knees = 0.0;
  for (const Vec3& f : in.feet) feet += std::exp(-20.0 * std::max(0.0, f.z() - p.foot_ground_height));
  for (const Vec3& k : in.knees) knees += std::clamp((k.z() - p.knee_clear_height) / p.knee_clear_height, 0.0, 1.0);
  feet = in.feet.empty() ? 0.0 : feet / in.feet.size();
  knees = in.knees.empty() ? 0.0 : knees / in.knees.size();
  return h * std::max(0.0, in.torso.linear()(2, 2)) * feet * knees;
}
// Walking: the pelvis at the target speed toward the heading, while standing (the stand
// expression is a factor, so a body that slides or crawls forward lying down earns nothing).
double walk(const MilestoneInput& in, const MilestoneParams& p) {
  const Eigen::Vector2d dir = p.heading.normalized();
  const double v = in.root_velocity.x() * dir.x() + in.root_velocity.y() * dir.y();
  const double e = v - p.walk_speed;
  return std::exp(-4.0 * e * e) * stand(in, p);
}

}  // namespace

const std::vector<MilestoneDef>& milestoneCatalog() {
  static const std::vector<MilestoneDef> c = {
      {"roll_over_halfway", -1, 1, "y_root . z (lateral axis of the root points up)", rollOverHalfway},
      {"rolled_over", -1, 1, "-x_root . z (anterior axis of the root points down)", rolledOver},
      {"head_up", -1, 1, "z_head . z (superior axis of the head points up)", headUp},
      {"head_object_alignment", -1, 1, "x_head . (o_object - o_head) / |o_object - o_head|", headObjectAlignment},
      {"head_object_proximity", 0, 1, "exp(-alpha (|o_object - o_head| - L_arm)^2)", headObjectProximity},
      {"hand_object_proximity", 0, 1, "I(h), best hand", handObjectProximity},
      {"interior_normal_alignment", -1, 1, "mean_j -n_f . n_obj, best hand", interiorNormalAlignment},
      {"finger_object_proximity", 0, 1, "mean_j I(f_j), best hand", fingerObjectProximity},
      {"object_finger_proximity", 0, 1, "mean_k exp(-alpha min_j |f_j - Omega_k|), best hand", objectFingerProximity},
      {"encapsulation", 0, 1, "exp(-alpha |c_obj - c_fingers|), best hand", encapsulation},
      {"contact_fraction", 0, 1, "share of finger segments with |F| > F_threshold, best hand", contactFraction},
      {"kneel", 0, 1,
       "exp(-20 (z_pelvis - z_kneel)^2) x mean_knees exp(-20 max(0, z_knee - 0.08)) "
       "[x max(0, z_torso . z) with kneel_upright] "
       "[x mean_knees max(0, u . z)^4 with kneel_thighs_upright; u: o_pelvis - o_knee without its y_root part, unit]",
       kneel},
      {"tall_kneel", 0, 1, "kneel with kneel_upright and kneel_thighs_upright (the torso and both thighs upright)", tallKneel},
      {"stand", 0, 1,
       "clamp((z_head / h_stand - 0.25) / 0.75, 0, 1) x max(0, z_torso . z) x mean_feet exp(-20 max(0, z_ankle - h_foot)) "
       "x mean_knees clamp((z_knee - h_knee) / h_knee, 0, 1)",
       stand},
      {"walk", 0, 1, "exp(-4 (v_pelvis . heading - v_target)^2) x stand", walk},
  };
  return c;
}

const MilestoneDef* findMilestone(const std::string& name) {
  for (const auto& m : milestoneCatalog()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

MilestoneLinks MilestoneLinks::fromModel(const model::RobotModel& robot) {
  MilestoneLinks l;
  l.head = robot.headLink() >= 0 ? robot.headLink() : robot.linkIndex("head");
  l.torso = robot.linkIndex("torso");
  for (const char* k : {"l_shin", "r_shin"}) {
    const int i = robot.linkIndex(k);
    if (i >= 0) l.knees.push_back(i);
  }
  for (const char* f : {"l_foot", "r_foot"}) {
    const int i = robot.linkIndex(f);
    if (i >= 0) l.feet.push_back(i);
  }
  if (l.head < 0) l.head = 0;
  if (l.torso < 0) l.torso = 0;
  return l;
}

void MilestoneLinks::extract(const float* lp, const float* lt, const float* op, MilestoneInput& in) const {
  auto frame = [&](int link) { return poseFromArray(lp + 7 * link); };
  in.root = frame(root);
  in.head = frame(head);
  in.torso = frame(torso);
  in.root_velocity = Vec3(lt[6 * root], lt[6 * root + 1], lt[6 * root + 2]);
  in.knees.resize(knees.size());
  for (std::size_t k = 0; k < knees.size(); ++k) in.knees[k] = frame(knees[k]).translation();
  in.feet.resize(feet.size());
  for (std::size_t k = 0; k < feet.size(); ++k) in.feet[k] = frame(feet[k]).translation();
  in.object_position = Vec3(op[0], op[1], op[2]);
}

}  // namespace humanoid_skills::reward
