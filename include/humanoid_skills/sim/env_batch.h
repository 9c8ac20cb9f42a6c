#pragma once
/// EnvBatch: N independent OdeEnvs stepped on a thread pool, with the command/state arrays of
/// the batch messages (ROS-free).
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "humanoid_skills/model/robot_model.h"
#include "humanoid_skills/sim/batch_state.h"
#include "humanoid_skills/sim/ode_env.h"
#include "humanoid_skills/sim/sim_config.h"
#include "humanoid_skills/common/thread_pool.h"

namespace humanoid_skills::sim {

/// Outcome of EnvBatch::setCommand.
struct CommandResult {
  bool accepted = false;      ///< false: wrong size, nothing applied
  int rejected_rows = 0;      ///< envs whose row held a NaN/Inf (those envs hold this step)
  std::string error;          ///< why the whole command was rejected
};

/// Counters of rejected input and unhealthy envs since start-up.
struct BatchCounters {
  std::uint64_t rejected_commands = 0;   ///< whole commands of the wrong size
  std::uint64_t rejected_rows = 0;       ///< env rows with NaN/Inf
  std::uint64_t held_steps = 0;          ///< env-steps run without a valid command
  std::uint64_t non_finite_resets = 0;
  std::uint64_t out_of_bounds_resets = 0;
  std::uint64_t episode_resets = 0;
  std::uint64_t physics_faults = 0;      ///< env steps ODE could not compute (PhysicsFault): env rebuilt, also a non-finite reset
};

class EnvBatch {
 public:
  /// Loads the robot (and object) named by `config` relative to `package_root` and builds the
  /// envs. Throws ModelLoadError / ConfigError naming the file or key and the fix.
  static std::unique_ptr<EnvBatch> create(const SimConfig& config, const std::string& package_root);
  EnvBatch(std::shared_ptr<const model::RobotModel> robot,
           std::shared_ptr<const model::RobotModel> object, const SimConfig& config);
  ~EnvBatch();

  int numEnvs() const { return config_.num_envs; }
  int numActuated() const { return static_cast<int>(robot_->actuatedJoints().size()); }
  const model::RobotModel& robot() const { return *robot_; }
  const model::RobotModel* object() const { return object_.get(); }
  const SimConfig& config() const { return config_; }

  /// Stores the torques for the next step: `size` must be num_envs x numActuated() (N m,
  /// row-major). A wrong size rejects the whole command; a row with a NaN/Inf is rejected and
  /// that env holds. Nothing is applied before step().
  CommandResult setCommand(const float* efforts, std::size_t size);
  /// The same with PD targets (BatchCommand.pd_target / pd_mask): both of `pd_size` entries, 0 (no
  /// PD joint) or num_envs x numActuated(); a joint whose mask is 1 follows its target (OdeEnv::step).
  /// A row with a NaN/Inf target on a masked joint is rejected as a non-finite effort is.
  CommandResult setCommand(const float* efforts, std::size_t size, const float* pd_target, const std::uint8_t* pd_mask,
                           std::size_t pd_size);
  /// Next step runs without a command: every env holds (joints brake with damping).
  void holdAll();
  /// Steps every env once, resets unhealthy or finished envs, refreshes state().
  void step();
  /// The assist force's fraction of the robot's weight (SimConfig::assist) in every env from the
  /// next step() on; callable from any thread. Throws ConfigError outside [0, 2].
  void setAssistFraction(double fraction);
  /// The fraction in effect (the config's until a set_assist reaches a step).
  double assistFraction() const { return assist_fraction_; }
  /// The torque-limit scale (SimConfig::strength) in every env from the next step() on; callable from
  /// any thread. Throws ConfigError outside [1, 3], or above 1 with the training aids off.
  void setStrength(double scale);
  /// The scale in effect (the config's until a set_strength reaches a step); also state().strength.
  double strength() const { return state_.strength; }
  /// The share of the domain randomization withheld (SimConfig::calm) in every env from the next
  /// step() on (its episode draws from each env's next reset); callable from any thread. Throws
  /// ConfigError outside [0, 1], or above 0 with the training aids off.
  void setCalm(double calm);
  /// The share in effect (the config's until a set_calm reaches a step).
  double calm() const { return calm_; }
  /// Every env's `own` start states (OdeEnv::ownStateRing), env by env; callable from any thread
  /// (waits for a step or reset in progress).
  std::vector<std::vector<OdeEnv::OwnState>> ownStates() const;
  /// Replaces them (a resumed run: the rings a trainer kept): one ring per env; callable from any
  /// thread. Throws ConfigError on another env count or a state that does not fit (nothing changed then).
  void setOwnStates(std::vector<std::vector<OdeEnv::OwnState>> rings);
  /// Resets the listed envs now (all when empty); their next state has episode_start = 1.
  /// Throws ConfigError on an index out of range (nothing is reset then).
  void reset(const std::vector<int>& envs);
  const BatchStateData& state() const { return state_; }
  std::uint64_t stepCount() const { return state_.step; }
  const BatchCounters& counters() const { return counters_; }
  /// The last PhysicsFault's message, with its env ("" if none).
  const std::string& lastPhysicsFault() const { return last_fault_; }
  /// Direct access for tests and benchmarks.
  OdeEnv& env(int i) { return *envs_[i]; }

 private:
  void finishEnv(int e);

  std::shared_ptr<const model::RobotModel> robot_, object_;
  SimConfig config_;
  std::vector<std::unique_ptr<OdeEnv>> envs_;
  /// A step of env e ended in a PhysicsFault: a new OdeEnv replaces it and starts an episode.
  void rebuildEnv(int e, const std::string& why);
  std::vector<char> fault_;               ///< per env: faulted in this step (counted after the pool)
  std::vector<std::string> fault_text_;
  std::vector<std::uint64_t> rebuilds_;   ///< per env: how many times it was rebuilt
  std::string last_fault_;
  std::unique_ptr<ThreadPool> pool_;
  std::vector<double> command_;        ///< (N x A) N m
  std::vector<double> pd_target_;      ///< (N x A) rad, used where pd_mask_ is 1
  std::vector<std::uint8_t> pd_mask_;  ///< (N x A)
  bool any_pd_ = false;                ///< the stored command has a masked joint
  std::vector<std::uint8_t> has_command_;
  std::atomic<double> pending_assist_{-1.0};  ///< < 0: no change pending
  double assist_fraction_ = 0;
  std::atomic<double> pending_calm_{-1.0};  ///< < 0: no change pending
  double calm_ = 0;
  std::atomic<double> pending_strength_{-1.0};  ///< < 0: no change pending
  BatchStateData state_;
  BatchCounters counters_;
  std::vector<std::uint8_t> reset_kind_;  ///< per env, filled by workers
  mutable std::mutex own_mutex_;          ///< held by step() and reset(): the `own` rings change and are read there
};

/// Calls dInitODE2 once per process and allocates ODE's per-thread data for the caller.
void initOdeForThisThread();

}  // namespace humanoid_skills::sim
