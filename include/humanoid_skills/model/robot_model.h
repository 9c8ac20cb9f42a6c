#pragma once
/// RobotModel: the immutable kinematic and inertial description of a robot built once from a
/// URDF (urdfdom), checked against the robot YAML when one is given (docs/method.md §9, rule 2).
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "humanoid_skills/model/robot_spec.h"
#include "humanoid_skills/model/shapes.h"

namespace humanoid_skills::model {

struct Link {
  std::string name;
  int parent_joint = -1;  ///< index into joints(), -1 for the root
  int parent_link = -1;
  MassProperties mass;
  std::vector<Shape> shapes;  ///< collision geometry, link frame
};

struct Joint {
  enum class Type { Revolute, Fixed };
  std::string name;
  Type type = Type::Revolute;
  int parent_link = -1, child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< child frame at q = 0, parent frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();            ///< unit axis, child frame
  double lower = -1e9, upper = 1e9;  ///< rad (continuous joints: +-1e9)
  double effort = 0;                 ///< torque limit tau_max, N m; 0 = unactuated
  double damping = 0;                ///< N m s/rad
  JointGroup group = JointGroup::Body;
  /// PD-target action gains and scale (robot YAML `pd:`; 0 on a URDF loaded without its YAML).
  double kp = 0, kd = 0, pd_scale = 0;  ///< N m/rad, N m s/rad, rad per action unit
  bool actuated() const { return type == Type::Revolute && effort > 0; }
};

/// Joint claims, as composition files and start.moving_joints write them: a group name (all,
/// body, fingers, left_fingers, right_fingers) or one joint's name.
bool isJointGroupClaim(const std::string& claim);
/// True when `claim` (a group or a joint name) covers joint `j`.
bool claimCovers(const std::string& claim, const Joint& j);

struct FingerSegment {
  int link = -1, joint = -1;
  Side side = Side::Left;
  Eigen::Vector3d point, normal;  ///< f and n_f, link frame
};

struct HandPoint {
  int link = -1;
  Side side = Side::Left;
  Eigen::Vector3d point, normal;  ///< h and the palm normal, palm link frame
};

class RobotModel {
 public:
  /// Loads a URDF and checks it against the robot YAML and variant (empty variant: inferred from
  /// the URDF robot name "<name>_<variant>"). Throws ModelLoadError with the file, the element and
  /// the fix on a missing file, malformed XML, unsupported joint type or a contradiction.
  static RobotModel load(const std::string& urdf_path, const std::string& robot_yaml,
                         const std::string& variant = "");
  /// The robot a sim describes (its sim_description): URDF text and robot YAML text (empty: a plain
  /// URDF), with the variant it simulates. `source` names the sim in errors.
  static RobotModel fromDescription(const std::string& urdf_xml, const std::string& spec_yaml,
                                    const std::string& variant, const std::string& source,
                                    const std::string& package_root = "");
  /// Loads a URDF without a robot YAML (fixtures, single-link objects). Joints keep document order.
  static RobotModel loadUrdf(const std::string& urdf_path);
  /// Same from XML text; `source` names it in errors, `package_root` resolves package:// meshes.
  static RobotModel fromUrdfString(const std::string& xml, const std::string& source,
                                   const std::string& package_root = "");

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  const std::string& urdfText() const { return urdf_text_; }
  /// The robot YAML text the URDF was checked against; empty for a plain URDF.
  const std::string& specText() const { return spec_text_; }
  const std::string& variant() const { return variant_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  /// Indices (into joints()) of the actuated joints, in joint order. With a robot YAML the
  /// actuated joints are a prefix of the non-fixed joints.
  const std::vector<int>& actuatedJoints() const { return actuated_; }
  /// Indices of the non-fixed (revolute) joints, in joint order.
  const std::vector<int>& movingJoints() const { return moving_; }
  std::vector<int> group(JointGroup g) const;
  const std::vector<FingerSegment>& fingerSegments() const { return segments_; }
  const std::vector<HandPoint>& hands() const { return hands_; }
  const std::vector<int>& ftSensorLinks() const { return ft_links_; }
  /// True when the root link is "world": the first joint fixes the robot to the ground.
  bool fixedBase() const { return fixed_base_; }
  int rootLink() const { return 0; }
  int headLink() const { return head_link_; }
  int linkIndex(const std::string& name) const;   ///< -1 when absent
  int jointIndex(const std::string& name) const;  ///< -1 when absent
  double handLength() const { return hand_length_; }
  double armLength() const { return arm_length_; }
  double totalMass() const;

  /// Link frames in the root frame for joint positions q (size movingJoints()).
  std::vector<Eigen::Isometry3d> forwardKinematics(const std::vector<double>& q) const;

 private:
  void applySpec(const RobotSpec& variant_spec);

  std::string name_, source_, urdf_text_, spec_text_, variant_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> actuated_, moving_, ft_links_;
  std::vector<FingerSegment> segments_;
  std::vector<HandPoint> hands_;
  bool fixed_base_ = false;
  int head_link_ = -1;
  double hand_length_ = 0, arm_length_ = 0;
};

/// Reads the triangles of an ASCII or binary STL into unique vertices and faces.
void loadStl(const std::string& path, std::vector<Eigen::Vector3d>& vertices,
             std::vector<std::array<int, 3>>& triangles);

}  // namespace humanoid_skills::model
