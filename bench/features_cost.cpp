// bench/features_cost: microseconds per env-step of CHWSC(6) (both hands, 40 segments), of all
// interaction scores (K = 256 samples), and of the reward graph, for full72 holding states taken
// from the simulator, next to the physics env-step cost measured in the same run and next to a
// naive CHWSC (each cubic harmonic evaluated on its own from std::sph_legendre tesseral harmonics).
//
// Usage: features_cost [--seconds S]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>

#include "humanoid_skills/features/reference_harmonics.h"
#include "humanoid_skills/reward/batch_scorer.h"
#include "humanoid_skills/sim/env_batch.h"

using namespace humanoid_skills;
using Clock = std::chrono::steady_clock;

namespace {

// Runs fn repeatedly for about `seconds`; returns microseconds per call.
template <class F>
double timeIt(double seconds, F fn) {
  long n = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (int k = 0; k < 16; ++k) fn();
    n += 16;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return 1e6 * elapsed / n;
}

volatile double sink = 0;

}  // namespace

int main(int argc, char** argv) {
  double seconds = 1.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
  }
  const std::string root = HS_PACKAGE_ROOT;
  // States from the simulator: 8 envs moved by random torques for a while, fingers near and far.
  sim::SimConfig sc;
  sc.num_envs = 8;
  sc.num_threads = 1;
  sc.episode_length = 0;
  auto batch = sim::EnvBatch::create(sc, root);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<float> cmd(static_cast<std::size_t>(batch->numEnvs()) * batch->numActuated());
  auto physicsStep = [&] {
    for (std::size_t i = 0; i < cmd.size(); ++i) cmd[i] = 0.3f * u(rng) * static_cast<float>(batch->robot().joints()[i % batch->numActuated()].effort);
    batch->setCommand(cmd.data(), cmd.size());
    batch->step();
  };
  for (int i = 0; i < 200; ++i) physicsStep();
  const double physics_us = timeIt(seconds, physicsStep) / batch->numEnvs();

  const auto catalog = model::ObjectCatalog::load(root + "/config/objects.yaml");
  features::FeatureConfig cfg;  // chwsc(6), K = 256
  reward::BatchScorer scorer(batch->robot(), catalog.get("cube"), cfg,
                             reward::RewardGraph::load(root + "/config/reward/grasp.yaml"), root);
  const auto& feat = scorer.features();
  const auto layout = features::HandLayout::fromModel(batch->robot());
  const auto& s = batch->state();
  // Hand inputs and object-frame finger points of every env.
  std::vector<std::array<features::HandInput, 2>> hands(s.num_envs);
  std::vector<Eigen::Isometry3d> objects(s.num_envs);
  std::vector<std::array<std::vector<Eigen::Vector3d>, 2>> local(s.num_envs);
  for (int e = 0; e < s.num_envs; ++e) {
    layout.extract(&s.link_pose[e * s.num_links * 7], &s.finger_contact_force[e * s.num_finger_segments * 3], hands[e]);
    const float* op = &s.object_pose[e * 7];
    objects[e] = Eigen::Isometry3d::Identity();
    objects[e].translation() << op[0], op[1], op[2];
    objects[e].linear() = Eigen::Quaterniond(op[3], op[4], op[5], op[6]).normalized().toRotationMatrix();
    for (int h = 0; h < 2; ++h) {
      for (const auto& p : hands[e][h].points) local[e][h].push_back(objects[e].inverse() * p);
    }
  }
  int env = 0;
  std::vector<double> rep(feat.representationSize());
  const double chwsc_us = timeIt(seconds, [&] {
    env = (env + 1) % s.num_envs;
    for (int h = 0; h < 2; ++h) feat.chwsc(local[env][h], rep.data());
    sink = sink + rep[0];
  });
  // Naive CHWSC: every function separately, term by term from std::sph_legendre.
  const features::ReferenceHarmonics ref(feat.harmonics());
  const double naive_us = timeIt(seconds, [&] {
    env = (env + 1) % s.num_envs;
    for (int h = 0; h < 2; ++h) {
      for (int i = 0; i < feat.harmonics().size(); ++i) {
        double acc = 0;
        for (const auto& f : local[env][h]) acc += feat.isdf(f) * ref.evaluate(i, f.normalized());
        rep[i] = acc;
      }
    }
    sink = sink + rep[0];
  });
  // All scores: the full compute() minus its CHWSC part.
  features::FeatureConfig none_cfg = cfg;
  none_cfg.representation = features::Representation::None;
  const features::InteractionFeatures scores_only(catalog.get("cube"), none_cfg, root);
  features::EnvFeatures out;
  const double scores_us = timeIt(seconds, [&] {
    env = (env + 1) % s.num_envs;
    scores_only.compute(objects[env], hands[env], out);
    sink = sink + out.scores[0][0];
  });
  // Reward graph: milestone expressions and the graph total.
  const auto& graph = scorer.graph();
  const auto links = reward::MilestoneLinks::fromModel(batch->robot());
  reward::MilestoneInput in;
  in.features = &out;
  std::vector<reward::RewardGraph::Tracker> trackers(s.num_envs, graph.makeTracker());
  std::vector<double> r(graph.size());
  std::vector<std::uint8_t> pass(graph.size()), passed(graph.size());
  const double reward_us = timeIt(seconds, [&] {
    env = (env + 1) % s.num_envs;
    links.extract(&s.link_pose[env * s.num_links * 7], &s.link_twist[env * s.num_links * 6], &s.object_pose[env * 7], in);
    graph.milestoneRewards(in, r.data());
    sink = sink + graph.evaluate(r.data(), trackers[env], false, pass.data(), passed.data());
  });
  // The whole batch path feature_node runs (all of the above plus array copies), per env.
  const reward::StateView v = reward::stateView(s);
  reward::BatchFeaturesData data;
  const double batch_us = timeIt(seconds, [&] { scorer.compute(v, data); }) / s.num_envs;

  const double total = chwsc_us + scores_us + reward_us;
  std::printf("features_cost: full72, both hands (40 segments), cube, K = %d samples, CHWSC(%d) = %d per hand\n",
              cfg.sampling.samples, cfg.degree, feat.representationSize());
  std::printf("microseconds per env-step, one thread, measured in one run\n\n");
  std::printf("| part | us / env-step | share of physics |\n|---|---:|---:|\n");
  std::printf("| physics (ODE, 8 envs, 1 thread) | %8.2f | 100 %% |\n", physics_us);
  std::printf("| CHWSC(6), both hands | %8.3f | %5.2f %% |\n", chwsc_us, 100 * chwsc_us / physics_us);
  std::printf("| all scores, both hands | %8.3f | %5.2f %% |\n", scores_us, 100 * scores_us / physics_us);
  std::printf("| reward graph (11 milestones) | %8.3f | %5.2f %% |\n", reward_us, 100 * reward_us / physics_us);
  std::printf("| features + reward | %8.3f | %5.2f %% |\n", total, 100 * total / physics_us);
  std::printf("| BatchScorer::compute (feature_node's path) | %8.3f | %5.2f %% |\n", batch_us, 100 * batch_us / physics_us);
  std::printf("| naive CHWSC(6) (per-function sph_legendre) | %8.2f | CHWSC speed-up %.1fx |\n", naive_us,
              naive_us / chwsc_us);
  std::printf("\ntargets: features + reward <= 10 %% of physics; CHWSC(6) >= 10x faster than the naive reference\n");
  return 0;
}
