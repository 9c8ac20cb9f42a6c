#pragma once
/// Checkpoints: weights + normaliser (torch archive) and a YAML sidecar (layout, joints, sizes,
/// scenario, seed), each written to a temp file and renamed, so a crash never leaves a half-written
/// checkpoint. Loading refuses a checkpoint whose layout or joints do not fit, naming what differs.
#include <string>
#include <vector>

#include "humanoid_skills/control/observation_layout.h"
#include "humanoid_skills/learning/policy_network.h"

namespace humanoid_skills::learning {

struct CheckpointMeta {
  control::ObservationLayout layout;        ///< the unified layout the policy was trained on
  std::vector<std::string> components;      ///< the components it reads, in order
  std::vector<std::string> joints;          ///< actuated joint names it commands, in order
  PolicyConfig config;
  std::string scenario;
  std::uint64_t seed = 0;
  long iteration = 0;
  /// How its actions become joint commands (control::ActionMode's name; sidecars without it: torque).
  std::string action_mode = "torque";
  /// s, the control step it was trained at: its action changed every control_dt (the sim's dt; the
  /// physics substeps held it). Sidecars without it: 0.005 (SPEC's dt).
  double control_dt = 0.005;
};

/// How many states of a run stepping `sim_dt` one action of `meta` is held for: control_dt / sim_dt,
/// which must be a whole number >= 1 (a policy cannot act faster than it was trained, nor between
/// states). Throws CheckpointError naming `where` and both steps otherwise.
int controlEvery(const CheckpointMeta& meta, double sim_dt, const std::string& where);

/// Throws CheckpointError when the checkpoint was trained in another action mode than the
/// composition would run it in (`expected`, named by `where`): a torque policy's actions are no PD
/// targets, nor the reverse.
void checkActionMode(const CheckpointMeta& meta, const std::string& path, const std::string& expected,
                     const std::string& where);

/// Writes `path` (torch archive) and `path`.yaml (sidecar); throws CheckpointError on an I/O error.
void saveCheckpoint(const std::string& path, ActorCritic& model, const CheckpointMeta& meta);
/// Reads the sidecar only.
CheckpointMeta readCheckpointMeta(const std::string& path);
/// Loads a checkpoint for the given unified layout and joints; throws CheckpointError saying which
/// component or joint differs (and the fix) when they do not fit.
ActorCritic loadCheckpoint(const std::string& path, const control::ObservationLayout& layout,
                           const std::vector<std::string>& joints, CheckpointMeta* meta_out = nullptr);

/// Starts `model` from a checkpoint's weights and normaliser (trainer_node's init_checkpoint: a new
/// run fine-tuned from a model, or a stand-up of one body variant started from another's). The
/// checkpoint must read the components `run` reads of its layout, command its joints, and have its
/// network sizes, action mode and control step; CheckpointError names what differs. Returns the
/// checkpoint's sidecar.
CheckpointMeta initFromCheckpoint(ActorCritic& model, const std::string& path, const CheckpointMeta& run);

}  // namespace humanoid_skills::learning
