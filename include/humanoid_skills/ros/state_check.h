#pragma once
/// One check of a BatchState message against the robot it claims to describe: every node that
/// reads a state calls this before indexing an array, so a message that is well-formed on the wire
/// but inconsistent (an empty object_pose, a 1-env state to a 64-env consumer, another robot)
/// is dropped with a named reason instead of being read out of bounds.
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

/// Empty when every float array of s is finite, else the name of the first that is not.
std::string nonFiniteField(const humanoid_skills::BatchState& s);

/// stateError, then nonFiniteField ("non-finite <field>"): what a reader drops a state for.
std::string checkState(const humanoid_skills::BatchState& s, const StateShape& shape);

}  // namespace humanoid_skills::ros_bridge
