// sim_node: N humanoid envs in ODE, published as one BatchState per step (see README, DESIGN.md).
#include <ros/ros.h>

#include "common/errors.h"
#include "ros/sim_runner.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  ros::NodeHandle nh, pnh("~");
  try {
    humanoid_skills::ros_bridge::SimRunner runner(nh, pnh, /*shutdown_when_done=*/true);
    runner.start();
    ros::AsyncSpinner spinner(2);  // command callbacks and the reset service
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", pnh.getNamespace().c_str(), e.what());
    return 1;
  }
  return 0;
}
