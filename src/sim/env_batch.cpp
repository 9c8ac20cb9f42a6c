#include "humanoid_skills/sim/env_batch.h"

#include <ode/ode.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <mutex>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/sim/ode_random.h"

namespace humanoid_skills::sim {
namespace fs = std::filesystem;

namespace {
// ODE's debug and error handlers must not return (the defaults abort the process): ours throws,
// and EnvBatch::step catches it for the one env whose step it came from.
[[noreturn]] void throwPhysicsFault(int num, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof(text), msg ? msg : "(no message)", ap);
  throw PhysicsFault("ODE error " + std::to_string(num) + ": " + text);
}
}  // namespace

void initOdeForThisThread() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetErrorHandler(throwPhysicsFault);
    dSetDebugHandler(throwPhysicsFault);
  });
  dAllocateODEDataForThread(dAllocateMaskAll);
}

std::unique_ptr<EnvBatch> EnvBatch::create(const SimConfig& config, const std::string& package_root) {
  config.validate("sim");
  auto resolve = [&](const std::string& p) {
    return fs::path(p).is_absolute() ? p : (fs::path(package_root) / p).string();
  };
  std::shared_ptr<const model::RobotModel> robot;
  if (config.robot_yaml.empty()) {
    robot = std::make_shared<model::RobotModel>(model::RobotModel::loadUrdf(resolve(config.robot_urdf)));
  } else {
    robot = std::make_shared<model::RobotModel>(model::RobotModel::load(
        resolve(config.robot_urdf), resolve(config.robot_yaml), config.robot_variant));
  }
  std::shared_ptr<const model::RobotModel> object;
  if (!config.object_urdf.empty()) {
    object = std::make_shared<model::RobotModel>(model::RobotModel::loadUrdf(resolve(config.object_urdf)));
  }
  SimConfig c = config;
  if (!c.start_mix.empty()) loadStartPoses(resolve(c.start_poses_file), c.start_mix);
  return std::make_unique<EnvBatch>(robot, object, c);
}

EnvBatch::EnvBatch(std::shared_ptr<const model::RobotModel> robot,
                   std::shared_ptr<const model::RobotModel> object, const SimConfig& config)
    : robot_(std::move(robot)), object_(std::move(object)), config_(config) {
  config_.validate("sim");
  initOdeForThisThread();
  pool_ = std::make_unique<ThreadPool>(config_.num_threads, [] { initOdeForThisThread(); }, config_.thread_spin_us,
                                       config_.fixed_chunks);
  const int n = config_.num_envs;
  envs_.resize(n);
  // Envs are built here, on the calling thread; any pool thread may step them afterwards.
  for (int e = 0; e < n; ++e) {
    envs_[e] = std::make_unique<OdeEnv>(*robot_, object_.get(), config_, config_.seed + e);
  }
  command_.assign(static_cast<std::size_t>(n) * numActuated(), 0.0);
  has_command_.assign(n, 0);
  pd_target_.assign(command_.size(), 0.0);
  pd_mask_.assign(command_.size(), 0);
  reset_kind_.assign(n, 0);
  fault_.assign(n, 0);
  fault_text_.assign(n, std::string());
  rebuilds_.assign(n, 0);
  state_.resize(n, static_cast<int>(robot_->links().size()), static_cast<int>(robot_->movingJoints().size()),
                static_cast<int>(robot_->fingerSegments().size()),
                static_cast<int>(robot_->ftSensorLinks().size()), numActuated());
  state_.dt = config_.dt;
  assist_fraction_ = config_.training_aids ? config_.assist.fraction : 0.0;
  state_.strength = config_.training_aids ? config_.strength : 1.0;
  calm_ = config_.training_aids ? config_.calm : 0.0;
  if (config_.stagger_episodes && config_.training_aids && config_.episode_length > 0) {
    for (int e = 0; e < n; ++e) envs_[e]->setEpisodeStep(static_cast<int>(static_cast<long>(e) * config_.episode_length / n));
  }
  for (int e = 0; e < n; ++e) envs_[e]->writeState(state_, e);
}

EnvBatch::~EnvBatch() = default;

CommandResult EnvBatch::setCommand(const float* efforts, std::size_t size) {
  return setCommand(efforts, size, nullptr, nullptr, 0);
}

CommandResult EnvBatch::setCommand(const float* efforts, std::size_t size, const float* pd_target,
                                   const std::uint8_t* pd_mask, std::size_t pd_size) {
  CommandResult r;
  const std::size_t a = numActuated();
  const std::size_t expected = static_cast<std::size_t>(numEnvs()) * a;
  if (size != expected || (size > 0 && !efforts)) {
    ++counters_.rejected_commands;
    r.error = "command has " + std::to_string(size) + " efforts, expected num_envs x num_actuated = " +
              std::to_string(numEnvs()) + " x " + std::to_string(a) + " = " + std::to_string(expected);
    return r;
  }
  if ((pd_size != 0 && pd_size != expected) || (pd_size > 0 && (!pd_target || !pd_mask))) {
    ++counters_.rejected_commands;
    r.error = "command has " + std::to_string(pd_size) + " PD targets and masks, expected none or num_envs x num_actuated = " +
              std::to_string(expected);
    return r;
  }
  r.accepted = true;
  any_pd_ = false;
  for (int e = 0; e < numEnvs(); ++e) {
    const float* row = efforts + e * a;
    bool finite = true;
    for (std::size_t k = 0; k < a; ++k) {
      const bool pd = pd_size > 0 && pd_mask[e * a + k];
      finite = finite && std::isfinite(pd ? pd_target[e * a + k] : row[k]);
    }
    if (!finite) {
      has_command_[e] = 0;
      ++r.rejected_rows;
      ++counters_.rejected_rows;
      continue;
    }
    for (std::size_t k = 0; k < a; ++k) {
      const std::size_t i = e * a + k;
      pd_mask_[i] = pd_size > 0 && pd_mask[i] ? 1 : 0;
      command_[i] = pd_mask_[i] ? 0.0 : row[k];
      pd_target_[i] = pd_mask_[i] ? pd_target[i] : 0.0;
      any_pd_ = any_pd_ || pd_mask_[i];
    }
    has_command_[e] = 1;
  }
  return r;
}

void EnvBatch::holdAll() { std::fill(has_command_.begin(), has_command_.end(), 0); }

void EnvBatch::finishEnv(int e) {
  OdeEnv& env = *envs_[e];
  ResetReason bad = env.checkState();
  reset_kind_[e] = static_cast<std::uint8_t>(bad);
  if (bad != ResetReason::None) {
    env.reset(bad);
  } else if (config_.episode_length > 0 && env.episodeStep() >= config_.episode_length) {
    env.reset(ResetReason::EpisodeEnd);
    reset_kind_[e] = static_cast<std::uint8_t>(ResetReason::EpisodeEnd);
  }
  env.writeState(state_, e);
}

void EnvBatch::rebuildEnv(int e, const std::string& why) {
  // The world ODE gave up on may hold half-stepped state: a new one replaces it (a seed of its own,
  // so it does not replay the start that led here) and starts an episode, flagged non-finite.
  ++rebuilds_[e];
  envs_[e]->markFaulted();
  std::vector<OdeEnv::OwnState> own = envs_[e]->ownStateRing();  // the start curriculum survives the rebuild
  envs_[e] = std::make_unique<OdeEnv>(*robot_, object_.get(), config_, config_.seed + e + 1000003ull * rebuilds_[e]);
  envs_[e]->setAssistFraction(assist_fraction_);
  envs_[e]->setStrength(state_.strength);
  envs_[e]->setCalm(calm_);
  envs_[e]->setOwnStateRing(std::move(own));
  envs_[e]->reset(ResetReason::NonFinite);
  reset_kind_[e] = static_cast<std::uint8_t>(ResetReason::NonFinite);
  fault_[e] = 1;
  fault_text_[e] = why;
  envs_[e]->writeState(state_, e);
}

void EnvBatch::setAssistFraction(double fraction) {
  if (!(fraction >= 0 && fraction <= 2)) {
    throw ConfigError("assist fraction " + std::to_string(fraction) + ": must be in [0, 2] (x the robot's weight)");
  }
  if (fraction > 0 && robot_->linkIndex(config_.assist.link) < 0) {
    throw ConfigError("assist.link: '" + config_.assist.link + "' is not a link of " + robot_->name() + " (e.g. torso, pelvis)");
  }
  if (fraction > 0 && !config_.training_aids) {
    throw ConfigError("assist fraction " + std::to_string(fraction) + ": training aids are off in this sim "
                      "(training_aids: false, as evaluate.launch sets)");
  }
  pending_assist_ = fraction;
}

void EnvBatch::setStrength(double scale) {
  if (!(scale >= 1 && scale <= 3)) {
    throw ConfigError("strength " + std::to_string(scale) + ": must be in [1, 3] (x each joint's torque limit)");
  }
  if (scale != 1.0 && !config_.training_aids) {
    throw ConfigError("strength " + std::to_string(scale) + ": training aids are off in this sim "
                      "(training_aids: false, as evaluate.launch sets)");
  }
  pending_strength_ = scale;
}

void EnvBatch::setCalm(double calm) {
  if (!(calm >= 0 && calm <= 1)) {
    throw ConfigError("calm " + std::to_string(calm) + ": must be in [0, 1] (the share of the domain randomization withheld)");
  }
  if (calm != 0.0 && !config_.training_aids) {
    throw ConfigError("calm " + std::to_string(calm) + ": training aids are off in this sim "
                      "(training_aids: false, as evaluate.launch sets)");
  }
  pending_calm_ = calm;
}

std::vector<std::vector<OdeEnv::OwnState>> EnvBatch::ownStates() const {
  std::lock_guard<std::mutex> lock(own_mutex_);
  std::vector<std::vector<OdeEnv::OwnState>> out;
  for (const auto& env : envs_) out.push_back(env->ownStateRing());
  return out;
}

void EnvBatch::setOwnStates(std::vector<std::vector<OdeEnv::OwnState>> rings) {
  if (rings.size() != envs_.size()) {
    throw ConfigError("own start states for " + std::to_string(rings.size()) + " envs; this sim has " +
                      std::to_string(envs_.size()) + " (a run saved with another num_envs or worker split)");
  }
  std::lock_guard<std::mutex> lock(own_mutex_);
  // All rings checked before any is replaced (setOwnStateRing throws before it changes anything).
  std::vector<std::vector<OdeEnv::OwnState>> before;
  for (const auto& env : envs_) before.push_back(env->ownStateRing());
  try {
    for (std::size_t e = 0; e < envs_.size(); ++e) envs_[e]->setOwnStateRing(std::move(rings[e]));
  } catch (...) {
    for (std::size_t e = 0; e < envs_.size(); ++e) envs_[e]->setOwnStateRing(std::move(before[e]));
    throw;
  }
}

void EnvBatch::step() {
  std::lock_guard<std::mutex> own_lock(own_mutex_);
  const double assist = pending_assist_.exchange(-1.0);
  if (assist >= 0) {
    for (auto& env : envs_) env->setAssistFraction(assist);
    assist_fraction_ = assist;
  }
  const double strength = pending_strength_.exchange(-1.0);
  if (strength >= 0) {
    for (auto& env : envs_) env->setStrength(strength);
  }
  const double calm = pending_calm_.exchange(-1.0);
  if (calm >= 0) {
    for (auto& env : envs_) env->setCalm(calm);
    calm_ = calm;
  }
  const std::size_t a = numActuated();
  for (int e = 0; e < numEnvs(); ++e) counters_.held_steps += has_command_[e] ? 0 : 1;
  pool_->parallelFor(numEnvs(), [&](int begin, int end) {
    for (int e = begin; e < end; ++e) {
      try {
        if (!has_command_[e]) envs_[e]->step(nullptr);
        else if (any_pd_) envs_[e]->step(&command_[e * a], &pd_target_[e * a], &pd_mask_[e * a]);
        else envs_[e]->step(&command_[e * a]);
      } catch (const PhysicsFault& f) {
        rebuildEnv(e, f.what());
        continue;
      }
      finishEnv(e);
    }
  });
  for (int e = 0; e < numEnvs(); ++e) {
    if (fault_[e]) {
      ++counters_.physics_faults;
      last_fault_ = "env " + std::to_string(e) + ": " + fault_text_[e];
      fault_[e] = 0;
    }
    switch (static_cast<ResetReason>(reset_kind_[e])) {
      case ResetReason::NonFinite: ++counters_.non_finite_resets; break;
      case ResetReason::OutOfBounds: ++counters_.out_of_bounds_resets; break;
      case ResetReason::EpisodeEnd: ++counters_.episode_resets; break;
      default: break;
    }
  }
  // A command is used once: the next step holds unless a new one arrives.
  std::fill(has_command_.begin(), has_command_.end(), 0);
  if (strength >= 0) state_.strength = strength;
  ++state_.step;
}

void EnvBatch::reset(const std::vector<int>& envs) {
  for (int e : envs) {
    if (e < 0 || e >= numEnvs()) {
      throw ConfigError("reset: env index " + std::to_string(e) + " is out of range [0, " +
                        std::to_string(numEnvs()) + ")");
    }
  }
  std::lock_guard<std::mutex> own_lock(own_mutex_);
  std::vector<int> list = envs;
  if (list.empty()) {
    for (int e = 0; e < numEnvs(); ++e) list.push_back(e);
  }
  for (int e : list) {
    envs_[e]->reset(ResetReason::Requested);
    envs_[e]->writeState(state_, e);
  }
}

}  // namespace humanoid_skills::sim
