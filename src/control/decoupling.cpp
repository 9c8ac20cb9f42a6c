#include "humanoid_skills/control/decoupling.h"

#include <algorithm>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/yaml_util.h"

namespace humanoid_skills::control {

DecouplingConfig DecouplingConfig::fromYaml(const YAML::Node& n, const std::string& w) {
  DecouplingConfig c;
  const auto s = yamlGetOr<std::string>(n, "schedule", "individual", w);
  if (s == "individual") c.schedule = DecouplingSchedule::Individual;
  else if (s == "group") c.schedule = DecouplingSchedule::Group;
  else if (s == "none") c.schedule = DecouplingSchedule::None;
  else throw ConfigError(w + ".schedule: '" + s + "'; use individual, group or none");
  c.start = yamlGetOr<int>(n, "start", c.start, w);
  c.individual_window = yamlGetOr<int>(n, "individual_window", c.individual_window, w);
  c.group_window = yamlGetOr<int>(n, "group_window", c.group_window, w);
  if (c.start < 0 || c.individual_window < 1 || c.group_window < 1) {
    throw ConfigError(w + ": start must be >= 0 and the windows >= 1 step");
  }
  c.order = yamlGet<std::vector<std::string>>(n, "order", w);
  if (n["groups"]) c.groups = n["groups"].as<std::vector<std::vector<std::string>>>();
  if (c.schedule == DecouplingSchedule::Group && c.groups.empty()) {
    throw ConfigError(w + ".groups: the group schedule needs the joint-type groups");
  }
  return c;
}

FingerDecoupling::FingerDecoupling(const model::RobotModel& robot, const DecouplingConfig& cfg) : cfg_(cfg) {
  const auto& act = robot.actuatedJoints();
  auto slotOf = [&](const std::string& name) {
    const int j = robot.jointIndex(name);
    auto it = std::find(act.begin(), act.end(), j);
    return (j < 0 || it == act.end()) ? -1 : static_cast<int>(it - act.begin());
  };
  bool actuated_fingers = false;
  for (int j : act) actuated_fingers = actuated_fingers || robot.joints()[j].group != model::JointGroup::Body;
  for (int h = 0; h < 2; ++h) {
    const std::string prefix = h == 0 ? "l_" : "r_";
    for (const auto& n : cfg_.order) {
      const int s = slotOf(prefix + n);
      // A robot without actuated fingers (passive32, nofingers32) has nothing to decouple.
      if (s < 0 && actuated_fingers) {
        throw ConfigError("decoupling.order: '" + prefix + n + "' is not an actuated finger joint of " + robot.name());
      }
      hand_slots_[h].push_back(s);
    }
  }
  // Every actuated finger joint must be in the order.
  for (int j : act) {
    const auto g = robot.joints()[j].group;
    if (g == model::JointGroup::Body) continue;
    const std::string name = robot.joints()[j].name.substr(2);
    if (std::find(cfg_.order.begin(), cfg_.order.end(), name) == cfg_.order.end()) {
      throw ConfigError("decoupling.order: finger joint '" + name + "' is missing; list all 20 joints of a hand");
    }
  }
  group_of_.assign(cfg_.order.size(), 0);
  for (std::size_t k = 0; k < cfg_.order.size(); ++k) {
    bool found = cfg_.groups.empty();
    for (std::size_t g = 0; g < cfg_.groups.size(); ++g) {
      if (std::find(cfg_.groups[g].begin(), cfg_.groups[g].end(), cfg_.order[k]) != cfg_.groups[g].end()) {
        group_of_[k] = static_cast<int>(g);
        found = true;
      }
    }
    if (!found) throw ConfigError("decoupling.groups: joint '" + cfg_.order[k] + "' is in no group");
  }
}

double FingerDecoupling::lambda(int k, int t) const {
  int begin = 0, width = 1;
  switch (cfg_.schedule) {
    case DecouplingSchedule::None: return 1.0;
    case DecouplingSchedule::Individual:
      begin = cfg_.start + cfg_.individual_window * k;
      width = cfg_.individual_window;
      break;
    case DecouplingSchedule::Group:
      begin = cfg_.start + cfg_.group_window * group_of_[k];
      width = cfg_.group_window;
      break;
  }
  return std::clamp(static_cast<double>(t - begin) / width, 0.0, 1.0);
}

int FingerDecoupling::endStep() const {
  int end = 0;
  for (std::size_t k = 0; k < cfg_.order.size(); ++k) {
    int t = 0;
    while (lambda(static_cast<int>(k), t) < 1.0) t += 1;
    end = std::max(end, t);
  }
  return end;
}

void FingerDecoupling::apply(float* a, int t) const {
  if (cfg_.schedule == DecouplingSchedule::None) return;
  const std::size_t n = cfg_.order.size();
  std::vector<double> lam(n);
  for (std::size_t k = 0; k < n; ++k) lam[k] = lambda(static_cast<int>(k), t);
  for (int h = 0; h < 2; ++h) {
    const auto& slots = hand_slots_[h];
    double sum = 0;
    int coupled = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (slots[k] >= 0 && lam[k] < 1.0) {
        sum += a[slots[k]];
        ++coupled;
      }
    }
    if (coupled == 0) continue;
    const double mean = sum / coupled;
    std::vector<float> out(n);
    for (std::size_t k = 0; k < n; ++k) {
      if (slots[k] < 0) continue;
      out[k] = static_cast<float>((1.0 - lam[k]) * mean + lam[k] * a[slots[k]]);
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (slots[k] >= 0) a[slots[k]] = out[k];
    }
  }
}

}  // namespace humanoid_skills::control
