#pragma once
/// What a training run keeps on disk so it can resume: the run directory's rotating policy
/// checkpoints (loadable by policy_node), the best one, and `state.pt` (weights, normaliser,
/// optimiser, adaptive learning rate, generator state and the counters), every file written
/// atomically. A resumed run continues the curve: same iteration counter, same RNG stream.
#include <cstdint>
#include <limits>
#include <string>

#include "humanoid_skills/learning/checkpoint.h"
#include "humanoid_skills/learning/ppo.h"
#include "humanoid_skills/learning/vec_env.h"

namespace humanoid_skills::learning {

struct TrainCounters {
  long iteration = 0;             ///< iterations completed
  std::int64_t env_steps = 0;     ///< env-steps collected
  double elapsed_s = 0;           ///< training wall time so far (s)
  double best_score = -std::numeric_limits<double>::infinity();  ///< of the best checkpoint
  double assist = -1;             ///< the assist curriculum's fraction (-1: none saved)
  double strength = -1;           ///< the strength curriculum's torque scale (-1: none saved)
  /// The start and milestone (index in the reward graph) each aid's saved value was reached under
  /// (-1: unknown, states saved before these). A resumed stage whose aid has another start or
  /// milestone starts that aid again (AidSchedule).
  double assist_start = -1, assist_milestone = -1;
  double strength_start = -1, strength_milestone = -1;
  double calm = -1;               ///< the calm curriculum's share of the randomization withheld (-1: none saved)
  double calm_start = -1, calm_milestone = -1;
  /// The envs' `own` start states at the save (VecEnv::startStates; empty: none kept, or a state
  /// saved before they were).
  StartStates start_states;
};

void saveTrainingState(const std::string& path, Ppo& ppo, const TrainCounters& c);
/// Restores into `ppo` (whose network must have the saved sizes); throws CheckpointError naming the
/// file and what does not fit.
TrainCounters loadTrainingState(const std::string& path, Ppo& ppo);

class RunDirectory {
 public:
  /// keep_last: policy checkpoints kept under checkpoints/ (older ones are removed).
  RunDirectory(std::string dir, int keep_last);
  const std::string& dir() const { return dir_; }
  std::string statePath() const { return dir_ + "/state.pt"; }
  std::string bestPath() const { return dir_ + "/best.pt"; }
  std::string iterationPath(long iteration) const;
  bool hasState() const;
  /// Writes checkpoints/iter_<n>.pt (+ sidecar), best.pt when `best`, then state.pt; prunes.
  void save(Ppo& ppo, const CheckpointMeta& meta, const TrainCounters& c, bool best);

 private:
  std::string dir_;
  int keep_last_;
};

}  // namespace humanoid_skills::learning
