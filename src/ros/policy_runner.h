#pragma once
/// PolicyRunner (policy_node / PolicyNodelet): one policy of config/composition.yaml, answering
/// every BatchState with a BatchAction of the same step on `policies/<name>/action` for the joints
/// the policy claims. Mode `pose`: the scripted PD policy, from `state_joints` alone. Mode `checkpoint`:
/// a trained policy; it builds the unified observation from the state, that step's features and
/// the previous command, and waits for the features of the step and (at most `command_wait`) for
/// the command of the step before.
#include <humanoid_skills/BatchCommand.h>
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/BatchJointState.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/FeatureDescription.h>
#include <ros/ros.h>

#include <memory>
#include <mutex>

#include "control/observation_builder.h"
#include "control/pose_policy.h"
#include "model/robot_model.h"
#include "ros/observation_msgs.h"

namespace humanoid_skills::learning {
class CheckpointPolicy;
}

namespace humanoid_skills::ros_bridge {

class PolicyRunner {
 public:
  PolicyRunner(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~PolicyRunner();

 private:
  void onState(const humanoid_skills::BatchState::ConstPtr& s);          ///< checkpoint mode
  void onJoints(const humanoid_skills::BatchJointState::ConstPtr& s);    ///< pose mode
  void onFeatures(const humanoid_skills::BatchFeatures::ConstPtr& f);
  void onFeatureDescription(const humanoid_skills::FeatureDescription::ConstPtr& d);
  void onCommand(const humanoid_skills::BatchCommand::ConstPtr& c);
  void onCommandTimer(const ros::WallTimerEvent&);
  /// Under mutex_: acts once per step when state_, features_ of that step and the command of the
  /// step before are in; `waited`: command_wait has passed, act without that command.
  void tryAct(bool waited);
  void actCheckpoint();  // under mutex_: state_ and features_ of the same step
  bool validState(const humanoid_skills::BatchState& s) const;

  std::string name_, mode_, checkpoint_;
  bool explore_ = false;
  int episode_length_ = 3000;
  double command_wait_ = 0.05;  ///< s to wait for the previous step's command (below the composer's policy_timeout)
  std::uint64_t acted_step_ = ~0ull, waiting_step_ = ~0ull;  ///< last step acted on; step waiting for its command
  ros::WallTime waiting_since_;
  std::uint64_t seed_ = 0;
  std::vector<int> slots_;
  std::vector<double> tau_max_;
  std::unique_ptr<model::RobotModel> robot_;
  std::unique_ptr<control::PosePolicy> pose_;
  std::unique_ptr<learning::CheckpointPolicy> policy_;
  std::unique_ptr<control::ObservationBuilder> builder_;
  std::mutex mutex_;
  humanoid_skills::BatchState::ConstPtr state_;
  humanoid_skills::BatchFeatures::ConstPtr features_;
  humanoid_skills::BatchCommand::ConstPtr command_;
  std::vector<float> unified_;
  ObservationScratch scratch_;
  ros::Publisher pub_;
  ros::Subscriber sub_, features_sub_, fdesc_sub_, command_sub_;
  ros::WallTimer command_timer_;  ///< checkpoint mode: see tryAct
};

}  // namespace humanoid_skills::ros_bridge
