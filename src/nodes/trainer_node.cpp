// trainer_node: PPO over topics (include/humanoid_skills/ros/trainer_runner.h). SIGINT and SIGTERM stop it after the
// current step; it saves the run directory before exiting (resume with resume:=<run dir>).
#include <csignal>

#include "humanoid_skills/common/malloc_tuning.h"
#include "humanoid_skills/ros/trainer_runner.h"

namespace {
std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "trainer_node", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  ros::NodeHandle nh, pnh("~");
  // The update reallocates weight-sized tensors every mini-batch: keep them in the heap.
  if (!humanoid_skills::keepLargeBlocksInHeap()) ROS_WARN("trainer_node: glibc refused the malloc thresholds; running with its defaults");
  int code = 1;
  try {
    humanoid_skills::ros_bridge::TrainerRunner runner(nh, pnh);
    code = runner.run(g_stop);
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", pnh.getNamespace().c_str(), e.what());
    code = 1;
  }
  ros::shutdown();
  return code;
}
