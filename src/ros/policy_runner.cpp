#include "ros/policy_runner.h"

#include <humanoid_skills/BatchAction.h>

#include <filesystem>

#include "common/errors.h"
#include "common/yaml_util.h"
#include "control/composer.h"
#include "ros/param_loading.h"

namespace humanoid_skills::ros_bridge {

PolicyRunner::PolicyRunner(ros::NodeHandle nh, ros::NodeHandle pnh) {
  const std::string ns = pnh.getNamespace();
  const std::string root = packageRoot(pnh);
  auto path = [&](const std::string& key, const std::string& fallback) {
    std::string v;
    pnh.param(key, v, fallback);
    return std::filesystem::path(v).is_absolute() ? v : (std::filesystem::path(root) / v).string();
  };
  if (!pnh.getParam("policy", name_)) throw ConfigError(ns + "/policy: required (a policy name of the composition file)");
  std::string mode;
  pnh.param<std::string>("mode", mode, "pose");
  robot_ = std::make_unique<model::RobotModel>(
      model::RobotModel::load(path("robot_urdf", "urdf/humanoid_full72.urdf"), path("robot_yaml", "config/robots/humanoid.yaml")));
  const auto comp = control::CompositionConfig::fromYaml(loadYamlFile(path("composition", "config/composition.yaml")),
                                                         *robot_, ns + "/composition");
  const control::PolicyClaim* claim = nullptr;
  for (const auto& p : comp.policies) {
    if (p.name == name_) claim = &p;
  }
  if (!claim) throw ConfigError(ns + "/policy: '" + name_ + "' is not a policy of the composition file");
  if (mode != "pose") {
    throw ConfigError(ns + "/mode: '" + mode + "'; this build runs `pose` policies (trained checkpoints are not "
                      "available yet)");
  }
  const YAML::Node pose = loadYamlFile(path("pose_config", "config/policies/pose.yaml"));
  std::map<std::string, double> targets;
  if (pose["targets"]) targets = pose["targets"].as<std::map<std::string, double>>();
  pose_ = std::make_unique<control::PosePolicy>(*robot_, claim->joints, targets, yamlGetOr<double>(pose, "kp", 2.0, ns),
                                                yamlGetOr<double>(pose, "kd", 0.1, ns));
  pub_ = nh.advertise<humanoid_skills::BatchAction>("policies/" + name_ + "/action", 4);
  sub_ = nh.subscribe("state", 4, &PolicyRunner::onState, this, ros::TransportHints().tcpNoDelay());
  ROS_INFO("policy_node: '%s' (%s) commands %zu joints", name_.c_str(), mode.c_str(), claim->joints.size());
}

void PolicyRunner::onState(const humanoid_skills::BatchState::ConstPtr& s) {
  const std::size_t n = s->num_envs, j = s->num_joints;
  if (s->joint_position.size() != n * j || s->joint_velocity.size() != n * j ||
      j != robot_->movingJoints().size()) {
    ROS_WARN_THROTTLE(1.0, "policy_node %s: dropped BatchState %lu with sizes that do not fit the robot",
                      name_.c_str(), static_cast<unsigned long>(s->step));
    return;
  }
  humanoid_skills::BatchAction::Ptr a(new humanoid_skills::BatchAction);
  a->header = s->header;
  a->step = s->step;
  a->policy = name_;
  a->num_envs = s->num_envs;
  a->joints.assign(pose_->slots().begin(), pose_->slots().end());
  a->action.resize(n * pose_->slots().size());
  pose_->compute(static_cast<int>(n), static_cast<int>(j), s->joint_position.data(), s->joint_velocity.data(),
                 a->action.data());
  pub_.publish(a);
}

}  // namespace humanoid_skills::ros_bridge
