#pragma once
/// Episode bookkeeping of a rollout or an evaluation: per env the running return, whether the
/// episode succeeded and which milestones it passed; per iteration (until take()) the totals of the
/// episodes that ended. Success is task-agnostic: every listed milestone passed within the episode,
/// and, when `use_env_success`, the env's own success flag set in some state of it.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace humanoid_skills::learning {

struct SuccessRule {
  std::vector<int> milestones;   ///< indices into the milestone names, all must have passed
  bool use_env_success = false;  ///< and TickInfo::success must have been 1 at some state
  /// From names: "grasp_success" names the env's success flag, every other name a milestone.
  /// Throws ConfigError naming a name that is neither.
  static SuccessRule fromNames(const std::vector<std::string>& names, const std::vector<std::string>& milestones,
                               const std::string& where);
  bool empty() const { return milestones.empty() && !use_env_success; }
};

/// Totals over the episodes that ended since the last take().
struct EpisodeTotals {
  int episodes = 0, successes = 0;
  double return_sum = 0, root_max_sum = 0, root_end_sum = 0;
  std::vector<int> passed;                      ///< per milestone: episodes that passed it
  std::vector<int> passed_at_end;               ///< per milestone: episodes whose last state passes it (needs milestone_pass)
  std::vector<int> group_episodes, group_successes;  ///< per env group
  std::vector<int> start_episodes, start_successes;  ///< per start-mix posture (EpisodeStats::countStarts)
  std::vector<int> start_passed_at_end;         ///< per start-mix posture x milestone: its episodes whose last state passes it
  /// per start-mix posture x milestone: the sum over its ended episodes of the share of the
  /// episode's states that pass the milestone (divided by start_episodes: the mean share of time)
  std::vector<double> start_time_passing;
  double successRate() const { return episodes ? static_cast<double>(successes) / episodes : NAN; }
  double meanReturn() const { return episodes ? return_sum / episodes : NAN; }
  double passRate(std::size_t k) const { return episodes ? static_cast<double>(passed[k]) / episodes : NAN; }
};

/// One ended episode, as an evaluation lists it (EpisodeStats::recordEpisodes).
struct EpisodeRecord {
  int env = 0;
  long steps = 0;                          ///< states seen in the episode
  double ret = 0;                          ///< return
  bool success = false;
  std::vector<std::uint8_t> passed;        ///< per milestone: passed at some state
  std::vector<long> first_step;            ///< per milestone: episode step of the first passing state, -1 never
  std::vector<std::uint8_t> pass_at_end;   ///< per milestone: passes in the episode's last state
  double walked = 0;                       ///< m the root moved along the heading while the walk gate passed
};

class EpisodeStats {
 public:
  /// group_of_env: per env its group index (empty: one group).
  EpisodeStats(int num_envs, int num_milestones, SuccessRule rule, std::vector<int> group_of_env = {});
  /// One tick (N rewards and done flags, TickInfo sizes as in vec_env.h). An env whose done is 1
  /// closes its episode with the memory of the states before this one.
  void add(const float* reward, const float* done, const std::vector<std::uint8_t>& milestone_passed,
           const std::vector<std::uint8_t>& success, const std::vector<float>& root_height);
  /// The same, with what per-episode records read: the milestones passing now (N x M), the root's
  /// ground-plane position (N x 2) and each env's episode step.
  void add(const float* reward, const float* done, const std::vector<std::uint8_t>& milestone_passed,
           const std::vector<std::uint8_t>& success, const std::vector<float>& root_height,
           const std::vector<std::uint8_t>& milestone_pass, const std::vector<float>& root_xy,
           const std::vector<std::uint32_t>& episode_step);
  /// Keep an EpisodeRecord of every episode that ends from now on. `walk_gate`: the milestone
  /// (index, -1: none) that must pass in two successive states for the root's move between them
  /// to count toward `walked`, along `heading` (unit, ground plane).
  void recordEpisodes(int walk_gate, std::array<double, 2> heading);
  /// Count episodes and successes per start posture too (`postures` of them, EpisodeTotals::start_*).
  void countStarts(int postures);
  /// The start posture of each env's current episode (TickInfo::start_pose), after add() of the same
  /// tick: an episode that ends at a later tick is counted under the posture it started from.
  void noteStarts(const std::vector<std::int16_t>& start_pose);
  const std::vector<EpisodeRecord>& episodes() const { return records_; }
  /// The totals since the last take(), then zeroed.
  EpisodeTotals take();
  const EpisodeTotals& totals() const { return totals_; }
  /// Per env: has its current episode passed milestone k / succeeded so far (for curves).
  bool passed(int env, int k) const { return passed_[static_cast<std::size_t>(env) * m_ + k] != 0; }
  bool succeeded(int env) const { return success_[env] != 0; }

 private:
  int n_, m_;
  SuccessRule rule_;
  std::vector<int> group_;
  int groups_ = 1;
  int starts_ = 0;
  std::vector<std::int16_t> start_;
  std::vector<double> ret_, zmax_, zlast_;
  std::vector<std::uint8_t> success_, passed_;
  EpisodeTotals totals_;
  // Per-episode records (recordEpisodes).
  bool record_ = false;
  int walk_gate_ = -1;
  std::array<double, 2> heading_{0.0, 0.0};
  std::vector<long> first_step_, steps_;
  std::vector<std::uint8_t> pass_now_, gate_prev_;
  std::vector<int> now_count_, episode_states_;  ///< per env x milestone: states passing it this episode; per env: states
  std::vector<double> walked_, xy_prev_;
  std::vector<EpisodeRecord> records_;
};

}  // namespace humanoid_skills::learning
