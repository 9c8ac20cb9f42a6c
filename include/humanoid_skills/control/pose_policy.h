#pragma once
/// A scripted policy: PD toward a target posture, usable wherever a trained policy is not (tests,
/// demos). Outputs raw actions in [-1, 1] for the joints it claims.
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "humanoid_skills/model/robot_model.h"

namespace humanoid_skills::control {

class PosePolicy {
 public:
  /// `slots`: the actuated-joint slots it commands; `targets`: joint name -> angle (rad, others 0
  /// clamped into the joint range); a = clamp(kp (q* - q) - kd qd, -1, 1). A target for a joint of
  /// the robot's description that its variant leaves out is skipped; another unknown name throws
  /// ConfigError.
  PosePolicy(const model::RobotModel& robot, std::vector<int> slots, const std::map<std::string, double>& targets,
             double kp, double kd);
  /// From a pose config (config/policies/pose.yaml: kp, kd, targets); `where` names it in errors.
  static PosePolicy fromYaml(const model::RobotModel& robot, std::vector<int> slots, const YAML::Node& config,
                             const std::string& where);
  const std::vector<int>& slots() const { return slots_; }
  /// q, qd: (N x J) BatchState joint arrays (actuated joints first); out: (N x slots).
  void compute(int num_envs, int num_joints, const float* q, const float* qd, float* out) const;

 private:
  std::vector<int> slots_, joint_of_slot_;
  std::vector<double> target_;
  double kp_, kd_;
};

}  // namespace humanoid_skills::control
