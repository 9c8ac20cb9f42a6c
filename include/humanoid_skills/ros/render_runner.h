#pragma once
/// RenderRunner (render_node / RenderNodelet): draws one env of every `state` (render::EnvRenderer)
/// with the features of the same step (scores, passed milestones) and the latched owner map;
/// publishes `image` (sensor_msgs/Image, bgr8) every `publish_every` states, appends a frame to an
/// MJPG AVI every `frame_every` states when `video` is set, and writes a PNG every `png_every`
/// states into `png_dir`. A state is drawn when the features of its step have arrived (at once when
/// no feature publisher is connected), so every state gives one frame with its own scores. Works
/// the same live and fed by `rosbag play`. Every `markers_every` states (0: never) it also publishes
/// `markers` (visualization_msgs/MarkerArray, frame `frame_id`) for RViz: finger segments coloured
/// by I(f) and link origins coloured by their owner (ros_bridge::MarkerBuilder). With `best_png`
/// set it keeps, in that file, the frame of the env's highest `best_score` so far (a score name of
/// feature_description, or "success"), e.g. the closest grasp of an evaluation.
#include <humanoid_skills/BatchFeatures.h>
#include <humanoid_skills/BatchState.h>
#include <humanoid_skills/FeatureDescription.h>
#include <humanoid_skills/OwnerMap.h>
#include <ros/ros.h>

#include <map>
#include <memory>
#include <mutex>

#include "humanoid_skills/render/renderer.h"
#include "humanoid_skills/ros/markers.h"
#include "humanoid_skills/ros/sim_robot.h"

namespace humanoid_skills::ros_bridge {

class RenderRunner {
 public:
  /// Built once the sim has described its robot (WhenSimDescribed; the robot comes from `sim`).
  RenderRunner(ros::NodeHandle nh, ros::NodeHandle pnh, const SimRobot& sim);
  ~RenderRunner();

 private:
  void onState(const humanoid_skills::BatchState::ConstPtr& s);
  void onFeatures(const humanoid_skills::BatchFeatures::ConstPtr& f);
  void draw(const humanoid_skills::BatchState::ConstPtr& s);  ///< under mutex_

  int env_ = 0, publish_every_ = 1, frame_every_ = 5, png_every_ = 0, markers_every_ = 1;
  std::string png_dir_, best_png_, best_score_;
  std::string root_, object_urdf_;  ///< package root; the object URDF drawn
  render::Camera cam_;
  void useObject(const std::string& urdf);  ///< (re)load the drawn object and the renderer
  double best_value_ = -1e300;
  std::shared_ptr<const model::RobotModel> robot_;
  std::unique_ptr<model::RobotModel> object_;
  std::unique_ptr<render::EnvRenderer> renderer_;
  std::unique_ptr<render::VideoFile> video_;
  std::unique_ptr<MarkerBuilder> markers_;
  std::mutex mutex_;
  std::map<std::uint64_t, humanoid_skills::BatchFeatures::ConstPtr> features_;  ///< recent, by step
  std::map<std::uint64_t, humanoid_skills::BatchState::ConstPtr> pending_;  ///< states waiting for their features
  humanoid_skills::FeatureDescription::ConstPtr fdesc_;
  humanoid_skills::OwnerMap::ConstPtr owners_;
  long states_ = 0;
  ros::Publisher image_pub_, markers_pub_;
  ros::Subscriber state_sub_, features_sub_, fdesc_sub_, owner_sub_;
};

}  // namespace humanoid_skills::ros_bridge
