// gtest (no master): the training loop over a fake VecEnv — reward alignment, done masking,
// bootstrap at the rollout's end, episode statistics, the evaluation, TrainLoop's progress.csv,
// resume and determinism per seed, and TrainerConfig's key checks.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/scenario_file.h"
#include "humanoid_skills/learning/episode_stats.h"
#include "humanoid_skills/learning/evaluation.h"
#include "humanoid_skills/learning/rollout.h"
#include "humanoid_skills/learning/trainer_config.h"

using namespace humanoid_skills;
using namespace humanoid_skills::learning;

namespace {
std::string tempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("hs_test_rollout_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

/// N envs of `length` steps each (env e starts e steps into its first episode). Observation
/// [episode_step / length, env / N]; the reward of a transition is 10 x the first action entry it
/// was given plus the step it left (so a test can tell which action and step a reward belongs to);
/// milestone 0 passes from episode step 2 on, milestone 1 never; success flag at step >= 3.
class FakeEnv : public VecEnv {
 public:
  FakeEnv(int n, int length) : n_(n), length_(length), step_(n) {
    for (int e = 0; e < n; ++e) step_[e] = e % length;
  }
  int numEnvs() const override { return n_; }
  const std::vector<std::string>& milestoneNames() const override { return names_; }
  std::vector<EnvGroup> groups() const override { return {{"a", "cube", 0, n_ / 2, 0}, {"b", "cube", n_ / 2, n_ - n_ / 2, 0}}; }
  bool reset(EnvTick& out) override {
    fill(out, torch::zeros({n_}), torch::zeros({n_}));
    return true;
  }
  bool step(const torch::Tensor& action, EnvTick& out) override {
    if (stop_after_ >= 0 && steps_ >= stop_after_) return false;
    if (throw_after_ >= 0 && steps_ >= throw_after_) throw std::runtime_error("fake worker: its robot changed");
    ++steps_;
    last_action_ = action.clone();
    last_obs_ = current_obs_.clone();
    torch::Tensor reward = torch::zeros({n_}), done = torch::zeros({n_});
    for (int e = 0; e < n_; ++e) {
      const float r = 10.f * std::clamp(action[e][0].item<float>(), -1.f, 1.f) + static_cast<float>(step_[e]);
      if (++step_[e] >= length_) {  // the episode ends: the next state is a new episode's first
        step_[e] = 0;
        done[e] = 1.f;
      } else {
        reward[e] = r;
      }
    }
    fill(out, reward, done);
    return true;
  }
  int stop_after_ = -1, throw_after_ = -1, steps_ = 0;
  torch::Tensor last_action_, last_obs_, current_obs_;

 private:
  void fill(EnvTick& out, const torch::Tensor& reward, const torch::Tensor& done) {
    out.obs = torch::zeros({n_, 2});
    out.reward = reward;
    out.done = done;
    out.info.milestone_passed.assign(static_cast<std::size_t>(n_) * 2, 0);
    out.info.milestone_pass.assign(static_cast<std::size_t>(n_) * 2, 0);
    out.info.success.assign(n_, 0);
    out.info.root_height.assign(n_, 0.f);
    out.info.episode_step.assign(n_, 0);
    for (int e = 0; e < n_; ++e) {
      out.obs[e][0] = static_cast<float>(step_[e]) / length_;
      out.obs[e][1] = static_cast<float>(e) / n_;
      out.info.milestone_passed[e * 2] = step_[e] >= 2;
      out.info.milestone_pass[e * 2] = step_[e] >= 2;
      out.info.success[e] = step_[e] >= 3;
      out.info.root_height[e] = 0.1f * step_[e];
      out.info.episode_step[e] = step_[e];
    }
    current_obs_ = out.obs.clone();
  }
  int n_, length_;
  std::vector<int> step_;
  std::vector<std::string> names_ = {"reached", "never"};
};

ActorCritic tinyNet() { return ActorCritic(PolicyConfig{2, 1, {16}, -0.5}); }

// A TrainLoop config for the fake envs: a checkpoint and a best.pt score every iteration, one thread.
TrainLoopConfig fakeLoop(long iterations) {
  TrainLoopConfig lc;
  lc.scenario = "fake";
  lc.checkpoint_every = 1;
  lc.best_min_episodes = 1;
  lc.max_iterations = iterations;
  lc.torch_threads = 1;
  return lc;
}

// The checkpoint meta of tinyNet() on an empty layout.
CheckpointMeta fakeMeta() {
  CheckpointMeta meta;
  meta.config = PolicyConfig{2, 1, {16}, -0.5};
  meta.layout = control::ObservationLayout();
  return meta;
}

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

// The cells of one progress.csv line.
std::vector<std::string> csvCells(const std::string& line) {
  std::vector<std::string> c;
  std::stringstream ss(line);
  for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
  return c;
}

// The strength curriculum of the tests below: 1.5 x, lowered by 0.2 to 1 whenever half of 4
// ended episodes passed `reached`.
void strengthCurriculum(TrainLoopConfig& lc) {
  lc.strength.start = 1.5;
  lc.strength.step = 0.2;
  lc.strength.floor = 1.0;
  lc.strength.milestone = "reached";
  lc.strength.pass_rate = 0.5;
  lc.strength.min_episodes = 4;
}

// progress.csv without its wall-time columns (elapsed_s, env_steps_per_s, t_*_s).
std::vector<std::string> withoutTimes(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  std::vector<int> drop;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::stringstream ss(lines[i]);
    std::string cell, row;
    int c = 0;
    while (std::getline(ss, cell, ',')) {
      if (i == 0 && (cell == "elapsed_s" || cell == "env_steps_per_s" || cell.rfind("t_", 0) == 0)) drop.push_back(c);
      if (std::find(drop.begin(), drop.end(), c) == drop.end()) row += cell + ",";
      ++c;
    }
    out.push_back(row);
  }
  return out;
}
}  // namespace

TEST(Rollout, RewardsAlignWithTheActionThatEarnedThemAndDoneMarksNewEpisodes) {
  torch::manual_seed(3);
  FakeEnv env(4, 5);
  ActorCritic net = tinyNet();
  torch::Generator gen = at::detail::createCPUGenerator(4);
  RolloutBuffer buf(7, 4, 2, 1);
  EnvTick next;
  ASSERT_TRUE(env.reset(next));
  EpisodeStats stats(4, 2, SuccessRule{{0}, false});
  double reward_sum = 0, t_infer = 0;
  ASSERT_TRUE(collectRollout(env, net, &gen, buf, next, stats, reward_sum, t_infer));
  double sum = 0;
  for (int t = 0; t < 7; ++t) {
    for (int e = 0; e < 4; ++e) {
      const float step = buf.obs[t][e][0].item<float>() * 5;  // the step the transition left
      const bool last = std::lround(step) == 4;               // the transition ends the episode
      const float expect = last ? 0.f : 10.f * std::clamp(buf.actions[t][e][0].item<float>(), -1.f, 1.f) + step;
      EXPECT_NEAR(buf.rewards[t][e].item<float>(), expect, 1e-4) << "t " << t << " env " << e;
      // dones[t] = 1 exactly where obs t is the first state of an episode reached in the rollout.
      const bool first = std::lround(step) == 0 && !(t == 0);
      EXPECT_EQ(buf.dones[t][e].item<float>() > 0.5f, first) << "t " << t << " env " << e;
      sum += buf.rewards[t][e].item<float>();
    }
  }
  EXPECT_NEAR(reward_sum, sum, 1e-3);
  // `next` is the tick after the rollout (what the update bootstraps from): env e is 7 steps on.
  for (int e = 0; e < 4; ++e) EXPECT_NEAR(next.obs[e][0].item<float>(), ((e + 7) % 5) / 5.f, 1e-6) << e;
}

TEST(Rollout, GaeMasksAtEpisodeEndsAndBootstrapsTheRolloutsLastTick) {
  // One env, episodes of 3 steps, a rollout of 4 ticks: t = 0, 1, 2 in episode 1, t = 3 the first
  // state of episode 2 (done). With lambda = 1 and gamma = 0.5 the advantages are hand-computable.
  FakeEnv env(1, 3);
  RolloutBuffer buf(4, 1, 2, 1);
  buf.rewards = torch::tensor({1.f, 2.f, 0.f, 4.f}).view({4, 1});
  buf.values = torch::tensor({0.5f, 0.25f, 1.f, 2.f}).view({4, 1});
  buf.dones = torch::tensor({0.f, 0.f, 0.f, 1.f}).view({4, 1});
  const auto next_value = torch::tensor({8.f}), next_done = torch::tensor({0.f});
  auto [adv, ret] = computeGae(buf.rewards, buf.values, buf.dones, next_value, next_done, 0.5, 1.0);
  // t = 2: the transition into the reset state: reward 0, no bootstrap from the new episode's value.
  EXPECT_NEAR(adv[2][0].item<float>(), 0.f - 1.f, 1e-6);
  // t = 3: mid-episode at the rollout's end: bootstraps from next_value.
  EXPECT_NEAR(adv[3][0].item<float>(), 4.f + 0.5f * 8.f - 2.f, 1e-6);
  // t = 1 and t = 0 chain within episode 1 only.
  EXPECT_NEAR(adv[1][0].item<float>(), 2.f + 0.5f * 1.f - 0.25f + 0.5f * (-1.f), 1e-6);
  EXPECT_NEAR(adv[0][0].item<float>(), 1.f + 0.5f * 0.25f - 0.5f + 0.5f * adv[1][0].item<float>(), 1e-6);
  // A done at the rollout's end: no bootstrap.
  auto [adv2, ret2] = computeGae(buf.rewards, buf.values, buf.dones, next_value, torch::tensor({1.f}), 0.5, 1.0);
  EXPECT_NEAR(adv2[3][0].item<float>(), 4.f - 2.f, 1e-6);
}

TEST(EpisodeStats, CountsEndedEpisodesTheirReturnsMilestonesSuccessAndGroups) {
  // 2 envs of 4-step episodes, in phase; 9 ticks: two episodes end per env (ticks 4 and 8).
  FakeEnv env(2, 4);
  EnvTick tick;
  env.reset(tick);
  EpisodeStats stats(2, 2, SuccessRule::fromNames({"reached", "grasp_success"}, env.milestoneNames(), "test"), {0, 1});
  stats.add(tick.reward.data_ptr<float>(), tick.done.data_ptr<float>(), tick.info.milestone_passed, tick.info.success,
            tick.info.root_height);
  const auto zero = torch::zeros({2, 1});
  for (int k = 0; k < 8; ++k) {
    env.step(zero, tick);
    stats.add(tick.reward.data_ptr<float>(), tick.done.data_ptr<float>(), tick.info.milestone_passed, tick.info.success,
              tick.info.root_height);
  }
  const EpisodeTotals t = stats.take();
  // env 0 starts at step 0: episodes end at ticks 4, 8; env 1 starts at step 1: at ticks 3 and 7.
  EXPECT_EQ(t.episodes, 4);
  EXPECT_EQ(t.group_episodes, (std::vector<int>{2, 2}));
  // env 0's first episode has the rewards of steps 0..2 (the 4th transition gets 0): 0 + 1 + 2.
  // env 1's first one started at step 1: 1 + 2. The second episodes: 3 each.
  EXPECT_NEAR(t.return_sum, 3 + 3 + 3 + 3, 1e-6);
  EXPECT_EQ(t.passed, (std::vector<int>{4, 0}));
  EXPECT_EQ(t.successes, 4);  // success flag at step 3 and milestone 'reached'
  EXPECT_NEAR(t.root_max_sum, 4 * 0.3, 1e-5);
  EXPECT_EQ(stats.take().episodes, 0);
  EXPECT_THROW(SuccessRule::fromNames({"stand"}, env.milestoneNames(), "test"), ConfigError);
}

// A fake env that applies an assist force and a strength: it records every value it is given.
class AssistEnv : public FakeEnv {
 public:
  using FakeEnv::FakeEnv;
  bool setAssist(double fraction) override {
    calls.push_back(fraction);
    return true;
  }
  bool setStrength(double scale) override {
    strength_calls.push_back(scale);
    return true;
  }
  bool setCalm(double calm) override {
    calm_calls.push_back(calm);
    return true;
  }
  std::vector<double> calls, strength_calls, calm_calls;
};

// One TrainLoop run on an AssistEnv (4 envs, 6-step episodes: about 5 episodes end per 8-step
// rollout; 'reached' passes in each, 'never' in none) with the aids `aids` configures; the env's
// set_assist and set_strength calls stay in `env`.
static TrainCounters runAidLoop(const std::string& dir, long iterations, bool resume, const std::function<void(TrainLoopConfig&)>& aids,
                         FakeEnv& env) {
  PpoConfig pc;
  pc.num_steps = 8;
  pc.num_minibatches = 2;
  pc.update_epochs = 1;
  torch::manual_seed(5);
  Ppo ppo(tinyNet(), pc, 5);
  RunDirectory rd(dir, 2);
  TrainCounters c;
  if (resume) c = loadTrainingState(rd.statePath(), ppo);
  TrainLoopConfig lc = fakeLoop(iterations);
  aids(lc);
  CheckpointMeta meta;
  meta.config = PolicyConfig{2, 1, {16}, -0.5};
  TrainLoop loop(ppo, rd, meta, c, lc, SuccessRule{{0}, false});
  const std::atomic<bool> stop{false};
  loop.run(env, stop);
  return loop.counters();
}

// The assist curriculum of the tests below: from `start`, lowered by 0.1 (not below `floor`) whenever
// half of 4 ended episodes passed `milestone`.
AidCurriculum assistCurriculum(double start, double floor, const std::string& milestone) {
  return AidCurriculum{start, 0.1, floor, milestone, 0.5, 4};
}

TEST(TrainLoop, AssistCurriculumLowersTheForceWhenTheMilestonePassesAndResumesWhereItWas) {
  auto runOnce = [&](const std::string& dir, long iterations, bool resume, const std::string& milestone,
                     std::vector<double>& calls) {
    AssistEnv env(4, 6);
    const auto c = runAidLoop(dir, iterations, resume,
                              [&](TrainLoopConfig& lc) { lc.assist = assistCurriculum(0.6, 0.3, milestone); }, env);
    calls = env.calls;
    return c;
  };
  std::vector<double> calls;
  const std::string a = tempDir("assist_a");
  const auto c4 = runOnce(a, 4, false, "reached", calls);
  // 0.6 at the start, then one step lower after each iteration's window, not below the floor.
  ASSERT_EQ(calls.size(), 4u);
  EXPECT_DOUBLE_EQ(calls[0], 0.6);
  EXPECT_NEAR(calls[1], 0.5, 1e-12);
  EXPECT_NEAR(calls[2], 0.4, 1e-12);
  EXPECT_NEAR(calls[3], 0.3, 1e-12);
  EXPECT_NEAR(c4.assist, 0.3, 1e-12);
  const auto rows = readLines(a + "/progress.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].substr(rows[0].size() - 7), ",assist") << rows[0];
  EXPECT_EQ(rows[1].substr(rows[1].rfind(',') + 1), "0.6");  // the fraction of that iteration's rollout
  EXPECT_EQ(rows[4].substr(rows[4].rfind(',') + 1), "0.3");
  // A resume continues at the saved fraction, not at the start value.
  const auto c5 = runOnce(a, 5, true, "reached", calls);
  EXPECT_EQ(c5.iteration, 5);
  ASSERT_FALSE(calls.empty());
  EXPECT_NEAR(calls[0], 0.3, 1e-12);
  // A milestone that never passes keeps the start value.
  const auto cn = runOnce(tempDir("assist_n"), 3, false, "never", calls);
  EXPECT_EQ(calls, std::vector<double>{0.6});
  EXPECT_DOUBLE_EQ(cn.assist, 0.6);
  // A milestone the graph lacks is refused before anything runs.
  EXPECT_THROW(runOnce(tempDir("assist_x"), 1, false, "stand", calls), ConfigError);
}

// A resumed stage whose aid has another start or milestone than the run's starts the aid again at
// its start (a new stage of the curriculum); the same start and milestone continue the saved value.
TEST(TrainLoop, AResumedStageWithAnotherAidStartOrMilestoneStartsTheAidAgain) {
  const std::string dir = tempDir("assist_restart");
  auto stage = [&](long iterations, bool resume, double start, const std::string& milestone) {
    AssistEnv env(4, 6);
    const auto c = runAidLoop(dir, iterations, resume,
                              [&](TrainLoopConfig& lc) { lc.assist = assistCurriculum(start, 0.0, milestone); }, env);
    return std::make_pair(env.calls, c);
  };
  auto [first, c1] = stage(3, false, 0.6, "reached");
  ASSERT_FALSE(first.empty());
  EXPECT_DOUBLE_EQ(first[0], 0.6);
  EXPECT_NEAR(c1.assist, 0.3, 1e-12);  // lowered after each of 3 windows
  EXPECT_DOUBLE_EQ(c1.assist_start, 0.6);
  EXPECT_DOUBLE_EQ(c1.assist_milestone, 0.0);  // 'reached' is the graph's first milestone
  // A new stage: another start.
  auto [second, c2] = stage(5, true, 0.8, "reached");
  ASSERT_FALSE(second.empty());
  EXPECT_DOUBLE_EQ(second[0], 0.8);
  EXPECT_NEAR(c2.assist, 0.6, 1e-12);
  // The same stage resumed: it continues.
  auto [third, c3] = stage(6, true, 0.8, "reached");
  ASSERT_FALSE(third.empty());
  EXPECT_NEAR(third[0], 0.6, 1e-12);
  EXPECT_NEAR(c3.assist, 0.5, 1e-12);
  // Another milestone, the same start: a new stage too.
  auto [fourth, c4] = stage(7, true, 0.8, "never");
  ASSERT_FALSE(fourth.empty());
  EXPECT_DOUBLE_EQ(fourth[0], 0.8);
  EXPECT_DOUBLE_EQ(c4.assist, 0.8);
  EXPECT_DOUBLE_EQ(c4.assist_milestone, 1.0);
}

// A fake env with a start mix: env e's k-th episode starts from posture k (of "supine", "kneel",
// "stand"), so each done tick carries the new episode's posture, not the one that ended.
class StartEnv : public AssistEnv {
 public:
  StartEnv(int n, int length) : AssistEnv(n, length), episode_(n, 0) {}
  std::vector<std::string> startPoses() const override { return {"supine", "kneel", "stand"}; }
  bool reset(EnvTick& out) override {
    AssistEnv::reset(out);
    mark(out);
    return true;
  }
  bool step(const torch::Tensor& action, EnvTick& out) override {
    if (!AssistEnv::step(action, out)) return false;
    for (int e = 0; e < numEnvs(); ++e) episode_[e] += out.done[e].item<float>() > 0.5f;
    mark(out);
    return true;
  }

 private:
  void mark(EnvTick& out) {
    out.info.start_pose.resize(numEnvs());
    for (int e = 0; e < numEnvs(); ++e) out.info.start_pose[e] = static_cast<std::int16_t>(episode_[e] % 3);
  }
  std::vector<int> episode_;
};

TEST(EpisodeStats, CountsEachEpisodeUnderThePostureItStartedFrom) {
  StartEnv env(2, 4);
  EnvTick tick;
  env.reset(tick);
  EpisodeStats stats(2, 2, SuccessRule::fromNames({"reached"}, env.milestoneNames(), "test"));
  stats.countStarts(3);
  auto add = [&] {
    stats.add(tick.reward.data_ptr<float>(), tick.done.data_ptr<float>(), tick.info.milestone_passed, tick.info.success,
              tick.info.root_height);
    stats.noteStarts(tick.info.start_pose);
  };
  add();
  const auto zero = torch::zeros({2, 1});
  for (int k = 0; k < 8; ++k) {
    env.step(zero, tick);
    add();
  }
  // Each env ends two episodes (started from postures 0 and 1); the done ticks carry 1 and 2.
  const EpisodeTotals t = stats.take();
  EXPECT_EQ(t.episodes, 4);
  EXPECT_EQ(t.start_episodes, (std::vector<int>{2, 2, 0}));
  EXPECT_EQ(t.start_successes, (std::vector<int>{2, 2, 0}));
  EXPECT_EQ(stats.take().start_episodes, (std::vector<int>{0, 0, 0}));
  // Without countStarts nothing is counted per posture.
  EpisodeStats plain(2, 2, SuccessRule::fromNames({"reached"}, env.milestoneNames(), "test"));
  plain.noteStarts(tick.info.start_pose);
  EXPECT_TRUE(plain.take().start_episodes.empty());
}

TEST(TrainLoop, WritesAnEpisodeCountAndSuccessRatePerStartPosture) {
  const std::string a = tempDir("starts");
  StartEnv env(4, 6);
  runAidLoop(a, 3, false, [](TrainLoopConfig&) {}, env);
  const auto rows = readLines(a + "/progress.csv");
  ASSERT_EQ(rows.size(), 4u);
  const std::string cols = ",episodes_start_supine,success_start_supine,episodes_start_kneel,success_start_kneel,"
                           "episodes_start_stand,success_start_stand,end_reached_start_supine,end_never_start_supine,"
                           "end_reached_start_kneel,end_never_start_kneel,end_reached_start_stand,end_never_start_stand,"
                           "time_reached_start_supine,time_never_start_supine,time_reached_start_kneel,"
                           "time_never_start_kneel,time_reached_start_stand,time_never_start_stand";
  ASSERT_GE(rows[0].size(), cols.size());
  EXPECT_EQ(rows[0].substr(rows[0].size() - cols.size()), cols) << rows[0];
  // 4 envs of 6-step episodes (env e starts at step e), 8 steps an iteration: the first
  // iteration ends one episode of each env, every one started supine, each passing 'reached' at
  // its end and never 'never'; nothing else ended yet.
  const std::vector<std::string> c = csvCells(rows[1]);
  ASSERT_GE(c.size(), 18u);
  EXPECT_EQ(c[c.size() - 18], "4");
  EXPECT_EQ(c[c.size() - 16], "0");
  EXPECT_EQ(c[c.size() - 15], "nan");
  EXPECT_EQ(c[c.size() - 12], "1") << "supine starts ending on 'reached'";
  EXPECT_EQ(c[c.size() - 11], "0");
  EXPECT_EQ(c[c.size() - 10], "nan") << "no kneeling start has ended";
  // The share of the states passing: 'reached' passes from episode step 2 on. Env e's first
  // episode runs from step e to 5 (its reset state included), so it spends 4/6, 4/5, 4/4 and 3/3
  // of its states passing; 'never' none.
  EXPECT_NEAR(std::stod(c[c.size() - 6]), (4.0 / 6 + 4.0 / 5 + 1 + 1) / 4, 1e-5) << "time passing 'reached', supine starts";
  EXPECT_EQ(c[c.size() - 5], "0");
  EXPECT_EQ(c[c.size() - 4], "nan") << "no kneeling start has ended";
}

// An aid keyed on a start posture (`start_pose`) counts only the episodes that started from it.
// StartEnv's env e starts its k-th episode from posture k % 3 (supine, kneel, stand) and every
// episode passes 'reached' at its end; 4 envs, 6-step episodes, 8 steps an iteration, a decision
// per 4 counted episodes. Unkeyed, the four supine-start episodes of iteration 1 and the four
// kneeling ones of iteration 2 lower the force twice; keyed on kneel, only iteration 2's do; keyed
// on stand, none has ended in two iterations. A posture the mix lacks is refused.
TEST(TrainLoop, AnAidKeyedOnAStartPostureCountsOnlyTheEpisodesFromIt) {
  auto run = [&](const std::string& pose) {
    StartEnv env(4, 6);
    runAidLoop(tempDir("aid_pose_" + pose), 2, false,
               [&](TrainLoopConfig& lc) {
                 lc.assist = assistCurriculum(0.6, 0.0, "reached");
                 lc.assist.start_pose = pose;
               },
               env);
    return env.calls;
  };
  const auto all = run("");
  ASSERT_EQ(all.size(), 3u);
  EXPECT_NEAR(all[2], 0.4, 1e-12);
  const auto kneel = run("kneel");
  ASSERT_EQ(kneel.size(), 2u);
  EXPECT_NEAR(kneel[1], 0.5, 1e-12);
  EXPECT_EQ(run("stand"), std::vector<double>{0.6});
  EXPECT_THROW(run("prone"), ConfigError);
}

TEST(Evaluation, TurnsTheAssistForceOffBeforeTheFirstStep) {
  AssistEnv env(4, 5);
  ActorCritic net = tinyNet();
  const std::atomic<bool> stop{false};
  const auto r = evaluatePolicy(env, net, 4, SuccessRule{{0}, false}, stop);
  EXPECT_EQ(env.calls, std::vector<double>{0.0});
  EXPECT_TRUE(r.assist_off);
  EXPECT_EQ(r.assist_force_max, 0.0);
  EXPECT_EQ(env.strength_calls, std::vector<double>{1.0}) << "the torque limits back at 1 x before the first step";
  EXPECT_TRUE(r.strength_full);
  EXPECT_EQ(r.strength_max, 1.0);
  EXPECT_EQ(env.calm_calls, std::vector<double>{0.0}) << "all of the domain randomization before the first step";
  EXPECT_TRUE(r.randomization_full);
}

// The calm curriculum: the share of the domain randomization withheld starts at `start`, is lowered
// toward 0 as the milestone passes, is a progress.csv column, and a resume continues at the saved share.
TEST(TrainLoop, CalmCurriculumLowersTheWithheldRandomizationToZeroAndResumesWhereItWas) {
  auto runOnce = [&](const std::string& dir, long iterations, bool resume, std::vector<double>& calls) {
    AssistEnv env(4, 6);
    const auto c = runAidLoop(dir, iterations, resume,
                              [](TrainLoopConfig& lc) { lc.calm = AidCurriculum{0.4, 0.1, 0.0, "reached", 0.5, 4}; }, env);
    calls = env.calm_calls;
    EXPECT_TRUE(env.calls.empty() && env.strength_calls.empty()) << "no other aid, no other call";
    return c;
  };
  std::vector<double> calls;
  const std::string a = tempDir("calm_a");
  const auto c5 = runOnce(a, 5, false, calls);
  ASSERT_EQ(calls.size(), 5u);
  EXPECT_DOUBLE_EQ(calls[0], 0.4);
  EXPECT_NEAR(calls[1], 0.3, 1e-12);
  EXPECT_NEAR(calls[2], 0.2, 1e-12);
  EXPECT_NEAR(calls[3], 0.1, 1e-12);
  EXPECT_EQ(calls[4], 0.0) << "the floor exactly (0.4 - 4 x 0.1 is 2.8e-17 in doubles)";
  EXPECT_EQ(c5.calm, 0.0);
  const auto rows = readLines(a + "/progress.csv");
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0].substr(rows[0].size() - 5), ",calm") << rows[0];
  EXPECT_EQ(rows[1].substr(rows[1].rfind(',') + 1), "0.4");
  const auto c6 = runOnce(a, 6, true, calls);
  EXPECT_EQ(c6.iteration, 6);
  ASSERT_FALSE(calls.empty());
  EXPECT_NEAR(calls[0], 0.0, 1e-12) << "a resume continues at the saved share";
}

// The strength curriculum: the torque-limit scale starts at `start`, is lowered toward its floor of 1
// as the milestone passes, is a progress.csv column, and a resume continues at the saved scale.
TEST(TrainLoop, StrengthCurriculumLowersTheTorqueScaleToItsFloorAndResumesWhereItWas) {
  auto runOnce = [&](const std::string& dir, long iterations, bool resume, std::vector<double>& calls) {
    AssistEnv env(4, 6);
    const auto c = runAidLoop(dir, iterations, resume, strengthCurriculum, env);
    calls = env.strength_calls;
    EXPECT_TRUE(env.calls.empty()) << "no assist curriculum, no set_assist";
    return c;
  };
  std::vector<double> calls;
  const std::string a = tempDir("strength_a");
  const auto c4 = runOnce(a, 4, false, calls);
  ASSERT_EQ(calls.size(), 4u);
  EXPECT_DOUBLE_EQ(calls[0], 1.5);
  EXPECT_NEAR(calls[1], 1.3, 1e-12);
  EXPECT_NEAR(calls[2], 1.1, 1e-12);
  EXPECT_NEAR(calls[3], 1.0, 1e-12);  // the floor, not 0.9
  EXPECT_NEAR(c4.strength, 1.0, 1e-12);
  EXPECT_LT(c4.assist, 0) << "the assist curriculum is off: nothing saved for it";
  const auto rows = readLines(a + "/progress.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].substr(rows[0].size() - 9), ",strength") << rows[0];
  EXPECT_EQ(rows[1].substr(rows[1].rfind(',') + 1), "1.5");
  const auto c5 = runOnce(a, 5, true, calls);
  EXPECT_EQ(c5.iteration, 5);
  ASSERT_FALSE(calls.empty());
  EXPECT_NEAR(calls[0], 1.0, 1e-12) << "a resume continues at the saved scale";
}

// A fake env with `own` start states: the k-th startStates() answers env 0 with k states (a joint
// angle k + i each) and env 1 with none; setStartStates records what it is handed.
class StartStatesEnv : public FakeEnv {
 public:
  using FakeEnv::FakeEnv;
  StartStates startStates() override {
    ++asked;
    if (!answer) return {};
    StartStates s;
    s.num_joints = 1;
    s.count = {static_cast<std::uint32_t>(asked), 0u, 0u, 0u};
    for (int i = 0; i < asked; ++i) {
      s.joint_position.push_back(asked + i);
      s.root_pose.insert(s.root_pose.end(), {0.0, 0.0, 0.4, 0.0, 0.0, 0.0, 1.0});
    }
    return s;
  }
  bool setStartStates(const StartStates& s) override {
    given.push_back(s);
    return true;
  }
  int asked = 0;
  bool answer = true;
  std::vector<StartStates> given;
};

// state.pt keeps the envs' own start states of its save and a resume hands them back before the
// first step; an env that keeps none (or cannot tell) leaves the last ones saved, and a state
// without any hands nothing back.
TEST(TrainLoop, TheTrainingStateKeepsTheOwnStartStatesAndAResumeHandsThemBack) {
  const std::string dir = tempDir("start_states");
  auto run = [&](long iterations, bool resume, bool answer, StartStatesEnv& env) {
    env.answer = answer;
    runAidLoop(dir, iterations, resume, [](TrainLoopConfig&) {}, env);
  };
  StartStatesEnv first(4, 6);
  run(3, false, true, first);
  EXPECT_EQ(first.asked, 4) << "asked at each of the 3 iterations' saves and at the end";
  EXPECT_TRUE(first.given.empty()) << "a new run has none to hand back";
  Ppo probe(tinyNet(), PpoConfig{}, 5);
  const StartStates saved = loadTrainingState(dir + "/state.pt", probe).start_states;
  ASSERT_EQ(saved.count, (std::vector<std::uint32_t>{4, 0, 0, 0}));
  EXPECT_EQ(saved.num_joints, 1);
  EXPECT_EQ(saved.joint_position, (std::vector<double>{4, 5, 6, 7}));
  ASSERT_EQ(saved.root_pose.size(), 28u);
  EXPECT_DOUBLE_EQ(saved.root_pose[2], 0.4);
  // The resume hands them back once; this env answers nothing, so the state keeps them.
  StartStatesEnv second(4, 6);
  run(5, true, false, second);
  ASSERT_EQ(second.given.size(), 1u);
  EXPECT_EQ(second.given[0].count, saved.count);
  EXPECT_EQ(second.given[0].joint_position, saved.joint_position);
  EXPECT_EQ(second.given[0].root_pose, saved.root_pose);
  EXPECT_EQ(loadTrainingState(dir + "/state.pt", probe).start_states.joint_position, saved.joint_position);
  // A run whose env never kept any: nothing saved, nothing handed back.
  const std::string none = tempDir("start_states_none");
  StartStatesEnv n1(4, 6);
  n1.answer = false;
  runAidLoop(none, 2, false, [](TrainLoopConfig&) {}, n1);
  EXPECT_TRUE(loadTrainingState(none + "/state.pt", probe).start_states.empty());
  StartStatesEnv n2(4, 6);
  runAidLoop(none, 3, true, [](TrainLoopConfig&) {}, n2);
  EXPECT_TRUE(n2.given.empty());
}

// A stage that adds an aid on a resume (the strength curriculum's run resumed with an assist force):
// the file's rows are rewritten under the new header, each cell under its own column name, so that
// the new rows' assist value does not sit in the strength column.
TEST(TrainLoop, AResumeThatAddsAnAidRewritesTheProgressColumnsByName) {
  const std::string a = tempDir("aid_added");
  {
    AssistEnv env(4, 6);
    runAidLoop(a, 2, false, strengthCurriculum, env);
  }
  const auto before = readLines(a + "/progress.csv");
  ASSERT_EQ(before.size(), 3u);
  ASSERT_EQ(before[0].find(",assist"), std::string::npos);
  {
    AssistEnv env(4, 6);
    runAidLoop(a, 3, true, [&](TrainLoopConfig& lc) {
      strengthCurriculum(lc);
      lc.assist.start = 0.6;
      lc.assist.step = 0.1;
      lc.assist.milestone = "never";
      lc.assist.min_episodes = 4;
    }, env);
  }
  const auto rows = readLines(a + "/progress.csv");
  ASSERT_EQ(rows.size(), 4u);
  const auto head = csvCells(rows[0]);
  ASSERT_GE(head.size(), 2u);
  EXPECT_EQ(head[head.size() - 2], "assist");
  EXPECT_EQ(head.back(), "strength");
  for (std::size_t r = 1; r < rows.size(); ++r) EXPECT_EQ(csvCells(rows[r]).size(), head.size()) << rows[r];
  // The older rows: no assist value, their strength kept; every other cell as it was.
  const auto old1 = csvCells(before[1]), new1 = csvCells(rows[1]);
  EXPECT_EQ(new1[head.size() - 2], "nan");
  EXPECT_EQ(new1.back(), old1.back());
  EXPECT_EQ(std::vector<std::string>(new1.begin(), new1.end() - 2), std::vector<std::string>(old1.begin(), old1.end() - 1));
  // The resumed row: its assist under assist, its strength under strength.
  const auto new3 = csvCells(rows[3]);
  EXPECT_EQ(new3[0], "3");
  EXPECT_EQ(new3[head.size() - 2], "0.6");
  EXPECT_EQ(new3.back(), "1.1");
}

TEST(Evaluation, ReportsTheGraphsMilestonesAndStopsAfterTheEpisodes) {
  FakeEnv env(4, 5);
  ActorCritic net = tinyNet();
  const std::atomic<bool> stop{false};
  const auto r = evaluatePolicy(env, net, 6, SuccessRule{{0}, false}, stop);
  EXPECT_TRUE(r.complete);
  EXPECT_GE(r.totals.episodes, 6);
  EXPECT_EQ(r.milestones, env.milestoneNames());
  EXPECT_DOUBLE_EQ(r.totals.passRate(0), 1.0);
  EXPECT_DOUBLE_EQ(r.totals.passRate(1), 0.0);
  // It acts with the mean action.
  torch::NoGradGuard ng;
  EXPECT_TRUE(torch::allclose(env.last_action_, net->actionMean(env.last_obs_)));
  const std::string dir = tempDir("eval");
  writeEvaluation(dir, r, {{"scenario", "fake"}, {"checkpoint", "none.pt"}}, 0.005);
  const YAML::Node y = YAML::LoadFile(dir + "/evaluation.yaml");
  EXPECT_EQ(y["scenario"].as<std::string>(), "fake");
  EXPECT_EQ(y["milestone_pass_rate"]["reached"].as<double>(), 1.0);
  EXPECT_EQ(y["milestone_pass_rate"]["never"].as<double>(), 0.0);
  EXPECT_TRUE(y["penetration"]["robot_object"]);
  const auto curve = readLines(dir + "/score_passing.csv");
  ASSERT_GE(curve.size(), 6u);
  EXPECT_EQ(curve[0], "episode_step,time_s,envs,reached,never,success");
}

TEST(TrainLoop, WritesOneRowPerIterationResumesAndIsDeterministicPerSeed) {
  PpoConfig pc;
  pc.num_steps = 8;
  pc.num_minibatches = 2;
  pc.update_epochs = 2;
  auto runOnce = [&](const std::string& dir, long iterations, bool resume) {
    torch::manual_seed(11);
    FakeEnv env(4, 6);
    Ppo ppo(tinyNet(), pc, 11);
    RunDirectory rd(dir, 2);
    TrainCounters c;
    if (resume) c = loadTrainingState(rd.statePath(), ppo);
    TrainLoopConfig lc = fakeLoop(iterations);
    lc.seed = 11;
    const CheckpointMeta meta = fakeMeta();
    TrainLoop loop(ppo, rd, meta, c, lc, SuccessRule{{0}, false});
    const std::atomic<bool> stop{false};
    loop.run(env, stop);
    return loop.counters();
  };
  const std::string a = tempDir("a"), b = tempDir("b");
  const auto ca = runOnce(a, 3, false);
  EXPECT_EQ(ca.iteration, 3);
  EXPECT_EQ(ca.env_steps, 3 * 8 * 4);
  const auto rows = readLines(a + "/progress.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_NE(rows[0].find(",pass_reached,pass_never,episodes_a,success_a,episodes_b,success_b"), std::string::npos) << rows[0];
  EXPECT_TRUE(std::filesystem::exists(a + "/state.pt"));
  EXPECT_TRUE(std::filesystem::exists(a + "/best.pt"));
  // Same seeds, same env: the same log but for the wall-time columns.
  runOnce(b, 3, false);
  EXPECT_EQ(withoutTimes(readLines(b + "/progress.csv")), withoutTimes(rows));
  // Resume to 5 iterations: the log continues with rows 4 and 5.
  const auto cr = runOnce(a, 5, true);
  EXPECT_EQ(cr.iteration, 5);
  const auto rows5 = readLines(a + "/progress.csv");
  ASSERT_EQ(rows5.size(), 6u);
  EXPECT_EQ(rows5[3], rows[3]);
  EXPECT_EQ(rows5[5].substr(0, 2), "5,");
}

// A fatal error in iteration 3 (the env throws, as TopicVecEnv does when a worker's robot changes):
// the error leaves run(), and before it the training state of iteration 2 is saved, so a resume
// continues at 3 with nothing lost (checkpoints only every 100 iterations, so no periodic save
// covers it). At every iteration, best.pt on disk is never from a later iteration than state.pt.
TEST(TrainLoop, AFatalErrorSavesTheLastIterationAndBestNeverLeadsTheState) {
  PpoConfig pc;
  pc.num_steps = 8;
  pc.num_minibatches = 2;
  pc.update_epochs = 2;
  const std::string dir = tempDir("fatal");
  auto iterationOf = [](const std::string& sidecar) {
    return std::filesystem::exists(sidecar) ? YAML::LoadFile(sidecar)["iteration"].as<long>() : -1L;
  };
  auto makeLoop = [&](Ppo& ppo, RunDirectory& rd, TrainCounters c, long iterations) {
    TrainLoopConfig lc = fakeLoop(iterations);
    lc.checkpoint_every = 100;
    const CheckpointMeta meta = fakeMeta();
    return TrainLoop(ppo, rd, meta, c, lc, SuccessRule{{0}, false});
  };
  {
    torch::manual_seed(3);
    FakeEnv env(4, 6);
    env.throw_after_ = 2 * 8 + 3;  // inside iteration 3's rollout
    Ppo ppo(tinyNet(), pc, 3);
    RunDirectory rd(dir, 2);
    TrainLoop loop = makeLoop(ppo, rd, TrainCounters{}, 10);
    const std::atomic<bool> stop{false};
    int checked = 0;
    EXPECT_THROW(loop.run(env, stop,
                          [&](const IterationReport&) {
                            // The files of the iterations before this one.
                            const long best = iterationOf(dir + "/best.pt.yaml");
                            if (best >= 0) {
                              Ppo probe(tinyNet(), pc, 3);
                              EXPECT_LE(best, loadTrainingState(dir + "/state.pt", probe).iteration);
                              ++checked;
                            }
                          }),
                 std::runtime_error);
    EXPECT_GE(checked, 1) << "best.pt was never written before the error";
  }
  Ppo ppo(tinyNet(), pc, 3);
  RunDirectory rd(dir, 2);
  const TrainCounters c = loadTrainingState(rd.statePath(), ppo);
  EXPECT_EQ(c.iteration, 2);
  EXPECT_EQ(c.env_steps, 2 * 8 * 4);
  EXPECT_EQ(readLines(dir + "/progress.csv").size(), 3u);  // header + iterations 1, 2
  FakeEnv env(4, 6);
  TrainLoop loop = makeLoop(ppo, rd, c, 4);
  const std::atomic<bool> stop{false};
  loop.run(env, stop);
  EXPECT_EQ(loop.counters().iteration, 4);
  const auto rows = readLines(dir + "/progress.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[3].substr(0, 2), "3,");
}

TEST(TrainerConfig, RefusesUnknownKeysNamingTheNearestAndReadsTheBudget) {
  YAML::Node p = YAML::Load("{policy: grasp_hand, checkpoint_evry: 5, run_dir: /tmp/hs_tc_x}");
  try {
    TrainerConfig::fromYaml(p, YAML::Node(), "/root", "/trainer", "stamp");
    FAIL() << "a misspelt key passed";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'checkpoint_every'"), std::string::npos) << e.what();
  }
  YAML::Node q = YAML::Load("{policy: grasp_hand, budget: {minutes: 5}, budget_iterations: 7, ppo: {num_steps: 16}}");
  const auto c = TrainerConfig::fromYaml(q, YAML::Load("{num_steps: 32, gamma: 0.9}"), "/root", "/trainer", "stamp");
  EXPECT_DOUBLE_EQ(c.budget_minutes, 5);
  EXPECT_EQ(c.max_iterations, 7);
  EXPECT_EQ(c.ppo.num_steps, 16);
  EXPECT_DOUBLE_EQ(c.ppo.gamma, 0.9);
  EXPECT_EQ(c.run_dir, "/root/output/runs/unnamed_stamp");
  EXPECT_THROW(TrainerConfig::fromYaml(YAML::Load("{policy: p, budget: {minuts: 5}}"), YAML::Node(), "/r", "/t", "s"),
               ConfigError);
}

// init_checkpoint: a path of the package (resolved), a file that exists, and never with resume.
TEST(TrainerConfig, InitCheckpointIsAnExistingFileAndNotAResume) {
  const std::string root = HS_PACKAGE_ROOT;
  const auto c = TrainerConfig::fromYaml(YAML::Load("{policy: p, init_checkpoint: models/reach_quick.pt, run_dir: /tmp/hs_tc_init}"),
                                         YAML::Node(), root, "/trainer", "stamp");
  EXPECT_EQ(c.init_checkpoint, root + "/models/reach_quick.pt");
  EXPECT_THROW(TrainerConfig::fromYaml(YAML::Load("{policy: p, init_checkpoint: models/none.pt, run_dir: /tmp/hs_tc_init}"),
                                       YAML::Node(), root, "/trainer", "stamp"),
               ConfigError);
  const std::string run = tempDir("tc_init_resume");
  std::ofstream(run + "/state.pt") << "x";
  EXPECT_THROW(TrainerConfig::fromYaml(YAML::Load("{policy: p, init_checkpoint: models/reach_quick.pt, resume: " + run + "}"),
                                       YAML::Node(), root, "/trainer", "stamp"),
               ConfigError);
}

TEST(TrainerConfig, EveryShippedScenarioAndThePpoFileReadWithoutAnUnknownKey) {
  const std::string root = HS_PACKAGE_ROOT;
  const YAML::Node ppo = YAML::LoadFile(root + "/config/ppo.yaml");
  EXPECT_NO_THROW(PpoConfig::fromYaml(ppo, "config/ppo.yaml"));
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(root + "/config/scenarios")) {
    if (f.path().extension() != ".yaml") continue;
    SCOPED_TRACE(f.path().string());
    YAML::Node trainer = YAML::Clone(loadScenario(f.path().string(), root)["trainer"]);
    trainer["run_dir"] = tempDir("scenario_" + f.path().stem().string()) + "/run";
    EXPECT_NO_THROW(TrainerConfig::fromYaml(trainer, ppo, root, f.path().string(), "stamp"));
    ++n;
  }
  EXPECT_GE(n, 20);
}

namespace {
/// One env, 10-step episodes: the root moves 0.2 m along +x per step; milestone 0 passes (now)
/// from episode step 2 on, milestone 1 never; heading +x.
class WalkEnv : public VecEnv {
 public:
  int numEnvs() const override { return 1; }
  const std::vector<std::string>& milestoneNames() const override { return names_; }
  std::vector<EnvGroup> groups() const override { return {{"w", "", 0, 1, 0}}; }
  std::array<double, 2> heading() const override { return {2.0, 0.0}; }  // not unit: the stats normalise
  bool reset(EnvTick& out) override {
    fill(out, false);
    return true;
  }
  bool step(const torch::Tensor&, EnvTick& out) override {
    const bool done = ++step_ >= 10;
    if (done) step_ = 0;
    fill(out, done);
    return true;
  }

 private:
  void fill(EnvTick& out, bool done) {
    out.obs = torch::full({1, 2}, static_cast<float>(step_));
    out.reward = torch::full({1}, done ? 0.f : 1.f);
    out.done = torch::full({1}, done ? 1.f : 0.f);
    out.info.milestone_pass = {static_cast<std::uint8_t>(step_ >= 2), 0};
    out.info.milestone_passed = out.info.milestone_pass;
    out.info.success = {0};
    out.info.root_height = {0.9f};
    out.info.root_xy = {0.2f * step_, 0.f};
    out.info.episode_step = {static_cast<std::uint32_t>(step_)};
  }
  int step_ = 0;
  std::vector<std::string> names_ = {"stand", "never"};
};
}  // namespace

TEST(Evaluation, RecordsEachEpisodesFirstPassPassAtEndAndTheWalkUnderItsGate) {
  WalkEnv env;
  ActorCritic net = tinyNet();
  const std::atomic<bool> stop{false};
  const auto r = evaluatePolicy(env, net, 2, SuccessRule{{0}, false}, stop, "stand", 1.0);
  ASSERT_EQ(r.walk_gate, "stand");
  ASSERT_GE(r.records.size(), 2u);
  for (const auto& ep : r.records) {
    EXPECT_EQ(ep.steps, 10);
    EXPECT_EQ(ep.first_step, (std::vector<long>{2, -1}));
    EXPECT_EQ(ep.pass_at_end, (std::vector<std::uint8_t>{1, 0}));
    // Steps 2 -> 3 ... 8 -> 9 pass at both ends: 7 moves of 0.2 m along the (normalised) heading.
    EXPECT_NEAR(ep.walked, 1.4, 1e-5);
    EXPECT_TRUE(ep.success);
  }
  const std::string dir = tempDir("walk");
  writeEvaluation(dir, r, {{"scenario", "walk"}}, 0.005);
  const YAML::Node y = YAML::LoadFile(dir + "/evaluation.yaml");
  EXPECT_DOUBLE_EQ(y["walk"]["walked_rate"].as<double>(), 1.0);
  EXPECT_NEAR(y["walk"]["distance_mean"].as<double>(), 1.4, 1e-5);
  EXPECT_DOUBLE_EQ(y["milestone_pass_at_end_rate"]["stand"].as<double>(), 1.0);
  EXPECT_DOUBLE_EQ(y["milestone_first_step_mean"]["stand"].as<double>(), 2.0);
  const auto rows = readLines(dir + "/episodes.csv");
  ASSERT_EQ(rows.size(), r.records.size() + 1);
  EXPECT_EQ(rows[0], "episode,env,steps,return,success,walked_m,passed_stand,first_step_stand,at_end_stand,"
                     "passed_never,first_step_never,at_end_never");
  // A gate that walks less than the distance is no walk; a gate the graph lacks gives no measure.
  const auto far = evaluatePolicy(env, net, 2, SuccessRule{{0}, false}, stop, "stand", 1.5);
  writeEvaluation(dir, far, {}, 0.005);
  EXPECT_DOUBLE_EQ(YAML::LoadFile(dir + "/evaluation.yaml")["walk"]["walked_rate"].as<double>(), 0.0);
  EXPECT_TRUE(evaluatePolicy(env, net, 1, SuccessRule{{0}, false}, stop, "walk", 1.0).walk_gate.empty());
}
