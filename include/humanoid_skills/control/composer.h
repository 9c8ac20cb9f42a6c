#pragma once
/// Composer core (ROS-free): the per-env joint -> policy ownership table, switch rules with
/// hysteresis and a minimum dwell, manual switches applied at the next step boundary, the watchdog
/// that holds joints whose owner went silent, and the merge of the owners' actions into one torque
/// command per env (finger decoupling applied to the finger joints' owner's outputs, and a blend
/// from the previous command after a switch).
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "humanoid_skills/control/decoupling.h"
#include "humanoid_skills/control/ownership.h"
#include "humanoid_skills/model/robot_model.h"

namespace humanoid_skills::control {

struct SwitchRule {
  std::string name, milestone;
  double threshold = 0.0;
  /// false: the rule's condition is milestone >= threshold; true: milestone < threshold (a drop
  /// rule: the grasp criterion gone for hold_steps steps hands the joints back).
  bool below = false;
  int hold_steps = 1, min_dwell = 0;
  std::vector<std::string> stop, start;
};

/// The PD-target parameters of one actuated joint (from the robot model).
struct JointPd {
  double kp = 0, kd = 0, scale = 0, lower = 0, upper = 0;
};

struct CompositionConfig {
  std::vector<PolicyClaim> policies;  ///< each with its action mode (`action_mode:`, default torque)
  std::vector<JointPd> pd;            ///< per actuated slot, from the robot
  std::vector<std::string> initial;
  std::vector<SwitchRule> rules;
  int watchdog_steps = 20;
  double hold_damping = 2.0;
  int blend_steps = 10;
  /// Claims resolved against the robot's actuated joints; throws ConfigError (unknown joint or
  /// group, an initial set with conflicts, a rule naming an unknown policy).
  static CompositionConfig fromYaml(const YAML::Node& node, const model::RobotModel& robot, const std::string& where);
};

/// One applied switch in one env (published as OwnershipSwitch).
struct SwitchEvent {
  std::uint64_t step = 0;
  int env = -1;
  std::string trigger;               ///< rule name or "service"
  double trigger_value = 0.0;        ///< the milestone reward that triggered it
  std::vector<int> joints;           ///< actuated slots whose owner changed
  std::vector<int> from, to;         ///< owner before / after, per joint
};

class Composer {
 public:
  Composer(CompositionConfig config, int num_envs, int num_actuated);
  const CompositionConfig& config() const { return cfg_; }
  int numEnvs() const { return static_cast<int>(owner_.size()); }
  int policyIndex(const std::string& name) const;
  const std::vector<int>& owners(int env) const { return owner_[env]; }
  const std::vector<bool>& active(int env) const { return active_[env]; }

  /// Validates a manual switch for one env (or every env when env is -1) now; a valid plan is
  /// applied at the next step boundary (boundary()). STRICT over several envs is all or nothing:
  /// one env's refusal changes no env. BEST_EFFORT applies each env whose plan holds, ok when one
  /// did. An env out of range (or below -1) and an empty request are refused.
  SwitchPlan requestSwitch(int env, const SwitchRequest& request);
  /// The step boundary: episode starts reset ownership to `initial`; pending manual switches are
  /// applied; each rule whose milestone value has been >= threshold for hold_steps consecutive
  /// steps (and min_dwell since the last switch) switches that env. `milestone_values`: per env, one
  /// value per rule (rule order). Returns the switches applied.
  std::vector<SwitchEvent> boundary(std::uint64_t step, const std::vector<float>& milestone_values,
                                    const std::uint8_t* episode_start);

  /// Records policy p's raw actions (num_envs x its claimed joints, in claim order) for `step`.
  void setActions(int policy, std::uint64_t step, const float* actions, std::size_t size);
  /// Merges the owners' latest actions into torques (N x A, N m) for `step`. Owners whose latest
  /// action is older than watchdog_steps hold their joints with damping (qd: N x A joint
  /// velocities of the actuated joints). `episode_step`: per env, for the decoupling schedule.
  void merge(std::uint64_t step, const float* qd, const std::vector<double>& tau_max,
             const std::uint32_t* episode_step, const FingerDecoupling* decoupling, float* effort);
  /// The same with PD-target owners: a joint whose owner's action mode is pd_target or pd_range gets
  /// its target q* in `pd_target` (N x A, rad; q: N x A joint angles) and 1 in `pd_mask`, and in
  /// `effort` the PD torque at this state (what the sim applies at the first physics step). While a
  /// switch blends, the joint is sent as that torque blended from the previous command (mask 0).
  /// Torque joints get mask 0 and their target 0. With no PD owner anywhere, q, pd_target and
  /// pd_mask may be null.
  void merge(std::uint64_t step, const float* q, const float* qd, const std::vector<double>& tau_max,
             const std::uint32_t* episode_step, const FingerDecoupling* decoupling, float* effort,
             float* pd_target, std::uint8_t* pd_mask);
  /// True when some policy of the composition has a PD action mode.
  bool hasPdPolicy() const;
  /// The PD target of action a on joint slot j at angle q, by mode (pd_target / pd_range).
  static double pdTarget(ActionMode mode, const JointPd& pd, double q, double a);
  /// Policies that were silent at the last merge, and the count of env-joint-steps held so far.
  const std::vector<bool>& silent() const { return silent_; }
  /// Per policy: the step of the latest action recorded (the one the last merge used; 0 with none).
  const std::vector<std::uint64_t>& actionSteps() const { return action_step_; }
  std::uint64_t heldJointSteps() const { return held_joint_steps_; }

 private:
  void apply(int env, const std::vector<bool>& after, std::uint64_t step, const std::string& trigger, double value,
             std::vector<SwitchEvent>& events);

  CompositionConfig cfg_;
  int num_actuated_;
  std::vector<bool> initial_active_;
  std::vector<std::vector<bool>> active_;
  std::vector<std::vector<int>> owner_;
  std::vector<std::vector<int>> streak_;      ///< per env, per rule: consecutive steps the condition held
  std::vector<int> since_switch_;             ///< per env
  std::vector<std::vector<bool>> pending_;    ///< per env: planned active set, or empty
  std::vector<std::vector<float>> actions_;   ///< per policy: latest action rows
  std::vector<std::uint64_t> action_step_;    ///< per policy
  std::vector<bool> has_action_, silent_;
  std::vector<float> previous_;               ///< N x A: last merged command (N m)
  std::vector<int> blend_left_;               ///< N x A: steps of blending left
  std::vector<float> blend_from_;             ///< N x A
  std::uint64_t held_joint_steps_ = 0;
};

}  // namespace humanoid_skills::control
