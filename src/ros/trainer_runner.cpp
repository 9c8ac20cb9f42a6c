#include "ros/trainer_runner.h"

#include <humanoid_skills/BatchAction.h>
#include <humanoid_skills/TrainingStats.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <future>
#include <mutex>
#include <sstream>

#include "common/errors.h"
#include "common/join.h"
#include "common/scenario_file.h"
#include "common/yaml_util.h"
#include "control/composer.h"
#include "control/observation_builder.h"
#include "learning/atomic_file.h"
#include "learning/checkpoint.h"
#include "learning/ppo.h"
#include "learning/score_window.h"
#include "learning/training_state.h"
#include "model/robot_model.h"
#include "ros/observation_msgs.h"
#include "ros/param_loading.h"
#include "sim/contact_model.h"

namespace humanoid_skills::ros_bridge {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

std::string nowStamp() {
  char buf[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof(buf), "%Y%m%d_%H%M%S", std::localtime(&t));
  return buf;
}
}  // namespace

/// One sim worker: its namespace's topics and the latest messages (guarded by the queue: all
/// callbacks run on the trainer's own thread).
struct Worker {
  std::string ns;
  int num_envs = 0, offset = 0;  ///< envs, first env in the merged batch
  std::uint64_t env_steps = 0;
  ros::Subscriber state_sub, features_sub, command_sub, sdesc_sub, fdesc_sub;
  ros::Publisher action_pub;
  humanoid_skills::BatchState::ConstPtr state;
  humanoid_skills::BatchFeatures::ConstPtr features;
  humanoid_skills::BatchCommand::ConstPtr command;
  humanoid_skills::SimDescription::ConstPtr sdesc;
  humanoid_skills::FeatureDescription::ConstPtr fdesc;
  std::uint64_t last_step = ~0ull;  ///< step id last acted on
  ObservationScratch scratch;
  int it_episodes = 0, it_success = 0;  ///< this iteration's ended episodes and successes of this worker
};

struct TrainerRunner::Impl {
  ros::NodeHandle nh, pnh;
  ros::CallbackQueue queue;
  std::string scenario, mode, policy, run_dir, resume, checkpoint;
  std::vector<std::string> components, success_milestones;
  std::vector<std::string> worker_objects;  ///< train: the object each worker must simulate (empty: any)
  bool success_grasp = false;
  int episode_length = 3000, checkpoint_every = 10, keep_last = 3, eval_episodes = 64, torch_threads = 2,
      best_min_episodes = 128;
  long max_iterations = 0;
  double budget_minutes = 0, wait_timeout = 30.0, progress_period = 0.0, command_wait = 1.0;
  std::uint64_t seed = 1;
  std::vector<int> hidden = {1600, 800, 400, 200};
  learning::PpoConfig ppo_cfg;

  std::unique_ptr<model::RobotModel> robot;
  std::vector<int> slots;
  std::vector<std::string> joint_names;
  std::vector<double> tau_max;
  std::vector<Worker> workers;
  int num_envs = 0;
  std::unique_ptr<control::ObservationBuilder> builder;
  std::vector<int> indices;
  std::vector<float> unified;
  std::unique_ptr<learning::Ppo> ppo;
  learning::CheckpointMeta meta;
  std::unique_ptr<learning::RunDirectory> rundir;
  learning::TrainCounters counters;
  ros::Publisher stats_pub;
  std::vector<std::string> milestone_names;
  std::vector<int> success_index;

  // Per-env episode bookkeeping.
  std::vector<double> ep_return;
  std::vector<std::uint8_t> ep_success;
  std::vector<std::uint8_t> ep_passed;  ///< N x M, milestone_passed of the last state
  std::vector<double> ep_zmax, z_last;   ///< root (pelvis) height: episode maximum, last state
  // Per-iteration episode totals.
  int it_episodes = 0, it_success = 0;
  double it_return = 0, it_zmax = 0, it_zend = 0;
  std::vector<int> it_pass;
  // Timing (s) of this iteration.
  double t_wait = 0, t_obs = 0, t_infer = 0, t_update = 0;
  // Worker ticks whose previous command (the composer's, step k - 1) came after the state and
  // features of step k (waited for), or not within command_wait (observed without it): this
  // iteration's and the run's.
  long it_late_commands = 0, it_missing_commands = 0, late_commands = 0, missing_commands = 0;
  sim::PenetrationStats eval_penetration;  ///< evaluation: contact penetration of every evaluated state

  void loadParams();
  void connect();
  bool waitDescriptions(const std::atomic<bool>& stop);
  void setUp();
  /// train with worker_objects: throws unless the workers simulate those objects, in that order.
  void checkWorkerObjects() const;
  /// Waits until every worker has a state and features of one new step, and the command of the step
  /// before (at most command_wait); false on stop.
  bool waitTick(const std::atomic<bool>& stop);
  /// obs (N x obs_dim) of the current tick; rewards and dones of the tick's features.
  void observe(torch::Tensor& obs, torch::Tensor& reward, torch::Tensor& done);
  void publish(const torch::Tensor& action);
  void bookkeep(const torch::Tensor& done);
  void writeCsvRow(const humanoid_skills::TrainingStats& s, const learning::UpdateStats& u);
  void saveRun(bool full, double score, bool final = false);
  int train(const std::atomic<bool>& stop);
  int evaluate(const std::atomic<bool>& stop);
  void writeScoreCurve();
  void keepScenario() const;
  std::vector<long> curve_count;  ///< evaluate: states seen per episode step
  std::vector<long> curve_pass;   ///< evaluate: per episode step, envs passed per milestone, then success
};

TrainerRunner::TrainerRunner(ros::NodeHandle nh, ros::NodeHandle pnh) : impl_(std::make_unique<Impl>()) {
  impl_->nh = nh;
  impl_->pnh = pnh;
  impl_->nh.setCallbackQueue(&impl_->queue);
  impl_->loadParams();
  impl_->connect();
}

TrainerRunner::~TrainerRunner() = default;

void TrainerRunner::Impl::loadParams() {
  const std::string ns = pnh.getNamespace();
  scenario = applyScenario(pnh, "trainer");
  if (scenario.empty()) pnh.param<std::string>("scenario", scenario, "unnamed");
  const YAML::Node p = paramsAsYaml(pnh);
  const std::string root = packageRoot(pnh);
  auto path = [&](const std::string& key, const std::string& fallback) { return packagePath(pnh, key, fallback, root); };
  mode = yamlGetOr<std::string>(p, "mode", "train", ns);
  if (mode != "train" && mode != "evaluate") throw ConfigError(ns + "/mode: '" + mode + "'; use train or evaluate");
  policy = yamlGet<std::string>(p, "policy", ns);
  // "_workers:=w0,w1" on a command line is one string.
  const std::vector<std::string> worker_list = nameList(p, "workers", {"sim"}, ns);
  if (worker_list.empty()) throw ConfigError(ns + "/workers: at least one sim worker namespace");
  for (const auto& w : worker_list) {
    workers.emplace_back();
    workers.back().ns = w;
  }
  components = yamlGetOr<std::vector<std::string>>(p, "observation", {}, ns);
  worker_objects = yamlGetOr<std::vector<std::string>>(p, "worker_objects", {}, ns);
  success_milestones = yamlGetOr<std::vector<std::string>>(p, "success", {"grasp_success"}, ns);
  for (auto it = success_milestones.begin(); it != success_milestones.end();) {
    if (*it == "grasp_success") {
      success_grasp = true;
      it = success_milestones.erase(it);
    } else {
      ++it;
    }
  }
  episode_length = yamlGetOr<int>(p, "episode_length", episode_length, ns);
  checkpoint_every = std::max(1, yamlGetOr<int>(p, "checkpoint_every", checkpoint_every, ns));
  keep_last = yamlGetOr<int>(p, "keep_last", keep_last, ns);
  best_min_episodes = yamlGetOr<int>(p, "best_min_episodes", best_min_episodes, ns);
  if (best_min_episodes < 1) throw ConfigError(ns + "/best_min_episodes: must be >= 1 (episodes behind the best.pt score)");
  eval_episodes = std::max(1, yamlGetOr<int>(p, "eval_episodes", eval_episodes, ns));
  torch_threads = std::max(1, yamlGetOr<int>(p, "torch_threads", torch_threads, ns));
  seed = yamlGetOr<std::uint64_t>(p, "seed", seed, ns);
  wait_timeout = yamlGetOr<double>(p, "wait_timeout", wait_timeout, ns);
  command_wait = yamlGetOr<double>(p, "command_wait", command_wait, ns);
  if (!(command_wait >= 0)) throw ConfigError(ns + "/command_wait: must be >= 0 s (the wait for the previous step's command)");
  progress_period = yamlGetOr<double>(p, "progress_period", progress_period, ns);
  if (p["budget"]) {
    budget_minutes = yamlGetOr<double>(p["budget"], "minutes", 0.0, ns + "/budget");
    max_iterations = yamlGetOr<long>(p["budget"], "iterations", 0, ns + "/budget");
  }
  // Launch-time overrides of the scenario's budget (train.launch minutes:= iterations:=): a resumed
  // run continues up to the new total.
  double bm = 0;
  int bi = 0;
  if (pnh.getParam("budget_minutes", bm) && bm > 0) budget_minutes = bm;
  if (pnh.getParam("budget_iterations", bi) && bi > 0) max_iterations = bi;
  if (p["network"]) hidden = yamlGetOr<std::vector<int>>(p["network"], "hidden", hidden, ns + "/network");
  YAML::Node ppo_yaml = loadYamlFile(path("ppo_config", "config/ppo.yaml"));
  if (p["ppo"]) {
    for (const auto& kv : p["ppo"]) ppo_yaml[kv.first.as<std::string>()] = kv.second;
  }
  ppo_cfg = learning::PpoConfig::fromYaml(ppo_yaml, ns + "/ppo");
  resume = yamlGetOr<std::string>(p, "resume", "", ns);
  checkpoint = yamlGetOr<std::string>(p, "checkpoint", "", ns);
  if (!checkpoint.empty()) checkpoint = resolvePath(checkpoint, root);
  if (mode == "evaluate" && checkpoint.empty()) throw ConfigError(ns + "/checkpoint: evaluate needs a checkpoint file");
  std::string out_root = yamlGetOr<std::string>(p, "output_dir", "output/runs", ns);
  out_root = resolvePath(out_root, root);
  if (!resume.empty()) {
    run_dir = resolvePath(resume, root);
    if (!fs::exists(run_dir + "/state.pt")) {
      throw ConfigError(ns + "/resume: '" + run_dir + "' holds no state.pt; give a run directory of trainer_node");
    }
  } else {
    run_dir = yamlGetOr<std::string>(p, "run_dir", "", ns);
    if (run_dir.empty()) run_dir = out_root + "/" + scenario + "_" + (mode == "evaluate" ? "eval_" : "") + nowStamp();
    else run_dir = resolvePath(run_dir, root);
    if (mode == "train" && (fs::exists(run_dir + "/state.pt") || fs::exists(run_dir + "/progress.csv"))) {
      throw ConfigError(ns + "/run_dir: '" + run_dir + "' already holds a run; continue it with resume:=" + run_dir +
                        " or give another run_dir");
    }
  }

  robot = std::make_unique<model::RobotModel>(
      model::RobotModel::load(path("robot_urdf", "urdf/humanoid_full72.urdf"), path("robot_yaml", "config/robots/humanoid.yaml")));
  const auto comp = control::CompositionConfig::fromYaml(loadYamlFile(path("composition", "config/composition.yaml")),
                                                         *robot, ns + "/composition");
  for (const auto& c : comp.policies) {
    if (c.name == policy) slots = c.joints;
  }
  if (slots.empty()) throw ConfigError(ns + "/policy: '" + policy + "' is not a policy of the composition file (or claims no joint)");
  for (int j : robot->actuatedJoints()) tau_max.push_back(robot->joints()[j].effort);
  for (int s : slots) joint_names.push_back(robot->joints()[robot->actuatedJoints()[s]].name);
}

void TrainerRunner::Impl::connect() {
  const auto hints = ros::TransportHints().tcpNoDelay();
  for (auto& w : workers) {
    ros::NodeHandle wn(nh, w.ns);
    Worker* wp = &w;
    w.state_sub = wn.subscribe<humanoid_skills::BatchState>(
        "state", 4, [wp](const humanoid_skills::BatchState::ConstPtr& m) { wp->state = m; }, ros::VoidConstPtr(), hints);
    w.features_sub = wn.subscribe<humanoid_skills::BatchFeatures>(
        "features", 4, [wp](const humanoid_skills::BatchFeatures::ConstPtr& m) { wp->features = m; }, ros::VoidConstPtr(),
        hints);
    w.command_sub = wn.subscribe<humanoid_skills::BatchCommand>(
        "command", 4, [wp](const humanoid_skills::BatchCommand::ConstPtr& m) { wp->command = m; }, ros::VoidConstPtr(),
        hints);
    w.sdesc_sub = wn.subscribe<humanoid_skills::SimDescription>(
        "sim_description", 1, [wp](const humanoid_skills::SimDescription::ConstPtr& m) { wp->sdesc = m; });
    w.fdesc_sub = wn.subscribe<humanoid_skills::FeatureDescription>(
        "feature_description", 1, [wp](const humanoid_skills::FeatureDescription::ConstPtr& m) { wp->fdesc = m; });
    w.action_pub = wn.advertise<humanoid_skills::BatchAction>("policies/" + policy + "/action", 4);
  }
  stats_pub = nh.advertise<humanoid_skills::TrainingStats>("training_stats", 16, true);
}

bool TrainerRunner::Impl::waitDescriptions(const std::atomic<bool>& stop) {
  const auto t0 = Clock::now();
  while (ros::ok() && !stop) {
    queue.callAvailable(ros::WallDuration(0.05));
    bool all = true;
    for (const auto& w : workers) all = all && w.sdesc && w.fdesc;
    if (all) return true;
    if (seconds(t0, Clock::now()) > wait_timeout) {
      for (const auto& w : workers) {
        if (!w.sdesc || !w.fdesc) {
          ROS_ERROR("trainer_node: worker '%s' published no %s within %.0f s; is its sim_node and feature_node running?",
                    w.ns.c_str(), w.sdesc ? "feature_description" : "sim_description", wait_timeout);
        }
      }
      return false;
    }
  }
  return false;
}

void TrainerRunner::Impl::checkWorkerObjects() const {
  std::string got;
  if (worker_objects.size() != workers.size()) got = std::to_string(workers.size()) + " sim worker(s) are running";
  for (std::size_t i = 0; got.empty() && i < workers.size(); ++i) {
    if (workers[i].fdesc->object_name != worker_objects[i]) {
      got = "worker '" + workers[i].ns + "' (" + std::to_string(i + 1) + " of " + std::to_string(workers.size()) + ") simulates '" +
            workers[i].fdesc->object_name + "'";
    }
  }
  if (got.empty()) return;
  const std::string list = joinNames(worker_objects, ",");
  throw ConfigError("trainer worker_objects: the scenario trains on [" + list + "], one sim worker each, in this order, but " + got +
                    "; start the run with train.launch objects:=" + list);
}

void TrainerRunner::Impl::setUp() {
  const auto& f0 = *workers[0].fdesc;
  num_envs = 0;
  for (auto& w : workers) {
    if (w.sdesc->actuated_joint_names.size() != tau_max.size() || w.sdesc->link_names.size() != robot->links().size()) {
      throw ConfigError("worker '" + w.ns + "': its robot (" + w.sdesc->robot_name + ") is not the trainer's robot_urdf");
    }
    if (w.fdesc->representation != f0.representation ||
        w.fdesc->representation_names.size() != f0.representation_names.size() ||
        w.fdesc->milestone_names != f0.milestone_names) {
      throw ConfigError("worker '" + w.ns + "': its feature_node config differs from worker '" + workers[0].ns +
                        "' (representation or reward graph); start every worker from the same scenario");
    }
    w.offset = num_envs;
    w.num_envs = static_cast<int>(w.sdesc->num_envs);
    num_envs += w.num_envs;
  }
  if (mode == "train" && !worker_objects.empty()) checkWorkerObjects();
  const int rep = f0.representation == "none" ? 0 : static_cast<int>(f0.representation_names.size());
  const auto layout = control::ObservationLayout::build(*robot, rep, f0.representation);
  if (components.empty()) {
    for (const auto& c : layout.components()) components.push_back(c.name);
  }
  indices = layout.indices(components, joint_names);
  builder = std::make_unique<control::ObservationBuilder>(*robot, layout, workers[0].sdesc->dt, episode_length);
  milestone_names = f0.milestone_names;
  for (const auto& m : success_milestones) {
    const auto it = std::find(milestone_names.begin(), milestone_names.end(), m);
    if (it == milestone_names.end()) {
      throw ConfigError("trainer success: milestone '" + m + "' is not in the reward graph " + f0.reward_graph);
    }
    success_index.push_back(static_cast<int>(it - milestone_names.begin()));
  }
  torch::set_num_threads(torch_threads);
  torch::manual_seed(seed);
  learning::PolicyConfig pc{static_cast<int>(indices.size()), static_cast<int>(slots.size()), hidden,
                            ppo_cfg.init_log_std};
  meta = learning::CheckpointMeta{layout, components, joint_names, pc, scenario, seed, 0};
  if (mode == "evaluate") {
    learning::CheckpointMeta m;
    learning::ActorCritic model = learning::loadCheckpoint(checkpoint, layout, joint_names, &m);
    const auto want = layout.indices(m.components, joint_names);
    indices = want;
    ppo = std::make_unique<learning::Ppo>(model, ppo_cfg, seed);
    ROS_INFO("trainer_node: evaluating %s (scenario '%s', iteration %ld) over %d episodes", checkpoint.c_str(),
             m.scenario.c_str(), m.iteration, eval_episodes);
  } else {
    ppo = std::make_unique<learning::Ppo>(learning::ActorCritic(pc), ppo_cfg, seed);
    rundir = std::make_unique<learning::RunDirectory>(run_dir, keep_last);
    if (!resume.empty()) {
      counters = learning::loadTrainingState(rundir->statePath(), *ppo);
      ROS_INFO("trainer_node: resumed %s at iteration %ld (%ld env-steps, %.1f min trained)", run_dir.c_str(),
               counters.iteration, static_cast<long>(counters.env_steps), counters.elapsed_s / 60.0);
    }
    fs::create_directories(run_dir);
  }
  unified.resize(static_cast<std::size_t>(num_envs) * layout.size());
  ep_return.assign(num_envs, 0.0);
  ep_success.assign(num_envs, 0);
  ep_passed.assign(static_cast<std::size_t>(num_envs) * milestone_names.size(), 0);
  ep_zmax.assign(num_envs, -1e9);
  z_last.assign(num_envs, 0.0);
  it_pass.assign(milestone_names.size(), 0);
}

bool TrainerRunner::Impl::waitTick(const std::atomic<bool>& stop) {
  const auto t0 = Clock::now();
  auto last_warn = t0;
  bool waited_for_command = false;  // state and features were there before the previous command
  Clock::time_point ready_since;
  while (ros::ok() && !stop) {
    bool ready = true, commands = true;
    for (const auto& w : workers) {
      ready = ready && w.state && w.features && w.state->step == w.features->step && w.state->step != w.last_step;
      commands = commands && (!w.state || hasPreviousCommand(*w.state, w.command.get()));
    }
    if (ready && !commands) {
      if (!waited_for_command) ready_since = Clock::now();
      waited_for_command = true;
      if (seconds(ready_since, Clock::now()) > command_wait) {
        ++it_missing_commands;
        ROS_WARN_THROTTLE(5.0, "trainer_node: a worker's command of step %lu did not come within command_wait %.2f s "
                          "(composer running?); observing without the previous action",
                          static_cast<unsigned long>(workers[0].state->step - 1), command_wait);
        t_wait += seconds(t0, Clock::now());
        return true;
      }
    }
    if (ready && commands) {
      if (waited_for_command) ++it_late_commands;
      t_wait += seconds(t0, Clock::now());
      return true;
    }
    queue.callAvailable(ros::WallDuration(0.01));
    if (seconds(last_warn, Clock::now()) > wait_timeout) {
      last_warn = Clock::now();
      ROS_WARN("trainer_node: no new state + features from every worker for %.0f s (sim in lock-step? composer running?)",
               wait_timeout);
    }
  }
  return false;
}

void TrainerRunner::Impl::observe(torch::Tensor& obs, torch::Tensor& reward, torch::Tensor& done) {
  const auto t0 = Clock::now();
  const int stride = builder->layout().size();
  const int od = static_cast<int>(indices.size());
  obs = torch::empty({num_envs, od});
  reward = torch::zeros({num_envs});
  done = torch::zeros({num_envs});
  float* o = obs.data_ptr<float>();
  float* r = reward.data_ptr<float>();
  float* d = done.data_ptr<float>();
  for (auto& w : workers) {
    const auto& s = *w.state;
    const auto& f = *w.features;
    if (static_cast<int>(s.num_envs) != w.num_envs || f.reward.size() != s.num_envs) {
      throw ConfigError("worker '" + w.ns + "': a state or features message of another size than its sim_description");
    }
    float* u = unified.data() + static_cast<std::size_t>(w.offset) * stride;
    buildUnified(*builder, s, f, w.command.get(), tau_max, w.scratch, u);
    for (int e = 0; e < w.num_envs; ++e) {
      control::ObservationLayout::select(u + static_cast<std::size_t>(e) * stride, indices,
                                         o + static_cast<std::size_t>(w.offset + e) * od);
      const bool dn = !f.done.empty() && f.done[e];
      d[w.offset + e] = dn ? 1.f : 0.f;
      // The reward of the transition into this state; a state that starts a new episode carries
      // the new episode's graph, so the last transition of an episode gets 0.
      r[w.offset + e] = dn ? 0.f : f.reward[e];
    }
  }
  // Non-finite inputs must never reach the network: zero them and say so.
  if (!torch::isfinite(obs).all().item<bool>()) {
    ROS_WARN_THROTTLE(5.0, "trainer_node: non-finite observation entries zeroed");
    obs = torch::nan_to_num(obs, 0.0, 0.0, 0.0);
  }
  t_obs += seconds(t0, Clock::now());
}

void TrainerRunner::Impl::publish(const torch::Tensor& action) {
  const torch::Tensor a = torch::clamp(action, -1.0, 1.0).contiguous();
  const float* src = a.data_ptr<float>();
  const std::size_t na = slots.size();
  for (auto& w : workers) {
    humanoid_skills::BatchAction::Ptr m(new humanoid_skills::BatchAction);
    m->header = w.state->header;
    m->step = w.state->step;
    m->policy = policy;
    m->num_envs = w.num_envs;
    m->joints.assign(slots.begin(), slots.end());
    m->action.assign(src + static_cast<std::size_t>(w.offset) * na, src + static_cast<std::size_t>(w.offset + w.num_envs) * na);
    w.last_step = w.state->step;
    w.env_steps += w.num_envs;
    w.action_pub.publish(m);
  }
}

void TrainerRunner::Impl::bookkeep(const torch::Tensor& done) {
  // Called with the tick's done flags before the tick's features replace the per-env memory.
  const std::size_t m = milestone_names.size();
  const float* dp = done.data_ptr<float>();
  for (auto& w : workers) {
    const auto& f = *w.features;
    const std::size_t L = w.state->num_links;
    for (int e = 0; e < w.num_envs; ++e) {
      const int g = w.offset + e;
      const double z = w.state->link_pose.size() >= (e + 1) * L * 7 && L > 0 ? w.state->link_pose[e * L * 7 + 2] : NAN;
      if (dp[g] > 0.5f) {  // the episode of env g ended before this state
        ++it_episodes;
        it_return += ep_return[g];
        it_zmax += ep_zmax[g];
        it_zend += z_last[g];
        ep_zmax[g] = -1e9;
        it_success += ep_success[g];
        ++w.it_episodes;
        w.it_success += ep_success[g];
        for (std::size_t k = 0; k < m; ++k) it_pass[k] += ep_passed[g * m + k];
        ep_return[g] = 0.0;
        ep_success[g] = 0;
      } else {
        ep_return[g] += f.reward[e];
      }
      ep_zmax[g] = std::max(ep_zmax[g], z);
      z_last[g] = z;
      if (f.milestone_passed.size() == w.num_envs * m) {
        for (std::size_t k = 0; k < m; ++k) ep_passed[g * m + k] = f.milestone_passed[e * m + k];
      }
      bool ok = !success_index.empty() || success_grasp;
      for (int k : success_index) ok = ok && ep_passed[g * m + k];
      if (success_grasp) ok = ok && f.success.size() == static_cast<std::size_t>(w.num_envs) && f.success[e];
      if (ok) ep_success[g] = 1;
    }
  }
}

void TrainerRunner::Impl::writeCsvRow(const humanoid_skills::TrainingStats& s, const learning::UpdateStats& u) {
  const std::string csv = run_dir + "/progress.csv";
  const bool header = !fs::exists(csv);
  std::ofstream f(csv, std::ios::app);
  if (header) {
    f << "iteration,env_steps,elapsed_s,env_steps_per_s,mean_reward,mean_episode_return,episodes,success_rate,loss,"
         "policy_loss,value_loss,entropy,approx_kl,clip_fraction,explained_variance,learning_rate,t_wait_s,t_obs_s,"
         "t_infer_s,t_update_s,rollout_logprob_error";
    for (const auto& n : milestone_names) f << ",pass_" << n;
    if (workers.size() > 1) {
      for (const auto& w : workers) f << ",episodes_" << w.ns << ",success_" << w.ns;
    }
    f << ",late_commands,missing_commands\n";
  }
  f << s.iteration << "," << s.env_steps << "," << s.elapsed_s << "," << s.env_steps_per_s << "," << s.mean_reward
    << "," << s.mean_episode_return << "," << s.episodes << "," << s.success_rate << "," << u.loss << "," << u.pg_loss
    << "," << u.v_loss << "," << u.entropy << "," << u.approx_kl << "," << u.clipfrac << "," << u.explained_variance
    << "," << u.learning_rate << "," << t_wait << "," << t_obs << "," << t_infer << "," << t_update << "," << u.rollout_logprob_error;
  for (float r : s.milestone_pass_rate) f << "," << r;
  if (workers.size() > 1) {
    for (std::size_t i = 0; i < s.worker_success_rate.size(); ++i) f << "," << s.worker_episodes[i] << "," << s.worker_success_rate[i];
  }
  f << "," << it_late_commands << "," << it_missing_commands << "\n";
}

void TrainerRunner::Impl::saveRun(bool full, double score, bool final) {
  // The best checkpoint is kept whenever the score improves; the rotating checkpoint and state.pt
  // only when `full` (every checkpoint_every iterations and at the end).
  meta.iteration = counters.iteration;
  // A run too short to score (fewer than best_min_episodes episodes) still ends with a best.pt: its
  // last policy.
  const bool best = score > counters.best_score || (final && !std::filesystem::exists(rundir->bestPath()));
  if (score > counters.best_score) counters.best_score = score;
  if (full) rundir->save(*ppo, meta, counters, best);
  else if (best) learning::saveCheckpoint(rundir->bestPath(), ppo->model(), meta);
  if (final) {
    ROS_INFO("trainer_node: saved %s at iteration %ld (best score %.3f over >= %d episodes in best.pt)",
             run_dir.c_str(), counters.iteration, counters.best_score, best_min_episodes);
  }
}

int TrainerRunner::run(const std::atomic<bool>& stop) {
  Impl& m = *impl_;
  if (!m.waitDescriptions(stop)) return stop ? 0 : 1;
  m.setUp();
  return m.mode == "evaluate" ? m.evaluate(stop) : m.train(stop);
}

// The run directory keeps the scenario it ran, resolved (base: chain merged), so that it stands
// alone for resume, evaluation and scripts/report.
void TrainerRunner::Impl::keepScenario() const {
  std::string file;
  if (!pnh.getParam("scenario_file", file) || file.empty()) return;
  const std::string root = packageRoot(pnh);
  file = resolvePath(file, root);
  const std::string text = dumpScenario(loadScenario(file, root), file);
  learning::writeAtomically(run_dir + "/scenario.yaml", [&](const std::string& tmp) { std::ofstream(tmp) << text; });
}

int TrainerRunner::Impl::train(const std::atomic<bool>& stop) {
  // Keep the scenario next to the run, and truncate a resumed log to the restored iteration.
  const std::string csv = run_dir + "/progress.csv";
  if (!resume.empty() && fs::exists(csv)) {
    std::ifstream in(csv);
    std::string line, kept;
    std::getline(in, line);
    kept = line + "\n";
    while (std::getline(in, line)) {
      if (!line.empty() && std::stol(line.substr(0, line.find(','))) <= counters.iteration) kept += line + "\n";
    }
    learning::writeAtomically(csv, [&](const std::string& tmp) { std::ofstream(tmp) << kept; });
  }
  if (resume.empty()) keepScenario();
  const int T = ppo_cfg.num_steps;
  learning::ScoreWindow best_window(best_min_episodes);
  // overlap_update: two rollout buffers (the update reads one while the loop fills the other), an
  // acting copy of the model and its own sampling generator, reseeded per iteration so that a
  // resumed run draws the same stream.
  const bool overlap = ppo_cfg.overlap_update;
  learning::RolloutBuffer buf_a(T, num_envs, static_cast<int>(indices.size()), static_cast<int>(slots.size()));
  std::unique_ptr<learning::RolloutBuffer> buf_b;
  learning::RolloutBuffer* buf = &buf_a;
  learning::ActorCritic acting = ppo->model();
  torch::Generator act_gen = ppo->generator();
  std::future<learning::UpdateStats> pending;
  learning::UpdateStats last_u;  // of the last update that finished (overlap: the one before)
  last_u.loss = last_u.pg_loss = last_u.v_loss = last_u.entropy = last_u.approx_kl = last_u.clipfrac =
      last_u.explained_variance = std::nan("");
  last_u.learning_rate = ppo->learningRate();
  if (overlap) {
    buf_b = std::make_unique<learning::RolloutBuffer>(T, num_envs, static_cast<int>(indices.size()),
                                                      static_cast<int>(slots.size()));
    acting = learning::ActorCritic(ppo->model()->config);
    learning::copyActorCritic(acting, ppo->model());
    acting->eval();
    act_gen = at::detail::createCPUGenerator(seed);
  }
  // Joins the update in flight (overlap) and hands its weights to the acting copy.
  auto finishUpdate = [&] {
    if (!pending.valid()) return;
    const auto tw = Clock::now();
    last_u = pending.get();
    t_update += seconds(tw, Clock::now());
    learning::copyActorCritic(acting, ppo->model());
  };
  ROS_INFO("trainer_node: scenario '%s', policy '%s' (%zu joints, %zu inputs, hidden %s), %d envs from %zu worker(s), "
           "batch %d%s, budget %s; run %s",
           scenario.c_str(), policy.c_str(), slots.size(), indices.size(), YAML::Dump(YAML::Node(hidden)).c_str(),
           num_envs, workers.size(), T * num_envs, overlap ? " (update overlapped with the next rollout)" : "",
           (budget_minutes > 0 ? std::to_string(budget_minutes) + " min" : max_iterations > 0 ? std::to_string(max_iterations) + " iterations" : std::string("none")).c_str(),
           run_dir.c_str());
  if ((max_iterations > 0 && counters.iteration >= max_iterations) ||
      (budget_minutes > 0 && counters.elapsed_s >= budget_minutes * 60.0)) {
    ROS_WARN("trainer_node: the run already used its budget (iteration %ld, %.1f min); pass a larger "
             "iterations:= or minutes:= to continue it", counters.iteration, counters.elapsed_s / 60.0);
    return 0;
  }
  int t = 0;
  bool have_prev = false;
  double reward_sum = 0;
  auto it_start = Clock::now();
  const double elapsed0 = counters.elapsed_s;
  const auto run_start = Clock::now();
  torch::Tensor obs, reward, done;
  while (!stop && ros::ok()) {
    if (!waitTick(stop)) break;
    observe(obs, reward, done);
    if (have_prev) {
      buf->rewards[t - 1] = reward;
      reward_sum += reward.sum().item<double>();
    }
    bookkeep(done);
    if (t == T) {  // rollout full: bootstrap from this obs, update, log, checkpoint
      const auto tu = Clock::now();
      torch::Tensor next_value;
      {
        torch::NoGradGuard ng;
        next_value = acting->value(obs);
      }
      if (!overlap) {
        last_u = ppo->update(*buf, next_value, done);
        t_update += seconds(tu, Clock::now());
      } else {  // join the update of the last rollout, then start this one's on its own thread
        finishUpdate();
        learning::RolloutBuffer* full = buf;
        buf = buf == &buf_a ? buf_b.get() : &buf_a;
        pending = std::async(std::launch::async, [this, full, next_value, done] {
          torch::set_num_threads(torch_threads);  // a new thread starts with the machine's default
          return ppo->update(*full, next_value, done);
        });
      }
      ++counters.iteration;
      counters.env_steps += static_cast<std::int64_t>(T) * num_envs;
      counters.elapsed_s = elapsed0 + seconds(run_start, Clock::now());
      humanoid_skills::TrainingStats s;
      s.header.stamp = ros::Time::now();
      s.scenario = scenario;
      s.run_dir = run_dir;
      s.iteration = static_cast<std::uint32_t>(counters.iteration);
      s.env_steps = static_cast<std::uint64_t>(counters.env_steps);
      for (const auto& w : workers) {
        s.workers.push_back(w.ns);
        s.worker_envs.push_back(w.num_envs);
        s.worker_env_steps.push_back(w.env_steps);
        s.worker_objects.push_back(w.fdesc->object_name);
        s.worker_episodes.push_back(static_cast<std::uint32_t>(w.it_episodes));
        s.worker_success_rate.push_back(w.it_episodes ? static_cast<float>(w.it_success) / w.it_episodes : NAN);
      }
      s.mean_reward = static_cast<float>(reward_sum / (static_cast<double>(T) * num_envs));
      // Scores and saves need the weights of this iteration's update: join it first.
      best_window.push(it_episodes, it_success, s.mean_reward);
      const bool save_full = counters.iteration % checkpoint_every == 0;
      if (overlap && (save_full || best_window.score() > counters.best_score)) finishUpdate();
      const learning::UpdateStats& u = last_u;
      const double it_s = seconds(it_start, Clock::now());
      s.elapsed_s = static_cast<float>(counters.elapsed_s);
      s.env_steps_per_s = static_cast<float>(T * num_envs / std::max(1e-9, it_s));
      s.loss = u.loss;
      s.policy_loss = u.pg_loss;
      s.value_loss = u.v_loss;
      s.entropy = u.entropy;
      s.approx_kl = u.approx_kl;
      s.clip_fraction = u.clipfrac;
      s.explained_variance = u.explained_variance;
      s.learning_rate = u.learning_rate;
      s.episodes = it_episodes;
      s.mean_episode_return = it_episodes ? static_cast<float>(it_return / it_episodes) : NAN;
      s.success_rate = it_episodes ? static_cast<float>(it_success) / it_episodes : NAN;
      s.milestone_names = milestone_names;
      for (int k : it_pass) s.milestone_pass_rate.push_back(it_episodes ? static_cast<float>(k) / it_episodes : NAN);
      stats_pub.publish(s);
      writeCsvRow(s, u);
      // Progress line with ETA (from the time or iteration budget).
      double eta_min = NAN;
      if (budget_minutes > 0) eta_min = budget_minutes - counters.elapsed_s / 60.0;
      else if (max_iterations > 0) eta_min = (max_iterations - counters.iteration) * it_s / 60.0;
      std::printf("[%s] iter %ld | %ld env-steps | %.0f steps/s | reward/step %.4f | episodes %d | success %.2f | kl %.4f "
                  "| lr %.1e | ETA %.1f min\n",
                  scenario.c_str(), counters.iteration, static_cast<long>(counters.env_steps), s.env_steps_per_s,
                  s.mean_reward, it_episodes, s.success_rate, u.approx_kl, u.learning_rate, eta_min);
      std::fflush(stdout);
      saveRun(save_full, best_window.score());
      // Reset per-iteration totals.
      it_episodes = it_success = 0;
      for (auto& w : workers) w.it_episodes = w.it_success = 0;
      it_return = reward_sum = it_zmax = it_zend = 0;
      std::fill(it_pass.begin(), it_pass.end(), 0);
      t_wait = t_obs = t_infer = t_update = 0;
      late_commands += it_late_commands;
      missing_commands += it_missing_commands;
      it_late_commands = it_missing_commands = 0;
      it_start = Clock::now();
      t = 0;
      const bool out_of_time = budget_minutes > 0 && counters.elapsed_s >= budget_minutes * 60.0;
      const bool out_of_iterations = max_iterations > 0 && counters.iteration >= max_iterations;
      if (out_of_time || out_of_iterations) break;
    }
    const auto ti = Clock::now();
    if (overlap && t == 0) act_gen.set_current_seed(seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(counters.iteration));
    learning::ActionAndValue av;
    {
      torch::NoGradGuard ng;
      av = learning::getActionAndValue(acting, obs, torch::Tensor(), &act_gen);
    }
    buf->obs[t] = obs;
    buf->dones[t] = done;
    buf->actions[t] = av.action;
    buf->logprobs[t] = av.logprob;
    buf->values[t] = av.value;
    t_infer += seconds(ti, Clock::now());
    publish(av.action);
    have_prev = true;
    ++t;
  }
  finishUpdate();
  counters.elapsed_s = elapsed0 + seconds(run_start, Clock::now());
  saveRun(true, -1e18, true);  // no score: best.pt is left as it is
  ROS_INFO("trainer_node: ticks that waited for the previous command: %ld; observed without it: %ld",
           late_commands + it_late_commands, missing_commands + it_missing_commands);
  if (stop) ROS_INFO("trainer_node: stopped by signal; resume with resume:=%s", run_dir.c_str());
  return 0;
}

void TrainerRunner::Impl::writeScoreCurve() {
  // score_passing.csv: the paper's per-experiment figure data (percentage of envs that have passed
  // each milestone by each episode step, and the success rate).
  const std::size_t m = milestone_names.size();
  const double dt = workers[0].sdesc->dt;
  std::ostringstream out;
  out << "episode_step,time_s,envs";
  for (const auto& n : milestone_names) out << "," << n;
  out << ",success\n";
  for (std::size_t t = 0; t < curve_count.size(); ++t) {
    if (!curve_count[t]) continue;
    out << t << "," << t * dt << "," << curve_count[t];
    for (std::size_t k = 0; k <= m; ++k) out << "," << 100.0 * curve_pass[t * (m + 1) + k] / curve_count[t];
    out << "\n";
  }
  fs::create_directories(run_dir);
  learning::writeAtomically(run_dir + "/score_passing.csv", [&](const std::string& tmp) { std::ofstream(tmp) << out.str(); });
}

int TrainerRunner::Impl::evaluate(const std::atomic<bool>& stop) {
  torch::Tensor obs, reward, done;
  bool first = true;
  while (!stop && ros::ok() && it_episodes < eval_episodes) {
    if (!waitTick(stop)) break;
    observe(obs, reward, done);
    if (first) done.fill_(0.0);  // the first state's episode has no past
    first = false;
    bookkeep(done);
    for (const auto& w : workers) {
      const auto& st = *w.state;
      const std::size_t n = static_cast<std::size_t>(w.num_envs) * sim::kNumContactKinds;
      if (st.penetration.size() == n && st.contact_points.size() == n) {
        eval_penetration.addBatch(st.penetration.data(), st.contact_points.data(), w.num_envs);
      }
    }
    // Per episode step: how many envs have passed each milestone so far, and succeeded so far.
    const std::size_t m = milestone_names.size();
    for (const auto& w : workers) {
      for (int e = 0; e < w.num_envs; ++e) {
        const int g = w.offset + e;
        const std::size_t t = w.state->episode_step.size() > static_cast<std::size_t>(e) ? w.state->episode_step[e] : 0;
        if (t >= curve_count.size()) {
          curve_count.resize(t + 1, 0);
          curve_pass.resize((t + 1) * (m + 1), 0);
        }
        ++curve_count[t];
        for (std::size_t k = 0; k < m; ++k) curve_pass[t * (m + 1) + k] += ep_passed[g * m + k];
        curve_pass[t * (m + 1) + m] += ep_success[g];
      }
    }
    torch::NoGradGuard ng;
    publish(ppo->model()->actionMean(obs));
  }
  writeScoreCurve();
  fs::create_directories(run_dir);
  keepScenario();
  auto rate = [&](const std::string& name) {
    const auto it = std::find(milestone_names.begin(), milestone_names.end(), name);
    return it == milestone_names.end() || !it_episodes ? NAN
                                                       : static_cast<double>(it_pass[it - milestone_names.begin()]) / it_episodes;
  };
  const double success = it_episodes ? static_cast<double>(it_success) / it_episodes : NAN;
  const double ret = it_episodes ? it_return / it_episodes : NAN;
  std::ostringstream table;
  table << "| checkpoint | episodes | finger-object proximity | object-finger proximity | encapsulation | success | "
           "total reward |\n|---|---:|---:|---:|---:|---:|---:|\n";
  char row[512];
  std::snprintf(row, sizeof(row), "| %s | %d | %.3f | %.3f | %.3f | %.3f | %.3f |\n", checkpoint.c_str(), it_episodes,
                rate("finger_object_proximity"), rate("object_finger_proximity"), rate("encapsulation"), success, ret);
  table << row;
  // Every milestone's pass rate and the pelvis height (stand-up scenarios).
  table << "\nmilestones passed:";
  for (const auto& n : milestone_names) {
    std::snprintf(row, sizeof(row), " %s %.3f", n.c_str(), rate(n));
    table << row;
  }
  std::snprintf(row, sizeof(row), "\npelvis height (root link), mean over episodes: maximum %.3f m, at the end %.3f m\n",
                it_episodes ? it_zmax / it_episodes : NAN, it_episodes ? it_zend / it_episodes : NAN);
  table << row;
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "scenario" << YAML::Value << scenario << YAML::Key << "checkpoint" << YAML::Value
    << checkpoint << YAML::Key << "episodes" << YAML::Value << it_episodes << YAML::Key << "success_rate"
    << YAML::Value << success << YAML::Key << "mean_episode_return" << YAML::Value << ret;
  // What was evaluated, as the worker's descriptions say (a zero-shot run overrides the object).
  const auto& fd = *workers[0].fdesc;
  y << YAML::Key << "object" << YAML::Value << fd.object_name << YAML::Key << "robot" << YAML::Value
    << workers[0].sdesc->robot_name << YAML::Key << "representation" << YAML::Value
    << (fd.representation == "chwsc" ? "chwsc(" + std::to_string(fd.degree) + ")" : fd.representation);
  std::string command;
  if (pnh.getParam("command", command) && !command.empty()) y << YAML::Key << "command" << YAML::Value << command;
  // Pelvis (root link) height: the mean over episodes of its maximum and of its last value.
  y << YAML::Key << "pelvis_height_max_mean" << YAML::Value << (it_episodes ? it_zmax / it_episodes : NAN)
    << YAML::Key << "pelvis_height_end_mean" << YAML::Value << (it_episodes ? it_zend / it_episodes : NAN);
  // Ticks whose previous command came after the state and features (waited for) or not at all.
  y << YAML::Key << "late_commands" << YAML::Value << it_late_commands << YAML::Key << "missing_commands" << YAML::Value
    << it_missing_commands;
  // Contact penetration (m) over the evaluated env-steps that had a contact of each kind.
  y << YAML::Key << "penetration" << YAML::Value << YAML::BeginMap;
  table << "\ncontact penetration (mm, env-steps with a contact of the kind): ";
  for (int k = 0; k < sim::kNumContactKinds; ++k) {
    const auto& pen = eval_penetration;
    y << YAML::Key << sim::contactKindNames()[k] << YAML::Value << YAML::BeginMap << YAML::Key << "p50" << YAML::Value
      << pen.quantile(k, 0.5) << YAML::Key << "p99" << YAML::Value << pen.quantile(k, 0.99) << YAML::Key << "max"
      << YAML::Value << pen.max(k) << YAML::Key << "env_steps" << YAML::Value << pen.count(k) << YAML::EndMap;
    std::snprintf(row, sizeof(row), "%s%s p50 %.2f / p99 %.2f / max %.2f", k ? "; " : "",
                  sim::contactKindNames()[k].c_str(), 1e3 * pen.quantile(k, 0.5), 1e3 * pen.quantile(k, 0.99),
                  1e3 * pen.max(k));
    table << row;
  }
  table << "\n";
  y << YAML::EndMap;
  y << YAML::Key << "milestone_pass_rate" << YAML::Value << YAML::BeginMap;
  for (std::size_t k = 0; k < milestone_names.size(); ++k) {
    y << YAML::Key << milestone_names[k] << YAML::Value << rate(milestone_names[k]);
  }
  y << YAML::EndMap << YAML::EndMap;
  learning::writeAtomically(run_dir + "/evaluation.yaml", [&](const std::string& tmp) { std::ofstream(tmp) << y.c_str() << "\n"; });
  std::printf("\n%s\n", table.str().c_str());
  learning::writeAtomically(run_dir + "/evaluation.md", [&](const std::string& tmp) { std::ofstream(tmp) << table.str(); });
  ROS_INFO("trainer_node: evaluation written to %s/evaluation.{yaml,md} and score_passing.csv", run_dir.c_str());
  return it_episodes >= eval_episodes ? 0 : 1;
}

}  // namespace humanoid_skills::ros_bridge
