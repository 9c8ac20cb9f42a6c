#include "humanoid_skills/model/object_spec.h"

#include <algorithm>
#include <cmath>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/join.h"
#include "humanoid_skills/common/yaml_util.h"

namespace humanoid_skills::model {
namespace {

using Vec3 = Eigen::Vector3d;

std::vector<Vec3> polyhedronVertices(ObjectSpec::Kind kind, double edge) {
  std::vector<Vec3> v;
  if (kind == ObjectSpec::Kind::Tetrahedron) {
    const double s = edge / (2.0 * std::sqrt(2.0));
    v = {{s, s, s}, {s, -s, -s}, {-s, s, -s}, {-s, -s, s}};
  } else if (kind == ObjectSpec::Kind::Octahedron) {
    const double s = edge / std::sqrt(2.0);
    v = {{s, 0, 0}, {-s, 0, 0}, {0, s, 0}, {0, -s, 0}, {0, 0, s}, {0, 0, -s}};
  } else {
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0, s = edge / 2.0;
    for (double a : {-1.0, 1.0}) {
      for (double b : {-1.0, 1.0}) {
        v.emplace_back(0, a * s, b * phi * s);
        v.emplace_back(a * s, b * phi * s, 0);
        v.emplace_back(b * phi * s, 0, a * s);
      }
    }
  }
  return v;
}

void addQuad(std::vector<std::array<int, 3>>& t, int a, int b, int c, int d) {
  t.push_back({a, b, c});
  t.push_back({a, c, d});
}

// A closed triangle mesh of a primitive (outward wound), for visuals and reference tests.
void primitiveMesh(const ObjectSpec& o, int res, std::vector<Vec3>& v, std::vector<std::array<int, 3>>& t) {
  v.clear();
  t.clear();
  if (o.kind == ObjectSpec::Kind::Box) {
    const Vec3 h = o.size / 2;
    for (int i = 0; i < 8; ++i) {
      v.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
    }
    t = convexHullTriangles(v);
  } else if (o.kind == ObjectSpec::Kind::Sphere || o.kind == ObjectSpec::Kind::Cylinder) {
    const int nu = res, nv = std::max(4, res / 2);
    const bool sph = o.kind == ObjectSpec::Kind::Sphere;
    v.emplace_back(0, 0, sph ? o.radius : o.length / 2);
    v.emplace_back(0, 0, sph ? -o.radius : -o.length / 2);
    const int rows = sph ? nv - 1 : 2;
    for (int r = 0; r < rows; ++r) {
      for (int k = 0; k < nu; ++k) {
        const double ph = 2 * M_PI * k / nu;
        if (sph) {
          const double th = M_PI * (r + 1) / nv;
          v.emplace_back(o.radius * std::sin(th) * std::cos(ph), o.radius * std::sin(th) * std::sin(ph),
                         o.radius * std::cos(th));
        } else {
          v.emplace_back(o.radius * std::cos(ph), o.radius * std::sin(ph), r == 0 ? o.length / 2 : -o.length / 2);
        }
      }
    }
    auto at = [&](int r, int k) { return 2 + r * nu + (k % nu); };
    for (int k = 0; k < nu; ++k) {
      t.push_back({0, at(0, k), at(0, k + 1)});
      t.push_back({1, at(rows - 1, k + 1), at(rows - 1, k)});
      for (int r = 0; r + 1 < rows; ++r) addQuad(t, at(r, k), at(r + 1, k), at(r + 1, k + 1), at(r, k + 1));
    }
  } else if (o.kind == ObjectSpec::Kind::Torus) {
    const int nu = res * 3 / 2, nv = std::max(4, res * 3 / 4);
    for (int i = 0; i < nu; ++i) {
      const double u = 2 * M_PI * i / nu;
      for (int j = 0; j < nv; ++j) {
        const double w = 2 * M_PI * j / nv;
        const double rr = o.major_radius + o.minor_radius * std::cos(w);
        v.emplace_back(rr * std::cos(u), rr * std::sin(u), o.minor_radius * std::sin(w));
      }
    }
    auto at = [&](int i, int j) { return (i % nu) * nv + (j % nv); };
    for (int i = 0; i < nu; ++i) {
      for (int j = 0; j < nv; ++j) addQuad(t, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
}

}  // namespace

void surfaceMesh(const ObjectSpec& o, int resolution, std::vector<Vec3>& vertices,
                 std::vector<std::array<int, 3>>& triangles) {
  if (o.kind == ObjectSpec::Kind::Tetrahedron || o.kind == ObjectSpec::Kind::Octahedron ||
      o.kind == ObjectSpec::Kind::Icosahedron) {
    vertices = o.mesh_vertices;
    triangles = o.mesh_triangles;
    return;
  }
  primitiveMesh(o, resolution, vertices, triangles);
}

std::vector<std::array<int, 3>> convexHullTriangles(const std::vector<Vec3>& p) {
  std::vector<std::array<int, 3>> faces;
  const int n = static_cast<int>(p.size());
  Vec3 centroid = Vec3::Zero();
  for (const auto& q : p) centroid += q;
  centroid /= n;
  const double eps = 1e-9;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      for (int c = b + 1; c < n; ++c) {
        Vec3 nrm = (p[b] - p[a]).cross(p[c] - p[a]);
        if (nrm.norm() < eps) continue;
        nrm.normalize();
        bool pos = false, neg = false, coplanar_other = false;
        for (int k = 0; k < n; ++k) {
          if (k == a || k == b || k == c) continue;
          const double s = nrm.dot(p[k] - p[a]);
          if (s > eps) pos = true;
          else if (s < -eps) neg = true;
          else coplanar_other = true;
        }
        if (pos && neg) continue;
        if (coplanar_other) {
          // A face with more than 3 vertices (box): keep only triangles that do not contain
          // another coplanar vertex on their diagonal, decided by taking the triangle whose
          // edges are hull edges: skip if any coplanar vertex lies inside the triangle's
          // circumscribed ordering. For boxes the face is a rectangle: keep triangles that have
          // the rectangle's diagonal as their longest edge, anchored at the lowest index.
          int lowest = a;
          for (int k = 0; k < n; ++k) {
            if (std::abs(nrm.dot(p[k] - p[a])) <= eps) lowest = std::min(lowest, k);
          }
          if (lowest != a) continue;
          // (a, b, c) must be a fan triangle from a of the convex face: b and c adjacent in the
          // angular order around the face centroid.
          std::vector<int> face;
          for (int k = 0; k < n; ++k) {
            if (std::abs(nrm.dot(p[k] - p[a])) <= eps) face.push_back(k);
          }
          Vec3 fc = Vec3::Zero();
          for (int k : face) fc += p[k];
          fc /= face.size();
          const Vec3 e1 = (p[face[0]] - fc).normalized(), e2 = nrm.cross(e1);
          std::sort(face.begin(), face.end(), [&](int i, int j) {
            return std::atan2((p[i] - fc).dot(e2), (p[i] - fc).dot(e1)) <
                   std::atan2((p[j] - fc).dot(e2), (p[j] - fc).dot(e1));
          });
          const auto pa = std::find(face.begin(), face.end(), a) - face.begin();
          const int m = face.size();
          bool fan = false;
          for (int s = 1; s + 1 < m; ++s) {
            const int u = face[(pa + s) % m], w = face[(pa + s + 1) % m];
            if ((u == b && w == c) || (u == c && w == b)) fan = true;
          }
          if (!fan) continue;
        }
        const bool outward = nrm.dot(p[a] - centroid) > 0;
        faces.push_back(outward ? std::array<int, 3>{a, b, c} : std::array<int, 3>{a, c, b});
      }
    }
  }
  return faces;
}

ObjectCatalog ObjectCatalog::load(const std::string& path) {
  const YAML::Node root = loadYamlFile<ModelLoadError>(path);
  ObjectCatalog cat;
  cat.source = path;
  cat.density = yamlGet<double, ModelLoadError>(root, "density", path);
  if (!(cat.density > 0)) throw ModelLoadError(path + ".density: must be > 0 (kg/m^3)");
  const YAML::Node objs = root["objects"];
  if (!objs || !objs.IsMap()) throw ModelLoadError(path + ": missing map 'objects'");
  for (const auto& kv : objs) {
    ObjectSpec o;
    o.name = kv.first.as<std::string>();
    const std::string w = path + ".objects." + o.name;
    const YAML::Node n = kv.second;
    const auto shape = yamlGet<std::string, ModelLoadError>(n, "shape", w);
    auto positive = [&](const std::string& key) {
      const double x = yamlGet<double, ModelLoadError>(n, key, w);
      if (!(x > 0)) throw ModelLoadError(w + "." + key + ": must be > 0 (m)");
      return x;
    };
    Shape s;
    if (shape == "box") {
      o.kind = ObjectSpec::Kind::Box;
      o.size = yamlVec3<ModelLoadError>(n, "size", w);
      if (!(o.size.minCoeff() > 0)) throw ModelLoadError(w + ".size: all extents must be > 0");
      s.type = Shape::Type::Box;
      s.size = o.size;
      o.collision.push_back(s);
    } else if (shape == "sphere") {
      o.kind = ObjectSpec::Kind::Sphere;
      o.radius = positive("radius");
      s.type = Shape::Type::Sphere;
      s.radius = o.radius;
      o.collision.push_back(s);
    } else if (shape == "cylinder") {
      o.kind = ObjectSpec::Kind::Cylinder;
      o.radius = positive("radius");
      o.length = positive("length");
      s.type = Shape::Type::Cylinder;
      s.radius = o.radius;
      s.length = o.length;
      o.collision.push_back(s);
    } else if (shape == "tetrahedron" || shape == "octahedron" || shape == "icosahedron") {
      o.kind = shape == "tetrahedron"  ? ObjectSpec::Kind::Tetrahedron
               : shape == "octahedron" ? ObjectSpec::Kind::Octahedron
                                       : ObjectSpec::Kind::Icosahedron;
      o.edge = positive("edge");
      o.mesh_vertices = polyhedronVertices(o.kind, o.edge);
      o.mesh_triangles = convexHullTriangles(o.mesh_vertices);
      s.type = Shape::Type::Convex;
      s.vertices = o.mesh_vertices;
      s.triangles = o.mesh_triangles;
      s.mesh_file = o.name + ".stl";
      o.collision.push_back(s);
    } else if (shape == "torus") {
      o.kind = ObjectSpec::Kind::Torus;
      o.major_radius = positive("major_radius");
      o.minor_radius = positive("minor_radius");
      if (o.minor_radius >= o.major_radius) {
        throw ModelLoadError(w + ": minor_radius must be < major_radius (a ring torus)");
      }
      const int caps = yamlGetOr<int, ModelLoadError>(n, "collision_capsules", 16, w);
      if (caps < 6) throw ModelLoadError(w + ".collision_capsules: use at least 6");
      for (int i = 0; i < caps; ++i) {
        const double a0 = 2 * M_PI * i / caps, a1 = 2 * M_PI * (i + 1) / caps;
        o.collision.push_back(makeCapsule(o.major_radius * Vec3(std::cos(a0), std::sin(a0), 0),
                                          o.major_radius * Vec3(std::cos(a1), std::sin(a1), 0),
                                          o.minor_radius));
      }
    } else {
      throw ModelLoadError(w + ".shape: unknown '" + shape +
                           "'; use box, sphere, cylinder, tetrahedron, octahedron, icosahedron or torus");
    }
    if (o.mesh_vertices.empty()) primitiveMesh(o, 32, o.mesh_vertices, o.mesh_triangles);
    // Mass from density and the exact volume.
    double volume = 0;
    if (o.kind == ObjectSpec::Kind::Torus) {
      const double R = o.major_radius, r = o.minor_radius;
      volume = 2 * M_PI * M_PI * R * r * r;
      const double m = cat.density * volume;
      o.mass.mass = m;
      o.mass.inertia.diagonal() << m * (R * R / 2 + 5.0 / 8.0 * r * r),
          m * (R * R / 2 + 5.0 / 8.0 * r * r), m * (R * R + 0.75 * r * r);
    } else {
      volume = shapeVolume(o.collision[0]);
      o.mass = shapeMassProperties(o.collision[0], cat.density * volume);
    }
    cat.objects[o.name] = o;
  }
  return cat;
}

const ObjectSpec& ObjectCatalog::get(const std::string& name) const {
  auto it = objects.find(name);
  if (it == objects.end()) {
    std::vector<std::string> names;
    for (const auto& kv : objects) names.push_back(kv.first);
    const std::string known = joinNames(names);
    throw ModelLoadError(source + ": unknown object '" + name + "'; known: " + known);
  }
  return it->second;
}

}  // namespace humanoid_skills::model
