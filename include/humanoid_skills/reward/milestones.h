#pragma once
/// Milestone reward expressions (docs/method.md §5; paper Table "Reward functions"), each a function of one
/// env's state and interaction scores.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "humanoid_skills/features/interaction.h"
#include "humanoid_skills/model/robot_model.h"

namespace humanoid_skills::reward {

/// What the expressions read for one env at one step (world frame).
struct MilestoneInput {
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();   ///< pelvis
  Eigen::Isometry3d head = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
  Eigen::Vector3d root_velocity = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> knees;                       ///< knee joint positions (shin origins)
  std::vector<Eigen::Vector3d> feet;                        ///< ankle joint positions (foot origins)
  Eigen::Vector3d object_position = Eigen::Vector3d::Zero();
  const features::EnvFeatures* features = nullptr;          ///< interaction scores
};

/// Constants of the expressions (from the reward YAML).
struct MilestoneParams {
  double alpha = 20.0;                ///< head-object proximity sharpness, 1/m^2 in exp(-alpha d^2)
  double arm_length = 0.55;           ///< L_arm, m
  double standing_head_height = 1.32; ///< head link origin height when standing, m
  double kneel_pelvis_height = 0.45;  ///< m
  double walk_speed = 0.5;            ///< m/s target forward speed
  double foot_ground_height = 0.15;   ///< m, a foot origin (ankle) at most this high is on the ground (0.06 standing; a 9 cm swing still counts)
  double knee_clear_height = 0.15;    ///< m, knees (shin origins) above this are off the ground (0.44 standing)
  bool kneel_upright = false;         ///< kneel also needs the torso upright (x max(0, z_torso . z)): not on all fours
  /// kneel also needs the thighs near vertical (x mean_knees max(0, u . z)^4, u the unit vector from
  /// the knee to the pelvis in the pelvis's sagittal plane, its part along the pelvis's y axis, where
  /// the hips sit apart, removed): a body sitting on the ground or on its heels, torso upright, does not kneel
  bool kneel_thighs_upright = false;
  Eigen::Vector2d heading{1.0, 0.0};  ///< walking direction in the ground plane
};

struct MilestoneDef {
  std::string name;
  double lo, hi;           ///< range of the expression
  std::string expression;  ///< human-readable formula
  double (*fn)(const MilestoneInput&, const MilestoneParams&);
};

/// Every known milestone: the 11 grasp milestones and the stand-up ones.
const std::vector<MilestoneDef>& milestoneCatalog();
const MilestoneDef* findMilestone(const std::string& name);

/// Link indices the inputs are read from, resolved once from the model.
struct MilestoneLinks {
  int root = 0, head = -1, torso = -1;
  std::vector<int> knees, feet;
  static MilestoneLinks fromModel(const model::RobotModel& robot);
  /// Fills the pose part of `in` from one env's link_pose (L x 7) and link_twist (L x 6) rows.
  void extract(const float* link_pose, const float* link_twist, const float* object_pose, MilestoneInput& in) const;
};

}  // namespace humanoid_skills::reward
