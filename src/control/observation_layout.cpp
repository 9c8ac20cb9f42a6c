#include "control/observation_layout.h"

#include "common/errors.h"
#include "common/join.h"

namespace humanoid_skills::control {

ObservationLayout ObservationLayout::build(const model::RobotModel& robot, int rep_size, const std::string& rep_name) {
  const int links = static_cast<int>(robot.links().size()) + 1;  // robot links and the object
  const int joints = static_cast<int>(robot.movingJoints().size());
  const int actuated = static_cast<int>(robot.actuatedJoints().size());
  const int fingers = static_cast<int>(robot.fingerSegments().size());
  std::vector<Component> c = {
      {"z_root", 0, 1},        {"q_root", 0, 4},           {"v_root", 0, 3},
      {"w_root", 0, 3},        {"o_links", 0, links * 3},  {"q_links", 0, links * 4},
      {"v_links", 0, links * 3},
  };
  if (fingers > 0) c.push_back({"f_fingers", 0, fingers * 3});
  if (rep_size > 0) c.push_back({rep_name, 0, 2 * rep_size});
  for (const auto& extra : std::vector<Component>{{"q_joints", 0, joints},
                                                   {"qd_joints", 0, joints},
                                                   {"f_joints", 0, joints},
                                                   {"tau_thigh", 0, 12},
                                                   {"tau_upper_arm", 0, 12},
                                                   {"a_proc", 0, actuated},
                                                   {"a_proc_tau", 0, actuated},
                                                   {"cpg", 0, 16},
                                                   {"progress", 0, 1}}) {
    c.push_back(extra);
  }
  int off = 0;
  for (auto& x : c) {
    x.offset = off;
    off += x.size;
  }
  return fromComponents(c);
}

ObservationLayout ObservationLayout::fromComponents(const std::vector<Component>& components) {
  ObservationLayout l;
  int off = 0;
  for (const auto& c : components) {
    if (c.offset != off || c.size < 0) {
      throw ConfigError("observation layout: component '" + c.name + "' at offset " + std::to_string(c.offset) +
                        " (size " + std::to_string(c.size) + ") does not follow the previous one at " +
                        std::to_string(off));
    }
    if (l.find(c.name)) throw ConfigError("observation layout: component '" + c.name + "' appears twice");
    l.components_.push_back(c);
    off += c.size;
  }
  l.size_ = off;
  return l;
}

const Component* ObservationLayout::find(const std::string& name) const {
  for (const auto& c : components_) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

std::vector<int> ObservationLayout::indices(const std::vector<std::string>& names) const {
  std::vector<int> out;
  for (const auto& n : names) {
    const Component* c = find(n);
    if (!c) {
      std::vector<std::string> names;
      for (const auto& k : components_) names.push_back(k.name);
      const std::string known = joinNames(names);
      throw ConfigError("observation component '" + n + "' is not in the layout; known: " + known);
    }
    for (int i = 0; i < c->size; ++i) out.push_back(c->offset + i);
  }
  return out;
}

void ObservationLayout::select(const float* unified, const std::vector<int>& idx, float* out) {
  for (std::size_t i = 0; i < idx.size(); ++i) out[i] = unified[idx[i]];
}

std::string ObservationLayout::difference(const ObservationLayout& o) const {
  const std::size_t n = std::max(components_.size(), o.components_.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (i >= components_.size()) return "component '" + o.components_[i].name + "' is extra";
    if (i >= o.components_.size()) return "component '" + components_[i].name + "' is missing";
    const auto& a = components_[i];
    const auto& b = o.components_[i];
    if (a.name != b.name) return "component " + std::to_string(i) + " is '" + b.name + "', expected '" + a.name + "'";
    if (a.size != b.size) {
      return "component '" + a.name + "' has size " + std::to_string(b.size) + ", expected " + std::to_string(a.size);
    }
  }
  return "";
}

}  // namespace humanoid_skills::control
