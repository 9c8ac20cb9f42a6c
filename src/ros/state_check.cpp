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
// `count` entries (of `mult` values each) per env. The message is built only on a mismatch: this
// runs on every state every reader receives.
template <class T>
bool sized(std::string& why, const char* name, const std::vector<T>& v, std::size_t n, std::size_t count,
           std::size_t mult = 1) {
  if (v.size() == n * count * mult) return true;
  why = std::string(name) + " has " + std::to_string(v.size()) + " entries, expected num_envs x " + std::to_string(count) +
        (mult > 1 ? " x " + std::to_string(mult) : std::string()) + " = " + std::to_string(n * count * mult);
  return false;
}

bool count(std::string& why, const char* name, std::size_t got, std::size_t want) {
  if (got == want) return true;
  why = std::string(name) + " is " + std::to_string(got) + ", the robot has " + std::to_string(want);
  return false;
}

}  // namespace

bool finiteAndBounded(const std::vector<float>& v) {
  for (float x : v) {
    if (!(std::abs(x) <= kMaxStateMagnitude)) return false;  // false for NaN too
  }
  return true;
}

std::string featuresError(const humanoid_skills::BatchFeatures& f, std::size_t num_envs, std::size_t num_milestones,
                          std::size_t representation_size) {
  const std::size_t n = f.num_envs, m = f.num_milestones, d = f.representation_size;
  std::string why;
  auto want = [&](const char* name, std::size_t got, std::size_t expected) {
    if (expected == kAnyCount || got == expected) return true;
    why = std::string(name) + " is " + std::to_string(got) + ", expected " + std::to_string(expected);
    return false;
  };
  if (!want("num_envs", n, num_envs) || !want("num_milestones", m, num_milestones) ||
      !want("representation_size", d, representation_size)) {
    return why;
  }
  // Arrays a producer may leave empty: empty, or their full count.
  auto optional = [&](const char* name, std::size_t size, std::size_t count) {
    if (size == 0 || size == n * count) return true;
    why = std::string(name) + " has " + std::to_string(size) + " entries, expected 0 or " + std::to_string(n * count);
    return false;
  };
  const bool ok = optional("representation", f.representation.size(), 2 * d) &&
                  optional("milestone_reward", f.milestone_reward.size(), m) &&
                  optional("milestone_passed", f.milestone_passed.size(), m) && optional("reward", f.reward.size(), 1) &&
                  optional("milestone_pass", f.milestone_pass.size(), m) &&
                  optional("scores", f.scores.size(), 2 * f.num_scores) && optional("done", f.done.size(), 1) &&
                  optional("success", f.success.size(), 1) && optional("grasping_hand", f.grasping_hand.size(), 1) &&
                  optional("finger_isdf", f.finger_isdf.size(), f.num_finger_segments);
  if (!ok) return why;
  const std::pair<const char*, const std::vector<float>*> fields[] = {{"representation", &f.representation},
                                                                      {"scores", &f.scores},
                                                                      {"milestone_reward", &f.milestone_reward},
                                                                      {"reward", &f.reward},
                                                                      {"finger_isdf", &f.finger_isdf}};
  for (const auto& [name, v] : fields) {
    if (!finiteAndBounded(*v)) return std::string("non-finite or absurd ") + name;
  }
  return {};
}

std::string jointStateError(const humanoid_skills::BatchJointState& s, std::size_t num_envs, std::size_t min_joints,
                            bool exact) {
  const std::size_t n = s.num_envs, j = s.num_joints;
  std::string why;
  if (num_envs && n != num_envs) return "num_envs is " + std::to_string(n) + ", expected " + std::to_string(num_envs);
  if (exact ? j != min_joints : j < min_joints) {
    return "num_joints is " + std::to_string(j) + ", expected " + (exact ? "" : "at least ") + std::to_string(min_joints);
  }
  const bool ok = sized(why, "joint_position", s.joint_position, n, j) && sized(why, "joint_velocity", s.joint_velocity, n, j) &&
                  sized(why, "episode_step", s.episode_step, n, 1) && sized(why, "episode_start", s.episode_start, n, 1);
  if (!ok) return why;
  if (!finiteAndBounded(s.joint_position)) return "non-finite or absurd joint_position";
  if (!finiteAndBounded(s.joint_velocity)) return "non-finite or absurd joint_velocity";
  return {};
}

std::string stateError(const humanoid_skills::BatchState& s, const StateShape& r) {
  std::string why;
  const std::size_t n = s.num_envs;
  if (r.num_envs && n != r.num_envs) {
    return "num_envs is " + std::to_string(n) + ", the sim described " + std::to_string(r.num_envs);
  }
  const bool ok = count(why, "num_links", s.num_links, r.links) && count(why, "num_joints", s.num_joints, r.joints) &&
                  count(why, "num_actuated", s.num_actuated, r.actuated) &&
                  count(why, "num_finger_segments", s.num_finger_segments, r.finger_segments) &&
                  count(why, "num_ft_sensors", s.num_ft_sensors, r.ft_sensors) &&
                  sized(why, "link_pose", s.link_pose, n, r.links, 7) &&
                  sized(why, "link_twist", s.link_twist, n, r.links, 6) &&
                  sized(why, "joint_position", s.joint_position, n, r.joints) &&
                  sized(why, "joint_velocity", s.joint_velocity, n, r.joints) &&
                  sized(why, "joint_effort", s.joint_effort, n, r.joints) &&
                  sized(why, "applied_effort", s.applied_effort, n, r.actuated) &&
                  sized(why, "applied_action", s.applied_action, n, r.actuated) &&
                  sized(why, "finger_contact_force", s.finger_contact_force, n, r.finger_segments, 3) &&
                  sized(why, "finger_object_force", s.finger_object_force, n, r.finger_segments, 3) &&
                  sized(why, "ft_sensor", s.ft_sensor, n, r.ft_sensors, 6) &&
                  sized(why, "object_pose", s.object_pose, n, 7) && sized(why, "object_twist", s.object_twist, n, 6) &&
                  sized(why, "penetration", s.penetration, n, 3) && sized(why, "contact_points", s.contact_points, n, 3) &&
                  sized(why, "episode_step", s.episode_step, n, 1) && sized(why, "episode_start", s.episode_start, n, 1) &&
                  sized(why, "reset_reason", s.reset_reason, n, 1) && sized(why, "held", s.held, n, 1) &&
                  sized(why, "assist_force", s.assist_force, n, 1) && sized(why, "start_pose", s.start_pose, n, 1);
  return ok ? std::string() : why;
}

std::string checkState(const humanoid_skills::BatchState& s, const StateShape& shape) {
  std::string why = stateError(s, shape);
  if (why.empty()) {
    const std::string field = nonFiniteField(s);
    if (!field.empty()) why = "non-finite or absurd " + field;
  }
  return why;
}

std::string nonFiniteField(const humanoid_skills::BatchState& s) {
  const std::pair<const char*, const std::vector<float>*> fields[] = {
      {"link_pose", &s.link_pose},           {"link_twist", &s.link_twist},         {"joint_position", &s.joint_position},
      {"joint_velocity", &s.joint_velocity}, {"joint_effort", &s.joint_effort},     {"applied_effort", &s.applied_effort},
      {"applied_action", &s.applied_action}, {"finger_contact_force", &s.finger_contact_force},
      {"finger_object_force", &s.finger_object_force},
      {"ft_sensor", &s.ft_sensor},           {"object_pose", &s.object_pose},       {"object_twist", &s.object_twist},
      {"assist_force", &s.assist_force}};
  for (const auto& [name, v] : fields) {
    if (!finiteAndBounded(*v)) return name;
  }
  return {};
}

}  // namespace humanoid_skills::ros_bridge
