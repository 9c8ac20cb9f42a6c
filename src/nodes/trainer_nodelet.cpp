// TrainerNodelet: trainer_node as a nodelet. The training loop runs on a thread of its own (it
// spins its own callback queue); unloading the nodelet or shutting the manager down stops it after
// the current step, and it saves the run before the thread ends, as trainer_node does on SIGINT.
// Load it into a manager of its own: in the manager of its sim worker it does not receive the
// worker's latched sim_description (a second in-process subscriber of a latched topic; measured
// 2026-12-20), and waits for it until wait_timeout.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <atomic>
#include <memory>
#include <thread>

#include "humanoid_skills/ros/trainer_runner.h"

namespace humanoid_skills {

class TrainerNodelet : public nodelet::Nodelet {
 public:
  ~TrainerNodelet() override {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

 private:
  void onInit() override {
    // The runner is built on its own thread, after onInit has returned.
    const ros::NodeHandle nh = getNodeHandle(), pnh = getPrivateNodeHandle();
    thread_ = std::thread([this, nh, pnh] {
      try {
        runner_ = std::make_unique<ros_bridge::TrainerRunner>(nh, pnh);
        const int code = runner_->run(stop_);
        NODELET_INFO("trainer finished (exit code %d); the nodelet stays loaded until it is unloaded", code);
      } catch (const std::exception& e) {
        NODELET_FATAL("%s: %s", getPrivateNodeHandle().getNamespace().c_str(), e.what());
      }
    });
  }
  std::unique_ptr<ros_bridge::TrainerRunner> runner_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace humanoid_skills

PLUGINLIB_EXPORT_CLASS(humanoid_skills::TrainerNodelet, nodelet::Nodelet)
