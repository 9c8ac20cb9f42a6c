#pragma once
/// The unified observation from messages: one function shared by policy_node (checkpoint mode) and
/// trainer_node, so what is trained reads exactly what later runs.
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/ObservationLayout.h>

#include "humanoid_skills/control/observation_builder.h"

namespace humanoid_skills::ros_bridge {

/// The layout as composer_node latches it on `observation_layout`, and back: the one layout every
/// reader of the unified observation (policy nodes, the trainer) takes from the topic.
humanoid_skills::ObservationLayout layoutToMsg(const control::ObservationLayout& layout);
/// Throws ConfigError when the message's arrays do not fit together or its offsets do not tile.
control::ObservationLayout layoutFromMsg(const humanoid_skills::ObservationLayout& m);

/// Fills out (N x builder.layout().size()) from state `s` and the features of the same step. The
/// previous action a_proc and its torque come from the state itself (applied_action,
/// applied_effort: what the sim applied in the step into `s`), so no other message is awaited.
/// `s` must have passed stateError (state_check.h).
void buildUnified(const control::ObservationBuilder& builder, const humanoid_skills::BatchState& s,
                  const humanoid_skills::BatchFeatures& f, float* out);

}  // namespace humanoid_skills::ros_bridge
