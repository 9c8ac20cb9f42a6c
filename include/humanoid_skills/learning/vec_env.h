#pragma once
/// The trainer's view of the simulation: a vectorised env in CleanRL's shape (reset once, then
/// step(action) -> next observation, reward, done), with what the episode statistics need of each
/// tick. trainer_node's TopicVecEnv is one over ROS topics (sim workers); tests use a fake one.
///
/// Conventions (the reward alignment every consumer relies on):
/// - `reward[e]` is the reward of the transition into this tick's state; where `done[e]` is 1 the
///   state is the first of a new episode and the reward is 0 (its graph is the new episode's).
/// - `done[e] = 1`: the episode of env e ended before this state (time limit or a sim reset). All
///   episodes end by truncation; PPO masks the value of the reset state (computeGae) and bootstraps
///   only the rollout's last tick (the value of the observation after it).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <torch/torch.h>

namespace humanoid_skills::learning {

/// Per env of one tick, what the episode statistics read (N = numEnvs(), M = milestones).
struct TickInfo {
  std::vector<std::uint8_t> milestone_passed;  ///< N x M: passed so far in this episode (this state)
  std::vector<std::uint8_t> milestone_pass;    ///< N x M: passes in this state (may be empty)
  std::vector<std::uint8_t> success;           ///< N: the env's own success flag of this state (may be empty)
  std::vector<float> root_height;              ///< N: root link height (m) of this state
  std::vector<float> root_xy;                  ///< N x 2: root link position in the ground plane (m; may be empty)
  std::vector<std::uint32_t> episode_step;     ///< N: steps since the env's reset
  std::vector<float> penetration;              ///< N x 3: deepest contact overlap per kind (m; may be empty)
  std::vector<std::uint16_t> contact_points;   ///< N x 3: contact points per kind (may be empty)
  std::vector<float> assist_force;             ///< N: N, the assist force of the step into this state (may be empty)
  double strength = 1.0;                       ///< the largest torque-limit scale of the step into this state over the workers
  std::vector<std::int16_t> start_pose;        ///< N: the episode's start-mix posture (index into VecEnv::startPoses(), -1: none; may be empty)
};

/// One tick: observation (N x obs_dim), reward (N), done (N), as above.
struct EnvTick {
  torch::Tensor obs, reward, done;
  TickInfo info;
};

/// A group of envs that answers as one (a sim worker), for per-worker statistics.
struct EnvGroup {
  std::string name, object;
  int first = 0, envs = 0;
  std::uint64_t env_steps = 0;
};

/// The start mix's `own` states of every env (states the policy itself reached, the reverse
/// curriculum of the stand-up aids), env by env in VecEnv index order. state.pt keeps them so that
/// a resumed run starts from them again instead of an empty ring.
struct StartStates {
  int num_joints = 0;                  ///< moving joints per state
  std::vector<std::uint32_t> count;    ///< per env: states kept, oldest first
  std::vector<double> joint_position;  ///< sum(count) x num_joints, rad
  std::vector<double> root_pose;       ///< sum(count) x 7: x y z, qx qy qz qw
  bool empty() const { return count.empty(); }
  std::size_t states() const { return root_pose.size() / 7; }
};

class VecEnv {
 public:
  virtual ~VecEnv() = default;
  virtual int numEnvs() const = 0;
  virtual const std::vector<std::string>& milestoneNames() const = 0;
  virtual std::vector<EnvGroup> groups() const = 0;
  /// The walking direction of the reward graph (unit, ground plane), or (0, 0) without one.
  virtual std::array<double, 2> heading() const { return {0.0, 0.0}; }
  /// The start mix's posture names, in TickInfo::start_pose's index order (empty: no mix).
  virtual std::vector<std::string> startPoses() const { return {}; }
  /// The current tick (the first after start-up); false on stop.
  virtual bool reset(EnvTick& out) = 0;
  /// Applies `action` (N x action_dim, clamped to [-1, 1] by the env) to the current tick and fills
  /// `out` with the next; false on stop (out is then left as it was).
  virtual bool step(const torch::Tensor& action, EnvTick& out) = 0;
  /// The assist force (a share of the robot's weight pushing its trunk up while upright; the
  /// sim's set_assist) from the next step on. False when the env cannot apply it; every env
  /// accepts 0 (off).
  virtual bool setAssist(double fraction) { return fraction == 0.0; }
  /// The torque-limit scale (the strength curriculum; the sim's set_strength) from the next step on.
  /// False when the env cannot apply it; every env accepts 1 (full strength, as the robot YAML says).
  virtual bool setStrength(double scale) { return scale == 1.0; }
  /// The share of the domain randomization withheld (the calm curriculum; the sim's set_calm) from
  /// the next step on. False when the env cannot apply it; every env accepts 0 (all of it).
  virtual bool setCalm(double calm) { return calm == 0.0; }
  /// Every env's `own` start states (the sim's get_start_states); empty when the env keeps none
  /// or cannot tell.
  virtual StartStates startStates() { return {}; }
  /// Replaces them (a resumed run; the sim's set_start_states). False when the env cannot take
  /// them (another env count or robot: the rings then start empty, as in a new run).
  virtual bool setStartStates(const StartStates&) { return false; }
  /// Seconds spent waiting for ticks and building observations since the last call (then zeroed).
  virtual std::pair<double, double> takeTiming() { return {0.0, 0.0}; }
};

}  // namespace humanoid_skills::learning
