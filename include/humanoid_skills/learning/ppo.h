#pragma once
/// PPO (docs/method.md §8), after CleanRL's ppo_continuous_action: a config with a comment per field, a pure
/// getActionAndValue, GAE as a function checked against a plain loop, the clipped losses as a pure
/// function, and an update of shuffled mini-batches over several epochs with gradient clipping and a
/// KL-adaptive learning rate. Only this library sees torch.
#include <torch/torch.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "humanoid_skills/learning/policy_network.h"

namespace humanoid_skills::learning {

struct PpoConfig {
  int num_steps = 32;            ///< rollout length per env per iteration (batch = num_steps x envs)
  double gamma = 0.99;           ///< discount
  double gae_lambda = 0.95;      ///< GAE lambda
  int update_epochs = 5;         ///< passes over the batch per iteration
  int num_minibatches = 4;       ///< mini-batches per epoch (shuffled each epoch)
  double clip_coef = 0.2;        ///< policy ratio clip
  bool clip_vloss = true;        ///< clip the value change to +-clip_coef around the rollout's value
  double vf_coef = 0.5;          ///< value loss weight
  double ent_coef = 0.0;         ///< entropy bonus weight
  bool norm_adv = true;          ///< normalise advantages per mini-batch
  double max_grad_norm = 1.0;    ///< gradient norm clip (global, or per network with a critic rate)
  double learning_rate = 3e-4;   ///< Adam step size at the start
  double critic_learning_rate = 0;  ///< > 0: the critic in its own Adam group at this fixed rate, the
                                    ///< KL-adaptive rate and max_grad_norm applied to the actor alone;
                                    ///< 0: one group, one rate, one global clip (CleanRL's)
  double log_std_learning_rate = 0;  ///< > 0: the Gaussian head's log std in its own Adam group at this
                                     ///< fixed rate (the KL-adaptive rate then moves the mean network
                                     ///< alone); 0: log std moves with the actor's rate
  double adam_eps = 1e-5;        ///< Adam epsilon
  double desired_kl = 0.01;      ///< KL-adaptive rate: lr / kl_factor when approx KL > 2 x this, x kl_factor below half; 0 = fixed
  double kl_factor = 1.5;        ///< see desired_kl
  double lr_min = 1e-6;          ///< bounds of the adaptive learning rate
  double lr_max = 1e-2;
  double init_log_std = -0.5;    ///< initial log std of the Gaussian head
  bool overlap_update = false;   ///< trainer: update k runs while rollout k+1 is collected by a copy of the
                                 ///< policy from before it (one update of lag); the loss is then the
                                 ///< decoupled one (proximal policy = the one at the start of the update)
  double behaviour_weight_max = 2.0;  ///< overlap_update: clip of the weight pi_prox / pi_behaviour

  /// Reads every key (all optional, defaults above); throws ConfigError naming a bad key.
  static PpoConfig fromYaml(const YAML::Node& node, const std::string& where);
};

/// Sampled (or given) action with its log-probability, the policy entropy and the value.
struct ActionAndValue {
  torch::Tensor action, logprob, entropy, value;
};
/// CleanRL's get_action_and_value: obs B x obs_dim (raw; the model normalises). `action` undefined:
/// sample with `gen`. Log-prob and entropy summed over action dimensions.
ActionAndValue getActionAndValue(ActorCritic& model, const torch::Tensor& obs, const torch::Tensor& action,
                                 torch::Generator* gen);

/// GAE over a rollout. rewards, values, dones: T x N; dones[t] = 1 when obs t starts a new episode
/// (the transition t-1 -> t ended one); next_value, next_done: N for the obs after the rollout.
/// Returns {advantages, returns}, each T x N.
std::pair<torch::Tensor, torch::Tensor> computeGae(const torch::Tensor& rewards, const torch::Tensor& values,
                                                   const torch::Tensor& dones, const torch::Tensor& next_value,
                                                   const torch::Tensor& next_done, double gamma, double lambda);

struct LossTerms {
  torch::Tensor loss, pg_loss, v_loss, entropy_loss, approx_kl, clipfrac;
};
/// The PPO loss of one mini-batch (pure): clipped policy loss on (normalised when cfg.norm_adv)
/// advantages, clipped or plain value loss 0.5 (v - R)^2, entropy bonus; approx KL = mean((r-1) - log r).
/// `weights` (defined: one per sample) multiply the clipped policy term per sample: decoupled PPO,
/// where `oldlogprob` is the proximal policy's and the weight pi_prox / pi_behaviour corrects for the
/// policy that collected the sample.
LossTerms ppoLoss(const torch::Tensor& newlogprob, const torch::Tensor& oldlogprob, const torch::Tensor& entropy,
                  const torch::Tensor& newvalue, const torch::Tensor& oldvalue, const torch::Tensor& returns,
                  const torch::Tensor& advantages, const PpoConfig& cfg, const torch::Tensor& weights = {});

/// One rollout: T x N of everything, preallocated.
struct RolloutBuffer {
  RolloutBuffer(int steps, int envs, int obs_dim, int act_dim);
  int steps, envs;
  torch::Tensor obs, actions, logprobs, rewards, dones, values;  ///< T x N (x dim)
};

struct UpdateStats {
  double loss = 0, pg_loss = 0, v_loss = 0, entropy = 0, approx_kl = 0, clipfrac = 0, explained_variance = 0,
         learning_rate = 0;
  double rollout_logprob_error = 0;  ///< max |log-prob - stored| on the first mini-batch, before any step (~0);
                                     ///< with overlap_update: over the batch, the lag of the behaviour policy
  double update_s = 0;               ///< wall time of the update (s)
};

/// The learner: model + Adam + the adaptive rate + its own generator (mini-batch order, sampling).
class Ppo {
 public:
  Ppo(ActorCritic model, const PpoConfig& cfg, std::uint64_t seed);
  ActorCritic& model() { return model_; }
  std::size_t adamGroups() const { return optimizer_.param_groups().size(); }  ///< 1 to 3 (see PpoConfig)
  const PpoConfig& config() const { return cfg_; }
  torch::Generator& generator() { return gen_; }
  double learningRate() const { return lr_; }
  /// A run that starts from trained weights (trainer init_checkpoint): with the KL-adaptive rate
  /// (desired_kl > 0) the rate starts at lr_min instead of learning_rate, and the rule raises it by
  /// kl_factor per mini-batch while the KL stays below half its target. At a fresh run's
  /// learning_rate (3e-4) the first update of a stand-up policy warm-started from a run that had
  /// settled near 1e-6 reached a KL of 14 with 0.93 of the ratios clipped. A fixed rate is left alone.
  void warmStart();
  /// One PPO update from a full rollout and the value of the obs after it. Updates the observation
  /// normaliser with the rollout's obs afterwards (so old and new log-probs of one update agree).
  /// With overlap_update the rollout may come from an earlier policy: the ratio and KL are taken
  /// against this learner's log-probs at the start of the update, and each sample's policy term is
  /// weighted by min(behaviour_weight_max, pi_prox / pi_behaviour). Touches only this learner: it
  /// may run on another thread while a copy of the model acts.
  UpdateStats update(const RolloutBuffer& rollout, const torch::Tensor& next_value, const torch::Tensor& next_done);

  /// Optimiser state, learning rate and generator state into / out of an archive (resume).
  void saveState(torch::serialize::OutputArchive& a) const;
  void loadState(torch::serialize::InputArchive& a);

 private:
  ActorCritic model_;
  PpoConfig cfg_;
  torch::optim::Adam optimizer_;  ///< group 0: actor + log_std (+ critic when it shares the rate); group 1: critic
  double lr_;
  torch::Generator gen_;
};

}  // namespace humanoid_skills::learning
