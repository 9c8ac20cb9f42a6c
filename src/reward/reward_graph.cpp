#include "humanoid_skills/reward/reward_graph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/join.h"
#include "humanoid_skills/common/yaml_util.h"

namespace humanoid_skills::reward {

RewardGraph RewardGraph::load(const std::string& path) { return fromYaml(loadYamlFile(path), path); }

RewardGraph RewardGraph::fromYaml(const YAML::Node& n, const std::string& w) {
  RewardGraph g;
  g.w_ = yamlGetOr<double>(n, "w", 2.0, w);
  if (!(g.w_ > 0)) throw ConfigError(w + ".w: must be > 0");
  auto& p = g.params_;
  p.alpha = yamlGetOr<double>(n, "alpha", p.alpha, w);
  p.arm_length = yamlGetOr<double>(n, "arm_length", p.arm_length, w);
  p.standing_head_height = yamlGetOr<double>(n, "standing_head_height", p.standing_head_height, w);
  p.kneel_pelvis_height = yamlGetOr<double>(n, "kneel_pelvis_height", p.kneel_pelvis_height, w);
  p.walk_speed = yamlGetOr<double>(n, "walk_speed", p.walk_speed, w);
  p.foot_ground_height = yamlGetOr<double>(n, "foot_ground_height", p.foot_ground_height, w);
  p.knee_clear_height = yamlGetOr<double>(n, "knee_clear_height", p.knee_clear_height, w);
  if (!(p.knee_clear_height > 0)) throw ConfigError(w + ".knee_clear_height: must be > 0 m");
  p.kneel_upright = yamlGetOr<bool>(n, "kneel_upright", p.kneel_upright, w);
  p.kneel_thighs_upright = yamlGetOr<bool>(n, "kneel_thighs_upright", p.kneel_thighs_upright, w);
  if (n["heading"]) {
    const YAML::Node h = n["heading"];
    if (!h.IsSequence() || h.size() != 2) throw ConfigError(w + ".heading: expected [x, y]");
    p.heading = Eigen::Vector2d(h[0].as<double>(), h[1].as<double>());
    if (p.heading.norm() < 1e-9) throw ConfigError(w + ".heading: must not be zero");
  }
  const YAML::Node ms = n["milestones"];
  if (!ms || !ms.IsSequence() || ms.size() == 0) throw ConfigError(w + ": missing list 'milestones'");
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const std::string wi = w + ".milestones[" + std::to_string(i) + "]";
    const auto name = yamlGet<std::string>(ms[i], "name", wi);
    const MilestoneDef* def = findMilestone(name);
    if (!def) {
      std::vector<std::string> names;
      for (const auto& m : milestoneCatalog()) names.push_back(m.name);
      const std::string known = joinNames(names);
      throw ConfigError(wi + ": unknown milestone '" + name + "'; known: " + known);
    }
    if (index.count(name)) throw ConfigError(wi + ": milestone '" + name + "' is listed twice");
    const double pass = yamlGet<double>(ms[i], "passing_score", wi);
    if (pass < def->lo || pass > def->hi) {
      throw ConfigError(wi + ": passing score " + std::to_string(pass) + " of '" + name + "' is outside its range [" +
                        std::to_string(def->lo) + ", " + std::to_string(def->hi) + "]");
    }
    index[name] = static_cast<int>(g.names_.size());
    g.names_.push_back(name);
    g.defs_.push_back(def);
    g.passing_.push_back(pass);
  }
  const YAML::Node es = n["edges"];
  if (es && !es.IsSequence()) throw ConfigError(w + ".edges: expected a list");
  g.in_edges_.assign(g.names_.size(), {});
  std::vector<std::vector<int>> out(g.names_.size());
  for (std::size_t k = 0; es && k < es.size(); ++k) {
    const std::string wk = w + ".edges[" + std::to_string(k) + "]";
    const auto from = yamlGet<std::string>(es[k], "from", wk);
    const auto to = yamlGet<std::string>(es[k], "to", wk);
    for (const auto& end : {from, to}) {
      if (!index.count(end)) {
        throw ConfigError(wk + ": dangling edge " + from + " -> " + to + ": '" + end +
                          "' is not in this graph's milestones");
      }
    }
    Edge e;
    e.from = index[from];
    e.to = index[to];
    if (e.from == e.to) throw ConfigError(wk + ": cycle: edge from '" + from + "' to itself");
    const auto type = yamlGetOr<std::string>(es[k], "type", "non_enforced", wk);
    if (type != "enforced" && type != "non_enforced") {
      throw ConfigError(wk + ".type: '" + type + "'; use enforced or non_enforced");
    }
    e.enforced = type == "enforced";
    e.passing = yamlGetOr<double>(es[k], "passing_score", g.passing_[e.from], wk);
    const MilestoneDef* def = g.defs_[e.from];
    if (e.passing < def->lo || e.passing > def->hi) {
      throw ConfigError(wk + ": passing score " + std::to_string(e.passing) + " of '" + from +
                        "' is outside its range [" + std::to_string(def->lo) + ", " + std::to_string(def->hi) + "]");
    }
    g.in_edges_[e.to].push_back(static_cast<int>(g.edges_.size()));
    out[e.from].push_back(e.to);
    g.edges_.push_back(e);
  }
  // Cycle check (DFS colours) and levels L_j = 1 + longest path from a root, in hops.
  const int m = g.size();
  std::vector<int> colour(m, 0), level(m, 0);
  std::vector<int> stack;
  std::function<void(int)> visit = [&](int v) {
    colour[v] = 1;
    stack.push_back(v);
    for (int u : out[v]) {
      if (colour[u] == 1) {
        std::string cyc;
        auto it = std::find(stack.begin(), stack.end(), u);
        for (; it != stack.end(); ++it) cyc += g.names_[*it] + " -> ";
        throw ConfigError(w + ": the edges form a cycle: " + cyc + g.names_[u]);
      }
      if (colour[u] == 0) visit(u);
    }
    stack.pop_back();
    colour[v] = 2;
  };
  for (int v = 0; v < m; ++v) {
    if (colour[v] == 0) visit(v);
  }
  std::function<int(int)> depth = [&](int v) -> int {
    if (level[v] > 0) return level[v];
    int best = 1;
    for (int e : g.in_edges_[v]) best = std::max(best, 1 + depth(g.edges_[e].from));
    return level[v] = best;
  };
  for (int v = 0; v < m; ++v) g.levels_.push_back(depth(v));
  for (int v = 0; v < m; ++v) g.level_weight_.push_back(std::pow(static_cast<double>(g.levels_[v]), g.w_));
  g.start_credit_ = yamlGetOr<bool>(n, "start_credit", false, w);
  g.ancestors_.assign(m, {});
  for (int v = 0; v < m; ++v) {
    std::vector<int> todo{v};
    std::vector<char> seen(m, 0);
    while (!todo.empty()) {
      const int u = todo.back();
      todo.pop_back();
      for (int e : g.in_edges_[u]) {
        const int a = g.edges_[e].from;
        if (!seen[a]) {
          seen[a] = 1;
          g.ancestors_[v].push_back(a);
          todo.push_back(a);
        }
      }
    }
  }
  return g;
}

void RewardGraph::milestoneRewards(const MilestoneInput& in, double* out) const {
  for (int i = 0; i < size(); ++i) out[i] = defs_[i]->fn(in, params_);
}

double RewardGraph::evaluate(const double* r, Tracker& t, bool episode_start, std::uint8_t* pass,
                             std::uint8_t* passed) const {
  const int m = size();
  if (t.max_reward.size() != static_cast<std::size_t>(m)) t = makeTracker();
  if (episode_start) std::fill(t.max_reward.begin(), t.max_reward.end(), -1e300);
  for (int i = 0; i < m; ++i) t.max_reward[i] = std::max(t.max_reward[i], r[i]);
  if (episode_start && start_credit_) {
    // Start credit: a milestone that passes in the episode's first state (a start in a later
    // posture) counts its ancestors as passed in full, so its reward flows from the first step.
    for (int j = 0; j < m; ++j) {
      if (r[j] < passing_[j]) continue;
      for (int a : ancestors_[j]) t.max_reward[a] = std::max(t.max_reward[a], 1.0);
    }
  }
  double total = 0.0;
  for (int j = 0; j < m; ++j) {
    if (in_edges_[j].empty()) {
      total += level_weight_[j] * r[j];  // roots are always active, weight 1 (L = 1)
      continue;
    }
    double gate = 0.0;
    for (int e : in_edges_[j]) {
      const Edge& edge = edges_[e];
      const double a = (edge.enforced ? r[edge.from] : t.max_reward[edge.from]) - edge.passing;
      gate += std::max(0.0, a);
    }
    total += level_weight_[j] * gate * r[j];
  }
  for (int i = 0; i < m; ++i) {
    if (pass) pass[i] = r[i] >= passing_[i] ? 1 : 0;
    if (passed) passed[i] = t.max_reward[i] >= passing_[i] ? 1 : 0;
  }
  return total;
}

}  // namespace humanoid_skills::reward
