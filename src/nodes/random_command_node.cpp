// random_command_node: answers every BatchState with a BatchCommand of the same step holding
// seeded random torques (uniform in +-fraction x tau_max). A scripted driver for demos, tests and
// benchmarks of the lock-step loop before policies exist.
#include <humanoid_skills/BatchCommand.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/SimDescription.h>
#include <ros/ros.h>

#include <random>

namespace {

class RandomCommander {
 public:
  RandomCommander(ros::NodeHandle nh, ros::NodeHandle pnh) {
    int seed = 0;
    pnh.param("seed", seed, 0);
    pnh.param("fraction", fraction_, 0.3);
    pnh.param("hold_steps", hold_steps_, 10);
    rng_.seed(static_cast<std::uint64_t>(seed));
    pub_ = nh.advertise<humanoid_skills::BatchCommand>("command", 4);
    desc_sub_ = nh.subscribe("sim_description", 1, &RandomCommander::onDescription, this);
    state_sub_ = nh.subscribe("state", 4, &RandomCommander::onState, this, ros::TransportHints().tcpNoDelay());
  }

 private:
  void onDescription(const humanoid_skills::SimDescription::ConstPtr& d) {
    limits_.assign(d->torque_limits.begin(), d->torque_limits.end());
  }
  void onState(const humanoid_skills::BatchState::ConstPtr& s) {
    if (limits_.empty()) return;  // no description yet
    humanoid_skills::BatchCommand::Ptr c(new humanoid_skills::BatchCommand);
    c->header.stamp = ros::Time::now();
    c->step = s->step;
    c->num_envs = s->num_envs;
    c->num_joints = static_cast<unsigned>(limits_.size());
    if (current_.size() != s->num_envs * limits_.size() || s->step % hold_steps_ == 0) {
      // A new random torque every hold_steps steps (smoother than white noise).
      std::uniform_real_distribution<float> u(-1.f, 1.f);
      current_.resize(s->num_envs * limits_.size());
      for (std::size_t i = 0; i < current_.size(); ++i) {
        current_[i] = static_cast<float>(fraction_) * limits_[i % limits_.size()] * u(rng_);
      }
    }
    c->effort = current_;
    pub_.publish(c);
  }

  double fraction_ = 0.3;
  int hold_steps_ = 10;
  std::mt19937_64 rng_;
  std::vector<float> limits_, current_;
  ros::Publisher pub_;
  ros::Subscriber desc_sub_, state_sub_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "random_command_node");
  ros::NodeHandle nh, pnh("~");
  RandomCommander commander(nh, pnh);
  ros::spin();
  return 0;
}
