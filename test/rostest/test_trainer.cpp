// rostest: trainer_node publishes TrainingStats with finite losses for 2 iterations, merging both
// workers' rollouts (w0 the cube, w1 the sphere: each worker's object and success rate); a second
// trainer_node resumed from the run directory, its update overlapped with the next rollout
// (ppo.overlap_update), continues at iterations 3 and 4; a third, whose scenario names other
// worker objects (trainer.worker_objects), exits with the fix in its message. While the resumed
// trainer runs, a well-formed BatchState of another env count (1 env, cut from a real one) is
// published on w0's state topic every 20 ms: it is dropped (its log says so) and the run goes on to its exact
// counts and final save.
#include <gtest/gtest.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/TrainingStats.h>
#include <ros/ros.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <vector>

#include "wait_for.h"

namespace {
using humanoid_skills::test_util::waitFor;

// The first env of a BatchState as a well-formed 1-env state: every per-env array is env-major.
humanoid_skills::BatchState firstEnvOnly(const humanoid_skills::BatchState& in) {
  humanoid_skills::BatchState out = in;
  const std::size_t n = in.num_envs;
  auto cut = [n](auto& v) { v.resize(v.size() / n); };
  cut(out.link_pose); cut(out.link_twist); cut(out.joint_position); cut(out.joint_velocity); cut(out.joint_effort);
  cut(out.applied_effort); cut(out.applied_action); cut(out.finger_contact_force); cut(out.finger_object_force);
  cut(out.ft_sensor); cut(out.object_pose); cut(out.object_twist); cut(out.penetration); cut(out.contact_points);
  cut(out.episode_step); cut(out.episode_start); cut(out.reset_reason); cut(out.held); cut(out.assist_force);
  cut(out.start_pose);
  out.num_envs = 1;
  return out;
}

std::vector<long> csvIterations(const std::string& path) {
  std::vector<long> out;
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  while (std::getline(f, line)) {
    if (!line.empty()) out.push_back(std::stol(line.substr(0, line.find(','))));
  }
  return out;
}
}  // namespace

TEST(Trainer, SmokeTwoWorkersThenResume) {
  ros::NodeHandle nh, pnh("~");
  std::string run_dir, resumed_scenario_file, objects_scenario_file;
  ASSERT_TRUE(pnh.getParam("run_dir", run_dir));
  ASSERT_TRUE(pnh.getParam("resumed_scenario_file", resumed_scenario_file));
  ASSERT_TRUE(pnh.getParam("objects_scenario_file", objects_scenario_file));
  std::mutex m;
  std::vector<humanoid_skills::TrainingStats::ConstPtr> stats;
  auto sub = nh.subscribe<humanoid_skills::TrainingStats>("training_stats", 16,
                                                          [&](const humanoid_skills::TrainingStats::ConstPtr& s) {
                                                            std::lock_guard<std::mutex> l(m);
                                                            stats.push_back(s);
                                                          });
  // w0's own state, to cut to one env for the resumed run below.
  humanoid_skills::BatchState::ConstPtr real;
  auto state_sub = nh.subscribe<humanoid_skills::BatchState>("/w0/state", 1, [&](const humanoid_skills::BatchState::ConstPtr& s) {
    std::lock_guard<std::mutex> l(m);
    if (!real && s->num_envs == 2) real = s;
  });
  ASSERT_TRUE(waitFor(m, [&] { return real != nullptr; }, 120.0)) << "no state from w0";
  state_sub.shutdown();
  ASSERT_TRUE(waitFor(m, [&] { return !stats.empty() && stats.back()->iteration >= 2; }, 150.0))
      << "no TrainingStats of iteration 2 (got " << stats.size() << ")";
  {
    std::lock_guard<std::mutex> l(m);
    const auto& s = *stats.back();
    EXPECT_EQ(s.iteration, 2u);
    for (float v : {s.loss, s.policy_loss, s.value_loss, s.entropy, s.approx_kl}) EXPECT_TRUE(std::isfinite(v)) << v;
    // Both workers' rollouts merged: 2 workers x 2 envs x 32 steps x 2 iterations.
    ASSERT_EQ(s.workers.size(), 2u);
    EXPECT_EQ(s.workers[0], "w0");
    EXPECT_EQ(s.workers[1], "w1");
    EXPECT_EQ(s.worker_envs[0] + s.worker_envs[1], 4u);
    EXPECT_EQ(s.worker_env_steps[0], 128u);
    EXPECT_EQ(s.worker_env_steps[1], 128u);
    EXPECT_EQ(s.env_steps, 256u);
    // Each worker's own object (train_worker.launch object:= on w1) and a success rate per worker.
    EXPECT_EQ(s.worker_objects, (std::vector<std::string>{"cube", "sphere"}));
    EXPECT_EQ(s.worker_success_rate.size(), 2u);
    ASSERT_EQ(s.worker_episodes.size(), 2u);
    EXPECT_EQ(s.worker_episodes[0] + s.worker_episodes[1], s.episodes);
  }
  ASSERT_TRUE(waitFor(m, [&] { return csvIterations(run_dir + "/progress.csv").size() >= 2; }, 30.0));
  {
    std::ifstream f(run_dir + "/progress.csv");
    std::string header;
    std::getline(f, header);
    // The per-worker columns close the row; the command back-channel's counters are gone (a_proc
    // comes from the state).
    const std::string tail = ",episodes_w0,success_w0,episodes_w1,success_w1";
    ASSERT_GE(header.size(), tail.size());
    EXPECT_EQ(header.substr(header.size() - tail.size()), tail) << header;
    EXPECT_EQ(header.find("commands"), std::string::npos) << header;
    std::string line;
    int rows = 0;
    while (std::getline(f, line)) {
      if (!line.empty()) ++rows;
    }
    EXPECT_EQ(rows, 2);
  }
  // The first trainer has saved and exited; resume its run directory with a 4-iteration budget and
  // the update of each iteration running beside the next rollout.
  ASSERT_TRUE(waitFor(m, [&] { return std::filesystem::exists(run_dir + "/state.pt"); }, 30.0));
  ros::WallDuration(1.0).sleep();
  stats.clear();
  // A foreign state for the resumed trainer: w0's state cut to one env, published on w0's topic
  // every 20 ms from the moment that trainer is connected until it has published iteration 4, so
  // that some arrive in its rollouts, after it has the workers' descriptions. The test starts that
  // trainer after this publisher is advertised, so it connects when it subscribes; the first
  // trainer, started by the launch, can finish its two short iterations before a later publisher
  // reaches it.
  auto foreign_pub = nh.advertise<humanoid_skills::BatchState>("/w0/state", 1);
  ASSERT_TRUE(waitFor(m, [&] { return foreign_pub.getNumSubscribers() >= 1; }, 30.0)) << "feature_node";
  // (rosrun skips executables below the package's build/ folder, where this build puts them.)
  const std::string resumed_log = run_dir + "_resumed.log";
  const std::string cmd = std::string("timeout 150 ") + HS_TRAINER_NODE + " __name:=trainer_resumed _scenario_file:=" +
                          resumed_scenario_file + " _workers:=w0,w1 _resume:=" + run_dir + " _budget_iterations:=4 > " +
                          resumed_log + " 2>&1 &";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  ASSERT_TRUE(waitFor(m, [&] { return foreign_pub.getNumSubscribers() >= 2; }, 60.0)) << "the resumed trainer";
  std::atomic<bool> foreign_on{true};
  std::thread foreign_thread([&, foreign = firstEnvOnly(*real)] {
    while (foreign_on) {
      foreign_pub.publish(foreign);
      ros::WallDuration(0.02).sleep();
    }
  });
  struct Join {
    std::atomic<bool>& on;
    std::thread& t;
    ~Join() { on = false; t.join(); }
  } join{foreign_on, foreign_thread};
  ASSERT_TRUE(waitFor(m, [&] { return !stats.empty() && stats.back()->iteration == 4; }, 120.0))
      << "the resumed run did not publish iteration 4";
  foreign_on = false;
  {
    std::lock_guard<std::mutex> l(m);
    EXPECT_EQ(stats.front()->iteration, 3u) << "the counters continue";
    EXPECT_EQ(stats.back()->env_steps, 512u) << "4 iterations x 128";
    // Overlapped, iteration 4 reports the update of rollout 3, which ran beside rollout 4.
    for (float v : {stats.back()->loss, stats.back()->approx_kl}) EXPECT_TRUE(std::isfinite(v)) << v;
  }
  ASSERT_TRUE(waitFor(m, [&] { return csvIterations(run_dir + "/progress.csv").size() == 4; }, 30.0));
  EXPECT_EQ(csvIterations(run_dir + "/progress.csv"), (std::vector<long>{1, 2, 3, 4})) << "one curve, continued";
  ASSERT_TRUE(waitFor(m, [&] { return std::filesystem::exists(run_dir + "/checkpoints/iter_000004.pt"); }, 30.0))
      << "the overlapped run saves its last update at the end";
  EXPECT_TRUE(std::filesystem::exists(run_dir + "/best.pt.yaml"));
  // The resumed trainer saves and exits after iteration 4.
  std::system("timeout 30 sh -c 'while pgrep -f __name:=trainer_resumed >/dev/null; do sleep 0.2; done'");
  {
    std::stringstream log;
    log << std::ifstream(resumed_log).rdbuf();
    EXPECT_NE(log.str().find("state/features messages dropped"), std::string::npos)
        << "the foreign state was not dropped:\n" << log.str();
  }
  // A scenario naming other worker objects than the workers simulate is refused with the fix.
  const std::string refused_log = run_dir + "_refused.log";
  const std::string refused = std::string("timeout 60 ") + HS_TRAINER_NODE + " __name:=trainer_refused _scenario_file:=" +
                              objects_scenario_file + " _workers:=w0,w1 _run_dir:=" + run_dir + "_refused > " + refused_log + " 2>&1";
  const int rc = std::system(refused.c_str());
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 1) << "rc " << rc;
  std::stringstream log;
  log << std::ifstream(refused_log).rdbuf();
  EXPECT_NE(log.str().find("worker 'w1' (2 of 2) simulates 'sphere'; start the run with train.launch objects:=cube,cube"),
            std::string::npos)
      << log.str();
  EXPECT_FALSE(std::filesystem::exists(run_dir + "_refused/progress.csv")) << "a refused run writes no curve";
  // Remove the runs once they are gone.
  std::error_code ec;
  if (!testing::Test::HasFailure()) {
    std::filesystem::remove_all(run_dir, ec);
    std::filesystem::remove_all(run_dir + "_refused", ec);
    std::filesystem::remove(refused_log, ec);
    std::filesystem::remove(resumed_log, ec);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_trainer");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
