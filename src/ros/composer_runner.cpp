#include "humanoid_skills/ros/composer_runner.h"
#include "humanoid_skills/ros/state_check.h"

#include <humanoid_skills/BatchCommand.h>
#include <humanoid_skills/ObservationLayout.h>
#include <humanoid_skills/OwnerMap.h>
#include <humanoid_skills/OwnershipSwitch.h>

#include <algorithm>
#include <filesystem>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/yaml_util.h"
#include "humanoid_skills/control/observation_layout.h"
#include "humanoid_skills/ros/observation_msgs.h"
#include "humanoid_skills/ros/param_loading.h"

namespace humanoid_skills::ros_bridge {

ComposerRunner::ComposerRunner(ros::NodeHandle nh, ros::NodeHandle pnh, const SimRobot& sim) : nh_(nh), pnh_(pnh) {
  const std::string ns = pnh_.getNamespace();
  applyScenario(pnh_, "composer");
  checkKnownKeys(paramsAsYaml(pnh_),
                 {"num_envs", "policy_timeout", "startup_wait", "composition", "decoupling", "decoupling_schedule",
                  "pose_config", "hosted_policies", "dry_run", "scenario_file", "package_root"},
                 ns);
  const std::string root = packageRoot(pnh_);
  auto path = [&](const std::string& key, const std::string& fallback) { return packagePath(pnh_, key, fallback, root); };
  robot_ = sim.robot;
  const int num_envs = static_cast<int>(sim.description->num_envs);
  int asked_envs = num_envs;  // optional: a launch file may state it; it must be the sim's
  if (pnh_.getParam("num_envs", asked_envs) && asked_envs != num_envs) {
    throw ConfigError(ns + "/num_envs: " + std::to_string(asked_envs) + ", but the sim runs " + std::to_string(num_envs) +
                      " envs; leave num_envs unset (the composer takes the sim's)");
  }
  pnh_.param("policy_timeout", policy_timeout_, policy_timeout_);
  pnh_.param("startup_wait", startup_wait_, startup_wait_);
  if (!(policy_timeout_ > 0)) throw ConfigError(ns + "/policy_timeout: must be > 0 s");
  auto cfg = control::CompositionConfig::fromYaml(loadYamlFile(path("composition", "config/composition.yaml")), *robot_,
                                                  ns + "/composition");
  const int na = static_cast<int>(robot_->actuatedJoints().size());
  composer_ = std::make_unique<control::Composer>(cfg, num_envs, na);
  YAML::Node dyaml = loadYamlFile(path("decoupling", "config/decoupling.yaml"));
  std::string schedule;  // a scenario picks the schedule (D(1) individual, D(5) group, No D none)
  if (pnh_.getParam("decoupling_schedule", schedule) && !schedule.empty()) dyaml["schedule"] = schedule;
  const auto dcfg = control::DecouplingConfig::fromYaml(dyaml, ns + "/decoupling");
  decoupling_ = std::make_unique<control::FingerDecoupling>(*robot_, dcfg);
  tau_max_.assign(sim.description->torque_limits.begin(), sim.description->torque_limits.end());
  actions_.resize(cfg.policies.size());
  was_silent_.assign(cfg.policies.size(), false);
  // Hosted pose policies: a list, or one string of names (launch args).
  const std::vector<std::string> hosted = nameList(paramsAsYaml(pnh_), "hosted_policies", {}, ns);
  if (!hosted.empty()) {
    const YAML::Node pose = loadYamlFile(path("pose_config", "config/policies/pose.yaml"));
    for (const auto& name : hosted) {
      const auto it = std::find_if(cfg.policies.begin(), cfg.policies.end(), [&](const auto& p) { return p.name == name; });
      if (it == cfg.policies.end()) {
        throw ConfigError(ns + "/hosted_policies: '" + name + "' is not a policy of the composition file");
      }
      hosted_.emplace_back(static_cast<int>(it - cfg.policies.begin()),
                           control::PosePolicy::fromYaml(*robot_, it->joints, pose, ns + "/pose_config"));
    }
  }

  // Dry run (replay of a bag): decisions are recomputed and published, the command goes to
  // dry_run/command, so nothing drives a sim.
  pnh_.param("dry_run", dry_run_, false);
  command_pub_ = nh_.advertise<humanoid_skills::BatchCommand>(dry_run_ ? "dry_run/command" : "command", 4);
  owner_pub_ = nh_.advertise<humanoid_skills::OwnerMap>("owner_map", 1, true);
  switch_pub_ = nh_.advertise<humanoid_skills::OwnershipSwitch>("ownership_switch", 64);
  layout_pub_ = nh_.advertise<humanoid_skills::ObservationLayout>("observation_layout", 1, true);
  const auto hints = ros::TransportHints().tcpNoDelay();
  state_sub_ = nh_.subscribe("state_joints", 4, &ComposerRunner::onState, this, hints);
  features_sub_ = nh_.subscribe("features", 4, &ComposerRunner::onFeatures, this, hints);
  fdesc_sub_ = nh_.subscribe("feature_description", 1, &ComposerRunner::onFeatureDescription, this);
  for (std::size_t p = 0; p < cfg.policies.size(); ++p) {
    if (std::any_of(hosted_.begin(), hosted_.end(), [&](const auto& h) { return h.first == static_cast<int>(p); })) continue;
    action_subs_.push_back(nh_.subscribe<humanoid_skills::BatchAction>(
        "policies/" + cfg.policies[p].name + "/action", 4,
        [this, p](const humanoid_skills::BatchAction::ConstPtr& m) { onAction(static_cast<int>(p), m); }, ros::VoidPtr(),
        hints));
  }
  switch_srv_ = nh_.advertiseService("switch_ownership", &ComposerRunner::onSwitch, this);
  publishOwnerMap(0);
  thread_ = std::thread([this] { loop(); });
  ROS_INFO("composer_node: %zu policies (%zu hosted pose policies), %zu rules, %d envs, decoupling %s%s",
           cfg.policies.size(), hosted_.size(), cfg.rules.size(), num_envs,
           dcfg.schedule == control::DecouplingSchedule::None ? "none" : "on",
           dry_run_ ? "; DRY RUN: the command goes to dry_run/command, nothing drives a sim" : "");
}

ComposerRunner::~ComposerRunner() {
  stop_ = true;
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void ComposerRunner::onState(const humanoid_skills::BatchJointState::ConstPtr& m) {
  std::lock_guard<std::mutex> l(mutex_);
  const std::string why = jointStateError(*m, composer_->numEnvs(), tau_max_.size(), false);
  if (!why.empty()) {
    ROS_WARN_THROTTLE(1.0, "composer_node: dropped BatchJointState %lu (%s; this composer: %d envs x %zu actuated joints)",
                      static_cast<unsigned long>(m->step), why.c_str(), composer_->numEnvs(), tau_max_.size());
    return;
  }
  state_ = m;
  for (const auto& [p, pose] : hosted_) {
    humanoid_skills::BatchAction::Ptr a(new humanoid_skills::BatchAction);
    a->header = m->header;
    a->step = m->step;
    a->policy = composer_->config().policies[p].name;
    a->num_envs = m->num_envs;
    a->joints.assign(pose.slots().begin(), pose.slots().end());
    a->action.resize(static_cast<std::size_t>(m->num_envs) * pose.slots().size());
    pose.compute(static_cast<int>(m->num_envs), static_cast<int>(m->num_joints), m->joint_position.data(),
                 m->joint_velocity.data(), a->action.data());
    actions_[p] = a;
  }
  cv_.notify_all();
}

void ComposerRunner::onFeatures(const humanoid_skills::BatchFeatures::ConstPtr& m) {
  std::lock_guard<std::mutex> l(mutex_);
  // The rules index milestone_reward by the feature_description's milestones: a message of other
  // counts is dropped (before the description arrives, its own counts must at least agree).
  const std::string why = featuresError(*m, composer_->numEnvs(), milestone_names_.empty() ? kAnyCount : milestone_names_.size(),
                                        kAnyCount);
  if (!why.empty()) {
    ROS_WARN_THROTTLE(1.0, "composer_node: dropped BatchFeatures %lu (%s)", static_cast<unsigned long>(m->step), why.c_str());
    return;
  }
  features_ = m;
  cv_.notify_all();
}

namespace {
/// A rule on `grasp_success` reads BatchFeatures.success (docs/method.md §4: finger-object, object-finger
/// proximity and encapsulation passed by one hand), 1 when it holds, unless a milestone has that name.
const char* const kGraspSuccess = "grasp_success";
constexpr int kGraspSuccessIndex = -2;
}  // namespace

void ComposerRunner::onFeatureDescription(const humanoid_skills::FeatureDescription::ConstPtr& m) {
  std::lock_guard<std::mutex> l(mutex_);
  // The unified observation layout follows from the robot and the representation size; it is built
  // here only, and every policy node and the trainer read it from observation_layout.
  const int rep = m->representation == "none" ? 0 : static_cast<int>(m->representation_names.size());
  layout_pub_.publish(layoutToMsg(control::ObservationLayout::build(*robot_, rep, m->representation)));
  milestone_names_ = m->milestone_names;
  rule_milestone_.clear();
  for (const auto& r : composer_->config().rules) {
    auto it = std::find(milestone_names_.begin(), milestone_names_.end(), r.milestone);
    if (r.milestone == kGraspSuccess && it == milestone_names_.end()) {
      rule_milestone_.push_back(kGraspSuccessIndex);  // BatchFeatures.success, 0 or 1
    } else if (it == milestone_names_.end()) {
      ROS_ERROR("composer_node: rule '%s' reads milestone '%s', which feature_node does not publish; the rule "
                "never triggers", r.name.c_str(), r.milestone.c_str());
      rule_milestone_.push_back(-1);
    } else {
      rule_milestone_.push_back(static_cast<int>(it - milestone_names_.begin()));
    }
  }
}

void ComposerRunner::onAction(int p, const humanoid_skills::BatchAction::ConstPtr& m) {
  std::lock_guard<std::mutex> l(mutex_);
  const auto& claim = composer_->config().policies[p].joints;
  if (m->num_envs != static_cast<unsigned>(composer_->numEnvs()) || m->action.size() != m->num_envs * claim.size()) {
    ROS_WARN_THROTTLE(1.0, "composer_node: dropped a BatchAction of '%s' for step %lu: %zu values, expected %d x %zu",
                      composer_->config().policies[p].name.c_str(), static_cast<unsigned long>(m->step),
                      m->action.size(), composer_->numEnvs(), claim.size());
    return;
  }
  for (float x : m->action) {
    if (!std::isfinite(x)) {
      ROS_WARN_THROTTLE(1.0, "composer_node: dropped a BatchAction of '%s' with NaN/Inf",
                        composer_->config().policies[p].name.c_str());
      return;
    }
  }
  actions_[p] = m;
  cv_.notify_all();
}

bool ComposerRunner::onSwitch(humanoid_skills::SwitchOwnership::Request& req, humanoid_skills::SwitchOwnership::Response& res) {
  std::lock_guard<std::mutex> l(mutex_);
  control::SwitchRequest r{req.start_policies, req.stop_policies,
                           req.strictness == humanoid_skills::SwitchOwnership::Request::BEST_EFFORT
                               ? control::Strictness::BestEffort
                               : control::Strictness::Strict};
  const auto plan = composer_->requestSwitch(req.env, r);
  res.ok = plan.ok;
  res.message = plan.ok ? (plan.message.empty() ? "applied at the next step boundary" : plan.message) : plan.message;
  return true;
}

bool ComposerRunner::ready() const {
  if (!state_ || state_->step == last_handled_) return false;
  const std::uint64_t k = state_->step;
  if (!features_ || features_->step != k) return false;
  // Every policy that owns a joint somewhere must have answered this step, except those the
  // watchdog already holds (waiting on them would slow every step by policy_timeout).
  for (std::size_t p = 0; p < actions_.size(); ++p) {
    bool owns = false;
    for (int e = 0; e < composer_->numEnvs() && !owns; ++e) owns = composer_->active(e)[p];
    if (owns && !was_silent_[p] && (!actions_[p] || actions_[p]->step != k)) return false;
  }
  return true;
}

void ComposerRunner::publishOwnerMap(std::uint64_t step) {
  humanoid_skills::OwnerMap m;
  m.header.stamp = ros::Time::now();
  m.step = step;
  for (const auto& p : composer_->config().policies) m.policies.push_back(p.name);
  m.num_envs = composer_->numEnvs();
  m.num_joints = tau_max_.size();
  for (int e = 0; e < composer_->numEnvs(); ++e) {
    for (int o : composer_->owners(e)) m.owner.push_back(static_cast<std::int16_t>(o));
  }
  owner_pub_.publish(m);
}

void ComposerRunner::loop() {
  while (!stop_ && ros::ok()) {
    std::unique_lock<std::mutex> l(mutex_);
    // A new state: wait for its features and actions, at most policy_timeout.
    cv_.wait_for(l, std::chrono::milliseconds(100), [&] { return stop_ || (state_ && state_->step != last_handled_); });
    if (stop_) break;
    if (!state_ || state_->step == last_handled_) continue;
    const std::uint64_t k = state_->step;
    // The first step waits longer: policy nodes may still be loading their checkpoints.
    const double wait = first_step_ ? startup_wait_ : policy_timeout_;
    cv_.wait_for(l, std::chrono::duration<double>(wait), [&] { return stop_ || ready() || (state_ && state_->step != k); });
    first_step_ = false;
    if (stop_) break;
    const auto state = state_;
    if (state->step != k) continue;  // a newer state arrived; handle that one
    last_handled_ = k;
    const int n = composer_->numEnvs();
    const std::size_t nr = composer_->config().rules.size();
    // Rule inputs: the milestone rewards of this step (zeros when features are missing).
    std::vector<float> values(n * nr, 0.f);
    const bool have_features = features_ && features_->step == k && !rule_milestone_.empty();
    if (have_features) {
      const std::size_t m = features_->num_milestones;
      for (int e = 0; e < n; ++e) {
        for (std::size_t r = 0; r < nr; ++r) {
          const int idx = rule_milestone_[r];
          if (idx >= 0 && static_cast<std::size_t>(idx) < m && features_->milestone_reward.size() == n * m) {
            values[e * nr + r] = features_->milestone_reward[e * m + idx];
          }
          if (idx == kGraspSuccessIndex && features_->success.size() == static_cast<std::size_t>(n)) {
            values[e * nr + r] = features_->success[e] ? 1.f : 0.f;
          }
        }
      }
    } else if (nr > 0) {  // a composition without rules needs no features
      ROS_WARN_THROTTLE(2.0, "composer_node: no features for step %lu within %.2f s; switch rules skip this step",
                        static_cast<unsigned long>(k), policy_timeout_);
    }
    const auto events = composer_->boundary(k, values, state->episode_start.data());
    for (std::size_t p = 0; p < actions_.size(); ++p) {
      if (actions_[p] && actions_[p]->step <= k) composer_->setActions(static_cast<int>(p), actions_[p]->step, actions_[p]->action.data(), actions_[p]->action.size());
    }
    // Actuated joint velocities (the first A joints of the state) for the hold.
    const std::size_t na = tau_max_.size(), nj = state->num_joints;
    std::vector<float> q(n * na), qd(n * na);
    for (int e = 0; e < n; ++e) {
      for (std::size_t j = 0; j < na; ++j) {
        q[e * na + j] = state->joint_position[e * nj + j];
        qd[e * na + j] = state->joint_velocity[e * nj + j];
      }
    }
    humanoid_skills::BatchCommand::Ptr cmd(new humanoid_skills::BatchCommand);
    cmd->header.stamp = ros::Time::now();
    cmd->step = k;
    cmd->num_envs = n;
    cmd->num_joints = na;
    cmd->effort.resize(n * na);
    if (composer_->hasPdPolicy()) {
      cmd->pd_target.resize(n * na);
      cmd->pd_mask.resize(n * na);
    }
    composer_->merge(k, q.data(), qd.data(), tau_max_, state->episode_step.data(), decoupling_.get(), cmd->effort.data(),
                     cmd->pd_target.empty() ? nullptr : cmd->pd_target.data(), cmd->pd_mask.empty() ? nullptr : cmd->pd_mask.data());
    cmd->held_joint_steps = composer_->heldJointSteps();
    cmd->action_step = composer_->actionSteps();
    for (const bool s : composer_->silent()) cmd->policy_held.push_back(s ? 1 : 0);
    for (std::size_t p = 0; p < actions_.size(); ++p) {
      const bool silent = composer_->silent()[p];
      bool owns = false;
      for (int e = 0; e < n && !owns; ++e) owns = composer_->active(e)[p];
      if (silent && owns && !was_silent_[p]) {
        ROS_WARN("composer_node: policy '%s' is silent for more than %d steps: its joints hold with damping "
                 "(%lu env-joint-steps held so far)",
                 composer_->config().policies[p].name.c_str(), composer_->config().watchdog_steps,
                 static_cast<unsigned long>(composer_->heldJointSteps()));
      }
      was_silent_[p] = silent && owns;
    }
    std::vector<std::string> names = milestone_names_;
    std::vector<float> milestone_rows;
    if (have_features) milestone_rows = features_->milestone_reward;
    l.unlock();
    command_pub_.publish(cmd);
    for (const auto& ev : events) {
      humanoid_skills::OwnershipSwitch s;
      s.header.stamp = ros::Time::now();
      s.step = ev.step;
      s.env = ev.env;
      s.trigger = ev.trigger;
      s.trigger_value = static_cast<float>(ev.trigger_value);
      s.joints.assign(ev.joints.begin(), ev.joints.end());
      for (int f : ev.from) s.from_policy.push_back(f >= 0 ? composer_->config().policies[f].name : "");
      for (int t : ev.to) s.to_policy.push_back(t >= 0 ? composer_->config().policies[t].name : "");
      s.score_names = names;
      const std::size_t m = names.size();
      if (milestone_rows.size() == n * m) s.scores.assign(milestone_rows.begin() + ev.env * m, milestone_rows.begin() + (ev.env + 1) * m);
      switch_pub_.publish(s);
      ROS_INFO("composer_node: step %lu env %d: %s moved %zu joints", static_cast<unsigned long>(ev.step), ev.env,
               ev.trigger.c_str(), ev.joints.size());
    }
    if (!events.empty()) {
      std::lock_guard<std::mutex> g(mutex_);
      publishOwnerMap(k);
    }
  }
}

}  // namespace humanoid_skills::ros_bridge
