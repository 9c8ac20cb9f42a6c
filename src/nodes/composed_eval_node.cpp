// composed_eval_node: the composed run's per-stage evaluation; see include/humanoid_skills/ros/composed_eval_runner.h.
#include "nodes/node_main.h"
#include "humanoid_skills/ros/composed_eval_runner.h"

int main(int argc, char** argv) {
  return humanoid_skills::runNode<humanoid_skills::ros_bridge::WhenSimDescribed<humanoid_skills::ros_bridge::ComposedEvalRunner>>(
      argc, argv, "composed_eval_node");
}
