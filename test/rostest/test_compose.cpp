// rostest: ownership switches on a forced milestone pass in one env only; the merged command takes
// each joint from its owner (compose_hosted.test: the composer computes the pose policies itself, and
// the command matches the policy nodes' actions); a killed policy node makes its joints hold within the watchdog while
// the sim keeps stepping.
#include <gtest/gtest.h>
#include <humanoid_skills/BatchAction.h>
#include <humanoid_skills/BatchCommand.h>
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/FeatureDescription.h>
#include <humanoid_skills/OwnerMap.h>
#include <humanoid_skills/OwnershipSwitch.h>
#include <humanoid_skills/SimDescription.h>
#include <ros/ros.h>

#include "wait_for.h"

#include <cstdlib>
#include <map>
#include <mutex>

namespace {
using humanoid_skills::test_util::waitFor;

struct Recorder {
  std::mutex m;
  std::map<std::uint64_t, humanoid_skills::BatchState::ConstPtr> states;
  std::map<std::uint64_t, humanoid_skills::BatchCommand::ConstPtr> commands;
  std::map<std::string, std::map<std::uint64_t, humanoid_skills::BatchAction::ConstPtr>> actions;
  std::vector<humanoid_skills::OwnershipSwitch::ConstPtr> switches;
  humanoid_skills::OwnerMap::ConstPtr owners;
  humanoid_skills::SimDescription::ConstPtr desc;
  std::uint64_t force_from = ~0ull;  // env 1's contact fraction is 1 from this step on
};


}  // namespace

TEST(Compose, SwitchMergeAndWatchdog) {
  ros::NodeHandle nh;
  Recorder r;
  // Stand-in feature_node: the grasp graph's milestone names; every milestone 0 except env 1's
  // contact fraction (index 10) once forced.
  ros::Publisher fdesc = nh.advertise<humanoid_skills::FeatureDescription>("feature_description", 1, true);
  humanoid_skills::FeatureDescription d;
  d.milestone_names = {"roll_over_halfway", "rolled_over", "head_up", "head_object_alignment", "head_object_proximity",
                       "hand_object_proximity", "interior_normal_alignment", "finger_object_proximity",
                       "object_finger_proximity", "encapsulation", "contact_fraction"};
  fdesc.publish(d);
  ros::Publisher feats = nh.advertise<humanoid_skills::BatchFeatures>("features", 10);
  auto subState = nh.subscribe<humanoid_skills::BatchState>("state", 100, [&](const humanoid_skills::BatchState::ConstPtr& s) {
    humanoid_skills::BatchFeatures f;
    f.step = s->step;
    f.num_envs = s->num_envs;
    f.num_milestones = 11;
    f.milestone_reward.assign(s->num_envs * 11, 0.f);
    {
      std::lock_guard<std::mutex> l(r.m);
      r.states[s->step] = s;
      if (s->step >= r.force_from) f.milestone_reward[1 * 11 + 10] = 1.0f;
    }
    feats.publish(f);
  });
  auto subCmd = nh.subscribe<humanoid_skills::BatchCommand>("command", 100, [&](const humanoid_skills::BatchCommand::ConstPtr& c) {
    std::lock_guard<std::mutex> l(r.m);
    r.commands[c->step] = c;
  });
  std::vector<ros::Subscriber> subAct;
  for (const char* p : {"grasp_all", "grasp_fingers", "standup_body"}) {
    const std::string name = p;
    subAct.push_back(nh.subscribe<humanoid_skills::BatchAction>(
        "policies/" + name + "/action", 100, [&, name](const humanoid_skills::BatchAction::ConstPtr& a) {
          std::lock_guard<std::mutex> l(r.m);
          r.actions[name][a->step] = a;
        }));
  }
  auto subSw = nh.subscribe<humanoid_skills::OwnershipSwitch>("ownership_switch", 100, [&](const humanoid_skills::OwnershipSwitch::ConstPtr& s) {
    std::lock_guard<std::mutex> l(r.m);
    r.switches.push_back(s);
  });
  auto subOwn = nh.subscribe<humanoid_skills::OwnerMap>("owner_map", 10, [&](const humanoid_skills::OwnerMap::ConstPtr& o) {
    std::lock_guard<std::mutex> l(r.m);
    r.owners = o;
  });
  auto subDesc = nh.subscribe<humanoid_skills::SimDescription>("sim_description", 1, [&](const humanoid_skills::SimDescription::ConstPtr& s) {
    std::lock_guard<std::mutex> l(r.m);
    r.desc = s;
  });
  ros::AsyncSpinner spinner(3);
  spinner.start();
  ASSERT_TRUE(waitFor(r.m, [&] { return r.desc && r.states.size() > 30; }, 60.0)) << "the loop does not run";
  {
    std::lock_guard<std::mutex> l(r.m);
    r.force_from = r.states.rbegin()->first + 1;
  }
  // 1. The switch happens in env 1 only.
  ASSERT_TRUE(waitFor(r.m, [&] { return !r.switches.empty(); }, 20.0)) << "no ownership switch";
  ASSERT_TRUE(waitFor(r.m, [&] { return r.states.size() > 120; }, 30.0));
  std::uint64_t switch_step;
  {
    std::lock_guard<std::mutex> l(r.m);
    ASSERT_EQ(r.switches.size(), 1u);
    EXPECT_EQ(r.switches[0]->env, 1u);
    EXPECT_EQ(r.switches[0]->trigger, "grasp_to_standup");
    EXPECT_EQ(r.switches[0]->joints.size(), 72u);
    EXPECT_FLOAT_EQ(r.switches[0]->scores[10], 1.0f);
    switch_step = r.switches[0]->step;
    ASSERT_TRUE(r.owners);
    const auto& o = r.owners->owner;
    for (int j = 0; j < 72; ++j) {
      EXPECT_EQ(o[0 * 72 + j], 0);                  // env 0: grasp_all
      EXPECT_EQ(o[1 * 72 + j], j < 32 ? 2 : 1);     // env 1: standup_body / grasp_fingers
      EXPECT_EQ(o[2 * 72 + j], 0);
    }
    // 2. The merged command takes every joint from its owner's action of the same step.
    int checked = 0;
    for (const auto& [k, c] : r.commands) {
      if (k <= switch_step + 1 || !r.actions["grasp_all"].count(k) || !r.actions["standup_body"].count(k) ||
          !r.actions["grasp_fingers"].count(k)) {
        continue;
      }
      const auto& all = r.actions["grasp_all"][k]->action;
      const auto& body = r.actions["standup_body"][k]->action;
      const auto& fingers = r.actions["grasp_fingers"][k]->action;
      for (int e = 0; e < 3; ++e) {
        for (int j = 0; j < 72; ++j) {
          float a = all[e * 72 + j];
          if (e == 1) a = j < 32 ? body[e * 32 + j] : fingers[e * 40 + (j - 32)];
          ASSERT_FLOAT_EQ(c->effort[e * 72 + j], a * r.desc->torque_limits[j]) << "step " << k << " env " << e << " joint " << j;
        }
      }
      ++checked;
    }
    EXPECT_GT(checked, 20) << "commands " << r.commands.size() << ", actions " << r.actions["grasp_all"].size() << " / "
                           << r.actions["grasp_fingers"].size() << " / " << r.actions["standup_body"].size()
                           << ", switch at step " << switch_step;
  }
  // 3. Kill the stand-up policy: env 1's body joints hold with damping within the watchdog, and the
  // sim keeps stepping. With the policies hosted by the composer (compose_hosted.test: the policy
  // nodes only publish the reference actions checked above), nothing holds.
  bool hosted = false;
  ros::NodeHandle("~").param("hosted", hosted, false);
  ASSERT_EQ(std::system("rosnode kill /sim/standup_body_policy > /dev/null 2>&1"), 0);
  std::uint64_t killed_at;
  {
    std::lock_guard<std::mutex> l(r.m);
    killed_at = r.states.rbegin()->first;
  }
  ASSERT_TRUE(waitFor(r.m, [&] { return r.states.rbegin()->first > killed_at + 30; }, 60.0)) << "the sim stopped stepping";
  std::lock_guard<std::mutex> l(r.m);
  if (hosted) {
    EXPECT_EQ(r.commands.rbegin()->second->held_joint_steps, 0u) << "a hosted policy's joints held after its reference node died";
    return;
  }
  int held = 0;
  for (const auto& [k, c] : r.commands) {
    if (k <= killed_at + 5 + 2 || !r.states.count(k)) continue;  // watchdog_steps = 5
    const auto& s = r.states[k];
    for (int j = 0; j < 32; ++j) {
      const float qd = s->joint_velocity[1 * s->num_joints + j];
      const float tau = r.desc->torque_limits[j];
      const float hold = std::clamp(static_cast<float>(-2.0 * tau / 100.0 * qd), -tau, tau);
      ASSERT_NEAR(c->effort[1 * 72 + j], hold, 1e-4 * tau) << "step " << k << " joint " << j;
    }
    ++held;
  }
  EXPECT_GT(held, 10);
  EXPECT_GT(r.commands.rbegin()->second->held_joint_steps, 0u);  // the watchdog's counter
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_compose");
  return RUN_ALL_TESTS();
}
