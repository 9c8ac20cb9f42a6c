#include "humanoid_skills/ros/trainer_runner.h"

#include <humanoid_skills/TrainingStats.h>

#include <ctime>
#include <filesystem>
#include <fstream>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/scenario_file.h"
#include "humanoid_skills/common/yaml_util.h"
#include "humanoid_skills/control/composer.h"
#include "humanoid_skills/learning/atomic_file.h"
#include "humanoid_skills/learning/checkpoint.h"
#include "humanoid_skills/learning/evaluation.h"
#include "humanoid_skills/learning/rollout.h"
#include "humanoid_skills/learning/trainer_config.h"
#include "humanoid_skills/learning/training_state.h"
#include "humanoid_skills/model/robot_model.h"
#include "humanoid_skills/ros/param_loading.h"
#include "humanoid_skills/ros/topic_vec_env.h"

namespace humanoid_skills::ros_bridge {
namespace fs = std::filesystem;

namespace {
std::string nowStamp() {
  char buf[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof(buf), "%Y%m%d_%H%M%S", std::localtime(&t));
  return buf;
}
}  // namespace

struct TrainerRunner::Impl {
  ros::NodeHandle nh, pnh;
  ros::CallbackQueue queue;
  learning::TrainerConfig cfg;
  std::string root;
  YAML::Node composition;  ///< read against the robot once the workers' sim has described it
  std::vector<int> slots;
  std::vector<std::string> joint_names;
  std::string action_mode = "torque";  ///< the policy's, from the composition file
  ros::Publisher stats_pub;

  void load();
  /// The policy's joints: its claim in the composition file, on the robot the workers simulate.
  void claimJoints(const model::RobotModel& robot);
  /// The run directory keeps the scenario it ran, resolved (base: chain merged), so that it stands
  /// alone for resume, evaluation and scripts/report.
  void keepScenario() const;
  int train(TopicVecEnv& env, const std::atomic<bool>& stop);
  int evaluate(TopicVecEnv& env, const std::atomic<bool>& stop);
  void publishStats(const learning::IterationReport& r, const TopicVecEnv& env) const;
};

TrainerRunner::TrainerRunner(ros::NodeHandle nh, ros::NodeHandle pnh) : impl_(std::make_unique<Impl>()) {
  impl_->nh = nh;
  impl_->pnh = pnh;
  impl_->nh.setCallbackQueue(&impl_->queue);
  impl_->load();
}

TrainerRunner::~TrainerRunner() = default;

void TrainerRunner::Impl::load() {
  const std::string ns = pnh.getNamespace();
  const std::string scenario = applyScenario(pnh, "trainer");
  root = packageRoot(pnh);
  YAML::Node p = paramsAsYaml(pnh);
  if (!scenario.empty()) p["scenario"] = scenario;
  cfg = learning::TrainerConfig::fromYaml(p, loadYamlFile(packagePath(pnh, "ppo_config", "config/ppo.yaml", root)), root,
                                          ns, nowStamp());
  composition = loadYamlFile(packagePath(pnh, "composition", "config/composition.yaml", root));
  stats_pub = nh.advertise<humanoid_skills::TrainingStats>("training_stats", 16, true);
}

void TrainerRunner::Impl::claimJoints(const model::RobotModel& robot) {
  const std::string ns = pnh.getNamespace();
  const auto comp = control::CompositionConfig::fromYaml(composition, robot, ns + "/composition");
  for (const auto& c : comp.policies) {
    if (c.name == cfg.policy) {
      slots = c.joints;
      action_mode = control::actionModeName(c.mode);
    }
  }
  if (slots.empty()) throw ConfigError(ns + "/policy: '" + cfg.policy + "' is not a policy of the composition file (or claims no joint)");
  for (int s : slots) joint_names.push_back(robot.joints()[robot.actuatedJoints()[s]].name);
}

void TrainerRunner::Impl::keepScenario() const {
  std::string file;
  if (!pnh.getParam("scenario_file", file) || file.empty()) return;
  file = resolvePath(file, root);
  const std::string text = dumpScenario(loadScenario(file, root), file);
  fs::create_directories(cfg.run_dir);
  learning::writeAtomically(cfg.run_dir + "/scenario.yaml", [&](const std::string& tmp) { std::ofstream(tmp) << text; });
}

int TrainerRunner::run(const std::atomic<bool>& stop) {
  Impl& m = *impl_;
  TopicVecEnv env(m.nh, m.queue, m.cfg.workers, m.cfg.policy, m.cfg.wait_timeout, stop);
  if (!env.waitDescriptions()) return stop ? 0 : 1;
  m.claimJoints(env.robot());
  env.setSlots(m.slots);
  if (m.cfg.mode == "train" && !m.cfg.worker_objects.empty()) env.checkObjects(m.cfg.worker_objects);
  torch::set_num_threads(m.cfg.torch_threads);
  torch::manual_seed(m.cfg.seed);
  const int code = m.cfg.mode == "evaluate" ? m.evaluate(env, stop) : m.train(env, stop);
  if (env.dropped()) ROS_WARN("trainer_node: %lu state/features messages dropped (they did not fit)", static_cast<unsigned long>(env.dropped()));
  return code;
}

void TrainerRunner::Impl::publishStats(const learning::IterationReport& r, const TopicVecEnv& env) const {
  humanoid_skills::TrainingStats s;
  s.header.stamp = ros::Time::now();
  s.scenario = cfg.scenario;
  s.run_dir = cfg.run_dir;
  s.iteration = static_cast<std::uint32_t>(r.iteration);
  s.env_steps = static_cast<std::uint64_t>(r.env_steps);
  const auto groups = env.groups();
  for (std::size_t g = 0; g < groups.size(); ++g) {
    s.workers.push_back(groups[g].name);
    s.worker_envs.push_back(groups[g].envs);
    s.worker_env_steps.push_back(groups[g].env_steps);
    s.worker_objects.push_back(groups[g].object);
    const int n = r.episodes.group_episodes[g];
    s.worker_episodes.push_back(static_cast<std::uint32_t>(n));
    s.worker_success_rate.push_back(n ? static_cast<float>(r.episodes.group_successes[g]) / n : NAN);
  }
  s.elapsed_s = static_cast<float>(r.elapsed_s);
  s.env_steps_per_s = static_cast<float>(r.env_steps_per_s);
  const auto& u = r.update;
  s.loss = u.loss;
  s.policy_loss = u.pg_loss;
  s.value_loss = u.v_loss;
  s.entropy = u.entropy;
  s.approx_kl = u.approx_kl;
  s.clip_fraction = u.clipfrac;
  s.explained_variance = u.explained_variance;
  s.learning_rate = u.learning_rate;
  s.mean_reward = static_cast<float>(r.mean_reward);
  s.episodes = r.episodes.episodes;
  s.mean_episode_return = static_cast<float>(r.episodes.meanReturn());
  s.success_rate = static_cast<float>(r.episodes.successRate());
  s.milestone_names = env.milestoneNames();
  for (std::size_t k = 0; k < s.milestone_names.size(); ++k) s.milestone_pass_rate.push_back(r.episodes.passRate(k));
  stats_pub.publish(s);
}

int TrainerRunner::Impl::train(TopicVecEnv& env, const std::atomic<bool>& stop) {
  const auto layout = env.layout();
  std::vector<std::string> components = cfg.observation;
  if (components.empty()) {
    for (const auto& c : layout.components()) components.push_back(c.name);
  }
  const std::vector<int> indices = layout.indices(components, joint_names);
  env.setObservation(indices, cfg.episode_length);
  const auto success = learning::SuccessRule::fromNames(cfg.success, env.milestoneNames(), pnh.getNamespace() + "/success");
  learning::PolicyConfig pc{static_cast<int>(indices.size()), static_cast<int>(slots.size()), cfg.hidden, cfg.ppo.init_log_std};
  learning::CheckpointMeta meta{layout, components, joint_names, pc, cfg.scenario, cfg.seed, 0, action_mode, env.controlDt()};
  learning::Ppo ppo(learning::ActorCritic(pc), cfg.ppo, cfg.seed);
  learning::RunDirectory rundir(cfg.run_dir, cfg.keep_last);
  learning::TrainCounters counters;
  if (!cfg.init_checkpoint.empty()) {
    const learning::CheckpointMeta from = learning::initFromCheckpoint(ppo.model(), cfg.init_checkpoint, meta);
    ppo.warmStart();
    ROS_INFO("trainer_node: starts from the weights and normaliser of %s (scenario '%s', iteration %ld); optimiser, "
             "counters and the aids' curricula start anew, the learning rate at %.1e", cfg.init_checkpoint.c_str(),
             from.scenario.c_str(), from.iteration, ppo.learningRate());
  }
  if (!cfg.resume.empty()) {
    counters = learning::loadTrainingState(rundir.statePath(), ppo);
    ROS_INFO("trainer_node: resumed %s at iteration %ld (%ld env-steps, %.1f min trained)", cfg.run_dir.c_str(),
             counters.iteration, static_cast<long>(counters.env_steps), counters.elapsed_s / 60.0);
  }
  fs::create_directories(cfg.run_dir);
  if (cfg.resume.empty()) keepScenario();
  ROS_INFO("trainer_node: scenario '%s', policy '%s' (%zu joints, %zu inputs, hidden %s), %d envs from %zu worker(s), "
           "batch %d%s, budget %s; run %s",
           cfg.scenario.c_str(), cfg.policy.c_str(), slots.size(), indices.size(), YAML::Dump(YAML::Node(cfg.hidden)).c_str(),
           env.numEnvs(), cfg.workers.size(), cfg.ppo.num_steps * env.numEnvs(),
           cfg.ppo.overlap_update ? " (update overlapped with the next rollout)" : "",
           (cfg.budget_minutes > 0   ? std::to_string(cfg.budget_minutes) + " min"
            : cfg.max_iterations > 0 ? std::to_string(cfg.max_iterations) + " iterations"
                                     : std::string("none"))
               .c_str(),
           cfg.run_dir.c_str());
  learning::TrainLoopConfig lc;
  lc.scenario = cfg.scenario;
  lc.checkpoint_every = cfg.checkpoint_every;
  lc.best_min_episodes = cfg.best_min_episodes;
  lc.budget_minutes = cfg.budget_minutes;
  lc.max_iterations = cfg.max_iterations;
  lc.torch_threads = cfg.torch_threads;
  lc.seed = cfg.seed;
  lc.assist = cfg.assist;
  lc.strength = cfg.strength;
  lc.calm = cfg.calm;
  learning::TrainLoop loop(ppo, rundir, meta, counters, lc, success);
  loop.run(env, stop, [&](const learning::IterationReport& r) { publishStats(r, env); });
  ROS_INFO("trainer_node: saved %s at iteration %ld (best score %.3f over >= %d episodes in best.pt)", cfg.run_dir.c_str(),
           loop.counters().iteration, loop.counters().best_score, cfg.best_min_episodes);
  if (stop) ROS_INFO("trainer_node: stopped by signal; resume with resume:=%s", cfg.run_dir.c_str());
  return 0;
}

int TrainerRunner::Impl::evaluate(TopicVecEnv& env, const std::atomic<bool>& stop) {
  const auto layout = env.layout();
  learning::CheckpointMeta m;
  learning::ActorCritic model = learning::loadCheckpoint(cfg.checkpoint, layout, joint_names, &m);
  learning::checkActionMode(m, cfg.checkpoint, action_mode, "the composition file of policy '" + cfg.policy + "'");
  // The evaluator acts on every state: the sim must step at the checkpoint's control step.
  if (learning::controlEvery(m, env.controlDt(), "this scenario's sim") != 1) {
    throw CheckpointError(cfg.checkpoint + ": trained at a control step of " + std::to_string(m.control_dt) +
                                    " s, but this scenario's sim steps " + std::to_string(env.controlDt()) +
                                    " s; evaluate it on its own scenario's sim.dt (the composed run holds its actions)");
  }
  env.setObservation(layout.indices(m.components, joint_names), cfg.episode_length);
  ROS_INFO("trainer_node: evaluating %s (scenario '%s', iteration %ld) over %d episodes", cfg.checkpoint.c_str(),
           m.scenario.c_str(), m.iteration, cfg.eval_episodes);
  const auto success = learning::SuccessRule::fromNames(cfg.success, env.milestoneNames(), pnh.getNamespace() + "/success");
  const auto result = learning::evaluatePolicy(env, model, cfg.eval_episodes, success, stop, cfg.walk_gate, cfg.walk_distance);
  // What was evaluated, as the worker's descriptions say (a zero-shot run overrides the object).
  const auto& fd = env.featureDescription();
  std::vector<std::pair<std::string, std::string>> about = {
      {"scenario", cfg.scenario},
      {"checkpoint", cfg.checkpoint},
      {"object", fd.object_name},
      {"robot", env.simDescription().robot_name},
      {"representation", fd.representation == "chwsc" ? "chwsc(" + std::to_string(fd.degree) + ")" : fd.representation}};
  std::string command;
  if (pnh.getParam("command", command) && !command.empty()) about.emplace_back("command", command);
  learning::writeEvaluation(cfg.run_dir, result, about, env.simDescription().dt);
  keepScenario();
  ROS_INFO("trainer_node: evaluation written to %s/evaluation.{yaml,md} and score_passing.csv", cfg.run_dir.c_str());
  return result.complete ? 0 : 1;
}

}  // namespace humanoid_skills::ros_bridge
