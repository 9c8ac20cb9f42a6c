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

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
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
  std::map<std::uint64_t, humanoid_skills::OwnerMap::ConstPtr> owner_maps;  // by the step they apply from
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
    r.owner_maps[o->step] = o;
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
  }
  // 2. The merged command takes every joint from its owner's action of the step the composer names
  // (BatchCommand.action_step: a policy that answered after policy_timeout contributes its previous
  // action), or holds it with damping where the composer names the owner held (policy_held). On a
  // loaded machine policy nodes fall behind the loop, so the check waits, bounded, until 20 commands
  // after the switch used the stand-up policy's own action.
  const std::vector<std::string> names = {"grasp_all", "grasp_fingers", "standup_body"};  // OwnerMap order
  // The owner of (env, joint) at step k: the owner map in force then (an episode start in env 1
  // hands its joints back to grasp_all), -1 for none.
  auto ownerAt = [&](std::uint64_t k, int e, int j) {
    auto it = r.owner_maps.upper_bound(k);
    return it == r.owner_maps.begin() ? -1 : static_cast<int>(std::prev(it)->second->owner[e * 72 + j]);
  };
  // A command is checkable when every policy is held (with the state recorded) or its action is recorded.
  auto checkable = [&](std::uint64_t k, const humanoid_skills::BatchCommand& c) {
    if (k <= switch_step + 1 || c.action_step.size() != 3 || c.policy_held.size() != 3) return false;
    for (int p = 0; p < 3; ++p) {
      if (c.policy_held[p] ? !r.states.count(k) : !r.actions[names[p]].count(c.action_step[p])) return false;
    }
    return ownerAt(k, 1, 0) == 2;  // env 1's body is the stand-up policy's
  };
  auto standupActed = [&] {
    int n = 0;
    for (const auto& [k, c] : r.commands) n += checkable(k, *c) && !c->policy_held[2];
    return n;
  };
  const bool enough = waitFor(r.m, [&] { return standupActed() >= 20; }, 60.0);
  {
    std::lock_guard<std::mutex> l(r.m);
    EXPECT_TRUE(enough) << "after the switch only " << standupActed() << " commands used the stand-up policy's action";
    int checked = 0, late = 0, held_steps = 0;
    for (const auto& [k, c] : r.commands) {
      if (!checkable(k, *c)) continue;
      for (int e = 0; e < 3; ++e) {
        for (int j = 0; j < 72; ++j) {
          const int p = ownerAt(k, e, j);
          ASSERT_GE(p, 0) << "step " << k << " env " << e << " joint " << j << " has no owner";
          const float tau = r.desc->torque_limits[j];
          float want;
          if (c->policy_held[p]) {
            const auto& s = r.states[k];
            const float qd = s->joint_velocity[e * s->num_joints + j];
            want = std::clamp(static_cast<float>(-2.0 * tau / 100.0 * qd), -tau, tau);  // hold_damping 2
          } else {
            const auto& act = r.actions[names[p]][c->action_step[p]]->action;
            const int width = p == 0 ? 72 : (p == 1 ? 40 : 32);
            want = act[e * width + (p == 1 ? j - 32 : j)] * tau;
          }
          ASSERT_NEAR(c->effort[e * 72 + j], want, 1e-5f * tau)
              << "step " << k << " env " << e << " joint " << j << " (policy " << names[p] << ", action of step "
              << c->action_step[p] << (c->policy_held[p] ? ", held" : "") << ")";
        }
      }
      for (int p = 0; p < 3; ++p) {
        late += !c->policy_held[p] && c->action_step[p] != k;
        held_steps += c->policy_held[p];
      }
      ++checked;
    }
    EXPECT_GT(checked, 20) << "commands " << r.commands.size() << ", actions " << r.actions["grasp_all"].size() << " / "
                           << r.actions["grasp_fingers"].size() << " / " << r.actions["standup_body"].size()
                           << ", switch at step " << switch_step;
    std::printf("[test_compose] %d commands checked after the switch; %d policy-steps merged a late action, %d held\n",
                checked, late, held_steps);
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
