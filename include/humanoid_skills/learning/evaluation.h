#pragma once
/// Evaluation of a policy over a VecEnv, task-agnostic: mean actions for a number of episodes, the
/// success rate and the pass rate of whatever milestones the env's reward graph has, the return,
/// the root link's height, contact penetration, and per episode step the share of envs that have
/// passed each milestone (score_passing.csv). Written to evaluation.yaml / evaluation.md.
#include <atomic>
#include <string>
#include <utility>
#include <vector>

#include "humanoid_skills/learning/episode_stats.h"
#include "humanoid_skills/learning/policy_network.h"
#include "humanoid_skills/learning/vec_env.h"
#include "humanoid_skills/sim/contact_model.h"

namespace humanoid_skills::learning {

struct EvaluationResult {
  EpisodeTotals totals;
  std::vector<std::string> milestones;
  sim::PenetrationStats penetration;
  /// The object-ground kind at env-steps where no robot link touches the object (it rests).
  sim::PenetrationStats resting;
  std::vector<long> curve_count;  ///< states seen per episode step
  std::vector<long> curve_pass;   ///< per episode step, envs passed per milestone, then succeeded
  std::vector<EpisodeRecord> records;  ///< every ended episode (episodes.csv)
  std::string walk_gate;          ///< the milestone a walk is measured under ("" when the graph has none)
  double walk_distance = 1.0;     ///< m along the heading while the gate passes that counts as a walk
  bool complete = false;          ///< the asked number of episodes ended
  bool assist_off = false;        ///< the env confirmed the assist force off before the episodes
  double assist_force_max = 0;    ///< N, the largest assist force seen in any evaluated state (0 expected)
  bool strength_full = false;     ///< the env confirmed the torque-limit scale at 1 before the episodes
  bool randomization_full = false;  ///< the env confirmed all of the domain randomization (calm 0) before the episodes
  double strength_max = 0;        ///< the largest torque-limit scale seen in any evaluated state (1 expected)
};

/// Runs `model`'s mean actions until `episodes` episodes have ended (or stop). `walk_gate`: a
/// milestone name (empty, or one the graph lacks: no walk measure); a walk is an episode in which
/// the root moved at least `walk_distance` m along the env's heading while the gate passed.
EvaluationResult evaluatePolicy(VecEnv& env, ActorCritic& model, int episodes, const SuccessRule& success,
                                const std::atomic<bool>& stop, const std::string& walk_gate = "stand",
                                double walk_distance = 1.0);

/// evaluation.yaml (the `about` entries first, then success_rate, mean_episode_return,
/// pelvis_height_*, penetration, milestone_pass_rate, milestone_pass_at_end_rate,
/// milestone_first_step_mean and, with a walk gate, walk), evaluation.md, episodes.csv (one row
/// per episode) and score_passing.csv in `dir`. `dt`: s per step (the curve's time column).
void writeEvaluation(const std::string& dir, const EvaluationResult& r,
                     const std::vector<std::pair<std::string, std::string>>& about, double dt);

}  // namespace humanoid_skills::learning
