#include "humanoid_skills/ros/sim_robot.h"

#include <atomic>

#include "humanoid_skills/common/errors.h"

namespace humanoid_skills::ros_bridge {

namespace {
std::atomic<bool> failed{false};
}

SimRobot simRobot(const humanoid_skills::SimDescription::ConstPtr& d, const std::string& topic,
                  const std::string& package_root) {
  if (d->robot_description.empty()) {
    throw ModelLoadError(topic + ": no robot_description in it (a sim_node of an older build, or a bag recorded "
                         "by one); run this package's sim_node");
  }
  SimRobot r;
  r.description = d;
  auto robot = std::make_shared<model::RobotModel>(
      model::RobotModel::fromDescription(d->robot_description, d->robot_spec, d->variant, topic, package_root));
  if (robot->name() != d->robot_name || robot->links().size() != d->link_names.size() ||
      robot->movingJoints().size() != d->joint_names.size() ||
      robot->actuatedJoints().size() != d->actuated_joint_names.size()) {
    throw ModelLoadError(topic + ": its robot_description (" + robot->name() + ", " +
                         std::to_string(robot->links().size()) + " links) does not fit its names (" + d->robot_name +
                         ", " + std::to_string(d->link_names.size()) + " links)");
  }
  r.robot = std::move(robot);
  return r;
}

void failNode(const std::string& who, const std::string& what, bool in_manager) {
  ROS_FATAL("%s: %s", who.c_str(), what.c_str());
  if (in_manager) return;
  failed = true;
  ros::requestShutdown();
}

bool nodeFailed() { return failed; }

}  // namespace humanoid_skills::ros_bridge
