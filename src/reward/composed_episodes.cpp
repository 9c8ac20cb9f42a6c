#include "humanoid_skills/reward/composed_episodes.h"

#include <cmath>

namespace humanoid_skills::reward {

ComposedEpisodes::ComposedEpisodes(int num_envs, ComposedCriteria criteria) : n_(num_envs), c_(criteria), open_(num_envs) {
  const double h = std::hypot(c_.heading_x, c_.heading_y);
  if (h > 0) c_.heading_x /= h, c_.heading_y /= h;
  for (int e = 0; e < n_; ++e) open_[e].r.env = e;
}

void ComposedEpisodes::add(const ComposedTick& t) {
  for (int e = 0; e < n_; ++e) {
    Open& o = open_[e];
    if (o.closed) continue;
    if (o.started && t.episode_start && t.episode_start[e]) {  // the first episode ended before this state
      close(e);
      continue;
    }
    const long step = t.episode_step ? static_cast<long>(t.episode_step[e]) : o.r.steps;
    ++o.r.steps;
    o.step = step;
    const bool grasp = t.grasp && t.grasp[e];
    const bool stand = t.stand && t.stand[e];
    const double x = t.root_xy[2 * e], y = t.root_xy[2 * e + 1];
    if (grasp && !o.r.grasped) o.r.grasped = true, o.r.grasp_step = step;
    if (!grasp && o.r.grasped && o.r.lost_step < 0) o.r.lost_step = step;
    if (grasp) o.r.lost_step = -1;  // regained: only a loss that lasts counts
    if (stand) o.r.stood = true;
    if (stand && o.last_stand) o.r.walked += (x - o.x) * c_.heading_x + (y - o.y) * c_.heading_y;
    const bool off_ground = !t.object_ground_points || t.object_ground_points[e * t.object_ground_stride] == 0;
    const bool high = t.object_z && t.object_z[e * t.object_z_stride] >= c_.held_height;
    o.last_held = grasp && off_ground && high;
    o.last_stand = stand;
    o.x = x;
    o.y = y;
    o.started = true;
  }
}

void ComposedEpisodes::switched(int env) {
  if (env < 0 || env >= n_) return;
  Open& o = open_[env];
  if (o.closed || o.r.switched || !o.started) return;
  o.r.switched = true;
  o.r.switch_step = o.step;
}

void ComposedEpisodes::close(int e) {
  Open& o = open_[e];
  o.r.stood_at_end = o.last_stand;
  o.r.held_at_end = o.last_held;
  o.closed = true;
  done_.push_back(o.r);
}

void ComposedEpisodes::finish() {
  for (int e = 0; e < n_; ++e) {
    if (open_[e].started && !open_[e].closed) close(e);
  }
}

bool ComposedEpisodes::allDone() const {
  for (const auto& o : open_) {
    if (!o.closed) return false;
  }
  return true;
}

std::vector<std::pair<std::string, double>> ComposedEpisodes::rates() const {
  const double n = static_cast<double>(done_.size());
  auto rate = [&](auto pred) {
    if (done_.empty()) return std::nan("");
    int k = 0;
    for (const auto& r : done_) k += pred(r) ? 1 : 0;
    return k / n;
  };
  return {{"composition_success_rate", rate([&](const ComposedRecord& r) { return r.success(c_); })},
          {"grasped_rate", rate([](const ComposedRecord& r) { return r.grasped; })},
          {"switched_rate", rate([](const ComposedRecord& r) { return r.switched; })},
          {"stood_rate", rate([](const ComposedRecord& r) { return r.stood; })},
          {"stood_at_end_rate", rate([](const ComposedRecord& r) { return r.stood_at_end; })},
          {"walked_rate", rate([&](const ComposedRecord& r) { return r.walkedEnough(c_.walk_distance); })},
          {"held_at_end_rate", rate([](const ComposedRecord& r) { return r.held_at_end; })}};
}

}  // namespace humanoid_skills::reward
