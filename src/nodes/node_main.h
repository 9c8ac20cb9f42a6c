#pragma once
/// The shared main of the plain nodes: init, build the runner from (nh, private nh, extra args),
/// spin callbacks on two threads until shutdown; a bad config (at the start, or once the sim has
/// described its robot: ros_bridge::failNode) ends the node with exit code 1 and a message naming
/// the namespace.
#include <ros/ros.h>

#include <utility>

#include "humanoid_skills/ros/sim_robot.h"

namespace humanoid_skills {

template <class Runner, class... Extra>
int runNode(int argc, char** argv, const char* name, Extra&&... extra) {
  ros::init(argc, argv, name);
  ros::NodeHandle nh, pnh("~");
  try {
    Runner runner(nh, pnh, std::forward<Extra>(extra)...);
    ros::AsyncSpinner spinner(2);
    spinner.start();
    ros::waitForShutdown();
    if (ros_bridge::nodeFailed()) return 1;
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", pnh.getNamespace().c_str(), e.what());
    return 1;
  }
  return 0;
}

}  // namespace humanoid_skills
