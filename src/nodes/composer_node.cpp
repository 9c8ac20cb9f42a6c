// composer_node: see src/ros/composer_runner.h.
#include <ros/ros.h>

#include "ros/composer_runner.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "composer_node");
  ros::NodeHandle nh, pnh("~");
  try {
    humanoid_skills::ros_bridge::ComposerRunner runner(nh, pnh);
    ros::AsyncSpinner spinner(2);
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", pnh.getNamespace().c_str(), e.what());
    return 1;
  }
  return 0;
}
