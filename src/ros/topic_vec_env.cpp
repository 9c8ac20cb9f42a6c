#include "humanoid_skills/ros/topic_vec_env.h"

#include <humanoid_skills/BatchAction.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/join.h"
#include "humanoid_skills/ros/observation_msgs.h"
#include "humanoid_skills/ros/sim_robot.h"
#include "humanoid_skills/ros/state_check.h"

namespace humanoid_skills::ros_bridge {
using Clock = std::chrono::steady_clock;

namespace {
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
}  // namespace

TopicVecEnv::TopicVecEnv(ros::NodeHandle nh, ros::CallbackQueue& queue, const std::vector<std::string>& workers,
                         const std::string& policy, double wait_timeout, const std::atomic<bool>& stop)
    : nh_(nh), queue_(queue), policy_(policy), wait_timeout_(wait_timeout), stop_(stop) {
  workers_.resize(workers.size());  // no reallocation after this: the callbacks hold pointers
  const auto hints = ros::TransportHints().tcpNoDelay();
  for (std::size_t i = 0; i < workers.size(); ++i) {
    Worker* w = &workers_[i];
    w->ns = workers[i];
    ros::NodeHandle wn(nh_, w->ns);
    w->state_sub = wn.subscribe<humanoid_skills::BatchState>(
        "state", 4, [this, w](const humanoid_skills::BatchState::ConstPtr& m) { onState(*w, m); }, ros::VoidConstPtr(), hints);
    w->features_sub = wn.subscribe<humanoid_skills::BatchFeatures>(
        "features", 4, [this, w](const humanoid_skills::BatchFeatures::ConstPtr& m) { onFeatures(*w, m); },
        ros::VoidConstPtr(), hints);
    w->sdesc_sub = wn.subscribe<humanoid_skills::SimDescription>(
        "sim_description", 1, [w](const humanoid_skills::SimDescription::ConstPtr& m) { w->sdesc = m; });
    w->fdesc_sub = wn.subscribe<humanoid_skills::FeatureDescription>(
        "feature_description", 1, [w](const humanoid_skills::FeatureDescription::ConstPtr& m) { w->fdesc = m; });
    w->layout_sub = wn.subscribe<humanoid_skills::ObservationLayout>(
        "observation_layout", 1, [w](const humanoid_skills::ObservationLayout::ConstPtr& m) { w->layout = m; });
    w->action_pub = wn.advertise<humanoid_skills::BatchAction>("policies/" + policy_ + "/action", 4);
  }
}

void TopicVecEnv::onState(Worker& w, const humanoid_skills::BatchState::ConstPtr& m) {
  if (!described_) {  // nothing to check it against yet: kept, checked by waitDescriptions
    w.state = m;
    return;
  }
  const std::string why = checkState(*m, StateShape::of(*robot_, w.sdesc->num_envs));
  if (!why.empty()) {
    ++dropped_;
    ROS_WARN_THROTTLE(2.0, "trainer_node: worker '%s': dropped BatchState %lu (%s); %lu dropped so far", w.ns.c_str(),
                      static_cast<unsigned long>(m->step), why.c_str(), static_cast<unsigned long>(dropped_));
    return;
  }
  w.state = m;
}

void TopicVecEnv::onFeatures(Worker& w, const humanoid_skills::BatchFeatures::ConstPtr& m) {
  if (!described_) {
    w.features = m;
    return;
  }
  std::string why = featuresError(*m, w.sdesc->num_envs, w.fdesc->milestone_names.size(), static_cast<std::size_t>(rep_));
  if (why.empty() && (m->reward.empty() || (!w.fdesc->milestone_names.empty() && m->milestone_passed.empty()) ||
                      (rep_ > 0 && m->representation.empty()))) {
    why = "reward, milestone_passed or representation is empty";
  }
  if (!why.empty()) {
    ++dropped_;
    ROS_WARN_THROTTLE(2.0, "trainer_node: worker '%s': dropped BatchFeatures %lu (%s); %lu dropped so far", w.ns.c_str(),
                      static_cast<unsigned long>(m->step), why.c_str(), static_cast<unsigned long>(dropped_));
    return;
  }
  w.features = m;
}

bool TopicVecEnv::waitDescriptions() {
  const auto t0 = Clock::now();
  while (ros::ok() && !stop_) {
    queue_.callAvailable(ros::WallDuration(0.05));
    bool all = true;
    for (const auto& w : workers_) all = all && w.sdesc && w.fdesc && w.layout;
    if (all) break;
    if (seconds(t0, Clock::now()) > wait_timeout_) {
      for (const auto& w : workers_) {
        const char* missing = !w.sdesc ? "sim_description (its sim_node)"
                              : !w.fdesc ? "feature_description (its feature_node)"
                              : !w.layout ? "observation_layout (its composer_node)" : nullptr;
        if (missing) {
          ROS_ERROR("trainer_node: worker '%s' published no %s within %.0f s; is it running?", w.ns.c_str(), missing,
                    wait_timeout_);
        }
      }
      return false;
    }
  }
  if (stop_ || !ros::ok()) return false;
  const auto& f0 = *workers_[0].fdesc;
  num_envs_ = 0;
  const auto& s0 = *workers_[0].sdesc;
  robot_ = simRobot(workers_[0].sdesc, nh_.resolveName(workers_[0].ns + "/sim_description"), "").robot;
  for (auto& w : workers_) {
    if (w.sdesc->robot_description != s0.robot_description || w.sdesc->robot_spec != s0.robot_spec ||
        w.sdesc->variant != s0.variant) {
      throw ConfigError("worker '" + w.ns + "': its robot (" + w.sdesc->robot_name + ") is not worker '" +
                        workers_[0].ns + "''s (" + s0.robot_name + "); start every worker from the same scenario");
    }
    if (w.sdesc->dt != s0.dt) {
      throw ConfigError("worker '" + w.ns + "': its sim steps " + std::to_string(w.sdesc->dt) + " s, worker '" +
                        workers_[0].ns + "''s " + std::to_string(s0.dt) + " s; start every worker from the same scenario");
    }
    if (w.fdesc->representation != f0.representation ||
        w.fdesc->representation_names.size() != f0.representation_names.size() ||
        w.fdesc->milestone_names != f0.milestone_names) {
      throw ConfigError("worker '" + w.ns + "': its feature_node config differs from worker '" + workers_[0].ns +
                        "' (representation or reward graph); start every worker from the same scenario");
    }
    const std::string layout_diff = layoutFromMsg(*w.layout).difference(layoutFromMsg(*workers_[0].layout));
    if (!layout_diff.empty()) {
      throw ConfigError("worker '" + w.ns + "': its observation_layout differs from worker '" + workers_[0].ns +
                        "''s (" + layout_diff + ")");
    }
    w.offset = num_envs_;
    w.num_envs = static_cast<int>(w.sdesc->num_envs);
    num_envs_ += w.num_envs;
  }
  rep_ = f0.representation == "none" ? 0 : static_cast<int>(f0.representation_names.size());
  milestones_ = f0.milestone_names;
  for (std::size_t i = 0; i < workers_.size(); ++i) {
    std::vector<std::string> names;
    ros::NodeHandle(nh_, workers_[i].ns).getParam("start_mix", names);
    if (i == 0) {
      start_poses_ = names;
    } else if (names != start_poses_) {
      ROS_WARN("trainer_node: worker '%s' has another start mix than worker '%s'; no per-start rates in progress.csv",
               workers_[i].ns.c_str(), workers_[0].ns.c_str());
      start_poses_.clear();
      break;
    }
  }
  described_ = true;
  // What came before the descriptions passes the same checks now.
  for (auto& w : workers_) {
    auto s = std::move(w.state);
    auto f = std::move(w.features);
    if (s) onState(w, s);
    if (f) onFeatures(w, f);
  }
  return true;
}

control::ObservationLayout TopicVecEnv::layout() const {
  return layoutFromMsg(*workers_[0].layout);
}

void TopicVecEnv::setObservation(std::vector<int> indices, int episode_length) {
  indices_ = std::move(indices);
  builder_ = std::make_unique<control::ObservationBuilder>(*robot_, layout(), workers_[0].sdesc->dt, episode_length);
  unified_.resize(static_cast<std::size_t>(num_envs_) * builder_->layout().size());
}

void TopicVecEnv::checkObjects(const std::vector<std::string>& objects) const {
  std::string got;
  if (objects.size() != workers_.size()) got = std::to_string(workers_.size()) + " sim worker(s) are running";
  for (std::size_t i = 0; got.empty() && i < workers_.size(); ++i) {
    if (workers_[i].fdesc->object_name != objects[i]) {
      got = "worker '" + workers_[i].ns + "' (" + std::to_string(i + 1) + " of " + std::to_string(workers_.size()) +
            ") simulates '" + workers_[i].fdesc->object_name + "'";
    }
  }
  if (got.empty()) return;
  const std::string list = joinNames(objects, ",");
  throw ConfigError("trainer worker_objects: the scenario trains on [" + list + "], one sim worker each, in this order, but " +
                    got + "; start the run with train.launch objects:=" + list);
}

std::array<double, 2> TopicVecEnv::heading() const {
  const auto& h = workers_[0].fdesc->heading;
  return h.size() == 2 ? std::array<double, 2>{h[0], h[1]} : std::array<double, 2>{0.0, 0.0};
}

std::vector<learning::EnvGroup> TopicVecEnv::groups() const {
  std::vector<learning::EnvGroup> out;
  for (const auto& w : workers_) out.push_back({w.ns, w.fdesc ? w.fdesc->object_name : "", w.offset, w.num_envs, w.env_steps});
  return out;
}

bool TopicVecEnv::waitTick() {
  const auto t0 = Clock::now();
  auto last_warn = t0;
  while (ros::ok() && !stop_) {
    bool ready = true;
    for (const auto& w : workers_) {
      ready = ready && w.state && w.features && w.state->step == w.features->step && w.state->step != w.last_step;
    }
    if (ready) {
      t_wait_ += seconds(t0, Clock::now());
      return true;
    }
    queue_.callAvailable(ros::WallDuration(0.01));
    if (seconds(last_warn, Clock::now()) > wait_timeout_) {
      last_warn = Clock::now();
      ROS_WARN("trainer_node: no new state + features from every worker for %.0f s (sim in lock-step? composer running?)",
               wait_timeout_);
    }
  }
  return false;
}

void TopicVecEnv::observe(learning::EnvTick& out) {
  const auto t0 = Clock::now();
  const int stride = builder_->layout().size();
  const int od = static_cast<int>(indices_.size());
  const std::size_t m = milestones_.size();
  out.obs = torch::empty({num_envs_, od});
  out.reward = torch::zeros({num_envs_});
  out.done = torch::zeros({num_envs_});
  auto& info = out.info;
  info.milestone_passed.assign(static_cast<std::size_t>(num_envs_) * m, 0);
  info.milestone_pass.assign(static_cast<std::size_t>(num_envs_) * m, 0);
  info.root_xy.assign(static_cast<std::size_t>(num_envs_) * 2, 0.f);
  info.success.assign(num_envs_, 0);
  info.root_height.assign(num_envs_, NAN);
  info.episode_step.assign(num_envs_, 0);
  info.penetration.assign(static_cast<std::size_t>(num_envs_) * 3, 0.f);
  info.contact_points.assign(static_cast<std::size_t>(num_envs_) * 3, 0);
  info.assist_force.assign(num_envs_, 0.f);
  info.start_pose.assign(num_envs_, -1);
  info.strength = 0.0;
  float* o = out.obs.data_ptr<float>();
  float* r = out.reward.data_ptr<float>();
  float* d = out.done.data_ptr<float>();
  for (auto& w : workers_) {
    const auto& s = *w.state;
    const auto& f = *w.features;
    float* u = unified_.data() + static_cast<std::size_t>(w.offset) * stride;
    buildUnified(*builder_, s, f, u);
    const std::size_t L = s.num_links;
    for (int e = 0; e < w.num_envs; ++e) {
      const int g = w.offset + e;
      control::ObservationLayout::select(u + static_cast<std::size_t>(e) * stride, indices_, o + static_cast<std::size_t>(g) * od);
      const bool dn = !f.done.empty() && f.done[e] != 0;
      d[g] = dn ? 1.f : 0.f;
      // The reward of the transition into this state; a state that starts a new episode carries
      // the new episode's graph, so the last transition of an episode gets 0.
      r[g] = dn ? 0.f : f.reward[e];
      for (std::size_t k = 0; k < m; ++k) info.milestone_passed[g * m + k] = f.milestone_passed[e * m + k];
      if (f.milestone_pass.size() == f.milestone_passed.size()) {
        for (std::size_t k = 0; k < m; ++k) info.milestone_pass[g * m + k] = f.milestone_pass[e * m + k];
      }
      info.root_xy[2 * g] = s.link_pose[e * L * 7];
      info.root_xy[2 * g + 1] = s.link_pose[e * L * 7 + 1];
      if (!f.success.empty()) info.success[g] = f.success[e];
      info.root_height[g] = s.link_pose[e * L * 7 + 2];  // link 0 is the root (SimDescription.link_names)
      info.episode_step[g] = s.episode_step[e];
      info.assist_force[g] = s.assist_force[e];
      info.start_pose[g] = s.start_pose[e];
      info.strength = std::max(info.strength, static_cast<double>(s.strength));
      for (int k = 0; k < 3; ++k) {
        info.penetration[g * 3 + k] = s.penetration[e * 3 + k];
        info.contact_points[g * 3 + k] = s.contact_points[e * 3 + k];
      }
    }
  }
  // Non-finite entries must never reach the network (states are checked; this guards the features).
  if (!torch::isfinite(out.obs).all().item<bool>()) {
    ROS_WARN_THROTTLE(5.0, "trainer_node: non-finite observation entries zeroed");
    out.obs = torch::nan_to_num(out.obs, 0.0, 0.0, 0.0);
  }
  t_obs_ += seconds(t0, Clock::now());
}

namespace {
// Calls one service of every worker's sim_node with the same request; false (logged) on the first
// worker that has no such service or refuses.
template <class Srv, class Fill>
bool callEveryWorker(ros::NodeHandle& nh, const std::vector<std::string>& worker_ns, const char* service, Fill fill) {
  for (const auto& ns : worker_ns) {
    Srv srv;
    fill(srv.request);
    const std::string name = nh.resolveName(ns + "/" + service);
    if (!ros::service::call(name, srv) || !srv.response.success) {
      ROS_ERROR("trainer_node: worker '%s': %s failed (%s)", ns.c_str(), name.c_str(),
                srv.response.message.empty() ? "no such service" : srv.response.message.c_str());
      return false;
    }
  }
  return true;
}
}  // namespace

std::vector<std::string> TopicVecEnv::workerNamespaces() const {
  std::vector<std::string> out;
  for (const auto& w : workers_) out.push_back(w.ns);
  return out;
}

bool TopicVecEnv::setAssist(double fraction) {
  return callEveryWorker<humanoid_skills::SetAssist>(nh_, workerNamespaces(), "set_assist", [&](auto& r) { r.fraction = fraction; });
}

bool TopicVecEnv::setStrength(double scale) {
  return callEveryWorker<humanoid_skills::SetStrength>(nh_, workerNamespaces(), "set_strength", [&](auto& r) { r.scale = scale; });
}

bool TopicVecEnv::setCalm(double calm) {
  return callEveryWorker<humanoid_skills::SetCalm>(nh_, workerNamespaces(), "set_calm", [&](auto& r) { r.calm = calm; });
}

learning::StartStates TopicVecEnv::startStates() {
  learning::StartStates out;
  for (const auto& w : workers_) {
    humanoid_skills::GetStartStates srv;
    const std::string name = nh_.resolveName(w.ns + "/get_start_states");
    if (!ros::service::call(name, srv) || !srv.response.success ||
        srv.response.num_envs != static_cast<unsigned>(w.num_envs) ||
        (!out.count.empty() && static_cast<int>(srv.response.num_joints) != out.num_joints)) {
      ROS_WARN("trainer_node: worker '%s': %s failed (%s); the training state keeps the start states of its last save",
               w.ns.c_str(), name.c_str(), srv.response.message.empty() ? "no such service, or another env count" : srv.response.message.c_str());
      return {};
    }
    const auto& r = srv.response;
    out.num_joints = static_cast<int>(r.num_joints);
    out.count.insert(out.count.end(), r.count.begin(), r.count.end());
    out.joint_position.insert(out.joint_position.end(), r.joint_position.begin(), r.joint_position.end());
    out.root_pose.insert(out.root_pose.end(), r.root_pose.begin(), r.root_pose.end());
  }
  return out;
}

bool TopicVecEnv::setStartStates(const learning::StartStates& s) {
  if (s.count.size() != static_cast<std::size_t>(num_envs_)) {
    ROS_WARN("trainer_node: the training state has start states for %zu envs; the workers have %d", s.count.size(), num_envs_);
    return false;
  }
  std::size_t total = 0;
  for (auto c : s.count) total += c;
  if (s.root_pose.size() != 7 * total || s.joint_position.size() != total * static_cast<std::size_t>(std::max(0, s.num_joints))) {
    ROS_WARN("trainer_node: the training state's start states do not add up (%zu states, %zu angles)", total,
             s.joint_position.size());
    return false;
  }
  std::size_t k = 0;  // states before this worker's
  for (const auto& w : workers_) {
    humanoid_skills::SetStartStates srv;
    auto& r = srv.request;
    r.num_envs = static_cast<std::uint32_t>(w.num_envs);
    r.num_joints = static_cast<std::uint32_t>(s.num_joints);
    r.count.assign(s.count.begin() + w.offset, s.count.begin() + w.offset + w.num_envs);
    std::size_t n = 0;
    for (auto c : r.count) n += c;
    const std::size_t nj = static_cast<std::size_t>(s.num_joints);
    r.joint_position.assign(s.joint_position.begin() + k * nj, s.joint_position.begin() + (k + n) * nj);
    r.root_pose.assign(s.root_pose.begin() + k * 7, s.root_pose.begin() + (k + n) * 7);
    k += n;
    const std::string name = nh_.resolveName(w.ns + "/set_start_states");
    if (!ros::service::call(name, srv) || !srv.response.success) {
      ROS_WARN("trainer_node: worker '%s': %s failed (%s)", w.ns.c_str(), name.c_str(),
               srv.response.message.empty() ? "no such service" : srv.response.message.c_str());
      return false;
    }
  }
  return true;
}

bool TopicVecEnv::reset(learning::EnvTick& out) {
  if (!waitTick()) return false;
  observe(out);
  return true;
}

bool TopicVecEnv::step(const torch::Tensor& action, learning::EnvTick& out) {
  const torch::Tensor a = torch::clamp(action, -1.0, 1.0).contiguous();
  const float* src = a.data_ptr<float>();
  const std::size_t na = slots_.size();
  for (auto& w : workers_) {
    humanoid_skills::BatchAction::Ptr m(new humanoid_skills::BatchAction);
    m->header = w.state->header;
    m->step = w.state->step;
    m->policy = policy_;
    m->num_envs = w.num_envs;
    m->joints.assign(slots_.begin(), slots_.end());
    m->action.assign(src + static_cast<std::size_t>(w.offset) * na, src + static_cast<std::size_t>(w.offset + w.num_envs) * na);
    w.last_step = w.state->step;
    w.env_steps += w.num_envs;
    w.action_pub.publish(m);
  }
  if (!waitTick()) return false;
  observe(out);
  return true;
}

std::pair<double, double> TopicVecEnv::takeTiming() {
  const std::pair<double, double> t{t_wait_, t_obs_};
  t_wait_ = t_obs_ = 0;
  return t;
}

}  // namespace humanoid_skills::ros_bridge
