#pragma once
/// ComposerRunner (composer_node / ComposerNodelet): the only writer of `command`. For each state
/// k it waits (up to `policy_timeout`) for features k and the actions k of the running policies,
/// applies switches at the step boundary, merges the owners' actions (finger decoupling, blending,
/// watchdog hold) into the BatchCommand of step k, latches `owner_map`, publishes every switch on
/// `ownership_switch`, and serves `switch_ownership`.
#include <humanoid_skills/BatchAction.h>
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/BatchJointState.h>
#include <humanoid_skills/FeatureDescription.h>
#include <humanoid_skills/SimDescription.h>
#include <humanoid_skills/SwitchOwnership.h>
#include <ros/ros.h>

#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "humanoid_skills/control/composer.h"
#include "humanoid_skills/control/pose_policy.h"
#include "humanoid_skills/model/robot_model.h"
#include "humanoid_skills/ros/sim_robot.h"

namespace humanoid_skills::ros_bridge {

class ComposerRunner {
 public:
  /// Built once the sim has described its robot (WhenSimDescribed; the robot comes from `sim`).
  ComposerRunner(ros::NodeHandle nh, ros::NodeHandle pnh, const SimRobot& sim);
  ~ComposerRunner();

 private:
  void loop();
  void onState(const humanoid_skills::BatchJointState::ConstPtr& m);
  void onFeatures(const humanoid_skills::BatchFeatures::ConstPtr& m);
  void onFeatureDescription(const humanoid_skills::FeatureDescription::ConstPtr& m);
  void onAction(int policy, const humanoid_skills::BatchAction::ConstPtr& m);
  bool onSwitch(humanoid_skills::SwitchOwnership::Request& req, humanoid_skills::SwitchOwnership::Response& res);
  bool ready() const;  // under mutex_
  void publishOwnerMap(std::uint64_t step);

  ros::NodeHandle nh_, pnh_;
  std::shared_ptr<const model::RobotModel> robot_;
  std::unique_ptr<control::Composer> composer_;
  std::unique_ptr<control::FingerDecoupling> decoupling_;
  double policy_timeout_ = 0.2;
  double startup_wait_ = 15.0;  ///< s to wait for the first step's actions (policies load checkpoints)
  bool first_step_ = true;
  ros::Publisher command_pub_, owner_pub_, switch_pub_, layout_pub_;
  ros::Subscriber state_sub_, features_sub_, fdesc_sub_;
  std::vector<ros::Subscriber> action_subs_;
  ros::ServiceServer switch_srv_;

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool dry_run_ = false;
  humanoid_skills::BatchJointState::ConstPtr state_;  ///< the joint part of the state (state_joints)
  humanoid_skills::BatchFeatures::ConstPtr features_;
  std::vector<humanoid_skills::BatchAction::ConstPtr> actions_;
  /// Pose policies run inside the composer (param `hosted_policies`), the way ros_control's
  /// controllers run inside controller_manager: their actions are computed from each state_joints
  /// here, so they need no node and no messages. (policy index, policy)
  std::vector<std::pair<int, control::PosePolicy>> hosted_;
  std::vector<std::string> milestone_names_;
  std::vector<double> tau_max_;
  std::vector<int> rule_milestone_;  ///< per rule: index into BatchFeatures.milestone_reward; -1 none, -2 BatchFeatures.success
  std::vector<bool> was_silent_;
  std::uint64_t last_handled_ = ~0ull;
  std::thread thread_;
  std::atomic<bool> stop_{false};
};

}  // namespace humanoid_skills::ros_bridge
