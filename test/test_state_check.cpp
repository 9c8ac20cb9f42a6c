// gtest (no master): ros_bridge::stateError, the one check every reader of a BatchState runs
// before indexing it: a consistent state passes; a state whose arrays are empty or short, whose
// counts are another robot's, or whose env count is not the described one is named and refused;
// non-finite fields are named.
#include <gtest/gtest.h>

#include <cmath>

#include "humanoid_skills/ros/state_check.h"

using namespace humanoid_skills;
using humanoid_skills::ros_bridge::StateShape;
using humanoid_skills::ros_bridge::stateError;

namespace {
const std::string kRoot = HS_PACKAGE_ROOT;

humanoid_skills::BatchState consistent(const model::RobotModel& robot, std::size_t n) {
  const auto s = StateShape::of(robot);
  humanoid_skills::BatchState m;
  m.num_envs = n;
  m.num_links = s.links;
  m.num_joints = s.joints;
  m.num_actuated = s.actuated;
  m.num_finger_segments = s.finger_segments;
  m.num_ft_sensors = s.ft_sensors;
  m.link_pose.assign(n * s.links * 7, 0.f);
  m.link_twist.assign(n * s.links * 6, 0.f);
  m.joint_position.assign(n * s.joints, 0.f);
  m.joint_velocity.assign(n * s.joints, 0.f);
  m.joint_effort.assign(n * s.joints, 0.f);
  m.applied_effort.assign(n * s.actuated, 0.f);
  m.applied_action.assign(n * s.actuated, 0.f);
  m.finger_contact_force.assign(n * s.finger_segments * 3, 0.f);
  m.finger_object_force.assign(n * s.finger_segments * 3, 0.f);
  m.ft_sensor.assign(n * s.ft_sensors * 6, 0.f);
  m.object_pose.assign(n * 7, 0.f);
  m.object_twist.assign(n * 6, 0.f);
  m.penetration.assign(n * 3, 0.f);
  m.contact_points.assign(n * 3, 0);
  m.episode_step.assign(n, 0);
  m.episode_start.assign(n, 0);
  m.reset_reason.assign(n, 0);
  m.held.assign(n, 0);
  return m;
}
}  // namespace

TEST(StateCheck, AConsistentStatePassesAndEachMisfitIsNamed) {
  const auto robot = model::RobotModel::load(kRoot + "/urdf/humanoid_full72.urdf", kRoot + "/config/robots/humanoid.yaml");
  const auto shape = StateShape::of(robot, 4);
  auto ok = consistent(robot, 4);
  EXPECT_EQ(stateError(ok, shape), "");
  EXPECT_EQ(ros_bridge::nonFiniteField(ok), "");
  // Arrays that fit the counts but are empty (the message that crashed policy_node).
  auto empty = ok;
  empty.object_pose.clear();
  empty.object_twist.clear();
  empty.joint_effort.clear();
  EXPECT_NE(stateError(empty, shape).find("joint_effort has 0 entries"), std::string::npos) << stateError(empty, shape);
  empty.joint_effort = ok.joint_effort;
  EXPECT_NE(stateError(empty, shape).find("object_pose has 0 entries, expected num_envs x 7 = 28"), std::string::npos)
      << stateError(empty, shape);
  // A well-formed 1-env state to a consumer of the described 4 envs.
  const auto one = consistent(robot, 1);
  EXPECT_NE(stateError(one, shape).find("num_envs is 1, the sim described 4"), std::string::npos);
  EXPECT_EQ(stateError(one, StateShape::of(robot)), "") << "any env count when none was described";
  // Another robot's counts.
  auto other = ok;
  other.num_links = 33;
  EXPECT_NE(stateError(other, shape).find("num_links is 33"), std::string::npos);
  // A short applied command.
  auto short_cmd = ok;
  short_cmd.applied_action.pop_back();
  EXPECT_NE(stateError(short_cmd, shape).find("applied_action"), std::string::npos);
  // Non-finite values are named by field.
  auto nan = ok;
  nan.link_twist[5] = std::nanf("");
  EXPECT_EQ(ros_bridge::nonFiniteField(nan), "link_twist");
}
