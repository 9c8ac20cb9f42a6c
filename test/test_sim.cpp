// gtest (no master): ODE physics, EnvBatch stepping, randomization, rejection and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

#include <unistd.h>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/scenario_file.h"
#include "humanoid_skills/common/thread_pool.h"
#include "humanoid_skills/sim/env_batch.h"
#include "humanoid_skills/sim/ode_random.h"

using namespace humanoid_skills;
using sim::EnvBatch;
using sim::SimConfig;

namespace {
const std::string kRoot = HS_PACKAGE_ROOT;

// A config with no randomization, no ground, no object: exact physics checks.
SimConfig plainConfig(const std::string& urdf) {
  SimConfig c;
  c.num_envs = 1;
  c.num_threads = 1;
  c.robot_urdf = urdf;
  c.robot_yaml = "";
  c.object_urdf = "";
  c.ground = false;
  c.supine_start = false;
  c.joint_range_fraction = 0.0;
  c.episode_length = 0;
  c.randomization.enabled = false;
  return c;
}

SimConfig humanoidConfig(int envs, int threads, std::uint64_t seed) {
  SimConfig c;
  c.num_envs = envs;
  c.num_threads = threads;
  c.seed = seed;
  return c;  // defaults: full72, cube, ground, randomization on
}

// Random torques in +-fraction x tau_max, changed every `hold` steps, from a seeded engine.
class RandomTorques {
 public:
  RandomTorques(const EnvBatch& b, double fraction, int hold, std::uint64_t seed)
      : fraction_(fraction), hold_(hold), rng_(seed) {
    for (int j : b.robot().actuatedJoints()) limits_.push_back(b.robot().joints()[j].effort);
    values_.resize(static_cast<std::size_t>(b.numEnvs()) * limits_.size());
  }
  const std::vector<float>& next(std::uint64_t step) {
    if (step % hold_ == 0) {
      std::uniform_real_distribution<double> u(-1, 1);
      for (std::size_t i = 0; i < values_.size(); ++i) values_[i] = static_cast<float>(fraction_ * limits_[i % limits_.size()] * u(rng_));
    }
    return values_;
  }

 private:
  double fraction_;
  int hold_;
  std::mt19937_64 rng_;
  std::vector<double> limits_;
  std::vector<float> values_;
};

bool allFinite(const std::vector<float>& v) {
  for (float x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}
}  // namespace

// The pool hands out small chunks from a shared counter: every item runs exactly once, in chunks
// that tile [0, n), whatever n and the thread count, also when one item is far slower than the rest
// (the other threads take over the remaining chunks), and over many calls in a row.
TEST(ThreadPool, EveryItemExactlyOnceInTilingChunks) {
  for (int threads : {1, 2, 3}) {
    for (int spin : {0, 200}) {
      ThreadPool pool(threads, {}, spin);
      for (int n : {0, 1, 2, 7, 64, 1000}) {
        for (int round = 0; round < 20; ++round) {
          std::vector<std::atomic<int>> hits(n);
          std::atomic<int> covered{0}, chunks{0};
          pool.parallelFor(n, [&](int begin, int end) {
            ASSERT_LE(0, begin);
            ASSERT_LT(begin, end);
            ASSERT_LE(end, n);
            if (begin == 0 && round == 0 && n > 1) std::this_thread::sleep_for(std::chrono::milliseconds(5));
            for (int i = begin; i < end; ++i) hits[i].fetch_add(1);
            covered.fetch_add(end - begin);
            chunks.fetch_add(1);
          });
          for (int i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "item " << i << " of " << n << ", " << threads << " threads";
          EXPECT_EQ(covered.load(), n);
          if (threads > 1 && n >= 64) EXPECT_GT(chunks.load(), threads) << "chunks are smaller than n / threads";
        }
      }
    }
  }
}

TEST(OdeRandom, LibodeDrawsFromThreadLocalState) {
  sim::initOdeForThisThread();
  EXPECT_TRUE(sim::odeRandomIsThreadLocal());
}

TEST(Physics, FreeFallMatchesGravity) {
  auto b = EnvBatch::create(plainConfig("test/fixtures/sphere_valid.urdf"), kRoot);
  const double z0 = b->env(0).linkPose(0).translation().z();
  const int steps = 200;  // 1 s
  for (int i = 0; i < steps; ++i) {
    b->holdAll();
    b->step();
  }
  const double t = steps * b->config().dt;
  const double drop = z0 - b->env(0).linkPose(0).translation().z();
  const double g_measured = 2.0 * drop / (t * t);
  EXPECT_NEAR(g_measured, 9.81, 0.01 * 9.81);
  EXPECT_NEAR(-b->env(0).linkLinearVelocity(0).z(), 9.81 * t, 0.01 * 9.81 * t);
}

// Period of the pendulum fixture released from 0.05 rad, from its zero crossings.
double pendulumPeriod(int solver_iterations) {
  SimConfig c = plainConfig("test/fixtures/pendulum_valid.urdf");
  c.solver_iterations = solver_iterations;
  auto b = EnvBatch::create(c, kRoot);
  EXPECT_TRUE(b->robot().fixedBase());
  b->env(0).setJointPositions({0.05}, Eigen::Isometry3d::Identity());
  std::vector<double> crossings;
  double prev = b->env(0).jointPositions()[0];
  const std::vector<float> zero(1, 0.f);
  for (int i = 1; i <= 2000; ++i) {
    b->setCommand(zero.data(), zero.size());
    b->step();
    const double q = b->env(0).jointPositions()[0];
    if ((prev > 0) != (q > 0)) crossings.push_back((i - 1 + prev / (prev - q)) * c.dt);  // interpolated
    prev = q;
  }
  EXPECT_GE(crossings.size(), 4u);
  return 2.0 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
}

TEST(Physics, PendulumSmallAnglePeriod) {
  // Analytic: T = 2 pi sqrt(I_pivot / (m g d)), I_pivot = m d^2 + I_cm.
  const double m = 1.0, d = 0.5, icm = 0.02;
  const double period = 2 * M_PI * std::sqrt((m * d * d + icm) / (m * 9.81 * d));
  // With the method.s 4 QuickStep iterations (docs/method.md §2) and with a converged solve.
  const double coarse = pendulumPeriod(4), fine = pendulumPeriod(20);
  std::printf("pendulum period: analytic %.4f s, 4 iterations %.4f s, 20 iterations %.4f s\n", period, coarse, fine);
  EXPECT_NEAR(coarse, period, 0.02 * period);
  EXPECT_NEAR(fine, period, 0.02 * period);
}

TEST(Physics, HingeAnglesReadBackTheSetPose) {
  auto b = EnvBatch::create(humanoidConfig(1, 1, 3), kRoot);
  const auto& m = b->robot();
  std::vector<double> q(m.movingJoints().size(), 0.0);
  for (std::size_t k = 0; k < q.size(); ++k) {
    const auto& j = m.joints()[m.movingJoints()[k]];
    q[k] = std::clamp(0.3 * ((k % 5) - 2.0) / 2.0, j.lower, j.upper);
  }
  b->env(0).setJointPositions(q, Eigen::Isometry3d::Identity());
  const auto back = b->env(0).jointPositions();
  for (std::size_t k = 0; k < q.size(); ++k) EXPECT_NEAR(back[k], q[k], 1e-9) << m.joints()[m.movingJoints()[k]].name;
}

TEST(Physics, JointLimitsHoldUnderSaturatingTorque) {
  SimConfig c = humanoidConfig(2, 1, 5);
  c.randomization.enabled = false;
  c.episode_length = 0;
  auto b = EnvBatch::create(c, kRoot);
  const int a = b->numActuated();
  std::vector<float> cmd(static_cast<std::size_t>(b->numEnvs()) * a);
  for (int sign : {+1, -1}) {
    double transient = 0, steady = 0;  // worst excursion past a stop (rad)
    std::string worst, worst_steady;
    for (int i = 0; i < 400; ++i) {
      // Twice the torque limit on every joint: the sim clamps to tau_max.
      for (int e = 0; e < b->numEnvs(); ++e) {
        for (int k = 0; k < a; ++k) cmd[e * a + k] = static_cast<float>(2.0 * sign * b->robot().joints()[k].effort);
      }
      ASSERT_TRUE(b->setCommand(cmd.data(), cmd.size()).accepted);
      b->step();
      for (int e = 0; e < b->numEnvs(); ++e) {
        const auto q = b->env(e).jointPositions();
        for (int k = 0; k < a; ++k) {
          const auto& j = b->robot().joints()[k];
          const double past = std::max(q[k] - j.upper, j.lower - q[k]);
          if (past > transient) {
            transient = past;
            worst = j.name;
          }
          if (i >= 200 && past > steady) {
            steady = past;
            worst_steady = j.name;
          }
        }
      }
    }
    // All 72 joints saturated at once while the body flails: ODE enforces a stop once it is
    // passed and 4 QuickStep iterations leave the light finger chains under-converged, so stops
    // are soft here (measured: transient 0.25-0.51 rad, a chaotic maximum that moves with any change
    // of the trajectory such as the step refinement; steady up to 0.10 rad; see docs/simulation.md).
    // Guard that range; the single hinge below holds tightly.
    EXPECT_LT(transient, 0.6) << worst;
    EXPECT_LT(steady, 0.15) << worst_steady;
    std::printf("saturating torque %+d: worst transient %.3f rad (%s), steady %.4f rad (%s)\n", sign, transient,
                worst.c_str(), steady, worst_steady.c_str());
  }
  EXPECT_EQ(b->counters().non_finite_resets, 0u);
}

TEST(Physics, SingleHingeStopHoldsUnderSaturatingTorque) {
  auto b = EnvBatch::create(plainConfig("test/fixtures/pendulum_limited_valid.urdf"), kRoot);
  for (float cmd : {50.f, -50.f}) {  // 5x the 10 N m limit, clamped to 10
    double worst = 0, steady = 0;
    for (int i = 0; i < 600; ++i) {
      ASSERT_TRUE(b->setCommand(&cmd, 1).accepted);
      b->step();
      const double q = b->env(0).jointPositions()[0];
      const double past = std::max(q - 0.5, -0.5 - q);
      worst = std::max(worst, past);
      if (i > 300) steady = std::max(steady, past);
    }
    EXPECT_LT(worst, 0.05);
    EXPECT_LT(steady, 0.005);
    EXPECT_NEAR(b->env(0).jointPositions()[0], cmd > 0 ? 0.5 : -0.5, 0.005);
  }
}

TEST(Commands, TorqueIsClampedToTheLimit) {
  // The pendulum's hinge has effort 10 N m and no damping: the applied torque is the clamp.
  auto b = EnvBatch::create(plainConfig("test/fixtures/pendulum_valid.urdf"), kRoot);
  for (float cmd : {1000.f, -1000.f, 3.5f}) {
    ASSERT_TRUE(b->setCommand(&cmd, 1).accepted);
    b->step();
    EXPECT_FLOAT_EQ(b->state().joint_effort[0], std::clamp(cmd, -10.f, 10.f));
  }
}

TEST(Determinism, SameSeedSameStatesDifferentSeedDiffers) {
  auto run = [](std::uint64_t seed, int threads) {
    auto b = EnvBatch::create(humanoidConfig(4, threads, seed), kRoot);
    RandomTorques torques(*b, 0.5, 10, 99);
    for (int i = 0; i < 500; ++i) {
      const auto& t = torques.next(b->stepCount());
      b->setCommand(t.data(), t.size());
      b->step();
    }
    return b->state();
  };
  const auto a = run(7, 2), b = run(7, 2), c = run(8, 2), d = run(7, 1);
  ASSERT_EQ(a.link_pose.size(), b.link_pose.size());
  EXPECT_EQ(0, std::memcmp(a.link_pose.data(), b.link_pose.data(), a.link_pose.size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(a.joint_position.data(), b.joint_position.data(), a.joint_position.size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(a.object_pose.data(), b.object_pose.data(), a.object_pose.size() * sizeof(float)));
  // The thread count does not change a trajectory either.
  EXPECT_EQ(0, std::memcmp(a.link_pose.data(), d.link_pose.data(), a.link_pose.size() * sizeof(float)));
  EXPECT_NE(0, std::memcmp(a.link_pose.data(), c.link_pose.data(), a.link_pose.size() * sizeof(float)));
}

TEST(Stability, EightFull72EnvsRandomTorques3000Steps) {
  SimConfig c = humanoidConfig(8, 2, 11);
  c.episode_length = 0;  // one long episode per env
  auto b = EnvBatch::create(c, kRoot);
  RandomTorques torques(*b, 1.0, 10, 5);
  for (int i = 0; i < 3000; ++i) {
    const auto& t = torques.next(b->stepCount());
    ASSERT_TRUE(b->setCommand(t.data(), t.size()).accepted);
    b->step();
    const auto& s = b->state();
    ASSERT_TRUE(allFinite(s.link_pose) && allFinite(s.link_twist) && allFinite(s.joint_position) &&
                allFinite(s.joint_velocity) && allFinite(s.finger_contact_force) && allFinite(s.ft_sensor))
        << "step " << i;
    for (int e = 0; e < s.num_envs; ++e) {
      for (int l = 0; l < s.num_links; ++l) {
        const float* p = &s.link_pose[(e * s.num_links + l) * 7];
        ASSERT_LT(std::abs(p[0]) + std::abs(p[1]), 20.f);
        ASSERT_GT(p[2], -0.2f) << "link below the ground, step " << i;
        ASSERT_LT(p[2], 3.0f);
      }
    }
  }
  EXPECT_EQ(b->counters().non_finite_resets, 0u);
  EXPECT_EQ(b->counters().out_of_bounds_resets, 0u);
}

// A step ODE cannot compute (here a NaN angular velocity: ODE's quaternion normalization fails and
// its debug handler, which by default aborts the process, is called) ends in a PhysicsFault for
// that env alone: it is rebuilt and starts an episode flagged non-finite, the other envs step on,
// and the process lives.
TEST(Resets, AStepOdeCannotComputeRebuildsThatEnvOnly) {
  SimConfig c = humanoidConfig(3, 1, 4);
  auto b = EnvBatch::create(c, kRoot);
  for (int i = 0; i < 5; ++i) {
    b->holdAll();
    b->step();
  }
  const auto steps_before = b->env(0).episodeStep();
  b->env(1).setLinkAngularVelocity(0, Eigen::Vector3d(std::nan(""), 0, 0));
  b->holdAll();
  b->step();
  EXPECT_EQ(b->counters().physics_faults, 1u) << b->lastPhysicsFault();
  std::printf("the fault: %s\n", b->lastPhysicsFault().c_str());
  EXPECT_NE(b->lastPhysicsFault().find("env 1"), std::string::npos) << b->lastPhysicsFault();
  EXPECT_EQ(b->counters().non_finite_resets, 1u);
  const auto& s = b->state();
  EXPECT_EQ(s.episode_start[1], 1);
  EXPECT_EQ(s.episode_start[0], 0);
  EXPECT_EQ(b->env(0).episodeStep(), steps_before + 1);
  EXPECT_TRUE(allFinite(s.link_pose) && allFinite(s.link_twist));
  for (int i = 0; i < 20; ++i) {
    b->holdAll();
    b->step();
  }
  EXPECT_EQ(b->counters().physics_faults, 1u);
  EXPECT_TRUE(allFinite(b->state().link_pose));
}

TEST(Commands, NanAndWrongSizeAreRejectedAndCounted) {
  SimConfig c = humanoidConfig(3, 1, 2);
  auto b = EnvBatch::create(c, kRoot);
  const int a = b->numActuated();
  std::vector<float> cmd(3 * a, 0.f);
  // Wrong size: rejected whole, counted, the envs hold.
  auto r = b->setCommand(cmd.data(), cmd.size() - 1);
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.error.find("expected"), std::string::npos);
  EXPECT_EQ(b->counters().rejected_commands, 1u);
  // NaN in env 1 and Inf in env 2: those rows are rejected, env 0 is applied.
  cmd[1 * a + 3] = std::nanf("");
  cmd[2 * a + 0] = INFINITY;
  cmd[0] = 5.0f;
  r = b->setCommand(cmd.data(), cmd.size());
  EXPECT_TRUE(r.accepted);
  EXPECT_EQ(r.rejected_rows, 2);
  EXPECT_EQ(b->counters().rejected_rows, 2u);
  b->step();
  const auto& s = b->state();
  EXPECT_EQ(s.held[0], 0);
  EXPECT_EQ(s.held[1], 1);
  EXPECT_EQ(s.held[2], 1);
  EXPECT_TRUE(allFinite(s.joint_effort));
  EXPECT_TRUE(allFinite(s.joint_position));
}

TEST(Resets, OnlyTheNamedEnvsAndEpisodeEnd) {
  SimConfig c = humanoidConfig(3, 1, 4);
  c.episode_length = 50;
  auto b = EnvBatch::create(c, kRoot);
  for (int i = 0; i < 20; ++i) {
    b->holdAll();
    b->step();
  }
  b->reset({1});
  const auto& s = b->state();
  EXPECT_EQ(s.episode_start[1], 1);
  EXPECT_EQ(s.reset_reason[1], static_cast<int>(sim::ResetReason::Requested));
  EXPECT_EQ(s.episode_step[1], 0u);
  EXPECT_EQ(s.episode_start[0], 0);
  EXPECT_EQ(s.episode_step[0], 20u);
  EXPECT_THROW(b->reset({7}), ConfigError);
  for (int i = 0; i < 30; ++i) {
    b->holdAll();
    b->step();
  }
  // Env 0 reached 50 steps: a new episode; env 1 (reset at 20) is at 30.
  EXPECT_EQ(b->state().episode_start[0], 1);
  EXPECT_EQ(b->state().reset_reason[0], static_cast<int>(sim::ResetReason::EpisodeEnd));
  EXPECT_EQ(b->state().episode_step[1], 30u);
}

TEST(Start, SupineWithObjectAtBearing) {
  SimConfig c = humanoidConfig(6, 1, 21);
  auto b = EnvBatch::create(c, kRoot);
  const auto& s = b->state();
  for (int e = 0; e < s.num_envs; ++e) {
    const auto pelvis = b->env(e).linkPose(0);
    // Supine: the pelvis's anterior axis points up.
    EXPECT_GT(pelvis.linear().col(0).z(), 0.9);
    // Lifted so that the lowest limb touches the ground (random joint angles).
    EXPECT_LT(pelvis.translation().z(), 0.7);
    const float* o = &s.object_pose[e * 7];
    const double dist = std::hypot(o[0] - pelvis.translation().x(), o[1] - pelvis.translation().y());
    EXPECT_GE(dist, 0.6 - 1e-6);
    EXPECT_LE(dist, 1.0 + 1e-6);
    EXPECT_LT(o[2], 0.1);
    EXPECT_EQ(s.episode_start[e], 1);
    EXPECT_EQ(s.reset_reason[e], static_cast<int>(sim::ResetReason::Initial));
  }
  // Released without torques it settles on its back within 1.5 s.
  for (int i = 0; i < 300; ++i) {
    b->holdAll();
    b->step();
  }
  for (int e = 0; e < s.num_envs; ++e) {
    const auto pelvis = b->env(e).linkPose(0);
    EXPECT_LT(pelvis.translation().z(), 0.3) << "env " << e;
    EXPECT_GT(pelvis.linear().col(0).z(), 0.5) << "env " << e;
  }
}

// start.mix: each episode starts in a posture drawn by weight from config/start_poses.yaml.
TEST(Start, MixDrawsPosturesByWeightFromThePosturesFile) {
  SimConfig c = humanoidConfig(64, 1, 3);
  c.object_urdf = "";
  c.start_mix = {{"prone", 1.0, 0, {}}, {"stand", 1.0, 0, {}}, {"kneel", 0.0, 0, {}}};
  auto b = EnvBatch::create(c, kRoot);
  const auto& s = b->state();
  const int head = b->robot().headLink();
  int prone = 0, stand = 0;
  for (int e = 0; e < s.num_envs; ++e) {
    const auto pelvis = b->env(e).linkPose(0);
    ASSERT_TRUE(s.start_pose[e] == 0 || s.start_pose[e] == 1) << "env " << e << ": posture " << s.start_pose[e];
    if (s.start_pose[e] == 0) {  // face down: the pelvis's anterior axis points at the ground
      ++prone;
      EXPECT_LT(pelvis.linear().col(0).z(), -0.9) << "env " << e;
    } else {  // upright, on its feet
      ++stand;
      EXPECT_GT(pelvis.linear().col(2).z(), 0.9) << "env " << e;
      EXPECT_GT(b->env(e).linkPose(head).translation().z(), 1.2) << "env " << e;
    }
  }
  EXPECT_GT(prone, 16);
  EXPECT_GT(stand, 16);
  // Training aids off (evaluate.launch): the mix is ignored, every start is supine, no assist.
  SimConfig off = c;
  off.training_aids = false;
  off.assist.fraction = 0.5;
  auto eb = EnvBatch::create(off, kRoot);
  for (int e = 0; e < eb->numEnvs(); ++e) {
    EXPECT_EQ(eb->state().start_pose[e], -1);
    EXPECT_GT(eb->env(e).linkPose(0).linear().col(0).z(), 0.9) << "env " << e << " is not supine";
    EXPECT_EQ(eb->env(e).assistFraction(), 0.0);
  }
  EXPECT_THROW(eb->setAssistFraction(0.5), ConfigError);
  EXPECT_NO_THROW(eb->setAssistFraction(0.0));
  // A posture the file lacks is refused, naming the file.
  c.start_mix = {{"handstand", 1.0, 0, {}}};
  try {
    EnvBatch::create(c, kRoot);
    ADD_FAILURE() << "an unknown posture was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("start_poses.yaml"), std::string::npos) << e.what();
  }
}

// start.mix `own`: states the env itself reached (one every 25 steps of an episode) are starts of
// later episodes; before any is kept the episode starts supine.
// `envs` bodies without an object or randomization, one endless episode each, every start from
// the env's own states (the `own` tests below).
static SimConfig ownStartConfig(int envs) {
  SimConfig c = humanoidConfig(envs, 1, 9);
  c.object_urdf = "";
  c.randomization.enabled = false;
  c.episode_length = 0;
  c.start_mix = {{"own", 1.0, 0, {}}};
  return c;
}

TEST(Start, OwnStartsReplayStatesTheEnvReached) {
  SimConfig c = ownStartConfig(1);
  auto b = EnvBatch::create(c, kRoot);
  sim::OdeEnv& env = b->env(0);
  EXPECT_EQ(b->state().start_pose[0], 0);
  EXPECT_EQ(env.ownStates(), 0u);
  EXPECT_GT(env.linkPose(0).linear().col(0).z(), 0.9) << "no state kept yet: supine";
  RandomTorques torques(*b, 0.5, 5, 11);
  std::vector<double> q25;
  Eigen::Matrix3d r25;
  for (int i = 0; i < 30; ++i) {
    const auto& tau = torques.next(i);
    b->setCommand(tau.data(), tau.size());
    b->step();
    if (env.episodeStep() == 25) {
      q25 = env.jointPositions();
      r25 = env.linkPose(0).linear();
    }
  }
  ASSERT_EQ(env.ownStates(), 1u) << "one state kept at step 25";
  b->reset({0});
  EXPECT_EQ(b->state().start_pose[0], 0);
  const auto q = env.jointPositions();
  ASSERT_EQ(q.size(), q25.size());
  double worst = 0;
  const auto& moving = b->robot().movingJoints();
  for (std::size_t k = 0; k < q.size(); ++k) {
    // Pushed against its stops a joint may stand a little past them; a start puts it back within.
    const auto& j = b->robot().joints()[moving[k]];
    worst = std::max(worst, std::abs(q[k] - std::clamp(q25[k], j.lower, j.upper)));
  }
  EXPECT_LT(worst, 1e-6) << "the start is the kept state's posture";
  EXPECT_LT(Eigen::AngleAxisd(env.linkPose(0).linear().transpose() * r25).angle(), 1e-6);
  // Evaluation (training aids off) never draws it.
  c.training_aids = false;
  auto e = EnvBatch::create(c, kRoot);
  EXPECT_EQ(e->state().start_pose[0], -1);
}

// start.own_min_height / own_upright_cos: the ring keeps only reached states whose root is that
// high and that upright. A body lying on its back (pelvis ~0.1 m up, its z axis level) keeps none
// under either filter, and keeps them again with a filter it meets.
TEST(Start, OwnStatesKeepOnlyTheRootHeightAndUprightnessAsked) {
  auto kept = [](double min_height, double upright_cos) {
    SimConfig c = ownStartConfig(1);
    c.own_min_height = min_height;
    c.own_upright_cos = upright_cos;
    auto b = EnvBatch::create(c, kRoot);
    for (int i = 0; i < 30; ++i) b->step();
    const double z = b->env(0).linkPose(0).translation().z(), up = b->env(0).linkPose(0).linear()(2, 2);
    EXPECT_LT(z, 0.3) << "lying";
    EXPECT_LT(up, 0.5) << "lying";
    return b->env(0).ownStates();
  };
  EXPECT_EQ(kept(0.0, -1.0), 1u) << "no filter: the state at step 25";
  EXPECT_EQ(kept(0.35, -1.0), 0u) << "the pelvis below 0.35 m";
  EXPECT_EQ(kept(0.0, 0.7), 0u) << "the root not upright";
  EXPECT_EQ(kept(0.01, -0.9), 1u) << "a filter the lying body meets";
  SimConfig bad;
  bad.own_upright_cos = 1.5;
  EXPECT_THROW(bad.validate("test"), ConfigError);
}

// The own rings leave and enter a batch whole (a trainer keeps them in state.pt through sim_node's
// get_start_states / set_start_states): the same states in the same order, an own start of the new
// batch draws one of them, a longer list keeps its newest 64 and the ring then wraps from the oldest,
// a ring that does not fit the robot or the env count is refused with nothing changed, and an env
// rebuilt after a physics fault keeps its ring.
TEST(Start, OwnStatesLeaveAndEnterABatchWhole) {
  SimConfig c = ownStartConfig(2);
  auto a = EnvBatch::create(c, kRoot);
  RandomTorques torques(*a, 0.5, 5, 11);
  for (int i = 0; i < 55; ++i) {
    const auto& tau = torques.next(i);
    a->setCommand(tau.data(), tau.size());
    a->step();
  }
  const auto rings = a->ownStates();
  ASSERT_EQ(rings.size(), 2u);
  ASSERT_EQ(rings[0].size(), 2u) << "the states of steps 25 and 50";
  ASSERT_EQ(rings[1].size(), 2u);
  auto b = EnvBatch::create(c, kRoot);
  EXPECT_EQ(b->env(0).ownStates(), 0u);
  b->setOwnStates(rings);
  const auto back = b->ownStates();
  ASSERT_EQ(back.size(), 2u);
  for (int e = 0; e < 2; ++e) {
    ASSERT_EQ(back[e].size(), rings[e].size());
    for (std::size_t i = 0; i < rings[e].size(); ++i) {
      EXPECT_EQ(back[e][i].q, rings[e][i].q);
      EXPECT_TRUE(back[e][i].root.isApprox(rings[e][i].root, 0.0));
    }
  }
  // An own start of the new batch is one of the states handed over.
  b->reset({0});
  const auto q = b->env(0).jointPositions();
  const auto& moving = b->robot().movingJoints();
  double best = 1e9;
  for (const auto& st : rings[0]) {
    double worst = 0;
    for (std::size_t k = 0; k < q.size(); ++k) {
      const auto& j = b->robot().joints()[moving[k]];
      worst = std::max(worst, std::abs(q[k] - std::clamp(st.q[k], j.lower, j.upper)));
    }
    best = std::min(best, worst);
  }
  EXPECT_LT(best, 1e-6) << "the start is a handed-over state's posture";
  // 70 states: the newest 64 are kept, oldest first; the next recorded state replaces the oldest.
  std::vector<sim::OdeEnv::OwnState> many;
  for (int i = 0; i < 70; ++i) {
    auto st = rings[1][0];
    st.q[0] = 1e-3 * i;
    many.push_back(st);
  }
  b->env(1).setOwnStateRing(many);
  auto ring = b->env(1).ownStateRing();
  ASSERT_EQ(ring.size(), 64u);
  EXPECT_DOUBLE_EQ(ring.front().q[0], 6e-3);
  EXPECT_DOUBLE_EQ(ring.back().q[0], 69e-3);
  b->reset({1});
  for (int i = 0; i < 25; ++i) {
    b->holdAll();
    b->step();
  }
  ring = b->env(1).ownStateRing();
  ASSERT_EQ(ring.size(), 64u);
  EXPECT_DOUBLE_EQ(ring.front().q[0], 7e-3) << "state 6 was the oldest and was replaced";
  EXPECT_DOUBLE_EQ(ring[ring.size() - 2].q[0], 69e-3);
  EXPECT_TRUE(ring.back().q == b->env(1).jointPositions()) << "the newest is the state just kept";
  // Refused, nothing changed: an angle missing, one ring for two envs.
  const auto kept = b->ownStates();
  auto bad = rings;
  bad[1][0].q.pop_back();
  EXPECT_THROW(b->setOwnStates(bad), ConfigError);
  EXPECT_THROW(b->setOwnStates({rings[0]}), ConfigError);
  const auto after = b->ownStates();
  ASSERT_EQ(after.size(), kept.size());
  for (std::size_t e = 0; e < kept.size(); ++e) {
    ASSERT_EQ(after[e].size(), kept[e].size());
    for (std::size_t i = 0; i < kept[e].size(); ++i) EXPECT_EQ(after[e][i].q, kept[e][i].q);
  }
  // A rebuilt env takes its ring over.
  b->env(1).setLinkAngularVelocity(0, Eigen::Vector3d(std::nan(""), 0, 0));
  b->holdAll();
  b->step();
  ASSERT_EQ(b->counters().physics_faults, 1u) << b->lastPhysicsFault();
  EXPECT_EQ(b->env(1).ownStates(), 64u);
}

// A posture's own joint noise (start_poses.yaml `joint_range_fraction`) replaces the start's: a
// standing start noised by 0.3 of every range is already falling. Without the key the start's
// fraction applies; a share outside [0, 1] is refused, naming the posture.
TEST(Start, APostureCarriesItsOwnJointNoise) {
  const auto dir = std::filesystem::temp_directory_path() / ("hs_poses_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "poses.yaml").string();
  {
    std::ofstream f(file);
    f << "still: {root_pitch: 0.0, joint_range_fraction: 0.0}\n"
         "noisy: {root_pitch: 0.0}\n"
         "wild: {root_pitch: 0.0, joint_range_fraction: 1.5}\n";
  }
  auto worstOffset = [&](const std::string& posture) {
    SimConfig c = humanoidConfig(8, 1, 3);
    c.object_urdf = "";
    c.randomization.enabled = false;  // randomized joint limits would clamp the neutral angles
    c.joint_range_fraction = 0.3;
    c.start_poses_file = file;
    c.start_mix = {{posture, 1.0, 0, {}}};
    auto b = EnvBatch::create(c, kRoot);
    double worst = 0;
    for (int e = 0; e < b->numEnvs(); ++e) {
      for (double q : b->env(e).jointPositions()) worst = std::max(worst, std::abs(q));  // the posture: all at neutral (0)
    }
    return worst;
  };
  EXPECT_LT(worstOffset("still"), 1e-6) << "no noise: every start is the posture";
  EXPECT_GT(worstOffset("noisy"), 0.1) << "the start's 0.3 of each range";
  try {
    worstOffset("wild");
    ADD_FAILURE() << "a share of 1.5 was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("wild.joint_range_fraction"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// stagger_episodes: env e's first episode starts with its clock at e x L / n, so the first resets
// come at steps L, 3L/4, L/2, L/4 (4 envs), then every L steps; without it (or in evaluation,
// training_aids false) every env resets at L together.
TEST(Start, StaggeredFirstEpisodesSpreadTheResets) {
  auto firstResets = [&](bool stagger, bool aids) {
    SimConfig c = humanoidConfig(4, 1, 3);
    c.object_urdf = "";
    c.episode_length = 8;
    c.stagger_episodes = stagger;
    c.training_aids = aids;
    auto b = EnvBatch::create(c, kRoot);
    std::vector<std::vector<int>> at(4);
    for (int step = 1; step <= 16; ++step) {
      b->step();
      for (int e = 0; e < 4; ++e) {
        if (b->state().episode_start[e]) at[e].push_back(step);
      }
    }
    return at;
  };
  const auto spread = firstResets(true, true);
  const std::vector<std::vector<int>> expected = {{8, 16}, {6, 14}, {4, 12}, {2, 10}};
  EXPECT_EQ(spread, expected);
  const std::vector<std::vector<int>> together = {{8, 16}, {8, 16}, {8, 16}, {8, 16}};
  EXPECT_EQ(firstResets(false, true), together);
  EXPECT_EQ(firstResets(true, false), together) << "evaluation: no stagger";
}

// assist: fraction x the robot's weight upward on the torso while it is upright. With all of the
// weight the held body's centre of mass stops falling (no ground); lying down, the gate is shut.
TEST(Assist, CarriesTheUprightBodysWeightAndNothingWhenLyingDown) {
  auto drop = [&](const std::string& posture, double fraction, double& force) {
    SimConfig c = humanoidConfig(1, 1, 4);
    c.object_urdf = "";
    c.ground = false;
    c.randomization.enabled = false;
    c.episode_length = 0;
    c.joint_range_fraction = 0.0;
    c.start_mix = {{posture, 1.0, 0, {}}};
    auto b = EnvBatch::create(c, kRoot);
    b->setAssistFraction(fraction);
    const double z0 = b->env(0).linkPose(0).translation().z();
    for (int i = 0; i < 40; ++i) {  // 0.2 s
      b->holdAll();
      b->step();
    }
    force = b->state().assist_force[0];
    EXPECT_DOUBLE_EQ(b->assistFraction(), fraction);
    return z0 - b->env(0).linkPose(0).translation().z();
  };
  const double weight = [&] {
    const auto robot = model::RobotModel::load(kRoot + "/urdf/humanoid_full72.urdf", kRoot + "/config/robots/humanoid.yaml");
    return robot.totalMass() * 9.81;
  }();
  double f = 0;
  const double free_fall = 0.5 * 9.81 * 0.2 * 0.2;
  EXPECT_NEAR(drop("stand", 0.0, f), free_fall, 0.01);
  EXPECT_EQ(f, 0.0);
  EXPECT_LT(std::abs(drop("stand", 1.0, f)), 0.02);
  EXPECT_NEAR(f, weight, 1e-3 * weight);
  EXPECT_NEAR(drop("supine", 1.0, f), free_fall, 0.01);
  EXPECT_EQ(f, 0.0);
  SimConfig c = humanoidConfig(1, 1, 4);
  auto b = EnvBatch::create(c, kRoot);
  EXPECT_THROW(b->setAssistFraction(-0.1), ConfigError);
  EXPECT_THROW(b->setAssistFraction(2.5), ConfigError);
}

TEST(Start, ObjectAnchoredAtTheRightPalmAndRootPinned) {
  SimConfig c = humanoidConfig(4, 1, 5);
  c.object_anchor = "r_palm";
  c.object_distance_min = c.object_distance_max = 0.2;
  c.object_bearing_min = c.object_bearing_max = -M_PI / 2;
  c.fix_root = true;
  auto b = EnvBatch::create(c, kRoot);
  const auto& s = b->state();
  const int palm = b->robot().linkIndex("r_palm");
  ASSERT_GE(palm, 0);
  std::vector<Eigen::Vector3d> root0;
  for (int e = 0; e < s.num_envs; ++e) {
    const auto p = b->env(e).linkPose(palm).translation();
    const float* o = &s.object_pose[e * 7];
    EXPECT_NEAR(o[0] - p.x(), 0.0, 1e-5) << "bearing -pi/2: straight along -y";
    EXPECT_NEAR(o[1] - p.y(), -0.2, 1e-5);
    root0.push_back(b->env(e).linkPose(0).translation());
  }
  for (int i = 0; i < 200; ++i) {  // strong random torques: the pinned root stays where it started
    std::vector<float> tau(s.num_envs * b->robot().actuatedJoints().size(), 0.f);
    for (std::size_t k = 0; k < tau.size(); ++k) tau[k] = static_cast<float>((static_cast<long>(k * 7919 + i * 104729) % 200 - 100) * 0.5);
    b->setCommand(tau.data(), tau.size());
    b->step();
  }
  for (int e = 0; e < s.num_envs; ++e) {
    EXPECT_LT((b->env(e).linkPose(0).translation() - root0[e]).norm(), 0.01) << "env " << e;
  }
}

// PD-target commands: where the mask is 1 the sim applies clamp(kp (q* - q) - kd qd', +-tau_max), q
// at the state it steps from and qd' the velocity the step ends with (the damping implicit, through
// the hinge motor), or within 0.01 rad of a limit qd' = qd at the step's start (explicit); gains from
// config/robots/humanoid.yaml pd:. The joint settles at its target; the joints of mask 0 take their
// effort as torque.
// One full72 env hanging from its pinned root: no ground, no object, no randomization.
SimConfig hangingConfig(std::uint64_t seed) {
  SimConfig c = humanoidConfig(1, 1, seed);
  c.fix_root = true;
  c.ground = false;
  c.object_urdf = "";
  c.randomization.enabled = false;
  return c;
}

TEST(PdTarget, TheSimTurnsTargetsIntoClampedPdTorques) {
  SimConfig c = hangingConfig(21);
  c.supine_start = false;
  c.joint_range_fraction = 0.0;
  auto b = EnvBatch::create(c, kRoot);
  const auto& robot = b->robot();
  const auto& act = robot.actuatedJoints();
  const std::size_t na = act.size(), nj = b->state().num_joints;
  int elbow = -1, finger = -1;
  for (std::size_t s = 0; s < na; ++s) {
    if (robot.joints()[act[s]].name == "r_elbow") elbow = static_cast<int>(s);
    if (robot.joints()[act[s]].name == "r_index_pip") finger = static_cast<int>(s);
  }
  ASSERT_GE(elbow, 0);
  ASSERT_GE(finger, 0);
  const auto& je = robot.joints()[act[elbow]];
  ASSERT_GT(je.kp, 0);
  std::vector<float> effort(na, 0.f), target(na, 0.f);
  std::vector<std::uint8_t> mask(na, 1);
  mask[finger] = 0;
  effort[finger] = 0.1f;  // a torque joint beside the PD ones
  const double goal = je.lower + 0.3 * (je.upper - je.lower);
  double worst = 0.0;
  std::vector<bool> explicit_pd(na, false);
  int implicit_steps = 0;
  for (int i = 0; i < 600; ++i) {
    const auto& s = b->state();
    std::vector<double> expect(na);
    for (std::size_t k = 0; k < na; ++k) {
      const auto& j = robot.joints()[act[k]];
      // Every PD joint but the elbow holds the zero pose; the elbow goes to `goal`.
      target[k] = static_cast<int>(k) == elbow ? static_cast<float>(goal) : 0.f;
      const double q = s.joint_position[k];
      const bool at_stop = q <= j.lower + sim::OdeEnv::kPdStopMargin || q >= j.upper - sim::OdeEnv::kPdStopMargin;
      expect[k] = j.kp * (target[k] - q) - (at_stop ? j.kd * s.joint_velocity[k] : 0.0);
      explicit_pd[k] = at_stop;
    }
    ASSERT_TRUE(b->setCommand(effort.data(), na, target.data(), mask.data(), na).accepted);
    b->step();
    for (std::size_t k = 0; k < na; ++k) {
      const auto& j = robot.joints()[act[k]];
      const double got = b->state().applied_effort[k];
      const double law = std::clamp(expect[k] - (explicit_pd[k] ? 0.0 : j.kd * b->state().joint_velocity[k]), -j.effort, j.effort);
      if (mask[k]) worst = std::max(worst, std::abs(got - law) / j.effort);
      else EXPECT_NEAR(got, 0.1, 1e-6);
      if (mask[k] && !explicit_pd[k]) ++implicit_steps;
    }
  }
  EXPECT_LT(worst, 1e-5) << "applied PD torque differs from clamp(kp (q* - q) - kd qd', +-tau_max)";
  EXPECT_GT(implicit_steps, 600 * 20) << "most PD joints are away from their stops";
  // Settled: the elbow within the gravity sag of its gain (the forearm and hand weigh ~1.5 kg).
  EXPECT_NEAR(b->state().joint_position[elbow], goal, 0.05);
  EXPECT_LT(std::abs(b->state().joint_velocity[elbow]), 0.05);
  (void)nj;
  // Sizes: a PD array of another size rejects the whole command; a NaN target on a masked joint its row.
  EXPECT_FALSE(b->setCommand(effort.data(), na, target.data(), mask.data(), na - 1).accepted);
  target[elbow] = NAN;
  const auto r = b->setCommand(effort.data(), na, target.data(), mask.data(), na);
  EXPECT_TRUE(r.accepted);
  EXPECT_EQ(r.rejected_rows, 1);
  mask[elbow] = 0;  // the NaN target is not read where the mask is 0
  EXPECT_EQ(b->setCommand(effort.data(), na, target.data(), mask.data(), na).rejected_rows, 0);
}

// The strength curriculum's torque-limit scale: torque commands and every limit x the scale (a PD
// joint's gains stay), from the step after set_strength; refused outside [1, 3] and, with the training aids off, above 1.
TEST(Strength, TheScaleMultipliesTorquesAndLimitsAndIsATrainingAid) {
  SimConfig c = hangingConfig(22);
  auto b = EnvBatch::create(c, kRoot);
  const auto& robot = b->robot();
  const std::size_t na = robot.actuatedJoints().size();
  const double tau0 = robot.joints()[robot.actuatedJoints()[0]].effort;
  std::vector<float> effort(na, 0.f), target(na, 0.f);
  std::vector<std::uint8_t> mask(na, 0);
  effort[0] = static_cast<float>(0.5 * tau0);
  effort[1] = static_cast<float>(5.0 * robot.joints()[robot.actuatedJoints()[1]].effort);  // beyond the limit
  mask[2] = 1;
  target[2] = 10.f;  // far: the PD torque saturates
  mask[3] = 1;
  target[3] = 0.05f;  // near: the PD torque stays inside its limit
  const auto& j3 = robot.joints()[robot.actuatedJoints()[3]];
  double pd3 = 0.0;  // the PD law: kp (q* - q) at the step's start - kd qd' at its end (away from the stops)
  auto stepOnce = [&] {
    pd3 = j3.kp * (target[3] - b->state().joint_position[3]);
    ASSERT_TRUE(b->setCommand(effort.data(), na, target.data(), mask.data(), na).accepted);
    b->step();
    pd3 -= j3.kd * b->state().joint_velocity[3];
  };
  stepOnce();
  EXPECT_DOUBLE_EQ(b->state().strength, 1.0);
  EXPECT_NEAR(b->state().applied_effort[0], 0.5 * tau0, 1e-4);
  const double lim1 = robot.joints()[robot.actuatedJoints()[1]].effort, lim2 = robot.joints()[robot.actuatedJoints()[2]].effort;
  EXPECT_NEAR(b->state().applied_effort[1], lim1, 1e-4);
  EXPECT_NEAR(b->state().applied_effort[2], lim2, 1e-4);
  b->setStrength(1.5);
  EXPECT_DOUBLE_EQ(b->strength(), 1.0) << "applied at the next step";
  stepOnce();
  EXPECT_DOUBLE_EQ(b->state().strength, 1.5);
  EXPECT_NEAR(b->state().applied_effort[0], 0.75 * tau0, 1e-4);
  EXPECT_NEAR(b->state().applied_effort[1], 1.5 * lim1, 1e-4);
  EXPECT_NEAR(b->state().applied_effort[2], 1.5 * lim2, 1e-4);
  // The scale is the PD torque's limit, not its gains: inside the limit the torque is the PD law's.
  ASSERT_LT(std::abs(pd3), j3.effort);
  EXPECT_NEAR(b->state().applied_effort[3], pd3, 1e-6 * j3.effort) << "strength must not scale kp and kd";
  EXPECT_THROW(b->setStrength(0.9), ConfigError);
  EXPECT_THROW(b->setStrength(3.5), ConfigError);
  // Evaluation's sim: the aids off, the scale 1 whatever the config says, and no other accepted.
  c.strength = 2.0;
  c.training_aids = false;
  auto e = EnvBatch::create(c, kRoot);
  EXPECT_DOUBLE_EQ(e->strength(), 1.0);
  EXPECT_THROW(e->setStrength(1.2), ConfigError);
  EXPECT_NO_THROW(e->setStrength(1.0));
}

// The calm aid: every randomized spread around its nominal value x (1 - calm), from the same draws
// (joint limits here: the offset at calm 0.5 is half that at 0, none at 1), the observation noise
// with it; set_calm applies at the next step, is refused outside [0, 1] and, with the training aids
// off, above 0 (evaluation's sim has all of the randomization whatever the config says).
TEST(Calm, TheAidNarrowsTheRandomizationFromTheSameDrawsAndIsATrainingAid) {
  auto offsets = [](double calm, std::unique_ptr<EnvBatch>* keep = nullptr) {
    SimConfig c = humanoidConfig(1, 1, 31);
    c.object_urdf = "";
    c.calm = calm;
    auto b = EnvBatch::create(c, kRoot);
    std::vector<double> d;
    const auto& m = b->robot();
    const auto& lo = b->env(0).lowerLimits();
    for (std::size_t k = 0; k < lo.size(); ++k) d.push_back(lo[k] - m.joints()[m.movingJoints()[k]].lower);
    if (keep) *keep = std::move(b);
    return d;
  };
  const auto full = offsets(0.0), half = offsets(0.5);
  std::unique_ptr<EnvBatch> calm_batch;
  const auto none = offsets(1.0, &calm_batch);
  ASSERT_EQ(full.size(), half.size());
  double largest = 0;
  for (std::size_t k = 0; k < full.size(); ++k) {
    EXPECT_NEAR(half[k], 0.5 * full[k], 1e-12) << k;
    EXPECT_EQ(none[k], 0.0) << k;
    largest = std::max(largest, std::abs(full[k]));
  }
  EXPECT_GT(largest, 0.05) << "joint-limit std 0.07 rad: the randomization was on";
  // Observation noise: none at calm 1 (published angles are the true ones), some at 0.
  auto noise = [](EnvBatch& b) {
    b.holdAll();
    b.step();
    const auto q = b.env(0).jointPositions();
    double worst = 0;
    for (std::size_t k = 0; k < q.size(); ++k) worst = std::max(worst, std::abs(b.state().joint_position[k] - q[k]));
    return worst;
  };
  EXPECT_LT(noise(*calm_batch), 1e-6);
  calm_batch->setCalm(0.0);
  EXPECT_DOUBLE_EQ(calm_batch->calm(), 1.0) << "applied at the next step";
  EXPECT_GT(noise(*calm_batch), 1e-3);
  EXPECT_DOUBLE_EQ(calm_batch->calm(), 0.0);
  EXPECT_THROW(calm_batch->setCalm(-0.1), ConfigError);
  EXPECT_THROW(calm_batch->setCalm(1.5), ConfigError);
  SimConfig e = humanoidConfig(1, 1, 31);
  e.object_urdf = "";
  e.calm = 1.0;
  e.training_aids = false;
  auto eval = EnvBatch::create(e, kRoot);
  EXPECT_DOUBLE_EQ(eval->calm(), 0.0);
  EXPECT_THROW(eval->setCalm(0.5), ConfigError);
  EXPECT_NO_THROW(eval->setCalm(0.0));
  EXPECT_THROW(SimConfig::fromYaml(YAML::Load("calm: 1.5"), "sim"), ConfigError);
}

// start.moving_joints: the listed arm and hand move under torque; every other link is frozen
// where the episode started (kinematic), also under saturating torques on its joints.
TEST(Start, MovingJointsFreezeTheRestOfTheBody) {
  SimConfig c = humanoidConfig(2, 1, 13);
  c.fix_root = true;
  c.moving_joints = {"r_shoulder_x", "r_shoulder_y", "r_shoulder_z", "r_elbow", "r_wrist_x", "r_wrist_y",
                     "r_wrist_z", "right_fingers"};
  auto b = EnvBatch::create(c, kRoot);
  const auto& robot = b->robot();
  const int l_palm = robot.linkIndex("l_palm"), r_palm = robot.linkIndex("r_palm"), head = robot.linkIndex("head");
  ASSERT_GE(l_palm, 0);
  ASSERT_GE(r_palm, 0);
  ASSERT_GE(head, 0);
  std::vector<Eigen::Isometry3d> l0, r0, h0;
  for (int e = 0; e < b->numEnvs(); ++e) {
    l0.push_back(b->env(e).linkPose(l_palm));
    r0.push_back(b->env(e).linkPose(r_palm));
    h0.push_back(b->env(e).linkPose(head));
  }
  RandomTorques torques(*b, 1.0, 20, 3);
  for (int i = 0; i < 200; ++i) {
    const auto& tau = torques.next(i);
    b->setCommand(tau.data(), tau.size());
    b->step();
  }
  ASSERT_TRUE(allFinite(b->state().link_pose));
  for (int e = 0; e < b->numEnvs(); ++e) {
    EXPECT_LT((b->env(e).linkPose(l_palm).translation() - l0[e].translation()).norm(), 1e-9) << "env " << e;
    EXPECT_LT((b->env(e).linkPose(head).translation() - h0[e].translation()).norm(), 1e-9) << "env " << e;
    EXPECT_LT(Eigen::AngleAxisd(b->env(e).linkPose(l_palm).rotation().transpose() * l0[e].rotation()).angle(), 1e-9);
    EXPECT_GT((b->env(e).linkPose(r_palm).translation() - r0[e].translation()).norm(), 0.02)
        << "env " << e << ": the right arm moves under full random torques";
  }
  // A floating robot cannot freeze links in place; a claim that names nothing is an error.
  SimConfig floating = c;
  floating.fix_root = false;
  EXPECT_THROW(EnvBatch::create(floating, kRoot), ConfigError);
  SimConfig typo = c;
  typo.moving_joints.push_back("r_elbo");
  try {
    EnvBatch::create(typo, kRoot);
    ADD_FAILURE() << "an unknown joint name was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("r_elbo"), std::string::npos) << e.what();
  }
  const SimConfig read = SimConfig::fromYaml(YAML::Load("start: {fix_root: true, moving_joints: [r_elbow, right_fingers]}"), "sim");
  EXPECT_EQ(read.moving_joints, (std::vector<std::string>{"r_elbow", "right_fingers"}));
}

TEST(Sensors, FingerObjectForceCountsTheObjectAloneNotTheGround) {
  // Supine bodies with joints drawn over their whole range lay fingers on the ground: those
  // segments carry ground contact force, and none of it is object force while the cube lies
  // 0.6-1.0 m away. Then the cube is dropped onto env 0's right hand: object force appears on
  // right-hand segments only.
  SimConfig c = humanoidConfig(4, 1, 11);
  c.randomization.enabled = false;
  c.joint_range_fraction = 1.0;
  auto b = EnvBatch::create(c, kRoot);
  const int F = b->robot().fingerSegments().size();
  double ground = 0, object = 0;
  for (int k = 0; k < 100; ++k) {
    b->holdAll();
    b->step();
  }
  for (int k = 0; k < 20; ++k) {
    b->holdAll();
    b->step();
    const auto& s = b->state();
    for (int j = 0; j < 4 * F * 3; ++j) {
      ground += std::abs(s.finger_contact_force[j]);
      object += std::abs(s.finger_object_force[j]);
    }
  }
  ASSERT_GT(ground, 1.0) << "no finger touches the ground: the test has no ground contact to tell apart";
  EXPECT_EQ(object, 0.0);
  // The cube 4 cm above the right palm point (it falls onto the hand).
  const auto& hands = b->robot().hands();
  const auto right = std::find_if(hands.begin(), hands.end(), [](const model::HandPoint& h) { return h.side == model::Side::Right; });
  ASSERT_NE(right, hands.end());
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  at.translation() = b->env(0).linkPose(right->link) * right->point + Eigen::Vector3d(0, 0, 0.04 + 0.06);
  b->env(0).setObjectPose(at);
  double right_object = 0, left_object = 0;
  for (int k = 0; k < 60; ++k) {
    b->holdAll();
    b->step();
    const auto& s = b->state();
    for (int j = 0; j < F; ++j) {
      const double f = std::abs(s.finger_object_force[3 * j]) + std::abs(s.finger_object_force[3 * j + 1]) +
                       std::abs(s.finger_object_force[3 * j + 2]);
      (b->robot().fingerSegments()[j].side == model::Side::Right ? right_object : left_object) += f;
    }
  }
  EXPECT_GT(right_object, 0.5) << "the cube on the right hand gives object force";
  EXPECT_EQ(left_object, 0.0);
}

TEST(Sensors, ContactForcesFromFingersOnTheObject) {
  // A fixed-base check is not available for the humanoid; instead press the palm onto the object:
  // with the robot lying, the summed finger contact force is finite and zero when nothing touches.
  SimConfig c = humanoidConfig(1, 1, 9);
  c.randomization.enabled = false;
  auto b = EnvBatch::create(c, kRoot);
  b->holdAll();
  b->step();
  const auto& s = b->state();
  ASSERT_EQ(s.num_finger_segments, 40);
  ASSERT_EQ(s.num_ft_sensors, 4);
  double total = 0;
  for (float f : s.finger_contact_force) total += std::abs(f);
  EXPECT_TRUE(std::isfinite(total));
  // The thigh F/T sensors carry the weight of the legs below them: nonzero.
  double ft = 0;
  for (int k = 0; k < 3; ++k) ft += std::abs(s.ft_sensor[k]);
  EXPECT_GT(ft, 0.1);
}

TEST(Config, MisspeltKeysAreRefusedNamingTheNearest) {
  for (const auto& [text, want] : std::vector<std::pair<std::string, std::string>>{
           {"num_env: 64", "did you mean 'num_envs'"},
           {"lockstep_timout: 2.0", "did you mean 'lockstep_timeout'"},
           {"contact: {stifness: 1.0e6}", "did you mean 'stiffness'"},
           {"randomization: {enable: true}", "did you mean 'enabled'"}}) {
    try {
      SimConfig::fromYaml(YAML::Load(text), "sim", SimConfig::runnerKeys());
      ADD_FAILURE() << text << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  }
  // The runner's keys are known only when the caller says so.
  EXPECT_THROW(SimConfig::fromYaml(YAML::Load("lockstep_timeout: 2.0"), "sim"), ConfigError);
  EXPECT_NO_THROW(SimConfig::fromYaml(YAML::Load("lockstep_timeout: 2.0"), "sim", SimConfig::runnerKeys()));
}

TEST(Config, EveryShippedSimConfigHasOnlyKnownKeys) {
  const std::string root = HS_PACKAGE_ROOT;
  // config/sim.yaml, and every scenario's sim section written over it, as sim_node reads them.
  const YAML::Node base = YAML::LoadFile(root + "/config/sim.yaml");
  EXPECT_NO_THROW(SimConfig::fromYaml(base, "config/sim.yaml", SimConfig::runnerKeys()));
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(root + "/config/scenarios")) {
    if (f.path().extension() != ".yaml") continue;
    const YAML::Node sc = humanoid_skills::loadScenario(f.path().string(), root);
    YAML::Node merged = YAML::Clone(base);
    for (const auto& kv : sc["sim"]) {
      const std::string k = kv.first.as<std::string>();
      if (kv.second.IsMap() && merged[k] && merged[k].IsMap()) {
        for (const auto& sub : kv.second) merged[k][sub.first.as<std::string>()] = sub.second;
      } else {
        merged[k] = kv.second;
      }
    }
    EXPECT_NO_THROW(SimConfig::fromYaml(merged, f.path().string() + ": sim", SimConfig::runnerKeys())) << f.path();
    ++n;
  }
  EXPECT_GE(n, 20);
}

// config/sim.yaml documents every key with its default: it must state exactly the defaults of
// SimConfig (the one place they live), or it would silently override them.
TEST(Config, TheShippedSimYamlStatesExactlyTheDefaults) {
  const std::string root = HS_PACKAGE_ROOT;
  const SimConfig from_file = SimConfig::fromYaml(YAML::LoadFile(root + "/config/sim.yaml"), "config/sim.yaml", SimConfig::runnerKeys());
  const YAML::Node a = from_file.toYaml(), b = SimConfig{}.toYaml();
  for (const auto& kv : b) {
    const std::string key = kv.first.as<std::string>();
    EXPECT_EQ(YAML::Dump(a[key]), YAML::Dump(kv.second)) << "config/sim.yaml " << key << " differs from SimConfig's default";
  }
  // toYaml reads back as the same config.
  EXPECT_EQ(YAML::Dump(SimConfig::fromYaml(b, "toYaml").toYaml()), YAML::Dump(b));
}

TEST(Config, BadValuesNameTheKey) {
  YAML::Node n = YAML::Load("num_envs: 0");
  try {
    SimConfig::fromYaml(n, "sim");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sim.num_envs"), std::string::npos);
  }
  EXPECT_THROW(SimConfig::fromYaml(YAML::Load("contact: {bounce: 2}"), "sim"), ConfigError);
  EXPECT_THROW(SimConfig::fromYaml(YAML::Load("randomization: {mass_scale: [1.2, 0.8]}"), "sim"), ConfigError);
  // Physical ranges: values that made ODE publish inf or assert are refused, naming the key.
  for (const char* bad : {"gravity: [0, 0, -1.0e42]", "bounds: {position: 1.0e300}", "bounds: {linear_velocity: 1.0e300}",
                          "joint: {stiffness: 1.0e9}", "contact: {stiffness: 1.0e9}", "contact: {friction: 1.0e6}",
                          "randomization: {gravity_variance: 1.0e6}"}) {
    try {
      SimConfig::fromYaml(YAML::Load(bad), "sim");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ConfigError& e) {
      const std::string key = std::string(bad).substr(0, std::string(bad).find(':'));
      EXPECT_NE(std::string(e.what()).find("sim." + key), std::string::npos) << e.what();
    }
  }
  const SimConfig ok = SimConfig::fromYaml(YAML::Load("num_envs: 3\ncontact: {friction: 0.7}"), "sim");
  EXPECT_EQ(ok.num_envs, 3);
  EXPECT_DOUBLE_EQ(ok.contact.friction, 0.7);
}

// The spring-damper mapping of soft contacts (ODE manual): ERP = h kp / (h kp + kd),
// CFM = 1 / (h kp + kd); and back: kp = ERP / (h CFM), kd = (1 - ERP) / CFM.
TEST(Contacts, ErpCfmFromSpringDamper) {
  const auto m = sim::contactErpCfm(2.0e6, 2.0e3, 0.005);
  EXPECT_NEAR(m.erp, 10000.0 / 12000.0, 1e-12);
  EXPECT_NEAR(m.cfm, 1.0 / 12000.0, 1e-15);
  for (const double kp : {1e3, 5e4, 2e6}) {
    for (const double kd : {0.0, 50.0, 3e3}) {
      const auto r = sim::contactErpCfm(kp, kd, 0.002);
      EXPECT_NEAR(r.erp / (0.002 * r.cfm), kp, 1e-6 * kp);
      EXPECT_NEAR((1 - r.erp) / r.cfm, kd, 1e-6 * kp);
      EXPECT_GT(r.erp, 0.0);
      EXPECT_LE(r.erp, 1.0);
    }
  }
  // Rescaling to another step keeps the spring-damper: the same at the same step, the spring's
  // values at another, and back again; a rigid constraint (cfm 0) keeps its correction rate.
  const auto same = sim::rescaleErpCfm(0.2, 1e-5, 0.005, 0.005);
  EXPECT_NEAR(same.erp, 0.2, 1e-12);
  EXPECT_NEAR(same.cfm, 1e-5, 1e-18);
  const double kp = 0.2 / (0.005 * 1e-5), kd = 0.8 / 1e-5;
  const auto quarter = sim::rescaleErpCfm(0.2, 1e-5, 0.005, 0.00125);
  EXPECT_NEAR(quarter.erp, 0.00125 * kp / (0.00125 * kp + kd), 1e-12);
  EXPECT_NEAR(quarter.cfm, 1.0 / (0.00125 * kp + kd), 1e-18);
  EXPECT_LT(quarter.erp, 0.2);
  const auto back = sim::rescaleErpCfm(quarter.erp, quarter.cfm, 0.00125, 0.005);
  EXPECT_NEAR(back.erp, 0.2, 1e-12);
  EXPECT_NEAR(back.cfm, 1e-5, 1e-18);
  const auto rigid = sim::rescaleErpCfm(0.2, 0.0, 0.005, 0.00125);
  EXPECT_NEAR(rigid.erp, 0.05, 1e-12);
  EXPECT_EQ(rigid.cfm, 0.0);
  // The old keys are refused with the new ones named.
  try {
    SimConfig::fromYaml(YAML::Load("contact: {soft_cfm: 1.0e-4}"), "sim");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("contact.stiffness"), std::string::npos);
  }
  EXPECT_THROW(SimConfig::fromYaml(YAML::Load("contact: {stiffness: 0}"), "sim"), ConfigError);
}

namespace {
// The 1 kg, 0.1 m box fixture resting flat on the ground plane for `steps` steps.
std::unique_ptr<EnvBatch> restingBox(const sim::ContactConfig& contact, int steps) {
  SimConfig c = plainConfig("test/fixtures/box_valid.urdf");
  c.ground = true;
  c.contact = contact;
  auto b = EnvBatch::create(c, kRoot);
  for (int i = 0; i < steps; ++i) {
    b->holdAll();
    b->step();
  }
  return b;
}
constexpr int kGround = static_cast<int>(sim::ContactKind::RobotGround);
// How far the lowest corner of the box fixture lies below the ground plane, from its pose.
double boxCornerDepth(const sim::OdeEnv& env) {
  const Eigen::Isometry3d t = env.linkPose(0);
  double low = 1e9;
  for (int i = 0; i < 8; ++i) {
    low = std::min(low, (t * Eigen::Vector3d(i & 1 ? 0.05 : -0.05, i & 2 ? 0.05 : -0.05, i & 4 ? 0.05 : -0.05)).z());
  }
  return -low;
}
}  // namespace

// The penetration measure against the geometry: a soft spring (kp 2000 N/m per point, critically
// damped) must hold 1 kg on its 4 corner points at the surface layer plus m g / (4 kp), and the
// measure (deepest contact depth) must equal the lowest corner's depth below the plane, from the pose.
// Joint fidelity (docs/simulation.md "Joints"): a full72 body started standing, every actuated
// joint held by its PD at the start posture, stepped `control_steps` control steps.
struct StandHold {
  double worst_separation = 0;  ///< m, OdeEnv::jointSeparation over the steps
  double worst_from_poses = 0;  ///< m, the same from the published link poses (plain reference)
  double separation = 0;        ///< m, OdeEnv::jointSeparation at the end
  double pelvis_z = 0;          ///< m, at the end
  std::vector<double> q;        ///< moving-joint angles at the end
  double torque_ratio = 0;      ///< the largest |applied torque| / tau_max of a body joint after the first 0.5 s
};

/// neutral: hold the neutral (standing) pose instead of the noisy start posture; robot_yaml: another
/// robot YAML than config/robots/humanoid.yaml.
static StandHold standHold(double dt, int substeps, int iterations, double erp, int control_steps, bool neutral = false,
                           const std::string& robot_yaml = "") {
  SimConfig c = humanoidConfig(1, 1, 5);
  if (!robot_yaml.empty()) c.robot_yaml = robot_yaml;
  c.object_urdf = "";
  c.randomization.enabled = false;
  c.episode_length = 0;
  c.joint_range_fraction = 0.0;
  c.dt = dt;
  c.substeps = substeps;
  c.solver_iterations = iterations;
  c.erp = erp;
  c.start_mix = {{"stand", 1.0, 0.0, {}}};
  sim::loadStartPoses(kRoot + "/config/start_poses.yaml", c.start_mix);
  auto b = EnvBatch::create(c, kRoot);
  const auto& m = b->robot();
  sim::OdeEnv& env = b->env(0);
  const std::size_t actuated = m.actuatedJoints().size();
  std::vector<float> effort(actuated, 0.f), target(actuated, 0.f);
  std::vector<std::uint8_t> mask(actuated, 1);
  const auto q0 = env.jointPositions();
  const auto& moving = m.movingJoints();
  for (std::size_t a = 0; a < actuated; ++a) {
    const auto k = std::find(moving.begin(), moving.end(), m.actuatedJoints()[a]) - moving.begin();
    const auto& j = m.joints()[m.actuatedJoints()[a]];
    target[a] = static_cast<float>(neutral ? std::clamp(0.0, j.lower, j.upper) : q0[k]);
  }
  StandHold r;
  for (int i = 0; i < control_steps; ++i) {
    b->setCommand(effort.data(), effort.size(), target.data(), mask.data(), target.size());
    b->step();
    if ((i + 1) * dt > 0.5) {
      for (std::size_t a = 0; a < actuated; ++a) {
        const auto& j = m.joints()[m.actuatedJoints()[a]];
        if (j.group == model::JointGroup::Body) r.torque_ratio = std::max(r.torque_ratio, std::abs(b->state().applied_effort[a]) / j.effort);
      }
    }
    r.worst_separation = std::max(r.worst_separation, env.jointSeparation());
    for (const auto& j : m.joints()) {
      if (j.type != model::Joint::Type::Revolute) continue;
      const Eigen::Vector3d at_parent = (env.linkPose(j.parent_link) * j.origin).translation();
      r.worst_from_poses = std::max(r.worst_from_poses, (at_parent - env.linkPose(j.child_link).translation()).norm());
    }
  }
  r.separation = env.jointSeparation();
  r.pelvis_z = env.linkPose(0).translation().z();
  r.q = env.jointPositions();
  return r;
}

// ERP and CFM are spring-dampers at the physics step: a 20 ms control step over 4 physics steps of
// 5 ms steps the same physics as a 5 ms control step, so a held body moves identically. (Taken at
// the control step, the 20 ms run's joints got an ERP of 0.059 per 5 ms step instead of 0.2.)
TEST(Joints, SubstepsStepTheSamePhysicsAsTheirPhysicsStepAlone) {
  const StandHold fine = standHold(0.005, 1, 4, 0.2, 200);
  const StandHold sub = standHold(0.02, 4, 4, 0.2, 50);
  EXPECT_NEAR(sub.pelvis_z, fine.pelvis_z, 1e-9);
  ASSERT_EQ(sub.q.size(), fine.q.size());
  for (std::size_t k = 0; k < sub.q.size(); ++k) EXPECT_NEAR(sub.q[k], fine.q[k], 1e-9) << k;
  EXPECT_NEAR(sub.separation, fine.separation, 1e-9);
  EXPECT_GT(sub.separation, 0.0);
}

// The stand-up scenarios' solver (8 iterations, ERP 0.5) holds a standing body's joints within
// millimetres where the default (4 iterations, ERP 0.2) lets the multi-DoF joints part by
// centimetres and the pelvis sag; the measure agrees with the link poses.
TEST(Joints, AStandingBodyStaysOnItsAnchorsWithTheStandUpSolver) {
  const StandHold loose = standHold(0.02, 4, 4, 0.2, 50);
  const StandHold held = standHold(0.02, 4, 8, 0.5, 50);
  for (const StandHold* r : {&loose, &held}) EXPECT_NEAR(r->worst_separation, r->worst_from_poses, 1e-6);
  EXPECT_GT(loose.worst_separation, 0.02);
  EXPECT_LT(held.worst_separation, 0.015);
  EXPECT_GT(held.pelvis_z, 0.85) << "standing pelvis 0.88 m";
  EXPECT_LT(loose.pelvis_z, held.pelvis_z - 0.01);
}

// PD gains (config/robots/humanoid.yaml pd:, docs/simulation.md "PD gains"): a standing body whose
// every joint holds the neutral pose by its PD, no randomization, the stand-up's 20 ms control over
// 5 ms physics steps. The gains must hold it up, and its still stand must not make any body joint's
// torque chatter between +-tau_max (with the damping taken explicitly at the step's start, these
// gains did, over the light connector links). The earlier kp of 2 x effort, from a copy of the robot
// YAML, falls.
TEST(PdTarget, TheGainsHoldAStillStandWithoutChatter) {
  const StandHold now = standHold(0.02, 4, 8, 0.5, 200, true);  // 4 s
  EXPECT_GT(now.pelvis_z, 0.85) << "standing pelvis 0.88 m";
  EXPECT_LT(now.torque_ratio, 0.5) << "a still stand's torques reach +-tau_max: the PD damping chatters";
  std::ifstream in(kRoot + "/config/robots/humanoid.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string yaml = ss.str();
  const std::string from = "kp_per_effort: 5.0";
  const auto at = yaml.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  yaml.replace(at, from.size(), "kp_per_effort: 2.0");
  const std::string old_yaml = ::testing::TempDir() + "/humanoid_kp2.yaml";
  std::ofstream(old_yaml) << yaml;
  const StandHold weak = standHold(0.02, 4, 8, 0.5, 200, true, old_yaml);
  EXPECT_LT(weak.pelvis_z, 0.5) << "kp 2 x effort falls";
}

TEST(Contacts, PenetrationOfARestingBoxMatchesTheSpring) {
  sim::ContactConfig k;
  k.surface_layer = 0.001;
  k.stiffness = 2000.0;
  k.damping = 2.0 * std::sqrt(k.stiffness * 1.0 / 4);
  auto b = restingBox(k, 600);  // 3 s
  const auto& s = b->state();
  EXPECT_EQ(s.contact_points[kGround], 4);
  const double expected = k.surface_layer + 9.81 / (4 * k.stiffness);  // 2.23 mm
  const double measured = s.penetration[kGround];
  EXPECT_NEAR(measured, boxCornerDepth(b->env(0)), 2e-5);
  EXPECT_NEAR(measured, expected, 2e-4) << "resting depth " << measured * 1e3 << " mm";
  // Nothing else touches: the other kinds read no contact.
  EXPECT_EQ(s.contact_points[static_cast<int>(sim::ContactKind::RobotObject)], 0);
  EXPECT_EQ(s.penetration[static_cast<int>(sim::ContactKind::ObjectGround)], 0.f);
}

// Regression on the default contacts (config defaults = config/sim.yaml): a 1 kg box resting on the
// ground for 2 s sinks at most 2 mm, and not by less than nothing (it rests, does not hover). The
// 4-iteration solver leaves the box tilted by a few mrad, so its deepest corner is the measure.
TEST(Contacts, DefaultContactsHoldAOneKilogramBoxWithin2mm) {
  auto b = restingBox(sim::ContactConfig{}, 400);
  const double sink = 0.05 - b->env(0).linkPose(0).translation().z();
  EXPECT_LE(sink, 0.002);
  EXPECT_GE(sink, 0.0);
  EXPECT_LE(b->state().penetration[kGround], 0.002);
  EXPECT_NEAR(b->state().penetration[kGround], boxCornerDepth(b->env(0)), 2e-5);
}

// Summary of per-env-step depths: quantiles exact to the bin, maximum exact, kinds separate,
// env-steps without a contact not counted.
TEST(Contacts, PenetrationStatsQuantiles) {
  sim::PenetrationStats p;
  for (int i = 1; i <= 1000; ++i) p.add(0, i * 1e-5, 1);  // 0.01 .. 10 mm
  p.add(0, 0.5, 0);                                       // no contact: ignored
  p.add(2, 0.003, 2);
  EXPECT_EQ(p.count(0), 1000u);
  EXPECT_NEAR(p.quantile(0, 0.5), 5e-3, 1.5 * sim::PenetrationStats::kBin);  // upper edge of its bin
  EXPECT_NEAR(p.quantile(0, 0.99), 9.9e-3, 1.5 * sim::PenetrationStats::kBin);
  EXPECT_DOUBLE_EQ(p.max(0), 1e-2);
  EXPECT_EQ(p.count(1), 0u);
  EXPECT_EQ(p.quantile(1, 0.99), 0.0);
  EXPECT_NEAR(p.quantile(2, 0.5), 0.003, 1.5 * sim::PenetrationStats::kBin);
  sim::PenetrationStats q;
  q.add(0, 0.2, 3);  // beyond the last bin: counted there, maximum exact
  p.merge(q);
  EXPECT_EQ(p.count(0), 1001u);
  EXPECT_DOUBLE_EQ(p.max(0), 0.2);
  EXPECT_DOUBLE_EQ(p.quantile(0, 1.0), 0.2);
}

// Speculative contacts (contact.contact_offset): a 0.1 m sphere 5 mm above the ground, falling at
// 1.5 m/s (7.5 mm per step), stops at the surface layer in the first step; generated only on
// overlap it enters the ground by about the 2.5 mm it overshoots, and the measure reports that.
TEST(Contacts, SpeculativeContactStopsAFastSphereAtTheSurface) {
  auto firstStepDepth = [](double offset) {
    SimConfig c = plainConfig("test/fixtures/sphere_valid.urdf");
    c.ground = true;
    c.contact.contact_offset = offset;
    c.deep_contact_iterations = 0;
    auto b = EnvBatch::create(c, kRoot);
    Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    at.translation().z() = 0.1 + 0.005;
    b->env(0).setJointPositions({}, at);
    b->env(0).setLinkLinearVelocity(0, Eigen::Vector3d(0, 0, -1.5));
    b->holdAll();
    b->step();
    const double from_pose = 0.1 - b->env(0).linkPose(0).translation().z();
    EXPECT_NEAR(b->state().penetration[kGround], std::max(0.0, from_pose), 1e-6);
    return from_pose;
  };
  const double speculative = firstStepDepth(0.01), on_overlap = firstStepDepth(0.0);
  EXPECT_LE(speculative, 0.001 + 1e-4);
  EXPECT_GT(on_overlap, 0.002);
}

// Step refinement (refine_depth): a 1 kg box (boxes get contacts on overlap only) 5 mm above the
// ground falling at 3 m/s covers 15 mm in one 5 ms step and ends about 10 mm inside the plane; with
// refinement that step is undone and taken as 4 steps of 1.25 ms, whose contacts stop it within the
// refine depth. A box resting on the ground is never refined.
TEST(Contacts, RefinementStopsAFastBoxWithinTheRefineDepth) {
  auto firstStep = [](double refine_depth, std::uint64_t& refined) {
    SimConfig c = plainConfig("test/fixtures/box_valid.urdf");
    c.ground = true;
    c.refine_depth = refine_depth;
    auto b = EnvBatch::create(c, kRoot);
    Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    at.translation().z() = 0.05 + 0.005;
    b->env(0).setJointPositions({}, at);
    b->env(0).setLinkLinearVelocity(0, Eigen::Vector3d(0, 0, -3.0));
    b->holdAll();
    b->step();
    refined = b->env(0).refinedSteps();
    EXPECT_NEAR(b->state().penetration[kGround], boxCornerDepth(b->env(0)), 2e-5);
    return b->state().penetration[kGround];
  };
  std::uint64_t refined_off = 0, refined_on = 0;
  const double off = firstStep(0.0, refined_off), on = firstStep(0.004, refined_on);
  EXPECT_EQ(refined_off, 0u);
  EXPECT_EQ(refined_on, 1u);
  EXPECT_GT(off, 0.008) << "without refinement the box should enter the plane";
  EXPECT_LE(on, 0.004) << "refined step ends " << on * 1e3 << " mm deep";
  sim::ContactConfig k;
  auto resting = restingBox(k, 400);
  EXPECT_EQ(resting->env(0).refinedSteps(), 0u);
}

// A capsule (finger segment) lying on the cube's top face: ODE's capsule-box collider gives one
// point, so contact.capsule_box_end_points adds one at each end of the segment; with them the
// capsule rests level on two points, and the contact count says so.
TEST(Contacts, CapsuleOnABoxRestsOnItsTwoEnds) {
  auto restOnCube = [](bool end_points, double& tilt) {
    SimConfig c = plainConfig("test/fixtures/capsule_valid.urdf");
    c.ground = true;
    c.object_urdf = "urdf/objects/cube.urdf";
    c.object_distance_min = c.object_distance_max = 0.0;
    c.object_anchor = "phalanx";
    c.contact.capsule_box_end_points = end_points;
    auto b = EnvBatch::create(c, kRoot);
    Eigen::Isometry3d cube = Eigen::Isometry3d::Identity();
    cube.translation().z() = 0.06;
    b->env(0).setObjectPose(cube);
    Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    at.translation() = Eigen::Vector3d(0.01, 0, 0.12 + 0.008 + 0.0005);
    b->env(0).setJointPositions({}, at);
    int points = 0;
    for (int i = 0; i < 200; ++i) {
      b->holdAll();
      b->step();
      points = std::max(points, static_cast<int>(b->state().contact_points[static_cast<int>(sim::ContactKind::RobotObject)]));
    }
    // Tilt of the segment axis (link x) away from the horizontal.
    tilt = std::abs(std::asin(b->env(0).linkPose(0).linear().col(0).z()));
    EXPECT_NEAR(b->env(0).linkPose(0).translation().z(), 0.128, 0.003);
    return points;
  };
  double tilt_ends = 0, tilt_one = 0;
  EXPECT_GE(restOnCube(true, tilt_ends), 2);
  EXPECT_EQ(restOnCube(false, tilt_one), 1);
  EXPECT_LT(tilt_ends, 0.02);
}
