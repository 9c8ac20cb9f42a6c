#include "humanoid_skills/ros/state_check.h"

#include <cmath>
#include <vector>

namespace humanoid_skills::ros_bridge {

StateShape StateShape::of(const model::RobotModel& robot, std::size_t num_envs) {
  StateShape s;
  s.links = robot.links().size();
  s.joints = robot.movingJoints().size();
  s.actuated = robot.actuatedJoints().size();
  s.finger_segments = robot.fingerSegments().size();
  s.ft_sensors = robot.ftSensorLinks().size();
  s.num_envs = num_envs;
  return s;
}

namespace {
template <class T>
bool sized(std::string& why, const char* name, const std::vector<T>& v, std::size_t n, std::size_t per, const char* unit) {
  if (v.size() == n * per) return true;
  why = std::string(name) + " has " + std::to_string(v.size()) + " entries, expected num_envs x " + unit + " = " +
        std::to_string(n * per);
  return false;
}

bool count(std::string& why, const char* name, std::size_t got, std::size_t want) {
  if (got == want) return true;
  why = std::string(name) + " is " + std::to_string(got) + ", the robot has " + std::to_string(want);
  return false;
}

bool finite(const std::vector<float>& v) {
  for (float x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}
}  // namespace

std::string stateError(const humanoid_skills::BatchState& s, const StateShape& r) {
  std::string why;
  const std::size_t n = s.num_envs;
  if (r.num_envs && n != r.num_envs) {
    return "num_envs is " + std::to_string(n) + ", the sim described " + std::to_string(r.num_envs);
  }
  const std::string L = std::to_string(r.links), J = std::to_string(r.joints), A = std::to_string(r.actuated),
                    F = std::to_string(r.finger_segments), S = std::to_string(r.ft_sensors);
  const bool ok = count(why, "num_links", s.num_links, r.links) && count(why, "num_joints", s.num_joints, r.joints) &&
                  count(why, "num_actuated", s.num_actuated, r.actuated) &&
                  count(why, "num_finger_segments", s.num_finger_segments, r.finger_segments) &&
                  count(why, "num_ft_sensors", s.num_ft_sensors, r.ft_sensors) &&
                  sized(why, "link_pose", s.link_pose, n, r.links * 7, (L + " x 7").c_str()) &&
                  sized(why, "link_twist", s.link_twist, n, r.links * 6, (L + " x 6").c_str()) &&
                  sized(why, "joint_position", s.joint_position, n, r.joints, J.c_str()) &&
                  sized(why, "joint_velocity", s.joint_velocity, n, r.joints, J.c_str()) &&
                  sized(why, "joint_effort", s.joint_effort, n, r.joints, J.c_str()) &&
                  sized(why, "applied_effort", s.applied_effort, n, r.actuated, A.c_str()) &&
                  sized(why, "applied_action", s.applied_action, n, r.actuated, A.c_str()) &&
                  sized(why, "finger_contact_force", s.finger_contact_force, n, r.finger_segments * 3, (F + " x 3").c_str()) &&
                  sized(why, "finger_object_force", s.finger_object_force, n, r.finger_segments * 3, (F + " x 3").c_str()) &&
                  sized(why, "ft_sensor", s.ft_sensor, n, r.ft_sensors * 6, (S + " x 6").c_str()) &&
                  sized(why, "object_pose", s.object_pose, n, 7, "7") && sized(why, "object_twist", s.object_twist, n, 6, "6") &&
                  sized(why, "penetration", s.penetration, n, 3, "3") && sized(why, "contact_points", s.contact_points, n, 3, "3") &&
                  sized(why, "episode_step", s.episode_step, n, 1, "1") && sized(why, "episode_start", s.episode_start, n, 1, "1") &&
                  sized(why, "reset_reason", s.reset_reason, n, 1, "1") && sized(why, "held", s.held, n, 1, "1");
  return ok ? std::string() : why;
}

std::string nonFiniteField(const humanoid_skills::BatchState& s) {
  const std::pair<const char*, const std::vector<float>*> fields[] = {
      {"link_pose", &s.link_pose},           {"link_twist", &s.link_twist},         {"joint_position", &s.joint_position},
      {"joint_velocity", &s.joint_velocity}, {"joint_effort", &s.joint_effort},     {"applied_effort", &s.applied_effort},
      {"applied_action", &s.applied_action}, {"finger_contact_force", &s.finger_contact_force},
      {"finger_object_force", &s.finger_object_force},
      {"ft_sensor", &s.ft_sensor},           {"object_pose", &s.object_pose},       {"object_twist", &s.object_twist}};
  for (const auto& [name, v] : fields) {
    if (!finite(*v)) return name;
  }
  return {};
}

}  // namespace humanoid_skills::ros_bridge
