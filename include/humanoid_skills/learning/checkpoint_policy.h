#pragma once
/// A trained policy at run time: a checkpoint loaded for a unified observation layout, its inputs
/// taken by index selection, batched inference under no-grad on preallocated tensors.
#include <cstdint>
#include <string>
#include <vector>

#include "humanoid_skills/learning/checkpoint.h"

namespace humanoid_skills::learning {

class CheckpointPolicy {
 public:
  /// Throws CheckpointError when the components the checkpoint reads do not fit `layout`, or its
  /// joints do not fit `joints`; `num_envs` sizes the preallocated input tensor. `joints` may be a
  /// subset of the checkpoint's joints (a policy trained on the arm and hand that keeps only the
  /// fingers): the network still reads its own inputs and only those joints' outputs are given.
  CheckpointPolicy(const std::string& path, const control::ObservationLayout& layout,
                   const std::vector<std::string>& joints, int num_envs, std::uint64_t seed);
  const CheckpointMeta& meta() const { return meta_; }
  /// The joints given (`joints` of the constructor).
  int numActions() const { return static_cast<int>(outputs_.size()); }
  /// unified: num_envs x layout.size(); out: num_envs x numActions(), the mean action, or a sample of
  /// the Gaussian when `explore`; clipped to [-1, 1]. The input tensor is reallocated only when
  /// num_envs changes.
  void act(const float* unified, int num_envs, bool explore, float* out);

 private:
  CheckpointMeta meta_;
  ActorCritic model_{nullptr};
  std::vector<int> indices_;  ///< into the running layout (not the saved one)
  std::vector<int> outputs_;  ///< per given joint: its column of the network's actions
  int layout_size_;
  int num_envs_;
  torch::Tensor obs_;  ///< preallocated num_envs x obs_dim
  torch::Generator gen_;
};

}  // namespace humanoid_skills::learning
