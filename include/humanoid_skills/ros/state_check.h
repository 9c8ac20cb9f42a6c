#pragma once
/// One check of a BatchState message against the robot it claims to describe: every node that
/// reads a state calls this before indexing an array, so a message that is well-formed on the wire
/// but inconsistent (an empty object_pose, a 1-env state to a 64-env consumer, another robot)
/// is dropped with a named reason instead of being read out of bounds.
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/BatchJointState.h>
#include <humanoid_skills/BatchState.h>

#include <string>

#include "humanoid_skills/model/robot_model.h"

namespace humanoid_skills::ros_bridge {

/// The counts a state must carry: from the robot (and, optionally, the env count a consumer was
/// set up for; 0 accepts any).
struct StateShape {
  std::size_t links = 0, joints = 0, actuated = 0, finger_segments = 0, ft_sensors = 0;
  std::size_t num_envs = 0;
  static StateShape of(const model::RobotModel& robot, std::size_t num_envs = 0);
};

/// Empty when every count matches `shape` and every array holds exactly its count of entries;
/// otherwise the first mismatch, e.g. "object_pose has 0 entries, expected num_envs x 7 = 56".
std::string stateError(const humanoid_skills::BatchState& s, const StateShape& shape);

/// |x| beyond this is no physical value of any state field (m, rad, m/s, N, N m): finite but absurd
/// input (1e30 positions) would overflow a reader's float arithmetic into Inf and NaN.
constexpr float kMaxStateMagnitude = 1e9f;

/// Empty when every float array of s is finite and within kMaxStateMagnitude, else the name of the
/// first that is not.
std::string nonFiniteField(const humanoid_skills::BatchState& s);

/// Every value finite and within kMaxStateMagnitude.
bool finiteAndBounded(const std::vector<float>& v);

/// stateError, then nonFiniteField ("non-finite or absurd <field>"): what a reader drops a state for.
std::string checkState(const humanoid_skills::BatchState& s, const StateShape& shape);

/// The same for a BatchJointState: num_envs (0: any) x num_joints positions and velocities, one
/// episode_step and episode_start per env, at least `min_joints` joints (exactly, with `exact`),
/// every value finite and within kMaxStateMagnitude. Empty when it fits, else the first reason.
std::string jointStateError(const humanoid_skills::BatchJointState& s, std::size_t num_envs, std::size_t min_joints,
                            bool exact);

/// "Any" for a count featuresError is not to hold a message to.
constexpr std::size_t kAnyCount = ~std::size_t{0};

/// The same for a BatchFeatures: num_envs, num_milestones and representation_size as given (kAnyCount:
/// the message's own), every array empty or of its full count (a reader that needs one checks that
/// it is not empty), every float finite and within kMaxStateMagnitude.
std::string featuresError(const humanoid_skills::BatchFeatures& f, std::size_t num_envs, std::size_t num_milestones,
                          std::size_t representation_size);

}  // namespace humanoid_skills::ros_bridge
