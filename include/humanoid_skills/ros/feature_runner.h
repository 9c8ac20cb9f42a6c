#pragma once
/// FeatureRunner: the ROS face of BatchScorer, shared by feature_node and the FeatureNodelet.
/// Subscribes `state`, publishes `features` with the same step id and the latched
/// `feature_description`.
#include <humanoid_skills/BatchState.h>
#include <ros/ros.h>

#include <memory>

#include "humanoid_skills/model/robot_model.h"
#include "humanoid_skills/reward/batch_scorer.h"
#include "humanoid_skills/ros/sim_robot.h"

namespace humanoid_skills::ros_bridge {

class FeatureRunner {
 public:
  /// Reads params and builds the scorer; throws ConfigError / ModelLoadError.
  /// Built once the sim has described its robot (WhenSimDescribed; the robot comes from `sim`).
  FeatureRunner(ros::NodeHandle nh, ros::NodeHandle pnh, const SimRobot& sim);

 private:
  void onState(const humanoid_skills::BatchState::ConstPtr& msg);

  ros::NodeHandle nh_, pnh_;
  std::shared_ptr<const model::RobotModel> robot_;
  std::unique_ptr<reward::BatchScorer> scorer_;
  reward::BatchFeaturesData data_;
  ros::Publisher features_pub_, description_pub_;
  ros::Subscriber state_sub_;
  std::uint64_t dropped_ = 0;
};

}  // namespace humanoid_skills::ros_bridge
