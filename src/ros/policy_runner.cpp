#include "humanoid_skills/ros/policy_runner.h"

#include <humanoid_skills/BatchAction.h>

#include <filesystem>

#include "humanoid_skills/common/errors.h"
#ifdef HS_HAVE_TORCH
#include "humanoid_skills/learning/checkpoint_policy.h"
#endif
#include "humanoid_skills/common/yaml_util.h"
#include "humanoid_skills/control/composer.h"
#include "humanoid_skills/ros/observation_msgs.h"
#include "humanoid_skills/ros/param_loading.h"
#include "humanoid_skills/ros/state_check.h"

namespace humanoid_skills::ros_bridge {

PolicyRunner::PolicyRunner(ros::NodeHandle nh, ros::NodeHandle pnh, const SimRobot& sim) {
  const std::string ns = pnh.getNamespace();
  std::string section;
  const bool named_section = pnh.getParam("scenario_section", section) && !section.empty();
  if (!named_section) section = "policy";
  applyScenario(pnh, section, named_section);
  checkKnownKeys(paramsAsYaml(pnh),
                 {"policy", "mode", "explore", "episode_length", "seed", "composition", "checkpoint", "pose_config",
                  "scenario_file", "scenario_section", "package_root"},
                 ns);
  const std::string root = packageRoot(pnh);
  auto path = [&](const std::string& key, const std::string& fallback) { return packagePath(pnh, key, fallback, root); };
  if (!pnh.getParam("policy", name_)) throw ConfigError(ns + "/policy: required (a policy name of the composition file)");
  std::string& mode = mode_;
  pnh.param<std::string>("mode", mode, "pose");
  pnh.param("explore", explore_, false);
  pnh.param("episode_length", episode_length_, 3000);
  int seed = 0;
  pnh.param("seed", seed, 0);
  seed_ = static_cast<std::uint64_t>(seed);
  robot_ = sim.robot;
  const auto comp = control::CompositionConfig::fromYaml(loadYamlFile(path("composition", "config/composition.yaml")),
                                                         *robot_, ns + "/composition");
  const control::PolicyClaim* claim = nullptr;
  for (const auto& p : comp.policies) {
    if (p.name == name_) claim = &p;
  }
  if (!claim) throw ConfigError(ns + "/policy: '" + name_ + "' is not a policy of the composition file");
  slots_ = claim->joints;
  for (int j : robot_->actuatedJoints()) tau_max_.push_back(robot_->joints()[j].effort);
  pub_ = nh.advertise<humanoid_skills::BatchAction>("policies/" + name_ + "/action", 4);
  const auto hints = ros::TransportHints().tcpNoDelay();
  if (mode == "checkpoint") {
#ifndef HS_HAVE_TORCH
    throw ConfigError(ns + "/mode: checkpoint needs libtorch, which this build did not find; use mode pose");
#endif
    checkpoint_ = path("checkpoint", "");
    if (!std::filesystem::exists(checkpoint_)) {
      throw ConfigError(ns + "/checkpoint: '" + checkpoint_ + "' does not exist; train one or use mode pose");
    }
    learning::checkActionMode(learning::readCheckpointMeta(checkpoint_), checkpoint_, control::actionModeName(claim->mode),
                              ns + "/composition (policy '" + name_ + "')");
    sub_ = nh.subscribe("state", 4, &PolicyRunner::onState, this, hints);
    features_sub_ = nh.subscribe("features", 4, &PolicyRunner::onFeatures, this, hints);
    layout_sub_ = nh.subscribe("observation_layout", 1, &PolicyRunner::onLayout, this);
    ROS_INFO("policy_node: '%s' (checkpoint %s, %s) commands %zu joints; waiting for observation_layout",
             name_.c_str(), checkpoint_.c_str(), explore_ ? "exploring" : "mean action", slots_.size());
    return;
  }
  if (mode != "pose") throw ConfigError(ns + "/mode: '" + mode + "'; use pose or checkpoint");
  pose_ = std::make_unique<control::PosePolicy>(control::PosePolicy::fromYaml(
      *robot_, claim->joints, loadYamlFile(path("pose_config", "config/policies/pose.yaml")), ns + "/pose_config"));
  sub_ = nh.subscribe("state_joints", 4, &PolicyRunner::onJoints, this, hints);
  ROS_INFO("policy_node: '%s' (%s) commands %zu joints", name_.c_str(), mode.c_str(), claim->joints.size());
}

PolicyRunner::~PolicyRunner() = default;

bool PolicyRunner::validState(const humanoid_skills::BatchState& s) {
  const std::string why = checkState(s, StateShape::of(*robot_));
  if (why.empty()) return true;
  ++dropped_;
  ROS_WARN_THROTTLE(1.0, "policy_node %s: dropped BatchState %lu (%s); %lu dropped so far", name_.c_str(),
                    static_cast<unsigned long>(s.step), why.c_str(), static_cast<unsigned long>(dropped_));
  return false;
}

void PolicyRunner::onLayout(const humanoid_skills::ObservationLayout::ConstPtr& m) {
#ifdef HS_HAVE_TORCH
  std::lock_guard<std::mutex> l(mutex_);
  control::ObservationLayout layout;
  try {
    layout = layoutFromMsg(*m);
  } catch (const std::exception& e) {
    ROS_ERROR("policy_node %s: %s; the composer holds this policy's joints", name_.c_str(), e.what());
    return;
  }
  std::vector<std::string> joints;
  for (int s : slots_) joints.push_back(robot_->joints()[robot_->actuatedJoints()[s]].name);
  try {
    policy_ = std::make_unique<learning::CheckpointPolicy>(checkpoint_, layout, joints, 1, seed_);
  } catch (const std::exception& e) {
    ROS_ERROR("policy_node %s: %s; the composer holds this policy's joints", name_.c_str(), e.what());
    policy_.reset();
    return;
  }
  layout_ = layout;
  builder_.reset();  // built at the first state, which says the sim's step
  ROS_INFO("policy_node %s: checkpoint loaded (scenario '%s', iteration %ld, control step %g s), %zu of %d observation "
           "entries", name_.c_str(), policy_->meta().scenario.c_str(), policy_->meta().iteration, policy_->meta().control_dt,
           static_cast<std::size_t>(policy_->meta().config.obs_dim), layout.size());
#else
  (void)m;
#endif
}

void PolicyRunner::onFeatures(const humanoid_skills::BatchFeatures::ConstPtr& f) {
  std::lock_guard<std::mutex> l(mutex_);
  const std::string why = featuresError(*f, kAnyCount, kAnyCount, kAnyCount);
  if (!why.empty()) {
    ROS_WARN_THROTTLE(1.0, "policy_node %s: dropped BatchFeatures %lu (%s)", name_.c_str(), static_cast<unsigned long>(f->step),
                      why.c_str());
    return;
  }
  features_ = f;
  tryAct();
}

void PolicyRunner::tryAct() {
  if (!state_ || !features_ || features_->step != state_->step || state_->step == acted_step_) return;
  acted_step_ = state_->step;
  actCheckpoint();
}

void PolicyRunner::actCheckpoint() {
#ifdef HS_HAVE_TORCH
  if (!policy_) return;
  const auto& s = *state_;
  const std::size_t n = s.num_envs;
  if (!builder_) {
    // A policy trained at a longer control step than the sim's holds each action for `every_` states,
    // as its training's physics substeps held it; its episode_length (the progress input) counts its
    // own control steps.
    try {
      every_ = learning::controlEvery(policy_->meta(), s.dt, "this run's sim");
    } catch (const std::exception& e) {
      ROS_ERROR("policy_node %s: %s; the composer holds this policy's joints", name_.c_str(), e.what());
      policy_.reset();
      return;
    }
    builder_ = std::make_unique<control::ObservationBuilder>(*robot_, layout_, s.dt, episode_length_ * every_);
    if (every_ > 1) ROS_INFO("policy_node %s: holds each action for %d states of %g s", name_.c_str(), every_, s.dt);
  }
  // Between its control steps the held action goes out again under this state's step.
  if (every_ > 1 && held_ && held_->num_envs == s.num_envs && s.step % static_cast<std::uint64_t>(every_) != 0) {
    humanoid_skills::BatchAction::Ptr a(new humanoid_skills::BatchAction(*held_));
    a->header = s.header;
    a->step = s.step;
    pub_.publish(a);
    return;
  }
  unified_.resize(n * builder_->layout().size());
  if (features_->num_envs != s.num_envs || features_->representation.size() != n * builder_->representationSize()) {
    ROS_WARN_THROTTLE(1.0, "policy_node %s: features of step %lu do not fit its state (%u envs, %zu representation "
                      "entries); not acted on", name_.c_str(), static_cast<unsigned long>(s.step), features_->num_envs,
                      features_->representation.size());
    return;
  }
  buildUnified(*builder_, s, *features_, unified_.data());
  humanoid_skills::BatchAction::Ptr a(new humanoid_skills::BatchAction);
  a->header = s.header;
  a->step = s.step;
  a->policy = name_;
  a->num_envs = s.num_envs;
  a->joints.assign(slots_.begin(), slots_.end());
  a->action.resize(n * slots_.size());
  policy_->act(unified_.data(), static_cast<int>(n), explore_, a->action.data());
  if (publishChecked(a)) held_ = a;
#endif
}

bool PolicyRunner::publishChecked(const humanoid_skills::BatchAction::Ptr& a) {
  // Outputs are checked before they leave: an action with a non-finite entry is not published (the
  // composer's watchdog holds the joints of a silent policy) and is counted.
  for (float x : a->action) {
    if (!std::isfinite(x)) {
      ++dropped_actions_;
      ROS_WARN_THROTTLE(1.0, "policy_node %s: action of step %lu not published: non-finite entries (%lu so far)",
                        name_.c_str(), static_cast<unsigned long>(a->step), static_cast<unsigned long>(dropped_actions_));
      return false;
    }
  }
  pub_.publish(a);
  return true;
}

void PolicyRunner::onState(const humanoid_skills::BatchState::ConstPtr& s) {
  std::lock_guard<std::mutex> l(mutex_);
  if (!validState(*s)) return;
  state_ = s;
  tryAct();
}

void PolicyRunner::onJoints(const humanoid_skills::BatchJointState::ConstPtr& s) {
  const std::size_t n = s->num_envs, j = s->num_joints;
  const std::string why = jointStateError(*s, 0, robot_->movingJoints().size(), true);
  if (!why.empty()) {
    ROS_WARN_THROTTLE(1.0, "policy_node %s: dropped BatchJointState %lu (%s)", name_.c_str(),
                      static_cast<unsigned long>(s->step), why.c_str());
    return;
  }
  humanoid_skills::BatchAction::Ptr a(new humanoid_skills::BatchAction);
  a->header = s->header;
  a->step = s->step;
  a->policy = name_;
  a->num_envs = s->num_envs;
  a->joints.assign(pose_->slots().begin(), pose_->slots().end());
  a->action.resize(n * pose_->slots().size());
  pose_->compute(static_cast<int>(n), static_cast<int>(j), s->joint_position.data(), s->joint_velocity.data(),
                 a->action.data());
  publishChecked(a);
}

}  // namespace humanoid_skills::ros_bridge
