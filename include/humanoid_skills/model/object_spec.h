#pragma once
/// The graspable objects of config/objects.yaml (docs/method.md §1).
#include <map>
#include <string>
#include <vector>

#include "humanoid_skills/model/shapes.h"

namespace humanoid_skills::model {

/// One object: its exact shape parameters (for analytic SDFs), the collision primitives the
/// simulator uses, its mass properties and a closed surface mesh (visuals, grid SDFs, tests).
struct ObjectSpec {
  enum class Kind { Box, Sphere, Cylinder, Tetrahedron, Octahedron, Icosahedron, Torus };
  std::string name;
  Kind kind = Kind::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box full extents
  double radius = 0;        ///< sphere, cylinder radius
  double length = 0;        ///< cylinder length along z
  double edge = 0;          ///< polyhedron edge length
  double major_radius = 0;  ///< torus ring radius
  double minor_radius = 0;  ///< torus tube radius
  std::vector<Shape> collision;  ///< primitives, object frame (origin at the shape centre)
  MassProperties mass;
  std::vector<Eigen::Vector3d> mesh_vertices;         ///< closed surface mesh, object frame
  std::vector<std::array<int, 3>> mesh_triangles;     ///< outward wound
  /// Whether the mesh is written to urdf/meshes/<name>.stl (polyhedra and torus).
  bool needs_mesh_file() const { return kind != Kind::Box && kind != Kind::Sphere && kind != Kind::Cylinder; }
};

/// All objects of an objects YAML, by name.
struct ObjectCatalog {
  std::string source;
  double density = 0;
  std::map<std::string, ObjectSpec> objects;
  /// Throws ModelLoadError naming the key and the fix.
  static ObjectCatalog load(const std::string& yaml_path);
  /// Throws ModelLoadError listing the known objects.
  const ObjectSpec& get(const std::string& name) const;
};

/// A closed, outward-wound surface mesh of the object with about `resolution` segments around
/// curved directions (polyhedra and boxes are exact at any resolution).
void surfaceMesh(const ObjectSpec& object, int resolution, std::vector<Eigen::Vector3d>& vertices,
                 std::vector<std::array<int, 3>>& triangles);

/// Convex hull faces of a small point set with no four coplanar points on a face (regular
/// polyhedra with triangular faces); outward wound.
std::vector<std::array<int, 3>> convexHullTriangles(const std::vector<Eigen::Vector3d>& points);

}  // namespace humanoid_skills::model
