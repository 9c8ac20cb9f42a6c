// Nodelet wrappers: the same cores as the plain nodes, loaded into one manager for zero-copy
// transport (launch/*_nodelets.launch).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "ros/feature_runner.h"
#include "ros/sim_runner.h"

namespace humanoid_skills {

class SimNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      runner_ = std::make_unique<ros_bridge::SimRunner>(getNodeHandle(), getMTPrivateNodeHandle(),
                                                        /*shutdown_when_done=*/false);
      runner_->start();
    } catch (const std::exception& e) {
      NODELET_FATAL("%s: %s", getPrivateNodeHandle().getNamespace().c_str(), e.what());
      throw;
    }
  }
  std::unique_ptr<ros_bridge::SimRunner> runner_;
};

class FeatureNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      runner_ = std::make_unique<ros_bridge::FeatureRunner>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s: %s", getPrivateNodeHandle().getNamespace().c_str(), e.what());
      throw;
    }
  }
  std::unique_ptr<ros_bridge::FeatureRunner> runner_;
};

}  // namespace humanoid_skills

PLUGINLIB_EXPORT_CLASS(humanoid_skills::SimNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(humanoid_skills::FeatureNodelet, nodelet::Nodelet)
