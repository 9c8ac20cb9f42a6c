#include "humanoid_skills/learning/checkpoint_policy.h"

#include <algorithm>

#include "humanoid_skills/common/errors.h"

namespace humanoid_skills::learning {

CheckpointPolicy::CheckpointPolicy(const std::string& path, const control::ObservationLayout& layout,
                                   const std::vector<std::string>& joints, int num_envs, std::uint64_t seed)
    : layout_size_(layout.size()), num_envs_(num_envs), gen_(at::detail::createCPUGenerator(seed)) {
  // The checkpoint's own joints define its inputs (`:own` components) and outputs; the given joints
  // must be some or all of them.
  const std::vector<std::string> trained = readCheckpointMeta(path).joints;
  for (const auto& j : joints) {
    const auto it = std::find(trained.begin(), trained.end(), j);
    if (it == trained.end()) {
      throw CheckpointError(path + ": the checkpoint does not fit the joints: it commands " +
                            std::to_string(trained.size()) + " joints and '" + j +
                            "' is not one of them (train a policy for these joints, or claim only some of its own)");
    }
    outputs_.push_back(static_cast<int>(it - trained.begin()));
  }
  model_ = loadCheckpoint(path, layout, trained, &meta_);
  model_->eval();
  indices_ = layout.indices(meta_.components, trained);
  if (static_cast<int>(indices_.size()) != meta_.config.obs_dim) {
    throw CheckpointError(path + ": its components give " + std::to_string(indices_.size()) +
                          " inputs but the network takes " + std::to_string(meta_.config.obs_dim));
  }
  obs_ = torch::empty({num_envs, meta_.config.obs_dim});
}

void CheckpointPolicy::act(const float* unified, int num_envs, bool explore, float* out) {
  torch::NoGradGuard ng;
  if (num_envs != num_envs_) {
    num_envs_ = num_envs;
    obs_ = torch::empty({num_envs, meta_.config.obs_dim});
  }
  const int stride = layout_size_;  // the running layout's, which may differ from the saved one
  float* dst = obs_.data_ptr<float>();
  for (int e = 0; e < num_envs_; ++e) {
    control::ObservationLayout::select(unified + static_cast<std::size_t>(e) * stride, indices_,
                                       dst + static_cast<std::size_t>(e) * indices_.size());
  }
  torch::Tensor a = model_->actionMean(obs_);
  if (explore) a = a + torch::exp(model_->log_std) * torch::randn(a.sizes(), gen_);
  a = torch::clamp(a, -1.0, 1.0).contiguous();
  const float* src = a.data_ptr<float>();
  const std::size_t na = static_cast<std::size_t>(meta_.config.act_dim), no = outputs_.size();
  for (int e = 0; e < num_envs_; ++e) {
    for (std::size_t k = 0; k < no; ++k) out[e * no + k] = src[e * na + static_cast<std::size_t>(outputs_[k])];
  }
}

}  // namespace humanoid_skills::learning
