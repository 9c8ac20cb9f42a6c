#pragma once
/// TopicVecEnv: the VecEnv of trainer_node over ROS topics. Each sim worker is a namespace with its
/// own sim_node, feature_node and composer_node; the trainer is the composer's policy `policy` in
/// every worker. A tick is a state and the features of one new step from every worker; step()
/// publishes `policies/<policy>/action` for that step and waits for the next tick. The state
/// carries the action the sim applied (a_proc), so nothing else is awaited. A state or features
/// message that does not fit the worker's description is dropped and counted, never fatal.
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/FeatureDescription.h>
#include <humanoid_skills/ObservationLayout.h>
#include <humanoid_skills/GetStartStates.h>
#include <humanoid_skills/SetAssist.h>
#include <humanoid_skills/SetCalm.h>
#include <humanoid_skills/SetStartStates.h>
#include <humanoid_skills/SetStrength.h>
#include <humanoid_skills/SimDescription.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "humanoid_skills/control/observation_builder.h"
#include "humanoid_skills/learning/vec_env.h"
#include "humanoid_skills/model/robot_model.h"

namespace humanoid_skills::ros_bridge {

class TopicVecEnv : public learning::VecEnv {
 public:
  /// Subscribes on `nh` (whose callback queue is `queue`, spun only by this class) in each worker
  /// namespace.
  TopicVecEnv(ros::NodeHandle nh, ros::CallbackQueue& queue, const std::vector<std::string>& workers,
              const std::string& policy, double wait_timeout, const std::atomic<bool>& stop);
  /// Waits for every worker's sim_description and feature_description; the robot is the one the
  /// first worker's sim describes, and every other worker must simulate the same robot and score
  /// with the same features. False on stop or after wait_timeout (errors name the worker).
  bool waitDescriptions();
  /// The robot the workers simulate (after waitDescriptions).
  const model::RobotModel& robot() const { return *robot_; }
  /// The actuated-joint indices the policy commands (after waitDescriptions, before reset).
  void setSlots(std::vector<int> slots) { slots_ = std::move(slots); }
  /// The unified layout, as the first worker's composer latches it (every worker's is the same).
  control::ObservationLayout layout() const;
  /// The observation: `indices` into the unified layout, `episode_length` for the progress entry.
  void setObservation(std::vector<int> indices, int episode_length);
  /// Throws ConfigError unless worker i simulates objects[i] (train with worker_objects).
  void checkObjects(const std::vector<std::string>& objects) const;
  const humanoid_skills::SimDescription& simDescription() const { return *workers_[0].sdesc; }
  const humanoid_skills::FeatureDescription& featureDescription() const { return *workers_[0].fdesc; }
  std::uint64_t dropped() const { return dropped_; }
  /// s, the workers' control step (sim_description dt, the same for every worker), rounded to 1 us
  /// (the message carries float32).
  double controlDt() const { return std::round(static_cast<double>(workers_[0].sdesc->dt) * 1e6) / 1e6; }

  int numEnvs() const override { return num_envs_; }
  const std::vector<std::string>& milestoneNames() const override { return milestones_; }
  std::vector<learning::EnvGroup> groups() const override;
  std::array<double, 2> heading() const override;
  /// Each worker's sim_node `start_mix` param (set at its start); empty when a worker has none or
  /// the workers' mixes differ (then the per-start rates would mix postures).
  std::vector<std::string> startPoses() const override { return start_poses_; }
  /// Calls every worker's sim_node set_assist (applied from its next step).
  bool setAssist(double fraction) override;
  /// Calls every worker's sim_node set_strength (applied from its next step).
  bool setStrength(double scale) override;
  /// Calls every worker's sim_node set_calm (applied from its next step).
  bool setCalm(double calm) override;
  /// Every worker's sim_node get_start_states, concatenated in env order; empty when one fails.
  learning::StartStates startStates() override;
  /// Hands each worker its part (set_start_states); false when the counts do not fit the workers
  /// or one refuses.
  bool setStartStates(const learning::StartStates& s) override;
  bool reset(learning::EnvTick& out) override;
  bool step(const torch::Tensor& action, learning::EnvTick& out) override;
  std::pair<double, double> takeTiming() override;

 private:
  std::vector<std::string> workerNamespaces() const;
  struct Worker {
    std::string ns;
    int num_envs = 0, offset = 0;
    std::uint64_t env_steps = 0, last_step = ~0ull;
    ros::Subscriber state_sub, features_sub, sdesc_sub, fdesc_sub, layout_sub;
    ros::Publisher action_pub;
    humanoid_skills::BatchState::ConstPtr state;
    humanoid_skills::BatchFeatures::ConstPtr features;
    humanoid_skills::SimDescription::ConstPtr sdesc;
    humanoid_skills::FeatureDescription::ConstPtr fdesc;
    humanoid_skills::ObservationLayout::ConstPtr layout;  ///< its composer's (latched)
  };
  void onState(Worker& w, const humanoid_skills::BatchState::ConstPtr& m);
  void onFeatures(Worker& w, const humanoid_skills::BatchFeatures::ConstPtr& m);
  bool waitTick();
  void observe(learning::EnvTick& out);

  ros::NodeHandle nh_;
  ros::CallbackQueue& queue_;
  std::string policy_;
  std::shared_ptr<const model::RobotModel> robot_;
  std::vector<int> slots_;
  double wait_timeout_;
  const std::atomic<bool>& stop_;
  std::vector<Worker> workers_;
  int num_envs_ = 0, rep_ = 0;
  bool described_ = false;  ///< waitDescriptions done: states and features are checked and kept from then on
  std::vector<std::string> milestones_, start_poses_;
  std::unique_ptr<control::ObservationBuilder> builder_;
  std::vector<int> indices_;
  std::vector<float> unified_;
  std::uint64_t dropped_ = 0;
  double t_wait_ = 0, t_obs_ = 0;
};

}  // namespace humanoid_skills::ros_bridge
