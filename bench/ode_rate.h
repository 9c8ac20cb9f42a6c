#pragma once
// Raw EnvBatch stepping rate under random torques (bench/sim_throughput, bench/contact_fidelity).
#include <chrono>
#include <random>
#include <string>
#include <vector>

#include "humanoid_skills/sim/env_batch.h"

namespace humanoid_skills::bench {

// Torques in +-0.3 tau_max, redrawn every 10 steps: the robot moves and keeps ground contact.
struct TorqueSource {
  std::mt19937_64 rng{42};
  std::vector<double> limits;
  std::vector<float> values;
  void resize(std::size_t n) { values.assign(n, 0.f); }
  void redraw() {
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(0.3 * limits[i % limits.size()] * u(rng));
  }
};

// ODE: env-steps/s of an EnvBatch built from `c` (never resetting), stepped for `seconds`.
inline double configRate(sim::SimConfig c, const std::string& root, double seconds) {
  using Clock = std::chrono::steady_clock;
  c.episode_length = 0;
  auto batch = sim::EnvBatch::create(c, root);
  TorqueSource t;
  for (int j : batch->robot().actuatedJoints()) t.limits.push_back(batch->robot().joints()[j].effort);
  t.resize(static_cast<std::size_t>(c.num_envs) * t.limits.size());
  // Warm-up: let the robots settle on the ground.
  for (int i = 0; i < 100; ++i) {
    if (i % 10 == 0) t.redraw();
    batch->setCommand(t.values.data(), t.values.size());
    batch->step();
  }
  long steps = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    if (steps % 10 == 0) t.redraw();
    batch->setCommand(t.values.data(), t.values.size());
    batch->step();
    ++steps;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return steps * c.num_envs / elapsed;
}

}  // namespace humanoid_skills::bench
