#pragma once
/// Core (ROS-free) mirror of msg/BatchState: flat row-major float arrays over envs.
#include <cstdint>
#include <vector>

namespace humanoid_skills::sim {

/// Why an env started a new episode before this state.
enum class ResetReason : std::uint8_t {
  None = 0,          ///< no reset
  Initial = 1,       ///< first episode after start-up
  EpisodeEnd = 2,    ///< reached episode_length
  Requested = 3,     ///< reset_envs service / EnvBatch::reset
  NonFinite = 4,     ///< a NaN/Inf appeared in the state
  OutOfBounds = 5,   ///< a position or velocity left the configured bounds
};

struct BatchStateData {
  std::uint64_t step = 0;
  int num_envs = 0, num_links = 0, num_joints = 0, num_finger_segments = 0, num_ft_sensors = 0, num_actuated = 0;
  double dt = 0;
  std::vector<float> link_pose;             ///< (N x L x 7) m, quaternion (w, x, y, z), world
  std::vector<float> link_twist;            ///< (N x L x 6) m/s, rad/s, world; at the link origin
  std::vector<float> joint_position;        ///< (N x J) rad
  std::vector<float> joint_velocity;        ///< (N x J) rad/s
  std::vector<float> joint_effort;          ///< (N x J) N m applied in the last step
  std::vector<float> applied_effort;        ///< (N x A) N m, the command the last step applied (clamped, before noise)
  std::vector<float> applied_action;        ///< (N x A) applied_effort / torque limit: the processed action a_proc
  std::vector<float> finger_contact_force;  ///< (N x F x 3) N, world
  std::vector<float> finger_object_force;   ///< (N x F x 3) N, world: the part from contacts with the object
  std::vector<float> ft_sensor;             ///< (N x S x 6) N, N m, sensor link frame
  std::vector<float> object_pose;           ///< (N x 7)
  std::vector<float> object_twist;          ///< (N x 6)
  std::vector<float> penetration;           ///< (N x 3) m, deepest contact overlap per ContactKind
  std::vector<std::uint16_t> contact_points;  ///< (N x 3) contact points per ContactKind
  std::vector<std::uint32_t> episode_step;  ///< (N) steps since the env's last reset
  std::vector<std::uint8_t> episode_start;  ///< (N) 1: first state of an episode
  std::vector<std::uint8_t> reset_reason;   ///< (N) ResetReason
  std::vector<std::uint8_t> held;           ///< (N) 1: the last step had no valid command (held)
  std::vector<float> assist_force;          ///< (N) N, the upward assist force of the last step (0: none)
  double strength = 1.0;                    ///< torque-limit scale of the step into this state, and of the next unless set_strength changed it (1: off)
  std::vector<std::int16_t> start_pose;     ///< (N) the episode's start_mix posture (-1: no mix)

  void resize(int n, int l, int j, int f, int s, int a) {
    num_envs = n; num_links = l; num_joints = j; num_finger_segments = f; num_ft_sensors = s; num_actuated = a;
    link_pose.assign(n * l * 7, 0.f);
    link_twist.assign(n * l * 6, 0.f);
    joint_position.assign(n * j, 0.f);
    joint_velocity.assign(n * j, 0.f);
    joint_effort.assign(n * j, 0.f);
    applied_effort.assign(n * a, 0.f);
    applied_action.assign(n * a, 0.f);
    finger_contact_force.assign(n * f * 3, 0.f);
    finger_object_force.assign(n * f * 3, 0.f);
    ft_sensor.assign(n * s * 6, 0.f);
    object_pose.assign(n * 7, 0.f);
    object_twist.assign(n * 6, 0.f);
    penetration.assign(n * 3, 0.f);
    contact_points.assign(n * 3, 0);
    episode_step.assign(n, 0);
    episode_start.assign(n, 0);
    reset_reason.assign(n, 0);
    held.assign(n, 0);
    assist_force.assign(n, 0.f);
    start_pose.assign(n, -1);
  }
};

}  // namespace humanoid_skills::sim
