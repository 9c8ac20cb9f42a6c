// gtest (no master): the renderer draws the object and the robot where their projections say
// (pixel checks in small regions), and a written video reads back with its frame count and size.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/videoio.hpp>

#include "humanoid_skills/model/robot_model.h"
#include "humanoid_skills/render/renderer.h"

using namespace humanoid_skills;

namespace {
const std::string kRoot = HS_PACKAGE_ROOT;

struct Scene {
  model::RobotModel robot = model::RobotModel::load(kRoot + "/urdf/humanoid_full72.urdf", kRoot + "/config/robots/humanoid.yaml");
  model::RobotModel object = model::RobotModel::loadUrdf(kRoot + "/urdf/objects/cube.urdf");
  std::vector<float> links;
  float object_pose[7] = {0.9f, 0.0f, 0.06f, 1.f, 0.f, 0.f, 0.f};
  Scene() {
    auto frames = robot.forwardKinematics(std::vector<double>(robot.movingJoints().size(), 0.0));
    Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
    root.translation() = Eigen::Vector3d(0, 0, 1.0);  // standing, pelvis 1 m up
    for (const auto& f : frames) {
      const Eigen::Isometry3d w = root * f;
      const Eigen::Quaterniond q(w.linear());
      for (double v : {w.translation().x(), w.translation().y(), w.translation().z(), q.w(), q.x(), q.y(), q.z()}) {
        links.push_back(static_cast<float>(v));
      }
    }
  }
};

bool near(const cv::Vec3b& px, const cv::Scalar& c, int tol) {
  return std::abs(px[0] - c[0]) <= tol && std::abs(px[1] - c[1]) <= tol && std::abs(px[2] - c[2]) <= tol;
}
}  // namespace

TEST(Render, ObjectAndRobotWhereTheirProjectionsSay) {
  Scene s;
  render::EnvRenderer r(s.robot, &s.object);
  render::Overlay o;
  o.owner.assign(s.robot.actuatedJoints().size(), 0);  // every joint owned by policy 0
  const cv::Mat img = r.render(s.links.data(), s.object_pose, o);
  ASSERT_EQ(img.cols, r.camera().width);
  ASSERT_EQ(img.rows, r.camera().height);
  const Eigen::Vector3d root(0, 0, 1.0);
  // The cube's centre: drawn in the object colour (shaded by at most 35 %).
  const auto c = r.project(Eigen::Vector3d(0.9, 0.0, 0.06), root);
  ASSERT_TRUE(c);
  const cv::Vec3b obj = img.at<cv::Vec3b>(cvRound(c->y), cvRound(c->x));
  EXPECT_GT(obj[2], 150) << "red channel of the orange cube";
  EXPECT_GT(obj[2], obj[1]);
  EXPECT_GT(obj[1], obj[0]);
  // The torso (0.3 m above the pelvis origin): the colour of policy 0 (blue-dominant).
  const auto t = r.project(Eigen::Vector3d(0, 0, 1.25), root);
  ASSERT_TRUE(t);
  const cv::Vec3b body = img.at<cv::Vec3b>(cvRound(t->y), cvRound(t->x));
  EXPECT_GT(body[0], body[2]) << "policy 0's colour is blue-dominant";
  EXPECT_FALSE(near(body, render::EnvRenderer::backgroundColour(), 10));
  // A point high above the scene projects onto background.
  const auto sky = r.project(Eigen::Vector3d(-2.0, 2.0, 4.0), root);
  if (sky && sky->x >= 0 && sky->y >= 0 && sky->x < img.cols && sky->y < img.rows) {
    EXPECT_TRUE(near(img.at<cv::Vec3b>(cvRound(sky->y), cvRound(sky->x)), render::EnvRenderer::backgroundColour(), 2));
  }
  // Moved object: the old centre is no longer orange, the new one is.
  float moved[7] = {-0.9f, 0.6f, 0.06f, 1.f, 0.f, 0.f, 0.f};
  const cv::Mat img2 = r.render(s.links.data(), moved, o);
  const cv::Vec3b old_px = img2.at<cv::Vec3b>(cvRound(c->y), cvRound(c->x));
  EXPECT_FALSE(old_px[2] > 150 && old_px[2] > old_px[1] && old_px[1] > old_px[0]);
  const auto c2 = r.project(Eigen::Vector3d(-0.9, 0.6, 0.06), root);
  ASSERT_TRUE(c2);
  const cv::Vec3b new_px = img2.at<cv::Vec3b>(cvRound(c2->y), cvRound(c2->x));
  EXPECT_GT(new_px[2], 150);
  // An unowned link (owner -1) is grey.
  o.owner.assign(s.robot.actuatedJoints().size(), -1);
  const cv::Mat img3 = r.render(s.links.data(), s.object_pose, o);
  const cv::Vec3b grey = img3.at<cv::Vec3b>(cvRound(t->y), cvRound(t->x));
  EXPECT_LE(std::abs(grey[0] - grey[2]), 3);
}

TEST(Render, VideoReadsBackWithFrameCountAndSize) {
  const std::string path = (std::filesystem::temp_directory_path() / "hs_test_render" / "clip.avi").string();
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
  {
    render::VideoFile v(path, 20.0, cv::Size(320, 240));
    for (int k = 0; k < 7; ++k) v.write(cv::Mat(240, 320, CV_8UC3, cv::Scalar(20 * k, 100, 200)));
    EXPECT_FALSE(std::filesystem::exists(path)) << "renamed into place only when closed";
  }
  ASSERT_TRUE(std::filesystem::exists(path));
  cv::VideoCapture cap(path);
  ASSERT_TRUE(cap.isOpened());
  int frames = 0;
  cv::Mat f;
  while (cap.read(f)) {
    ++frames;
    EXPECT_EQ(f.cols, 320);
    EXPECT_EQ(f.rows, 240);
  }
  EXPECT_EQ(frames, 7);
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}
