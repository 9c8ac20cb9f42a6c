#pragma once
/// The score that picks best.pt: the success rate (then 1e-3 x the mean reward per step) of the
/// episodes that ended in the last few iterations, taken back from the newest iteration until at
/// least `min_episodes` episodes are in it. One iteration's handful of episodes is too noisy a pick
/// (docs/training.md); no score exists until that many episodes have ended.
#include <cstddef>
#include <deque>
#include <limits>

namespace humanoid_skills::learning {

class ScoreWindow {
 public:
  explicit ScoreWindow(int min_episodes, std::size_t max_iterations = 256)
      : min_episodes_(min_episodes < 1 ? 1 : min_episodes), max_iterations_(max_iterations) {}

  /// One iteration: episodes that ended in it, how many of them succeeded, mean reward per step.
  void push(int episodes, int successes, double mean_reward) {
    rows_.push_front({episodes, successes, mean_reward});
    if (rows_.size() > max_iterations_) rows_.pop_back();
  }

  /// -inf while fewer than min_episodes episodes ended in the kept iterations.
  double score() const {
    long episodes = 0, successes = 0;
    double reward = 0;
    std::size_t n = 0;
    for (const Row& r : rows_) {
      episodes += r.episodes;
      successes += r.successes;
      reward += r.mean_reward;
      ++n;
      if (episodes >= min_episodes_) {
        return static_cast<double>(successes) / static_cast<double>(episodes) + 1e-3 * reward / static_cast<double>(n);
      }
    }
    return -std::numeric_limits<double>::infinity();
  }

 private:
  struct Row {
    int episodes, successes;
    double mean_reward;
  };
  long min_episodes_;
  std::size_t max_iterations_;
  std::deque<Row> rows_;
};

}  // namespace humanoid_skills::learning
