#pragma once
/// ComposedEvalRunner (composed_eval_node): the composed run's evaluation. Beside the composed
/// pipeline (pipeline.launch trained:=true evaluate_dir:=DIR) it follows one episode per env:
/// grasped (BatchFeatures.success), switched (ownership_switch), stood and walked (the stand
/// milestone of config/reward/standup.yaml computed from the state, whatever graph the pipeline's
/// features run), held at the end (the grasp criterion, the object off the ground and its centre at
/// least held_height high). When every env's first episode has ended (or at max_steps) it writes
/// DIR/evaluation.yaml (composition_success_rate and one rate per stage) and DIR/episodes.csv, and
/// shuts the node down.
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/OwnershipSwitch.h>
#include <ros/ros.h>

#include <deque>
#include <memory>
#include <mutex>
#include <string>

#include "humanoid_skills/reward/batch_scorer.h"
#include "humanoid_skills/reward/composed_episodes.h"
#include "humanoid_skills/ros/sim_robot.h"

namespace humanoid_skills::ros_bridge {

class ComposedEvalRunner {
 public:
  ComposedEvalRunner(ros::NodeHandle nh, ros::NodeHandle pnh, const SimRobot& sim);

 private:
  void onState(const humanoid_skills::BatchState::ConstPtr& s);
  void onFeatures(const humanoid_skills::BatchFeatures::ConstPtr& f);
  void onSwitch(const humanoid_skills::OwnershipSwitch::ConstPtr& m);
  void process(const humanoid_skills::BatchState& s, const humanoid_skills::BatchFeatures& f);
  void write();

  std::shared_ptr<const model::RobotModel> robot_;
  std::unique_ptr<reward::BatchScorer> standup_;
  int stand_index_ = -1;
  std::unique_ptr<reward::ComposedEpisodes> episodes_;
  std::string run_dir_, about_;
  long max_steps_ = 0;
  std::uint64_t dropped_ = 0;
  bool written_ = false;
  std::mutex mutex_;
  std::deque<humanoid_skills::BatchState::ConstPtr> states_;
  ros::Subscriber state_sub_, features_sub_, switch_sub_;
};

}  // namespace humanoid_skills::ros_bridge
