#include "humanoid_skills/learning/rollout.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <sstream>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/join.h"
#include "humanoid_skills/learning/atomic_file.h"
#include "humanoid_skills/learning/score_window.h"

namespace humanoid_skills::learning {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

void addTick(EpisodeStats& stats, const EnvTick& t) {
  stats.add(t.reward.data_ptr<float>(), t.done.data_ptr<float>(), t.info.milestone_passed, t.info.success,
            t.info.root_height, t.info.milestone_pass, {}, {});
  stats.noteStarts(t.info.start_pose);
}

// The cells of one CSV line (no quoting: progress.csv holds names and numbers only).
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ',')) cells.push_back(c);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// A resumed run's progress.csv: the rows after the resumed iteration go (a run that ended after its
// last save wrote them), and when this run writes other columns than the file's header names (an aid
// added or removed by the stage's scenario), every kept row is rewritten under this run's header,
// cell by column name, "nan" where the row had none; a column this run does not write is dropped, and
// said so. Without it the new rows' cells would sit under the old header's names.
void cutProgress(const std::string& csv, long iteration, const std::string& header) {
  if (!fs::exists(csv)) return;
  std::ifstream in(csv);
  std::string line, kept;
  std::getline(in, line);
  const bool same = line == header;
  const std::vector<std::string> old_cols = splitCsv(line), new_cols = splitCsv(header);
  std::vector<int> from(new_cols.size(), -1);
  for (std::size_t j = 0; j < new_cols.size(); ++j) {
    const auto it = std::find(old_cols.begin(), old_cols.end(), new_cols[j]);
    if (it != old_cols.end()) from[j] = static_cast<int>(it - old_cols.begin());
  }
  if (!same) {
    std::string dropped;
    for (const auto& c : old_cols) {
      if (std::find(new_cols.begin(), new_cols.end(), c) == new_cols.end()) dropped += " " + c;
    }
    std::fprintf(stderr, "[progress] %s: this run's columns differ from the file's; its rows are rewritten under the new "
                 "header (nan where a row has no value)%s%s\n", csv.c_str(), dropped.empty() ? "" : "; dropped:",
                 dropped.c_str());
  }
  kept = header + "\n";
  while (std::getline(in, line)) {
    if (line.empty() || std::stol(line.substr(0, line.find(','))) > iteration) continue;
    if (same) {
      kept += line + "\n";
      continue;
    }
    const std::vector<std::string> cells = splitCsv(line);
    for (std::size_t j = 0; j < from.size(); ++j) {
      if (j) kept += ",";
      kept += from[j] >= 0 && from[j] < static_cast<int>(cells.size()) ? cells[from[j]] : "nan";
    }
    kept += "\n";
  }
  writeAtomically(csv, [&](const std::string& tmp) { std::ofstream(tmp) << kept; });
}
}  // namespace

bool collectRollout(VecEnv& env, ActorCritic& policy, torch::Generator* gen, RolloutBuffer& buf, EnvTick& next,
                    EpisodeStats& stats, double& reward_sum, double& t_infer) {
  for (int t = 0; t < buf.steps; ++t) {
    const auto ti = Clock::now();
    ActionAndValue av;
    {
      torch::NoGradGuard ng;
      av = getActionAndValue(policy, next.obs, torch::Tensor(), gen);
    }
    buf.obs[t] = next.obs;
    buf.dones[t] = next.done;
    buf.actions[t] = av.action;
    buf.logprobs[t] = av.logprob;
    buf.values[t] = av.value;
    t_infer += seconds(ti, Clock::now());
    if (!env.step(av.action, next)) return false;
    buf.rewards[t] = next.reward;
    reward_sum += next.reward.sum().item<double>();
    addTick(stats, next);
  }
  return true;
}

namespace {
// One aid's curriculum during a run: set on the env at the start (the saved value on a resume),
// lowered by AidCurriculum::next over windows of ended episodes, the value kept in `saved`.
class AidSchedule {
 public:
  /// saved: the value in the training state (-1: none); saved_start, saved_milestone: the start and
  /// milestone index it was reached under (-1: unknown). A resumed value continues unless this
  /// stage's start or milestone differs from known saved ones: then the aid starts again at `start`.
  AidSchedule(const char* what, const char* unit, const AidCurriculum& cfg, const std::vector<std::string>& milestones,
              const std::vector<std::string>& starts, double& saved, double& saved_start, double& saved_milestone,
              const std::string& scenario, std::function<bool(double)> set)
      : what_(what), unit_(unit), cfg_(cfg), scenario_(scenario), set_(std::move(set)), m_(static_cast<int>(milestones.size())) {
    if (!cfg_.enabled()) return;
    if (!cfg_.start_pose.empty()) {
      const auto s = std::find(starts.begin(), starts.end(), cfg_.start_pose);
      if (s == starts.end()) {
        throw ConfigError(std::string(what_) + " curriculum: start_pose '" + cfg_.start_pose + "' is not a posture of the " +
                          "sim's start mix (" + (starts.empty() ? std::string("it has none") : joinNames(starts)) + ")");
      }
      s_ = static_cast<int>(s - starts.begin());
    }
    const auto it = std::find(milestones.begin(), milestones.end(), cfg_.milestone);
    if (it == milestones.end()) {
      throw ConfigError(std::string(what_) + " curriculum: milestone '" + cfg_.milestone +
                        "' is not a milestone of the reward graph (" + joinNames(milestones) + ")");
    }
    k_ = static_cast<int>(it - milestones.begin());
    const bool resumed = saved >= 0;
    const bool restarted = resumed && saved_start >= 0 &&
                           (std::abs(saved_start - cfg_.start) > 1e-9 || static_cast<int>(saved_milestone) != k_);
    value_ = resumed && !restarted ? saved : cfg_.start;
    if (!set_(value_)) {
      throw ConfigError(std::string(what_) + ": the env cannot apply it (is it this package's sim_node, with training_aids on?)");
    }
    if (restarted) {
      std::printf("[%s] %s %.3f %s (started again: this stage's start %.3f and milestone %s differ from the run's "
                  "start %.3f and milestone %s, under which it had reached %.3f)\n",
                  scenario_.c_str(), what_, value_, unit_, cfg_.start, cfg_.milestone.c_str(), saved_start,
                  saved_milestone >= 0 && saved_milestone < static_cast<double>(milestones.size()) ? milestones[static_cast<std::size_t>(saved_milestone)].c_str() : "?",
                  saved);
    } else {
      std::printf("[%s] %s %.3f %s (%s)\n", scenario_.c_str(), what_, value_, unit_, resumed ? "resumed" : "start");
    }
    saved = value_;
    saved_start = cfg_.start;
    saved_milestone = k_;
  }
  double value() const { return value_; }
  void observe(const EpisodeTotals& ep, double& saved) {
    if (k_ < 0) return;
    if (s_ >= 0) {
      if (static_cast<std::size_t>(s_) < ep.start_episodes.size()) {
        episodes_ += ep.start_episodes[s_];
        passed_ += ep.start_passed_at_end[static_cast<std::size_t>(s_) * m_ + k_];
      }
    } else {
      episodes_ += ep.episodes;
      passed_ += ep.passed_at_end[k_];
    }
    if (episodes_ < cfg_.min_episodes) return;
    const double lowered = cfg_.next(value_, episodes_, passed_);
    if (lowered != value_) {
      std::printf("[%s] %s %.3f -> %.3f %s (%d of %d episodes%s%s passed %s)\n", scenario_.c_str(), what_, value_, lowered,
                  unit_, passed_, episodes_, s_ >= 0 ? " from " : "", cfg_.start_pose.c_str(), cfg_.milestone.c_str());
      value_ = lowered;
      if (!set_(value_)) throw ConfigError(std::string(what_) + ": the env refused " + std::to_string(value_));
    }
    episodes_ = passed_ = 0;
    saved = value_;
  }

 private:
  const char *what_, *unit_;
  AidCurriculum cfg_;
  std::string scenario_;
  std::function<bool(double)> set_;
  int m_ = 0, k_ = -1, s_ = -1, episodes_ = 0, passed_ = 0;
  double value_ = 0;
};
}  // namespace

TrainLoop::TrainLoop(Ppo& ppo, RunDirectory& rundir, CheckpointMeta meta, TrainCounters counters, TrainLoopConfig cfg,
                     SuccessRule success)
    : ppo_(ppo), rundir_(rundir), meta_(std::move(meta)), counters_(counters), cfg_(std::move(cfg)), success_(std::move(success)) {}

void TrainLoop::save(bool full, double score, bool final) {
  // best.pt whenever the score improves; the rotating checkpoint and state.pt only when `full`
  // (every checkpoint_every iterations and at the end). A run too short to score still ends with a
  // best.pt: its last policy.
  meta_.iteration = counters_.iteration;
  const bool best = score > counters_.best_score || (final && !fs::exists(rundir_.bestPath()));
  if (score > counters_.best_score) counters_.best_score = score;
  if (full) {
    if (env_) {  // the rings as they are now; an env that cannot tell leaves the last ones known
      StartStates s = env_->startStates();
      if (!s.empty()) counters_.start_states = std::move(s);
    }
    rundir_.save(ppo_, meta_, counters_, best);
  } else if (best) {
    // state.pt first, then best.pt: a resume never starts behind best.pt (its older best score
    // would let a worse policy overwrite best.pt), whatever ends the run between the two writes.
    saveTrainingState(rundir_.statePath(), ppo_, counters_);
    saveCheckpoint(rundir_.bestPath(), ppo_.model(), meta_);
  }
}

std::string TrainLoop::csvHeader(const std::vector<EnvGroup>& groups, const std::vector<std::string>& milestones,
                                 const std::vector<std::string>& starts) const {
  std::string h =
      "iteration,env_steps,elapsed_s,env_steps_per_s,mean_reward,mean_episode_return,episodes,success_rate,loss,"
      "policy_loss,value_loss,entropy,approx_kl,clip_fraction,explained_variance,learning_rate,t_wait_s,t_obs_s,"
      "t_infer_s,t_update_s,rollout_logprob_error";
  for (const auto& n : milestones) h += ",pass_" + n;
  if (groups.size() > 1) {
    for (const auto& g : groups) h += ",episodes_" + g.name + ",success_" + g.name;
  }
  for (const auto& s : starts) h += ",episodes_start_" + s + ",success_start_" + s;
  // Per start posture, the share of its ended episodes whose last state passes each milestone.
  for (const auto& s : starts) {
    for (const auto& n : milestones) h += ",end_" + n + "_start_" + s;
  }
  // ... and the mean share of its episodes' states that pass each milestone (time standing, ...).
  for (const auto& s : starts) {
    for (const auto& n : milestones) h += ",time_" + n + "_start_" + s;
  }
  if (cfg_.assist.enabled()) h += ",assist";
  if (cfg_.strength.enabled()) h += ",strength";
  if (cfg_.calm.enabled()) h += ",calm";
  return h;
}

void TrainLoop::writeCsvRow(const IterationReport& r, const std::vector<EnvGroup>& groups,
                            const std::vector<std::string>& milestones, const std::vector<std::string>& starts) {
  const std::string csv = rundir_.dir() + "/progress.csv";
  const bool header = !fs::exists(csv);
  std::ofstream f(csv, std::ios::app);
  const UpdateStats& u = r.update;
  if (header) f << csvHeader(groups, milestones, starts) << "\n";
  const EpisodeTotals& e = r.episodes;
  f << r.iteration << "," << r.env_steps << "," << r.elapsed_s << "," << r.env_steps_per_s << "," << r.mean_reward << ","
    << e.meanReturn() << "," << e.episodes << "," << e.successRate() << "," << u.loss << "," << u.pg_loss << "," << u.v_loss
    << "," << u.entropy << "," << u.approx_kl << "," << u.clipfrac << "," << u.explained_variance << "," << u.learning_rate
    << "," << r.t_wait << "," << r.t_obs << "," << r.t_infer << "," << r.t_update << "," << u.rollout_logprob_error;
  for (std::size_t k = 0; k < milestones.size(); ++k) f << "," << e.passRate(k);
  if (groups.size() > 1) {
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const int n = e.group_episodes[g];
      f << "," << n << "," << (n ? static_cast<double>(e.group_successes[g]) / n : NAN);
    }
  }
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const int n = k < e.start_episodes.size() ? e.start_episodes[k] : 0;
    f << "," << n << "," << (n ? static_cast<double>(e.start_successes[k]) / n : NAN);
  }
  const std::size_t m = milestones.size();
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const int n = k < e.start_episodes.size() ? e.start_episodes[k] : 0;
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t i = k * m + j;
      f << "," << (n && i < e.start_passed_at_end.size() ? static_cast<double>(e.start_passed_at_end[i]) / n : NAN);
    }
  }
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const int n = k < e.start_episodes.size() ? e.start_episodes[k] : 0;
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t i = k * m + j;
      f << "," << (n && i < e.start_time_passing.size() ? e.start_time_passing[i] / n : NAN);
    }
  }
  if (cfg_.assist.enabled()) f << "," << r.assist;
  if (cfg_.strength.enabled()) f << "," << r.strength;
  if (cfg_.calm.enabled()) f << "," << r.calm;
  f << "\n";
}

void TrainLoop::run(VecEnv& env, const std::atomic<bool>& stop,
                    const std::function<void(const IterationReport&)>& on_iteration) {
  const long first = counters_.iteration;
  try {
    iterate(env, stop, on_iteration);
  } catch (const std::exception& e) {
    // A fatal error (a worker gone wrong, a torch error): the training state of the last finished
    // iteration (an update in flight was joined as the loop unwound) is saved before the error
    // leaves, so a resume loses nothing before it. A run that finished no iteration here (a config
    // refused at its start) has nothing new to save.
    if (counters_.iteration == first) throw;
    env_ = nullptr;  // the env may be what failed: keep the start states of the last save
    std::fprintf(stderr, "[%s] fatal: %s; saving the training state of iteration %ld\n", cfg_.scenario.c_str(), e.what(),
                 counters_.iteration);
    try {
      save(true, -1e18, true);
    } catch (const std::exception& s) {
      std::fprintf(stderr, "[%s] the fatal save failed too: %s\n", cfg_.scenario.c_str(), s.what());
    }
    throw;
  }
}

void TrainLoop::iterate(VecEnv& env, const std::atomic<bool>& stop,
                        const std::function<void(const IterationReport&)>& on_iteration) {
  const PpoConfig& pc = ppo_.config();
  const int T = pc.num_steps, N = env.numEnvs();
  const int obs_dim = meta_.config.obs_dim, act_dim = meta_.config.act_dim;
  const std::vector<std::string> milestones = env.milestoneNames();
  const std::vector<std::string> starts = env.startPoses();
  cutProgress(rundir_.dir() + "/progress.csv", counters_.iteration, csvHeader(env.groups(), milestones, starts));
  std::vector<int> group_of_env(N, 0);
  {
    const auto groups = env.groups();
    for (std::size_t g = 0; g < groups.size(); ++g) {
      for (int e = 0; e < groups[g].envs; ++e) group_of_env[groups[g].first + e] = static_cast<int>(g);
    }
  }
  EpisodeStats stats(N, static_cast<int>(milestones.size()), success_, group_of_env);
  stats.countStarts(static_cast<int>(starts.size()));
  ScoreWindow best_window(cfg_.best_min_episodes);
  // overlap_update: two rollout buffers (the update reads one while the loop fills the other), an
  // acting copy of the model and its own sampling generator, reseeded per iteration so that a
  // resumed run draws the same stream.
  const bool overlap = pc.overlap_update;
  RolloutBuffer buf_a(T, N, obs_dim, act_dim);
  std::unique_ptr<RolloutBuffer> buf_b;
  RolloutBuffer* buf = &buf_a;
  ActorCritic acting = ppo_.model();
  torch::Generator act_gen = ppo_.generator();
  std::future<UpdateStats> pending;
  UpdateStats last_u;  // of the last update that finished (overlap: the one before)
  last_u.loss = last_u.pg_loss = last_u.v_loss = last_u.entropy = last_u.approx_kl = last_u.clipfrac =
      last_u.explained_variance = std::nan("");
  last_u.learning_rate = ppo_.learningRate();
  if (overlap) {
    buf_b = std::make_unique<RolloutBuffer>(T, N, obs_dim, act_dim);
    acting = ActorCritic(ppo_.model()->config);
    copyActorCritic(acting, ppo_.model());
    acting->eval();
    act_gen = at::detail::createCPUGenerator(cfg_.seed);
  }
  double t_update = 0, t_infer = 0;
  // Joins the update in flight (overlap) and hands its weights to the acting copy.
  auto finishUpdate = [&] {
    if (!pending.valid()) return;
    const auto tw = Clock::now();
    last_u = pending.get();
    t_update += seconds(tw, Clock::now());
    copyActorCritic(acting, ppo_.model());
  };
  if ((cfg_.max_iterations > 0 && counters_.iteration >= cfg_.max_iterations) ||
      (cfg_.budget_minutes > 0 && counters_.elapsed_s >= cfg_.budget_minutes * 60.0)) {
    std::fprintf(stderr, "[%s] the run already used its budget (iteration %ld, %.1f min); pass a larger iterations:= "
                 "or minutes:= to continue it\n", cfg_.scenario.c_str(), counters_.iteration, counters_.elapsed_s / 60.0);
    return;
  }
  const double elapsed0 = counters_.elapsed_s;
  const auto run_start = Clock::now();
  EnvTick next;
  // The aids' curricula: each value from the training state on a resume, else its start.
  AidSchedule assist("assist force", "x body weight", cfg_.assist, milestones, starts, counters_.assist, counters_.assist_start,
                     counters_.assist_milestone, cfg_.scenario, [&](double v) { return env.setAssist(v); });
  AidSchedule strength("strength", "x torque limits", cfg_.strength, milestones, starts, counters_.strength,
                       counters_.strength_start, counters_.strength_milestone, cfg_.scenario,
                       [&](double v) { return env.setStrength(v); });
  AidSchedule calm("calm", "of the domain randomization withheld", cfg_.calm, milestones, starts, counters_.calm,
                   counters_.calm_start, counters_.calm_milestone, cfg_.scenario, [&](double v) { return env.setCalm(v); });
  env_ = &env;
  if (!stop && env.reset(next)) {
    addTick(stats, next);
    if (!counters_.start_states.empty()) {
      const bool taken = env.setStartStates(counters_.start_states);
      std::printf("[%s] %s the %zu own start states of %zu envs in the training state%s\n", cfg_.scenario.c_str(),
                  taken ? "resumed" : "could not resume", counters_.start_states.states(),
                  counters_.start_states.count.size(), taken ? "" : " (the env refused them: its rings start empty)");
    }
    auto it_start = Clock::now();
    while (!stop) {
      if (overlap) act_gen.set_current_seed(cfg_.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(counters_.iteration));
      double reward_sum = 0;
      if (!collectRollout(env, acting, &act_gen, *buf, next, stats, reward_sum, t_infer) || stop) break;
      // Rollout full: bootstrap from the value of the obs after it, update, log, checkpoint.
      const auto tu = Clock::now();
      torch::Tensor next_value;
      {
        torch::NoGradGuard ng;
        next_value = acting->value(next.obs);
      }
      if (!overlap) {
        last_u = ppo_.update(*buf, next_value, next.done);
        t_update += seconds(tu, Clock::now());
      } else {  // join the update of the last rollout, then start this one's on its own thread
        finishUpdate();
        RolloutBuffer* full = buf;
        buf = buf == &buf_a ? buf_b.get() : &buf_a;
        const torch::Tensor done = next.done.clone();
        const int threads = cfg_.torch_threads;
        pending = std::async(std::launch::async, [this, full, next_value, done, threads] {
          torch::set_num_threads(threads);  // a new thread starts with the machine's default
          return ppo_.update(*full, next_value, done);
        });
      }
      ++counters_.iteration;
      counters_.env_steps += static_cast<std::int64_t>(T) * N;
      counters_.elapsed_s = elapsed0 + seconds(run_start, Clock::now());
      IterationReport r;
      r.episodes = stats.take();
      r.assist = assist.value();
      r.strength = strength.value();
      r.calm = calm.value();
      assist.observe(r.episodes, counters_.assist);
      strength.observe(r.episodes, counters_.strength);
      calm.observe(r.episodes, counters_.calm);
      r.mean_reward = reward_sum / (static_cast<double>(T) * N);
      // Scores and saves need the weights of this iteration's update: join it first.
      best_window.push(r.episodes.episodes, r.episodes.successes, r.mean_reward);
      const bool save_full = counters_.iteration % cfg_.checkpoint_every == 0;
      if (overlap && (save_full || best_window.score() > counters_.best_score)) finishUpdate();
      const double it_s = seconds(it_start, Clock::now());
      r.iteration = counters_.iteration;
      r.env_steps = counters_.env_steps;
      r.elapsed_s = counters_.elapsed_s;
      r.env_steps_per_s = T * N / std::max(1e-9, it_s);
      r.update = last_u;
      std::tie(r.t_wait, r.t_obs) = env.takeTiming();
      r.t_infer = t_infer;
      r.t_update = t_update;
      r.eta_min = cfg_.budget_minutes > 0 ? cfg_.budget_minutes - counters_.elapsed_s / 60.0
                  : cfg_.max_iterations > 0 ? (cfg_.max_iterations - counters_.iteration) * it_s / 60.0
                                            : NAN;
      writeCsvRow(r, env.groups(), milestones, starts);
      if (on_iteration) on_iteration(r);
      std::printf("[%s] iter %ld | %ld env-steps | %.0f steps/s | reward/step %.4f | episodes %d | success %.2f | kl %.4f "
                  "| lr %.1e | ETA %.1f min\n",
                  cfg_.scenario.c_str(), counters_.iteration, static_cast<long>(counters_.env_steps), r.env_steps_per_s,
                  r.mean_reward, r.episodes.episodes, r.episodes.successRate(), r.update.approx_kl,
                  r.update.learning_rate, r.eta_min);
      std::fflush(stdout);
      save(save_full, best_window.score(), false);
      t_infer = t_update = 0;
      it_start = Clock::now();
      const bool out_of_time = cfg_.budget_minutes > 0 && counters_.elapsed_s >= cfg_.budget_minutes * 60.0;
      const bool out_of_iterations = cfg_.max_iterations > 0 && counters_.iteration >= cfg_.max_iterations;
      if (out_of_time || out_of_iterations) break;
    }
  }
  finishUpdate();
  counters_.elapsed_s = elapsed0 + seconds(run_start, Clock::now());
  save(true, -1e18, true);  // no score: best.pt is left as it is
  env_ = nullptr;
}

}  // namespace humanoid_skills::learning
