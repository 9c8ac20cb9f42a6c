#pragma once
/// trainer_node's configuration: one struct whose initialisers are the defaults, read from the
/// node's private params (the scenario's `trainer:` section written over the launch file's) by one
/// fromYaml that refuses unknown keys.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "humanoid_skills/learning/assist_curriculum.h"
#include "humanoid_skills/learning/ppo.h"

namespace humanoid_skills::learning {

struct TrainerConfig {
  std::string mode = "train";                    ///< train | evaluate
  std::string policy;                            ///< the composer policy it trains (required)
  std::vector<std::string> workers = {"sim"};    ///< sim worker namespaces merged into one rollout
  std::vector<std::string> observation;          ///< components (empty: the whole layout)
  std::vector<std::string> worker_objects;       ///< train: each worker's object, in order (empty: any)
  std::vector<std::string> success = {"grasp_success"};  ///< milestones (and/or grasp_success) of a success
  int episode_length = 3000;                     ///< steps, for the `progress` observation
  int checkpoint_every = 10;                     ///< iterations between checkpoints + state.pt
  int keep_last = 3;                             ///< rotating checkpoints kept
  int best_min_episodes = 128;                   ///< episodes behind the best.pt score
  int eval_episodes = 64;                        ///< evaluate: episodes
  std::string walk_gate = "stand";               ///< evaluate: the milestone a walk is measured under
  double walk_distance = 1.0;                    ///< evaluate: m along the heading (while walk_gate passes) that make a walk
  AssistCurriculum assist;                       ///< assist: {start, step, floor, milestone, pass_rate, min_episodes}
  AidCurriculum strength;                        ///< strength: the same keys; the torque-limit scale (floor 1)
  AidCurriculum calm;                            ///< calm: the same keys; the share of the randomization withheld (floor 0)
  int torch_threads = 2;
  std::uint64_t seed = 1;
  double wait_timeout = 30.0;                    ///< s without a tick before a warning (and for the descriptions)
  double budget_minutes = 0;                     ///< 0: none (budget: {minutes})
  long max_iterations = 0;                       ///< 0: none (budget: {iterations})
  std::vector<int> hidden = {1600, 800, 400, 200};  ///< network: {hidden}
  PpoConfig ppo;                                 ///< ppo_config file with the `ppo:` map over it
  std::string resume;                            ///< run directory to continue
  std::string init_checkpoint;                   ///< a new run starts from this checkpoint's weights (not with resume)
  std::string checkpoint;                        ///< evaluate: the checkpoint file
  std::string output_dir = "output/runs";        ///< where run directories are made
  std::string run_dir;                           ///< this run's directory (empty: output_dir/<scenario>_<stamp>)
  std::string scenario = "unnamed";

  /// `p`: the private params as a map; `ppo_defaults`: the ppo_config file's map (the `ppo:` entries
  /// go over it); `root`: the package root relative paths are taken from. Resolves run_dir (a new
  /// one, or resume's) and checks that it does not hold another run. Throws ConfigError naming the
  /// key (unknown keys included, with the nearest known one).
  static TrainerConfig fromYaml(const YAML::Node& p, const YAML::Node& ppo_defaults, const std::string& root,
                                const std::string& where, const std::string& stamp);
};

}  // namespace humanoid_skills::learning
