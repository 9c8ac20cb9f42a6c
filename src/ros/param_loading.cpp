#include "humanoid_skills/ros/param_loading.h"

#include <ros/names.h>
#include <ros/package.h>

#include <filesystem>
#include <sstream>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/scenario_file.h"
#include "humanoid_skills/common/yaml_util.h"

namespace humanoid_skills::ros_bridge {
namespace {

YAML::Node toYaml(const XmlRpc::XmlRpcValue& v) {
  XmlRpc::XmlRpcValue& x = const_cast<XmlRpc::XmlRpcValue&>(v);
  switch (x.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean: return YAML::Node(static_cast<bool>(x));
    case XmlRpc::XmlRpcValue::TypeInt: return YAML::Node(static_cast<int>(x));
    case XmlRpc::XmlRpcValue::TypeDouble: return YAML::Node(static_cast<double>(x));
    case XmlRpc::XmlRpcValue::TypeString: return YAML::Node(static_cast<std::string>(x));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node n(YAML::NodeType::Sequence);
      for (int i = 0; i < x.size(); ++i) n.push_back(toYaml(x[i]));
      return n;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node n(YAML::NodeType::Map);
      for (auto it = x.begin(); it != x.end(); ++it) n[it->first] = toYaml(it->second);
      return n;
    }
    default: return YAML::Node();
  }
}

XmlRpc::XmlRpcValue toXmlRpc(const YAML::Node& n) {
  if (n.IsSequence()) {
    XmlRpc::XmlRpcValue v;
    v.setSize(static_cast<int>(n.size()));
    for (std::size_t i = 0; i < n.size(); ++i) v[static_cast<int>(i)] = toXmlRpc(n[i]);
    return v;
  }
  if (n.IsMap()) {
    XmlRpc::XmlRpcValue v;
    for (const auto& kv : n) v[kv.first.as<std::string>()] = toXmlRpc(kv.second);
    return v;
  }
  if (!n.IsScalar()) return XmlRpc::XmlRpcValue(std::string());
  const std::string s = n.Scalar();
  if (n.Tag() != "!" && n.Tag() != "tag:yaml.org,2002:str") {  // plain scalars: bool, int, double, else string
    if (s == "true" || s == "True") return XmlRpc::XmlRpcValue(true);
    if (s == "false" || s == "False") return XmlRpc::XmlRpcValue(false);
    try {
      std::size_t used = 0;
      const long long i = std::stoll(s, &used);
      if (used == s.size()) return XmlRpc::XmlRpcValue(static_cast<int>(i));
    } catch (const std::exception&) {
    }
    try {
      std::size_t used = 0;
      const double d = std::stod(s, &used);
      if (used == s.size()) return XmlRpc::XmlRpcValue(d);
    } catch (const std::exception&) {
    }
  }
  return XmlRpc::XmlRpcValue(s);
}

}  // namespace

std::string applyScenario(const ros::NodeHandle& pnh, const std::string& section, bool required) {
  std::string file;
  if (!pnh.getParam("scenario_file", file) || file.empty()) return "";
  const std::string root = packageRoot(pnh);
  file = resolvePath(file, root);
  const YAML::Node y = loadScenario(file, root);  // with its base: chain merged
  auto apply = [&](const YAML::Node& sec, const std::string& where) {
    if (!sec) return;
    if (!sec.IsMap()) throw ConfigError(where + ": expected a map of parameters");
    for (const auto& kv : sec) {
      const std::string key = kv.first.as<std::string>();
      // Nested maps merge key by key, so a scenario can override one field of a group.
      if (kv.second.IsMap()) {
        for (const auto& sub : kv.second) pnh.setParam(key + "/" + sub.first.as<std::string>(), toXmlRpc(sub.second));
      } else {
        pnh.setParam(key, toXmlRpc(kv.second));
      }
    }
  };
  if (required && !y[section]) {
    std::string have;
    for (const auto& kv : y) {
      if (kv.second.IsMap()) have += " " + kv.first.as<std::string>();
    }
    throw ConfigError(pnh.getNamespace() + ": " + file + " has no section '" + section + "' (its sections:" + have + ")");
  }
  apply(y[section], file + "." + section);
  // Launch-time overrides of the scenario, per section, in the node's namespace (evaluate.launch
  // object:= puts {sim: {object: {urdf: ...}}, features: {object: ...}} there for zero-shot runs).
  const ros::NodeHandle parent(ros::names::parentNamespace(pnh.getNamespace()));
  XmlRpc::XmlRpcValue ov;
  if (parent.getParam("scenario_overrides/" + section, ov)) {
    apply(toYaml(ov), parent.resolveName("scenario_overrides/" + section));
  }
  return y["name"].as<std::string>();
}

YAML::Node paramsAsYaml(const ros::NodeHandle& nh) {
  XmlRpc::XmlRpcValue v;
  if (!nh.getParam(nh.getNamespace(), v)) return YAML::Node(YAML::NodeType::Map);
  return toYaml(v);
}

std::string packageRoot(const ros::NodeHandle& pnh) {
  std::string root;
  if (pnh.getParam("package_root", root) && !root.empty()) return root;
  root = ros::package::getPath("humanoid_skills");
  if (root.empty()) {
    throw ConfigError(pnh.getNamespace() + "/package_root: humanoid_skills is not on ROS_PACKAGE_PATH; "
                      "source build/devel/setup.bash or set ~package_root");
  }
  return root;
}

std::string packagePath(const ros::NodeHandle& pnh, const std::string& key, const std::string& fallback,
                        const std::string& root) {
  std::string v;
  pnh.param(key, v, fallback);
  return resolvePath(v, root);
}

}  // namespace humanoid_skills::ros_bridge
