#pragma once
#include <algorithm>
#include <string>

namespace humanoid_skills::learning {

/// The assist curriculum (HoST's decay of its pulling force, docs/training.md "Stand-up aids"):
/// training starts with the sim's assist at `start` x body weight; whenever `min_episodes` episodes
/// have ended since the last decision, the fraction is lowered by `step` (not below `floor`) if at
/// least `pass_rate` of them passed `milestone`, else kept. The fraction is saved in the training
/// state (a resume continues it) and logged in progress.csv (`assist`). start 0: off.
struct AssistCurriculum {
  double start = 0;
  double step = 0.05;
  double floor = 0;
  std::string milestone = "stand";
  double pass_rate = 0.5;
  int min_episodes = 64;
  bool enabled() const { return start > 0; }
  /// The fraction after a window of `episodes` ended episodes of which `passed` passed the milestone.
  double next(double current, int episodes, int passed) const {
    if (episodes <= 0 || static_cast<double>(passed) < pass_rate * episodes || current <= floor + 1e-9) return current;
    return std::max(floor, current - step);
  }
};

}  // namespace humanoid_skills::learning
