// rostest: the composed run's stage counts (composed_eval_node's episodes.csv) against a bag of the
// same run: each env's first episode counted again from the recorded states, features and
// ownership switches with the plain rules of docs/method.md "Composed evaluation", and the owner of
// every joint before the first switch and at the end.
#include <gtest/gtest.h>
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/OwnerMap.h>
#include <humanoid_skills/OwnershipSwitch.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {
namespace fs = std::filesystem;

struct Row {
  int grasped = 0, switched = 0, held_at_end = 0;
  long grasp_step = -1, lost_step = -1;
};

std::map<int, Row> readEpisodes(const std::string& path) {
  std::map<int, Row> out;
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);  // env,steps,grasped,grasp_step,switched,switch_step,stood,stood_at_end,walked_m,held_at_end,lost_step,success
  while (std::getline(f, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    if (c.size() < 12) continue;
    Row r;
    r.grasped = std::stoi(c[2]);
    r.grasp_step = std::stol(c[3]);
    r.switched = std::stoi(c[4]);
    r.held_at_end = std::stoi(c[9]);
    r.lost_step = std::stol(c[10]);
    out[std::stoi(c[0])] = r;
  }
  return out;
}
}  // namespace

TEST(ComposeHeld, TheStageCountsAgreeWithTheBag) {
  ros::NodeHandle pnh("~");
  std::string bag_path, eval_dir;
  ASSERT_TRUE(pnh.getParam("bag", bag_path));
  ASSERT_TRUE(pnh.getParam("eval_dir", eval_dir));
  const std::string csv = eval_dir + "/episodes.csv";
  const auto deadline = ros::WallTime::now() + ros::WallDuration(240.0);
  while (!fs::exists(csv) && ros::WallTime::now() < deadline) ros::WallDuration(0.5).sleep();
  ASSERT_TRUE(fs::exists(csv)) << "composed_eval_node wrote no " << csv;
  // Let the recorder take the last messages, then stop it so that it closes the bag.
  ros::WallDuration(3.0).sleep();
  const int killed = std::system("rosnode kill /record_sim");
  ASSERT_EQ(killed, 0) << "rosnode kill /record_sim failed";
  const auto closing = ros::WallTime::now() + ros::WallDuration(30.0);
  while ((!fs::exists(bag_path) || fs::exists(bag_path + ".active")) && ros::WallTime::now() < closing) {
    ros::WallDuration(0.2).sleep();
  }
  ASSERT_TRUE(fs::exists(bag_path)) << "the recorder left no " << bag_path;

  rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
  std::map<std::uint64_t, humanoid_skills::BatchState::ConstPtr> states;
  std::map<std::uint64_t, humanoid_skills::BatchFeatures::ConstPtr> features;
  std::vector<humanoid_skills::OwnershipSwitch::ConstPtr> switches;
  std::vector<humanoid_skills::OwnerMap::ConstPtr> owner_maps;
  for (const rosbag::MessageInstance& mi : rosbag::View(bag)) {
    if (auto s = mi.instantiate<humanoid_skills::BatchState>()) states[s->step] = s;
    if (auto f = mi.instantiate<humanoid_skills::BatchFeatures>()) features[f->step] = f;
    if (auto w = mi.instantiate<humanoid_skills::OwnershipSwitch>()) switches.push_back(w);
    if (auto o = mi.instantiate<humanoid_skills::OwnerMap>()) owner_maps.push_back(o);
  }
  ASSERT_FALSE(states.empty());
  EXPECT_EQ(states.begin()->first, 0u) << "the bag must hold the run from its first state (state 0 waits for it)";
  ASSERT_GE(states.rbegin()->first, 300u);

  // Per env, its first episode: from state 0 to the state before its next episode start.
  const auto rows = readEpisodes(csv);
  const unsigned n = states.begin()->second->num_envs;
  ASSERT_EQ(rows.size(), n);
  std::set<std::uint32_t> switched;
  for (const auto& w : switches) {
    if (w->trigger != "episode_start" && w->step <= 300) switched.insert(w->env);
  }
  int held = 0, grasped = 0;
  for (unsigned e = 0; e < n; ++e) {
    Row mine;
    bool was_held = false;
    for (const auto& [step, s] : states) {
      if (step > 0 && s->episode_start[e]) break;
      if (step > 300) break;  // the evaluation's last state (max_steps 301)
      const auto f = features.find(step);
      ASSERT_NE(f, features.end()) << "no features of step " << step << " in the bag";
      const bool grasp = f->second->success[e] != 0;
      const long k = static_cast<long>(s->episode_step[e]);
      if (grasp && !mine.grasped) {
        mine.grasped = 1;
        mine.grasp_step = k;
      }
      // Lost: the first step of a loss that lasts to the end (a regained grasp clears it).
      if (mine.grasped && !grasp && mine.lost_step < 0) mine.lost_step = k;
      if (grasp) mine.lost_step = -1;
      const double object_z = s->object_pose[e * 7 + 2];
      const unsigned object_ground = s->contact_points[e * 3 + 2];
      was_held = grasp && object_ground == 0 && object_z >= 0.5;
    }
    mine.held_at_end = was_held;
    mine.switched = switched.count(e);
    const Row& theirs = rows.at(static_cast<int>(e));
    EXPECT_EQ(theirs.grasped, mine.grasped) << "env " << e;
    EXPECT_EQ(theirs.grasp_step, mine.grasp_step) << "env " << e;
    EXPECT_EQ(theirs.switched, mine.switched) << "env " << e;
    EXPECT_EQ(theirs.lost_step, mine.lost_step) << "env " << e;
    EXPECT_EQ(theirs.held_at_end, mine.held_at_end) << "env " << e;
    held += mine.held_at_end;
    grasped += mine.grasped;
  }
  std::printf("bag: %u envs, %d grasped, %zu switched, %d holding the object at the end\n", n, grasped, switched.size(), held);
  EXPECT_GT(grasped, 0) << "no env grasped in 300 steps: the check above compared nothing";

  // Owners: before the first switch every joint is the grasp phase's; at the end an env the rules
  // handed to the stand-up policy (its last rule switch grasp_to_standup) has none of them.
  ASSERT_GE(owner_maps.size(), 1u);
  const std::set<std::string> grasp_phase{"grasp_hand", "grasp_rest"};
  auto ownerOf = [](const humanoid_skills::OwnerMap& o, unsigned e, unsigned j) {
    return o.policies.at(o.owner.at(e * o.num_joints + j));
  };
  const auto& first = *owner_maps.front();
  for (unsigned e = 0; e < first.num_envs; ++e) {
    for (unsigned j = 0; j < first.num_joints; ++j) EXPECT_EQ(grasp_phase.count(ownerOf(first, e, j)), 1u) << e << " " << j;
  }
  std::map<std::uint32_t, std::string> last_rule;
  for (const auto& w : switches) {
    if (w->trigger == "grasp_to_standup" || w->trigger == "object_lost") last_rule[w->env] = w->trigger;
  }
  const auto& last = *owner_maps.back();
  for (unsigned e = 0; e < last.num_envs; ++e) {
    const bool standing = last_rule.count(e) && last_rule[e] == "grasp_to_standup";
    for (unsigned j = 0; j < last.num_joints; ++j) {
      EXPECT_EQ(grasp_phase.count(ownerOf(last, e, j)) == 0, standing) << "env " << e << " joint " << j << ": " << ownerOf(last, e, j);
    }
  }
  bag.close();
  if (!::testing::Test::HasFailure()) {  // a failure leaves the bag and the files to look at
    fs::remove(bag_path);
    fs::remove_all(eval_dir);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_compose_held");
  return RUN_ALL_TESTS();
}
