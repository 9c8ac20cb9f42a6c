#include "humanoid_skills/reward/batch_scorer.h"

#include <cmath>

#include "humanoid_skills/common/pose_array.h"

namespace humanoid_skills::reward {

BatchScorer::BatchScorer(const model::RobotModel& robot, const model::ObjectSpec& object,
                         const features::FeatureConfig& config, RewardGraph graph, const std::string& package_root)
    : robot_(robot),
      features_(object, config, package_root),
      graph_(std::move(graph)),
      hands_(features::HandLayout::fromModel(robot)),
      links_(MilestoneLinks::fromModel(robot)) {}

std::string BatchScorer::check(const StateView& s) const {
  if (s.num_links != static_cast<int>(robot_.links().size())) {
    return "state has " + std::to_string(s.num_links) + " links, the robot model (" + robot_.name() + ") has " +
           std::to_string(robot_.links().size()) + ": feature_node and sim_node must load the same robot";
  }
  if (s.num_finger_segments != static_cast<int>(robot_.fingerSegments().size())) {
    return "state has " + std::to_string(s.num_finger_segments) + " finger segments, the robot model has " +
           std::to_string(robot_.fingerSegments().size());
  }
  if (s.num_envs <= 0) return "state has no envs";
  // Finite is not enough: positions far beyond any scene overflow the distance fields, and a
  // quaternion far from unit length is no rotation.
  const int L = s.num_links;
  auto pose_error = [](const float* p, const std::string& what) -> std::string {
    for (int a = 0; a < 3; ++a) {
      if (!(std::abs(p[a]) <= 1e4f)) return what + " position " + std::to_string(p[a]) + " m is beyond 1e4 m";
    }
    const double qn = std::sqrt(double(p[3]) * p[3] + double(p[4]) * p[4] + double(p[5]) * p[5] + double(p[6]) * p[6]);
    if (!(std::abs(qn - 1.0) <= 0.01)) return what + " quaternion has norm " + std::to_string(qn) + ", not 1";
    return "";
  };
  for (int e = 0; e < s.num_envs; ++e) {
    for (int l = 0; l < L; ++l) {
      const std::string why = pose_error(s.link_pose + (static_cast<std::size_t>(e) * L + l) * 7,
                                         "env " + std::to_string(e) + " link " + robot_.links()[l].name);
      if (!why.empty()) return why;
    }
    if (s.object_pose) {
      const std::string why = pose_error(s.object_pose + static_cast<std::size_t>(e) * 7, "env " + std::to_string(e) + " object");
      if (!why.empty()) return why;
    }
  }
  return "";
}

std::string BatchScorer::outputError(const BatchFeaturesData& f) {
  auto finite = [](const std::vector<float>& v) {
    for (float x : v) {
      if (!std::isfinite(x)) return false;
    }
    return true;
  };
  if (!finite(f.representation)) return "non-finite representation";
  if (!finite(f.scores)) return "non-finite scores";
  if (!finite(f.milestone_reward)) return "non-finite milestone rewards";
  if (!finite(f.reward)) return "non-finite reward";
  if (!finite(f.finger_isdf)) return "non-finite finger ISDF";
  return "";
}

void BatchScorer::compute(const StateView& s, BatchFeaturesData& out) {
  const int n = s.num_envs, d = features_.representationSize(), m = graph_.size();
  const int S = features::kNumScores;
  out.step = s.step;
  out.num_envs = n;
  out.representation_size = d;
  out.num_milestones = m;
  out.representation.assign(static_cast<std::size_t>(n) * 2 * d, 0.f);
  out.scores.assign(static_cast<std::size_t>(n) * 2 * S, 0.f);
  out.milestone_reward.assign(static_cast<std::size_t>(n) * m, 0.f);
  out.milestone_pass.assign(static_cast<std::size_t>(n) * m, 0);
  out.milestone_passed.assign(static_cast<std::size_t>(n) * m, 0);
  out.reward.assign(n, 0.f);
  out.num_finger_segments = s.num_finger_segments;
  out.finger_isdf.assign(static_cast<std::size_t>(n) * s.num_finger_segments, 0.f);
  out.success.assign(n, 0);
  out.done.assign(n, 0);
  out.grasping_hand.assign(n, -1);
  if (trackers_.size() != static_cast<std::size_t>(n)) trackers_.assign(n, graph_.makeTracker());
  // Envs [begin, end) with their own scratch; every env writes only its own rows of `out`.
  auto envs = [&](int begin, int end) {
  std::array<features::HandInput, 2> hands;
  features::EnvFeatures env;
  MilestoneInput in;
  std::vector<double> r(m);
  for (int e = begin; e < end; ++e) {
    const float* lp = s.link_pose + static_cast<std::size_t>(e) * s.num_links * 7;
    const float* lt = s.link_twist + static_cast<std::size_t>(e) * s.num_links * 6;
    // Contact fraction counts finger-object contacts only (docs/method.md §4).
    const float* forces = s.finger_object_force ? s.finger_object_force : s.finger_contact_force;
    const float* ff = forces + static_cast<std::size_t>(e) * s.num_finger_segments * 3;
    const float* op = s.object_pose + static_cast<std::size_t>(e) * 7;
    hands_.extract(lp, ff, hands);
    features_.compute(poseFromArray(op), hands, env);
    links_.extract(lp, lt, op, in);
    in.features = &env;
    graph_.milestoneRewards(in, r.data());
    const bool start = s.episode_start && s.episode_start[e];
    out.reward[e] = static_cast<float>(graph_.evaluate(r.data(), trackers_[e], start, &out.milestone_pass[e * m],
                                                       &out.milestone_passed[e * m]));
    for (int k = 0; k < 2 * d; ++k) out.representation[static_cast<std::size_t>(e) * 2 * d + k] = static_cast<float>(env.representation[k]);
    for (int h = 0; h < 2; ++h) {
      for (int k = 0; k < S; ++k) out.scores[(static_cast<std::size_t>(e) * 2 + h) * S + k] = static_cast<float>(env.scores[h][k]);
    }
    for (int i = 0; i < m; ++i) out.milestone_reward[static_cast<std::size_t>(e) * m + i] = static_cast<float>(r[i]);
    for (int h = 0; h < 2; ++h) {
      const auto& idx = hands_.hands[h].segment_index;
      for (std::size_t j = 0; j < idx.size() && j < env.segment_isdf[h].size(); ++j) {
        if (idx[j] >= 0 && idx[j] < s.num_finger_segments) {
          out.finger_isdf[static_cast<std::size_t>(e) * s.num_finger_segments + idx[j]] = static_cast<float>(env.segment_isdf[h][j]);
        }
      }
    }
    out.success[e] = env.success ? 1 : 0;
    out.grasping_hand[e] = static_cast<std::int8_t>(env.grasping_hand);
    out.done[e] = start ? 1 : 0;
  }
  };
  if (pool_ && n > 1) {
    pool_->parallelFor(n, envs);
  } else {
    envs(0, n);
  }
}

void BatchScorer::setThreads(int n, int spin_us) {
  pool_ = n > 1 ? std::make_unique<ThreadPool>(n, std::function<void()>{}, spin_us) : nullptr;
}

}  // namespace humanoid_skills::reward
