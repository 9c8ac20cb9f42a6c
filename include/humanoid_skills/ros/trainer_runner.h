#pragma once
/// TrainerRunner (trainer_node): PPO over topics. It reads its TrainerConfig, builds the topic-backed
/// env (TopicVecEnv: every sim worker's envs merged into one batch, the trainer acting as the
/// composer's policy `policy` in each), and runs the ROS-free training loop (learning/rollout.h:
/// progress.csv, checkpoints, resume) publishing TrainingStats per iteration, or, in mode
/// `evaluate`, the task-agnostic evaluation (learning/evaluation.h) of a checkpoint's mean actions.
///
/// Torch stays in the .cpp: this header is seen only by trainer_node.cpp.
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
