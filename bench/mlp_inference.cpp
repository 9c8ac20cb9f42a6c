// bench/mlp_inference: microseconds per env-step of the paper-size policy MLP (1600-800-400-200,
// ELU, observation 1360 = full72 with CHWSC(6), 72 actions) under no-grad on preallocated tensors,
// at batch sizes 8 and 64, with 1 and 2 threads.
#include <chrono>
#include <cstdio>

#include "humanoid_skills/learning/policy_network.h"

using namespace humanoid_skills::learning;

int main() {
  torch::manual_seed(0);
  PolicyConfig c{1360, 72, {1600, 800, 400, 200}, 0.0};
  ActorCritic m(c);
  m->eval();
  std::printf("mlp_inference: actor %d-1600-800-400-200-%d, float32, no-grad\n\n", c.obs_dim, c.act_dim);
  std::printf("| batch | threads | us / batch | us / env-step |\n|---:|---:|---:|---:|\n");
  for (int threads : {1, 2}) {
    torch::set_num_threads(threads);
    for (int batch : {8, 64}) {
      const auto obs = torch::randn({batch, c.obs_dim});
      auto out = torch::empty({batch, c.act_dim});
      torch::NoGradGuard ng;
      for (int i = 0; i < 20; ++i) out.copy_(m->actionMean(obs));
      int n = 0;
      const auto t0 = std::chrono::steady_clock::now();
      double el = 0;
      while (el < 1.0) {
        out.copy_(m->actionMean(obs));
        ++n;
        el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      }
      std::printf("| %d | %d | %.1f | %.2f |\n", batch, threads, 1e6 * el / n, 1e6 * el / n / batch);
    }
  }
  return 0;
}
