#pragma once
/// The training loop over a VecEnv, in CleanRL's shape: collect num_steps ticks of every env into a
/// RolloutBuffer, bootstrap from the value of the observation after them, update, log a row of
/// progress.csv, checkpoint (RunDirectory), and stop on the budget or a signal. ROS-free: trainer_node
/// drives it over topics (TopicVecEnv), the unit tests over a fake env.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "humanoid_skills/learning/assist_curriculum.h"
#include "humanoid_skills/learning/checkpoint.h"
#include "humanoid_skills/learning/episode_stats.h"
#include "humanoid_skills/learning/ppo.h"
#include "humanoid_skills/learning/training_state.h"
#include "humanoid_skills/learning/vec_env.h"

namespace humanoid_skills::learning {

/// One rollout of `buf.steps` ticks from `next` (the current tick: its obs and done start the
/// rollout), CleanRL's inner loop: obs[t], dones[t] = next; act with `policy` (sampling with
/// `gen`); next = env.step(action); rewards[t] = next.reward (the reward of the transition t ->
/// t + 1, 0 where next.done); stats.add(next). Returns false when the env stopped (buf partial).
/// `reward_sum` accumulates the rollout's rewards, `t_infer` the seconds spent in the policy.
bool collectRollout(VecEnv& env, ActorCritic& policy, torch::Generator* gen, RolloutBuffer& buf, EnvTick& next,
                    EpisodeStats& stats, double& reward_sum, double& t_infer);

/// One iteration's figures, as progress.csv and TrainingStats carry them.
struct IterationReport {
  long iteration = 0;
  std::int64_t env_steps = 0;
  double elapsed_s = 0, env_steps_per_s = 0, mean_reward = 0, eta_min = 0;
  double t_wait = 0, t_obs = 0, t_infer = 0, t_update = 0;  ///< s in this iteration
  double assist = 0;   ///< the assist fraction of this iteration's rollout (0: off)
  double strength = 0; ///< the torque-limit scale of this iteration's rollout (0: no strength curriculum)
  double calm = 0;     ///< the share of the randomization withheld in this iteration's rollout (0: none)
  EpisodeTotals episodes;
  UpdateStats update;
};

struct TrainLoopConfig {
  std::string scenario;                 ///< for the console line
  int checkpoint_every = 10;            ///< iterations between rotating checkpoints + state.pt
  int best_min_episodes = 128;          ///< episodes behind the best.pt score (ScoreWindow)
  double budget_minutes = 0;            ///< 0: none
  long max_iterations = 0;              ///< 0: none
  int torch_threads = 2;
  std::uint64_t seed = 1;
  AssistCurriculum assist;
  AidCurriculum strength;               ///< the strength curriculum: the sim's torque-limit scale (floor 1)
  AidCurriculum calm;                   ///< the calm curriculum: the share of the sim's domain randomization withheld (floor 0)
};

class TrainLoop {
 public:
  /// `rundir` receives progress.csv and the checkpoints; `counters` are those restored by a resume
  /// (a resumed progress.csv is cut back to counters.iteration).
  TrainLoop(Ppo& ppo, RunDirectory& rundir, CheckpointMeta meta, TrainCounters counters, TrainLoopConfig cfg,
            SuccessRule success);
  /// Runs until the budget is spent, `stop` is set or the env stops; saves the run before returning,
  /// and before rethrowing an exception from the env or the update (the last finished iteration).
  /// `on_iteration` (optional) sees every iteration's report (trainer_node publishes it).
  void run(VecEnv& env, const std::atomic<bool>& stop, const std::function<void(const IterationReport&)>& on_iteration = {});
  const TrainCounters& counters() const { return counters_; }

 private:
  /// progress.csv's columns; `starts`: the start mix's postures (a count and success rate each).
  std::string csvHeader(const std::vector<EnvGroup>& groups, const std::vector<std::string>& milestones,
                        const std::vector<std::string>& starts) const;
  void writeCsvRow(const IterationReport& r, const std::vector<EnvGroup>& groups, const std::vector<std::string>& milestones,
                   const std::vector<std::string>& starts);
  void save(bool full, double score, bool final);
  void iterate(VecEnv& env, const std::atomic<bool>& stop, const std::function<void(const IterationReport&)>& on_iteration);

  Ppo& ppo_;
  RunDirectory& rundir_;
  CheckpointMeta meta_;
  TrainCounters counters_;
  VecEnv* env_ = nullptr;  ///< the env being trained on (a full save asks it for its start states); null: do not ask
  TrainLoopConfig cfg_;
  SuccessRule success_;
};

}  // namespace humanoid_skills::learning
