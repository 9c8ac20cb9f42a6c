#pragma once
/// RViz markers of one env (render_node publishes them on `markers`): a sphere at every finger
/// segment point coloured by its ISDF I(f) (blue 0 -> red 1), a sphere at every link origin in the
/// colour of the policy that owns the link's joint (render::EnvRenderer::policyColour, grey when
/// unowned), and a text legend of the owner map above the robot. Built from messages alone, so
/// the same markers come from a live run and from `rosbag play`.
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/OwnerMap.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "humanoid_skills/features/interaction.h"
#include "humanoid_skills/model/robot_model.h"

namespace humanoid_skills::ros_bridge {

class MarkerBuilder {
 public:
  MarkerBuilder(const model::RobotModel& robot, std::string frame);
  /// Markers of env `env` of `s`; `f` (features of the same step) and `owners` may be null.
  /// Empty when `s` does not hold env `env` of this robot.
  visualization_msgs::MarkerArray build(const humanoid_skills::BatchState& s, int env,
                                        const humanoid_skills::BatchFeatures* f,
                                        const humanoid_skills::OwnerMap* owners) const;
  /// RGB in [0, 1] of an ISDF value: blue (far) to red (touching).
  static std::array<float, 3> isdfColour(double i);

 private:
  const model::RobotModel& robot_;
  std::string frame_;
  features::HandLayout hands_;
  std::vector<int> link_slot_;
};

}  // namespace humanoid_skills::ros_bridge
