#include "humanoid_skills/control/observation_layout.h"

#include <algorithm>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/join.h"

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
                                                   {"progress", 0, 1},
                                                   {"strength", 0, 1}}) {
    c.push_back(extra);
  }
  int off = 0;
  for (auto& x : c) {
    x.offset = off;
    off += x.size;
  }
  // Entry names for ":own" selection.
  std::vector<std::string> moving, act, link_parent;
  for (int j : robot.movingJoints()) moving.push_back(robot.joints()[j].name);
  for (int j : robot.actuatedJoints()) act.push_back(robot.joints()[j].name);
  for (const auto& l : robot.links()) link_parent.push_back(l.parent_joint >= 0 ? robot.joints()[l.parent_joint].name : "");
  link_parent.push_back("object");
  std::vector<std::string> finger_joint;  // a finger segment is the child link of its joint
  for (const auto& f : robot.fingerSegments()) finger_joint.push_back(robot.joints()[f.joint].name);
  for (auto& x : c) {
    if (x.name == "q_joints" || x.name == "qd_joints" || x.name == "f_joints") x.elements = moving;
    if (x.name == "a_proc" || x.name == "a_proc_tau") x.elements = act;
    if (x.name == "o_links" || x.name == "q_links" || x.name == "v_links") x.elements = link_parent;
    if (x.name == "f_fingers") x.elements = finger_joint;
  }
  ObservationLayout l = fromComponents(c);
  return l;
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
    if (!c.elements.empty() && c.size % static_cast<int>(c.elements.size()) != 0) {
      throw ConfigError("observation layout: component '" + c.name + "' has " + std::to_string(c.size) +
                        " values for " + std::to_string(c.elements.size()) + " entries");
    }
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

std::vector<int> ObservationLayout::indices(const std::vector<std::string>& names,
                                           const std::vector<std::string>& own_joints) const {
  std::vector<int> out;
  for (const auto& full : names) {
    const auto colon = full.find(':');
    const std::string n = full.substr(0, colon);
    const std::string sel = colon == std::string::npos ? "" : full.substr(colon + 1);
    const Component* c = find(n);
    if (!c) {
      std::vector<std::string> names;
      for (const auto& k : components_) names.push_back(k.name);
      const std::string known = joinNames(names);
      throw ConfigError("observation component '" + n + "' is not in the layout; known: " + known);
    }
    if (sel.empty()) {
      for (int i = 0; i < c->size; ++i) out.push_back(c->offset + i);
      continue;
    }
    if (sel != "own") throw ConfigError("observation component '" + full + "': the only selection is ':own'");
    if (c->elements.empty()) {
      throw ConfigError("observation component '" + full + "': ':own' applies to joint and link components only");
    }
    if (own_joints.empty()) throw ConfigError("observation component '" + full + "': ':own' needs the policy's joints");
    const int per = c->size / static_cast<int>(c->elements.size());
    int kept = 0;
    for (std::size_t k = 0; k < c->elements.size(); ++k) {
      const std::string& el = c->elements[k];
      const bool own = std::find(own_joints.begin(), own_joints.end(), el) != own_joints.end() || el == "object";
      if (!own) continue;
      ++kept;
      for (int i = 0; i < per; ++i) out.push_back(c->offset + static_cast<int>(k) * per + i);
    }
    if (kept == 0) throw ConfigError("observation component '" + full + "': none of its entries belong to the policy's joints");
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

std::string ObservationLayout::differenceIn(const ObservationLayout& other,
                                           const std::vector<std::string>& components) const {
  for (const auto& full : components) {
    const std::string n = full.substr(0, full.find(':'));
    const Component* mine = find(n);
    const Component* theirs = other.find(n);
    if (!theirs) return "component '" + n + "' is read but not in the saved layout";
    if (!mine) return "component '" + n + "' is missing";
    if (mine->size != theirs->size) {
      return "component '" + n + "' has size " + std::to_string(theirs->size) + ", expected " + std::to_string(mine->size);
    }
    if (!theirs->elements.empty() && mine->elements != theirs->elements) {
      return "component '" + n + "' lists other entries (another robot variant)";
    }
  }
  return "";
}

}  // namespace humanoid_skills::control
