// policy_node: one policy of the composition (pose or checkpoint); see include/humanoid_skills/ros/policy_runner.h.
#include "nodes/node_main.h"
#include "humanoid_skills/ros/policy_runner.h"

int main(int argc, char** argv) {
  return humanoid_skills::runNode<humanoid_skills::ros_bridge::WhenSimDescribed<humanoid_skills::ros_bridge::PolicyRunner>>(argc, argv, "policy_node");
}
