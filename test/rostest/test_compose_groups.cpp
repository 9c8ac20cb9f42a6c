// rostest: the two env groups of compose_groups.launch step independently: each group's sim
// advances under its own composer's commands, and the groups' object placements differ (seeds 1, 2).
#include <gtest/gtest.h>
#include <humanoid_skills/BatchCommand.h>
#include <humanoid_skills/BatchState.h>
#include <ros/ros.h>

#include <array>
#include <cmath>
#include <mutex>

#include "wait_for.h"

using humanoid_skills::test_util::waitFor;

TEST(ComposeGroups, BothGroupsStepWithTheirOwnSeed) {
  ros::NodeHandle nh;
  std::mutex m;
  std::array<humanoid_skills::BatchState::ConstPtr, 2> first, last;
  std::array<long, 2> command_step{-1, -1};  // step of the last command seen per group
  std::array<ros::Subscriber, 4> subs;
  for (int g = 0; g < 2; ++g) {
    const std::string ns = "/group" + std::to_string(g);
    subs[g] = nh.subscribe<humanoid_skills::BatchState>(ns + "/state", 10, [&, g](const humanoid_skills::BatchState::ConstPtr& s) {
      std::lock_guard<std::mutex> l(m);
      if (!first[g]) first[g] = s;
      last[g] = s;
    });
    subs[2 + g] = nh.subscribe<humanoid_skills::BatchCommand>(ns + "/command", 10, [&, g](const humanoid_skills::BatchCommand::ConstPtr& c) {
      std::lock_guard<std::mutex> l(m);
      command_step[g] = static_cast<long>(c->step);
    });
  }
  ros::AsyncSpinner spinner(2);
  spinner.start();
  // Both loops run: each group's states and its composer's commands pass 50 steps after the first
  // state seen (the command of step k answers state k, so commands advance with the states).
  ASSERT_TRUE(waitFor(m, [&] {
    if (!first[0] || !first[1]) return false;
    for (int g = 0; g < 2; ++g) {
      const long from = static_cast<long>(first[g]->step) + 50;
      if (static_cast<long>(last[g]->step) < from || command_step[g] < from) return false;
    }
    return true;
  }, 90.0)) << "a group stopped stepping";
  std::lock_guard<std::mutex> l(m);
  EXPECT_EQ(last[0]->num_envs, 2u);
  EXPECT_EQ(last[1]->num_envs, 2u);
  // Seeds 1 and 2: the objects start at different places.
  ASSERT_GE(first[0]->object_pose.size(), 7u);
  ASSERT_GE(first[1]->object_pose.size(), 7u);
  double diff = 0;
  for (int k = 0; k < 3; ++k) diff += std::abs(first[0]->object_pose[k] - first[1]->object_pose[k]);
  EXPECT_GT(diff, 1e-3);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_compose_groups");
  return RUN_ALL_TESTS();
}
