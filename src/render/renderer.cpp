#include "humanoid_skills/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "humanoid_skills/common/pose_array.h"

namespace humanoid_skills::render {
namespace {

Eigen::Isometry3d poseAt(const float* p) { return poseFromArray(p); }

cv::Scalar scaled(const cv::Scalar& c, double k) { return {c[0] * k, c[1] * k, c[2] * k}; }

}  // namespace

cv::Scalar EnvRenderer::policyColour(int policy) {
  static const cv::Scalar palette[] = {{200, 120, 40}, {60, 170, 60}, {180, 60, 170}, {40, 60, 200}, {160, 160, 40}};
  if (policy < 0) return {150, 150, 150};
  return palette[policy % 5];
}

std::vector<Eigen::Vector3d> EnvRenderer::samplesOf(const model::Shape& s) {
  std::vector<Eigen::Vector3d> pts;
  const int ring = 16;
  auto sphereAt = [&](const Eigen::Vector3d& c, double r, double zmin, double zmax) {
    for (int i = 0; i <= 8; ++i) {
      const double th = M_PI * i / 8.0;
      const double z = r * std::cos(th);
      if (z < zmin * r - 1e-9 || z > zmax * r + 1e-9) continue;
      for (int k = 0; k < ring; ++k) {
        const double ph = 2 * M_PI * k / ring;
        pts.push_back(c + Eigen::Vector3d(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), z));
      }
    }
  };
  switch (s.type) {
    case model::Shape::Type::Box:
      for (int i = 0; i < 8; ++i) {
        pts.push_back(0.5 * Eigen::Vector3d((i & 1 ? 1 : -1) * s.size.x(), (i & 2 ? 1 : -1) * s.size.y(),
                                            (i & 4 ? 1 : -1) * s.size.z()));
      }
      break;
    case model::Shape::Type::Sphere:
      sphereAt(Eigen::Vector3d::Zero(), s.radius, -1, 1);
      break;
    case model::Shape::Type::Capsule:
      sphereAt(Eigen::Vector3d(0, 0, 0.5 * s.length), s.radius, 0, 1);
      sphereAt(Eigen::Vector3d(0, 0, -0.5 * s.length), s.radius, -1, 0);
      break;
    case model::Shape::Type::Cylinder:
      for (double z : {-0.5 * s.length, 0.5 * s.length}) {
        for (int k = 0; k < ring; ++k) {
          const double ph = 2 * M_PI * k / ring;
          pts.emplace_back(s.radius * std::cos(ph), s.radius * std::sin(ph), z);
        }
      }
      break;
    case model::Shape::Type::Convex:
      pts = s.vertices;
      break;
  }
  return pts;
}

EnvRenderer::EnvRenderer(const model::RobotModel& robot, const model::RobotModel* object, Camera camera)
    : robot_(robot), object_(object), cam_(camera) {
  for (std::size_t l = 0; l < robot_.links().size(); ++l) {
    for (const auto& sh : robot_.links()[l].shapes) shapes_.push_back({static_cast<int>(l), sh.pose, samplesOf(sh)});
  }
  if (object_ && !object_->links().empty()) {
    for (const auto& sh : object_->links()[0].shapes) shapes_.push_back({-1, sh.pose, samplesOf(sh)});
  }
  link_slot_ = linkSlots(robot_);
}

std::vector<int> EnvRenderer::linkSlots(const model::RobotModel& robot) {
  std::vector<int> out;
  const auto& act = robot.actuatedJoints();
  for (const auto& link : robot.links()) {
    int slot = -1;
    if (link.parent_joint >= 0) {
      const auto it = std::find(act.begin(), act.end(), link.parent_joint);
      if (it != act.end()) slot = static_cast<int>(it - act.begin());
    }
    out.push_back(slot);
  }
  return out;
}

EnvRenderer::View EnvRenderer::viewFor(const Eigen::Vector3d& root) const {
  Eigen::Vector3d target = cam_.target;
  if (cam_.follow_root) target += Eigen::Vector3d(root.x(), root.y(), 0.0);
  View v;
  v.eye = target + cam_.offset;
  const Eigen::Vector3d fwd = (target - v.eye).normalized();
  Eigen::Vector3d right = fwd.cross(Eigen::Vector3d::UnitZ());
  if (right.norm() < 1e-9) right = Eigen::Vector3d::UnitX();
  right.normalize();
  const Eigen::Vector3d down = fwd.cross(right);
  v.rot.row(0) = right.transpose();
  v.rot.row(1) = down.transpose();
  v.rot.row(2) = fwd.transpose();
  v.f = 0.5 * cam_.height / std::tan(0.5 * cam_.fov_deg * M_PI / 180.0);
  return v;
}

std::optional<cv::Point2d> EnvRenderer::projectWith(const View& v, const Eigen::Vector3d& w) const {
  const Eigen::Vector3d c = v.rot * (w - v.eye);
  if (c.z() < 0.05) return std::nullopt;
  return cv::Point2d(0.5 * cam_.width + v.f * c.x() / c.z(), 0.5 * cam_.height + v.f * c.y() / c.z());
}

std::optional<cv::Point2d> EnvRenderer::project(const Eigen::Vector3d& world, const Eigen::Vector3d& root) const {
  return projectWith(viewFor(root), world);
}

cv::Mat EnvRenderer::render(const float* link_pose, const float* object_pose, const Overlay& o) const {
  cv::Mat img(cam_.height, cam_.width, CV_8UC3, backgroundColour());
  const Eigen::Vector3d root = poseAt(link_pose).translation();
  const View v = viewFor(root);
  // Ground: a filled plane region and a 0.25 m grid around the root.
  const double cx = std::round(root.x() * 4) / 4, cy = std::round(root.y() * 4) / 4;
  std::vector<cv::Point> ground;
  for (const auto& corner : {Eigen::Vector3d(cx - 4, cy - 4, 0), Eigen::Vector3d(cx + 4, cy - 4, 0),
                             Eigen::Vector3d(cx + 4, cy + 4, 0), Eigen::Vector3d(cx - 4, cy + 4, 0)}) {
    if (auto p = projectWith(v, corner)) ground.emplace_back(*p);
  }
  if (ground.size() == 4) cv::fillConvexPoly(img, ground, cv::Scalar(200, 205, 200), cv::LINE_AA);
  for (int k = -12; k <= 12; ++k) {
    const double d = 0.25 * k;
    const auto a = projectWith(v, {cx + d, cy - 3, 0}), b = projectWith(v, {cx + d, cy + 3, 0});
    const auto c = projectWith(v, {cx - 3, cy + d, 0}), e = projectWith(v, {cx + 3, cy + d, 0});
    if (a && b) cv::line(img, *a, *b, cv::Scalar(170, 175, 170), 1, cv::LINE_AA);
    if (c && e) cv::line(img, *c, *e, cv::Scalar(170, 175, 170), 1, cv::LINE_AA);
  }
  // Shapes, far to near (painter's algorithm), each its projected hull with depth shading.
  struct Drawn {
    double depth;
    std::vector<cv::Point> hull;
    cv::Scalar colour;
  };
  std::vector<Drawn> drawn;
  drawn.reserve(shapes_.size());
  for (const auto& sh : shapes_) {
    if (sh.link < 0 && !object_pose) continue;
    const Eigen::Isometry3d frame = (sh.link >= 0 ? poseAt(link_pose + 7 * sh.link) : poseAt(object_pose)) * sh.pose;
    std::vector<cv::Point2f> px;
    double depth = 0;
    bool visible = true;
    for (const auto& p : sh.points) {
      const Eigen::Vector3d w = frame * p;
      const auto q = projectWith(v, w);
      if (!q) {
        visible = false;
        break;
      }
      px.emplace_back(static_cast<float>(q->x), static_cast<float>(q->y));
      depth += (v.rot * (w - v.eye)).z();
    }
    if (!visible || px.size() < 3) continue;
    depth /= px.size();
    std::vector<cv::Point2f> hull;
    cv::convexHull(px, hull);
    Drawn d{depth, {}, {}};
    for (const auto& h : hull) d.hull.emplace_back(cvRound(h.x), cvRound(h.y));
    int owner = -1;
    if (sh.link >= 0 && link_slot_[sh.link] >= 0 && link_slot_[sh.link] < static_cast<int>(o.owner.size())) {
      owner = o.owner[link_slot_[sh.link]];
    }
    d.colour = sh.link < 0 ? objectColour() : policyColour(owner);
    drawn.push_back(std::move(d));
  }
  std::sort(drawn.begin(), drawn.end(), [](const Drawn& a, const Drawn& b) { return a.depth > b.depth; });
  const double near = drawn.empty() ? 1.0 : drawn.back().depth, far = drawn.empty() ? 1.0 : drawn.front().depth;
  for (const auto& d : drawn) {
    const double k = far > near ? 1.0 - 0.35 * (d.depth - near) / (far - near) : 1.0;  // nearer: brighter
    cv::fillConvexPoly(img, d.hull, scaled(d.colour, k), cv::LINE_AA);
    cv::polylines(img, d.hull, true, scaled(d.colour, 0.55 * k), 1, cv::LINE_AA);
  }
  // Overlays.
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  const cv::Scalar ink(40, 40, 40);
  int y = 20;
  if (!o.title.empty()) {
    cv::putText(img, o.title, {10, y}, font, 0.5, ink, 1, cv::LINE_AA);
    y += 20;
  }
  if (o.step >= 0) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "step %ld   t = %.2f s", o.step, o.time_s);
    cv::putText(img, buf, {10, y}, font, 0.5, ink, 1, cv::LINE_AA);
    y += 20;
  }
  for (std::size_t k = 0; k < o.policies.size(); ++k) {
    cv::rectangle(img, cv::Rect(10, y - 10, 12, 12), policyColour(static_cast<int>(k)), cv::FILLED);
    cv::putText(img, o.policies[k], {28, y}, font, 0.45, ink, 1, cv::LINE_AA);
    y += 18;
  }
  int by = cam_.height - 12 - 16 * static_cast<int>(o.scores.size());
  for (const auto& [name, value] : o.scores) {
    const float val = std::clamp(value, 0.f, 1.f);
    cv::rectangle(img, cv::Rect(10, by - 9, 120, 10), cv::Scalar(255, 255, 255), cv::FILLED);
    cv::rectangle(img, cv::Rect(10, by - 9, static_cast<int>(120 * val), 10), cv::Scalar(80, 160, 80), cv::FILLED);
    cv::putText(img, name, {136, by}, font, 0.4, ink, 1, cv::LINE_AA);
    by += 16;
  }
  int my = 20;
  for (const auto& [name, passed] : o.milestones) {
    const cv::Scalar c = passed ? cv::Scalar(40, 150, 40) : cv::Scalar(150, 150, 150);
    cv::putText(img, (passed ? "+ " : "- ") + name, {cam_.width - 200, my}, font, 0.4, c, 1, cv::LINE_AA);
    my += 16;
  }
  return img;
}

VideoFile::VideoFile(const std::string& path, double fps, cv::Size size) : path_(path), size_(size) {
  const std::filesystem::path p(path);
  tmp_ = (p.parent_path() / ("." + p.stem().string() + ".tmp.avi")).string();
  if (!p.parent_path().empty()) std::filesystem::create_directories(p.parent_path());
  writer_.open(tmp_, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, size);
  if (!writer_.isOpened()) {
    throw std::runtime_error(path + ": OpenCV cannot open an MJPG AVI writer here; check the folder is writable");
  }
}

VideoFile::~VideoFile() {
  try {
    close();
  } catch (...) {
  }
}

void VideoFile::write(const cv::Mat& frame) {
  if (closed_) return;
  if (frame.size() == size_) {
    writer_.write(frame);
  } else {
    cv::Mat r;
    cv::resize(frame, r, size_);
    writer_.write(r);
  }
  ++frames_;
}

void VideoFile::close() {
  if (closed_) return;
  closed_ = true;
  writer_.release();
  std::filesystem::rename(tmp_, path_);
}

}  // namespace humanoid_skills::render
