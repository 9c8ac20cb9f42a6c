#pragma once
/// Poses stored as 7 floats (x, y, z, qw, qx, qy, qz), the layout of BatchState.link_pose and
/// object_pose.
#include <Eigen/Geometry>

namespace humanoid_skills {

inline Eigen::Isometry3d poseFromArray(const float* p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized().toRotationMatrix();
  t.translation() << p[0], p[1], p[2];
  return t;
}

}  // namespace humanoid_skills
