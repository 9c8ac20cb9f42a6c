// rostest: record a short bag of sim_node output, replay it with `rosbag play` into feature_node and
// render_node, and check that the replayed features equal the live run's and those computed offline
// from the same bag, and that render_node draws one frame (and one marker set) per state.
#include <gtest/gtest.h>
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/FeatureDescription.h>
#include <humanoid_skills/SimDescription.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <visualization_msgs/MarkerArray.h>

#include "wait_for.h"
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <cstdlib>
#include <map>
#include <mutex>

#include "humanoid_skills/common/yaml_util.h"
#include "humanoid_skills/reward/batch_scorer.h"
#include "humanoid_skills/ros/sim_robot.h"

using namespace humanoid_skills;

namespace {
using humanoid_skills::test_util::waitFor;


}  // namespace

TEST(FeatureReplay, ReplayedFeaturesEqualOfflineFeatures) {
  ros::NodeHandle nh, pnh("~");
  std::string config_file, root;
  ASSERT_TRUE(pnh.getParam("features_config", config_file));
  ASSERT_TRUE(pnh.getParam("package_root", root));
  const std::string bag_path = std::string(std::getenv("ROS_HOME") ? std::getenv("ROS_HOME") : "/tmp") +
                               "/feature_replay_test.bag";
  const int kMessages = 40;

  // 1. Record sim_node's states (they come from a lock-step loop driven by random torques).
  std::mutex m;
  std::vector<humanoid_skills::BatchState::ConstPtr> recorded;
  // The live feature_node's output of the same steps, kept to compare with the replay.
  std::map<std::uint64_t, humanoid_skills::BatchFeatures::ConstPtr> live_run;
  ros::Subscriber live_f = nh.subscribe<humanoid_skills::BatchFeatures>(
      "/live/features", 400, [&](const humanoid_skills::BatchFeatures::ConstPtr& f) {
        std::lock_guard<std::mutex> l(m);
        live_run[f->step] = f;
      });
  // The live loop is not gated by feature_node (random_command_node drives it), so under load the
  // live feature_node may skip states: keep the first kMessages states it did compute.
  std::vector<humanoid_skills::BatchState::ConstPtr> seen;
  ros::Subscriber live = nh.subscribe<humanoid_skills::BatchState>(
      "/live/state", 200, [&](const humanoid_skills::BatchState::ConstPtr& s) {
        std::lock_guard<std::mutex> l(m);
        if (seen.size() < 2000) seen.push_back(s);
      });
  // The live sim's description (latched): the replay nodes take their robot and object from it, as
  // replay.launch's nodes take them from the bag's sim_description.
  humanoid_skills::SimDescription::ConstPtr sdesc;
  ros::Subscriber live_d = nh.subscribe<humanoid_skills::SimDescription>(
      "/live/sim_description", 1, [&](const humanoid_skills::SimDescription::ConstPtr& d) {
        std::lock_guard<std::mutex> l(m);
        sdesc = d;
      });
  ros::AsyncSpinner spinner(2);
  spinner.start();
  auto matched = [&] {
    recorded.clear();
    for (const auto& s : seen) {
      if (live_run.count(s->step) && static_cast<int>(recorded.size()) < kMessages) recorded.push_back(s);
    }
    return static_cast<int>(recorded.size()) >= kMessages;
  };
  ASSERT_TRUE(waitFor(m, matched, 90.0, 0.05)) << "sim_node or the live feature_node too slow: " << recorded.size()
                                               << " states with live features";
  live.shutdown();
  live_f.shutdown();
  {
    // Bag times 50 ms apart, so rosbag play paces the states like a live run would.
    rosbag::Bag bag(bag_path, rosbag::bagmode::Write);
    for (std::size_t i = 0; i < recorded.size(); ++i) bag.write("/live/state", ros::Time(1.0 + 0.05 * i), *recorded[i]);
  }

  // 2. Replay the bag into feature_node (namespace /replay) and collect what it publishes. The
  // replay nodes wait for a sim_description before they subscribe to states.
  ASSERT_TRUE(waitFor(m, [&] { return static_cast<bool>(sdesc); }, 10.0)) << "no /live/sim_description";
  EXPECT_FALSE(sdesc->robot_description.empty());
  EXPECT_FALSE(sdesc->robot_spec.empty());
  ros::Publisher replay_d = nh.advertise<humanoid_skills::SimDescription>("/replay/sim_description", 1, true);
  replay_d.publish(*sdesc);
  std::map<std::uint64_t, humanoid_skills::BatchFeatures::ConstPtr> live_features;
  ros::Subscriber sub = nh.subscribe<humanoid_skills::BatchFeatures>(
      "/replay/features", 200, [&](const humanoid_skills::BatchFeatures::ConstPtr& f) {
        std::lock_guard<std::mutex> l(m);
        live_features[f->step] = f;
      });
  std::map<std::uint64_t, int> frames;  // per state stamp (render_node copies the state's header)
  std::vector<visualization_msgs::MarkerArray::ConstPtr> marker_sets;
  ros::Subscriber img = nh.subscribe<sensor_msgs::Image>("/replay/image", 200, [&](const sensor_msgs::Image::ConstPtr& i) {
    std::lock_guard<std::mutex> l(m);
    ++frames[i->header.stamp.toNSec()];
    EXPECT_EQ(i->width, 160u);
    EXPECT_EQ(i->height, 120u);
  });
  ros::Subscriber mk = nh.subscribe<visualization_msgs::MarkerArray>(
      "/replay/markers", 200, [&](const visualization_msgs::MarkerArray::ConstPtr& a) {
        std::lock_guard<std::mutex> l(m);
        marker_sets.push_back(a);
      });
  ASSERT_TRUE(waitFor(m, [&] { return img.getNumPublishers() > 0 && mk.getNumPublishers() > 0 && sub.getNumPublishers() > 0; }, 30.0))
      << "render_node or feature_node of /replay not up";
  ros::WallDuration(1.0).sleep();  // let the nodes' subscriptions settle
  // --wait-for-subscribers waits for one subscriber (feature_node or render_node, whichever connects
  // first); --delay gives the other one time to connect before the first state.
  const std::string play = "rosbag play -q --wait-for-subscribers --delay=2 " + bag_path + " /live/state:=/replay/state";
  ASSERT_EQ(std::system(play.c_str()), 0) << play;
  ASSERT_TRUE(waitFor(m, [&] { return static_cast<int>(live_features.size()) >= kMessages; }, 30.0))
      << "feature_node published " << live_features.size() << " of " << kMessages;
  waitFor(m, [&] { return static_cast<int>(frames.size()) >= kMessages && static_cast<int>(marker_sets.size()) >= kMessages; }, 20.0);
  {
    std::lock_guard<std::mutex> l(m);
    EXPECT_EQ(static_cast<int>(frames.size()), kMessages) << "render_node frames of distinct states";
    for (const auto& s : recorded) EXPECT_EQ(frames[s->header.stamp.toNSec()], 1) << "frames of step " << s->step;
    EXPECT_EQ(static_cast<int>(marker_sets.size()), kMessages);
    for (const auto& a : marker_sets) {
      int fingers = 0;
      for (const auto& mm : a->markers) fingers += mm.ns == "finger_isdf";
      EXPECT_EQ(fingers, 40);
    }
  }

  // 3. The same computation offline, from the bag file.
  const YAML::Node cfg_yaml = loadYamlFile(config_file);
  const auto cfg = features::FeatureConfig::fromYaml(cfg_yaml, config_file);
  // The robot the sim described, and the same robot loaded from its files: the description is whole.
  const auto robot = *ros_bridge::simRobot(sdesc, "/live/sim_description", root).robot;
  const auto from_files = model::RobotModel::load(root + "/urdf/humanoid_full72.urdf", root + "/config/robots/humanoid.yaml");
  ASSERT_EQ(robot.links().size(), from_files.links().size());
  ASSERT_EQ(robot.fingerSegments().size(), from_files.fingerSegments().size());
  for (std::size_t k = 0; k < robot.joints().size(); ++k) {
    EXPECT_EQ(robot.joints()[k].name, from_files.joints()[k].name);
    EXPECT_EQ(robot.joints()[k].effort, from_files.joints()[k].effort);
  }
  EXPECT_EQ(sdesc->object_name, "cube");
  const auto catalog = model::ObjectCatalog::load(root + "/" + cfg_yaml["objects_file"].as<std::string>());
  reward::BatchScorer scorer(robot, catalog.get("cube"), cfg,
                             reward::RewardGraph::load(root + "/" + cfg_yaml["reward_graph"].as<std::string>()), root);
  rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
  int compared = 0;
  for (const rosbag::MessageInstance& mi : rosbag::View(bag)) {
    const auto s = mi.instantiate<humanoid_skills::BatchState>();
    ASSERT_TRUE(s);
    const reward::StateView v = reward::stateView(*s);
    ASSERT_EQ(scorer.check(v), "");
    reward::BatchFeaturesData offline;
    scorer.compute(v, offline);
    std::lock_guard<std::mutex> l(m);
    ASSERT_TRUE(live_features.count(s->step)) << "no features for step " << s->step;
    const auto& f = *live_features[s->step];
    EXPECT_EQ(f.representation_size, 44u);
    EXPECT_EQ(f.representation, offline.representation) << "step " << s->step;
    EXPECT_EQ(f.scores, offline.scores) << "step " << s->step;
    EXPECT_EQ(f.milestone_reward, offline.milestone_reward);
    EXPECT_EQ(f.reward, offline.reward);
    EXPECT_EQ(f.success, offline.success);
    EXPECT_EQ(f.finger_isdf, offline.finger_isdf);
    EXPECT_EQ(f.finger_isdf.size(), 2u * 40u);
    // The live run's features of this step: the state-only parts are the same numbers (the reward
    // graph's trackers saw the live run's earlier steps, the replay starts at the first recorded one).
    ASSERT_TRUE(live_run.count(s->step));
    EXPECT_EQ(f.representation, live_run[s->step]->representation) << "step " << s->step;
    EXPECT_EQ(f.scores, live_run[s->step]->scores) << "step " << s->step;
    EXPECT_EQ(f.finger_isdf, live_run[s->step]->finger_isdf) << "step " << s->step;
    EXPECT_EQ(f.milestone_reward, live_run[s->step]->milestone_reward) << "step " << s->step;
    EXPECT_EQ(f.done, offline.done);
    ++compared;
  }
  EXPECT_EQ(compared, kMessages);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_feature_replay");
  return RUN_ALL_TESTS();
}
