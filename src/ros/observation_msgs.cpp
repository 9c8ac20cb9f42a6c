#include "humanoid_skills/ros/observation_msgs.h"

#include "humanoid_skills/common/errors.h"

namespace humanoid_skills::ros_bridge {

humanoid_skills::ObservationLayout layoutToMsg(const control::ObservationLayout& layout) {
  humanoid_skills::ObservationLayout m;
  for (const auto& c : layout.components()) {
    m.names.push_back(c.name);
    m.offsets.push_back(static_cast<std::uint32_t>(c.offset));
    m.sizes.push_back(static_cast<std::uint32_t>(c.size));
    m.element_counts.push_back(static_cast<std::uint32_t>(c.elements.size()));
    m.elements.insert(m.elements.end(), c.elements.begin(), c.elements.end());
  }
  m.total_size = static_cast<std::uint32_t>(layout.size());
  return m;
}

control::ObservationLayout layoutFromMsg(const humanoid_skills::ObservationLayout& m) {
  const std::size_t n = m.names.size();
  std::size_t total_elements = 0;
  for (auto k : m.element_counts) total_elements += k;
  if (m.offsets.size() != n || m.sizes.size() != n || m.element_counts.size() != n || total_elements != m.elements.size()) {
    throw ConfigError("observation_layout: " + std::to_string(n) + " names, " + std::to_string(m.offsets.size()) +
                      " offsets, " + std::to_string(m.sizes.size()) + " sizes, " + std::to_string(m.element_counts.size()) +
                      " element counts, " + std::to_string(m.elements.size()) + " elements do not fit together");
  }
  std::vector<control::Component> cs;
  std::size_t e = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::string> el(m.elements.begin() + e, m.elements.begin() + e + m.element_counts[i]);
    e += m.element_counts[i];
    cs.emplace_back(m.names[i], static_cast<int>(m.offsets[i]), static_cast<int>(m.sizes[i]), std::move(el));
  }
  auto layout = control::ObservationLayout::fromComponents(cs);
  if (layout.size() != static_cast<int>(m.total_size)) {
    throw ConfigError("observation_layout: components sum to " + std::to_string(layout.size()) + ", total_size says " +
                      std::to_string(m.total_size));
  }
  return layout;
}

void buildUnified(const control::ObservationBuilder& builder, const humanoid_skills::BatchState& s,
                  const humanoid_skills::BatchFeatures& f, float* out) {
  control::ObservationInputs in;
  in.num_envs = static_cast<int>(s.num_envs);
  in.link_pose = s.link_pose.data();
  in.link_twist = s.link_twist.data();
  in.joint_position = s.joint_position.data();
  in.joint_velocity = s.joint_velocity.data();
  in.joint_effort = s.joint_effort.data();
  in.finger_force = s.finger_contact_force.data();
  in.ft_sensor = s.ft_sensor.size() == s.num_envs * 24 ? s.ft_sensor.data() : nullptr;
  in.object_pose = s.object_pose.data();
  in.object_twist = s.object_twist.data();
  in.episode_step = s.episode_step.data();
  in.representation = f.representation.empty() ? nullptr : f.representation.data();
  in.prev_action = s.applied_action.data();
  in.prev_torque = s.applied_effort.data();
  in.strength = s.strength;
  builder.build(in, out);
}

}  // namespace humanoid_skills::ros_bridge
