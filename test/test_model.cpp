// gtest (no master): the robot description, the URDF generator and RobotModel.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/model/object_spec.h"
#include "humanoid_skills/model/robot_model.h"

namespace fs = std::filesystem;
using namespace humanoid_skills;
using model::JointGroup;
using model::RobotModel;

namespace {
const std::string kRoot = HS_PACKAGE_ROOT;
std::string path(const std::string& rel) { return kRoot + "/" + rel; }
std::string urdfOf(const std::string& variant) { return path("urdf/humanoid_" + variant + ".urdf"); }
const std::string kYaml = path("config/robots/humanoid.yaml");

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Expects `fn` to throw ModelLoadError whose message contains every needle.
template <class F>
void expectLoadError(F fn, const std::vector<std::string>& needles) {
  try {
    fn();
    FAIL() << "expected ModelLoadError";
  } catch (const ModelLoadError& e) {
    for (const auto& n : needles) EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(RobotModel, Full72Counts) {
  const RobotModel m = RobotModel::load(urdfOf("full72"), kYaml);
  EXPECT_EQ(m.variant(), "full72");
  EXPECT_EQ(m.joints().size(), 72u);
  EXPECT_EQ(m.actuatedJoints().size(), 72u);
  EXPECT_EQ(m.links().size(), 73u);
  EXPECT_EQ(m.group(JointGroup::Body).size(), 32u);
  EXPECT_EQ(m.group(JointGroup::LeftFingers).size(), 20u);
  EXPECT_EQ(m.group(JointGroup::RightFingers).size(), 20u);
  EXPECT_EQ(m.fingerSegments().size(), 40u);
  EXPECT_EQ(m.hands().size(), 2u);
  EXPECT_EQ(m.ftSensorLinks().size(), 4u);
  EXPECT_EQ(m.links()[0].name, "pelvis");
  EXPECT_FALSE(m.fixedBase());
  // Body joints come first, in the YAML's order.
  EXPECT_EQ(m.joints()[0].name, "abdomen_x");
  for (int i = 0; i < 32; ++i) EXPECT_EQ(m.joints()[i].group, JointGroup::Body) << i;
  // Human-like size (docs/method.md §1): mass about 50 kg, height about 1.5 m, hand about 0.18 m.
  EXPECT_NEAR(m.totalMass(), 50.0, 5.0);
  const auto frames = m.forwardKinematics(std::vector<double>(72, 0.0));
  double top = -1e9, bottom = 1e9;
  for (std::size_t i = 0; i < m.links().size(); ++i) {
    for (const auto& s : m.links()[i].shapes) {
      const Eigen::Vector3d c = (frames[i] * s.pose).translation();
      top = std::max(top, c.z() + s.radius + (s.type == model::Shape::Type::Box ? s.size.z() / 2 : 0));
      bottom = std::min(bottom, c.z() - s.radius - (s.type == model::Shape::Type::Box ? s.size.z() / 2 : 0));
    }
  }
  EXPECT_NEAR(top - bottom, 1.5, 0.08);
  EXPECT_DOUBLE_EQ(m.handLength(), 0.18);
  // Finger segment data: unit inward normals, sample point inside the segment's capsule.
  for (const auto& s : m.fingerSegments()) {
    EXPECT_NEAR(s.normal.norm(), 1.0, 1e-12);
    ASSERT_EQ(m.links()[s.link].shapes.size(), 1u);
    const auto& cap = m.links()[s.link].shapes[0];
    EXPECT_LT((cap.pose.translation() - s.point).norm(), 1e-8);
    EXPECT_EQ(m.links()[s.link].parent_joint, s.joint);
  }
}

TEST(RobotModel, VariantCounts) {
  const RobotModel p = RobotModel::load(urdfOf("passive32"), kYaml);
  EXPECT_EQ(p.joints().size(), 72u);
  EXPECT_EQ(p.actuatedJoints().size(), 32u);
  EXPECT_EQ(p.fingerSegments().size(), 40u);
  for (int j : p.group(JointGroup::LeftFingers)) {
    EXPECT_FALSE(p.joints()[j].actuated());
    EXPECT_GT(p.joints()[j].damping, 0.0);
  }
  const RobotModel n = RobotModel::load(urdfOf("nofingers32"), kYaml);
  EXPECT_EQ(n.joints().size(), 32u);
  EXPECT_EQ(n.actuatedJoints().size(), 32u);
  EXPECT_EQ(n.links().size(), 33u);
  EXPECT_TRUE(n.fingerSegments().empty());
  EXPECT_EQ(n.hands().size(), 2u);
  // The same body joints in the same order in every variant.
  for (int i = 0; i < 32; ++i) EXPECT_EQ(n.joints()[i].name, p.joints()[i].name);
}

TEST(RobotModel, HingeFrameMatchesFk) {
  // FK with q puts each child frame at parent * origin * Rot(axis, q).
  const RobotModel m = RobotModel::load(urdfOf("full72"), kYaml);
  std::vector<double> q(72, 0.0);
  q[m.jointIndex("l_knee")] = 1.0;
  const auto f = m.forwardKinematics(q);
  const int shin = m.linkIndex("l_shin"), thigh = m.linkIndex("l_thigh");
  const Eigen::Isometry3d rel = f[thigh].inverse() * f[shin];
  EXPECT_NEAR(Eigen::AngleAxisd(rel.linear()).angle(), 1.0, 1e-9);
}

TEST(RobotModel, InvalidInputsNameTheProblem) {
  expectLoadError([] { RobotModel::loadUrdf(path("urdf/does_not_exist.urdf")); }, {"does_not_exist.urdf", "cannot open"});
  expectLoadError([] { RobotModel::loadUrdf(path("test/fixtures/malformed_invalid.urdf")); },
                  {"malformed_invalid.urdf", "malformed XML"});
  expectLoadError([] { RobotModel::loadUrdf(path("test/fixtures/prismatic_invalid.urdf")); },
                  {"slide", "prismatic", "unsupported joint type"});
  expectLoadError([] { RobotModel::loadUrdf(path("test/fixtures/no_inertial_invalid.urdf")); },
                  {"tip", "inertial"});
  // A variant that contradicts its YAML: the passive URDF loaded as full72.
  expectLoadError([] { RobotModel::load(urdfOf("passive32"), kYaml, "full72"); },
                  {"humanoid_passive32.urdf", "full72", "effort", "regenerate"});
  expectLoadError([] { RobotModel::load(urdfOf("full72"), kYaml, "nofingers32"); }, {"joints", "nofingers32"});
  expectLoadError([] { RobotModel::load(urdfOf("full72"), kYaml, "bogus"); }, {"unknown robot variant", "full72"});
}

TEST(RobotModel, InvalidRobotYaml) {
  const fs::path dir = fs::temp_directory_path() / "hs_test_model_yaml";
  fs::create_directories(dir);
  std::string yaml = slurp(kYaml);
  // Wrong actuated count for a variant.
  std::string bad = yaml;
  bad.replace(bad.find("actuated_joints: 72"), 19, "actuated_joints: 70");
  std::ofstream(dir / "bad_count.yaml") << bad;
  expectLoadError([&] { RobotModel::load(urdfOf("full72"), (dir / "bad_count.yaml").string(), "full72"); },
                  {"actuated_joints", "70", "72"});
  std::ofstream(dir / "garbage.yaml") << "links: [unclosed\n";
  expectLoadError([&] { model::RobotSpec::load((dir / "garbage.yaml").string()); }, {"garbage.yaml", "malformed YAML"});
}

TEST(Urdf, GeneratedFilesAreUpToDate) {
  const fs::path out = fs::temp_directory_path() / "hs_test_generated_urdf";
  fs::remove_all(out);
  const std::string cmd = std::string(HS_GENERATOR) + " " + kYaml + " " + path("config/objects.yaml") + " " +
                          out.string() + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  int compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), out);
    const fs::path committed = fs::path(kRoot) / "urdf" / rel;
    ASSERT_TRUE(fs::exists(committed)) << committed << " is missing: run `make urdf`";
    EXPECT_EQ(slurp(e.path()), slurp(committed)) << committed << " is stale: run `make urdf` and commit";
    ++compared;
  }
  EXPECT_EQ(compared, 3 + 9 + 4);  // 3 robots, 9 objects, 4 meshes
}

TEST(Urdf, EveryFilePassesCheckUrdf) {
  std::vector<std::string> files;
  for (const auto& v : {"full72", "passive32", "nofingers32"}) files.push_back(urdfOf(v));
  for (const auto& e : fs::directory_iterator(path("urdf/objects"))) files.push_back(e.path().string());
  ASSERT_EQ(files.size(), 12u);
  for (const auto& f : files) {
    const std::string cmd = "check_urdf " + f + " > /dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << "check_urdf failed on " << f;
  }
}

TEST(Objects, CatalogShapesAndMasses) {
  const auto cat = model::ObjectCatalog::load(path("config/objects.yaml"));
  EXPECT_EQ(cat.objects.size(), 9u);
  for (const auto& name : {"cube", "cube_small", "sphere", "cuboid", "cylinder", "tetrahedron", "octahedron", "icosahedron", "torus"}) {
    const auto& o = cat.get(name);
    EXPECT_GT(o.mass.mass, 0.05) << name;
    EXPECT_LT(o.mass.mass, 1.0) << name;
    EXPECT_FALSE(o.mesh_triangles.empty()) << name;
    // Closed, outward mesh: positive volume close to the analytic one (within tessellation error).
    model::Shape mesh;
    mesh.type = model::Shape::Type::Convex;
    mesh.vertices = o.mesh_vertices;
    mesh.triangles = o.mesh_triangles;
    EXPECT_NEAR(model::shapeVolume(mesh), o.mass.mass / cat.density, 0.05 * o.mass.mass / cat.density) << name;
  }
  EXPECT_EQ(cat.get("tetrahedron").mesh_triangles.size(), 4u);
  EXPECT_EQ(cat.get("octahedron").mesh_triangles.size(), 8u);
  EXPECT_EQ(cat.get("icosahedron").mesh_triangles.size(), 20u);
  EXPECT_EQ(cat.get("cube").mesh_triangles.size(), 12u);
  EXPECT_THROW(cat.get("banana"), ModelLoadError);
}

TEST(Objects, ObjectUrdfLoadsAsOneLink) {
  for (const auto& name : {"cube", "tetrahedron", "torus"}) {
    const RobotModel o = RobotModel::loadUrdf(path(std::string("urdf/objects/") + name + ".urdf"));
    ASSERT_EQ(o.links().size(), 1u);
    EXPECT_TRUE(o.joints().empty());
    EXPECT_FALSE(o.links()[0].shapes.empty());
  }
  const RobotModel t = RobotModel::loadUrdf(path("urdf/objects/torus.urdf"));
  EXPECT_EQ(t.links()[0].shapes.size(), 16u);
  for (const auto& s : t.links()[0].shapes) EXPECT_EQ(s.type, model::Shape::Type::Capsule);
  const RobotModel tet = RobotModel::loadUrdf(path("urdf/objects/tetrahedron.urdf"));
  EXPECT_EQ(tet.links()[0].shapes[0].type, model::Shape::Type::Convex);
  EXPECT_EQ(tet.links()[0].shapes[0].vertices.size(), 4u);
}

TEST(RobotModel, PalmPointLiesOnThePalmsInnerFaceAndItsNormalPointsOutOfIt) {
  // Hand-object proximity reads I(h) at the palm point: it must be on the palm's surface, on the
  // face the palm normal leaves, so that a palm touching the object reads I(h) = 1 (docs/method.md §4).
  for (const char* variant : {"full72", "nofingers32"}) {
    const auto robot = model::RobotModel::load(kRoot + "/urdf/humanoid_" + variant + ".urdf", kRoot + "/config/robots/humanoid.yaml");
    ASSERT_EQ(robot.hands().size(), 2u) << variant;
    for (const auto& h : robot.hands()) {
      const auto& shapes = robot.links()[h.link].shapes;
      ASSERT_FALSE(shapes.empty());
      const model::Shape& box = shapes[0];
      ASSERT_EQ(box.type, model::Shape::Type::Box) << variant;
      const Eigen::Vector3d p = box.pose.inverse() * h.point;         // in the box frame
      const Eigen::Vector3d n = box.pose.linear().transpose() * h.normal;
      const Eigen::Vector3d half = box.size / 2;
      // Inside or on the box in every axis, on the face along the normal.
      for (int a = 0; a < 3; ++a) EXPECT_LE(std::abs(p[a]), half[a] + 1e-9) << variant << " axis " << a;
      int axis = 0;
      n.cwiseAbs().maxCoeff(&axis);
      EXPECT_NEAR(std::abs(n[axis]), 1.0, 1e-9);
      EXPECT_NEAR(p[axis], (n[axis] > 0 ? 1 : -1) * half[axis], 1e-9) << variant << ": the point is not on the face the normal leaves";
    }
  }
}
