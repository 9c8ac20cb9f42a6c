#pragma once
/// Fills the unified observation vector (ObservationLayout) of every env from BatchState arrays,
/// the interaction representation and the previous action and torque command (docs/method.md §7).
#include <cstdint>
#include <vector>

#include "humanoid_skills/control/observation_layout.h"
#include "humanoid_skills/model/robot_model.h"

namespace humanoid_skills::control {

/// Read-only view of the inputs of one step (row-major batch arrays).
struct ObservationInputs {
  int num_envs = 0;
  const float* link_pose = nullptr;      ///< N x L x 7
  const float* link_twist = nullptr;     ///< N x L x 6
  const float* joint_position = nullptr; ///< N x J
  const float* joint_velocity = nullptr; ///< N x J
  const float* joint_effort = nullptr;   ///< N x J
  const float* finger_force = nullptr;   ///< N x F x 3
  const float* ft_sensor = nullptr;      ///< N x 4 x 6 (thighs, then upper arms)
  const float* object_pose = nullptr;    ///< N x 7
  const float* object_twist = nullptr;   ///< N x 6
  const std::uint32_t* episode_step = nullptr;  ///< N
  const float* representation = nullptr; ///< N x 2 x D (may be null when D = 0)
  const float* prev_action = nullptr;    ///< N x A, processed action a_proc in [-1, 1]
  const float* prev_torque = nullptr;    ///< N x A, a_proc x tau_max (N m)
  float strength = 1.f;                  ///< torque-limit scale of the strength curriculum (BatchState.strength)
};

class ObservationBuilder {
 public:
  ObservationBuilder(const model::RobotModel& robot, ObservationLayout layout, double dt, int episode_length);
  const ObservationLayout& layout() const { return layout_; }
  /// Representation entries per env the features must carry (2 hands x D; 0 without one).
  int representationSize() const { return 2 * rep_; }
  /// out: N x layout().size(). Positions are relative to the root's ground projection,
  /// rotations quaternions (w, x, y, z).
  void build(const ObservationInputs& in, float* out) const;

 private:
  ObservationLayout layout_;
  int links_, joints_, actuated_, fingers_, rep_;
  double dt_;
  int episode_length_;
};

}  // namespace humanoid_skills::control
