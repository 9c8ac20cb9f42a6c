#pragma once
/// PolicyRunner (policy_node / PolicyNodelet): one policy of config/composition.yaml, answering
/// every BatchState with a BatchAction of the same step on `policies/<name>/action` for the joints
/// the policy claims. Mode `pose`: the scripted PD policy, from `state_joints` alone. Mode `checkpoint`:
/// a trained policy; it builds the unified observation from the state (which carries the action the
/// sim applied in the step before) and that step's features, and acts once both are in. A checkpoint
/// trained at a longer control step (sidecar control_dt, a whole multiple of the sim's dt) acts on
/// every control_dt / dt-th state and sends its held action again on the states between.
#include <humanoid_skills/BatchAction.h>
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/BatchJointState.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/ObservationLayout.h>
#include <ros/ros.h>

#include <memory>
#include <mutex>

#include "humanoid_skills/control/observation_builder.h"
#include "humanoid_skills/control/pose_policy.h"
#include "humanoid_skills/model/robot_model.h"
#include "humanoid_skills/ros/observation_msgs.h"
#include "humanoid_skills/ros/sim_robot.h"

namespace humanoid_skills::learning {
class CheckpointPolicy;
}

namespace humanoid_skills::ros_bridge {

class PolicyRunner {
 public:
  /// Built once the sim has described its robot (WhenSimDescribed; the robot comes from `sim`).
  PolicyRunner(ros::NodeHandle nh, ros::NodeHandle pnh, const SimRobot& sim);
  ~PolicyRunner();

 private:
  void onState(const humanoid_skills::BatchState::ConstPtr& s);          ///< checkpoint mode
  void onJoints(const humanoid_skills::BatchJointState::ConstPtr& s);    ///< pose mode
  void onFeatures(const humanoid_skills::BatchFeatures::ConstPtr& f);
  void onLayout(const humanoid_skills::ObservationLayout::ConstPtr& m);
  /// Under mutex_: acts once per step when state_ and features_ of that step are in.
  void tryAct();
  /// Publishes `a` unless an entry is non-finite (then counts it in dropped_actions_ and returns false).
  bool publishChecked(const humanoid_skills::BatchAction::Ptr& a);
  void actCheckpoint();  // under mutex_: state_ and features_ of the same step
  /// stateError / non-finite check; counts and warns on a dropped state.
  bool validState(const humanoid_skills::BatchState& s);

  std::string name_, mode_, checkpoint_;
  bool explore_ = false;
  int episode_length_ = 3000;  ///< the policy's training episode length in its own control steps
  int every_ = 1;               ///< states per control step of the checkpoint (its control_dt / the sim's dt)
  std::uint64_t acted_step_ = ~0ull;  ///< last step acted on
  std::uint64_t dropped_actions_ = 0;  ///< actions not published for non-finite entries
  std::uint64_t dropped_ = 0;         ///< states dropped by validState
  std::uint64_t seed_ = 0;
  std::vector<int> slots_;
  std::vector<double> tau_max_;
  std::shared_ptr<const model::RobotModel> robot_;
  std::unique_ptr<control::PosePolicy> pose_;
  std::unique_ptr<learning::CheckpointPolicy> policy_;
  control::ObservationLayout layout_;
  std::unique_ptr<control::ObservationBuilder> builder_;  ///< built at the first state (its dt)
  humanoid_skills::BatchAction::Ptr held_;  ///< the last action computed (held between control steps)
  std::mutex mutex_;
  humanoid_skills::BatchState::ConstPtr state_;
  humanoid_skills::BatchFeatures::ConstPtr features_;
  std::vector<float> unified_;
  ros::Publisher pub_;
  ros::Subscriber sub_, features_sub_, layout_sub_;
};

}  // namespace humanoid_skills::ros_bridge
