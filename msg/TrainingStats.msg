# trainer_node: one row per PPO iteration (also the run's progress.csv)
std_msgs/Header header
string scenario
string run_dir
uint32 iteration                 # iterations completed (continues across a resume)
uint64 env_steps                 # env-steps collected so far, all workers
string[] workers                 # sim worker namespaces merged into each rollout
uint32[] worker_envs             # envs of each worker
uint64[] worker_env_steps        # env-steps collected from each worker
string[] worker_objects          # each worker's object (its feature_description)
uint32[] worker_episodes         # this iteration, per worker: episodes that ended
float32[] worker_success_rate    # of those episodes, per worker (NaN when none ended)
float32 elapsed_s                # training wall time so far
float32 env_steps_per_s          # this iteration: collection + update
float32 loss
float32 policy_loss
float32 value_loss
float32 entropy
float32 approx_kl
float32 clip_fraction
float32 explained_variance
float32 learning_rate
float32 mean_reward              # per env-step, this iteration's rollout
float32 mean_episode_return      # episodes that ended this iteration (NaN when none did)
uint32 episodes                  # episodes that ended this iteration
float32 success_rate             # of those episodes (the scenario's success criterion)
string[] milestone_names
float32[] milestone_pass_rate    # of those episodes: share that passed each milestone
