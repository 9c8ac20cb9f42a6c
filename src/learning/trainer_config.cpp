#include "humanoid_skills/learning/trainer_config.h"

#include <filesystem>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/yaml_util.h"

namespace humanoid_skills::learning {
namespace fs = std::filesystem;


namespace {
// A curriculum section {start, step, floor, milestone, pass_rate, min_episodes} over `defaults`;
// start 0 is off, else it lies in [lo, hi] and floor in [lo, start].
AidCurriculum readAid(const YAML::Node& a, const std::string& w, AidCurriculum ac, double lo, double hi, const char* unit) {
  if (!a) return ac;
  checkKnownKeys(a, {"start", "step", "floor", "milestone", "pass_rate", "min_episodes", "start_pose"}, w);
  ac.start = yamlGetOr<double>(a, "start", ac.start, w);
  ac.step = yamlGetOr<double>(a, "step", ac.step, w);
  ac.floor = yamlGetOr<double>(a, "floor", ac.floor, w);
  ac.milestone = yamlGetOr<std::string>(a, "milestone", ac.milestone, w);
  ac.pass_rate = yamlGetOr<double>(a, "pass_rate", ac.pass_rate, w);
  ac.min_episodes = yamlGetOr<int>(a, "min_episodes", ac.min_episodes, w);
  ac.start_pose = yamlGetOr<std::string>(a, "start_pose", ac.start_pose, w);
  const bool range_ok = ac.start == 0 || (ac.start >= lo && ac.start <= hi && ac.floor >= lo && ac.floor <= ac.start);
  if (!(ac.start >= 0) || !range_ok || !(ac.step > 0) || !(ac.pass_rate >= 0 && ac.pass_rate <= 1) || ac.min_episodes < 1) {
    throw ConfigError(w + ": start 0 (off) or in [" + std::to_string(lo).substr(0, 4) + ", " + std::to_string(hi).substr(0, 4) +
                      "] (" + unit + "), floor in [" + std::to_string(lo).substr(0, 4) +
                      ", start], step > 0, pass_rate in [0, 1] and min_episodes >= 1 are required");
  }
  return ac;
}
}  // namespace

TrainerConfig TrainerConfig::fromYaml(const YAML::Node& p, const YAML::Node& ppo_defaults, const std::string& root,
                                      const std::string& where, const std::string& stamp) {
  // Keys of this struct, then those the launch files and runner set beside them.
  checkKnownKeys(p,
                 {"mode", "policy", "workers", "observation", "worker_objects", "success", "episode_length",
                  "checkpoint_every", "keep_last", "best_min_episodes", "eval_episodes", "walk_gate", "walk_distance", "assist", "strength", "calm",
                  "torch_threads", "seed",
                  "wait_timeout", "budget", "network", "ppo", "resume", "init_checkpoint", "checkpoint", "output_dir", "run_dir", "scenario",
                  "budget_minutes", "budget_iterations", "scenario_file", "command", "ppo_config", "composition",
                  "package_root"},
                 where);
  TrainerConfig c;
  c.scenario = yamlGetOr<std::string>(p, "scenario", c.scenario, where);
  c.mode = yamlGetOr<std::string>(p, "mode", c.mode, where);
  if (c.mode != "train" && c.mode != "evaluate") throw ConfigError(where + "/mode: '" + c.mode + "'; use train or evaluate");
  c.policy = yamlGet<std::string>(p, "policy", where);
  c.workers = nameList(p, "workers", c.workers, where);
  if (c.workers.empty()) throw ConfigError(where + "/workers: at least one sim worker namespace");
  c.observation = yamlGetOr<std::vector<std::string>>(p, "observation", c.observation, where);
  c.worker_objects = yamlGetOr<std::vector<std::string>>(p, "worker_objects", c.worker_objects, where);
  c.success = yamlGetOr<std::vector<std::string>>(p, "success", c.success, where);
  c.episode_length = yamlGetOr<int>(p, "episode_length", c.episode_length, where);
  c.checkpoint_every = std::max(1, yamlGetOr<int>(p, "checkpoint_every", c.checkpoint_every, where));
  c.keep_last = yamlGetOr<int>(p, "keep_last", c.keep_last, where);
  c.best_min_episodes = yamlGetOr<int>(p, "best_min_episodes", c.best_min_episodes, where);
  if (c.best_min_episodes < 1) throw ConfigError(where + "/best_min_episodes: must be >= 1 (episodes behind the best.pt score)");
  c.eval_episodes = std::max(1, yamlGetOr<int>(p, "eval_episodes", c.eval_episodes, where));
  c.walk_gate = yamlGetOr<std::string>(p, "walk_gate", c.walk_gate, where);
  c.walk_distance = yamlGetOr<double>(p, "walk_distance", c.walk_distance, where);
  if (!(c.walk_distance > 0)) throw ConfigError(where + "/walk_distance: must be > 0 m");
  c.torch_threads = std::max(1, yamlGetOr<int>(p, "torch_threads", c.torch_threads, where));
  c.seed = yamlGetOr<std::uint64_t>(p, "seed", c.seed, where);
  c.wait_timeout = yamlGetOr<double>(p, "wait_timeout", c.wait_timeout, where);
  if (!(c.wait_timeout > 0)) throw ConfigError(where + "/wait_timeout: must be > 0 s");
  if (p["budget"]) {
    checkKnownKeys(p["budget"], {"minutes", "iterations"}, where + "/budget");
    c.budget_minutes = yamlGetOr<double>(p["budget"], "minutes", 0.0, where + "/budget");
    c.max_iterations = yamlGetOr<long>(p["budget"], "iterations", 0, where + "/budget");
  }
  // Launch-time overrides of the scenario's budget (train.launch minutes:= iterations:=): a resumed
  // run continues up to the new total.
  if (yamlGetOr<double>(p, "budget_minutes", 0.0, where) > 0) c.budget_minutes = p["budget_minutes"].as<double>();
  if (yamlGetOr<long>(p, "budget_iterations", 0, where) > 0) c.max_iterations = p["budget_iterations"].as<long>();
  c.assist = readAid(p["assist"], where + "/assist", c.assist, 0.0, 2.0, "x the robot's weight");
  AidCurriculum strength;
  strength.step = 0.1;
  strength.floor = 1.0;
  c.strength = readAid(p["strength"], where + "/strength", strength, 1.0, 3.0, "x each joint's torque limit");
  AidCurriculum calm;
  calm.step = 0.1;
  c.calm = readAid(p["calm"], where + "/calm", calm, 0.0, 1.0, "the share of the domain randomization withheld");
  if (p["network"]) {
    checkKnownKeys(p["network"], {"hidden"}, where + "/network");
    c.hidden = yamlGetOr<std::vector<int>>(p["network"], "hidden", c.hidden, where + "/network");
  }
  YAML::Node ppo_yaml = YAML::Clone(ppo_defaults ? ppo_defaults : YAML::Node(YAML::NodeType::Map));
  if (p["ppo"]) {
    for (const auto& kv : p["ppo"]) ppo_yaml[kv.first.as<std::string>()] = kv.second;
  }
  c.ppo = PpoConfig::fromYaml(ppo_yaml, where + "/ppo");
  c.resume = yamlGetOr<std::string>(p, "resume", "", where);
  c.init_checkpoint = yamlGetOr<std::string>(p, "init_checkpoint", "", where);
  if (!c.init_checkpoint.empty()) {
    if (!c.resume.empty()) {
      throw ConfigError(where + "/init_checkpoint: a resumed run continues its own weights; give init_checkpoint or resume, not both");
    }
    c.init_checkpoint = resolvePath(c.init_checkpoint, root);
    if (!fs::exists(c.init_checkpoint)) throw ConfigError(where + "/init_checkpoint: no file '" + c.init_checkpoint + "'");
  }
  c.checkpoint = yamlGetOr<std::string>(p, "checkpoint", "", where);
  if (!c.checkpoint.empty()) c.checkpoint = resolvePath(c.checkpoint, root);
  if (c.mode == "evaluate" && c.checkpoint.empty()) throw ConfigError(where + "/checkpoint: evaluate needs a checkpoint file");
  c.output_dir = resolvePath(yamlGetOr<std::string>(p, "output_dir", c.output_dir, where), root);
  if (!c.resume.empty()) {
    c.run_dir = resolvePath(c.resume, root);
    if (!fs::exists(c.run_dir + "/state.pt")) {
      throw ConfigError(where + "/resume: '" + c.run_dir + "' holds no state.pt; give a run directory of trainer_node");
    }
  } else {
    c.run_dir = yamlGetOr<std::string>(p, "run_dir", "", where);
    if (c.run_dir.empty()) c.run_dir = c.output_dir + "/" + c.scenario + "_" + (c.mode == "evaluate" ? "eval_" : "") + stamp;
    else c.run_dir = resolvePath(c.run_dir, root);
    if (c.mode == "train" && (fs::exists(c.run_dir + "/state.pt") || fs::exists(c.run_dir + "/progress.csv"))) {
      throw ConfigError(where + "/run_dir: '" + c.run_dir + "' already holds a run; continue it with resume:=" + c.run_dir +
                        " or give another run_dir");
    }
  }
  return c;
}

}  // namespace humanoid_skills::learning
