#include "humanoid_skills/ros/markers.h"

#include <algorithm>

#include "humanoid_skills/render/renderer.h"

namespace humanoid_skills::ros_bridge {

MarkerBuilder::MarkerBuilder(const model::RobotModel& robot, std::string frame)
    : robot_(robot), frame_(std::move(frame)), hands_(features::HandLayout::fromModel(robot)),
      link_slot_(render::EnvRenderer::linkSlots(robot)) {}

std::array<float, 3> MarkerBuilder::isdfColour(double i) {
  const float t = static_cast<float>(std::clamp(i, 0.0, 1.0));
  return {t, 0.15f, 1.0f - t};
}

visualization_msgs::MarkerArray MarkerBuilder::build(const humanoid_skills::BatchState& s, int env,
                                                     const humanoid_skills::BatchFeatures* f,
                                                     const humanoid_skills::OwnerMap* owners) const {
  visualization_msgs::MarkerArray out;
  const std::size_t L = robot_.links().size(), F = robot_.fingerSegments().size();
  if (env < 0 || env >= static_cast<int>(s.num_envs) || s.num_links != L || s.link_pose.size() < (env + 1) * L * 7 ||
      s.finger_contact_force.size() < (env + 1) * F * 3) {
    return out;
  }
  const float* lp = s.link_pose.data() + static_cast<std::size_t>(env) * L * 7;
  auto base = [&](const std::string& ns, int id, int type, double scale) {
    visualization_msgs::Marker m;
    m.header.frame_id = frame_;
    m.header.stamp = s.header.stamp;
    m.ns = ns;
    m.id = id;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = m.scale.z = scale;
    m.color.a = 1.0f;
    return m;
  };
  // Finger segments, coloured by I(f) of the features of this step (grey without them).
  std::array<features::HandInput, 2> hands;
  hands_.extract(lp, s.finger_contact_force.data() + static_cast<std::size_t>(env) * F * 3, hands);
  const bool have_isdf = f && f->num_finger_segments == F && f->finger_isdf.size() >= (env + 1) * F;
  for (int h = 0; h < 2; ++h) {
    const auto& idx = hands_.hands[h].segment_index;
    for (std::size_t j = 0; j < hands[h].points.size() && j < idx.size(); ++j) {
      auto m = base("finger_isdf", idx[j], visualization_msgs::Marker::SPHERE, 0.014);
      m.pose.position.x = hands[h].points[j].x();
      m.pose.position.y = hands[h].points[j].y();
      m.pose.position.z = hands[h].points[j].z();
      if (have_isdf) {
        const auto c = isdfColour(f->finger_isdf[static_cast<std::size_t>(env) * F + idx[j]]);
        m.color.r = c[0];
        m.color.g = c[1];
        m.color.b = c[2];
      } else {
        m.color.r = m.color.g = m.color.b = 0.6f;
      }
      out.markers.push_back(m);
    }
  }
  // Link origins in the colour of their owner.
  const std::size_t A = owners ? owners->num_joints : 0;
  const bool have_owners = owners && env < static_cast<int>(owners->num_envs) && owners->owner.size() >= (env + 1) * A;
  for (std::size_t l = 0; l < L; ++l) {
    auto m = base("owner", static_cast<int>(l), visualization_msgs::Marker::SPHERE, 0.03);
    m.pose.position.x = lp[7 * l];
    m.pose.position.y = lp[7 * l + 1];
    m.pose.position.z = lp[7 * l + 2];
    int owner = -1;
    if (have_owners && link_slot_[l] >= 0 && static_cast<std::size_t>(link_slot_[l]) < A) {
      owner = owners->owner[static_cast<std::size_t>(env) * A + link_slot_[l]];
    }
    const cv::Scalar c = render::EnvRenderer::policyColour(owner);  // BGR, 0..255
    m.color.r = static_cast<float>(c[2] / 255.0);
    m.color.g = static_cast<float>(c[1] / 255.0);
    m.color.b = static_cast<float>(c[0] / 255.0);
    m.color.a = 0.8f;
    out.markers.push_back(m);
  }
  // Legend: one line per policy of the owner map, in its colour, above the root.
  if (have_owners) {
    for (std::size_t p = 0; p < owners->policies.size(); ++p) {
      auto m = base("owner_legend", static_cast<int>(p), visualization_msgs::Marker::TEXT_VIEW_FACING, 0.06);
      m.pose.position.x = lp[0];
      m.pose.position.y = lp[1];
      m.pose.position.z = lp[2] + 0.6 + 0.08 * static_cast<double>(p);
      int joints = 0;
      for (std::size_t j = 0; j < A; ++j) joints += owners->owner[static_cast<std::size_t>(env) * A + j] == static_cast<int>(p);
      m.text = owners->policies[p] + ": " + std::to_string(joints) + " joints";
      const cv::Scalar c = render::EnvRenderer::policyColour(static_cast<int>(p));
      m.color.r = static_cast<float>(c[2] / 255.0);
      m.color.g = static_cast<float>(c[1] / 255.0);
      m.color.b = static_cast<float>(c[0] / 255.0);
      out.markers.push_back(m);
    }
  }
  return out;
}

}  // namespace humanoid_skills::ros_bridge
