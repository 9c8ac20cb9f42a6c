// rostest: a bag written by record.launch on the composed pipeline holds every expected topic
// (rosbag info --yaml) and reads back with rostopic echo -b.
#include <gtest/gtest.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/SwitchOwnership.h>
#include <ros/ros.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

#include "wait_for.h"

namespace {
std::string run(const std::string& cmd, int& rc) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  if (!p) {
    rc = -1;
    return out;
  }
  std::array<char, 4096> buf;
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), p.get())) > 0;) out.append(buf.data(), n);
  rc = pclose(p.release());
  return out;
}
}  // namespace

TEST(Record, BagListsEveryTopicAndReadsBack) {
  namespace fs = std::filesystem;
  ros::NodeHandle nh, pnh("~");
  std::string bag;
  ASSERT_TRUE(pnh.getParam("bag", bag));
  const auto started = fs::file_time_type::clock::now();
  std::mutex m;
  long states = 0;
  ros::Subscriber sub = nh.subscribe<humanoid_skills::BatchState>("state", 8, [&](const humanoid_skills::BatchState::ConstPtr&) {
    std::lock_guard<std::mutex> l(m);
    ++states;
  });
  ros::AsyncSpinner spinner(1);
  spinner.start();
  ASSERT_TRUE(humanoid_skills::test_util::waitFor(m, [&] { return states > 20; }, 60.0)) << "the composed loop does not step";
  // One ownership event: env 0 hands its body joints to the stand-up policy.
  ros::ServiceClient sw = nh.serviceClient<humanoid_skills::SwitchOwnership>("switch_ownership");
  ASSERT_TRUE(sw.waitForExistence(ros::Duration(20.0)));
  humanoid_skills::SwitchOwnership srv;
  srv.request.start_policies = {"grasp_fingers", "standup_body"};
  srv.request.stop_policies = {"grasp_all"};
  srv.request.strictness = humanoid_skills::SwitchOwnership::Request::STRICT;
  srv.request.env = 0;
  ASSERT_TRUE(sw.call(srv));
  ASSERT_TRUE(srv.response.ok) << srv.response.message;
  // rosbag record closes the bag (renames BAG.active to BAG) when its duration has passed.
  const bool closed = humanoid_skills::test_util::waitFor(m, [&] {
    std::error_code ec;
    return fs::exists(bag) && !fs::exists(bag + ".active") && fs::last_write_time(bag, ec) > started;
  }, 60.0, 0.2);
  ASSERT_TRUE(closed) << "no closed bag at " << bag;
  int rc = 0;
  const std::string info = run("rosbag info --yaml " + bag, rc);
  ASSERT_EQ(rc, 0) << info;
  const YAML::Node y = YAML::Load(info);
  std::set<std::string> topics;
  for (const auto& t : y["topics"]) {
    topics.insert(t["topic"].as<std::string>());
    EXPECT_GT(t["messages"].as<long>(), 0) << t["topic"].as<std::string>();
  }
  for (const std::string t : {"state", "state_joints", "features", "command", "sim_description", "feature_description",
                              "owner_map", "ownership_switch", "observation_layout", "policies/grasp_all/action",
                              "policies/grasp_fingers/action", "policies/standup_body/action"}) {
    EXPECT_TRUE(topics.count("/sim/" + t)) << "rosbag info lists no /sim/" << t << "\n" << info;
  }
  const std::string echo = run("rostopic echo -b " + bag + " -n 1 /sim/ownership_switch", rc);
  EXPECT_EQ(rc, 0) << echo;
  EXPECT_NE(echo.find("standup_body"), std::string::npos) << echo;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_record");
  return RUN_ALL_TESTS();
}
