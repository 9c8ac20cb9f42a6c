#include "humanoid_skills/learning/ppo.h"

#include <chrono>
#include <cmath>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/yaml_util.h"

namespace humanoid_skills::learning {

PpoConfig PpoConfig::fromYaml(const YAML::Node& n, const std::string& where) {
  PpoConfig c;
  checkKnownKeys(n,
                 {"num_steps", "gamma", "gae_lambda", "update_epochs", "num_minibatches", "clip_coef", "clip_vloss",
                  "vf_coef", "ent_coef", "norm_adv", "max_grad_norm", "learning_rate", "critic_learning_rate",
                  "log_std_learning_rate", "adam_eps", "desired_kl", "kl_factor", "lr_min", "lr_max", "init_log_std",
                  "overlap_update", "behaviour_weight_max"},
                 where);
  auto num = [&](const char* key, double& v, double lo, double hi) {
    v = yamlGetOr<double>(n, key, v, where);
    if (!(v >= lo && v <= hi)) {
      throw ConfigError(where + "." + key + ": " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
                        std::to_string(hi) + "]");
    }
  };
  auto integer = [&](const char* key, int& v, int lo) {
    v = yamlGetOr<int>(n, key, v, where);
    if (v < lo) throw ConfigError(where + "." + key + ": must be >= " + std::to_string(lo));
  };
  integer("num_steps", c.num_steps, 1);
  num("gamma", c.gamma, 0, 1);
  num("gae_lambda", c.gae_lambda, 0, 1);
  integer("update_epochs", c.update_epochs, 1);
  integer("num_minibatches", c.num_minibatches, 1);
  num("clip_coef", c.clip_coef, 0, 10);
  c.clip_vloss = yamlGetOr<bool>(n, "clip_vloss", c.clip_vloss, where);
  num("vf_coef", c.vf_coef, 0, 1e3);
  num("ent_coef", c.ent_coef, 0, 1e3);
  c.norm_adv = yamlGetOr<bool>(n, "norm_adv", c.norm_adv, where);
  num("max_grad_norm", c.max_grad_norm, 0, 1e6);
  num("learning_rate", c.learning_rate, 1e-9, 1);
  num("critic_learning_rate", c.critic_learning_rate, 0, 1);
  num("log_std_learning_rate", c.log_std_learning_rate, 0, 1);
  num("adam_eps", c.adam_eps, 0, 1);
  num("desired_kl", c.desired_kl, 0, 10);
  num("kl_factor", c.kl_factor, 1, 100);
  num("lr_min", c.lr_min, 0, 1);
  num("lr_max", c.lr_max, c.lr_min, 1);
  num("init_log_std", c.init_log_std, -20, 5);
  c.overlap_update = yamlGetOr<bool>(n, "overlap_update", c.overlap_update, where);
  num("behaviour_weight_max", c.behaviour_weight_max, 1, 100);
  return c;
}

ActionAndValue getActionAndValue(ActorCritic& model, const torch::Tensor& obs, const torch::Tensor& action,
                                 torch::Generator* gen) {
  const torch::Tensor x = model->normalizer->forward(obs);
  const torch::Tensor mean = model->actor->forward(x);
  const torch::Tensor log_std = model->log_std.expand_as(mean);
  const torch::Tensor std = torch::exp(log_std);
  ActionAndValue r;
  r.action = action.defined() ? action : (mean + std * torch::randn(mean.sizes(), *gen)).detach();
  const double half_log_2pi = 0.5 * std::log(2.0 * M_PI);
  r.logprob = (-(r.action - mean).pow(2) / (2.0 * std.pow(2)) - log_std - half_log_2pi).sum(-1);
  r.entropy = (0.5 + half_log_2pi + log_std).sum(-1);
  r.value = model->critic->forward(x).squeeze(-1);
  return r;
}

std::pair<torch::Tensor, torch::Tensor> computeGae(const torch::Tensor& rewards, const torch::Tensor& values,
                                                   const torch::Tensor& dones, const torch::Tensor& next_value,
                                                   const torch::Tensor& next_done, double gamma, double lambda) {
  torch::NoGradGuard ng;
  const int64_t T = rewards.size(0);
  torch::Tensor adv = torch::zeros_like(rewards);
  torch::Tensor last = torch::zeros_like(next_value);
  for (int64_t t = T - 1; t >= 0; --t) {
    const torch::Tensor nonterminal = t == T - 1 ? 1.0 - next_done : 1.0 - dones[t + 1];
    const torch::Tensor next_v = t == T - 1 ? next_value : values[t + 1];
    const torch::Tensor delta = rewards[t] + gamma * next_v * nonterminal - values[t];
    last = delta + gamma * lambda * nonterminal * last;
    adv[t] = last;
  }
  return {adv, adv + values};
}

LossTerms ppoLoss(const torch::Tensor& newlogprob, const torch::Tensor& oldlogprob, const torch::Tensor& entropy,
                  const torch::Tensor& newvalue, const torch::Tensor& oldvalue, const torch::Tensor& returns,
                  const torch::Tensor& advantages, const PpoConfig& cfg, const torch::Tensor& weights) {
  LossTerms l;
  const torch::Tensor logratio = newlogprob - oldlogprob;
  const torch::Tensor ratio = logratio.exp();
  {
    torch::NoGradGuard ng;
    l.approx_kl = ((ratio - 1) - logratio).mean();
    l.clipfrac = ((ratio - 1.0).abs() > cfg.clip_coef).to(torch::kFloat).mean();
  }
  torch::Tensor adv = advantages;
  if (cfg.norm_adv && adv.numel() > 1) adv = (adv - adv.mean()) / (adv.std() + 1e-8);
  const torch::Tensor pg1 = -adv * ratio;
  const torch::Tensor pg2 = -adv * torch::clamp(ratio, 1 - cfg.clip_coef, 1 + cfg.clip_coef);
  l.pg_loss = weights.defined() ? (weights * torch::max(pg1, pg2)).mean() : torch::max(pg1, pg2).mean();
  if (cfg.clip_vloss) {
    const torch::Tensor unclipped = (newvalue - returns).pow(2);
    const torch::Tensor clipped_v = oldvalue + torch::clamp(newvalue - oldvalue, -cfg.clip_coef, cfg.clip_coef);
    const torch::Tensor clipped = (clipped_v - returns).pow(2);
    l.v_loss = 0.5 * torch::max(unclipped, clipped).mean();
  } else {
    l.v_loss = 0.5 * (newvalue - returns).pow(2).mean();
  }
  l.entropy_loss = entropy.mean();
  l.loss = l.pg_loss - cfg.ent_coef * l.entropy_loss + cfg.vf_coef * l.v_loss;
  return l;
}

RolloutBuffer::RolloutBuffer(int t, int n, int obs_dim, int act_dim) : steps(t), envs(n) {
  obs = torch::zeros({t, n, obs_dim});
  actions = torch::zeros({t, n, act_dim});
  logprobs = torch::zeros({t, n});
  rewards = torch::zeros({t, n});
  dones = torch::zeros({t, n});
  values = torch::zeros({t, n});
}

namespace {
/// The Adam groups of a learner. Group 0 always holds the actor's mean network and takes the
/// KL-adaptive rate. The critic joins it, or with critic_learning_rate > 0 sits in its own group at
/// that fixed rate; log_std joins the actor, or with log_std_learning_rate > 0 sits in its own group
/// (last) at that fixed rate.
torch::optim::AdamOptions adamOptions(const PpoConfig& cfg, double lr) { return torch::optim::AdamOptions(lr).eps(cfg.adam_eps); }

/// The rate of group 0 (the actor's, which the KL-adaptive rule drives).
void setActorRate(torch::optim::Adam& opt, double lr) {
  static_cast<torch::optim::AdamOptions&>(opt.param_groups()[0].options()).lr(lr);
}

std::vector<torch::optim::OptimizerParamGroup> paramGroups(ActorCritic& m, const PpoConfig& cfg) {
  auto adam = [&](double lr) { return std::make_unique<torch::optim::AdamOptions>(adamOptions(cfg, lr)); };
  const bool critic_apart = cfg.critic_learning_rate > 0, log_std_apart = cfg.log_std_learning_rate > 0;
  // Each layout keeps the parameter order of the runs written before it, so their optimiser state
  // still loads: m->parameters() (log_std first) for one group, actor then log_std with the critic apart.
  std::vector<torch::Tensor> first = m->actor->parameters();
  if (!critic_apart && !log_std_apart) first = m->parameters();
  if (critic_apart && !log_std_apart) first.push_back(m->log_std);
  if (!critic_apart && log_std_apart) {
    const std::vector<torch::Tensor> c = m->critic->parameters();
    first.insert(first.end(), c.begin(), c.end());
  }
  std::vector<torch::optim::OptimizerParamGroup> g;
  g.emplace_back(first, adam(cfg.learning_rate));
  if (critic_apart) g.emplace_back(m->critic->parameters(), adam(cfg.critic_learning_rate));
  if (log_std_apart) g.emplace_back(std::vector<torch::Tensor>{m->log_std}, adam(cfg.log_std_learning_rate));
  return g;
}
}  // namespace

Ppo::Ppo(ActorCritic model, const PpoConfig& cfg, std::uint64_t seed)
    : model_(std::move(model)),
      cfg_(cfg),
      optimizer_(paramGroups(model_, cfg), adamOptions(cfg, cfg.learning_rate)),
      lr_(cfg.learning_rate),
      gen_(at::detail::createCPUGenerator(seed)) {}

UpdateStats Ppo::update(const RolloutBuffer& r, const torch::Tensor& next_value, const torch::Tensor& next_done) {
  auto [adv, ret] = computeGae(r.rewards, r.values, r.dones, next_value, next_done, cfg_.gamma, cfg_.gae_lambda);
  const int64_t B = static_cast<int64_t>(r.steps) * r.envs;
  const torch::Tensor b_obs = r.obs.reshape({B, -1}), b_act = r.actions.reshape({B, -1});
  const torch::Tensor b_logp = r.logprobs.reshape({B}), b_adv = adv.reshape({B}), b_ret = ret.reshape({B}),
                      b_val = r.values.reshape({B});
  const int64_t mb = std::max<int64_t>(1, B / cfg_.num_minibatches);
  const auto t0 = std::chrono::steady_clock::now();
  model_->train();
  UpdateStats s;
  // Overlapped: the proximal log-probs (this learner, before any step) and the behaviour weights.
  torch::Tensor prox_logp, weights;
  if (cfg_.overlap_update) {
    torch::NoGradGuard ng;
    prox_logp = getActionAndValue(model_, b_obs, b_act, nullptr).logprob;
    weights = (prox_logp - b_logp).exp().clamp_max(cfg_.behaviour_weight_max);
    s.rollout_logprob_error = (prox_logp - b_logp).abs().max().item<double>();
  }
  int count = 0;
  for (int epoch = 0; epoch < cfg_.update_epochs; ++epoch) {
    const torch::Tensor perm = torch::randperm(B, gen_, torch::kLong);
    for (int64_t start = 0; start + mb <= B; start += mb) {
      const torch::Tensor idx = perm.slice(0, start, start + mb);
      ActionAndValue av = getActionAndValue(model_, b_obs.index_select(0, idx), b_act.index_select(0, idx), nullptr);
      const torch::Tensor old_logp = (prox_logp.defined() ? prox_logp : b_logp).index_select(0, idx);
      if (count == 0 && !prox_logp.defined()) {  // the network has not stepped yet: its log-probs must be the stored ones
        torch::NoGradGuard ng;
        s.rollout_logprob_error = (av.logprob - old_logp).abs().max().item<double>();
      }
      LossTerms l = ppoLoss(av.logprob, old_logp, av.entropy, av.value, b_val.index_select(0, idx),
                            b_ret.index_select(0, idx), b_adv.index_select(0, idx), cfg_,
                            weights.defined() ? weights.index_select(0, idx) : torch::Tensor());
      optimizer_.zero_grad();
      l.loss.backward();
      if (cfg_.max_grad_norm > 0) {  // per group: one global clip, or actor and critic apart
        for (auto& g : optimizer_.param_groups()) torch::nn::utils::clip_grad_norm_(g.params(), cfg_.max_grad_norm);
      }
      optimizer_.step();
      const double kl = l.approx_kl.item<double>();
      if (cfg_.desired_kl > 0) {  // KL-adaptive step size (per mini-batch)
        if (kl > 2.0 * cfg_.desired_kl) lr_ = std::max(cfg_.lr_min, lr_ / cfg_.kl_factor);
        else if (kl < 0.5 * cfg_.desired_kl) lr_ = std::min(cfg_.lr_max, lr_ * cfg_.kl_factor);
        setActorRate(optimizer_, lr_);
      }
      s.loss += l.loss.item<double>();
      s.pg_loss += l.pg_loss.item<double>();
      s.v_loss += l.v_loss.item<double>();
      s.entropy += l.entropy_loss.item<double>();
      s.approx_kl += kl;
      s.clipfrac += l.clipfrac.item<double>();
      ++count;
    }
  }
  if (count > 0) {
    s.loss /= count;
    s.pg_loss /= count;
    s.v_loss /= count;
    s.entropy /= count;
    s.approx_kl /= count;
    s.clipfrac /= count;
  }
  const double var_y = b_ret.var().item<double>();
  s.explained_variance = var_y == 0 ? std::nan("") : 1.0 - (b_ret - b_val).var().item<double>() / var_y;
  s.learning_rate = lr_;
  model_->normalizer->update(b_obs);
  model_->eval();
  s.update_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

void Ppo::warmStart() {
  if (cfg_.desired_kl <= 0) return;
  lr_ = cfg_.lr_min;
  setActorRate(optimizer_, lr_);
}

void Ppo::saveState(torch::serialize::OutputArchive& a) const {
  torch::serialize::OutputArchive opt;
  optimizer_.save(opt);
  a.write("optimizer", opt);
  a.write("learning_rate", torch::full({1}, lr_, torch::kDouble));
  a.write("generator", gen_.get_state());
}

void Ppo::loadState(torch::serialize::InputArchive& a) {
  torch::serialize::InputArchive opt;
  a.read("optimizer", opt);
  try {
    optimizer_.load(opt);
  } catch (const std::exception& e) {  // libtorch refuses another number of parameter groups
    const std::string what = e.what();
    throw CheckpointError("cannot restore the optimiser (" + what.substr(0, what.find('\n')) +
                          "); if trainer.ppo.critic_learning_rate or log_std_learning_rate differs from the run's "
                          "(each > 0 adds an Adam group), resume with the run's values");
  }
  torch::Tensor lr, g;
  a.read("learning_rate", lr);
  lr_ = lr.item<double>();
  setActorRate(optimizer_, lr_);
  a.read("generator", g);
  gen_.set_state(g);
}

}  // namespace humanoid_skills::learning
