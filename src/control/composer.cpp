#include "humanoid_skills/control/composer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/yaml_util.h"

namespace humanoid_skills::control {

CompositionConfig CompositionConfig::fromYaml(const YAML::Node& n, const model::RobotModel& robot, const std::string& w) {
  CompositionConfig c;
  const auto& act = robot.actuatedJoints();
  const int na = static_cast<int>(act.size());
  auto slotsOf = [&](const std::string& claim, const std::string& where) {
    std::vector<int> out;
    for (int s = 0; s < na; ++s) {
      if (model::claimCovers(claim, robot.joints()[act[s]])) out.push_back(s);
    }
    const bool group = model::isJointGroupClaim(claim);
    if (out.empty() && !group) {
      throw ConfigError(where + ": '" + claim + "' is neither a claim group (all, body, fingers, left_fingers, "
                        "right_fingers) nor an actuated joint of " + robot.name());
    }
    return out;
  };
  const YAML::Node ps = n["policies"];
  if (!ps || !ps.IsMap()) throw ConfigError(w + ": missing map 'policies'");
  int others = -1;  // the policy claiming "others": every joint no other policy of the file claims
  for (const auto& kv : ps) {
    PolicyClaim p;
    p.name = kv.first.as<std::string>();
    const std::string wp = w + ".policies." + p.name;
    for (const auto& claim : yamlGet<std::vector<std::string>>(kv.second, "claims", wp)) {
      if (claim == "others") {
        if (others >= 0) throw ConfigError(wp + ".claims: only one policy may claim 'others'");
        others = static_cast<int>(c.policies.size());
        continue;
      }
      // "-NAME" (a group or a joint) takes joints out of what the claims before it gave.
      if (claim.size() > 1 && claim[0] == '-') {
        for (int s : slotsOf(claim.substr(1), wp + ".claims")) {
          p.joints.erase(std::remove(p.joints.begin(), p.joints.end(), s), p.joints.end());
        }
        continue;
      }
      for (int s : slotsOf(claim, wp + ".claims")) {
        if (std::find(p.joints.begin(), p.joints.end(), s) == p.joints.end()) p.joints.push_back(s);
      }
    }
    std::sort(p.joints.begin(), p.joints.end());
    p.mode = actionModeFromName(yamlGetOr<std::string>(kv.second, "action_mode", "torque", wp), wp + ".action_mode");
    c.policies.push_back(p);
  }
  if (others >= 0) {
    std::vector<bool> claimed(na, false);
    for (const auto& p : c.policies) {
      for (int s : p.joints) claimed[s] = true;
    }
    auto& o = c.policies[others].joints;
    for (int s = 0; s < na; ++s) {
      if (!claimed[s] && std::find(o.begin(), o.end(), s) == o.end()) o.push_back(s);
    }
    std::sort(o.begin(), o.end());
  }
  for (int s = 0; s < na; ++s) {
    const auto& j = robot.joints()[act[s]];
    c.pd.push_back({j.kp, j.kd, j.pd_scale, j.lower, j.upper});
  }
  for (const auto& p : c.policies) {
    if (p.mode == ActionMode::Torque) continue;
    for (int s : p.joints) {
      if (!(c.pd[s].kp > 0)) {
        throw ConfigError(w + ".policies." + p.name + ".action_mode: " + actionModeName(p.mode) + " needs PD gains, and joint '" +
                          robot.joints()[act[s]].name + "' has none (a robot loaded without its YAML's `pd:` section)");
      }
    }
  }
  auto known = [&](const std::string& name, const std::string& where) {
    for (const auto& p : c.policies) {
      if (p.name == name) return;
    }
    throw ConfigError(where + ": unknown policy '" + name + "'");
  };
  c.initial = yamlGet<std::vector<std::string>>(n, "initial", w);
  for (const auto& i : c.initial) known(i, w + ".initial");
  c.watchdog_steps = yamlGetOr<int>(n, "watchdog_steps", c.watchdog_steps, w);
  c.hold_damping = yamlGetOr<double>(n, "hold_damping", c.hold_damping, w);
  c.blend_steps = yamlGetOr<int>(n, "blend_steps", c.blend_steps, w);
  if (c.watchdog_steps < 1 || c.hold_damping < 0 || c.blend_steps < 0) {
    throw ConfigError(w + ": watchdog_steps >= 1, hold_damping >= 0 and blend_steps >= 0 are required");
  }
  if (const YAML::Node rs = n["rules"]) {
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const std::string wr = w + ".rules[" + std::to_string(i) + "]";
      SwitchRule r;
      r.name = yamlGet<std::string>(rs[i], "name", wr);
      r.milestone = yamlGet<std::string>(rs[i], "milestone", wr);
      r.threshold = yamlGet<double>(rs[i], "threshold", wr);
      r.below = yamlGetOr<bool>(rs[i], "below", false, wr);
      r.hold_steps = yamlGetOr<int>(rs[i], "hold_steps", 1, wr);
      r.min_dwell = yamlGetOr<int>(rs[i], "min_dwell", 0, wr);
      r.stop = yamlGetOr<std::vector<std::string>>(rs[i], "stop", {}, wr);
      r.start = yamlGetOr<std::vector<std::string>>(rs[i], "start", {}, wr);
      for (const auto& s : r.stop) known(s, wr + ".stop");
      for (const auto& s : r.start) known(s, wr + ".start");
      if (r.hold_steps < 1 || r.min_dwell < 0) throw ConfigError(wr + ": hold_steps >= 1 and min_dwell >= 0");
      c.rules.push_back(r);
    }
  }
  std::vector<bool> active(c.policies.size(), false);
  for (std::size_t i = 0; i < c.policies.size(); ++i) {
    active[i] = std::find(c.initial.begin(), c.initial.end(), c.policies[i].name) != c.initial.end();
  }
  const Conflicts conf = findConflicts(c.policies, active, na);
  if (!conf.empty()) throw ConfigError(w + ".initial: " + conf.describe(c.policies));
  return c;
}

Composer::Composer(CompositionConfig config, int num_envs, int num_actuated)
    : cfg_(std::move(config)), num_actuated_(num_actuated) {
  const std::size_t np = cfg_.policies.size();
  initial_active_.assign(np, false);
  for (std::size_t i = 0; i < np; ++i) {
    initial_active_[i] = std::find(cfg_.initial.begin(), cfg_.initial.end(), cfg_.policies[i].name) != cfg_.initial.end();
  }
  active_.assign(num_envs, initial_active_);
  owner_.assign(num_envs, ownerMap(cfg_.policies, initial_active_, num_actuated));
  streak_.assign(num_envs, std::vector<int>(cfg_.rules.size(), 0));
  since_switch_.assign(num_envs, 0);
  pending_.assign(num_envs, {});
  actions_.assign(np, {});
  action_step_.assign(np, 0);
  has_action_.assign(np, false);
  silent_.assign(np, true);
  previous_.assign(static_cast<std::size_t>(num_envs) * num_actuated, 0.f);
  blend_from_ = previous_;
  blend_left_.assign(previous_.size(), 0);
}

int Composer::policyIndex(const std::string& name) const {
  for (std::size_t i = 0; i < cfg_.policies.size(); ++i) {
    if (cfg_.policies[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

SwitchPlan Composer::requestSwitch(int env, const SwitchRequest& request) {
  SwitchPlan out;
  if (env < -1 || env >= numEnvs()) {
    out.message = "env " + std::to_string(env) + ": use -1 (every env) or an env index in [0, " +
                  std::to_string(numEnvs()) + "); nothing changed";
    return out;
  }
  if (request.start.empty() && request.stop.empty()) {
    out.message = "an empty switch (no policy to start or stop); nothing changed";
    return out;
  }
  // Plan every env named first; STRICT applies only when every env's plan holds (all or nothing,
  // as controller_manager's STRICT), BEST_EFFORT each env whose plan holds.
  const int first = env < 0 ? 0 : env, last = env < 0 ? numEnvs() - 1 : env;
  std::vector<SwitchPlan> plans;
  int valid = 0, refused_env = -1;
  for (int e = first; e <= last; ++e) {
    plans.push_back(planSwitch(cfg_.policies, active_[e], request, num_actuated_));
    if (plans.back().ok) ++valid;
    else if (refused_env < 0) refused_env = e;
  }
  const int n = last - first + 1;
  const bool strict = request.strictness == Strictness::Strict;
  if (valid == 0 || (strict && valid < n)) {
    out = plans[refused_env - first];
    out.ok = false;
    if (n > 1) {
      out.message = "env " + std::to_string(refused_env) + ": " + out.message +
                    (valid > 0 ? " (STRICT: no env changed)" : " (no env changed)");
    }
    return out;
  }
  for (int e = first; e <= last; ++e) {
    if (plans[e - first].ok) pending_[e] = plans[e - first].active_after;
  }
  out = plans[0].ok ? plans[0] : plans[refused_env - first];
  out.ok = true;
  if (valid < n) {
    out.message = "BEST_EFFORT applied in " + std::to_string(valid) + " of " + std::to_string(n) + " envs; env " +
                  std::to_string(refused_env) + ": " + plans[refused_env - first].message;
  }
  return out;
}

void Composer::apply(int e, const std::vector<bool>& after, std::uint64_t step, const std::string& trigger,
                     double value, std::vector<SwitchEvent>& events) {
  const std::vector<int> new_owner = ownerMap(cfg_.policies, after, num_actuated_);
  SwitchEvent ev;
  ev.step = step;
  ev.env = e;
  ev.trigger = trigger;
  ev.trigger_value = value;
  for (int j = 0; j < num_actuated_; ++j) {
    if (new_owner[j] != owner_[e][j]) {
      ev.joints.push_back(j);
      ev.from.push_back(owner_[e][j]);
      ev.to.push_back(new_owner[j]);
      // The new owner starts from the previous command (no jump).
      const std::size_t k = static_cast<std::size_t>(e) * num_actuated_ + j;
      blend_from_[k] = previous_[k];
      blend_left_[k] = cfg_.blend_steps;
    }
  }
  active_[e] = after;
  owner_[e] = new_owner;
  since_switch_[e] = 0;
  if (!ev.joints.empty()) events.push_back(ev);
}

std::vector<SwitchEvent> Composer::boundary(std::uint64_t step, const std::vector<float>& values,
                                            const std::uint8_t* episode_start) {
  std::vector<SwitchEvent> events;
  const std::size_t nr = cfg_.rules.size();
  for (int e = 0; e < numEnvs(); ++e) {
    if (episode_start && episode_start[e]) {
      if (active_[e] != initial_active_) apply(e, initial_active_, step, "episode_start", 0.0, events);
      std::fill(streak_[e].begin(), streak_[e].end(), 0);
      since_switch_[e] = 0;
      pending_[e].clear();
      continue;
    }
    ++since_switch_[e];
    if (!pending_[e].empty()) {
      apply(e, pending_[e], step, "service", 0.0, events);
      pending_[e].clear();
    }
    for (std::size_t r = 0; r < nr; ++r) {
      const SwitchRule& rule = cfg_.rules[r];
      const float v = values.size() >= (static_cast<std::size_t>(e) + 1) * nr ? values[e * nr + r] : 0.f;
      const bool holds = rule.below ? v < rule.threshold : v >= rule.threshold;
      streak_[e][r] = holds ? streak_[e][r] + 1 : 0;
      if (streak_[e][r] < rule.hold_steps || since_switch_[e] < rule.min_dwell) continue;
      SwitchRequest req{rule.start, rule.stop, Strictness::Strict};
      const SwitchPlan plan = planSwitch(cfg_.policies, active_[e], req, num_actuated_);
      // A rule whose stop set is no longer running (already switched) does not apply again.
      if (plan.ok) apply(e, plan.active_after, step, rule.name, v, events);
    }
  }
  return events;
}

void Composer::setActions(int p, std::uint64_t step, const float* a, std::size_t size) {
  const std::size_t expected = static_cast<std::size_t>(numEnvs()) * cfg_.policies[p].joints.size();
  if (size != expected) return;  // the node checks and warns before calling
  actions_[p].assign(a, a + size);
  action_step_[p] = step;
  has_action_[p] = true;
}

void Composer::merge(std::uint64_t step, const float* qd, const std::vector<double>& tau_max,
                     const std::uint32_t* episode_step, const FingerDecoupling* decoupling, float* effort) {
  merge(step, nullptr, qd, tau_max, episode_step, decoupling, effort, nullptr, nullptr);
}

bool Composer::hasPdPolicy() const {
  for (const auto& p : cfg_.policies) {
    if (p.mode != ActionMode::Torque) return true;
  }
  return false;
}

double Composer::pdTarget(ActionMode mode, const JointPd& pd, double q, double a) {
  if (mode == ActionMode::PdRange) return 0.5 * (pd.lower + pd.upper) + 0.5 * a * (pd.upper - pd.lower);
  if (mode == ActionMode::PdPose) {
    const double neutral = std::clamp(0.0, pd.lower, pd.upper);
    return neutral + a * (a >= 0 ? pd.upper - neutral : neutral - pd.lower);
  }
  return q + pd.scale * a;
}

void Composer::merge(std::uint64_t step, const float* q, const float* qd, const std::vector<double>& tau_max,
                     const std::uint32_t* episode_step, const FingerDecoupling* decoupling, float* effort,
                     float* pd_target, std::uint8_t* pd_mask) {
  const std::size_t np = cfg_.policies.size();
  if (hasPdPolicy() && (!q || !pd_target || !pd_mask)) {
    throw std::logic_error("Composer::merge: a PD policy needs the joint angles and the target and mask outputs");
  }
  for (std::size_t p = 0; p < np; ++p) {
    silent_[p] = !has_action_[p] || step > action_step_[p] + static_cast<std::uint64_t>(cfg_.watchdog_steps);
  }
  std::vector<float> a(num_actuated_);
  for (int e = 0; e < numEnvs(); ++e) {
    // Raw actions of each joint's owner, in actuated order.
    std::vector<bool> held(num_actuated_, false);
    for (int j = 0; j < num_actuated_; ++j) {
      const int p = owner_[e][j];
      a[j] = 0.f;
      if (p < 0 || silent_[p]) {
        held[j] = true;
        continue;
      }
      const auto& claim = cfg_.policies[p].joints;
      const std::size_t pos = std::lower_bound(claim.begin(), claim.end(), j) - claim.begin();
      a[j] = std::clamp(actions_[p][static_cast<std::size_t>(e) * claim.size() + pos], -1.f, 1.f);
    }
    if (decoupling) decoupling->apply(a.data(), episode_step ? static_cast<int>(episode_step[e]) : 0);
    for (int j = 0; j < num_actuated_; ++j) {
      const std::size_t k = static_cast<std::size_t>(e) * num_actuated_ + j;
      const int p = owner_[e][j];
      const ActionMode mode = held[j] ? ActionMode::Torque : cfg_.policies[p].mode;
      float tau;
      bool pd = false;
      if (pd_mask) pd_mask[k] = 0;
      if (pd_target) pd_target[k] = 0.f;
      if (held[j]) {
        // Hold with damping, within the torque limit.
        const double d = cfg_.hold_damping * tau_max[j] / 100.0;
        tau = static_cast<float>(std::clamp(-d * qd[k], -tau_max[j], tau_max[j]));
        ++held_joint_steps_;
      } else if (mode != ActionMode::Torque) {
        const JointPd& g = cfg_.pd[j];
        const double target = pdTarget(mode, g, q[k], a[j]);
        tau = static_cast<float>(std::clamp(g.kp * (target - q[k]) - g.kd * qd[k], -tau_max[j], tau_max[j]));
        pd_target[k] = static_cast<float>(target);
        pd = true;
      } else {
        tau = static_cast<float>(a[j] * tau_max[j]);
      }
      if (!held[j] && blend_left_[k] > 0) {
        const float w = static_cast<float>(blend_left_[k]) / static_cast<float>(cfg_.blend_steps + 1);
        tau = w * blend_from_[k] + (1.f - w) * tau;
        --blend_left_[k];
        pd = false;  // blended as a torque this step
      }
      if (pd) pd_mask[k] = 1;
      effort[k] = tau;
      previous_[k] = tau;
    }
  }
}

}  // namespace humanoid_skills::control
