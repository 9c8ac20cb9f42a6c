#include "ros/observation_msgs.h"

namespace humanoid_skills::ros_bridge {

void buildUnified(const control::ObservationBuilder& builder, const humanoid_skills::BatchState& s,
                  const humanoid_skills::BatchFeatures& f, const humanoid_skills::BatchCommand* prev,
                  const std::vector<double>& tau_max, ObservationScratch& scratch, float* out) {
  const std::size_t n = s.num_envs, na = tau_max.size();
  // The previous command (step k - 1) gives a_proc x tau_max and a_proc.
  scratch.prev_torque.assign(n * na, 0.f);
  scratch.prev_action.assign(n * na, 0.f);
  if (prev && prev->effort.size() == n * na && s.step > 0 && hasPreviousCommand(s, prev)) {
    for (std::size_t i = 0; i < n * na; ++i) {
      scratch.prev_torque[i] = prev->effort[i];
      scratch.prev_action[i] = static_cast<float>(prev->effort[i] / tau_max[i % na]);
    }
  }
  control::ObservationInputs in;
  in.num_envs = static_cast<int>(n);
  in.link_pose = s.link_pose.data();
  in.link_twist = s.link_twist.data();
  in.joint_position = s.joint_position.data();
  in.joint_velocity = s.joint_velocity.data();
  in.joint_effort = s.joint_effort.data();
  in.finger_force = s.finger_contact_force.data();
  in.ft_sensor = s.ft_sensor.size() == n * 24 ? s.ft_sensor.data() : nullptr;
  in.object_pose = s.object_pose.data();
  in.object_twist = s.object_twist.data();
  in.episode_step = s.episode_step.data();
  in.representation = f.representation.empty() ? nullptr : f.representation.data();
  in.prev_action = scratch.prev_action.data();
  in.prev_torque = scratch.prev_torque.data();
  builder.build(in, out);
}

}  // namespace humanoid_skills::ros_bridge
