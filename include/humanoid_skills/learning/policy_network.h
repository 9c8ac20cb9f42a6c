#pragma once
/// The policy of docs/method.md §8 (libtorch): actor MLP (1600-800-400-200, ELU) with a Gaussian head and a
/// learned state-independent log-std, a separate value MLP of the same shape, and a running
/// observation normaliser saved with it.
#include <torch/torch.h>

#include <vector>

namespace humanoid_skills::learning {

struct PolicyConfig {
  int obs_dim = 0;
  int act_dim = 0;
  std::vector<int> hidden = {1600, 800, 400, 200};
  double init_log_std = 0.0;
};

/// Running mean and variance of the observations (Welford / parallel update), clipped output.
struct ObsNormalizerImpl : torch::nn::Module {
  explicit ObsNormalizerImpl(int dim, double clip = 5.0);
  void update(const torch::Tensor& batch);  ///< batch: B x dim
  torch::Tensor forward(const torch::Tensor& obs) const;
  torch::Tensor mean, var, count;
  double clip;
};
TORCH_MODULE(ObsNormalizer);

struct ActorCriticImpl : torch::nn::Module {
  explicit ActorCriticImpl(const PolicyConfig& config);
  /// Mean action of normalized observations.
  torch::Tensor actionMean(const torch::Tensor& obs) { return actor->forward(normalizer->forward(obs)); }
  torch::Tensor value(const torch::Tensor& obs) { return critic->forward(normalizer->forward(obs)).squeeze(-1); }
  PolicyConfig config;
  torch::nn::Sequential actor{nullptr}, critic{nullptr};
  torch::Tensor log_std;
  ObsNormalizer normalizer{nullptr};
};
TORCH_MODULE(ActorCritic);

/// Copies every parameter and buffer (normaliser included) of `src` into `dst`, which must have
/// the same config: the acting copy of an overlapped update.
void copyActorCritic(ActorCritic& dst, const ActorCritic& src);

}  // namespace humanoid_skills::learning
