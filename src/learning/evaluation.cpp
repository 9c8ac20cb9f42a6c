#include "learning/evaluation.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "learning/atomic_file.h"

namespace humanoid_skills::learning {

EvaluationResult evaluatePolicy(VecEnv& env, ActorCritic& model, int episodes, const SuccessRule& success,
                                const std::atomic<bool>& stop) {
  EvaluationResult r;
  r.milestones = env.milestoneNames();
  const int n = env.numEnvs();
  const std::size_t m = r.milestones.size();
  EpisodeStats stats(n, static_cast<int>(m), success);
  EnvTick tick;
  if (stop || !env.reset(tick)) return r;
  tick.done.zero_();  // the first state's episode has no past
  while (true) {
    stats.add(tick.reward.data_ptr<float>(), tick.done.data_ptr<float>(), tick.info.milestone_passed, tick.info.success,
              tick.info.root_height);
    const std::size_t nk = static_cast<std::size_t>(n) * sim::kNumContactKinds;
    if (tick.info.penetration.size() == nk && tick.info.contact_points.size() == nk) {
      r.penetration.addBatch(tick.info.penetration.data(), tick.info.contact_points.data(), n);
    }
    // Per episode step: how many envs have passed each milestone so far, and succeeded so far.
    for (int e = 0; e < n; ++e) {
      const std::size_t t = tick.info.episode_step.size() == static_cast<std::size_t>(n) ? tick.info.episode_step[e] : 0;
      if (t >= r.curve_count.size()) {
        r.curve_count.resize(t + 1, 0);
        r.curve_pass.resize((t + 1) * (m + 1), 0);
      }
      ++r.curve_count[t];
      for (std::size_t k = 0; k < m; ++k) r.curve_pass[t * (m + 1) + k] += stats.passed(e, static_cast<int>(k));
      r.curve_pass[t * (m + 1) + m] += stats.succeeded(e);
    }
    if (stats.totals().episodes >= episodes || stop) break;
    torch::Tensor action;
    {
      torch::NoGradGuard ng;
      action = model->actionMean(tick.obs);
    }
    if (!env.step(action, tick)) break;
  }
  r.totals = stats.take();
  r.complete = r.totals.episodes >= episodes;
  return r;
}

void writeEvaluation(const std::string& dir, const EvaluationResult& r,
                     const std::vector<std::pair<std::string, std::string>>& about, double dt) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const EpisodeTotals& e = r.totals;
  const std::size_t m = r.milestones.size();
  // score_passing.csv: per episode step, the percentage of envs that have passed each milestone.
  std::ostringstream curve;
  curve << "episode_step,time_s,envs";
  for (const auto& name : r.milestones) curve << "," << name;
  curve << ",success\n";
  for (std::size_t t = 0; t < r.curve_count.size(); ++t) {
    if (!r.curve_count[t]) continue;
    curve << t << "," << t * dt << "," << r.curve_count[t];
    for (std::size_t k = 0; k <= m; ++k) curve << "," << 100.0 * r.curve_pass[t * (m + 1) + k] / r.curve_count[t];
    curve << "\n";
  }
  writeAtomically(dir + "/score_passing.csv", [&](const std::string& tmp) { std::ofstream(tmp) << curve.str(); });

  const double zmax = e.episodes ? e.root_max_sum / e.episodes : NAN, zend = e.episodes ? e.root_end_sum / e.episodes : NAN;
  std::string checkpoint;
  for (const auto& [k, v] : about) {
    if (k == "checkpoint") checkpoint = v;
  }
  std::ostringstream table;
  char row[512];
  table << "| checkpoint | episodes |";
  for (const auto& name : r.milestones) table << " " << name << " |";
  table << " success | total reward |\n|---|---:|";
  for (std::size_t k = 0; k < m; ++k) table << "---:|";
  table << "---:|---:|\n| " << checkpoint << " | " << e.episodes << " |";
  for (std::size_t k = 0; k < m; ++k) {
    std::snprintf(row, sizeof(row), " %.3f |", e.passRate(k));
    table << row;
  }
  std::snprintf(row, sizeof(row), " %.3f | %.3f |\n", e.successRate(), e.meanReturn());
  table << row;
  std::snprintf(row, sizeof(row), "\nroot link (pelvis) height, mean over episodes: maximum %.3f m, at the end %.3f m\n",
                zmax, zend);
  table << row << "\ncontact penetration (mm, env-steps with a contact of the kind): ";

  YAML::Emitter y;
  y << YAML::BeginMap;
  for (const auto& [k, v] : about) y << YAML::Key << k << YAML::Value << v;
  y << YAML::Key << "episodes" << YAML::Value << e.episodes << YAML::Key << "success_rate" << YAML::Value
    << e.successRate() << YAML::Key << "mean_episode_return" << YAML::Value << e.meanReturn();
  // Root (pelvis) height: the mean over episodes of its maximum and of its last value.
  y << YAML::Key << "pelvis_height_max_mean" << YAML::Value << zmax << YAML::Key << "pelvis_height_end_mean"
    << YAML::Value << zend;
  // Contact penetration (m) over the evaluated env-steps that had a contact of each kind.
  y << YAML::Key << "penetration" << YAML::Value << YAML::BeginMap;
  for (int k = 0; k < sim::kNumContactKinds; ++k) {
    const auto& pen = r.penetration;
    y << YAML::Key << sim::contactKindNames()[k] << YAML::Value << YAML::BeginMap << YAML::Key << "p50" << YAML::Value
      << pen.quantile(k, 0.5) << YAML::Key << "p99" << YAML::Value << pen.quantile(k, 0.99) << YAML::Key << "max"
      << YAML::Value << pen.max(k) << YAML::Key << "env_steps" << YAML::Value << pen.count(k) << YAML::EndMap;
    std::snprintf(row, sizeof(row), "%s%s p50 %.2f / p99 %.2f / max %.2f", k ? "; " : "", sim::contactKindNames()[k].c_str(),
                  1e3 * pen.quantile(k, 0.5), 1e3 * pen.quantile(k, 0.99), 1e3 * pen.max(k));
    table << row;
  }
  table << "\n";
  y << YAML::EndMap << YAML::Key << "milestone_pass_rate" << YAML::Value << YAML::BeginMap;
  for (std::size_t k = 0; k < m; ++k) y << YAML::Key << r.milestones[k] << YAML::Value << e.passRate(k);
  y << YAML::EndMap << YAML::EndMap;
  writeAtomically(dir + "/evaluation.yaml", [&](const std::string& tmp) { std::ofstream(tmp) << y.c_str() << "\n"; });
  writeAtomically(dir + "/evaluation.md", [&](const std::string& tmp) { std::ofstream(tmp) << table.str(); });
  std::printf("\n%s\n", table.str().c_str());
}

}  // namespace humanoid_skills::learning
