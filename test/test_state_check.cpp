// gtest (no master): ros_bridge::stateError, the one check every reader of a BatchState runs
// before indexing it: a consistent state passes; a state whose arrays are empty or short, whose
// counts are another robot's, or whose env count is not the described one is named and refused;
// non-finite fields are named.
#include <gtest/gtest.h>

#include <cmath>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/ros/observation_msgs.h"
#include "humanoid_skills/ros/sim_robot.h"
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
  m.assist_force.assign(n, 0.f);
  m.start_pose.assign(n, -1);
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
  // Finite but absurd (3e38 rad overflows a reader's arithmetic into Inf): refused the same way.
  auto huge = ok;
  huge.joint_position[2] = 3e38f;
  EXPECT_EQ(ros_bridge::nonFiniteField(huge), "joint_position");
  EXPECT_EQ(checkState(huge, shape), "non-finite or absurd joint_position");
}

// The features check of the composer, policy nodes and trainer (the composer read milestone_reward
// at the feature_description's milestone index in a message of fewer milestones and died: fuzz rostest).
TEST(StateCheck, FeaturesAreCheckedForCountsSizesAndValues) {
  humanoid_skills::BatchFeatures f;
  f.num_envs = 2;
  f.representation_size = 3;
  f.num_milestones = 4;
  f.num_scores = 6;
  f.representation.assign(2 * 2 * 3, 0.5f);
  f.milestone_reward.assign(2 * 4, 0.f);
  f.milestone_passed.assign(2 * 4, 0);
  f.reward.assign(2, 1.f);
  EXPECT_EQ(ros_bridge::featuresError(f, 2, 4, 3), "");
  EXPECT_EQ(ros_bridge::featuresError(f, ros_bridge::kAnyCount, ros_bridge::kAnyCount, ros_bridge::kAnyCount), "");
  auto fewer = f;
  fewer.num_milestones = 1;
  fewer.milestone_reward.assign(2, 0.f);
  fewer.milestone_passed.assign(2, 0);
  EXPECT_EQ(ros_bridge::featuresError(fewer, ros_bridge::kAnyCount, ros_bridge::kAnyCount, ros_bridge::kAnyCount), "");
  EXPECT_NE(ros_bridge::featuresError(fewer, 2, 4, 3).find("num_milestones is 1, expected 4"), std::string::npos);
  auto short_reward = f;
  short_reward.milestone_reward.pop_back();
  EXPECT_NE(ros_bridge::featuresError(short_reward, 2, 4, 3).find("milestone_reward has 7 entries, expected 0 or 8"),
            std::string::npos);
  auto only_rewards = f;  // what a reader of the milestone rewards alone may be sent
  only_rewards.representation.clear();
  only_rewards.milestone_passed.clear();
  EXPECT_EQ(ros_bridge::featuresError(only_rewards, 2, 4, 3), "");
  auto scores = f;
  scores.scores.assign(5, 0.f);  // neither empty nor 2 x 2 x 6
  EXPECT_NE(ros_bridge::featuresError(scores, 2, 4, 3).find("scores has 5 entries, expected 0 or 24"), std::string::npos);
  auto nan = f;
  nan.reward[1] = INFINITY;
  EXPECT_EQ(ros_bridge::featuresError(nan, 2, 4, 3), "non-finite or absurd reward");
}

// The joint-state check of the composer and the pose policy nodes (the composer indexed a
// BatchJointState's episode_start without its size checked and died on an empty one: the fuzz rostest).
TEST(StateCheck, AJointStateIsCheckedForSizesAndValues) {
  humanoid_skills::BatchJointState s;
  s.num_envs = 2;
  s.num_joints = 3;
  s.joint_position.assign(6, 0.1f);
  s.joint_velocity.assign(6, 0.f);
  s.episode_step.assign(2, 5);
  s.episode_start.assign(2, 0);
  EXPECT_EQ(ros_bridge::jointStateError(s, 2, 3, true), "");
  EXPECT_EQ(ros_bridge::jointStateError(s, 0, 2, false), "") << "at least 2 joints, any env count";
  EXPECT_NE(ros_bridge::jointStateError(s, 3, 3, true).find("num_envs is 2, expected 3"), std::string::npos);
  EXPECT_NE(ros_bridge::jointStateError(s, 2, 4, false).find("num_joints is 3, expected at least 4"), std::string::npos);
  auto empty = s;
  empty.episode_start.clear();
  EXPECT_NE(ros_bridge::jointStateError(empty, 2, 3, true).find("episode_start has 0 entries"), std::string::npos);
  auto nan = s;
  nan.joint_velocity[4] = std::nanf("");
  EXPECT_EQ(ros_bridge::jointStateError(nan, 2, 3, true), "non-finite or absurd joint_velocity");
  auto huge = s;
  huge.joint_position[0] = -2e9f;
  EXPECT_EQ(ros_bridge::jointStateError(huge, 2, 3, true), "non-finite or absurd joint_position");
}

// The robot of a sim_description, as feature, composer, policy, render and trainer nodes take it:
// the same joints, limits, groups and finger segments as the files the sim loaded; a description
// without the URDF, or whose URDF does not fit its names, is refused with the topic named.
TEST(SimRobot, TheDescribedRobotIsTheLoadedOne) {
  for (const std::string variant : {"full72", "passive32", "nofingers32"}) {
    const auto files = model::RobotModel::load(kRoot + "/urdf/humanoid_" + variant + ".urdf", kRoot + "/config/robots/humanoid.yaml");
    humanoid_skills::SimDescription::Ptr d(new humanoid_skills::SimDescription);
    d->robot_name = files.name();
    d->variant = files.variant();
    for (const auto& l : files.links()) d->link_names.push_back(l.name);
    for (int j : files.movingJoints()) d->joint_names.push_back(files.joints()[j].name);
    for (int j : files.actuatedJoints()) d->actuated_joint_names.push_back(files.joints()[j].name);
    d->robot_description = files.urdfText();
    d->robot_spec = files.specText();
    const auto r = ros_bridge::simRobot(d, "/sim/sim_description", kRoot);
    ASSERT_TRUE(r.robot);
    ASSERT_EQ(r.robot->joints().size(), files.joints().size()) << variant;
    for (std::size_t k = 0; k < files.joints().size(); ++k) {
      EXPECT_EQ(r.robot->joints()[k].name, files.joints()[k].name);
      EXPECT_EQ(r.robot->joints()[k].effort, files.joints()[k].effort);
      EXPECT_EQ(r.robot->joints()[k].group, files.joints()[k].group);
    }
    EXPECT_EQ(r.robot->fingerSegments().size(), files.fingerSegments().size());
    EXPECT_EQ(r.robot->hands().size(), files.hands().size());
    EXPECT_EQ(r.robot->variant(), variant);
    EXPECT_EQ(r.robot->headLink(), files.headLink());
    EXPECT_EQ(r.robot->handLength(), files.handLength());
    EXPECT_DOUBLE_EQ(r.robot->totalMass(), files.totalMass());

    auto bad = boost::make_shared<humanoid_skills::SimDescription>(*d);
    bad->robot_description.clear();
    try {
      ros_bridge::simRobot(bad, "/sim/sim_description", kRoot);
      ADD_FAILURE() << "an empty robot_description was accepted";
    } catch (const ModelLoadError& e) {
      EXPECT_NE(std::string(e.what()).find("/sim/sim_description"), std::string::npos) << e.what();
    }
    bad = boost::make_shared<humanoid_skills::SimDescription>(*d);
    bad->link_names.pop_back();
    EXPECT_THROW(ros_bridge::simRobot(bad, "/sim/sim_description", kRoot), ModelLoadError);
  }
}

// The observation layout as composer_node latches it and policy nodes and the trainer read it back:
// the same components, offsets and ':own' entries; a message whose arrays do not fit is refused.
TEST(LayoutMsg, RoundTripKeepsComponentsAndOwnEntries) {
  const auto robot = model::RobotModel::load(kRoot + "/urdf/humanoid_full72.urdf", kRoot + "/config/robots/humanoid.yaml");
  const auto layout = control::ObservationLayout::build(robot, 44, "chwsc");
  const auto back = ros_bridge::layoutFromMsg(ros_bridge::layoutToMsg(layout));
  EXPECT_EQ(back.difference(layout), "");
  EXPECT_EQ(back.size(), layout.size());
  std::vector<std::string> own;
  for (int j : robot.group(model::JointGroup::RightFingers)) own.push_back(robot.joints()[j].name);
  const std::vector<std::string> obs{"o_links:own", "q_joints:own", "a_proc:own", "chwsc"};
  EXPECT_EQ(back.indices(obs, own), layout.indices(obs, own));
  auto m = ros_bridge::layoutToMsg(layout);
  m.elements.pop_back();
  EXPECT_THROW(ros_bridge::layoutFromMsg(m), ConfigError);
  m = ros_bridge::layoutToMsg(layout);
  m.total_size += 1;
  EXPECT_THROW(ros_bridge::layoutFromMsg(m), ConfigError);
}
