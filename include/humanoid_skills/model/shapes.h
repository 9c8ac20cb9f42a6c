#pragma once
/// Geometric primitives shared by the robot/object descriptions, the URDF generator and the ODE
/// builder.
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace humanoid_skills::model {

/// One collision primitive in its link frame. Capsules and cylinders have their axis along the
/// local z axis of `pose`.
struct Shape {
  enum class Type { Box, Sphere, Capsule, Cylinder, Convex };
  Type type = Type::Sphere;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< shape frame in the link frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          ///< box: full extents (m)
  double radius = 0.0;  ///< sphere, capsule, cylinder radius (m)
  double length = 0.0;  ///< capsule/cylinder: length of the cylindrical part (m)
  std::vector<Eigen::Vector3d> vertices;         ///< convex: hull vertices in the shape frame
  std::vector<std::array<int, 3>> triangles;     ///< convex: outward-wound faces
  std::string mesh_file;                         ///< convex: mesh file the URDF refers to
};

/// Mass properties of a rigid link: mass (kg), centre of mass and inertia about it (link axes).
struct MassProperties {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// A capsule between two points in the link frame.
Shape makeCapsule(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius);
/// Solid-body mass properties of one shape of mass `mass` (uniform density).
MassProperties shapeMassProperties(const Shape& shape, double mass);
/// Volume (m^3) of one shape.
double shapeVolume(const Shape& shape);
/// Converts a rotation to URDF roll-pitch-yaw (fixed axes X, Y, Z).
Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d& rotation);
/// URDF roll-pitch-yaw to a rotation.
Eigen::Matrix3d rpyToRotation(const Eigen::Vector3d& rpy);

}  // namespace humanoid_skills::model
