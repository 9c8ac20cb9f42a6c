#pragma once
/// Small helpers to read YAML with errors that name the file, the key and the fix.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "humanoid_skills/common/errors.h"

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

/// `path` as is when absolute, else relative to `root` (the package root).
inline std::string resolvePath(const std::string& path, const std::string& root) {
  return std::filesystem::path(path).is_absolute() ? path : (std::filesystem::path(root) / path).string();
}

/// Key `key` of `params` as a list of names: a YAML list, or one string of names separated by
/// commas or spaces (brackets ignored), which is what launch args and `_name:=a,b` give; `fallback`
/// when absent. Throws E naming `where` for any other type.
template <class E = ConfigError>
std::vector<std::string> nameList(const YAML::Node& params, const std::string& key,
                                  const std::vector<std::string>& fallback, const std::string& where) {
  const YAML::Node v = params[key];
  if (!v) return fallback;
  if (v.IsScalar()) {
    std::string list = v.as<std::string>();
    for (char& c : list) {
      if (c == ',' || c == '[' || c == ']') c = ' ';
    }
    std::istringstream in(list);
    std::vector<std::string> out;
    for (std::string name; in >> name;) out.push_back(name);
    return out;
  }
  return yamlGetOr<std::vector<std::string>, E>(params, key, fallback, where);
}

/// Levenshtein distance (for "did you mean" in key errors).
inline std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// Throws E naming `where`, the key and the nearest known key when `node` (a map) holds a key that
/// is not in `known`: a misspelt key must not silently leave its default in place.
template <class E = ConfigError>
void checkKnownKeys(const YAML::Node& node, const std::vector<std::string>& known, const std::string& where) {
  if (!node || !node.IsMap()) return;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string best;
    std::size_t best_d = ~std::size_t{0};
    for (const auto& k : known) {
      const std::size_t d = editDistance(key, k);
      if (d < best_d) best_d = d, best = k;
    }
    std::string msg = where + ": unknown key '" + key + "'";
    if (!best.empty() && best_d <= std::max<std::size_t>(2, key.size() / 3)) msg += "; did you mean '" + best + "'?";
    else {
      msg += "; known keys:";
      for (const auto& k : known) msg += " " + k;
    }
    throw E(msg);
  }
}

}  // namespace humanoid_skills
