// bench/sim_throughput: env-steps per second of the full72 humanoid with ground and object
// contact, stepped by EnvBatch (ODE QuickStep) on 1 env, 8 envs on 1 thread and 8 envs on 2
// threads, next to the same URDF loaded by MuJoCo (libmujoco-dev) with comparable solver settings
// (PGS, 4 iterations, dt 0.005, pyramidal friction, no self-collision, floor and a 0.12 m cube).
// All numbers come from one run, interleaved over several rounds; ratios are what to compare.
// Beside the 2-thread rows: the same envs split over two processes of 1 thread (what the cores
// share, without what a process shares) and an ALU probe (integer work on 1 and 2 threads: the
// machine's own ceiling for 2 cores).
//
// With --scenario FILE it instead times that scenario's sim section (its robot, object, start and
// contact settings) as written next to the same with start.moving_joints cleared (every joint
// moving), to show what freezing the links a preset does not train saves.
//
// Usage: sim_throughput [--seconds S] [--rounds R] [--package-root DIR] [--scenario FILE [--envs N]]
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include "humanoid_skills/common/scenario_file.h"
#include "humanoid_skills/sim/env_batch.h"
#include "mujoco_humanoid.h"
#include "ode_rate.h"

using namespace humanoid_skills;
using Clock = std::chrono::steady_clock;
using bench::TorqueSource;
using bench::configRate;

namespace {

struct Options {
  double seconds = 2.0;  // per measurement
  int rounds = 3;
  int envs = 8;          // batch size of the N-env cases
  bool raw_only = false; // only "ODE N envs, 2 threads" (for bench/loop_throughput.sh)
  std::string root = HS_PACKAGE_ROOT;
  std::string scenario;  // non-empty: the frozen-links comparison of this scenario file
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// ODE: env-steps/s of the default sim config with `envs` envs on `threads` threads
// (`fixed_chunks`: one fixed block of envs per thread instead of blocks from a shared counter).
double odeRate(const Options& o, int envs, int threads, bool fixed_chunks = false) {
  sim::SimConfig c;
  c.num_envs = envs;
  c.num_threads = threads;
  c.fixed_chunks = fixed_chunks;
  c.thread_spin_us = 1000;  // raw stepping: nothing else to wait for, so the pool polls longer
  return configRate(c, o.root, o.seconds);
}

// The machine's own 2-core scaling, measured beside the sim's: integer ALU work (an LCG chain per
// thread, nothing shared) on 1 and on 2 threads, operations per second.
double aluRate(int threads, double seconds) {
  std::vector<std::thread> pool;
  std::vector<double> rate(threads, 0.0);
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      std::uint64_t x = 88172645463325252ull + t;
      long ops = 0;
      const auto start = Clock::now();
      double elapsed = 0;
      while (elapsed < seconds) {
        for (int i = 0; i < 1 << 20; ++i) x = x * 6364136223846793005ull + 1442695040888963407ull;
        ops += 1 << 20;
        elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      }
      rate[t] = ops / elapsed + (x == 42 ? 1 : 0);  // x kept live
    });
  }
  for (auto& th : pool) th.join();
  double sum = 0;
  for (double r : rate) sum += r;
  return sum;
}

// Two processes, each stepping `envs` envs on 1 thread, side by side: the sum of their env-steps/s.
// Against one process stepping 2 x envs on 2 threads it separates what the process shares (allocator,
// cache lines, the pool's hand-off) from what the two cores share (caches, memory bandwidth).
double twoProcessRate(const Options& o, int envs) {
  int fds[2][2];
  pid_t pid[2];
  for (int k = 0; k < 2; ++k) {
    if (pipe(fds[k]) != 0) return 0.0;
    pid[k] = fork();
    if (pid[k] == 0) {
      close(fds[k][0]);
      const double r = odeRate(o, envs, 1);
      if (write(fds[k][1], &r, sizeof r) != sizeof r) _exit(1);
      _exit(0);
    }
    close(fds[k][1]);
  }
  double sum = 0;
  for (int k = 0; k < 2; ++k) {
    double r = 0;
    if (read(fds[k][0], &r, sizeof r) == sizeof r) sum += r;
    close(fds[k][0]);
    waitpid(pid[k], nullptr, 0);
  }
  return sum;
}

// --scenario: the scenario's sim section as written against the same with every joint moving.
int scenarioComparison(const Options& o) {
  const YAML::Node doc = loadScenario(o.scenario, o.root);  // with its base: chain
  sim::SimConfig frozen = sim::SimConfig::fromYaml(doc["sim"], o.scenario + ": sim", sim::SimConfig::runnerKeys());
  frozen.num_threads = 2;
  frozen.num_envs = o.envs;
  if (frozen.moving_joints.empty()) {
    std::fprintf(stderr, "%s: sim.start.moving_joints is empty: nothing is frozen to compare\n", o.scenario.c_str());
    return 1;
  }
  sim::SimConfig full = frozen;
  full.moving_joints.clear();
  std::vector<double> rf, ra;
  for (int r = 0; r < o.rounds; ++r) {
    std::fprintf(stderr, "round %d/%d ...\n", r + 1, o.rounds);
    ra.push_back(configRate(full, o.root, o.seconds));
    rf.push_back(configRate(frozen, o.root, o.seconds));
  }
  std::printf("sim_throughput --scenario %s: %d envs, 2 threads, median of %d rounds of %.1f s\n\n",
              o.scenario.c_str(), o.envs, o.rounds, o.seconds);
  std::printf("| case | env-steps/s | ratio |\n|---|---:|---:|\n");
  std::printf("| every joint moving | %.0f | 1.00 |\n", median(ra));
  std::printf("| start.moving_joints as written (the rest frozen) | %.0f | %.2fx |\n", median(rf),
              median(rf) / median(ra));
  return 0;
}

mjModel* loadMujoco(const Options& o, std::string& note) { return bench::loadMujocoHumanoid(o.root, note); }

double mujocoRate(const Options& o, mjModel* m, int envs) {
  std::vector<mjData*> data;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int e = 0; e < envs; ++e) {
    mjData* d = mj_makeData(m);
    // Random joint angles within 30 % of each range around 0, as the ODE reset does.
    for (int j = 0; j < m->njnt; ++j) {
      if (m->jnt_type[j] != mjJNT_HINGE) continue;
      const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
      const double q0 = std::clamp(0.0, lo, hi);
      d->qpos[m->jnt_qposadr[j]] = std::clamp(q0 + 0.15 * (hi - lo) * u(rng), lo, hi);
    }
    data.push_back(d);
  }
  // Hinge dofs and their torque limits (URDF effort is not imported: use the ODE model's).
  sim::SimConfig c;
  c.num_envs = 1;
  auto ref = sim::EnvBatch::create(c, o.root);
  std::vector<int> dof;
  std::vector<double> limits;
  for (int j : ref->robot().actuatedJoints()) {
    const int id = mj_name2id(m, mjOBJ_JOINT, ref->robot().joints()[j].name.c_str());
    dof.push_back(m->jnt_dofadr[id]);
    limits.push_back(ref->robot().joints()[j].effort);
  }
  TorqueSource t;
  t.limits = limits;
  t.resize(static_cast<std::size_t>(envs) * limits.size());
  auto stepAll = [&](long step) {
    if (step % 10 == 0) t.redraw();
    for (int e = 0; e < envs; ++e) {
      for (std::size_t k = 0; k < dof.size(); ++k) data[e]->qfrc_applied[dof[k]] = t.values[e * dof.size() + k];
      mj_step(m, data[e]);
    }
  };
  for (long i = 0; i < 100; ++i) stepAll(i);
  long steps = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  while (elapsed < o.seconds) {
    stepAll(steps++);
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  // Sanity of the baseline: it is in contact with the floor and not flying away.
  double ncon = 0, z = 0;
  for (auto* d : data) {
    ncon += d->ncon;
    z += d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "pelvis_free")] + 2];
  }
  if (envs == 1) std::fprintf(stderr, "mujoco: %.0f contacts, pelvis z %.3f m after %ld steps\n", ncon / envs, z / envs, steps);
  for (auto* d : data) mj_deleteData(d);
  return steps * envs / elapsed;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seconds")) o.seconds = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--rounds")) o.rounds = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--package-root")) o.root = argv[i + 1];
    else if (!std::strcmp(argv[i], "--envs")) o.envs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--scenario")) o.scenario = argv[i + 1];
  }
  if (!o.scenario.empty()) return scenarioComparison(o);
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--raw-only")) o.raw_only = true;
  }
  if (o.raw_only) {
    std::printf("| ODE  N envs, 2 threads | %.0f |\n", odeRate(o, o.envs, 2));
    return 0;
  }
  std::string note;
  mjModel* mj = loadMujoco(o, note);
  std::vector<double> ode1, ode8, ode8t2, mj1, mj8, shared64, fixed64, ode64t1, proc4, proc32, alu1, alu2;
  for (int r = 0; r < o.rounds; ++r) {
    std::fprintf(stderr, "round %d/%d ...\n", r + 1, o.rounds);
    ode1.push_back(odeRate(o, 1, 1));
    ode8.push_back(odeRate(o, 8, 1));
    ode8t2.push_back(odeRate(o, 8, 2));
    shared64.push_back(odeRate(o, 64, 2));
    fixed64.push_back(odeRate(o, 64, 2, /*fixed_chunks=*/true));
    ode64t1.push_back(odeRate(o, 64, 1));
    proc4.push_back(twoProcessRate(o, 4));
    proc32.push_back(twoProcessRate(o, 32));
    alu1.push_back(aluRate(1, o.seconds / 2));
    alu2.push_back(aluRate(2, o.seconds / 2));
    if (mj) {
      mj1.push_back(mujocoRate(o, mj, 1));
      mj8.push_back(mujocoRate(o, mj, 8));
    }
  }
  std::printf("sim_throughput: full72 humanoid (73 links, 72 hinges) + cube + ground, dt 0.005, 4 iterations\n");
  std::printf("median of %d rounds of %.1f s each, env-steps per second\n\n", o.rounds, o.seconds);
  std::printf("| case                         | env-steps/s | ratio |\n|---|---:|---:|\n");
  std::printf("| ODE  1 env,  1 thread         | %11.0f |       |\n", median(ode1));
  std::printf("| ODE  8 envs, 1 thread         | %11.0f | 1.00 (per core) |\n", median(ode8));
  std::printf("| ODE  8 envs, 2 threads        | %11.0f | %.2fx of 1 thread |\n", median(ode8t2), median(ode8t2) / median(ode8));
  std::printf("| ODE  2 processes x 4 envs, 1 thread each | %11.0f | %.2fx of 1 thread |\n", median(proc4), median(proc4) / median(ode8));
  std::printf("| ODE 64 envs, 1 thread        | %11.0f | 1.00 |\n", median(ode64t1));
  std::printf("| ODE 64 envs, 2 threads, fixed blocks | %11.0f | %.2fx of 1 thread |\n", median(fixed64), median(fixed64) / median(ode64t1));
  std::printf("| ODE 64 envs, 2 threads, shared-counter blocks | %11.0f | %.2fx of 1 thread, %.2fx of fixed blocks |\n",
              median(shared64), median(shared64) / median(ode64t1), median(shared64) / median(fixed64));
  std::printf("| ODE  2 processes x 32 envs, 1 thread each | %11.0f | %.2fx of 1 thread |\n", median(proc32), median(proc32) / median(ode64t1));
  std::printf("| ALU probe (integer LCG), 2 threads | %.3g ops/s | %.2fx of 1 thread |\n", median(alu2), median(alu2) / median(alu1));
  if (mj) {
    std::printf("| MuJoCo 1 env, 1 thread       | %11.0f | ODE/MuJoCo %.2fx |\n", median(mj1), median(ode1) / median(mj1));
    std::printf("| MuJoCo 8 envs, 1 thread      | %11.0f | ODE/MuJoCo %.2fx |\n", median(mj8), median(ode8) / median(mj8));
    mj_deleteModel(mj);
  } else {
    std::printf("| MuJoCo                       | n/a         | %s |\n", note.c_str());
  }
  std::printf("\ntargets: >= 15000 env-steps/s per core (ODE 8 envs, 1 thread); 2 threads >= 1.6x at 8 and at 64 envs "
              "(the ALU probe's ratio is the machine's ceiling); ODE/MuJoCo >= 1.0x\n");
  return 0;
}
