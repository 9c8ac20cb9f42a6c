// feature_node: ISDF, CHWSC, interaction scores and the reward graph of every env, from BatchState
// alone (so a recorded bag can be re-scored offline).
#include "nodes/node_main.h"
#include "humanoid_skills/ros/feature_runner.h"

int main(int argc, char** argv) {
  return humanoid_skills::runNode<humanoid_skills::ros_bridge::WhenSimDescribed<humanoid_skills::ros_bridge::FeatureRunner>>(argc, argv, "feature_node");
}
