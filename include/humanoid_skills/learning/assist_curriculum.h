#pragma once
#include <algorithm>
#include <string>

namespace humanoid_skills::learning {

/// A training aid lowered as the policy learns (docs/training.md "Stand-up aids"): training starts
/// with the aid at `start`; whenever `min_episodes` episodes have ended since the last decision, it
/// is lowered by `step` (not below `floor`) if at least `pass_rate` of them passed `milestone` at
/// their end, else kept; with `start_pose` set, only the episodes that started from that start-mix
/// posture count (the evaluation's supine start, say, while the mix also starts kneeling and
/// standing episodes, which pass the milestone on their own). The value is saved in the training state (a resume continues it) and
/// logged in progress.csv. start 0: off. Two aids use it: the assist force (HoST's decay of its
/// pull, the value a fraction of body weight, floor 0) and the strength curriculum (Tao et al.
/// 2022: the torque-limit scale, floor 1).
struct AidCurriculum {
  double start = 0;
  double step = 0.05;
  double floor = 0;
  std::string milestone = "stand";
  double pass_rate = 0.5;
  int min_episodes = 64;
  std::string start_pose;  ///< count only episodes started from this posture of the start mix ("": every episode)
  bool enabled() const { return start > 0; }
  /// The fraction after a window of `episodes` ended episodes of which `passed` passed the milestone.
  double next(double current, int episodes, int passed) const {
    if (episodes <= 0 || static_cast<double>(passed) < pass_rate * episodes || current <= floor + 1e-9) return current;
    const double lowered = current - step;
    return lowered <= floor + 1e-9 ? floor : lowered;  // the floor exactly, not 1e-16 above it
  }
};
using AssistCurriculum = AidCurriculum;

}  // namespace humanoid_skills::learning
