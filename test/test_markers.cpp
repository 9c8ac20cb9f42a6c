// gtest (no master): RViz markers of one env from messages alone (ros_bridge::MarkerBuilder):
// finger segments where their link frames put them, coloured by I(f); link origins coloured by
// the owner of their joint; the owner legend; nothing for a state of another robot.
#include <gtest/gtest.h>

#include "humanoid_skills/render/renderer.h"
#include "humanoid_skills/ros/markers.h"

#include <yaml-cpp/yaml.h>

#include <map>

using namespace humanoid_skills;

namespace {
const std::string kRoot = HS_PACKAGE_ROOT;

struct Fixture {
  model::RobotModel robot = model::RobotModel::load(kRoot + "/urdf/humanoid_full72.urdf", kRoot + "/config/robots/humanoid.yaml");
  humanoid_skills::BatchState state;
  humanoid_skills::BatchFeatures features;
  humanoid_skills::OwnerMap owners;
  std::size_t L, F, A;
  Fixture() {
    L = robot.links().size();
    F = robot.fingerSegments().size();
    A = robot.actuatedJoints().size();
    state.num_envs = 2;
    state.num_links = L;
    state.num_finger_segments = F;
    // Every link unrotated, link l of env e at (l / 100, e, 1).
    for (int e = 0; e < 2; ++e) {
      for (std::size_t l = 0; l < L; ++l) {
        for (float v : {0.01f * l, static_cast<float>(e), 1.f, 1.f, 0.f, 0.f, 0.f}) state.link_pose.push_back(v);
      }
    }
    state.finger_contact_force.assign(2 * F * 3, 0.f);
    features.num_envs = 2;
    features.num_finger_segments = F;
    for (int e = 0; e < 2; ++e) {
      for (std::size_t k = 0; k < F; ++k) features.finger_isdf.push_back(e == 1 ? static_cast<float>(k) / (F - 1) : 0.f);
    }
    owners.policies = {"grasp_fingers", "standup_body"};
    owners.num_envs = 2;
    owners.num_joints = A;
    for (int e = 0; e < 2; ++e) {
      for (std::size_t j = 0; j < A; ++j) owners.owner.push_back(j < A / 2 ? 0 : 1);
    }
  }
};

const visualization_msgs::Marker* find(const visualization_msgs::MarkerArray& a, const std::string& ns, int id) {
  for (const auto& m : a.markers) {
    if (m.ns == ns && m.id == id) return &m;
  }
  return nullptr;
}
}  // namespace

TEST(Markers, FingerSegmentsAtTheirPointsColouredByIsdf) {
  Fixture fx;
  ASSERT_EQ(fx.F, 40u);
  ros_bridge::MarkerBuilder b(fx.robot, "world");
  const auto a = b.build(fx.state, 1, &fx.features, &fx.owners);
  for (std::size_t k = 0; k < fx.F; ++k) {
    const auto* m = find(a, "finger_isdf", static_cast<int>(k));
    ASSERT_TRUE(m) << "segment " << k;
    const auto& seg = fx.robot.fingerSegments()[k];
    EXPECT_NEAR(m->pose.position.x, 0.01 * seg.link + seg.point.x(), 1e-5) << k;
    EXPECT_NEAR(m->pose.position.y, 1.0 + seg.point.y(), 1e-5) << k;
    EXPECT_NEAR(m->pose.position.z, 1.0 + seg.point.z(), 1e-5) << k;
    const double i = static_cast<double>(k) / (fx.F - 1);
    EXPECT_NEAR(m->color.r, i, 1e-6) << k;
    EXPECT_NEAR(m->color.b, 1.0 - i, 1e-6) << k;
    EXPECT_EQ(m->header.frame_id, "world");
  }
  // Env 0: every I(f) is 0 -> all blue.
  const auto a0 = b.build(fx.state, 0, &fx.features, &fx.owners);
  EXPECT_NEAR(find(a0, "finger_isdf", 7)->color.b, 1.0, 1e-6);
  EXPECT_NEAR(find(a0, "finger_isdf", 7)->pose.position.y, fx.robot.fingerSegments()[7].point.y(), 1e-5);
  // No features of this step: grey.
  const auto ag = b.build(fx.state, 1, nullptr, &fx.owners);
  EXPECT_NEAR(find(ag, "finger_isdf", 3)->color.r, find(ag, "finger_isdf", 3)->color.b, 1e-6);
}

TEST(Markers, LinksColouredByTheirOwnerAndLegendCountsJoints) {
  Fixture fx;
  ros_bridge::MarkerBuilder b(fx.robot, "world");
  const auto a = b.build(fx.state, 1, &fx.features, &fx.owners);
  const auto slots = render::EnvRenderer::linkSlots(fx.robot);
  int owned[2] = {0, 0}, unowned = 0;
  for (std::size_t l = 0; l < fx.L; ++l) {
    const auto* m = find(a, "owner", static_cast<int>(l));
    ASSERT_TRUE(m);
    EXPECT_NEAR(m->pose.position.x, 0.01 * l, 1e-6);
    const int owner = slots[l] < 0 ? -1 : (static_cast<std::size_t>(slots[l]) < fx.A / 2 ? 0 : 1);
    const cv::Scalar c = render::EnvRenderer::policyColour(owner);
    EXPECT_NEAR(m->color.r, c[2] / 255.0, 1e-6) << l;
    EXPECT_NEAR(m->color.g, c[1] / 255.0, 1e-6) << l;
    EXPECT_NEAR(m->color.b, c[0] / 255.0, 1e-6) << l;
    (owner < 0 ? unowned : owned[owner]) += 1;
  }
  EXPECT_GT(owned[0], 0);
  EXPECT_GT(owned[1], 0);
  EXPECT_GE(unowned, 1);  // the root link has no parent joint
  const auto* l0 = find(a, "owner_legend", 0);
  const auto* l1 = find(a, "owner_legend", 1);
  ASSERT_TRUE(l0 && l1);
  EXPECT_EQ(l0->text, "grasp_fingers: " + std::to_string(fx.A / 2) + " joints");
  EXPECT_EQ(l1->text, "standup_body: " + std::to_string(fx.A - fx.A / 2) + " joints");
  // Without an owner map every link is grey and there is no legend.
  const auto an = b.build(fx.state, 1, &fx.features, nullptr);
  EXPECT_FALSE(find(an, "owner_legend", 0));
  EXPECT_NEAR(find(an, "owner", 5)->color.r, 150 / 255.0, 1e-6);
}

TEST(Markers, StateOfAnotherRobotOrEnvGivesNothing) {
  Fixture fx;
  ros_bridge::MarkerBuilder b(fx.robot, "world");
  EXPECT_TRUE(b.build(fx.state, 2, &fx.features, &fx.owners).markers.empty());
  fx.state.num_links = fx.L - 1;
  EXPECT_TRUE(b.build(fx.state, 0, &fx.features, &fx.owners).markers.empty());
}

// The saved RViz config shows what the package publishes: the descriptions the sim sets, the
// topics render_node advertises (relative: rviz runs in the sim namespace) and the sim's frame.
TEST(ViewConfig, RvizConfigNamesThePublishedTopicsAndFrame) {
  const YAML::Node v = YAML::LoadFile(kRoot + "/config/view.rviz");
  const YAML::Node sim = YAML::LoadFile(kRoot + "/config/sim.yaml");
  const YAML::Node vm = v["Visualization Manager"];
  ASSERT_TRUE(vm);
  EXPECT_EQ(vm["Global Options"]["Fixed Frame"].as<std::string>(), sim["world_frame"].as<std::string>());
  std::map<std::string, std::string> by_class;
  for (const auto& d : vm["Displays"]) {
    const std::string c = d["Class"].as<std::string>();
    if (c == "rviz/RobotModel") by_class[c + ":" + d["Robot Description"].as<std::string>()] = d["Name"].as<std::string>();
    if (c == "rviz/MarkerArray") by_class[c] = d["Marker Topic"].as<std::string>();
    if (c == "rviz/Image") by_class[c] = d["Image Topic"].as<std::string>();
  }
  EXPECT_TRUE(by_class.count("rviz/RobotModel:robot_description"));
  EXPECT_TRUE(by_class.count("rviz/RobotModel:object_description"));
  EXPECT_EQ(by_class["rviz/MarkerArray"], "markers");
  EXPECT_EQ(by_class["rviz/Image"], "image");
}
