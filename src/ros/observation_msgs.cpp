#include "humanoid_skills/ros/observation_msgs.h"

namespace humanoid_skills::ros_bridge {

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
  builder.build(in, out);
}

}  // namespace humanoid_skills::ros_bridge
