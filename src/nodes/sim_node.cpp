// sim_node: N humanoid envs in ODE, published as one BatchState per step (see README, docs/design_notes.md).
#include "nodes/node_main.h"
#include "humanoid_skills/ros/sim_runner.h"

int main(int argc, char** argv) {
  return humanoid_skills::runNode<humanoid_skills::ros_bridge::SimRunner>(argc, argv, "sim_node",
                                                                         /*shutdown_when_done=*/true);
}
