#pragma once
/// BatchScorer: the features and rewards of a whole batch of envs from BatchState arrays (ROS-free;
/// feature_node and offline tools share it). Keeps the per-env achievement trackers.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "humanoid_skills/common/thread_pool.h"
#include "humanoid_skills/features/interaction.h"
#include "humanoid_skills/reward/reward_graph.h"

namespace humanoid_skills::reward {

/// Read-only view of the BatchState fields the scorer uses.
struct StateView {
  std::uint64_t step = 0;
  int num_envs = 0, num_links = 0, num_finger_segments = 0;
  const float* link_pose = nullptr;             ///< N x L x 7
  const float* link_twist = nullptr;            ///< N x L x 6
  const float* finger_contact_force = nullptr;  ///< N x F x 3, all contacts
  const float* finger_object_force = nullptr;   ///< N x F x 3, contacts with the object: what contact fraction
                                                ///< counts (null: finger_contact_force, as states before 2026-12-20)
  const float* object_pose = nullptr;           ///< N x 7
  const std::uint8_t* episode_start = nullptr;  ///< N
};

/// The view of a BatchState-shaped struct (the message, or sim::BatchStateData: same field names).
template <class State>
StateView stateView(const State& s) {
  StateView v;
  v.step = s.step;
  v.num_envs = static_cast<int>(s.num_envs);
  v.num_links = static_cast<int>(s.num_links);
  v.num_finger_segments = static_cast<int>(s.num_finger_segments);
  v.link_pose = s.link_pose.data();
  v.link_twist = s.link_twist.data();
  v.finger_contact_force = s.finger_contact_force.data();
  v.finger_object_force = s.finger_object_force.data();
  v.object_pose = s.object_pose.data();
  v.episode_start = s.episode_start.data();
  return v;
}

/// Core mirror of msg/BatchFeatures.
struct BatchFeaturesData {
  std::uint64_t step = 0;
  int num_envs = 0, representation_size = 0, num_scores = features::kNumScores, num_milestones = 0;
  int num_finger_segments = 0;
  std::vector<float> representation, scores, milestone_reward, reward;
  std::vector<float> finger_isdf;  ///< (N x F) I(f) of each finger segment, BatchState finger order
  std::vector<std::uint8_t> milestone_pass, milestone_passed, success, done;
  std::vector<std::int8_t> grasping_hand;
};

class BatchScorer {
 public:
  BatchScorer(const model::RobotModel& robot, const model::ObjectSpec& object, const features::FeatureConfig& config,
              RewardGraph graph, const std::string& package_root);
  const features::InteractionFeatures& features() const { return features_; }
  const RewardGraph& graph() const { return graph_; }
  /// Checks the view against the robot (sizes) and the scene (every link and object position
  /// within 1e4 m, every quaternion of unit norm); returns an empty string when it fits, else why not.
  std::string check(const StateView& s) const;
  /// Why computed features may not be published (a non-finite entry), or "".
  static std::string outputError(const BatchFeaturesData& f);
  /// Computes every env of `s` into `out` (call check() first). Envs are independent, so with
  /// setThreads(n > 1) they are split over n threads; the result is the same to the bit.
  void compute(const StateView& s, BatchFeaturesData& out);
  /// Threads of compute() (including the caller's); `spin_us`: how long workers poll for the
  /// next batch before sleeping (ThreadPool).
  void setThreads(int n, int spin_us = 100);

 private:
  const model::RobotModel& robot_;
  features::InteractionFeatures features_;
  RewardGraph graph_;
  features::HandLayout hands_;
  MilestoneLinks links_;
  std::vector<RewardGraph::Tracker> trackers_;
  std::unique_ptr<ThreadPool> pool_;  ///< null: compute() runs on the caller's thread
};

}  // namespace humanoid_skills::reward
