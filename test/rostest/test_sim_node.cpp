// rostest: sim_node's lock-step protocol, reset_envs, get/set_start_states, and dropping malformed commands.
#include <gtest/gtest.h>
#include <humanoid_skills/BatchCommand.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/GetStartStates.h>
#include <humanoid_skills/ResetEnvs.h>
#include <humanoid_skills/SetStartStates.h>
#include <humanoid_skills/SimDescription.h>
#include <ros/ros.h>

#include "wait_for.h"

#include <cmath>
#include <deque>
#include <mutex>

namespace {

class SimNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    state_sub_ = nh_.subscribe("state", 100, &SimNodeTest::onState, this, ros::TransportHints().tcpNoDelay());
    desc_sub_ = nh_.subscribe("sim_description", 1, &SimNodeTest::onDescription, this);
    cmd_pub_ = nh_.advertise<humanoid_skills::BatchCommand>("command", 10);
    reset_ = nh_.serviceClient<humanoid_skills::ResetEnvs>("reset_envs");
    spinner_.start();
    ASSERT_TRUE(waitFor([&] { return desc_ != nullptr; }, 20.0)) << "no sim_description";
    ASSERT_TRUE(waitFor([&] { return cmd_pub_.getNumSubscribers() > 0; }, 10.0));
    ASSERT_TRUE(reset_.waitForExistence(ros::Duration(10.0)));
    // The first state may have gone out before we subscribed: wait for the next one (timeout step).
    ASSERT_TRUE(waitFor([&] { return !states_.empty(); }, 10.0)) << "no state";
  }

  template <class F>
  bool waitFor(F pred, double seconds) {
    return humanoid_skills::test_util::waitFor(mutex_, pred, seconds);
  }

  humanoid_skills::BatchState::ConstPtr latest() {
    std::lock_guard<std::mutex> l(mutex_);
    return states_.empty() ? nullptr : states_.back();
  }
  std::size_t count() {
    std::lock_guard<std::mutex> l(mutex_);
    return states_.size();
  }

  void sendCommand(std::uint64_t step, float value, int size_delta = 0, int nan_env = -1) {
    humanoid_skills::BatchCommand c;
    c.step = step;
    c.num_envs = desc_->num_envs;
    c.num_joints = desc_->actuated_joint_names.size();
    c.effort.assign(c.num_envs * c.num_joints + size_delta, value);
    if (nan_env >= 0) c.effort[nan_env * c.num_joints] = std::nanf("");
    cmd_pub_.publish(c);
  }

  void onState(const humanoid_skills::BatchState::ConstPtr& s) {
    std::lock_guard<std::mutex> l(mutex_);
    states_.push_back(s);
  }
  void onDescription(const humanoid_skills::SimDescription::ConstPtr& d) {
    std::lock_guard<std::mutex> l(mutex_);
    desc_ = d;
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{2};
  ros::Subscriber state_sub_, desc_sub_;
  ros::Publisher cmd_pub_;
  ros::ServiceClient reset_;
  std::mutex mutex_;
  std::deque<humanoid_skills::BatchState::ConstPtr> states_;
  humanoid_skills::SimDescription::ConstPtr desc_;
};

// A duplicate of step k's command that arrives while step k is stepped is dropped, never applied
// to step k + 1: a step that gets no command of its own holds (applied_effort 0), whatever came
// before it. Each command is sent 41 times over a few ms, so that copies land during the step.
TEST_F(SimNodeTest, ADuplicateCommandIsNeverAppliedToTheNextStep) {
  int stale = 0, checked = 0;
  for (int i = 0; i < 12; ++i) {
    const auto s = latest();
    const std::size_t before = count();
    const bool skip = i % 3 == 2;
    const float value = 0.1f * static_cast<float>(i + 1);
    if (!skip) {  // the command and 40 copies over ~4 ms, so that some arrive while the step runs
      for (int c = 0; c < 41; ++c) {
        sendCommand(s->step, value);
        ros::WallDuration(0.0001).sleep();
      }
    }
    ASSERT_TRUE(waitFor([&] { return states_.size() > before; }, 5.0)) << "no state after step " << s->step;
    const auto n = latest();
    ASSERT_EQ(n->step, s->step + 1) << "a copy of step " << s->step << "'s command drove the next step too";
    ASSERT_FALSE(n->applied_effort.empty());
    const float applied = n->applied_effort[0];
    if (skip) {
      stale += applied != 0.f;
      EXPECT_EQ(applied, 0.f) << "step " << s->step << " got no command and ran on " << applied;
      EXPECT_EQ(n->held[0], 1);
    } else {
      EXPECT_FLOAT_EQ(applied, value) << "step " << s->step;
    }
    ++checked;
  }
  EXPECT_EQ(stale, 0) << stale << " of the steps without a command ran on a stale one";
  EXPECT_EQ(checked, 12);
}

TEST_F(SimNodeTest, StepsExactlyOncePerCommandWithConsecutiveIds) {
  EXPECT_EQ(desc_->num_envs, 3u);
  EXPECT_EQ(desc_->actuated_joint_names.size(), 72u);
  for (int i = 0; i < 20; ++i) {
    const auto s = latest();
    const std::size_t before = count();
    sendCommand(s->step, 0.0f);
    ASSERT_TRUE(waitFor([&] { return states_.size() == before + 1; }, 1.5)) << "no state after command " << s->step;
    EXPECT_EQ(latest()->step, s->step + 1);
    EXPECT_EQ(latest()->held[0], 0);
    EXPECT_EQ(latest()->link_pose.size(), 3u * latest()->num_links * 7);
  }
  // The contact measure rides along: per env and kind (robot-object, robot-ground, object-ground),
  // the supine bodies touch the ground with a few millimetres of overlap at most.
  const auto s = latest();
  ASSERT_EQ(s->penetration.size(), 3u * 3);
  ASSERT_EQ(s->contact_points.size(), 3u * 3);
  for (int e = 0; e < 3; ++e) {
    EXPECT_GT(s->contact_points[e * 3 + 1], 0) << "env " << e << " does not touch the ground";
    EXPECT_GE(s->penetration[e * 3 + 1], 0.f);
    EXPECT_LT(s->penetration[e * 3 + 1], 0.01f);
  }
  // No command: no new state before the 2 s lock-step timeout.
  const std::size_t before = count();
  ros::WallDuration(0.5).sleep();
  EXPECT_EQ(count(), before);
  // After the timeout it holds with damping and steps on.
  ASSERT_TRUE(waitFor([&] { return states_.size() == before + 1; }, 5.0));
  for (int e = 0; e < 3; ++e) EXPECT_EQ(latest()->held[e], 1);
}

TEST_F(SimNodeTest, ResetEnvsResetsOnlyTheNamedEnvs) {
  // Step a few times so that episode_step > 0 everywhere.
  for (int i = 0; i < 5; ++i) {
    const auto s = latest();
    const std::size_t before = count();
    sendCommand(s->step, 0.0f);
    ASSERT_TRUE(waitFor([&] { return states_.size() == before + 1; }, 1.5));
  }
  humanoid_skills::ResetEnvs srv;
  srv.request.envs = {1};
  ASSERT_TRUE(reset_.call(srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  const auto s = latest();
  const std::size_t before = count();
  sendCommand(s->step, 0.0f);
  ASSERT_TRUE(waitFor([&] { return states_.size() == before + 1; }, 1.5));
  const auto r = latest();
  EXPECT_EQ(r->episode_start[1], 1);
  EXPECT_EQ(r->reset_reason[1], 3);
  EXPECT_EQ(r->episode_step[1], 0u);
  EXPECT_EQ(r->episode_start[0], 0);
  EXPECT_EQ(r->episode_start[2], 0);
  EXPECT_EQ(r->episode_step[0], s->episode_step[0] + 1);
  // An env index out of range is refused and resets nothing.
  srv.request.envs = {9};
  ASSERT_TRUE(reset_.call(srv));
  EXPECT_FALSE(srv.response.success);
}

// get_start_states / set_start_states carry every env's `own` ring through the service as the
// trainer's state.pt keeps it: what is set comes back in the same order (the root's quaternion as
// x y z w), and a request for another env count or joint count is refused with nothing changed.
TEST_F(SimNodeTest, StartStatesComeBackAsTheyWereSetAndMisfitsAreRefused) {
  auto get = nh_.serviceClient<humanoid_skills::GetStartStates>("get_start_states");
  auto set = nh_.serviceClient<humanoid_skills::SetStartStates>("set_start_states");
  ASSERT_TRUE(get.waitForExistence(ros::Duration(10.0)));
  humanoid_skills::GetStartStates g;
  ASSERT_TRUE(get.call(g));
  ASSERT_TRUE(g.response.success) << g.response.message;
  const unsigned nj = desc_->joint_names.size();
  EXPECT_EQ(g.response.num_envs, desc_->num_envs);
  EXPECT_EQ(g.response.num_joints, nj);
  EXPECT_EQ(g.response.count, std::vector<std::uint32_t>(desc_->num_envs, 0u)) << "no `own` in this sim's mix: none kept";
  humanoid_skills::SetStartStates s;
  s.request.num_envs = desc_->num_envs;
  s.request.num_joints = nj;
  s.request.count.assign(desc_->num_envs, 0u);
  s.request.count[1] = 2;
  for (unsigned i = 0; i < 2 * nj; ++i) s.request.joint_position.push_back(0.001 * i);
  const double h = std::sqrt(0.5);  // 90 deg about y, then about z
  s.request.root_pose = {0.0, 0.0, 0.35, 0.0, h, 0.0, h, 0.0, 0.0, 0.45, 0.0, 0.0, h, h};
  ASSERT_TRUE(set.call(s));
  ASSERT_TRUE(s.response.success) << s.response.message;
  ASSERT_TRUE(get.call(g));
  EXPECT_EQ(g.response.count, s.request.count);
  ASSERT_EQ(g.response.joint_position.size(), s.request.joint_position.size());
  for (std::size_t i = 0; i < s.request.joint_position.size(); ++i) {
    EXPECT_DOUBLE_EQ(g.response.joint_position[i], s.request.joint_position[i]);
  }
  ASSERT_EQ(g.response.root_pose.size(), 14u);
  for (std::size_t i = 0; i < 14; ++i) EXPECT_NEAR(g.response.root_pose[i], s.request.root_pose[i], 1e-12) << i;
  // Misfits: another env count, another joint count, too few angles. Nothing changes.
  auto refused = [&](humanoid_skills::SetStartStates bad, const char* what) {
    ASSERT_TRUE(set.call(bad)) << what;
    EXPECT_FALSE(bad.response.success) << what;
    EXPECT_FALSE(bad.response.message.empty()) << what;
  };
  auto bad = s;
  bad.request.num_envs = desc_->num_envs + 1;
  bad.request.count.push_back(0);
  refused(bad, "env count");
  bad = s;
  bad.request.num_joints = nj + 1;
  refused(bad, "joint count");
  bad = s;
  bad.request.joint_position.pop_back();
  refused(bad, "angles");
  humanoid_skills::GetStartStates after;
  ASSERT_TRUE(get.call(after));
  EXPECT_EQ(after.response.count, s.request.count);
  EXPECT_EQ(after.response.joint_position, g.response.joint_position);
}

TEST_F(SimNodeTest, MalformedCommandIsDroppedAndTheNodeKeepsStepping) {
  auto s = latest();
  const std::uint64_t rejected_before = s->rejected_commands;
  std::size_t before = count();
  // Wrong size: dropped, the sim keeps waiting for a valid command of this step.
  sendCommand(s->step, 0.0f, -1);
  ros::WallDuration(0.4).sleep();
  EXPECT_EQ(count(), before);
  sendCommand(s->step, 0.0f);
  ASSERT_TRUE(waitFor([&] { return states_.size() == before + 1; }, 1.5));
  EXPECT_EQ(latest()->rejected_commands, rejected_before + 1);
  // A NaN in env 2's row: that env holds, the others take the command.
  s = latest();
  before = count();
  sendCommand(s->step, 0.0f, 0, 2);
  ASSERT_TRUE(waitFor([&] { return states_.size() == before + 1; }, 1.5));
  const auto r = latest();
  EXPECT_EQ(r->held[0], 0);
  EXPECT_EQ(r->held[2], 1);
  EXPECT_EQ(r->rejected_commands, rejected_before + 2);
  for (float x : r->joint_position) ASSERT_TRUE(std::isfinite(x));
  // A command for a stale step is dropped too.
  before = count();
  sendCommand(r->step - 1, 0.0f);
  ros::WallDuration(0.3).sleep();
  EXPECT_EQ(count(), before);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_node");
  return RUN_ALL_TESTS();
}
