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

/// Fills out (N x builder.layout().size()) from state `s`, the features of the same step and the
/// command of step s.step - 1 (`prev` may be null or of another step: zeros then).
void buildUnified(const control::ObservationBuilder& builder, const humanoid_skills::BatchState& s,
                  const humanoid_skills::BatchFeatures& f, const humanoid_skills::BatchCommand* prev,
                  const std::vector<double>& tau_max, ObservationScratch& scratch, float* out);

}  // namespace humanoid_skills::ros_bridge
