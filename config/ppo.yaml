# PPO constants (SPEC §8; read by learning::PpoConfig::fromYaml). Every key is optional: the value
# here is the default. A scenario (config/scenarios/*.yaml) overrides any of them under trainer.ppo.
num_steps: 32          # rollout length per env per iteration; batch = num_steps x all workers' envs
gamma: 0.99            # discount (SPEC: 0.99)
gae_lambda: 0.95       # GAE lambda (SPEC: 0.95)
update_epochs: 5       # passes over each batch
num_minibatches: 4     # mini-batches per epoch, reshuffled every epoch
clip_coef: 0.2         # policy ratio clip (SPEC: 0.2); also the value-change clip
clip_vloss: true       # clipped value loss (CleanRL's default)
vf_coef: 0.5           # value loss weight
ent_coef: 0.0          # entropy bonus weight
norm_adv: true         # normalise advantages per mini-batch
max_grad_norm: 1.0     # global gradient-norm clip
learning_rate: 3.0e-4  # Adam step size at the start
critic_learning_rate: 0  # > 0: the critic in its own Adam group at this fixed rate (KL-adaptive rate and max_grad_norm then act on the actor alone); 0: one shared group (CleanRL's)
log_std_learning_rate: 0 # > 0: the Gaussian head's log std in its own Adam group at this fixed rate (the KL-adaptive rate then moves the mean network alone); 0: log std moves at the actor's rate
adam_eps: 1.0e-5       # Adam epsilon
desired_kl: 0.01       # KL-adaptive rate: divide by kl_factor when approx KL > 2x this, multiply when < 1/2x; 0 = fixed
kl_factor: 1.5
lr_min: 1.0e-6         # bounds of the adaptive rate (high-dimensional, correlated inputs need small Adam steps)
lr_max: 1.0e-2
init_log_std: -0.5     # initial log std of the Gaussian head (std 0.61 in action units)
overlap_update: false  # true: trainer_node runs the update of iteration k on its own thread while a copy
                       # of the policy from before it collects rollout k+1 (one update of lag; on 2 cores
                       # the update no longer stops the loop). The policy loss is then decoupled PPO:
                       # ratio, clip and KL against the learner at the start of the update, each sample
                       # weighted by pi_prox / pi_behaviour. false: CleanRL's strictly on-policy order
behaviour_weight_max: 2.0  # overlap_update: upper clip of the weight pi_prox / pi_behaviour
