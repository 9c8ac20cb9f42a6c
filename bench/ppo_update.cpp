// bench/ppo_update (C++ side): seconds per PPO update of this trainer (learning::Ppo) on a synthetic
// rollout. Defaults: the paper-size MLP (1600-800-400-200) on the full72 + CHWSC(6) observation
// (1360 inputs, 72 actions), batch 4096 (64 steps x 64 envs), 5 epochs of 4 mini-batches, 2 threads.
// bench/ppo_update.sh runs it next to bench/ppo_update.py and prints the ratio.
// Usage: ppo_update [--obs 1360] [--act 72] [--steps 64] [--envs 64] [--epochs 5] [--threads 2] [--reps 1]
//                   [--hidden 1600,800,400,200] [--trace FILE] [--malloc-defaults 1]   (FILE: chrome trace of the timed updates, autograd profiler)
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <torch/csrc/autograd/profiler_legacy.h>

#include "humanoid_skills/common/malloc_tuning.h"
#include "humanoid_skills/learning/ppo.h"

using namespace humanoid_skills::learning;

int main(int argc, char** argv) {
  int obs = 1360, act = 72, steps = 64, envs = 64, epochs = 5, threads = 2, reps = 1;
  std::string trace;
  bool malloc_defaults = false;
  std::vector<int> hidden = {1600, 800, 400, 200};
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--trace") {
      trace = argv[i + 1];
      continue;
    }
    if (k == "--malloc-defaults") {  // glibc's malloc thresholds instead of trainer_node's
      malloc_defaults = std::atoi(argv[i + 1]) != 0;
      continue;
    }
    if (k == "--hidden") {  // comma-separated layer sizes
      hidden.clear();
      for (const char* c = argv[i + 1]; *c;) {
        char* end = nullptr;
        hidden.push_back(static_cast<int>(std::strtol(c, &end, 10)));
        c = *end == ',' ? end + 1 : end;
      }
      continue;
    }
    const int v = std::atoi(argv[i + 1]);
    if (k == "--obs") obs = v;
    else if (k == "--act") act = v;
    else if (k == "--steps") steps = v;
    else if (k == "--envs") envs = v;
    else if (k == "--epochs") epochs = v;
    else if (k == "--threads") threads = v;
    else if (k == "--reps") reps = v;
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (!malloc_defaults) humanoid_skills::keepLargeBlocksInHeap();  // as trainer_node does
  torch::set_num_threads(threads);
  torch::manual_seed(1);
  PpoConfig cfg;
  cfg.update_epochs = epochs;
  cfg.num_minibatches = 4;
  Ppo ppo(ActorCritic(PolicyConfig{obs, act, hidden, -0.5}), cfg, 1);
  RolloutBuffer r(steps, envs, obs, act);
  r.obs = torch::randn({steps, envs, obs});
  {
    torch::NoGradGuard ng;
    for (int t = 0; t < steps; ++t) {
      auto av = getActionAndValue(ppo.model(), r.obs[t], torch::Tensor(), &ppo.generator());
      r.actions[t] = av.action;
      r.logprobs[t] = av.logprob;
      r.values[t] = av.value;
    }
  }
  r.rewards = torch::randn({steps, envs});
  double best = 1e30;
  std::unique_ptr<torch::autograd::profiler::RecordProfile> profile;
  if (!trace.empty()) profile = std::make_unique<torch::autograd::profiler::RecordProfile>(trace);
  for (int k = 0; k < reps; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    ppo.update(r, torch::zeros({envs}), torch::zeros({envs}));
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  profile.reset();  // writes the trace
  std::printf("cpp_update_s %.4f\n", best);
  return 0;
}
