#pragma once
/// Small helpers to read YAML with errors that name the file, the key and the fix.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>

#include "common/errors.h"

namespace humanoid_skills {

/// Loads a YAML file; throws E(file + parse error) on a missing or malformed file.
template <class E = ConfigError>
YAML::Node loadYamlFile(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw E(path + ": cannot open the file; check the path (relative paths are relative to the "
            "working directory)");
  } catch (const YAML::Exception& e) {
    throw E(path + ": malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

/// Reads a required key; throws E naming `where.key` when missing or of the wrong type.
template <class T, class E = ConfigError>
T yamlGet(const YAML::Node& node, const std::string& key, const std::string& where) {
  if (!node || !node.IsMap() || !node[key]) {
    throw E(where + ": missing required key '" + key + "'");
  }
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception& e) {
    throw E(where + "." + key + ": wrong type (" + e.msg + ")");
  }
}

/// Reads an optional key with a default.
template <class T, class E = ConfigError>
T yamlGetOr(const YAML::Node& node, const std::string& key, const T& fallback,
            const std::string& where) {
  if (!node || !node[key]) return fallback;
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception& e) {
    throw E(where + "." + key + ": wrong type (" + e.msg + ")");
  }
}

/// Reads a 3-vector written as [x, y, z].
template <class E = ConfigError>
Eigen::Vector3d yamlVec3(const YAML::Node& node, const std::string& key, const std::string& where) {
  if (!node || !node[key]) throw E(where + ": missing required key '" + key + "' ([x, y, z])");
  const YAML::Node v = node[key];
  if (!v.IsSequence() || v.size() != 3) {
    throw E(where + "." + key + ": expected a list of 3 numbers [x, y, z]");
  }
  try {
    return {v[0].as<double>(), v[1].as<double>(), v[2].as<double>()};
  } catch (const YAML::Exception&) {
    throw E(where + "." + key + ": expected numbers in [x, y, z]");
  }
}

}  // namespace humanoid_skills
