#pragma once
/// Signed distance fields of the objects (docs/method.md §3), in the object frame: negative inside.
/// Analytic for box, sphere, cylinder, torus and convex polyhedra; a sampled grid SDF with
/// trilinear lookup built from any closed triangle mesh.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "humanoid_skills/model/object_spec.h"

namespace humanoid_skills::features {

struct SdfResult {
  double distance = 0;                               ///< signed, m (negative inside)
  Eigen::Vector3d closest = Eigen::Vector3d::Zero(); ///< nearest surface point
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); ///< outward unit normal at `closest`
};

class Sdf {
 public:
  virtual ~Sdf() = default;
  virtual double distance(const Eigen::Vector3d& p) const = 0;
  virtual SdfResult query(const Eigen::Vector3d& p) const = 0;
  /// Bounding box of the surface (object frame).
  virtual Eigen::Vector3d boundsMin() const = 0;
  virtual Eigen::Vector3d boundsMax() const = 0;
};

/// Exact SDF of an object (convex polyhedra by their planes and faces).
std::unique_ptr<Sdf> makeAnalyticSdf(const model::ObjectSpec& object);

/// Exact signed distance to a closed, outward-wound triangle mesh (sign by winding number). Slow:
/// O(triangles) per query; used to build grids and as a test reference.
class MeshSdf : public Sdf {
 public:
  MeshSdf(std::vector<Eigen::Vector3d> vertices, std::vector<std::array<int, 3>> triangles);
  double distance(const Eigen::Vector3d& p) const override { return query(p).distance; }
  SdfResult query(const Eigen::Vector3d& p) const override;
  Eigen::Vector3d boundsMin() const override { return lo_; }
  Eigen::Vector3d boundsMax() const override { return hi_; }
  /// Unsigned distance and closest point only (no winding number).
  double unsignedDistance(const Eigen::Vector3d& p, Eigen::Vector3d* closest = nullptr) const;
  /// Generalized winding number: ~1 inside, ~0 outside.
  double windingNumber(const Eigen::Vector3d& p) const;

 private:
  std::vector<Eigen::Vector3d> v_;
  std::vector<std::array<int, 3>> t_;
  Eigen::Vector3d lo_, hi_;
};

/// SDF sampled on a regular grid over the source's bounds plus `margin`, trilinear lookup. Outside
/// the grid: the clamped point's value plus the distance to it.
class GridSdf : public Sdf {
 public:
  GridSdf(const Sdf& source, double cell, double margin);
  double distance(const Eigen::Vector3d& p) const override;
  SdfResult query(const Eigen::Vector3d& p) const override;
  Eigen::Vector3d boundsMin() const override { return src_lo_; }
  Eigen::Vector3d boundsMax() const override { return src_hi_; }
  double cell() const { return cell_; }
  std::array<int, 3> dims() const { return {nx_, ny_, nz_}; }

 private:
  double lookup(const Eigen::Vector3d& p) const;  // inside the grid box
  double cell_;
  Eigen::Vector3d origin_, src_lo_, src_hi_, grid_hi_;
  int nx_, ny_, nz_;
  std::vector<float> values_;
};

/// The SDF the features use: analytic for primitives and the torus, a grid of `cell` m built from
/// the triangle mesh for polyhedra. `force_grid`: a grid for the other objects too (sampled from
/// their analytic SDF).
std::unique_ptr<Sdf> makeObjectSdf(const model::ObjectSpec& object, double cell = 0.002, bool force_grid = false);

/// Closest point on triangle (a, b, c) to p (Ericson, Real-Time Collision Detection 5.1.5).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c);

}  // namespace humanoid_skills::features
