#pragma once
/// Joint ownership, the way ros_control's controller_manager treats controllers and resources:
/// policies claim actuated joints; a pure check finds conflicts; a switch (start/stop lists,
/// STRICT or BEST_EFFORT) is validated as a whole first and applied only at a step boundary, all or
/// nothing; no joint is ever left without an owner.
#include <string>
#include <vector>

namespace humanoid_skills::control {

/// How a policy's actions in [-1, 1] become joint commands (docs/control.md "Action modes").
/// torque: a x tau_max (SPEC). pd_target: a PD target q* = q + pd_scale x a; pd_range: q* = the
/// joint range's middle + a x half its range; pd_pose: q* = the neutral pose (0 rad, the standing
/// body, clamped into the range) + a x the span from it to the limit a points at (a = +-1 is a
/// limit, a = 0 the neutral angle); all turned into torque by the sim every physics step
/// (clamp(kp (q* - q) - kd qd, +-tau_max), gains from the robot YAML's `pd:`).
enum class ActionMode { Torque, PdTarget, PdRange, PdPose };
std::string actionModeName(ActionMode mode);
/// Throws ConfigError for an unknown name, listing the known ones.
ActionMode actionModeFromName(const std::string& name, const std::string& where);

struct PolicyClaim {
  std::string name;
  std::vector<int> joints;  ///< actuated-joint slots this policy commands
  ActionMode mode = ActionMode::Torque;
};

enum class Strictness { Strict, BestEffort };

struct SwitchRequest {
  std::vector<std::string> start, stop;
  Strictness strictness = Strictness::Strict;
};

/// The outcome of validating a switch against a set of active policies.
struct SwitchPlan {
  bool ok = false;                  ///< false: nothing will change
  std::string message;              ///< why parts were refused (empty when all is fine)
  std::vector<int> start, stop;     ///< policy indices that will be started / stopped
  std::vector<bool> active_after;   ///< the active set after applying
};

/// Joints claimed by more than one active policy (with the claimants) and joints claimed by none.
struct Conflicts {
  std::vector<std::pair<int, std::vector<int>>> shared;  ///< joint -> active policies claiming it
  std::vector<int> unowned;                              ///< joints no active policy claims
  bool empty() const { return shared.empty() && unowned.empty(); }
  std::string describe(const std::vector<PolicyClaim>& policies) const;
};

/// Pure conflict check of an active set.
Conflicts findConflicts(const std::vector<PolicyClaim>& policies, const std::vector<bool>& active, int num_joints);

/// Pure: validates `request` against `active`. STRICT refuses the whole switch on any problem
/// (unknown policy, a joint claimed twice or left without an owner); BEST_EFFORT keeps the requested
/// stops and starts that can be applied together and reports the rest.
SwitchPlan planSwitch(const std::vector<PolicyClaim>& policies, const std::vector<bool>& active,
                      const SwitchRequest& request, int num_joints);

/// Per-joint owner (policy index) from an active set without conflicts.
std::vector<int> ownerMap(const std::vector<PolicyClaim>& policies, const std::vector<bool>& active, int num_joints);

}  // namespace humanoid_skills::control
