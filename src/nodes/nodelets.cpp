// Nodelet wrappers: the same cores as the plain nodes, loaded into one manager for zero-copy
// transport (the launch files' manager:= argument). TrainerNodelet: trainer_nodelet.cpp.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "humanoid_skills/ros/render_runner.h"
#include "humanoid_skills/ros/composer_runner.h"
#include "humanoid_skills/ros/feature_runner.h"
#include "humanoid_skills/ros/policy_runner.h"
#include "humanoid_skills/ros/sim_robot.h"
#include "humanoid_skills/ros/sim_runner.h"

namespace humanoid_skills {

class SimNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      runner_ = std::make_unique<ros_bridge::SimRunner>(getNodeHandle(), getMTPrivateNodeHandle(),
                                                        /*shutdown_when_done=*/false);
    } catch (const std::exception& e) {
      NODELET_FATAL("%s: %s", getPrivateNodeHandle().getNamespace().c_str(), e.what());
      throw;
    }
  }
  std::unique_ptr<ros_bridge::SimRunner> runner_;
};

/// Nodelet wrapper of a runner built from (nh, private nh, the sim's robot) once the sim has
/// described its robot; onInit returns at once, so that the manager can load the sim beside it.
template <class Runner>
class RunnerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    runner_ = std::make_unique<ros_bridge::WhenSimDescribed<Runner>>(getMTNodeHandle(), getMTPrivateNodeHandle(),
                                                                    /*in_manager=*/true);
  }
  std::unique_ptr<ros_bridge::WhenSimDescribed<Runner>> runner_;
};
using FeatureNodelet = RunnerNodelet<ros_bridge::FeatureRunner>;
using PolicyNodelet = RunnerNodelet<ros_bridge::PolicyRunner>;
using ComposerNodelet = RunnerNodelet<ros_bridge::ComposerRunner>;
using RenderNodelet = RunnerNodelet<ros_bridge::RenderRunner>;

}  // namespace humanoid_skills

PLUGINLIB_EXPORT_CLASS(humanoid_skills::SimNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(humanoid_skills::PolicyNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(humanoid_skills::ComposerNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(humanoid_skills::FeatureNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(humanoid_skills::RenderNodelet, nodelet::Nodelet)
