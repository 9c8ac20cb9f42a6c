#pragma once
/// TrainerRunner (trainer_node): PPO over topics. While training it is the composer's policy
/// `policy` in every sim worker (a namespace with its own sim_node, feature_node and composer_node):
/// it reads the same unified observation as policy_node, publishes `policies/<policy>/action`,
/// merges all workers' envs into one rollout, updates, logs (TrainingStats, progress.csv, a console
/// line with ETA), checkpoints the run directory and resumes from it. Mode `evaluate` runs a
/// checkpoint's mean actions for a number of episodes and prints the paper's columns.
///
/// Torch stays in the .cpp: this header is seen only by trainer_node.cpp.
#include <humanoid_skills/BatchCommand.h>
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/FeatureDescription.h>
#include <humanoid_skills/SimDescription.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace humanoid_skills::ros_bridge {

class TrainerRunner {
 public:
  TrainerRunner(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~TrainerRunner();
  /// Runs until the budget is spent, `stop` is set (SIGINT/SIGTERM) or ROS shuts down; saves the
  /// run before returning. Returns the process exit code.
  int run(const std::atomic<bool>& stop);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace humanoid_skills::ros_bridge
