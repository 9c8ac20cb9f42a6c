#include "ros/param_loading.h"

#include <ros/package.h>

#include <filesystem>

#include "common/errors.h"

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

}  // namespace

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
  return std::filesystem::path(v).is_absolute() ? v : (std::filesystem::path(root) / v).string();
}

}  // namespace humanoid_skills::ros_bridge
