// gtest (no master): PPO — GAE against a plain loop, the loss terms against hand-computed values,
// determinism per seed, atomic checkpoint writes under a crash, resume, and a toy task it learns.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/learning/atomic_file.h"
#include "humanoid_skills/learning/ppo.h"
#include "humanoid_skills/learning/score_window.h"
#include "humanoid_skills/learning/training_state.h"

using namespace humanoid_skills;
using namespace humanoid_skills::learning;

namespace {
std::string tempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("hs_test_ppo_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

RolloutBuffer randomRollout(int T, int N, int obs_dim, int act_dim, std::uint64_t seed) {
  torch::manual_seed(seed);
  RolloutBuffer r(T, N, obs_dim, act_dim);
  r.obs = torch::randn({T, N, obs_dim});
  r.actions = torch::randn({T, N, act_dim});
  r.logprobs = -torch::rand({T, N}) * 3;
  r.rewards = torch::randn({T, N});
  r.dones = (torch::rand({T, N}) < 0.2).to(torch::kFloat);
  r.values = torch::randn({T, N});
  return r;
}

/// The tiny actor-critic of the learner tests: 6 inputs, 2 actions, 32-16 hidden, log std -0.5.
ActorCritic smallNet() { return ActorCritic(PolicyConfig{6, 2, {32, 16}, -0.5}); }
}  // namespace

TEST(Gae, MatchesPlainLoop) {
  torch::manual_seed(11);
  const int T = 9, N = 4;
  const auto rewards = torch::randn({T, N}), values = torch::randn({T, N});
  const auto dones = (torch::rand({T, N}) < 0.25).to(torch::kFloat);
  const auto next_value = torch::randn({N});
  const auto next_done = torch::tensor({0.f, 1.f, 0.f, 1.f});
  const double g = 0.99, lam = 0.95;
  auto [adv, ret] = computeGae(rewards, values, dones, next_value, next_done, g, lam);
  for (int n = 0; n < N; ++n) {
    double last = 0;
    for (int t = T - 1; t >= 0; --t) {
      double nonterminal, nv;
      if (t == T - 1) {
        nonterminal = 1.0 - next_done[n].item<double>();
        nv = next_value[n].item<double>();
      } else {
        nonterminal = 1.0 - dones[t + 1][n].item<double>();
        nv = values[t + 1][n].item<double>();
      }
      const double delta = rewards[t][n].item<double>() + g * nv * nonterminal - values[t][n].item<double>();
      last = delta + g * lam * nonterminal * last;
      EXPECT_NEAR(adv[t][n].item<double>(), last, 1e-5) << "t " << t << " env " << n;
      EXPECT_NEAR(ret[t][n].item<double>(), last + values[t][n].item<double>(), 1e-5);
    }
  }
}

TEST(PpoLoss, HandComputedTinyBatch) {
  PpoConfig c;
  c.clip_coef = 0.2;
  c.vf_coef = 0.5;
  c.ent_coef = 0.01;
  c.norm_adv = false;
  c.clip_vloss = true;
  const auto newlp = torch::tensor({0.0, 0.5}, torch::kDouble), oldlp = torch::tensor({0.0, 0.0}, torch::kDouble);
  const auto ent = torch::tensor({1.0, 2.0}, torch::kDouble);
  const auto newv = torch::tensor({1.0, 0.0}, torch::kDouble), oldv = torch::tensor({0.5, 0.5}, torch::kDouble);
  const auto ret = torch::tensor({2.0, 1.0}, torch::kDouble), adv = torch::tensor({1.0, 2.0}, torch::kDouble);
  LossTerms l = ppoLoss(newlp, oldlp, ent, newv, oldv, ret, adv, c);
  // ratio (1, e^0.5): -adv*ratio = (-1, -3.2974), clipped (-1, -2.4) -> max mean -1.7.
  EXPECT_NEAR(l.pg_loss.item<double>(), -1.7, 1e-9);
  // value: unclipped (1, 1), clipped values (0.7, 0.3) -> (1.69, 0.49); 0.5 mean(max) = 0.6725.
  EXPECT_NEAR(l.v_loss.item<double>(), 0.6725, 1e-9);
  EXPECT_NEAR(l.entropy_loss.item<double>(), 1.5, 1e-12);
  EXPECT_NEAR(l.loss.item<double>(), -1.7 - 0.01 * 1.5 + 0.5 * 0.6725, 1e-9);
  EXPECT_NEAR(l.approx_kl.item<double>(), 0.5 * (std::exp(0.5) - 1.0 - 0.5), 1e-9);
  EXPECT_NEAR(l.clipfrac.item<double>(), 0.5, 1e-12);
  // Normalised advantages (-1/sqrt2, 1/sqrt2): pg terms (0.7071, -1.1658) and (0.7071, -0.8485).
  c.norm_adv = true;
  l = ppoLoss(newlp, oldlp, ent, newv, oldv, ret, adv, c);
  EXPECT_NEAR(l.pg_loss.item<double>(), 0.5 * (1 / std::sqrt(2.0) - 1.2 / std::sqrt(2.0)), 1e-6);
  c.clip_vloss = false;
  l = ppoLoss(newlp, oldlp, ent, newv, oldv, ret, adv, c);
  EXPECT_NEAR(l.v_loss.item<double>(), 0.5, 1e-9);
}

TEST(PpoLoss, WeightsScaleEachSamplesPolicyTerm) {
  // The tiny batch above with per-sample weights (decoupled PPO): max terms (-1, -2.4) weighted
  // (0.5, 2) -> mean -2.65; the value and entropy terms and the KL do not change.
  PpoConfig c;
  c.norm_adv = false;
  const auto newlp = torch::tensor({0.0, 0.5}, torch::kDouble), oldlp = torch::tensor({0.0, 0.0}, torch::kDouble);
  const auto ent = torch::tensor({1.0, 2.0}, torch::kDouble);
  const auto newv = torch::tensor({1.0, 0.0}, torch::kDouble), oldv = torch::tensor({0.5, 0.5}, torch::kDouble);
  const auto ret = torch::tensor({2.0, 1.0}, torch::kDouble), adv = torch::tensor({1.0, 2.0}, torch::kDouble);
  const LossTerms plain = ppoLoss(newlp, oldlp, ent, newv, oldv, ret, adv, c);
  const LossTerms w = ppoLoss(newlp, oldlp, ent, newv, oldv, ret, adv, c, torch::tensor({0.5, 2.0}, torch::kDouble));
  EXPECT_NEAR(w.pg_loss.item<double>(), -2.65, 1e-9);
  EXPECT_NEAR(w.v_loss.item<double>(), plain.v_loss.item<double>(), 1e-12);
  EXPECT_NEAR(w.approx_kl.item<double>(), plain.approx_kl.item<double>(), 1e-12);
  EXPECT_NEAR(w.loss.item<double>() - plain.loss.item<double>(), -2.65 + 1.7, 1e-9);
}

namespace {
/// A random rollout whose stored log-probs are those of `model` for its actions minus `lag` for
/// every other env and 2 x `lag` for the rest (a behaviour policy that found the actions e^lag or
/// e^(2 lag) times less likely).
RolloutBuffer rolloutOf(ActorCritic& model, double lag) {
  RolloutBuffer r = randomRollout(8, 4, 6, 2, 5);
  torch::NoGradGuard ng;
  const torch::Tensor own =
      getActionAndValue(model, r.obs.reshape({32, 6}), r.actions.reshape({32, 2}), nullptr).logprob.reshape({8, 4});
  r.logprobs = own - lag * torch::tensor({1.f, 2.f, 1.f, 2.f});
  return r;
}

/// A learner (fixed init, seed 7) after one update of rolloutOf(lag) with overlap_update on or off.
torch::Tensor meanAfterUpdate(bool overlap, double lag, UpdateStats* stats = nullptr) {
  torch::manual_seed(3);
  PpoConfig c;
  c.overlap_update = overlap;
  Ppo p(smallNet(), c, 7);
  const RolloutBuffer r = rolloutOf(p.model(), lag);
  const UpdateStats s = p.update(r, torch::zeros({4}), torch::zeros({4}));
  if (stats) *stats = s;
  torch::NoGradGuard ng;
  return p.model()->actionMean(torch::ones({1, 6})).clone();
}
}  // namespace

TEST(Ppo, OverlappedUpdateOfAnOnPolicyRolloutMatchesThePlainOne) {
  // No lag: proximal = behaviour log-probs, weights 1, so the decoupled loss is CleanRL's.
  UpdateStats s;
  const torch::Tensor overlapped = meanAfterUpdate(true, 0.0, &s), plain = meanAfterUpdate(false, 0.0);
  EXPECT_LT(s.rollout_logprob_error, 1e-5);
  EXPECT_LT((overlapped - plain).abs().max().item<double>(), 1e-5);
}

TEST(Ppo, OverlappedUpdateMeasuresTheLagAndClipsTheWeights) {
  UpdateStats s;
  const torch::Tensor lag1 = meanAfterUpdate(true, 1.0, &s);
  EXPECT_NEAR(s.rollout_logprob_error, 2.0, 1e-4) << "the largest gap between learner and behaviour log-probs";
  // Weights e^1, e^2 and e^5, e^10 all clip to behaviour_weight_max = 2: the same update;
  // e^0.1, e^0.2 stay below the clip and weight the samples unequally.
  EXPECT_LT((lag1 - meanAfterUpdate(true, 5.0)).abs().max().item<double>(), 1e-6);
  EXPECT_GT((lag1 - meanAfterUpdate(true, 0.1)).abs().max().item<double>(), 1e-6);
  // The plain update takes the ratio against the stored log-probs: e^1 off from the start.
  EXPECT_GT((lag1 - meanAfterUpdate(false, 1.0)).abs().max().item<double>(), 1e-6);
}

TEST(Ppo, OneUpdateIsDeterministicPerSeed) {
  auto run = [](std::uint64_t seed) {
    torch::manual_seed(3);
    Ppo ppo(smallNet(), PpoConfig{}, seed);
    const RolloutBuffer r = randomRollout(8, 4, 6, 2, 5);
    const UpdateStats s = ppo.update(r, torch::zeros({4}), torch::zeros({4}));
    return std::make_pair(s, ppo.model()->actionMean(torch::ones({1, 6})).clone());
  };
  const auto a = run(7), b = run(7), c = run(8);
  EXPECT_EQ(a.first.loss, b.first.loss);
  EXPECT_EQ(a.first.approx_kl, b.first.approx_kl);
  EXPECT_TRUE(torch::equal(a.second, b.second));
  EXPECT_TRUE(std::isfinite(a.first.loss));
  EXPECT_NE(a.first.loss, c.first.loss) << "another seed shuffles the mini-batches differently";
}

// A warm start (trainer init_checkpoint) begins the KL-adaptive rate at lr_min: its first update
// moves the policy less than a cold start's at learning_rate, and the rule raises the rate from
// there while the KL stays small. A fixed rate (desired_kl 0) is left alone.
TEST(Ppo, AWarmStartBeginsTheAdaptiveRateAtItsFloorAndTheRuleRaisesIt) {
  auto firstUpdate = [](bool warm, const PpoConfig& c, double* rate_before, double* rate_after) {
    torch::manual_seed(3);
    Ppo ppo(smallNet(), c, 7);
    if (warm) ppo.warmStart();
    *rate_before = ppo.learningRate();
    const RolloutBuffer r = rolloutOf(ppo.model(), 0.0);  // on-policy: the KL starts at 0
    const UpdateStats s = ppo.update(r, torch::zeros({4}), torch::zeros({4}));
    *rate_after = ppo.learningRate();
    return s;
  };
  PpoConfig cfg;
  ASSERT_GT(cfg.desired_kl, 0.0);
  double cold0, cold1, warm0, warm1;
  const UpdateStats cold = firstUpdate(false, cfg, &cold0, &cold1);
  const UpdateStats warm = firstUpdate(true, cfg, &warm0, &warm1);
  EXPECT_EQ(cold0, cfg.learning_rate);
  EXPECT_EQ(warm0, cfg.lr_min);
  EXPECT_LT(warm.approx_kl, 0.1 * cold.approx_kl) << "cold " << cold.approx_kl << ", warm " << warm.approx_kl;
  EXPECT_GT(warm1, warm0) << "the KL stays below half its target: the rule raises the rate";
  PpoConfig fixed;
  fixed.desired_kl = 0.0;
  const UpdateStats f = firstUpdate(true, fixed, &warm0, &warm1);
  EXPECT_EQ(warm0, fixed.learning_rate);
  EXPECT_EQ(warm1, fixed.learning_rate);
  EXPECT_TRUE(std::isfinite(f.loss));
}

/// How far two read-outs of a learner (a pair of tensors, taken without grad) move over one update:
/// the largest absolute change of each.
std::pair<double, double> changeOverUpdate(Ppo& p, const RolloutBuffer& r,
                                           const std::function<std::pair<torch::Tensor, torch::Tensor>(Ppo&)>& snapshot) {
  const auto [a0, b0] = snapshot(p);
  p.update(r, torch::zeros({r.envs}), torch::zeros({r.envs}));
  const auto [a1, b1] = snapshot(p);
  return {(a1 - a0).abs().max().item<double>(), (b1 - b0).abs().max().item<double>()};
}

TEST(Ppo, CriticRateMovesOnlyTheCriticAndResumes) {
  // Actor rate pinned at 1e-9 (lr_min = lr_max): with a shared group the critic is pinned too;
  // with critic_learning_rate the critic alone moves at its own rate, and the state round-trips.
  PpoConfig cfg;
  cfg.learning_rate = cfg.lr_min = cfg.lr_max = 1e-9;
  const RolloutBuffer r = randomRollout(8, 4, 6, 2, 5);
  const torch::Tensor probe = torch::randn({16, 6});
  // The raw-input networks (the normaliser, updated after each update, would move both outputs).
  auto outputs = [&](Ppo& p) {
    torch::NoGradGuard ng;
    return std::make_pair(p.model()->critic->forward(probe).clone(), p.model()->actor->forward(probe).clone());
  };
  auto valueChange = [&](Ppo& p) { return changeOverUpdate(p, r, outputs); };
  torch::manual_seed(3);
  Ppo shared(smallNet(), cfg, 7);
  cfg.critic_learning_rate = 1e-2;
  torch::manual_seed(3);
  Ppo apart(smallNet(), cfg, 7);
  const auto [dv_shared, dm_shared] = valueChange(shared);
  const auto [dv_apart, dm_apart] = valueChange(apart);
  EXPECT_LT(dv_shared, 1e-5) << "one group: the critic is held at the actor's pinned rate";
  EXPECT_GT(dv_apart, 1e-2) << "its own group: the critic moves at 1e-2";
  EXPECT_LT(dm_apart, 1e-5) << "the actor stays at its pinned rate";
  EXPECT_DOUBLE_EQ(apart.learningRate(), 1e-9);
  // Two groups save and load (resume) and make the same next update.
  torch::serialize::OutputArchive out;
  apart.saveState(out);
  const std::string dir = tempDir("critic_rate");
  out.save_to(dir + "/s.pt");
  torch::manual_seed(3);
  Ppo again(smallNet(), cfg, 0);
  torch::save(apart.model(), dir + "/m.pt");
  torch::load(again.model(), dir + "/m.pt");
  torch::serialize::InputArchive in;
  in.load_from(dir + "/s.pt");
  again.loadState(in);
  const UpdateStats a = apart.update(r, torch::zeros({4}), torch::zeros({4}));
  const UpdateStats b = again.update(r, torch::zeros({4}), torch::zeros({4}));
  EXPECT_DOUBLE_EQ(a.v_loss, b.v_loss);
  // A learner with one group refuses the two-group state, naming the setting to fix.
  Ppo one(smallNet(), PpoConfig{}, 0);
  torch::serialize::InputArchive in2;
  in2.load_from(dir + "/s.pt");
  try {
    one.loadState(in2);
    ADD_FAILURE() << "expected CheckpointError";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("critic_learning_rate"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(Ppo, LogStdRateMovesLogStdAloneAndResumes) {
  // Actor rate pinned at 1e-9: log_std in the actor's group is pinned with it; in its own group at
  // 1e-2 it moves (by about the rate per Adam step, 20 steps here) while the mean network stays.
  PpoConfig cfg;
  cfg.learning_rate = cfg.lr_min = cfg.lr_max = 1e-9;
  cfg.critic_learning_rate = 1e-3;
  const RolloutBuffer r = randomRollout(8, 4, 6, 2, 5);
  const torch::Tensor probe = torch::randn({16, 6});
  auto snapshot = [&](Ppo& p) {
    torch::NoGradGuard ng;
    return std::make_pair(p.model()->log_std.clone(), p.model()->actor->forward(probe).clone());
  };
  auto change = [&](Ppo& p) { return changeOverUpdate(p, r, snapshot); };
  torch::manual_seed(3);
  Ppo with_actor(smallNet(), cfg, 7);
  cfg.log_std_learning_rate = 1e-2;
  torch::manual_seed(3);
  Ppo apart(smallNet(), cfg, 7);
  EXPECT_EQ(apart.adamGroups(), 3u);
  EXPECT_EQ(with_actor.adamGroups(), 2u);
  const auto [ds_with, dm_with] = change(with_actor);
  const auto [ds_apart, dm_apart] = change(apart);
  EXPECT_LT(ds_with, 1e-6) << "log_std in the actor's group: held at its pinned rate";
  EXPECT_GT(ds_apart, 1e-2) << "its own group: log_std moves at 1e-2 per step";
  EXPECT_LT(ds_apart, 0.2 + 1e-6) << "Adam moves a parameter by at most ~the rate per step (20 steps)";
  EXPECT_LT(dm_apart, 1e-5) << "the mean network stays at its pinned rate";
  // The three-group state round-trips: the resumed learner makes the same next update.
  torch::serialize::OutputArchive out;
  apart.saveState(out);
  const std::string dir = tempDir("log_std_rate");
  out.save_to(dir + "/s.pt");
  torch::save(apart.model(), dir + "/m.pt");
  torch::manual_seed(4);
  Ppo again(smallNet(), cfg, 0);
  torch::load(again.model(), dir + "/m.pt");
  torch::serialize::InputArchive in;
  in.load_from(dir + "/s.pt");
  again.loadState(in);
  apart.update(r, torch::zeros({4}), torch::zeros({4}));
  again.update(r, torch::zeros({4}), torch::zeros({4}));
  EXPECT_TRUE(torch::equal(apart.model()->log_std, again.model()->log_std));
  std::filesystem::remove_all(dir);
}

TEST(Ppo, ConfigRejectsOutOfRangeWithTheKey) {
  YAML::Node n = YAML::Load("{gamma: 1.5}");
  try {
    PpoConfig::fromYaml(n, "ppo.yaml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("gamma"), std::string::npos) << e.what();
  }
  EXPECT_EQ(PpoConfig::fromYaml(YAML::Load("{num_steps: 16}"), "x").num_steps, 16);
}

TEST(Checkpoint, WriteKilledMidwayLeavesThePreviousOneLoadable) {
  const std::string dir = tempDir("atomic");
  const std::string path = dir + "/policy.pt";
  control::ObservationLayout layout = control::ObservationLayout::fromComponents({{"a", 0, 4}});
  CheckpointMeta meta{layout, {"a"}, {"j0"}, PolicyConfig{4, 1, {8}, 0.0}, "t", 1, 1};
  torch::manual_seed(1);
  ActorCritic old_model(meta.config);
  saveCheckpoint(path, old_model, meta);
  const auto probe = torch::randn({3, 4});
  const auto old_out = old_model->actionMean(probe).detach();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // child: writes another model and dies between the write and the rename
    setBeforeRenameHook([](const std::string&) { _exit(3); });
    torch::manual_seed(2);
    ActorCritic other(meta.config);
    saveCheckpoint(path, other, meta);
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 3) << "the child did not reach the point before the rename";
  EXPECT_TRUE(std::filesystem::exists(path + ".tmp")) << "the killed write left its temp file";
  ActorCritic back = loadCheckpoint(path, layout, {"j0"});
  EXPECT_TRUE(torch::allclose(back->actionMean(probe), old_out));
  // The same for the training state.
  Ppo ppo(old_model, PpoConfig{}, 1);
  saveTrainingState(dir + "/state.pt", ppo, TrainCounters{4, 100, 1.0, 0.5});
  const pid_t pid2 = fork();
  if (pid2 == 0) {
    setBeforeRenameHook([](const std::string&) { _exit(3); });
    saveTrainingState(dir + "/state.pt", ppo, TrainCounters{5, 200, 2.0, 0.6});
    _exit(0);
  }
  waitpid(pid2, &status, 0);
  EXPECT_EQ(loadTrainingState(dir + "/state.pt", ppo).iteration, 4);
  std::filesystem::remove_all(dir);
}

TEST(TrainingState, ResumeContinuesTheSameStream) {
  const std::string dir = tempDir("resume");
  const RolloutBuffer r = randomRollout(8, 4, 6, 2, 9);
  torch::manual_seed(4);
  Ppo a(ActorCritic(PolicyConfig{6, 2, {16}, -0.5}), PpoConfig{}, 21);
  a.update(r, torch::zeros({4}), torch::zeros({4}));
  RunDirectory run(dir, 2);
  CheckpointMeta meta{control::ObservationLayout::fromComponents({{"a", 0, 6}}), {"a"}, {"j0", "j1"},
                      a.model()->config, "t", 21, 1};
  for (long it = 1; it <= 3; ++it) run.save(a, meta, TrainCounters{it, it * 32, 1.0 * it, 0.1}, it == 2);
  EXPECT_FALSE(std::filesystem::exists(run.iterationPath(1))) << "keep_last 2 prunes iteration 1";
  EXPECT_TRUE(std::filesystem::exists(run.iterationPath(3)));
  EXPECT_TRUE(std::filesystem::exists(run.bestPath() + ".yaml"));
  // A fresh learner restored from state.pt makes the same next update as the original.
  torch::manual_seed(99);
  Ppo b(ActorCritic(PolicyConfig{6, 2, {16}, -0.5}), PpoConfig{}, 0);
  const TrainCounters c = loadTrainingState(run.statePath(), b);
  EXPECT_EQ(c.iteration, 3);
  EXPECT_EQ(c.env_steps, 96);
  EXPECT_DOUBLE_EQ(b.learningRate(), a.learningRate());
  const UpdateStats sa = a.update(r, torch::zeros({4}), torch::zeros({4}));
  const UpdateStats sb = b.update(r, torch::zeros({4}), torch::zeros({4}));
  EXPECT_DOUBLE_EQ(sa.loss, sb.loss);
  EXPECT_TRUE(torch::equal(a.model()->log_std, b.model()->log_std));
  // A network of other sizes refuses the state, naming the file.
  Ppo wrong(ActorCritic(PolicyConfig{6, 2, {8}, -0.5}), PpoConfig{}, 0);
  EXPECT_THROW(loadTrainingState(run.statePath(), wrong), CheckpointError);
  std::filesystem::remove_all(dir);
}

TEST(Ppo, LearnsAOneStepContinuousTask) {
  // Reward -(a - target(obs))^2 with one-step episodes: the mean action must move to the target.
  torch::manual_seed(5);
  PpoConfig cfg;
  cfg.learning_rate = 3e-3;
  cfg.ent_coef = 0.0;
  Ppo ppo(ActorCritic(PolicyConfig{2, 1, {32, 32}, -0.5}), cfg, 5);
  torch::Generator gen = at::detail::createCPUGenerator(6);
  const int T = 16, N = 32;
  auto target = [](const torch::Tensor& obs) { return 0.5 * obs.select(-1, 0); };
  double first_err = 0, last_err = 0;
  for (int it = 0; it < 60; ++it) {
    RolloutBuffer r(T, N, 2, 1);
    r.obs = torch::randn({T, N, 2}, gen);
    {
      torch::NoGradGuard ng;
      for (int t = 0; t < T; ++t) {
        ActionAndValue av = getActionAndValue(ppo.model(), r.obs[t], torch::Tensor(), &ppo.generator());
        r.actions[t] = av.action;
        r.logprobs[t] = av.logprob;
        r.values[t] = av.value;
        r.rewards[t] = -(av.action.squeeze(-1) - target(r.obs[t])).pow(2);
      }
    }
    r.dones.fill_(1.0);
    ppo.update(r, torch::zeros({N}), torch::ones({N}));
    torch::NoGradGuard ng;
    const auto probe = torch::randn({256, 2}, gen);
    const double err = (ppo.model()->actionMean(probe).squeeze(-1) - target(probe)).pow(2).mean().item<double>();
    if (it == 0) first_err = err;
    last_err = err;
  }
  EXPECT_LT(last_err, 0.2 * first_err) << "first " << first_err << " last " << last_err;
  EXPECT_LT(last_err, 0.02);
}

TEST(ScoreWindow, ScoresOnlyOnceEnoughEpisodesEndedAndOverTheNewestOnes) {
  learning::ScoreWindow w(64);
  EXPECT_EQ(w.score(), -std::numeric_limits<double>::infinity());
  w.push(32, 32, 1.0);  // 32 episodes, all successful
  EXPECT_EQ(w.score(), -std::numeric_limits<double>::infinity()) << "32 < 64 episodes must not score";
  w.push(0, 0, 3.0);    // an iteration in which no episode ended still counts its reward
  w.push(32, 0, 2.0);   // newest: 32 episodes, none successful
  // Back from the newest until >= 64 episodes: all three rows; success 32 / 64, mean reward 2.
  EXPECT_NEAR(w.score(), 0.5 + 1e-3 * 2.0, 1e-12);
  w.push(64, 16, 4.0);  // the newest row alone holds 64 episodes: older ones drop out of the score
  EXPECT_NEAR(w.score(), 0.25 + 1e-3 * 4.0, 1e-12);
}
