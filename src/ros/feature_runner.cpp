#include "humanoid_skills/ros/feature_runner.h"

#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/FeatureDescription.h>

#include <cmath>
#include <filesystem>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/ros/param_loading.h"
#include "humanoid_skills/ros/state_check.h"

namespace humanoid_skills::ros_bridge {

FeatureRunner::FeatureRunner(ros::NodeHandle nh, ros::NodeHandle pnh, const SimRobot& sim) : nh_(nh), pnh_(pnh) {
  const std::string ns = pnh_.getNamespace();
  applyScenario(pnh_, "features");
  const YAML::Node all = paramsAsYaml(pnh_);
  checkKnownKeys(all, {"alpha", "contact_threshold", "degree", "excluded_harmonics", "hand_length", "harmonics_table",
                       "pass_encapsulation", "pass_finger_object", "pass_object_finger", "representation",
                       "sample_candidates", "sample_seed", "sample_weight_floor", "samples", "sdf_cell",
                       "objects_file", "object", "reward_graph", "start_credit", "num_threads", "thread_spin_us", "scenario_file",
                       "package_root"},
                 ns);
  const features::FeatureConfig cfg = features::FeatureConfig::fromYaml(all, ns);
  const std::string root = packageRoot(pnh_);
  auto path = [&](const std::string& key, const std::string& fallback) { return packagePath(pnh_, key, fallback, root); };
  // The object is the sim's (its link, named as in config/objects.yaml); param `object` may state
  // it (a sim without an object) and must then agree.
  std::string object_name = sim.description->object_name;
  std::string asked;
  if (pnh_.getParam("object", asked) && !asked.empty()) {
    if (!object_name.empty() && asked != object_name) {
      throw ConfigError(ns + "/object: '" + asked + "', but the sim simulates '" + object_name +
                        "'; leave object unset (feature_node takes the sim's)");
    }
    object_name = asked;
  }
  if (object_name.empty()) throw ConfigError(ns + "/object: the sim has no object; name the object to score against");
  const std::string graph_file = path("reward_graph", "config/reward/grasp.yaml");
  robot_ = sim.robot;
  const auto catalog = model::ObjectCatalog::load(path("objects_file", "config/objects.yaml"));
  reward::RewardGraph graph = reward::RewardGraph::load(graph_file);
  bool start_credit = graph.startCredit();
  pnh_.param("start_credit", start_credit, start_credit);
  graph.setStartCredit(start_credit);
  scorer_ = std::make_unique<reward::BatchScorer>(*robot_, catalog.get(object_name), cfg, std::move(graph),
                                                  root);
  int threads = 2, spin_us = 100;
  pnh_.param("num_threads", threads, threads);
  pnh_.param("thread_spin_us", spin_us, spin_us);
  if (threads < 1 || threads > 64 || spin_us < 0) {
    throw ConfigError(ns + "/num_threads: 1..64 threads and thread_spin_us >= 0 are required (got " +
                      std::to_string(threads) + ", " + std::to_string(spin_us) + ")");
  }
  scorer_->setThreads(threads, spin_us);

  description_pub_ = nh_.advertise<humanoid_skills::FeatureDescription>("feature_description", 1, true);
  humanoid_skills::FeatureDescription d;
  d.representation = features::representationName(cfg.representation);
  d.degree = cfg.degree;
  d.alpha = static_cast<float>(cfg.alpha);
  d.object_name = object_name;
  d.representation_names = scorer_->features().representationNames();
  for (int k = 0; k < features::kNumScores; ++k) d.score_names.push_back(features::scoreName(k));
  const auto& g = scorer_->graph();
  d.milestone_names = g.names();
  for (int l : g.levels()) d.milestone_levels.push_back(l);
  for (double p : g.passingScores()) d.milestone_passing.push_back(static_cast<float>(p));
  d.reward_graph = graph_file;
  const Eigen::Vector2d heading = g.params().heading.normalized();
  d.heading = {static_cast<float>(heading.x()), static_cast<float>(heading.y())};
  description_pub_.publish(d);

  features_pub_ = nh_.advertise<humanoid_skills::BatchFeatures>("features", 8);
  state_sub_ = nh_.subscribe("state", 64, &FeatureRunner::onState, this, ros::TransportHints().tcpNoDelay());
  ROS_INFO("feature_node: %s(%d) with %d entries per hand, object %s, reward graph %s (%d milestones)",
           d.representation.c_str(), cfg.degree, scorer_->features().representationSize(), object_name.c_str(),
           graph_file.c_str(), g.size());
}

void FeatureRunner::onState(const humanoid_skills::BatchState::ConstPtr& s) {
  std::string why = checkState(*s, StateShape::of(*robot_));
  const reward::StateView v = reward::stateView(*s);
  if (why.empty()) why = scorer_->check(v);
  if (!why.empty()) {
    ++dropped_;
    ROS_WARN_THROTTLE(1.0, "feature_node: dropped BatchState %lu (%s); %lu dropped so far",
                      static_cast<unsigned long>(s->step), why.c_str(), static_cast<unsigned long>(dropped_));
    return;
  }
  scorer_->compute(v, data_);
  const std::string bad = reward::BatchScorer::outputError(data_);
  if (!bad.empty()) {
    ++dropped_;
    ROS_WARN_THROTTLE(1.0, "feature_node: features of state %lu not published (%s); %lu dropped so far",
                      static_cast<unsigned long>(s->step), bad.c_str(), static_cast<unsigned long>(dropped_));
    return;
  }
  humanoid_skills::BatchFeatures::Ptr m(new humanoid_skills::BatchFeatures);
  m->header = s->header;
  m->step = data_.step;
  m->num_envs = data_.num_envs;
  m->representation_size = data_.representation_size;
  m->num_scores = data_.num_scores;
  m->num_milestones = data_.num_milestones;
  m->representation = data_.representation;
  m->scores = data_.scores;
  m->milestone_reward = data_.milestone_reward;
  m->milestone_pass = data_.milestone_pass;
  m->milestone_passed = data_.milestone_passed;
  m->reward = data_.reward;
  m->success = data_.success;
  m->grasping_hand = data_.grasping_hand;
  m->num_finger_segments = data_.num_finger_segments;
  m->finger_isdf = data_.finger_isdf;
  m->done = data_.done;
  features_pub_.publish(m);
}

}  // namespace humanoid_skills::ros_bridge
