#pragma once
/// Param loading: a rosparam namespace as a YAML node, so the core's validated fromYaml() is
/// the one reader of every config (docs/method.md §9, rule 5).
#include <ros/node_handle.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "humanoid_skills/common/yaml_util.h"

namespace humanoid_skills::ros_bridge {

/// The whole private namespace of `nh` (its params, recursively) as a YAML map.
YAML::Node paramsAsYaml(const ros::NodeHandle& nh);
/// Scenarios (config/scenarios/*.yaml): when the private param `scenario_file` is set, that file's
/// map `section` (sim, features, composer, pose_policy, trainer) is written over the node's private
/// params, so one file defines the experiment on top of the defaults each launch file loads. A
/// file with `base:` is read over its base first (common/scenario_file.h). Throws ConfigError
/// naming the file when it cannot be read. Returns the scenario's `name`, or "".
/// `required`: a file without that section is an error (a policy node told its scenario_section).
std::string applyScenario(const ros::NodeHandle& pnh, const std::string& section, bool required = false);
/// The package root: param `~package_root` if set, else rospack's path of humanoid_skills.
std::string packageRoot(const ros::NodeHandle& pnh);
using humanoid_skills::resolvePath;  // common/yaml_util.h
/// Private param `key` (default `fallback`) as a path; a relative path is taken from `root`.
std::string packagePath(const ros::NodeHandle& pnh, const std::string& key, const std::string& fallback,
                        const std::string& root);

using humanoid_skills::nameList;  // common/yaml_util.h

}  // namespace humanoid_skills::ros_bridge
