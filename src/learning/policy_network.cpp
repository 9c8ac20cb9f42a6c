#include "humanoid_skills/learning/policy_network.h"

#include "humanoid_skills/common/errors.h"

namespace humanoid_skills::learning {
namespace {
torch::nn::Sequential mlp(int in, const std::vector<int>& hidden, int out) {
  torch::nn::Sequential s;
  int prev = in;
  for (int h : hidden) {
    s->push_back(torch::nn::Linear(prev, h));
    s->push_back(torch::nn::ELU());
    prev = h;
  }
  s->push_back(torch::nn::Linear(prev, out));
  return s;
}
}  // namespace

ObsNormalizerImpl::ObsNormalizerImpl(int dim, double c) : clip(c) {
  mean = register_buffer("mean", torch::zeros({dim}));
  var = register_buffer("var", torch::ones({dim}));
  count = register_buffer("count", torch::full({1}, 1e-4));
}

void ObsNormalizerImpl::update(const torch::Tensor& x) {
  torch::NoGradGuard ng;
  const auto bm = x.mean(0), bv = x.var(0, /*unbiased=*/false);
  const double bc = static_cast<double>(x.size(0));
  const auto total = count + bc;
  const auto delta = bm - mean;
  const auto new_mean = mean + delta * bc / total;
  const auto m2 = var * count + bv * bc + delta.pow(2) * count * bc / total;
  mean.copy_(new_mean);
  var.copy_(m2 / total);
  count.copy_(total);
}

torch::Tensor ObsNormalizerImpl::forward(const torch::Tensor& obs) const {
  return torch::clamp((obs - mean) / torch::sqrt(var + 1e-8), -clip, clip);
}

ActorCriticImpl::ActorCriticImpl(const PolicyConfig& c) : config(c) {
  if (c.obs_dim < 1 || c.act_dim < 1) throw ConfigError("policy network: obs_dim and act_dim must be >= 1");
  actor = register_module("actor", mlp(c.obs_dim, c.hidden, c.act_dim));
  {  // CleanRL's layer_init(std=0.01) of the mean head: the first actions are ~0, not saturated.
    torch::NoGradGuard ng;
    auto last = actor->ptr(actor->size() - 1)->as<torch::nn::Linear>();
    last->weight.mul_(0.01);
    last->bias.zero_();
  }
  critic = register_module("critic", mlp(c.obs_dim, c.hidden, 1));
  log_std = register_parameter("log_std", torch::full({c.act_dim}, c.init_log_std));
  normalizer = register_module("normalizer", ObsNormalizer(c.obs_dim));
}

void copyActorCritic(ActorCritic& dst, const ActorCritic& src) {
  torch::NoGradGuard ng;
  const auto dp = dst->parameters(), sp = src->parameters();
  const auto db = dst->buffers(), sb = src->buffers();
  if (dp.size() != sp.size() || db.size() != sb.size()) {
    throw ConfigError("copyActorCritic: the two networks have different layouts");
  }
  for (std::size_t i = 0; i < dp.size(); ++i) dp[i].copy_(sp[i]);
  for (std::size_t i = 0; i < db.size(); ++i) db[i].copy_(sb[i]);
}

}  // namespace humanoid_skills::learning
