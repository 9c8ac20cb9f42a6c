#pragma once
/// render (OpenCV, ROS-free): draws one env of a BatchState — every collision shape of the robot
/// and the object projected through a pinhole camera, with simple depth shading and a ground grid —
/// and overlays (step and time, interaction scores as bars, passed milestones, each link coloured
/// by the policy that owns its joint). VideoFile writes frames to an MJPG AVI that Debian's OpenCV
/// reads back, atomically (temp file, renamed on close).
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "humanoid_skills/model/robot_model.h"

namespace humanoid_skills::render {

struct Camera {
  Eigen::Vector3d offset{1.6, -2.0, 1.2};  ///< eye - target (m), world axes
  Eigen::Vector3d target{0.0, 0.0, 0.3};   ///< looked-at point; relative to the root's ground projection when follow_root
  bool follow_root = true;
  double fov_deg = 55.0;                   ///< vertical field of view
  int width = 640, height = 480;
};

struct Overlay {
  long step = -1;                                       ///< < 0: not drawn
  double time_s = -1.0;
  std::vector<std::pair<std::string, float>> scores;    ///< drawn as bars (value clamped to [0, 1])
  std::vector<std::pair<std::string, bool>> milestones; ///< passed ones marked
  std::vector<std::string> policies;                    ///< owner index -> name (legend)
  std::vector<int> owner;                               ///< per actuated joint: policy index (empty: none)
  std::string title;
};

class EnvRenderer {
 public:
  EnvRenderer(const model::RobotModel& robot, const model::RobotModel* object, Camera camera = {});
  /// link_pose: L x 7 (origin, quaternion w x y z), world; object_pose: 7 (may be null).
  cv::Mat render(const float* link_pose, const float* object_pose, const Overlay& overlay) const;
  /// Pixel of a world point for the camera placed for this root position (tests, markers); empty
  /// when the point is behind the camera.
  std::optional<cv::Point2d> project(const Eigen::Vector3d& world, const Eigen::Vector3d& root) const;
  const Camera& camera() const { return cam_; }
  static cv::Scalar objectColour() { return {40, 140, 250}; }  // BGR orange
  static cv::Scalar policyColour(int policy);                   ///< -1: unowned / not actuated
  static cv::Scalar backgroundColour() { return {235, 225, 215}; }
  /// Per link of `robot`: the actuated slot (BatchCommand order) of its parent joint, or -1 (the
  /// root, fixed and passive joints); a link is drawn in the colour of that slot's owner.
  static std::vector<int> linkSlots(const model::RobotModel& robot);

 private:
  struct ShapeSamples {
    int link = -1;  ///< robot link, -1 for the object
    Eigen::Isometry3d pose;                  ///< shape frame in its link frame
    std::vector<Eigen::Vector3d> points;     ///< surface samples, shape frame
  };
  struct View {
    Eigen::Matrix3d rot;  ///< world -> camera (x right, y down, z forward)
    Eigen::Vector3d eye;
    double f;
  };
  View viewFor(const Eigen::Vector3d& root) const;
  std::optional<cv::Point2d> projectWith(const View& v, const Eigen::Vector3d& world) const;
  static std::vector<Eigen::Vector3d> samplesOf(const model::Shape& s);

  const model::RobotModel& robot_;
  const model::RobotModel* object_;
  Camera cam_;
  std::vector<ShapeSamples> shapes_;
  std::vector<int> link_slot_;  ///< per link: actuated slot of its parent joint, or -1
};

/// An MJPG AVI written to `path`.tmp and renamed to `path` by close() (and the destructor).
class VideoFile {
 public:
  /// Throws std::runtime_error naming the file when OpenCV cannot open a writer.
  VideoFile(const std::string& path, double fps, cv::Size size);
  ~VideoFile();
  VideoFile(const VideoFile&) = delete;
  VideoFile& operator=(const VideoFile&) = delete;
  /// Frames of another size are resized to the video's.
  void write(const cv::Mat& frame);
  void close();
  long frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  cv::Size size_;
  cv::VideoWriter writer_;
  long frames_ = 0;
  bool closed_ = false;
};

}  // namespace humanoid_skills::render
