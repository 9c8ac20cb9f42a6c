#include "humanoid_skills/learning/episode_stats.h"

#include <algorithm>
#include <cmath>

#include "humanoid_skills/common/errors.h"

namespace humanoid_skills::learning {

SuccessRule SuccessRule::fromNames(const std::vector<std::string>& names, const std::vector<std::string>& milestones,
                                   const std::string& where) {
  SuccessRule r;
  for (const auto& n : names) {
    if (n == "grasp_success") {
      r.use_env_success = true;
      continue;
    }
    const auto it = std::find(milestones.begin(), milestones.end(), n);
    if (it == milestones.end()) {
      std::string list;
      for (const auto& m : milestones) list += (list.empty() ? "" : ", ") + m;
      throw ConfigError(where + ": '" + n + "' is neither grasp_success nor a milestone of the reward graph (" + list + ")");
    }
    r.milestones.push_back(static_cast<int>(it - milestones.begin()));
  }
  return r;
}

EpisodeStats::EpisodeStats(int num_envs, int num_milestones, SuccessRule rule, std::vector<int> group_of_env)
    : n_(num_envs), m_(num_milestones), rule_(std::move(rule)), group_(std::move(group_of_env)) {
  if (group_.empty()) group_.assign(n_, 0);
  if (static_cast<int>(group_.size()) != n_) throw ConfigError("EpisodeStats: group_of_env needs one entry per env");
  groups_ = group_.empty() ? 1 : *std::max_element(group_.begin(), group_.end()) + 1;
  ret_.assign(n_, 0.0);
  zmax_.assign(n_, -1e9);
  zlast_.assign(n_, 0.0);
  success_.assign(n_, 0);
  passed_.assign(static_cast<std::size_t>(n_) * m_, 0);
  pass_now_.assign(static_cast<std::size_t>(n_) * m_, 0);
  now_count_.assign(static_cast<std::size_t>(n_) * m_, 0);
  episode_states_.assign(n_, 0);
  take();
}

void EpisodeStats::recordEpisodes(int walk_gate, std::array<double, 2> heading) {
  record_ = true;
  walk_gate_ = walk_gate >= 0 && walk_gate < m_ ? walk_gate : -1;
  const double n = std::hypot(heading[0], heading[1]);
  heading_ = n > 0 ? std::array<double, 2>{heading[0] / n, heading[1] / n} : std::array<double, 2>{0.0, 0.0};
  first_step_.assign(static_cast<std::size_t>(n_) * m_, -1);
  pass_now_.assign(static_cast<std::size_t>(n_) * m_, 0);
  steps_.assign(n_, 0);
  gate_prev_.assign(n_, 0);
  walked_.assign(n_, 0.0);
  xy_prev_.assign(static_cast<std::size_t>(n_) * 2, 0.0);
}

void EpisodeStats::countStarts(int postures) {
  starts_ = std::max(0, postures);
  start_.assign(n_, -1);
  totals_.start_episodes.assign(starts_, 0);
  totals_.start_successes.assign(starts_, 0);
  totals_.start_passed_at_end.assign(static_cast<std::size_t>(starts_) * m_, 0);
  totals_.start_time_passing.assign(static_cast<std::size_t>(starts_) * m_, 0.0);
}

void EpisodeStats::noteStarts(const std::vector<std::int16_t>& start_pose) {
  if (starts_ == 0) return;
  if (start_pose.size() == static_cast<std::size_t>(n_)) {
    start_ = start_pose;
  } else {
    start_.assign(n_, -1);
  }
}

void EpisodeStats::add(const float* reward, const float* done, const std::vector<std::uint8_t>& milestone_passed,
                       const std::vector<std::uint8_t>& success, const std::vector<float>& root_height) {
  add(reward, done, milestone_passed, success, root_height, {}, {}, {});
}

void EpisodeStats::add(const float* reward, const float* done, const std::vector<std::uint8_t>& milestone_passed,
                       const std::vector<std::uint8_t>& success, const std::vector<float>& root_height,
                       const std::vector<std::uint8_t>& milestone_pass, const std::vector<float>& root_xy,
                       const std::vector<std::uint32_t>& episode_step) {
  const std::size_t nm = static_cast<std::size_t>(n_) * m_;
  const bool have_now = milestone_pass.size() == nm;
  const bool have_xy = root_xy.size() == static_cast<std::size_t>(n_) * 2;
  const bool have_step = episode_step.size() == static_cast<std::size_t>(n_);
  const bool have_passed = milestone_passed.size() == static_cast<std::size_t>(n_) * m_;
  const bool have_success = success.size() == static_cast<std::size_t>(n_);
  for (int e = 0; e < n_; ++e) {
    const double z = root_height.size() == static_cast<std::size_t>(n_) ? root_height[e] : NAN;
    if (done[e] > 0.5f) {  // the episode of env e ended before this state
      if (record_) {
        EpisodeRecord r;
        r.env = e;
        r.steps = steps_[e];
        r.ret = ret_[e];
        r.success = success_[e] != 0;
        r.passed.assign(passed_.begin() + e * m_, passed_.begin() + (e + 1) * m_);
        r.first_step.assign(first_step_.begin() + e * m_, first_step_.begin() + (e + 1) * m_);
        r.pass_at_end.assign(pass_now_.begin() + e * m_, pass_now_.begin() + (e + 1) * m_);
        r.walked = walked_[e];
        records_.push_back(std::move(r));
        std::fill(first_step_.begin() + e * m_, first_step_.begin() + (e + 1) * m_, -1);
        steps_[e] = 0;
        gate_prev_[e] = 0;
        walked_[e] = 0.0;
      }
      ++totals_.episodes;
      totals_.return_sum += ret_[e];
      totals_.root_max_sum += zmax_[e];
      totals_.root_end_sum += zlast_[e];
      totals_.successes += success_[e];
      ++totals_.group_episodes[group_[e]];
      totals_.group_successes[group_[e]] += success_[e];
      if (starts_ > 0 && start_[e] >= 0 && start_[e] < starts_) {
        ++totals_.start_episodes[start_[e]];
        totals_.start_successes[start_[e]] += success_[e];
      }
      const bool by_start = starts_ > 0 && start_[e] >= 0 && start_[e] < starts_;
      for (int k = 0; k < m_; ++k) {
        const std::size_t i = static_cast<std::size_t>(e) * m_ + k;
        if (by_start) {
          totals_.start_passed_at_end[static_cast<std::size_t>(start_[e]) * m_ + k] += pass_now_[i];
          if (episode_states_[e] > 0) {
            totals_.start_time_passing[static_cast<std::size_t>(start_[e]) * m_ + k] += static_cast<double>(now_count_[i]) / episode_states_[e];
          }
        }
        now_count_[i] = 0;
        totals_.passed[k] += passed_[i];
        totals_.passed_at_end[k] += pass_now_[i];
        pass_now_[i] = 0;
      }
      episode_states_[e] = 0;
      ret_[e] = 0.0;
      success_[e] = 0;
      zmax_[e] = -1e9;
    } else {
      ret_[e] += reward[e];
    }
    zmax_[e] = std::max(zmax_[e], z);
    zlast_[e] = z;
    if (have_passed) {
      for (int k = 0; k < m_; ++k) passed_[static_cast<std::size_t>(e) * m_ + k] = milestone_passed[static_cast<std::size_t>(e) * m_ + k];
    }
    if (have_now) {
      for (int k = 0; k < m_; ++k) {
        const std::size_t i = static_cast<std::size_t>(e) * m_ + k;
        pass_now_[i] = milestone_pass[i];
        if (starts_ > 0) now_count_[i] += milestone_pass[i] ? 1 : 0;  // only the per-start columns read it
      }
      ++episode_states_[e];
    }
    if (record_) {
      const long t = have_step ? static_cast<long>(episode_step[e]) : steps_[e];
      ++steps_[e];
      for (int k = 0; k < m_ && have_now; ++k) {
        const std::size_t i = static_cast<std::size_t>(e) * m_ + k;
        if (milestone_pass[i] && first_step_[i] < 0) first_step_[i] = t;
      }
      const bool gate = walk_gate_ >= 0 && have_now && milestone_pass[static_cast<std::size_t>(e) * m_ + walk_gate_];
      if (have_xy) {
        const double x = root_xy[2 * e], y = root_xy[2 * e + 1];
        if (gate && gate_prev_[e]) walked_[e] += (x - xy_prev_[2 * e]) * heading_[0] + (y - xy_prev_[2 * e + 1]) * heading_[1];
        xy_prev_[2 * e] = x;
        xy_prev_[2 * e + 1] = y;
      }
      gate_prev_[e] = gate ? 1 : 0;
    }
    bool ok = !rule_.empty();
    for (int k : rule_.milestones) ok = ok && passed_[static_cast<std::size_t>(e) * m_ + k];
    if (rule_.use_env_success) ok = ok && have_success && success[e];
    if (ok) success_[e] = 1;
  }
}

EpisodeTotals EpisodeStats::take() {
  EpisodeTotals out = totals_;
  totals_ = EpisodeTotals{};
  totals_.passed.assign(m_, 0);
  totals_.passed_at_end.assign(m_, 0);
  totals_.group_episodes.assign(groups_, 0);
  totals_.group_successes.assign(groups_, 0);
  totals_.start_episodes.assign(starts_, 0);
  totals_.start_successes.assign(starts_, 0);
  totals_.start_passed_at_end.assign(static_cast<std::size_t>(starts_) * m_, 0);
  totals_.start_time_passing.assign(static_cast<std::size_t>(starts_) * m_, 0.0);
  return out;
}

}  // namespace humanoid_skills::learning
