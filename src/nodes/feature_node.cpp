// feature_node: ISDF, CHWSC, interaction scores and the reward graph of every env, from BatchState
// alone (so a recorded bag can be re-scored offline).
#include <ros/ros.h>

#include "ros/feature_runner.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "feature_node");
  ros::NodeHandle nh, pnh("~");
  try {
    humanoid_skills::ros_bridge::FeatureRunner runner(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", pnh.getNamespace().c_str(), e.what());
    return 1;
  }
  return 0;
}
