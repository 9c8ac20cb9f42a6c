#pragma once
/// The unified observation from messages: one function shared by policy_node (checkpoint mode) and
/// trainer_node, so what is trained reads exactly what later runs.
#include <humanoid_skills/BatchCommand.h>
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/BatchState.h>

#include <vector>

#include "control/observation_builder.h"

namespace humanoid_skills::ros_bridge {

/// Reused buffers of the previous command, per caller.
struct ObservationScratch {
  std::vector<float> prev_action, prev_torque;
};

/// True when `prev` is the command of step s.step - 1, the one buildUnified reads (a_proc), or
/// when there is none to wait for (step 0). It reaches a node on its own connection and may come
/// after state s and its features: the nodes wait for it (trainer_node, policy_node command_wait).
inline bool hasPreviousCommand(const humanoid_skills::BatchState& s, const humanoid_skills::BatchCommand* prev) {
  return s.step == 0 || (prev && prev->step + 1 == s.step);
}

/// Fills out (N x builder.layout().size()) from state `s`, the features of the same step and the
/// command of step s.step - 1 (`prev` may be null or of another step: zeros then).
void buildUnified(const control::ObservationBuilder& builder, const humanoid_skills::BatchState& s,
                  const humanoid_skills::BatchFeatures& f, const humanoid_skills::BatchCommand* prev,
                  const std::vector<double>& tau_max, ObservationScratch& scratch, float* out);

}  // namespace humanoid_skills::ros_bridge
