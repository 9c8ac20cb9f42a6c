#include "humanoid_skills/sim/contact_model.h"

#include <algorithm>
#include <cmath>

namespace humanoid_skills::sim {

ContactErpCfm contactErpCfm(double kp, double kd, double dt) {
  const double denom = dt * kp + kd;
  return {dt * kp / denom, 1.0 / denom};
}

ContactErpCfm rescaleErpCfm(double erp, double cfm, double dt, double h) {
  if (cfm <= 0) return {std::min(1.0, erp * h / dt), 0.0};
  return contactErpCfm(erp / (dt * cfm), (1.0 - erp) / cfm, h);
}

const std::array<std::string, kNumContactKinds>& contactKindNames() {
  static const std::array<std::string, kNumContactKinds> names = {"robot_object", "robot_ground", "object_ground"};
  return names;
}

PenetrationStats::PenetrationStats() : bins_(static_cast<std::size_t>(kNumContactKinds) * kBins, 0) {}

void PenetrationStats::add(int kind, double depth, int contacts) {
  if (contacts <= 0 || kind < 0 || kind >= kNumContactKinds || !std::isfinite(depth)) return;
  depth = std::max(0.0, depth);
  const int b = std::min(kBins - 1, static_cast<int>(depth / kBin));
  ++bins_[static_cast<std::size_t>(kind) * kBins + b];
  ++count_[kind];
  max_[kind] = std::max(max_[kind], depth);
}

void PenetrationStats::addBatch(const float* depth, const std::uint16_t* contacts, int num_envs) {
  for (int e = 0; e < num_envs; ++e) {
    for (int k = 0; k < kNumContactKinds; ++k) add(k, depth[e * kNumContactKinds + k], contacts[e * kNumContactKinds + k]);
  }
}

void PenetrationStats::merge(const PenetrationStats& o) {
  for (std::size_t i = 0; i < bins_.size(); ++i) bins_[i] += o.bins_[i];
  for (int k = 0; k < kNumContactKinds; ++k) {
    count_[k] += o.count_[k];
    max_[k] = std::max(max_[k], o.max_[k]);
  }
}

void PenetrationStats::clear() {
  std::fill(bins_.begin(), bins_.end(), 0);
  count_.fill(0);
  max_.fill(0.0);
}

double PenetrationStats::quantile(int kind, double q) const {
  if (count_[kind] == 0) return 0.0;
  const double target = std::clamp(q, 0.0, 1.0) * static_cast<double>(count_[kind]);
  std::uint64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[static_cast<std::size_t>(kind) * kBins + b];
    if (static_cast<double>(seen) >= target && seen > 0) {
      return b == kBins - 1 ? max_[kind] : std::min((b + 1) * kBin, max_[kind]);
    }
  }
  return max_[kind];
}

}  // namespace humanoid_skills::sim
