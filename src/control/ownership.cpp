#include "humanoid_skills/control/ownership.h"

#include <algorithm>

#include "humanoid_skills/common/errors.h"

namespace humanoid_skills::control {

std::string actionModeName(ActionMode m) {
  switch (m) {
    case ActionMode::Torque: return "torque";
    case ActionMode::PdTarget: return "pd_target";
    case ActionMode::PdRange: return "pd_range";
    case ActionMode::PdPose: return "pd_pose";
  }
  return "?";
}

ActionMode actionModeFromName(const std::string& name, const std::string& where) {
  for (ActionMode m : {ActionMode::Torque, ActionMode::PdTarget, ActionMode::PdRange, ActionMode::PdPose}) {
    if (actionModeName(m) == name) return m;
  }
  throw ConfigError(where + ": action mode '" + name + "'; use torque, pd_target, pd_range or pd_pose");
}

std::string Conflicts::describe(const std::vector<PolicyClaim>& p) const {
  std::string s;
  for (const auto& [j, who] : shared) {
    s += (s.empty() ? "" : "; ") + std::string("joint ") + std::to_string(j) + " claimed by";
    for (int i : who) s += " " + p[i].name;
  }
  if (!unowned.empty()) {
    s += (s.empty() ? "" : "; ") + std::to_string(unowned.size()) + " joint(s) without an owner (first: " +
         std::to_string(unowned.front()) + ")";
  }
  return s;
}

Conflicts findConflicts(const std::vector<PolicyClaim>& policies, const std::vector<bool>& active, int n) {
  std::vector<std::vector<int>> claim(n);
  for (std::size_t i = 0; i < policies.size(); ++i) {
    if (!active[i]) continue;
    for (int j : policies[i].joints) {
      if (j >= 0 && j < n) claim[j].push_back(static_cast<int>(i));
    }
  }
  Conflicts c;
  for (int j = 0; j < n; ++j) {
    if (claim[j].size() > 1) c.shared.emplace_back(j, claim[j]);
    if (claim[j].empty()) c.unowned.push_back(j);
  }
  return c;
}

SwitchPlan planSwitch(const std::vector<PolicyClaim>& policies, const std::vector<bool>& active,
                      const SwitchRequest& req, int n) {
  SwitchPlan plan;
  auto index = [&](const std::string& name) {
    for (std::size_t i = 0; i < policies.size(); ++i) {
      if (policies[i].name == name) return static_cast<int>(i);
    }
    return -1;
  };
  std::vector<std::string> problems;
  std::vector<int> start, stop;
  for (const auto& s : req.stop) {
    const int i = index(s);
    if (i < 0) problems.push_back("unknown policy '" + s + "' to stop");
    else if (!active[i]) problems.push_back("'" + s + "' is not running");
    else stop.push_back(i);
  }
  for (const auto& s : req.start) {
    const int i = index(s);
    if (i < 0) problems.push_back("unknown policy '" + s + "' to start");
    else if (active[i] && std::find(stop.begin(), stop.end(), i) == stop.end()) problems.push_back("'" + s + "' is already running");
    else start.push_back(i);
  }
  auto after = [&](const std::vector<int>& st, const std::vector<int>& sp) {
    std::vector<bool> a = active;
    for (int i : sp) a[i] = false;
    for (int i : st) a[i] = true;
    return a;
  };
  std::vector<bool> full = after(start, stop);
  const Conflicts c = findConflicts(policies, full, n);
  if (!c.empty()) problems.push_back(c.describe(policies));
  if (problems.empty()) {
    plan.ok = true;
    plan.start = start;
    plan.stop = stop;
    plan.active_after = full;
    return plan;
  }
  std::string msg;
  for (const auto& p : problems) msg += (msg.empty() ? "" : "; ") + p;
  if (req.strictness == Strictness::Strict) {
    plan.ok = false;
    plan.message = "STRICT switch refused, nothing changed: " + msg;
    plan.active_after = active;
    return plan;
  }
  // BEST_EFFORT: add starts and stops one at a time (stops first, in order), keeping each only if
  // the active set stays free of shared joints; stops that would leave joints unowned are kept only
  // when a kept start covers them.
  std::vector<int> kept_start, kept_stop;
  std::vector<bool> cur = active;
  for (int i : start) {
    std::vector<bool> trial = cur;
    for (int s : stop) trial[s] = false;
    trial[i] = true;
    // Shared joints with policies that stay running are what make a start invalid.
    bool shares = false;
    for (const auto& [j, who] : findConflicts(policies, trial, n).shared) {
      (void)j;
      shares = shares || std::find(who.begin(), who.end(), i) != who.end();
    }
    if (!shares) {
      kept_start.push_back(i);
      cur[i] = true;
    }
  }
  for (int s : stop) {
    std::vector<bool> trial = cur;
    trial[s] = false;
    if (findConflicts(policies, trial, n).unowned.empty()) {
      kept_stop.push_back(s);
      cur[s] = false;
    }
  }
  const Conflicts left = findConflicts(policies, cur, n);
  plan.ok = left.empty() && (!kept_start.empty() || !kept_stop.empty());
  plan.start = plan.ok ? kept_start : std::vector<int>{};
  plan.stop = plan.ok ? kept_stop : std::vector<int>{};
  plan.active_after = plan.ok ? cur : active;
  plan.message = plan.ok ? "BEST_EFFORT applied part of the switch, refused: " + msg
                          : "BEST_EFFORT applied nothing: " + msg;
  return plan;
}

std::vector<int> ownerMap(const std::vector<PolicyClaim>& policies, const std::vector<bool>& active, int n) {
  std::vector<int> owner(n, -1);
  for (std::size_t i = 0; i < policies.size(); ++i) {
    if (!active[i]) continue;
    for (int j : policies[i].joints) {
      if (j >= 0 && j < n && owner[j] < 0) owner[j] = static_cast<int>(i);
    }
  }
  return owner;
}

}  // namespace humanoid_skills::control
