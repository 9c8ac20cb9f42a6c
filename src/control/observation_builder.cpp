#include "humanoid_skills/control/observation_builder.h"

#include <cmath>

namespace humanoid_skills::control {

ObservationBuilder::ObservationBuilder(const model::RobotModel& robot, ObservationLayout layout, double dt,
                                       int episode_length)
    : layout_(std::move(layout)),
      links_(static_cast<int>(robot.links().size())),
      joints_(static_cast<int>(robot.movingJoints().size())),
      actuated_(static_cast<int>(robot.actuatedJoints().size())),
      fingers_(static_cast<int>(robot.fingerSegments().size())),
      rep_(0),
      dt_(dt),
      episode_length_(episode_length) {
  for (const char* name : {"chwsc", "unconvoluted"}) {
    if (const Component* c = layout_.find(name)) rep_ = c->size / 2;
  }
}

void ObservationBuilder::build(const ObservationInputs& in, float* out) const {
  const int size = layout_.size();
  for (int e = 0; e < in.num_envs; ++e) {
    float* o = out + static_cast<std::size_t>(e) * size;
    const float* lp = in.link_pose + static_cast<std::size_t>(e) * links_ * 7;
    const float* lt = in.link_twist + static_cast<std::size_t>(e) * links_ * 6;
    const float* op = in.object_pose + static_cast<std::size_t>(e) * 7;
    const float* ot = in.object_twist + static_cast<std::size_t>(e) * 6;
    const float rx = lp[0], ry = lp[1];
    const double t = in.episode_step ? in.episode_step[e] * dt_ : 0.0;
    for (const Component& c : layout_.components()) {
      float* d = o + c.offset;
      const std::string& n = c.name;
      if (n == "z_root") {
        d[0] = lp[2];
      } else if (n == "q_root") {
        for (int k = 0; k < 4; ++k) d[k] = lp[3 + k];
      } else if (n == "v_root") {
        for (int k = 0; k < 3; ++k) d[k] = lt[k];
      } else if (n == "w_root") {
        for (int k = 0; k < 3; ++k) d[k] = lt[3 + k];
      } else if (n == "o_links" || n == "q_links" || n == "v_links") {
        for (int l = 0; l <= links_; ++l) {
          const float* p = l < links_ ? lp + 7 * l : op;
          const float* v = l < links_ ? lt + 6 * l : ot;
          if (n == "o_links") {
            d[3 * l] = p[0] - rx;
            d[3 * l + 1] = p[1] - ry;
            d[3 * l + 2] = p[2];
          } else if (n == "q_links") {
            for (int k = 0; k < 4; ++k) d[4 * l + k] = p[3 + k];
          } else {
            for (int k = 0; k < 3; ++k) d[3 * l + k] = v[k];
          }
        }
      } else if (n == "f_fingers") {
        for (int k = 0; k < c.size; ++k) d[k] = in.finger_force[static_cast<std::size_t>(e) * fingers_ * 3 + k];
      } else if (n == "chwsc" || n == "unconvoluted") {
        for (int k = 0; k < c.size; ++k) d[k] = in.representation ? in.representation[static_cast<std::size_t>(e) * 2 * rep_ + k] : 0.f;
      } else if (n == "q_joints" || n == "qd_joints" || n == "f_joints") {
        const float* src = n == "q_joints" ? in.joint_position : n == "qd_joints" ? in.joint_velocity : in.joint_effort;
        for (int k = 0; k < joints_; ++k) d[k] = src[static_cast<std::size_t>(e) * joints_ + k];
      } else if (n == "tau_thigh" || n == "tau_upper_arm") {
        const int first = n == "tau_thigh" ? 0 : 2;
        for (int k = 0; k < 12; ++k) d[k] = in.ft_sensor ? in.ft_sensor[static_cast<std::size_t>(e) * 24 + first * 6 + k] : 0.f;
      } else if (n == "a_proc" || n == "a_proc_tau") {
        const float* src = n == "a_proc" ? in.prev_action : in.prev_torque;
        for (int k = 0; k < actuated_; ++k) d[k] = src ? src[static_cast<std::size_t>(e) * actuated_ + k] : 0.f;
      } else if (n == "cpg") {
        // sin(0.5 pi t f_k), f_k from 0.25 Hz to 4 Hz in 16 even steps.
        for (int k = 0; k < 16; ++k) {
          const double f = 0.25 + k * (4.0 - 0.25) / 15.0;
          d[k] = static_cast<float>(std::sin(0.5 * M_PI * t * f));
        }
      } else if (n == "strength") {
        d[0] = in.strength;
      } else if (n == "progress") {
        d[0] = episode_length_ > 0 ? static_cast<float>(t / (episode_length_ * dt_)) : 0.f;
      }
    }
  }
}

}  // namespace humanoid_skills::control
