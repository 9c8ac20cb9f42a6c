#include "humanoid_skills/ros/sim_runner.h"

#include <geometry_msgs/TransformStamped.h>
#include <humanoid_skills/BatchJointState.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/SimDescription.h>
#include <sensor_msgs/JointState.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/pose_array.h"
#include "humanoid_skills/ros/param_loading.h"

namespace humanoid_skills::ros_bridge {

SimRunner::SimRunner(ros::NodeHandle nh, ros::NodeHandle pnh, bool shutdown_when_done)
    : nh_(nh), pnh_(pnh), shutdown_when_done_(shutdown_when_done) {
  const std::string ns = pnh_.getNamespace();
  applyScenario(pnh_, "sim");
  const YAML::Node all = paramsAsYaml(pnh_);
  // Beside SimConfig's keys the node reads its runner's params (below) and the scenario plumbing.
  const sim::SimConfig cfg = sim::SimConfig::fromYaml(all, ns, sim::SimConfig::runnerKeys());
  auto& p = params_;
  pnh_.param("mode", p.mode, p.mode);
  pnh_.param("lockstep_timeout", p.lockstep_timeout, p.lockstep_timeout);
  pnh_.param("real_time_factor", p.real_time_factor, p.real_time_factor);
  int max_steps = 0;
  pnh_.param("max_steps", max_steps, 0);
  p.max_steps = max_steps;
  pnh_.param("tf_env", p.tf_env, p.tf_env);
  pnh_.param("tf_rate", p.tf_rate, p.tf_rate);
  pnh_.param("world_frame", p.world_frame, p.world_frame);
  pnh_.param("summary_csv", p.summary_csv, p.summary_csv);
  pnh_.param("report_period", p.report_period, p.report_period);
  pnh_.param("startup_wait", p.startup_wait, p.startup_wait);
  pnh_.param("min_state_subscribers", p.min_state_subscribers, p.min_state_subscribers);
  if (p.mode != "lockstep" && p.mode != "free_run") {
    throw ConfigError(ns + "/mode: '" + p.mode + "'; use lockstep or free_run");
  }
  if (!(p.lockstep_timeout > 0)) throw ConfigError(ns + "/lockstep_timeout: must be > 0 s");
  if (!(p.real_time_factor >= 0)) throw ConfigError(ns + "/real_time_factor: must be >= 0 (0: as fast as possible)");
  if (p.tf_env < 0 || p.tf_env >= cfg.num_envs) {
    throw ConfigError(ns + "/tf_env: " + std::to_string(p.tf_env) + " is not an env index in [0, " +
                      std::to_string(cfg.num_envs) + ")");
  }
  batch_ = sim::EnvBatch::create(cfg, packageRoot(pnh_));
  const auto& robot = batch_->robot();

  // Latched description and robot_description (RViz).
  nh_.setParam("robot_description", robot.urdfText());
  if (batch_->object()) nh_.setParam("object_description", batch_->object()->urdfText());
  {  // the start mix's postures in BatchState.start_pose's index order (empty: no mix), for the trainer's per-start rates
    std::vector<std::string> names;
    for (const auto& p : cfg.start_mix) names.push_back(p.name);
    nh_.setParam("start_mix", names);
  }
  description_pub_ = nh_.advertise<humanoid_skills::SimDescription>("sim_description", 1, true);
  humanoid_skills::SimDescription d;
  d.robot_name = robot.name();
  d.variant = robot.variant();
  d.num_envs = cfg.num_envs;
  d.dt = static_cast<float>(cfg.dt);
  for (const auto& l : robot.links()) d.link_names.push_back(l.name);
  for (int j : robot.movingJoints()) d.joint_names.push_back(robot.joints()[j].name);
  for (int j : robot.actuatedJoints()) {
    d.actuated_joint_names.push_back(robot.joints()[j].name);
    d.torque_limits.push_back(static_cast<float>(robot.joints()[j].effort));
  }
  for (const auto& s : robot.fingerSegments()) d.finger_segment_links.push_back(robot.links()[s.link].name);
  for (int l : robot.ftSensorLinks()) d.ft_sensor_links.push_back(robot.links()[l].name);
  d.object_name = batch_->object() ? batch_->object()->links()[0].name : "";
  d.robot_description = robot.urdfText();
  d.robot_spec = robot.specText();
  description_pub_.publish(d);

  state_pub_ = nh_.advertise<humanoid_skills::BatchState>("state", 4);
  joints_pub_ = nh_.advertise<humanoid_skills::BatchJointState>("state_joints", 4);
  joint_state_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 4);
  tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  command_sub_ = nh_.subscribe("command", 4, &SimRunner::onCommand, this, ros::TransportHints().tcpNoDelay());
  reset_srv_ = nh_.advertiseService("reset_envs", &SimRunner::onReset, this);
  assist_srv_ = nh_.advertiseService("set_assist", &SimRunner::onSetAssist, this);
  strength_srv_ = nh_.advertiseService("set_strength", &SimRunner::onSetStrength, this);
  calm_srv_ = nh_.advertiseService("set_calm", &SimRunner::onSetCalm, this);
  get_start_srv_ = nh_.advertiseService("get_start_states", &SimRunner::onGetStartStates, this);
  set_start_srv_ = nh_.advertiseService("set_start_states", &SimRunner::onSetStartStates, this);

  if (!p.summary_csv.empty()) {
    std::filesystem::create_directories(std::filesystem::absolute(p.summary_csv).parent_path());
    summary_tmp_ = p.summary_csv + ".partial";
    summary_.open(summary_tmp_);
    if (!summary_) throw ConfigError(ns + "/summary_csv: cannot write " + summary_tmp_);
    summary_ << "step,wall_s,env_steps_per_s,mean_pelvis_z,held_steps,rejected_commands,resets_nonfinite,"
                "resets_out_of_bounds,resets_episode,wait_share,step_share,publish_share";
    // Contact penetration over the row's env-steps with a contact of the kind (the final row: the run).
    for (const auto& k : sim::contactKindNames()) summary_ << ",pen_" << k << "_p50_mm,pen_" << k << "_p99_mm,pen_" << k << "_max_mm";
    summary_ << "\n";
  }
  start();
  ROS_INFO("sim_node: %d envs of %s (%zu links, %zu joints, %zu actuated), %s, dt %.4f s, %d threads%s",
           cfg.num_envs, robot.name().c_str(), robot.links().size(), robot.movingJoints().size(),
           robot.actuatedJoints().size(), p.mode.c_str(), cfg.dt, cfg.num_threads,
           batch_->object() ? (", object " + batch_->object()->name()).c_str() : "");
}

SimRunner::~SimRunner() {
  stop_ = true;
  command_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SimRunner::start() {
  start_wall_ = last_report_wall_ = ros::WallTime::now();
  thread_ = std::thread([this] {
    sim::initOdeForThisThread();
    loop();
  });
}

void SimRunner::onCommand(const humanoid_skills::BatchCommand::ConstPtr& msg) {
  const std::size_t expected = static_cast<std::size_t>(batch_->numEnvs()) * batch_->numActuated();
  std::lock_guard<std::mutex> lock(mutex_);
  if (msg->effort.size() != expected || msg->num_envs != static_cast<unsigned>(batch_->numEnvs()) ||
      msg->num_joints != static_cast<unsigned>(batch_->numActuated())) {
    ++dropped_commands_;
    ROS_WARN_THROTTLE(1.0,
                      "sim_node: dropped a BatchCommand for step %lu: %zu efforts for num_envs=%u x "
                      "num_joints=%u, expected %d x %d = %zu (see sim_description.actuated_joint_names)",
                      static_cast<unsigned long>(msg->step), msg->effort.size(), msg->num_envs, msg->num_joints,
                      batch_->numEnvs(), batch_->numActuated(), expected);
    return;
  }
  const bool pd_sizes = (msg->pd_target.empty() && msg->pd_mask.empty()) ||
                        (msg->pd_target.size() == expected && msg->pd_mask.size() == expected);
  if (!pd_sizes) {
    ++dropped_commands_;
    ROS_WARN_THROTTLE(1.0, "sim_node: dropped a BatchCommand for step %lu: %zu PD targets and %zu masks, expected both "
                      "empty or both %zu", static_cast<unsigned long>(msg->step), msg->pd_target.size(), msg->pd_mask.size(),
                      expected);
    return;
  }
  if (params_.mode == "lockstep") {
    if (msg->step != awaited_step_) {
      ++dropped_commands_;
      if (awaited_step_ == kStepping) {
        ROS_WARN_THROTTLE(1.0, "sim_node: dropped a BatchCommand for step %lu that came while a step was stepped "
                          "(a duplicate, or a command for a state not yet published)",
                          static_cast<unsigned long>(msg->step));
      } else {
        ROS_WARN_THROTTLE(1.0, "sim_node: dropped a BatchCommand for step %lu while waiting for step %lu",
                          static_cast<unsigned long>(msg->step), static_cast<unsigned long>(awaited_step_.load()));
      }
      return;
    }
    pending_command_ = msg;
    command_cv_.notify_all();
  } else {
    latest_command_ = msg;
  }
}

namespace {
// A training aid's service: `apply` the requested value (EnvBatch throws ConfigError when it refuses,
// and the answer then carries the value in effect); `what` names it in the answer and the log.
template <class Res, class Apply>
bool answerAid(Res& res, double requested, double& answered, double in_effect, const std::string& what, Apply apply) {
  try {
    apply(requested);
  } catch (const std::exception& e) {
    res.success = false;
    res.message = e.what();
    answered = in_effect;
    return true;
  }
  res.success = true;
  answered = requested;
  res.message = what + " " + std::to_string(requested) + " from the next step";
  ROS_INFO("sim_node: %s", res.message.c_str());
  return true;
}
}  // namespace

bool SimRunner::onSetAssist(humanoid_skills::SetAssist::Request& req, humanoid_skills::SetAssist::Response& res) {
  return answerAid(res, req.fraction, res.fraction, batch_->assistFraction(), "assist (x body weight)",
                   [&](double v) { batch_->setAssistFraction(v); });
}

bool SimRunner::onSetStrength(humanoid_skills::SetStrength::Request& req, humanoid_skills::SetStrength::Response& res) {
  return answerAid(res, req.scale, res.scale, batch_->strength(), "strength (x torque limits)",
                   [&](double v) { batch_->setStrength(v); });
}

bool SimRunner::onSetCalm(humanoid_skills::SetCalm::Request& req, humanoid_skills::SetCalm::Response& res) {
  return answerAid(res, req.calm, res.calm, batch_->calm(), "calm (share of the randomization withheld)",
                   [&](double v) { batch_->setCalm(v); });
}

bool SimRunner::onGetStartStates(humanoid_skills::GetStartStates::Request&, humanoid_skills::GetStartStates::Response& res) {
  const auto rings = batch_->ownStates();
  const std::size_t nj = batch_->robot().movingJoints().size();
  res.num_envs = static_cast<std::uint32_t>(rings.size());
  res.num_joints = static_cast<std::uint32_t>(nj);
  for (const auto& ring : rings) {
    res.count.push_back(static_cast<std::uint32_t>(ring.size()));
    for (const auto& st : ring) {
      res.joint_position.insert(res.joint_position.end(), st.q.begin(), st.q.end());
      const Eigen::Quaterniond r(st.root.linear());
      const Eigen::Vector3d t = st.root.translation();
      res.root_pose.insert(res.root_pose.end(), {t.x(), t.y(), t.z(), r.x(), r.y(), r.z(), r.w()});
    }
  }
  res.success = true;
  res.message = std::to_string(res.root_pose.size() / 7) + " own start states of " + std::to_string(rings.size()) + " envs";
  return true;
}

bool SimRunner::onSetStartStates(humanoid_skills::SetStartStates::Request& req, humanoid_skills::SetStartStates::Response& res) {
  const std::size_t nj = batch_->robot().movingJoints().size();
  std::size_t total = 0;
  for (auto c : req.count) total += c;
  res.success = false;
  if (req.num_envs != static_cast<unsigned>(batch_->numEnvs()) || req.count.size() != req.num_envs) {
    res.message = "start states for " + std::to_string(req.num_envs) + " envs (" + std::to_string(req.count.size()) +
                  " counts); this sim has " + std::to_string(batch_->numEnvs()) + "; nothing was changed";
    return true;
  }
  if (req.num_joints != nj || req.joint_position.size() != total * nj || req.root_pose.size() != total * 7) {
    res.message = "start states of " + std::to_string(req.num_joints) + " joints with " +
                  std::to_string(req.joint_position.size()) + " angles and " + std::to_string(req.root_pose.size()) +
                  " pose entries for " + std::to_string(total) + " states; this robot has " + std::to_string(nj) +
                  " moving joints; nothing was changed";
    return true;
  }
  std::vector<std::vector<sim::OdeEnv::OwnState>> rings(req.num_envs);
  std::size_t k = 0;
  for (std::size_t e = 0; e < rings.size(); ++e) {
    for (std::uint32_t i = 0; i < req.count[e]; ++i, ++k) {
      sim::OdeEnv::OwnState st;
      st.q.assign(req.joint_position.begin() + k * nj, req.joint_position.begin() + (k + 1) * nj);
      const double* p = &req.root_pose[k * 7];
      Eigen::Quaterniond r(p[6], p[3], p[4], p[5]);
      if (!(r.norm() > 1e-6)) {
        res.message = "start state " + std::to_string(k) + ": root orientation is not a rotation; nothing was changed";
        return true;
      }
      st.root = Eigen::Isometry3d::Identity();
      st.root.linear() = r.normalized().toRotationMatrix();
      st.root.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
      rings[e].push_back(std::move(st));
    }
  }
  try {
    batch_->setOwnStates(std::move(rings));
  } catch (const std::exception& ex) {
    res.message = std::string(ex.what()) + "; nothing was changed";
    return true;
  }
  res.success = true;
  res.message = std::to_string(total) + " own start states set in " + std::to_string(req.num_envs) + " envs";
  ROS_INFO("sim_node: %s", res.message.c_str());
  return true;
}

bool SimRunner::onReset(humanoid_skills::ResetEnvs::Request& req, humanoid_skills::ResetEnvs::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto e : req.envs) {
    if (e >= static_cast<unsigned>(batch_->numEnvs())) {
      res.success = false;
      res.message = "env " + std::to_string(e) + " is out of range [0, " + std::to_string(batch_->numEnvs()) +
                    "); nothing was reset";
      return true;
    }
  }
  if (req.envs.empty()) reset_all_ = true;
  for (auto e : req.envs) pending_resets_.push_back(static_cast<int>(e));
  res.success = true;
  res.message = req.envs.empty() ? "all envs reset at the next step boundary"
                                 : std::to_string(req.envs.size()) + " env(s) reset at the next step boundary";
  return true;
}

void SimRunner::applyPendingResets() {
  std::vector<int> list;
  bool all;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    list.swap(pending_resets_);
    all = reset_all_;
    reset_all_ = false;
  }
  if (all) {
    batch_->reset({});
  } else if (!list.empty()) {
    batch_->reset(list);
  }
}

namespace {
/// The fields BatchState and BatchJointState share (same names in both messages).
template <class M>
void fillJointPart(M& m, const sim::BatchStateData& s, const std::string& frame) {
  m.header.stamp = ros::Time::now();
  m.header.frame_id = frame;
  m.step = s.step;
  m.num_envs = s.num_envs;
  m.num_joints = s.num_joints;
  m.joint_position = s.joint_position;
  m.joint_velocity = s.joint_velocity;
  m.episode_step = s.episode_step;
  m.episode_start = s.episode_start;
}
}  // namespace

void SimRunner::publishState() {
  const sim::BatchStateData& s = batch_->state();
  pen_row_.addBatch(s.penetration.data(), s.contact_points.data(), s.num_envs);
  if (joints_pub_.getNumSubscribers() > 0) {
    humanoid_skills::BatchJointState::Ptr j(new humanoid_skills::BatchJointState);
    fillJointPart(*j, s, params_.world_frame);
    joints_pub_.publish(j);
  }
  humanoid_skills::BatchState::Ptr m(new humanoid_skills::BatchState);
  fillJointPart(*m, s, params_.world_frame);
  m->num_links = s.num_links;
  m->num_finger_segments = s.num_finger_segments;
  m->num_ft_sensors = s.num_ft_sensors;
  m->num_actuated = s.num_actuated;
  m->dt = static_cast<float>(s.dt);
  m->link_pose = s.link_pose;
  m->link_twist = s.link_twist;
  m->joint_effort = s.joint_effort;
  m->applied_effort = s.applied_effort;
  m->applied_action = s.applied_action;
  m->finger_contact_force = s.finger_contact_force;
  m->finger_object_force = s.finger_object_force;
  m->ft_sensor = s.ft_sensor;
  m->object_pose = s.object_pose;
  m->object_twist = s.object_twist;
  m->penetration = s.penetration;
  m->contact_points = s.contact_points;
  m->reset_reason = s.reset_reason;
  m->held = s.held;
  m->assist_force = s.assist_force;
  m->strength = static_cast<float>(s.strength);
  m->start_pose = s.start_pose;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& c = batch_->counters();
    m->rejected_commands = dropped_commands_ + c.rejected_commands + c.rejected_rows;
  }
  state_pub_.publish(m);
}

void SimRunner::publishTf() {
  if (params_.tf_rate <= 0) return;
  const ros::WallTime now = ros::WallTime::now();
  if ((now - last_tf_wall_).toSec() < 1.0 / params_.tf_rate) return;
  last_tf_wall_ = now;
  const sim::BatchStateData& s = batch_->state();
  const auto& robot = batch_->robot();
  const int e = params_.tf_env;
  const ros::Time stamp = ros::Time::now();
  const auto pose = poseFromArray;
  auto msg = [&](const std::string& parent, const std::string& child, const Eigen::Isometry3d& t) {
    geometry_msgs::TransformStamped ts;
    ts.header.stamp = stamp;
    ts.header.frame_id = parent;
    ts.child_frame_id = child;
    ts.transform.translation.x = t.translation().x();
    ts.transform.translation.y = t.translation().y();
    ts.transform.translation.z = t.translation().z();
    const Eigen::Quaterniond q(t.linear());
    ts.transform.rotation.w = q.w();
    ts.transform.rotation.x = q.x();
    ts.transform.rotation.y = q.y();
    ts.transform.rotation.z = q.z();
    return ts;
  };
  std::vector<geometry_msgs::TransformStamped> out;
  const float* lp = &s.link_pose[e * s.num_links * 7];
  out.push_back(msg(params_.world_frame, robot.links()[0].name, pose(lp)));
  // Each link relative to its parent, as robot_state_publisher would send it.
  for (const auto& j : robot.joints()) {
    const Eigen::Isometry3d rel = pose(lp + 7 * j.parent_link).inverse() * pose(lp + 7 * j.child_link);
    out.push_back(msg(robot.links()[j.parent_link].name, robot.links()[j.child_link].name, rel));
  }
  if (batch_->object()) out.push_back(msg(params_.world_frame, batch_->object()->links()[0].name, pose(&s.object_pose[e * 7])));
  tf_->sendTransform(out);

  sensor_msgs::JointState js;
  js.header.stamp = stamp;
  for (int k = 0; k < s.num_joints; ++k) {
    js.name.push_back(robot.joints()[robot.movingJoints()[k]].name);
    js.position.push_back(s.joint_position[e * s.num_joints + k]);
    js.velocity.push_back(s.joint_velocity[e * s.num_joints + k]);
    js.effort.push_back(s.joint_effort[e * s.num_joints + k]);
  }
  joint_state_pub_.publish(js);
}

void SimRunner::report(bool final) {
  const ros::WallTime now = ros::WallTime::now();
  const double since = (now - last_report_wall_).toSec();
  if (!final && since < params_.report_period) return;
  const std::uint64_t step = batch_->stepCount();
  const double rate = since > 0 ? static_cast<double>(step - last_report_step_) * batch_->numEnvs() / since : 0.0;
  const double total = (now - start_wall_).toSec();
  const double overall = total > 0 ? static_cast<double>(step) * batch_->numEnvs() / total : 0.0;
  const auto& s = batch_->state();
  double z = 0;
  for (int e = 0; e < s.num_envs; ++e) z += s.link_pose[e * s.num_links * 7 + 2];
  z /= std::max(1, s.num_envs);
  const auto& c = batch_->counters();
  if (final) {
    ROS_INFO("sim_node: done: %lu steps x %d envs in %.1f s = %.0f env-steps/s; held env-steps %lu, rejected "
             "commands %lu, resets: non-finite %lu, out-of-bounds %lu, episode %lu",
             static_cast<unsigned long>(step), s.num_envs, total, overall, static_cast<unsigned long>(c.held_steps),
             static_cast<unsigned long>(dropped_commands_ + c.rejected_commands + c.rejected_rows),
             static_cast<unsigned long>(c.non_finite_resets), static_cast<unsigned long>(c.out_of_bounds_resets),
             static_cast<unsigned long>(c.episode_resets));
  } else {
    const std::string eta = params_.max_steps > 0 && rate > 0
                                ? ", ETA " + std::to_string(static_cast<int>((params_.max_steps - static_cast<long>(step)) *
                                                                             s.num_envs / rate)) + " s"
                                : "";
    ROS_INFO("sim_node: step %lu, %.0f env-steps/s, mean pelvis z %.3f m%s", static_cast<unsigned long>(step), rate,
             z, eta.c_str());
  }
  pen_total_.merge(pen_row_);
  // Shares of the wall time since the last row (the final row: of the whole run).
  const double span = final ? total : since;
  auto share = [&](double x) { return span > 0 ? x / span : 0.0; };
  if (final) {
    wait_s_ += total_wait_s_;
    step_s_ += total_step_s_;
    publish_s_ += total_publish_s_;
  }
  if (summary_.is_open()) {
    summary_ << step << "," << total << "," << (final ? overall : rate) << "," << z << "," << c.held_steps << ","
             << (dropped_commands_ + c.rejected_commands + c.rejected_rows) << "," << c.non_finite_resets << ","
             << c.out_of_bounds_resets << "," << c.episode_resets << "," << share(wait_s_) << "," << share(step_s_)
             << "," << share(publish_s_);
    const sim::PenetrationStats& pen = final ? pen_total_ : pen_row_;
    for (int k = 0; k < sim::kNumContactKinds; ++k) {
      summary_ << "," << 1e3 * pen.quantile(k, 0.5) << "," << 1e3 * pen.quantile(k, 0.99) << "," << 1e3 * pen.max(k);
    }
    summary_ << "\n";
    summary_.flush();
  }
  last_report_wall_ = now;
  last_report_step_ = step;
  if (!final) {
    total_wait_s_ += wait_s_;
    total_step_s_ += step_s_;
    total_publish_s_ += publish_s_;
  }
  wait_s_ = step_s_ = publish_s_ = 0;
  pen_row_.clear();
}

void SimRunner::loop() {
  const bool lockstep = params_.mode == "lockstep";
  const double dt = batch_->config().dt;
  ros::WallTime next = ros::WallTime::now();
  awaited_step_ = batch_->stepCount();
  if (lockstep && params_.startup_wait > 0) {
    // Give the commander time to connect, so that state 0 is not published into the void.
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(params_.startup_wait);
    while (!stop_ && ros::ok() && ros::WallTime::now() < until &&
           (static_cast<int>(state_pub_.getNumSubscribers() + joints_pub_.getNumSubscribers()) <
                std::max(1, params_.min_state_subscribers) ||
            command_sub_.getNumPublishers() == 0)) {
      ros::WallDuration(0.01).sleep();
    }
    // Let the new connections settle, including those between the other nodes (policies -> composer).
    ros::WallDuration(0.5).sleep();
  }
  // Rates are measured from the first published state on (start-up waits excluded).
  start_wall_ = last_report_wall_ = ros::WallTime::now();
  publishState();
  publishTf();
  while (!stop_ && ros::ok()) {
    if (params_.max_steps > 0 && static_cast<long>(batch_->stepCount()) >= params_.max_steps) break;
    humanoid_skills::BatchCommand::ConstPtr cmd;
    const ros::WallTime t_wait = ros::WallTime::now();
    if (lockstep) {
      std::unique_lock<std::mutex> lock(mutex_);
      const bool got = command_cv_.wait_for(lock, std::chrono::duration<double>(params_.lockstep_timeout),
                                            [&] { return stop_ || pending_command_ != nullptr; });
      if (stop_) break;
      if (got) cmd.swap(pending_command_);
      // Until the next state is out, no command is awaited: a copy of this step's command that
      // arrives while it is stepped is dropped, never kept for the next step.
      awaited_step_ = kStepping;
    } else {
      if (params_.real_time_factor > 0) {
        next += ros::WallDuration(dt / params_.real_time_factor);
        const ros::WallTime now = ros::WallTime::now();
        if (next > now) (next - now).sleep();
        else if ((now - next).toSec() > 1.0) next = now;  // fell behind: do not try to catch up
      }
      std::lock_guard<std::mutex> lock(mutex_);
      cmd = latest_command_;
    }
    if (cmd) {
      const auto r = batch_->setCommand(cmd->effort.data(), cmd->effort.size(), cmd->pd_target.data(), cmd->pd_mask.data(),
                                        cmd->pd_mask.size());
      if (!r.accepted) {
        ROS_WARN_THROTTLE(1.0, "sim_node: %s; holding", r.error.c_str());
        batch_->holdAll();
      } else if (r.rejected_rows > 0) {
        ROS_WARN_THROTTLE(1.0, "sim_node: step %lu: %d env row(s) of the command hold NaN/Inf; those envs hold",
                          static_cast<unsigned long>(batch_->stepCount()), r.rejected_rows);
      }
    } else {
      if (lockstep) {
        ROS_WARN_THROTTLE(2.0, "sim_node: no BatchCommand for step %lu within %.2f s; holding with damping",
                          static_cast<unsigned long>(batch_->stepCount()), params_.lockstep_timeout);
      }
      batch_->holdAll();
    }
    const ros::WallTime t_step = ros::WallTime::now();
    batch_->step();
    {
      // Envs that reset for a non-finite or out-of-bounds state: say so (a bad config resets every step).
      const auto& c = batch_->counters();
      const std::uint64_t bad = c.non_finite_resets + c.out_of_bounds_resets;
      if (bad > bad_resets_) {
        ROS_WARN_THROTTLE(5.0, "sim_node: step %lu: %lu env(s) reset for a non-finite or out-of-bounds state (%lu "
                          "non-finite, %lu out of bounds so far); check gravity, stiffness, bounds and the commands",
                          static_cast<unsigned long>(batch_->stepCount()), static_cast<unsigned long>(bad - bad_resets_),
                          static_cast<unsigned long>(c.non_finite_resets), static_cast<unsigned long>(c.out_of_bounds_resets));
        bad_resets_ = bad;
      }
      if (c.physics_faults > physics_faults_) {
        ROS_ERROR_THROTTLE(5.0, "sim_node: step %lu: ODE could not compute a step (%lu so far; the env was rebuilt and "
                           "reset): %s", static_cast<unsigned long>(batch_->stepCount()),
                           static_cast<unsigned long>(c.physics_faults), batch_->lastPhysicsFault().c_str());
        physics_faults_ = c.physics_faults;
      }
    }
    applyPendingResets();
    awaited_step_ = batch_->stepCount();
    const ros::WallTime t_publish = ros::WallTime::now();
    publishState();
    publishTf();
    const ros::WallTime t_end = ros::WallTime::now();
    wait_s_ += (t_step - t_wait).toSec();
    step_s_ += (t_publish - t_step).toSec();
    publish_s_ += (t_end - t_publish).toSec();
    report(false);
  }
  report(true);
  if (summary_.is_open()) {
    summary_.close();
    std::rename(summary_tmp_.c_str(), params_.summary_csv.c_str());
    ROS_INFO("sim_node: progress summary written to %s", params_.summary_csv.c_str());
  }
  if (shutdown_when_done_ && params_.max_steps > 0) ros::shutdown();
}

}  // namespace humanoid_skills::ros_bridge
