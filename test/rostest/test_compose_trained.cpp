// rostest: the composed run with the trained grasp and stand-up policies (pipeline.launch trained:=true).
// Every rule switch follows hold_steps consecutive steps of grasp success in that env (checked
// against the features the test saw), moves the env's 72 joints to grasp_fingers, standup_body and
// rest_fingers, and the owner map agrees; envs that did not switch keep the grasp-phase owners.
#include <gtest/gtest.h>
#include <humanoid_skills/BatchCommand.h>
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/OwnerMap.h>
#include <humanoid_skills/OwnershipSwitch.h>
#include <ros/ros.h>

#include <map>
#include <mutex>
#include <set>
#include <vector>

#include "wait_for.h"

using humanoid_skills::test_util::waitFor;

// With the drop-recovery rule of composed_trained.yaml (object_lost), an env that loses its grasp
// for 100 steps after the switch goes back to the grasp policies; its owners at the end follow its
// last rule switch.
TEST(ComposeTrained, GraspSuccessHandsTheBodyToTheStandUpPolicy) {
  ros::NodeHandle nh;
  std::mutex m;
  std::map<std::uint64_t, std::vector<std::uint8_t>> success;  // step -> per-env success
  std::vector<humanoid_skills::OwnershipSwitch::ConstPtr> switches;
  std::map<std::uint32_t, std::vector<humanoid_skills::OwnershipSwitch::ConstPtr>> events;  // env -> rule switches
  humanoid_skills::OwnerMap::ConstPtr owners;
  std::uint64_t command_step = 0, held = 0;
  auto fs = nh.subscribe<humanoid_skills::BatchFeatures>("/sim/features", 2000, [&](const humanoid_skills::BatchFeatures::ConstPtr& f) {
    std::lock_guard<std::mutex> l(m);
    success[f->step] = f->success;
  });
  auto ss = nh.subscribe<humanoid_skills::OwnershipSwitch>("/sim/ownership_switch", 100, [&](const humanoid_skills::OwnershipSwitch::ConstPtr& s) {
    std::lock_guard<std::mutex> l(m);
    if (s->trigger == "grasp_to_standup") switches.push_back(s);
    if (s->trigger == "grasp_to_standup" || s->trigger == "object_lost") events[s->env].push_back(s);
  });
  auto os = nh.subscribe<humanoid_skills::OwnerMap>("/sim/owner_map", 10, [&](const humanoid_skills::OwnerMap::ConstPtr& o) {
    std::lock_guard<std::mutex> l(m);
    owners = o;
  });
  auto cs = nh.subscribe<humanoid_skills::BatchCommand>("/sim/command", 10, [&](const humanoid_skills::BatchCommand::ConstPtr& c) {
    std::lock_guard<std::mutex> l(m);
    command_step = c->step;
    held = c->held_joint_steps;
  });
  ros::AsyncSpinner spinner(2);
  spinner.start();
  // 300 steps: the grasp policy meets the criterion by step ~90 in most envs of this placement.
  ASSERT_TRUE(waitFor(m, [&] { return command_step >= 300; }, 150.0)) << "the composed loop stopped at step " << command_step;
  ros::WallDuration(0.5).sleep();  // the last switch events and owner map
  std::lock_guard<std::mutex> l(m);
  EXPECT_EQ(held, 0u) << "a policy was silent (a checkpoint did not load?)";
  ASSERT_FALSE(switches.empty()) << "no env's grasp met the criterion in 300 steps";
  const int hold_steps = 5;  // config/compositions/composed_trained.yaml
  // Per env the rule switches alternate: grasp_to_standup, then (drop recovery, the grasp
  // criterion gone for 100 steps) object_lost back to the grasp policies, then again.
  std::set<std::uint32_t> standing;  // envs whose last rule switch handed the body to the stand-up policy
  for (const auto& [env, list] : events) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      EXPECT_EQ(list[i]->trigger, i % 2 == 0 ? "grasp_to_standup" : "object_lost") << "env " << env << " switch " << i;
    }
    if (!list.empty() && list.back()->trigger == "grasp_to_standup") standing.insert(env);
    for (const auto& s : list) {
      if (s->trigger != "object_lost") continue;
      const std::set<std::string> to(s->to_policy.begin(), s->to_policy.end());
      EXPECT_EQ(to, (std::set<std::string>{"grasp_hand", "grasp_rest"}));
      for (std::uint64_t k = s->step + 1 - 100; k <= s->step; ++k) {
        const auto it = success.find(k);
        if (it != success.end() && it->second.size() > env) {
          EXPECT_EQ(it->second[env], 0) << "env " << env << " dropped at step " << s->step << " with success at " << k;
        }
      }
    }
  }
  for (const auto& s : switches) {
    int seen = 0;
    for (std::uint64_t k = s->step + 1 - hold_steps; k <= s->step; ++k) {
      const auto it = success.find(k);
      if (it == success.end()) continue;  // the test joined late or dropped one
      ++seen;
      ASSERT_GT(it->second.size(), s->env);
      EXPECT_EQ(it->second[s->env], 1) << "env " << s->env << " switched at step " << s->step << " without success at step " << k;
    }
    EXPECT_GT(seen, 0) << "no features seen before the switch at step " << s->step;
    EXPECT_EQ(s->joints.size(), 72u);
    const std::set<std::string> to(s->to_policy.begin(), s->to_policy.end());
    EXPECT_EQ(to, (std::set<std::string>{"grasp_fingers", "standup_body", "rest_fingers"}));
  }
  ASSERT_TRUE(owners);
  const std::set<std::string> grasp_phase{"grasp_hand", "grasp_rest"};
  for (std::uint32_t e = 0; e < owners->num_envs; ++e) {
    for (std::uint32_t j = 0; j < owners->num_joints; ++j) {
      const std::string& o = owners->policies.at(owners->owner.at(e * owners->num_joints + j));
      EXPECT_EQ(grasp_phase.count(o) == 0, standing.count(e) == 1) << "env " << e << " joint " << j << ": " << o;
    }
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_compose_trained");
  return RUN_ALL_TESTS();
}
