#include "humanoid_skills/model/shapes.h"

#include <cmath>

namespace humanoid_skills::model {

Shape makeCapsule(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius) {
  Shape s;
  s.type = Shape::Type::Capsule;
  s.radius = radius;
  const Eigen::Vector3d d = to - from;
  s.length = d.norm();
  s.pose.translation() = 0.5 * (from + to);
  if (s.length > 1e-12) {
    s.pose.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d / s.length).toRotationMatrix();
  }
  return s;
}

double shapeVolume(const Shape& s) {
  switch (s.type) {
    case Shape::Type::Box:
      return s.size.prod();
    case Shape::Type::Sphere:
      return 4.0 / 3.0 * M_PI * std::pow(s.radius, 3);
    case Shape::Type::Capsule:
      return M_PI * s.radius * s.radius * s.length + 4.0 / 3.0 * M_PI * std::pow(s.radius, 3);
    case Shape::Type::Cylinder:
      return M_PI * s.radius * s.radius * s.length;
    case Shape::Type::Convex: {
      double v = 0.0;
      for (const auto& t : s.triangles) {
        v += s.vertices[t[0]].dot(s.vertices[t[1]].cross(s.vertices[t[2]])) / 6.0;
      }
      return v;
    }
  }
  return 0.0;
}

namespace {
// Inertia of a solid convex polyhedron about the origin of its vertex frame, by signed tetrahedra
// from the origin (exact for a closed, outward-wound mesh).
void convexMass(const Shape& s, double density, double& mass, Eigen::Vector3d& com,
                Eigen::Matrix3d& inertia_origin) {
  mass = 0.0;
  com.setZero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();  // second moment  int x x^T dm
  const Eigen::Matrix3d canon = (Eigen::Matrix3d() << 2, 1, 1, 1, 2, 1, 1, 1, 2).finished() / 120.0;
  for (const auto& t : s.triangles) {
    Eigen::Matrix3d a;
    a.col(0) = s.vertices[t[0]];
    a.col(1) = s.vertices[t[1]];
    a.col(2) = s.vertices[t[2]];
    const double det = a.determinant();
    const double m = density * det / 6.0;
    mass += m;
    com += m * (a.col(0) + a.col(1) + a.col(2)) / 4.0;
    cov += density * det * a * canon * a.transpose();
  }
  com /= mass;
  inertia_origin = Eigen::Matrix3d::Identity() * cov.trace() - cov;
}
}  // namespace

MassProperties shapeMassProperties(const Shape& s, double mass) {
  MassProperties mp;
  mp.mass = mass;
  Eigen::Matrix3d local = Eigen::Matrix3d::Zero();
  Eigen::Vector3d local_com = Eigen::Vector3d::Zero();
  const double r = s.radius;
  switch (s.type) {
    case Shape::Type::Box: {
      const Eigen::Vector3d e = s.size;
      local.diagonal() << e.y() * e.y() + e.z() * e.z(), e.x() * e.x() + e.z() * e.z(),
          e.x() * e.x() + e.y() * e.y();
      local *= mass / 12.0;
      break;
    }
    case Shape::Type::Sphere:
      local.diagonal().setConstant(0.4 * mass * r * r);
      break;
    case Shape::Type::Cylinder: {
      const double h = s.length;
      const double ixx = mass * (3 * r * r + h * h) / 12.0;
      local.diagonal() << ixx, ixx, 0.5 * mass * r * r;
      break;
    }
    case Shape::Type::Capsule: {
      // Cylinder plus two hemispheres, mass split by volume.
      const double h = s.length;
      const double vc = M_PI * r * r * h, vs = 4.0 / 3.0 * M_PI * r * r * r;
      const double mc = mass * vc / (vc + vs), ms = mass * vs / (vc + vs);
      const double izz = 0.5 * mc * r * r + 0.4 * ms * r * r;
      const double ixx = mc * (3 * r * r + h * h) / 12.0 +
                         ms * (0.4 * r * r + 0.5 * h * h + 3.0 / 8.0 * h * r);
      local.diagonal() << ixx, ixx, izz;
      break;
    }
    case Shape::Type::Convex: {
      double m = 0.0;
      Eigen::Matrix3d i_origin;
      convexMass(s, 1.0, m, local_com, i_origin);
      const double scale = mass / m;
      // Parallel-axis shift from the vertex-frame origin to the centre of mass.
      local = scale * i_origin -
              mass * (local_com.squaredNorm() * Eigen::Matrix3d::Identity() -
                      local_com * local_com.transpose());
      break;
    }
  }
  const Eigen::Matrix3d rot = s.pose.linear();
  mp.com = s.pose * local_com;
  mp.inertia = rot * local * rot.transpose();
  return mp;
}

Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d& r) {
  const Eigen::Vector3d ypr = r.eulerAngles(2, 1, 0);
  // Prefer the representation with |pitch| <= pi/2 (eulerAngles may return the other branch).
  Eigen::Vector3d rpy(ypr[2], ypr[1], ypr[0]);
  if (std::abs(rpy[1]) > M_PI / 2) {
    rpy = Eigen::Vector3d(rpy[0] + M_PI, M_PI - rpy[1], rpy[2] + M_PI);
    for (int i = 0; i < 3; ++i) rpy[i] = std::remainder(rpy[i], 2 * M_PI);
  }
  return rpy;
}

Eigen::Matrix3d rpyToRotation(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace humanoid_skills::model
