#pragma once
/// Finger joint decoupling (docs/method.md §6): an intra-episode curriculum on the policy outputs of each
/// hand's finger joints. Joint k outputs (1 - lambda_k(t)) * mean_coupled + lambda_k(t) * a_k, where
/// mean_coupled is the mean of the outputs of that hand's joints still coupled (lambda < 1) and
/// lambda_k ramps linearly from 0 to 1 over the joint's window.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "humanoid_skills/model/robot_model.h"

namespace humanoid_skills::control {

enum class DecouplingSchedule { Individual, Group, None };

struct DecouplingConfig {
  DecouplingSchedule schedule = DecouplingSchedule::Individual;
  int start = 800, individual_window = 100, group_window = 500;
  std::vector<std::string> order;                ///< 20 joint names without side prefix
  std::vector<std::vector<std::string>> groups;  ///< joint-type groups
  /// Throws ConfigError naming the key.
  static DecouplingConfig fromYaml(const YAML::Node& node, const std::string& where);
};

class FingerDecoupling {
 public:
  /// Resolves the order against the robot's finger joints (l_/r_ + name). Throws ConfigError for a
  /// name the robot does not have or a joint missing from the order.
  FingerDecoupling(const model::RobotModel& robot, const DecouplingConfig& config);
  /// lambda of order position k at episode step t.
  double lambda(int k, int t) const;
  /// The step when every joint is independent.
  int endStep() const;
  /// Applies the schedule in place to one env's actions over the actuated joints (A entries) at
  /// episode step t. Non-finger joints are untouched.
  void apply(float* actions, int t) const;
  const DecouplingConfig& config() const { return cfg_; }

 private:
  DecouplingConfig cfg_;
  std::vector<int> group_of_;                       ///< per order position: group index
  std::array<std::vector<int>, 2> hand_slots_;      ///< per hand, per order position: actuated slot
};

}  // namespace humanoid_skills::control
