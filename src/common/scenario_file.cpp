#include "humanoid_skills/common/scenario_file.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/yaml_util.h"

namespace humanoid_skills {
namespace fs = std::filesystem;

namespace {

// The sections the launch files' nodes read. Other sections are a policy node's own (its
// scenario_section param), but a name this close to a known one is a misspelling.
const std::vector<std::string> kNodeSections = {"sim", "features", "composer", "pose_policy", "trainer", "render"};

// Every top-level key but `name` and `base` is a node's section: a map of params.
void checkSections(const YAML::Node& y, const std::string& where) {
  for (const auto& kv : y) {
    const std::string key = kv.first.as<std::string>();
    if (key == "name" || key == "base") continue;
    if (std::find(kNodeSections.begin(), kNodeSections.end(), key) == kNodeSections.end()) {
      for (const auto& known : kNodeSections) {
        if (editDistance(key, known) <= 2) {
          throw ConfigError(where + ": section '" + key + "' is read by no node; did you mean '" + known + "'?");
        }
      }
    }
    if (!kv.second.IsMap()) {
      throw ConfigError(where + "." + key + ": expected a map of parameters (a node's section, e.g. "
                        "trainer: {seed: 1})");
    }
  }
}

YAML::Node loadChain(const std::string& file, const std::string& root, std::vector<std::string>& chain) {
  const std::string id = fs::weakly_canonical(fs::path(file)).string();
  for (const auto& c : chain) {
    if (c == id) {
      std::string path;
      for (const auto& p : chain) path += p + " -> ";
      throw ConfigError(file + ": the chain of base: scenarios is a cycle (" + path + id +
                        "); a file may not be its own base");
    }
  }
  chain.push_back(id);
  const YAML::Node y = loadYamlFile(file);
  if (!y.IsMap() || !y["name"]) {
    throw ConfigError(file + ": a scenario is a map with at least 'name' (and a section per node)");
  }
  checkSections(y, file);
  if (!y["base"]) return y;
  if (!y["base"].IsScalar() || y["base"].as<std::string>().empty()) {
    throw ConfigError(file + ".base: expected the path of a scenario file (absolute or relative to the "
                      "package, e.g. config/scenarios/grasp_hand_quick.yaml)");
  }
  std::string base = y["base"].as<std::string>();
  if (!fs::path(base).is_absolute()) base = (fs::path(root) / base).string();
  if (!fs::exists(base)) {
    throw ConfigError(file + ".base: no scenario file " + base +
                      " (a relative base is relative to the package root, not to the file)");
  }
  return mergeScenario(loadChain(base, root, chain), y, file);
}

}  // namespace

YAML::Node mergeScenario(const YAML::Node& base, const YAML::Node& over, const std::string& where) {
  checkSections(over, where);
  YAML::Node out = YAML::Clone(base);
  out.remove("base");
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    if (key == "base") continue;
    const YAML::Node& from_base = base[key];
    if (!kv.second.IsMap() || !from_base || !from_base.IsMap()) {
      out[key] = YAML::Clone(kv.second);
      continue;
    }
    YAML::Node section = out[key];  // a handle into `out`
    for (const auto& p : kv.second) {
      const std::string k = p.first.as<std::string>();
      const YAML::Node& inner = from_base[k];
      if (p.second.IsMap() && inner && inner.IsMap()) {
        YAML::Node group = section[k];
        for (const auto& q : p.second) group[q.first.as<std::string>()] = YAML::Clone(q.second);
      } else {
        section[k] = YAML::Clone(p.second);
      }
    }
  }
  return out;
}

YAML::Node loadScenario(const std::string& file, const std::string& package_root) {
  std::vector<std::string> chain;
  YAML::Node y = loadChain(file, package_root, chain);
  y.remove("base");
  return y;
}

std::string dumpScenario(const YAML::Node& scenario, const std::string& source_file) {
  YAML::Emitter e;
  e << scenario;
  return "# Scenario resolved from " + source_file +
         " (its base: chain merged); read like any scenario file.\n" + e.c_str() + "\n";
}

}  // namespace humanoid_skills
