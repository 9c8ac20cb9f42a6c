#include "humanoid_skills/ros/composed_eval_runner.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/model/object_spec.h"
#include "humanoid_skills/ros/param_loading.h"
#include "humanoid_skills/ros/state_check.h"

namespace humanoid_skills::ros_bridge {

ComposedEvalRunner::ComposedEvalRunner(ros::NodeHandle nh, ros::NodeHandle pnh, const SimRobot& sim) : robot_(sim.robot) {
  const std::string ns = pnh.getNamespace();
  checkKnownKeys(paramsAsYaml(pnh),
                 {"run_dir", "standup_graph", "held_height", "walk_distance", "max_steps", "objects_file", "about",
                  "package_root"},
                 ns);
  const std::string root = packageRoot(pnh);
  if (!pnh.getParam("run_dir", run_dir_) || run_dir_.empty()) throw ConfigError(ns + "/run_dir: required (where evaluation.yaml goes)");
  run_dir_ = resolvePath(run_dir_, root);
  pnh.param<std::string>("about", about_, "");
  int max_steps = 0;
  pnh.param("max_steps", max_steps, 0);
  max_steps_ = max_steps;
  reward::ComposedCriteria c;
  pnh.param("held_height", c.held_height, c.held_height);
  pnh.param("walk_distance", c.walk_distance, c.walk_distance);
  const std::string graph_file = packagePath(pnh, "standup_graph", "config/reward/standup.yaml", root);
  reward::RewardGraph graph = reward::RewardGraph::load(graph_file);
  const auto& names = graph.names();
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] == "stand") stand_index_ = static_cast<int>(k);
  }
  if (stand_index_ < 0) throw ConfigError(ns + "/standup_graph: " + graph_file + " has no 'stand' milestone");
  c.heading_x = graph.params().heading.x();
  c.heading_y = graph.params().heading.y();
  const std::string object = sim.description->object_name;
  if (object.empty()) throw ConfigError(ns + ": the sim has no object; a composed evaluation needs the grasped object");
  const auto catalog = model::ObjectCatalog::load(packagePath(pnh, "objects_file", "config/objects.yaml", root));
  features::FeatureConfig fc;
  fc.representation = features::Representation::None;
  standup_ = std::make_unique<reward::BatchScorer>(*robot_, catalog.get(object), fc, std::move(graph), root);
  episodes_ = std::make_unique<reward::ComposedEpisodes>(static_cast<int>(sim.description->num_envs), c);
  const auto hints = ros::TransportHints().tcpNoDelay();
  // Deep queues: the sim waits for subscribers to connect, not to keep up; a busy machine must not
  // drop the states of a held object's last steps.
  state_sub_ = nh.subscribe("state", 256, &ComposedEvalRunner::onState, this, hints);
  features_sub_ = nh.subscribe("features", 256, &ComposedEvalRunner::onFeatures, this, hints);
  switch_sub_ = nh.subscribe("ownership_switch", 256, &ComposedEvalRunner::onSwitch, this);
  ROS_INFO("composed_eval_node: one episode in each of %u envs; stand from %s; held: grasp criterion, object off the "
           "ground, centre >= %.2f m; walk >= %.2f m; results in %s", sim.description->num_envs, graph_file.c_str(),
           c.held_height, c.walk_distance, run_dir_.c_str());
}

void ComposedEvalRunner::onState(const humanoid_skills::BatchState::ConstPtr& s) {
  std::lock_guard<std::mutex> l(mutex_);
  const std::string why = checkState(*s, StateShape::of(*robot_));
  if (!why.empty()) {
    ++dropped_;
    ROS_WARN_THROTTLE(1.0, "composed_eval_node: dropped BatchState %lu (%s)", static_cast<unsigned long>(s->step), why.c_str());
    return;
  }
  states_.push_back(s);
  while (states_.size() > 32) states_.pop_front();
}

void ComposedEvalRunner::onFeatures(const humanoid_skills::BatchFeatures::ConstPtr& f) {
  std::lock_guard<std::mutex> l(mutex_);
  if (written_) return;
  while (!states_.empty() && states_.front()->step < f->step) states_.pop_front();
  if (states_.empty() || states_.front()->step != f->step) return;  // its state was dropped
  const auto s = states_.front();
  states_.pop_front();
  if (f->num_envs != s->num_envs || f->success.size() != s->num_envs) {
    ++dropped_;
    return;
  }
  process(*s, *f);
  if (episodes_->allDone() || (max_steps_ > 0 && static_cast<long>(s->step) + 1 >= max_steps_)) write();
}

void ComposedEvalRunner::onSwitch(const humanoid_skills::OwnershipSwitch::ConstPtr& m) {
  std::lock_guard<std::mutex> l(mutex_);
  if (m->trigger != "episode_start") episodes_->switched(static_cast<int>(m->env));
}

void ComposedEvalRunner::process(const humanoid_skills::BatchState& s, const humanoid_skills::BatchFeatures& f) {
  const std::size_t n = s.num_envs, L = s.num_links;
  const reward::StateView v = reward::stateView(s);
  reward::BatchFeaturesData d;
  standup_->compute(v, d);
  const std::size_t m = d.num_milestones;
  std::vector<std::uint8_t> stand(n);
  std::vector<float> xy(2 * n);
  for (std::size_t e = 0; e < n; ++e) {
    stand[e] = d.milestone_pass[e * m + stand_index_];
    xy[2 * e] = s.link_pose[e * L * 7];
    xy[2 * e + 1] = s.link_pose[e * L * 7 + 1];
  }
  reward::ComposedTick t;
  t.grasp = f.success.data();
  t.stand = stand.data();
  t.root_xy = xy.data();
  t.object_z = s.object_pose.data() + 2;
  t.object_z_stride = 7;
  t.object_ground_points = s.contact_points.data() + 2;  // ContactKind::ObjectGround
  t.object_ground_stride = 3;
  t.episode_start = s.episode_start.data();
  t.episode_step = s.episode_step.data();
  episodes_->add(t);
}

void ComposedEvalRunner::write() {
  episodes_->finish();
  written_ = true;
  namespace fs = std::filesystem;
  fs::create_directories(run_dir_);
  const auto& recs = episodes_->records();
  {
    std::ofstream csv(run_dir_ + "/episodes.csv.tmp");
    csv << "env,steps,grasped,grasp_step,switched,switch_step,stood,stood_at_end,walked_m,held_at_end,lost_step,success\n";
    for (const auto& r : recs) {
      csv << r.env << "," << r.steps << "," << r.grasped << "," << r.grasp_step << "," << r.switched << "," << r.switch_step
          << "," << r.stood << "," << r.stood_at_end << "," << r.walked << "," << r.held_at_end << "," << r.lost_step << ","
          << r.success(episodes_->criteria()) << "\n";
    }
  }
  fs::rename(run_dir_ + "/episodes.csv.tmp", run_dir_ + "/episodes.csv");
  YAML::Emitter y;
  y << YAML::BeginMap;
  if (!about_.empty()) y << YAML::Key << "command" << YAML::Value << about_;
  y << YAML::Key << "episodes" << YAML::Value << recs.size();
  const auto rates = episodes_->rates();
  // success_rate: the composition success, under the key every evaluation file has (scripts/report).
  y << YAML::Key << "success_rate" << YAML::Value << rates.front().second;
  for (const auto& [k, v] : rates) y << YAML::Key << k << YAML::Value << v;
  const auto& c = episodes_->criteria();
  y << YAML::Key << "criteria" << YAML::Value << YAML::BeginMap << YAML::Key << "held_height_m" << YAML::Value << c.held_height
    << YAML::Key << "walk_distance_m" << YAML::Value << c.walk_distance << YAML::Key << "object_off_ground"
    << YAML::Value << "no object-ground contact point in the last state (contacts of the object with the body are "
                      "not told apart from the hand's)"
    << YAML::EndMap;
  y << YAML::Key << "dropped_messages" << YAML::Value << dropped_;
  y << YAML::EndMap;
  {
    std::ofstream out(run_dir_ + "/evaluation.yaml.tmp");
    out << y.c_str() << "\n";
  }
  fs::rename(run_dir_ + "/evaluation.yaml.tmp", run_dir_ + "/evaluation.yaml");
  std::string line;
  for (const auto& [k, v] : episodes_->rates()) line += " " + k + " " + std::to_string(v).substr(0, 5);
  ROS_INFO("composed_eval_node: %zu episodes:%s; %s/evaluation.yaml", recs.size(), line.c_str(), run_dir_.c_str());
  ros::requestShutdown();
}

}  // namespace humanoid_skills::ros_bridge
