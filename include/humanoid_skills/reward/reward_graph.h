#pragma once
/// The achievement-triggered reward graph (docs/method.md §5): a DAG of milestones whose edges carry a
/// passing score and are enforced (A = r_i,t - p_ij) or non-enforced (A = max_{t* <= t} r_i,t* - p_ij);
/// r_t = sum_j L_j^w sum_{i in parents(j)} max(0, A_ij,t) r_j,t + the roots' rewards.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "humanoid_skills/reward/milestones.h"

namespace humanoid_skills::reward {

class RewardGraph {
 public:
  struct Edge {
    int from = -1, to = -1;
    double passing = 0.0;
    bool enforced = false;
  };
  /// Per-env tracking: the max of each milestone's reward since the episode started.
  struct Tracker {
    std::vector<double> max_reward;
  };

  /// Reads a graph; throws ConfigError naming the problem (cycle, unknown milestone, passing score
  /// outside the milestone's range, dangling edge, bad w).
  static RewardGraph fromYaml(const YAML::Node& node, const std::string& where);
  static RewardGraph load(const std::string& path);

  int size() const { return static_cast<int>(names_.size()); }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<int>& levels() const { return levels_; }
  const std::vector<double>& passingScores() const { return passing_; }
  const std::vector<Edge>& edges() const { return edges_; }
  double w() const { return w_; }
  const MilestoneParams& params() const { return params_; }
  /// Start credit (graph key `start_credit`, feature_node param of the same name; default off): a
  /// milestone that passes in an episode's first state counts every ancestor as passed with score
  /// 1, so that an episode started kneeling or standing (sim start.mix) earns the later milestones'
  /// rewards from its first step. Off, such an episode earns nothing above its roots.
  bool startCredit() const { return start_credit_; }
  void setStartCredit(bool on) { start_credit_ = on; }

  /// The milestone rewards r_i,t of one env, in names() order.
  void milestoneRewards(const MilestoneInput& in, double* out) const;
  Tracker makeTracker() const { return {std::vector<double>(names_.size(), -1e300)}; }
  /// Updates the tracker with r (reset first when `episode_start`) and returns r_t. `pass`:
  /// r_i >= passing score now; `passed`: at some step of this episode (may be null).
  double evaluate(const double* r, Tracker& tracker, bool episode_start, std::uint8_t* pass,
                  std::uint8_t* passed) const;

 private:
  std::vector<std::string> names_;
  std::vector<const MilestoneDef*> defs_;
  std::vector<double> passing_;
  std::vector<int> levels_;
  std::vector<double> level_weight_;  ///< L_j^w
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> in_edges_;  ///< per node: indices into edges_
  double w_ = 2.0;
  MilestoneParams params_;
  bool start_credit_ = false;                ///< `start_credit` (see setStartCredit)
  std::vector<std::vector<int>> ancestors_;  ///< per node: every milestone with a path to it
};

}  // namespace humanoid_skills::reward
