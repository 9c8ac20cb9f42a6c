#pragma once
/// The humanoid described by config/robots/humanoid.yaml, expanded into links and joints.
/// It is the one place where dimensions, finger segments (sample points, inward normals) and
/// palm points are declared; the URDF generator writes it out and RobotModel checks a URDF
/// against it.
#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "humanoid_skills/model/shapes.h"

namespace humanoid_skills::model {

enum class Side { None, Left, Right };
/// Joint groups of docs/method.md §1: 32 body joints, 20 per hand.
enum class JointGroup { Body, LeftFingers, RightFingers };
/// How a variant treats the finger joints.
enum class FingerMode { Actuated, Passive, Absent };

struct LinkSpec {
  std::string name;
  std::vector<Shape> shapes;  ///< collision (and visual) geometry, link frame
  MassProperties mass;
  bool connector = false;     ///< intermediate link of a multi-DoF joint chain (no geometry)
  bool finger = false;        ///< a finger segment
};

struct JointSpec {
  std::string name, parent, child;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< child frame origin in the parent frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< unit axis, child frame
  double lower = 0, upper = 0;                       ///< rad
  double effort = 0;                                 ///< torque limit tau_max, N m (0: passive)
  double damping = 0;                                ///< N m s/rad
  JointGroup group = JointGroup::Body;
  /// PD-target actions (docs/control.md "Action modes"): torque = clamp(kp (q* - q) - kd qd, +-effort),
  /// q* = q + pd_scale x a; from the YAML's `pd:` section (per effort, with per-joint overrides).
  double kp = 0, kd = 0, pd_scale = 0;
};

/// One finger segment: the child link of a finger joint (docs/method.md §1).
struct FingerSegmentSpec {
  std::string link, joint, finger;
  Side side = Side::Left;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< f, segment centre, link frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX(); ///< n_f, inward (palm-side) unit normal
};

/// The palm point h of one hand.
struct HandSpec {
  Side side = Side::Left;
  std::string link;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< h, palm link frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX(); ///< palm-side unit normal, palm link frame
};

struct VariantSpec {
  std::string name;
  FingerMode fingers = FingerMode::Actuated;
  int actuated_joints = 0;
};

/// The expanded robot description for one variant (or the full model before a variant is applied).
struct RobotSpec {
  std::string source;  ///< YAML file it was read from
  std::string name;
  std::string root_link, head_link;
  double height = 0, hand_length = 0, arm_length = 0, standing_pelvis_height = 0;
  std::vector<LinkSpec> links;    ///< root first, then each joint's child in joint order
  std::vector<JointSpec> joints;  ///< 32 body joints, then 20 left-hand, then 20 right-hand joints
  std::vector<FingerSegmentSpec> finger_segments;  ///< same order as the finger joints
  std::vector<HandSpec> hands;                     ///< left, right
  std::vector<std::string> ft_sensor_links;
  std::map<std::string, VariantSpec> variants;
  VariantSpec variant;  ///< set by forVariant()

  /// Reads and expands the robot YAML; throws ModelLoadError naming the key and the fix.
  static RobotSpec load(const std::string& yaml_path);
  /// The same from YAML text (a sim_description's robot_spec); `source` names it in errors.
  static RobotSpec fromText(const std::string& yaml_text, const std::string& source);
  /// The description of one variant: finger links removed (absent) or finger joints unactuated
  /// (passive). Throws ModelLoadError for an unknown variant, listing the known ones.
  RobotSpec forVariant(const std::string& variant_name) const;

  const LinkSpec* findLink(const std::string& link_name) const;
  const JointSpec* findJoint(const std::string& joint_name) const;

  double passive_damping_ = 0.0;  ///< damping of unactuated finger joints (passive variant)
};

std::string sideName(Side side);
std::string groupName(JointGroup group);

}  // namespace humanoid_skills::model
