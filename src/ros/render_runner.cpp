#include "humanoid_skills/ros/render_runner.h"

#include <sensor_msgs/Image.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/ros/param_loading.h"
#include "humanoid_skills/ros/state_check.h"

namespace humanoid_skills::ros_bridge {

RenderRunner::RenderRunner(ros::NodeHandle nh, ros::NodeHandle pnh, const SimRobot& sim) {
  const std::string ns = pnh.getNamespace();
  applyScenario(pnh, "render");
  checkKnownKeys(paramsAsYaml(pnh),
                 {"env", "publish_every", "frame_every", "png_every", "markers_every", "frame_id", "png_dir", "best_png",
                  "best_score", "width", "height", "object_urdf", "video", "fps", "scenario_file", "package_root"},
                 ns);
  const std::string root = packageRoot(pnh);
  auto path = [&](const std::string& key, const std::string& fallback) { return packagePath(pnh, key, fallback, root); };
  pnh.param("env", env_, 0);
  pnh.param("publish_every", publish_every_, 1);
  pnh.param("frame_every", frame_every_, 5);
  pnh.param("png_every", png_every_, 0);
  pnh.param("markers_every", markers_every_, publish_every_);
  std::string frame;
  pnh.param<std::string>("frame_id", frame, "world");
  png_dir_ = path("png_dir", "output/frames");
  pnh.param<std::string>("best_png", best_png_, "");
  if (!best_png_.empty()) best_png_ = resolvePath(best_png_, root);
  pnh.param<std::string>("best_score", best_score_, "finger_object_proximity");
  render::Camera& cam = cam_;
  pnh.param("width", cam.width, cam.width);
  pnh.param("height", cam.height, cam.height);
  if (env_ < 0 || publish_every_ < 1 || frame_every_ < 1 || png_every_ < 0 || markers_every_ < 0 || cam.width < 16 ||
      cam.height < 16) {
    throw ConfigError(ns + ": env >= 0, publish_every >= 1, frame_every >= 1, png_every >= 0, markers_every >= 0 and "
                      "an image of at least 16 x 16 are required");
  }
  robot_ = sim.robot;
  root_ = root;
  useObject(path("object_urdf", "urdf/objects/cube.urdf"));
  markers_ = std::make_unique<MarkerBuilder>(*robot_, frame);
  std::string video;
  pnh.param<std::string>("video", video, "");
  double fps = 40.0;
  pnh.param("fps", fps, fps);
  if (!video.empty()) {
    video = resolvePath(video, root);
    video_ = std::make_unique<render::VideoFile>(video, fps, cv::Size(cam.width, cam.height));
  }
  image_pub_ = nh.advertise<sensor_msgs::Image>("image", 2);
  if (markers_every_ > 0) markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("markers", 2);
  const auto hints = ros::TransportHints().tcpNoDelay();
  features_sub_ = nh.subscribe("features", 16, &RenderRunner::onFeatures, this, hints);
  fdesc_sub_ = nh.subscribe<humanoid_skills::FeatureDescription>(
      "feature_description", 1, [this](const humanoid_skills::FeatureDescription::ConstPtr& d) {
        std::lock_guard<std::mutex> l(mutex_);
        fdesc_ = d;
        // Draw the object the features describe (a scenario may use another than object_urdf's).
        const std::string urdf = resolvePath("urdf/objects/" + d->object_name + ".urdf", root_);
        if (!d->object_name.empty() && urdf != object_urdf_ && std::filesystem::exists(urdf)) {
          ROS_INFO("render_node: drawing the object of feature_description, %s (was %s)", urdf.c_str(), object_urdf_.c_str());
          useObject(urdf);
        }
      });
  owner_sub_ = nh.subscribe<humanoid_skills::OwnerMap>("owner_map", 1, [this](const humanoid_skills::OwnerMap::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mutex_);
    owners_ = m;
  });
  state_sub_ = nh.subscribe("state", 16, &RenderRunner::onState, this, hints);
  ROS_INFO("render_node: env %d, %dx%d, image every %d states%s%s", env_, cam.width, cam.height, publish_every_,
           video_ ? (", video " + video_->path()).c_str() : "", png_every_ ? (", PNGs in " + png_dir_).c_str() : "");
}

void RenderRunner::useObject(const std::string& urdf) {
  object_urdf_ = urdf;
  renderer_.reset();  // it refers to the object it draws
  object_.reset();
  if (std::filesystem::exists(urdf)) object_ = std::make_unique<model::RobotModel>(model::RobotModel::loadUrdf(urdf));
  renderer_ = std::make_unique<render::EnvRenderer>(*robot_, object_.get(), cam_);
}

RenderRunner::~RenderRunner() {
  if (video_) {
    video_->close();
    ROS_INFO("render_node: %ld frames written to %s", video_->frames(), video_->path().c_str());
  }
}

void RenderRunner::onFeatures(const humanoid_skills::BatchFeatures::ConstPtr& f) {
  std::lock_guard<std::mutex> l(mutex_);
  features_[f->step] = f;
  while (features_.size() > 32) features_.erase(features_.begin());
  // A state waiting for its features is drawn now (with them); older waiting states too.
  for (auto it = pending_.begin(); it != pending_.end() && it->first <= f->step;) {
    draw(it->second);
    it = pending_.erase(it);
  }
}

void RenderRunner::onState(const humanoid_skills::BatchState::ConstPtr& s) {
  std::lock_guard<std::mutex> l(mutex_);
  if (features_sub_.getNumPublishers() == 0 || features_.count(s->step)) {
    draw(s);  // no features to wait for, or they came first
    return;
  }
  pending_[s->step] = s;
  while (pending_.size() > 16) {  // features stopped: draw without them rather than lose states
    draw(pending_.begin()->second);
    pending_.erase(pending_.begin());
  }
}

void RenderRunner::draw(const humanoid_skills::BatchState::ConstPtr& s) {
  std::string why = stateError(*s, StateShape::of(*robot_));
  if (why.empty() && static_cast<int>(s->num_envs) <= env_) why = "it has " + std::to_string(s->num_envs) + " envs";
  if (!why.empty()) {
    ROS_WARN_THROTTLE(2.0, "render_node: state %lu not drawn (env %d): %s", static_cast<unsigned long>(s->step), env_,
                      why.c_str());
    return;
  }
  const long k = states_++;
  const bool image = k % publish_every_ == 0, frame = video_ && k % frame_every_ == 0,
             png = png_every_ > 0 && k % png_every_ == 0;
  const auto it = features_.find(s->step);
  if (markers_every_ > 0 && k % markers_every_ == 0 && markers_pub_.getNumSubscribers() > 0) {
    markers_pub_.publish(markers_->build(*s, env_, it != features_.end() ? it->second.get() : nullptr, owners_.get()));
  }
  // The value of best_score for this env at this step (best_png), when its features are here.
  double best = -1e300;
  if (!best_png_.empty() && it != features_.end() && fdesc_) {
    const auto& f = *it->second;
    const int hand = env_ < static_cast<int>(f.grasping_hand.size()) && f.grasping_hand[env_] >= 0 ? f.grasping_hand[env_] : 1;
    if (best_score_ == "success") {
      if (env_ < static_cast<int>(f.success.size())) best = f.success[env_];
    } else {
      const auto n = std::find(fdesc_->score_names.begin(), fdesc_->score_names.end(), best_score_);
      const std::size_t idx = (static_cast<std::size_t>(env_) * 2 + hand) * f.num_scores + (n - fdesc_->score_names.begin());
      if (n != fdesc_->score_names.end() && idx < f.scores.size()) best = f.scores[idx];
    }
  }
  const bool better = best > best_value_;
  if (!image && !frame && !png && !better) return;
  render::Overlay o;
  o.step = static_cast<long>(s->step);
  o.time_s = s->episode_step.size() > static_cast<std::size_t>(env_) ? s->episode_step[env_] * s->dt : 0.0;
  o.title = "env " + std::to_string(env_);
  if (it != features_.end() && fdesc_) {
    const auto& f = *it->second;
    const std::size_t ns = f.num_scores, nm = f.num_milestones;
    const int hand = env_ < static_cast<int>(f.grasping_hand.size()) && f.grasping_hand[env_] >= 0 ? f.grasping_hand[env_] : 1;
    for (std::size_t k2 = 0; k2 < ns && k2 < fdesc_->score_names.size(); ++k2) {
      const std::size_t idx = (static_cast<std::size_t>(env_) * 2 + hand) * ns + k2;
      if (idx < f.scores.size()) o.scores.emplace_back(fdesc_->score_names[k2], f.scores[idx]);
    }
    for (std::size_t m = 0; m < nm && m < fdesc_->milestone_names.size(); ++m) {
      const std::size_t idx = static_cast<std::size_t>(env_) * nm + m;
      if (idx < f.milestone_passed.size()) o.milestones.emplace_back(fdesc_->milestone_names[m], f.milestone_passed[idx] != 0);
    }
  }
  if (owners_ && static_cast<int>(owners_->num_envs) > env_) {
    o.policies = owners_->policies;
    const std::size_t a = owners_->num_joints;
    for (std::size_t j = 0; j < a; ++j) o.owner.push_back(owners_->owner[env_ * a + j]);
  }
  const cv::Mat img = renderer_->render(s->link_pose.data() + static_cast<std::size_t>(env_) * s->num_links * 7,
                                        s->object_pose.data() + static_cast<std::size_t>(env_) * 7, o);
  if (frame) video_->write(img);
  if (better) {
    best_value_ = best;
    const std::string tmp = best_png_ + ".tmp.png";
    std::filesystem::create_directories(std::filesystem::path(best_png_).parent_path());
    if (cv::imwrite(tmp, img)) std::filesystem::rename(tmp, best_png_);
  }
  if (png) {
    std::filesystem::create_directories(png_dir_);
    char name[64];
    std::snprintf(name, sizeof(name), "/env%d_step%06lu.png", env_, static_cast<unsigned long>(s->step));
    cv::imwrite(png_dir_ + name, img);
  }
  if (image) {
    sensor_msgs::Image::Ptr m(new sensor_msgs::Image);
    m->header = s->header;
    m->height = img.rows;
    m->width = img.cols;
    m->encoding = "bgr8";
    m->step = img.cols * 3;
    m->data.resize(img.total() * 3);
    std::memcpy(m->data.data(), img.data, m->data.size());
    image_pub_.publish(m);
  }
}

}  // namespace humanoid_skills::ros_bridge
