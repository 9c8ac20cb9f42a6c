// policy_node: see src/ros/policy_runner.h.
#include <ros/ros.h>

#include "ros/policy_runner.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "policy_node");
  ros::NodeHandle nh, pnh("~");
  try {
    humanoid_skills::ros_bridge::PolicyRunner runner(nh, pnh);
    ros::AsyncSpinner spinner(2);
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", pnh.getNamespace().c_str(), e.what());
    return 1;
  }
  return 0;
}
