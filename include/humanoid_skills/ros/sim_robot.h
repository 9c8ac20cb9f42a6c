#pragma once
/// The robot of the sim a node serves. Every node but the sim takes it from the sim's latched
/// `sim_description` (its URDF and robot YAML text, its variant), not from params of its own: one
/// place says which robot runs, the sim's config (a bag's sim_description serves a replay the same).
#include <humanoid_skills/SimDescription.h>
#include <ros/ros.h>

#include <memory>
#include <mutex>
#include <string>

#include "humanoid_skills/model/robot_model.h"
#include "humanoid_skills/ros/param_loading.h"

namespace humanoid_skills::ros_bridge {

struct SimRobot {
  humanoid_skills::SimDescription::ConstPtr description;
  std::shared_ptr<const model::RobotModel> robot;
};

/// Builds the robot of description `d` (received on `topic`); throws ModelLoadError naming the
/// topic when its robot_description or robot_spec cannot be read or contradict each other.
SimRobot simRobot(const humanoid_skills::SimDescription::ConstPtr& d, const std::string& topic,
                  const std::string& package_root);

/// A fatal error found after a node started (its config contradicts the robot the sim described):
/// logged; a plain node then shuts down and runNode returns 1; in a nodelet manager the nodelet
/// stays loaded and idle (the manager's other nodelets keep running).
void failNode(const std::string& who, const std::string& what, bool in_manager);
/// True once failNode ended a plain node.
bool nodeFailed();

/// Builds Runner(nh, pnh, SimRobot) when the sim's `sim_description` arrives (once), without
/// blocking: a nodelet's onInit must return for its manager to load the sim beside it. Says every
/// 10 s what it waits for.
template <class Runner>
class WhenSimDescribed {
 public:
  WhenSimDescribed(ros::NodeHandle nh, ros::NodeHandle pnh, bool in_manager = false)
      : nh_(nh), pnh_(pnh), in_manager_(in_manager) {
    who_ = pnh_.getNamespace();
    topic_ = nh_.resolveName("sim_description");
    sub_ = nh_.subscribe("sim_description", 1, &WhenSimDescribed::onDescription, this);
    reminder_ = nh_.createWallTimer(ros::WallDuration(10.0), [this](const ros::WallTimerEvent&) {
      std::lock_guard<std::mutex> l(mutex_);
      if (!done_) ROS_WARN("%s: waiting for %s (is sim_node running?)", who_.c_str(), topic_.c_str());
    });
  }
  ~WhenSimDescribed() {
    sub_.shutdown();
    reminder_.stop();
    std::lock_guard<std::mutex> l(mutex_);
    runner_.reset();
  }

 private:
  void onDescription(const humanoid_skills::SimDescription::ConstPtr& d) {
    std::lock_guard<std::mutex> l(mutex_);
    if (done_) {
      if (d->robot_name != robot_name_ || d->num_envs != num_envs_) {
        ROS_ERROR("%s: %s changed (robot %s, %u envs; this node serves %s, %u envs): restart this node",
                  who_.c_str(), topic_.c_str(), d->robot_name.c_str(), d->num_envs, robot_name_.c_str(), num_envs_);
      }
      return;
    }
    done_ = true;
    robot_name_ = d->robot_name;
    num_envs_ = d->num_envs;
    reminder_.stop();
    try {
      runner_ = std::make_unique<Runner>(nh_, pnh_, simRobot(d, topic_, packageRoot(pnh_)));
    } catch (const std::exception& e) {
      failNode(who_, e.what(), in_manager_);
    }
  }

  ros::NodeHandle nh_, pnh_;
  bool in_manager_;
  std::string who_, topic_, robot_name_;
  unsigned num_envs_ = 0;
  ros::Subscriber sub_;
  ros::WallTimer reminder_;
  std::mutex mutex_;
  bool done_ = false;
  std::unique_ptr<Runner> runner_;
};

}  // namespace humanoid_skills::ros_bridge
