// composer_node: joint ownership, switching and the merged BatchCommand; see include/humanoid_skills/ros/composer_runner.h.
#include "nodes/node_main.h"
#include "humanoid_skills/ros/composer_runner.h"

int main(int argc, char** argv) {
  return humanoid_skills::runNode<humanoid_skills::ros_bridge::WhenSimDescribed<humanoid_skills::ros_bridge::ComposerRunner>>(argc, argv, "composer_node");
}
