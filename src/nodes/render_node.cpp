// render_node: draws one env of the state stream to sensor_msgs/Image, a video and PNGs; see
// include/humanoid_skills/ros/render_runner.h.
#include "nodes/node_main.h"
#include "humanoid_skills/ros/render_runner.h"

int main(int argc, char** argv) {
  return humanoid_skills::runNode<humanoid_skills::ros_bridge::WhenSimDescribed<humanoid_skills::ros_bridge::RenderRunner>>(argc, argv, "render_node");
}
