#pragma once
/// Scenario files (config/scenarios/*.yaml): one file per experiment, with one section of private
/// params per node (sim, features, composer, pose_policy, trainer, render). A file may name a
/// `base:` scenario (a path, absolute or relative to the package root) and then holds only what
/// differs from it, e.g.
///
///   name: my_trial
///   base: config/scenarios/grasp_hand_quick.yaml
///   trainer: {ppo: {ent_coef: 1.0e-3}}
///
/// Sections merge key by key, and a key whose value is a map in both files merges one level
/// deeper (the way applyScenario writes a section over a node's defaults), so the entry above
/// changes one PPO constant and keeps the base's others. Bases may chain.
#include <yaml-cpp/yaml.h>

#include <string>

namespace humanoid_skills {

/// `over` written over `base` with the rule above (neither is modified).
YAML::Node mergeScenario(const YAML::Node& base, const YAML::Node& over, const std::string& where);

/// Reads a scenario file and its chain of bases into one map without `base:`; throws ConfigError
/// naming the file on a missing or malformed file, a file without `name`, a section that is not a
/// map, or a cycle of bases.
YAML::Node loadScenario(const std::string& file, const std::string& package_root);

/// The resolved scenario as YAML text, headed by a comment naming the file it came from (what a
/// run directory keeps as scenario.yaml, so that it stands alone).
std::string dumpScenario(const YAML::Node& scenario, const std::string& source_file);

}  // namespace humanoid_skills
