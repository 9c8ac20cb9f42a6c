#include "humanoid_skills/learning/checkpoint.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/yaml_util.h"
#include "humanoid_skills/learning/atomic_file.h"

namespace humanoid_skills::learning {

void saveCheckpoint(const std::string& path, ActorCritic& model, const CheckpointMeta& m) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "scenario" << YAML::Value << m.scenario;
  y << YAML::Key << "seed" << YAML::Value << m.seed;
  y << YAML::Key << "iteration" << YAML::Value << m.iteration;
  y << YAML::Key << "action_mode" << YAML::Value << m.action_mode;
  y << YAML::Key << "control_dt" << YAML::Value << m.control_dt;
  y << YAML::Key << "obs_dim" << YAML::Value << m.config.obs_dim;
  y << YAML::Key << "act_dim" << YAML::Value << m.config.act_dim;
  y << YAML::Key << "hidden" << YAML::Value << YAML::Flow << m.config.hidden;
  y << YAML::Key << "components" << YAML::Value << YAML::Flow << m.components;
  y << YAML::Key << "joints" << YAML::Value << YAML::Flow << m.joints;
  y << YAML::Key << "layout" << YAML::Value << YAML::BeginSeq;
  for (const auto& c : m.layout.components()) {
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << c.name << YAML::Key << "offset"
      << YAML::Value << c.offset << YAML::Key << "size" << YAML::Value << c.size << YAML::EndMap;
  }
  y << YAML::EndSeq << YAML::EndMap;
  // The archive first, then the sidecar: a reader that finds the new sidecar finds the new archive.
  writeAtomically(path, [&](const std::string& tmp) {
    torch::serialize::OutputArchive archive;
    model->save(archive);
    archive.save_to(tmp);
  });
  writeAtomically(path + ".yaml", [&](const std::string& tmp) {
    std::ofstream f(tmp);
    f << "# humanoid_skills checkpoint sidecar: what the weights in the archive expect\n" << y.c_str() << "\n";
    if (!f) throw std::runtime_error("write failed");
  });
}

CheckpointMeta readCheckpointMeta(const std::string& path) {
  const std::string mp = path + ".yaml";
  YAML::Node y;
  try {
    y = loadYamlFile<CheckpointError>(mp);
  } catch (const CheckpointError& e) {
    throw CheckpointError(std::string(e.what()) + " (every checkpoint has a .yaml sidecar next to it)");
  }
  CheckpointMeta m;
  m.scenario = yamlGetOr<std::string, CheckpointError>(y, "scenario", "", mp);
  m.seed = yamlGetOr<std::uint64_t, CheckpointError>(y, "seed", 0, mp);
  m.iteration = yamlGetOr<long, CheckpointError>(y, "iteration", 0, mp);
  m.action_mode = yamlGetOr<std::string, CheckpointError>(y, "action_mode", "torque", mp);
  m.control_dt = yamlGetOr<double, CheckpointError>(y, "control_dt", 0.005, mp);
  if (!(m.control_dt > 0)) throw CheckpointError(mp + ".control_dt: must be > 0 s (the control step it was trained at)");
  m.config.obs_dim = yamlGet<int, CheckpointError>(y, "obs_dim", mp);
  m.config.act_dim = yamlGet<int, CheckpointError>(y, "act_dim", mp);
  m.config.hidden = yamlGet<std::vector<int>, CheckpointError>(y, "hidden", mp);
  m.components = yamlGet<std::vector<std::string>, CheckpointError>(y, "components", mp);
  m.joints = yamlGet<std::vector<std::string>, CheckpointError>(y, "joints", mp);
  std::vector<control::Component> comps;
  const YAML::Node lay = y["layout"];
  if (!lay || !lay.IsSequence()) throw CheckpointError(mp + ".layout: missing (a list of {name, offset, size})");
  for (std::size_t i = 0; i < lay.size(); ++i) {
    const std::string w = mp + ".layout[" + std::to_string(i) + "]";
    comps.push_back({yamlGet<std::string, CheckpointError>(lay[i], "name", w), yamlGet<int, CheckpointError>(lay[i], "offset", w),
                     yamlGet<int, CheckpointError>(lay[i], "size", w)});
  }
  try {
    m.layout = control::ObservationLayout::fromComponents(comps);
  } catch (const ConfigError& e) {
    throw CheckpointError(mp + ": " + e.what());
  }
  return m;
}

void checkActionMode(const CheckpointMeta& m, const std::string& path, const std::string& expected,
                     const std::string& where) {
  if (m.action_mode == expected) return;
  throw CheckpointError(path + ": trained with action_mode " + m.action_mode + ", but " + where + " runs it as " + expected +
                        " (set action_mode: " + m.action_mode + " for this policy in the composition file, or pick a checkpoint "
                        "trained in " + expected + ")");
}

int controlEvery(const CheckpointMeta& m, double sim_dt, const std::string& where) {
  const double ratio = m.control_dt / sim_dt;
  const long every = std::lround(ratio);
  // BatchState carries dt as float32: a ratio within 1e-4 of a whole number is that number.
  if (sim_dt > 0 && every >= 1 && std::abs(ratio - static_cast<double>(every)) < 1e-4) return static_cast<int>(every);
  throw CheckpointError("checkpoint of scenario '" + m.scenario + "' was trained at a control step of " +
                        std::to_string(m.control_dt) + " s, but " + where + " steps " + std::to_string(sim_dt) +
                        " s: it holds each action over a whole number of the run's steps (run the sim at control_dt / n for a "
                        "whole n >= 1)");
}

ActorCritic loadCheckpoint(const std::string& path, const control::ObservationLayout& layout,
                           const std::vector<std::string>& joints, CheckpointMeta* meta_out) {
  const CheckpointMeta m = readCheckpointMeta(path);
  const std::string diff = layout.differenceIn(m.layout, m.components);
  if (!diff.empty()) {
    throw CheckpointError(path + ": the checkpoint does not fit this observation layout: " + diff +
                          " (trained with another robot variant or representation; pick the matching checkpoint "
                          "or scenario)");
  }
  if (m.joints != joints) {
    std::string what = "it commands " + std::to_string(m.joints.size()) + " joints, this robot " +
                       std::to_string(joints.size());
    for (std::size_t i = 0; i < std::min(m.joints.size(), joints.size()); ++i) {
      if (m.joints[i] != joints[i]) {
        what = "joint " + std::to_string(i) + " is '" + m.joints[i] + "', expected '" + joints[i] + "'";
        break;
      }
    }
    throw CheckpointError(path + ": the checkpoint does not fit the joints: " + what);
  }
  // The sidecar's sizes against what they must be: obs_dim the entries its components select,
  // act_dim its joints, and the weights the network the sidecar describes.
  std::size_t selected = 0;
  try {
    selected = layout.indices(m.components, m.joints).size();
  } catch (const ConfigError& e) {
    throw CheckpointError(path + ": its components do not apply to this layout (" + e.what() + ")");
  }
  if (static_cast<std::size_t>(m.config.obs_dim) != selected) {
    throw CheckpointError(path + ".yaml: obs_dim " + std::to_string(m.config.obs_dim) + ", but its components select " +
                          std::to_string(selected) + " entries");
  }
  if (static_cast<std::size_t>(m.config.act_dim) != m.joints.size()) {
    throw CheckpointError(path + ".yaml: act_dim " + std::to_string(m.config.act_dim) + ", but it lists " +
                          std::to_string(m.joints.size()) + " joints");
  }
  ActorCritic model(m.config);
  std::vector<std::pair<std::string, std::vector<int64_t>>> sizes;
  for (const auto& p : model->named_parameters()) sizes.emplace_back(p.key(), p.value().sizes().vec());
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    model->load(archive);
  } catch (const std::exception& e) {
    throw CheckpointError(path + ": cannot read the weights (" + std::string(e.what()).substr(0, 200) + ")");
  }
  // Module::load replaces tensors whatever their sizes.
  for (const auto& [name, want] : sizes) {
    const auto got = model->named_parameters()[name].sizes().vec();
    if (got != want) {
      throw CheckpointError(path + ": the weights of '" + name + "' do not have the sizes its sidecar's network gives "
                            "(hidden or obs_dim in " + path + ".yaml is not the trained network's)");
    }
  }
  if (meta_out) *meta_out = m;
  return model;
}

CheckpointMeta initFromCheckpoint(ActorCritic& model, const std::string& path, const CheckpointMeta& run) {
  CheckpointMeta m;
  ActorCritic net = loadCheckpoint(path, run.layout, run.joints, &m);
  auto refuse = [&](const std::string& what) {
    throw CheckpointError(path + ": cannot start this run from it: " + what);
  };
  if (m.components != run.components) refuse("it reads other observation components than the scenario's trainer.observation");
  if (m.config.obs_dim != run.config.obs_dim || m.config.act_dim != run.config.act_dim || m.config.hidden != run.config.hidden) {
    refuse("its network has other sizes than the scenario's trainer.network");
  }
  checkActionMode(m, path, run.action_mode, "init_checkpoint");
  if (std::abs(m.control_dt - run.control_dt) > 1e-9) {
    refuse("it was trained at a control step of " + std::to_string(m.control_dt) + " s, this run steps " +
           std::to_string(run.control_dt) + " s");
  }
  copyActorCritic(model, net);
  return m;
}

}  // namespace humanoid_skills::learning
