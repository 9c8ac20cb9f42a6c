#include "humanoid_skills/control/pose_policy.h"

#include <algorithm>
#include <memory>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/yaml_util.h"

namespace humanoid_skills::control {

PosePolicy::PosePolicy(const model::RobotModel& robot, std::vector<int> slots,
                       const std::map<std::string, double>& targets, double kp, double kd)
    : slots_(std::move(slots)), kp_(kp), kd_(kd) {
  const auto& act = robot.actuatedJoints();
  const auto& moving = robot.movingJoints();
  // A pose file serves every variant: a target for a joint of the robot's description that this
  // variant leaves out (nofingers32's fingers) is skipped; any other name is a mistake.
  std::unique_ptr<model::RobotSpec> description;
  for (const auto& [name, v] : targets) {
    (void)v;
    if (robot.jointIndex(name) >= 0) continue;
    if (!description && !robot.specText().empty()) {
      description = std::make_unique<model::RobotSpec>(model::RobotSpec::fromText(robot.specText(), robot.name()));
    }
    if (!description || !description->findJoint(name)) {
      throw ConfigError("pose policy: target for unknown joint '" + name + "' (not a joint of " + robot.name() +
                        " nor of its description)");
    }
  }
  for (int s : slots_) {
    if (s < 0 || s >= static_cast<int>(act.size())) throw ConfigError("pose policy: bad actuated slot " + std::to_string(s));
    const auto& j = robot.joints()[act[s]];
    auto it = targets.find(j.name);
    target_.push_back(std::clamp(it == targets.end() ? 0.0 : it->second, j.lower, j.upper));
    joint_of_slot_.push_back(static_cast<int>(std::find(moving.begin(), moving.end(), act[s]) - moving.begin()));
  }
}

PosePolicy PosePolicy::fromYaml(const model::RobotModel& robot, std::vector<int> slots, const YAML::Node& config,
                                const std::string& where) {
  std::map<std::string, double> targets;
  if (config["targets"]) targets = config["targets"].as<std::map<std::string, double>>();
  return PosePolicy(robot, std::move(slots), targets, yamlGetOr<double>(config, "kp", 2.0, where),
                    yamlGetOr<double>(config, "kd", 0.1, where));
}

void PosePolicy::compute(int n, int nj, const float* q, const float* qd, float* out) const {
  const std::size_t m = slots_.size();
  for (int e = 0; e < n; ++e) {
    for (std::size_t k = 0; k < m; ++k) {
      const int j = joint_of_slot_[k];
      const double a = kp_ * (target_[k] - q[e * nj + j]) - kd_ * qd[e * nj + j];
      out[e * m + k] = static_cast<float>(std::clamp(a, -1.0, 1.0));
    }
  }
}

}  // namespace humanoid_skills::control
