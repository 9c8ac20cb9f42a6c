#pragma once
/// PolicyRunner (policy_node / PolicyNodelet): one policy of config/composition.yaml. Mode `pose`:
/// the scripted PD policy. Answers every BatchState with a BatchAction of the same step on
/// `policies/<name>/action` for the joints the policy claims.
#include <humanoid_skills/BatchState.h>
#include <ros/ros.h>

#include <memory>

#include "control/pose_policy.h"
#include "model/robot_model.h"

namespace humanoid_skills::ros_bridge {

class PolicyRunner {
 public:
  PolicyRunner(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void onState(const humanoid_skills::BatchState::ConstPtr& s);

  std::string name_;
  std::unique_ptr<model::RobotModel> robot_;
  std::unique_ptr<control::PosePolicy> pose_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
};

}  // namespace humanoid_skills::ros_bridge
