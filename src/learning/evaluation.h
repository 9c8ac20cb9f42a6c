#pragma once
/// Evaluation of a policy over a VecEnv, task-agnostic: mean actions for a number of episodes, the
/// success rate and the pass rate of whatever milestones the env's reward graph has, the return,
/// the root link's height, contact penetration, and per episode step the share of envs that have
/// passed each milestone (score_passing.csv). Written to evaluation.yaml / evaluation.md.
#include <atomic>
#include <string>
#include <utility>
#include <vector>

#include "learning/episode_stats.h"
#include "learning/policy_network.h"
#include "learning/vec_env.h"
#include "sim/contact_model.h"

namespace humanoid_skills::learning {

struct EvaluationResult {
  EpisodeTotals totals;
  std::vector<std::string> milestones;
  sim::PenetrationStats penetration;
  std::vector<long> curve_count;  ///< states seen per episode step
  std::vector<long> curve_pass;   ///< per episode step, envs passed per milestone, then succeeded
  bool complete = false;          ///< the asked number of episodes ended
};

/// Runs `model`'s mean actions until `episodes` episodes have ended (or stop).
EvaluationResult evaluatePolicy(VecEnv& env, ActorCritic& model, int episodes, const SuccessRule& success,
                                const std::atomic<bool>& stop);

/// evaluation.yaml (the `about` entries first, then success_rate, mean_episode_return,
/// pelvis_height_*, penetration, milestone_pass_rate), evaluation.md and score_passing.csv in
/// `dir`. `dt`: s per step (the curve's time column).
void writeEvaluation(const std::string& dir, const EvaluationResult& r,
                     const std::vector<std::pair<std::string, std::string>>& about, double dt);

}  // namespace humanoid_skills::learning
