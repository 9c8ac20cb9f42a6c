#pragma once
/// SimRunner: the ROS face of EnvBatch, shared by sim_node and the SimNodelet. Publishes
/// BatchState every step, takes BatchCommand, serves reset_envs, publishes TF / JointState of
/// one env and robot_description, and runs the lock-step or free-run loop on its own thread.
#include <humanoid_skills/BatchCommand.h>
#include <humanoid_skills/GetStartStates.h>
#include <humanoid_skills/ResetEnvs.h>
#include <humanoid_skills/SetAssist.h>
#include <humanoid_skills/SetStartStates.h>
#include <humanoid_skills/SetCalm.h>
#include <humanoid_skills/SetStrength.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <condition_variable>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>

#include "humanoid_skills/sim/contact_model.h"
#include "humanoid_skills/sim/env_batch.h"

namespace humanoid_skills::ros_bridge {

/// Node-level params (the sim core's params are in SimConfig).
struct SimRunnerParams {
  std::string mode = "lockstep";    ///< lockstep | free_run
  double lockstep_timeout = 1.0;    ///< s to wait for the command of a step before holding
  double real_time_factor = 1.0;    ///< free_run: sim time / wall time; 0 = as fast as possible
  long max_steps = 0;               ///< stop (and shut the node down) after this many steps; 0 = never
  int tf_env = 0;                   ///< env whose TF and JointState are published
  double tf_rate = 30.0;            ///< Hz (wall clock) of TF / JointState; 0 = off
  std::string world_frame = "world";
  std::string summary_csv;          ///< if set: progress rows written here (temp file, renamed at exit)
  double report_period = 5.0;       ///< s between progress lines on the console
  double startup_wait = 5.0;        ///< lockstep: s to wait for a commander before state 0
  int min_state_subscribers = 1;    ///< lockstep: ... and this many subscribers of state and state_joints together
};

class SimRunner {
 public:
  /// Reads params, builds the EnvBatch, advertises and starts the loop thread; throws
  /// ConfigError / ModelLoadError.
  SimRunner(ros::NodeHandle nh, ros::NodeHandle pnh, bool shutdown_when_done);
  ~SimRunner();

 private:
  void start();  ///< starts the loop thread
  void loop();
  void publishState();
  void publishTf();
  void onCommand(const humanoid_skills::BatchCommand::ConstPtr& msg);
  bool onReset(humanoid_skills::ResetEnvs::Request& req, humanoid_skills::ResetEnvs::Response& res);
  bool onSetAssist(humanoid_skills::SetAssist::Request& req, humanoid_skills::SetAssist::Response& res);
  bool onSetStrength(humanoid_skills::SetStrength::Request& req, humanoid_skills::SetStrength::Response& res);
  bool onSetCalm(humanoid_skills::SetCalm::Request& req, humanoid_skills::SetCalm::Response& res);
  bool onGetStartStates(humanoid_skills::GetStartStates::Request& req, humanoid_skills::GetStartStates::Response& res);
  bool onSetStartStates(humanoid_skills::SetStartStates::Request& req, humanoid_skills::SetStartStates::Response& res);
  void applyPendingResets();
  void report(bool final);

  ros::NodeHandle nh_, pnh_;
  bool shutdown_when_done_;
  SimRunnerParams params_;
  std::unique_ptr<sim::EnvBatch> batch_;
  ros::Publisher state_pub_, joints_pub_, description_pub_, joint_state_pub_;
  ros::Subscriber command_sub_;
  ros::ServiceServer reset_srv_, assist_srv_, strength_srv_, calm_srv_, get_start_srv_, set_start_srv_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;

  std::mutex mutex_;
  std::condition_variable command_cv_;
  humanoid_skills::BatchCommand::ConstPtr pending_command_;  ///< lockstep: for the awaited step
  humanoid_skills::BatchCommand::ConstPtr latest_command_;   ///< free_run: newest valid command
  std::vector<int> pending_resets_;
  bool reset_all_ = false;
  std::uint64_t dropped_commands_ = 0;
  std::uint64_t bad_resets_ = 0;  ///< non-finite + out-of-bounds resets already warned about
  std::uint64_t physics_faults_ = 0;  ///< PhysicsFaults already reported
  /// lockstep: the step whose command is awaited; kStepping while a step runs (every command dropped).
  static constexpr std::uint64_t kStepping = ~std::uint64_t{0};
  std::atomic<std::uint64_t> awaited_step_{0};

  std::thread thread_;
  std::atomic<bool> stop_{false};
  ros::WallTime start_wall_, last_report_wall_, last_tf_wall_;
  std::uint64_t last_report_step_ = 0;
  /// Wall time of the loop since the last progress row: waiting for the command, stepping the
  /// batch (physics and state extraction), publishing (serialisation, TF).
  double wait_s_ = 0, step_s_ = 0, publish_s_ = 0;
  double total_wait_s_ = 0, total_step_s_ = 0, total_publish_s_ = 0;  ///< of the rows written so far
  sim::PenetrationStats pen_row_, pen_total_;  ///< contact penetration since the last row / of the run
  std::ofstream summary_;
  std::string summary_tmp_;
};

}  // namespace humanoid_skills::ros_bridge
