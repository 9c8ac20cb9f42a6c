#include "humanoid_skills/learning/evaluation.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "humanoid_skills/learning/atomic_file.h"

namespace humanoid_skills::learning {

EvaluationResult evaluatePolicy(VecEnv& env, ActorCritic& model, int episodes, const SuccessRule& success,
                                const std::atomic<bool>& stop, const std::string& walk_gate, double walk_distance) {
  EvaluationResult r;
  r.milestones = env.milestoneNames();
  const int n = env.numEnvs();
  const std::size_t m = r.milestones.size();
  EpisodeStats stats(n, static_cast<int>(m), success);
  const auto gate = std::find(r.milestones.begin(), r.milestones.end(), walk_gate);
  const auto heading = env.heading();
  const bool walks = gate != r.milestones.end() && (heading[0] != 0.0 || heading[1] != 0.0);
  r.walk_gate = walks ? walk_gate : "";
  r.walk_distance = walk_distance;
  stats.recordEpisodes(walks ? static_cast<int>(gate - r.milestones.begin()) : -1, heading);
  EnvTick tick;
  // An evaluation never runs with a training aid: the assist force off from the first step on.
  r.assist_off = env.setAssist(0.0);
  if (!r.assist_off) throw std::runtime_error("evaluation: the env did not confirm the assist force off");
  r.strength_full = env.setStrength(1.0);
  if (!r.strength_full) throw std::runtime_error("evaluation: the env did not confirm the torque limits at 1 x");
  r.randomization_full = env.setCalm(0.0);
  if (!r.randomization_full) throw std::runtime_error("evaluation: the env did not confirm all of the domain randomization (calm 0)");
  if (stop || !env.reset(tick)) return r;
  tick.done.zero_();  // the first state's episode has no past
  while (true) {
    stats.add(tick.reward.data_ptr<float>(), tick.done.data_ptr<float>(), tick.info.milestone_passed, tick.info.success,
              tick.info.root_height, tick.info.milestone_pass, tick.info.root_xy, tick.info.episode_step);
    const std::size_t nk = static_cast<std::size_t>(n) * sim::kNumContactKinds;
    if (tick.info.penetration.size() == nk && tick.info.contact_points.size() == nk) {
      r.penetration.addBatch(tick.info.penetration.data(), tick.info.contact_points.data(), n);
      constexpr int ko = static_cast<int>(sim::ContactKind::RobotObject), kg = static_cast<int>(sim::ContactKind::ObjectGround);
      for (int e = 0; e < n; ++e) {
        const std::size_t b = static_cast<std::size_t>(e) * sim::kNumContactKinds;
        if (tick.info.contact_points[b + ko] == 0) {
          r.resting.add(kg, tick.info.penetration[b + kg], tick.info.contact_points[b + kg]);
        }
      }
    }
    for (float f : tick.info.assist_force) r.assist_force_max = std::max(r.assist_force_max, static_cast<double>(f));
    r.strength_max = std::max(r.strength_max, tick.info.strength);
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
  r.records = stats.episodes();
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
  // Training aids are off in evaluation: the assist force was set to 0 and none was seen.
  y << YAML::Key << "assist_off" << YAML::Value << r.assist_off << YAML::Key << "assist_force_max_N" << YAML::Value
    << r.assist_force_max << YAML::Key << "strength_max" << YAML::Value << r.strength_max << YAML::Key
    << "randomization_full" << YAML::Value << r.randomization_full;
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
  {
    constexpr int kg = static_cast<int>(sim::ContactKind::ObjectGround);
    const auto& pen = r.resting;
    y << YAML::Key << "object_ground_resting" << YAML::Value << YAML::BeginMap << YAML::Key << "p50" << YAML::Value
      << pen.quantile(kg, 0.5) << YAML::Key << "p99" << YAML::Value << pen.quantile(kg, 0.99) << YAML::Key << "max"
      << YAML::Value << pen.max(kg) << YAML::Key << "env_steps" << YAML::Value << pen.count(kg) << YAML::EndMap;
    std::snprintf(row, sizeof(row), "; object_ground while no robot link touches the object p50 %.2f / p99 %.2f / max %.2f",
                  1e3 * pen.quantile(kg, 0.5), 1e3 * pen.quantile(kg, 0.99), 1e3 * pen.max(kg));
    table << row;
  }
  table << "\n";
  y << YAML::EndMap << YAML::Key << "milestone_pass_rate" << YAML::Value << YAML::BeginMap;
  for (std::size_t k = 0; k < m; ++k) y << YAML::Key << r.milestones[k] << YAML::Value << e.passRate(k);
  y << YAML::EndMap;
  // From the episode records: passing in the last state, and the first passing step (mean over the
  // episodes that passed).
  const double nrec = static_cast<double>(r.records.size());
  std::vector<double> at_end(m, 0.0), first_sum(m, 0.0), first_n(m, 0.0);
  double walked_sum = 0, walks = 0;
  for (const auto& ep : r.records) {
    for (std::size_t k = 0; k < m; ++k) {
      at_end[k] += ep.pass_at_end[k];
      if (ep.first_step[k] >= 0) first_sum[k] += ep.first_step[k], first_n[k] += 1;
    }
    walked_sum += ep.walked;
    walks += ep.walked >= r.walk_distance ? 1 : 0;
  }
  y << YAML::Key << "milestone_pass_at_end_rate" << YAML::Value << YAML::BeginMap;
  for (std::size_t k = 0; k < m; ++k) y << YAML::Key << r.milestones[k] << YAML::Value << (nrec ? at_end[k] / nrec : NAN);
  y << YAML::EndMap << YAML::Key << "milestone_first_step_mean" << YAML::Value << YAML::BeginMap;
  for (std::size_t k = 0; k < m; ++k) y << YAML::Key << r.milestones[k] << YAML::Value << (first_n[k] ? first_sum[k] / first_n[k] : NAN);
  y << YAML::EndMap;
  table << "\nper episode (" << r.records.size() << " recorded; episodes.csv): passing in the last state:";
  for (std::size_t k = 0; k < m; ++k) {
    std::snprintf(row, sizeof(row), " %s %.3f", r.milestones[k].c_str(), nrec ? at_end[k] / nrec : NAN);
    table << row;
  }
  table << "; first passing step (mean):";
  for (std::size_t k = 0; k < m; ++k) {
    std::snprintf(row, sizeof(row), " %s %.0f", r.milestones[k].c_str(), first_n[k] ? first_sum[k] / first_n[k] : NAN);
    table << row;
  }
  table << "\n";
  if (!r.walk_gate.empty()) {
    y << YAML::Key << "walk" << YAML::Value << YAML::BeginMap << YAML::Key << "gate" << YAML::Value << r.walk_gate
      << YAML::Key << "min_distance" << YAML::Value << r.walk_distance << YAML::Key << "walked_rate" << YAML::Value
      << (nrec ? walks / nrec : NAN) << YAML::Key << "distance_mean" << YAML::Value << (nrec ? walked_sum / nrec : NAN)
      << YAML::EndMap;
    std::snprintf(row, sizeof(row), "walked (>= %.1f m along the heading while %s passes): %.3f of the episodes, %.2f m on average\n",
                  r.walk_distance, r.walk_gate.c_str(), nrec ? walks / nrec : NAN, nrec ? walked_sum / nrec : NAN);
    table << row;
  }
  y << YAML::EndMap;
  // episodes.csv: one row per recorded episode.
  std::ostringstream eps;
  eps << "episode,env,steps,return,success,walked_m";
  for (const auto& name : r.milestones) eps << ",passed_" << name << ",first_step_" << name << ",at_end_" << name;
  eps << "\n";
  for (std::size_t i = 0; i < r.records.size(); ++i) {
    const auto& ep = r.records[i];
    eps << i << "," << ep.env << "," << ep.steps << "," << ep.ret << "," << (ep.success ? 1 : 0) << "," << ep.walked;
    for (std::size_t k = 0; k < m; ++k) eps << "," << int(ep.passed[k]) << "," << ep.first_step[k] << "," << int(ep.pass_at_end[k]);
    eps << "\n";
  }
  writeAtomically(dir + "/episodes.csv", [&](const std::string& tmp) { std::ofstream(tmp) << eps.str(); });
  writeAtomically(dir + "/evaluation.yaml", [&](const std::string& tmp) { std::ofstream(tmp) << y.c_str() << "\n"; });
  writeAtomically(dir + "/evaluation.md", [&](const std::string& tmp) { std::ofstream(tmp) << table.str(); });
  std::printf("\n%s\n", table.str().c_str());
}

}  // namespace humanoid_skills::learning
