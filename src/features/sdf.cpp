#include "humanoid_skills/features/sdf.h"

#include <algorithm>
#include <cmath>

#include "humanoid_skills/common/errors.h"

namespace humanoid_skills::features {
namespace {

using Vec3 = Eigen::Vector3d;
using model::ObjectSpec;

// Unsigned distance from p to a triangle set, and the closest point.
double nearestOnTriangles(const Vec3& p, const std::vector<Vec3>& v, const std::vector<std::array<int, 3>>& t,
                          Vec3* closest) {
  double d2 = 1e300;
  for (const auto& f : t) {
    const Vec3 c = closestPointOnTriangle(p, v[f[0]], v[f[1]], v[f[2]]);
    const double dd = (p - c).squaredNorm();
    if (dd < d2) {
      d2 = dd;
      if (closest) *closest = c;
    }
  }
  return std::sqrt(d2);
}

// Axis-aligned bounds of a vertex set.
void vertexBounds(const std::vector<Vec3>& v, Vec3& lo, Vec3& hi) {
  lo = hi = v[0];
  for (const auto& x : v) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
}

class BoxSdf : public Sdf {
 public:
  explicit BoxSdf(const Vec3& size) : h_(size / 2) {}
  double distance(const Vec3& p) const override {
    const Vec3 q = p.cwiseAbs() - h_;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  }
  SdfResult query(const Vec3& p) const override {
    SdfResult r;
    const Vec3 q = p.cwiseAbs() - h_;
    if (q.maxCoeff() > 0) {
      r.closest = p.cwiseMax(-h_).cwiseMin(h_);
      const Vec3 d = p - r.closest;
      r.distance = d.norm();
      r.normal = d / r.distance;
    } else {
      int k;
      r.distance = q.maxCoeff(&k);
      r.closest = p;
      const double s = p[k] >= 0 ? 1.0 : -1.0;
      r.closest[k] = s * h_[k];
      r.normal = Vec3::Zero();
      r.normal[k] = s;
    }
    return r;
  }
  Vec3 boundsMin() const override { return -h_; }
  Vec3 boundsMax() const override { return h_; }

 private:
  Vec3 h_;
};

class SphereSdf : public Sdf {
 public:
  explicit SphereSdf(double r) : r_(r) {}
  double distance(const Vec3& p) const override { return p.norm() - r_; }
  SdfResult query(const Vec3& p) const override {
    SdfResult res;
    const double n = p.norm();
    res.normal = n > 1e-12 ? Vec3(p / n) : Vec3::UnitZ();
    res.distance = n - r_;
    res.closest = r_ * res.normal;
    return res;
  }
  Vec3 boundsMin() const override { return Vec3::Constant(-r_); }
  Vec3 boundsMax() const override { return Vec3::Constant(r_); }

 private:
  double r_;
};

// Radial unit direction in the x-y plane (x axis on the axis itself).
Vec3 radial(const Vec3& p, double& rho) {
  rho = std::hypot(p.x(), p.y());
  return rho > 1e-12 ? Vec3(p.x() / rho, p.y() / rho, 0) : Vec3::UnitX();
}

class CylinderSdf : public Sdf {
 public:
  CylinderSdf(double r, double length) : r_(r), hz_(length / 2) {}
  double distance(const Vec3& p) const override {
    const double dr = std::hypot(p.x(), p.y()) - r_, dz = std::abs(p.z()) - hz_;
    return std::min(std::max(dr, dz), 0.0) + std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
  }
  SdfResult query(const Vec3& p) const override {
    SdfResult res;
    double rho;
    const Vec3 e = radial(p, rho);
    const double dr = rho - r_, dz = std::abs(p.z()) - hz_;
    const double sz = p.z() >= 0 ? 1.0 : -1.0;
    if (dr > 0 || dz > 0) {
      res.closest = std::min(rho, r_) * e + Vec3(0, 0, std::clamp(p.z(), -hz_, hz_));
      const Vec3 d = p - res.closest;
      res.distance = d.norm();
      res.normal = d / res.distance;
    } else if (dr > dz) {
      res.distance = dr;
      res.closest = r_ * e + Vec3(0, 0, p.z());
      res.normal = e;
    } else {
      res.distance = dz;
      res.closest = Vec3(p.x(), p.y(), sz * hz_);
      res.normal = Vec3(0, 0, sz);
    }
    return res;
  }
  Vec3 boundsMin() const override { return {-r_, -r_, -hz_}; }
  Vec3 boundsMax() const override { return {r_, r_, hz_}; }

 private:
  double r_, hz_;
};

class TorusSdf : public Sdf {
 public:
  TorusSdf(double major, double minor) : R_(major), r_(minor) {}
  double distance(const Vec3& p) const override { return std::hypot(std::hypot(p.x(), p.y()) - R_, p.z()) - r_; }
  SdfResult query(const Vec3& p) const override {
    SdfResult res;
    double rho;
    const Vec3 e = radial(p, rho);
    const double qx = rho - R_, qz = p.z(), qn = std::hypot(qx, qz);
    res.normal = qn > 1e-12 ? Vec3(qx / qn * e + Vec3(0, 0, qz / qn)) : e;
    res.distance = qn - r_;
    res.closest = R_ * e + r_ * res.normal;
    return res;
  }
  Vec3 boundsMin() const override { return {-R_ - r_, -R_ - r_, -r_}; }
  Vec3 boundsMax() const override { return {R_ + r_, R_ + r_, r_}; }

 private:
  double R_, r_;
};

// Convex polyhedron: inside by its face planes, outside by the nearest face.
class ConvexSdf : public Sdf {
 public:
  ConvexSdf(const std::vector<Vec3>& v, const std::vector<std::array<int, 3>>& t) : v_(v), t_(t) {
    vertexBounds(v_, lo_, hi_);
    for (const auto& f : t_) {
      const Vec3 n = (v_[f[1]] - v_[f[0]]).cross(v_[f[2]] - v_[f[0]]).normalized();
      normals_.push_back(n);
      offsets_.push_back(n.dot(v_[f[0]]));
    }
  }
  double distance(const Vec3& p) const override { return query(p).distance; }
  SdfResult query(const Vec3& p) const override {
    SdfResult res;
    int best = 0;
    double worst = -1e300;
    for (std::size_t i = 0; i < normals_.size(); ++i) {
      const double s = normals_[i].dot(p) - offsets_[i];
      if (s > worst) {
        worst = s;
        best = static_cast<int>(i);
      }
    }
    if (worst <= 0) {
      res.distance = worst;
      res.normal = normals_[best];
      res.closest = p - worst * normals_[best];
      return res;
    }
    res.distance = nearestOnTriangles(p, v_, t_, &res.closest);
    res.normal = (p - res.closest) / res.distance;
    return res;
  }
  Vec3 boundsMin() const override { return lo_; }
  Vec3 boundsMax() const override { return hi_; }

 private:
  std::vector<Vec3> v_;
  std::vector<std::array<int, 3>> t_;
  std::vector<Vec3> normals_;
  std::vector<double> offsets_;
  Vec3 lo_, hi_;
};

}  // namespace

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

MeshSdf::MeshSdf(std::vector<Vec3> v, std::vector<std::array<int, 3>> t) : v_(std::move(v)), t_(std::move(t)) {
  if (v_.empty() || t_.empty()) throw ConfigError("MeshSdf: empty mesh");
  vertexBounds(v_, lo_, hi_);
}

double MeshSdf::unsignedDistance(const Vec3& p, Vec3* closest) const { return nearestOnTriangles(p, v_, t_, closest); }

double MeshSdf::windingNumber(const Vec3& p) const {
  // Van Oosterom-Strackee solid angle of each triangle seen from p.
  double omega = 0.0;
  for (const auto& f : t_) {
    const Vec3 a = v_[f[0]] - p, b = v_[f[1]] - p, c = v_[f[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    omega += 2.0 * std::atan2(num, den);
  }
  return omega / (4 * M_PI);
}

SdfResult MeshSdf::query(const Vec3& p) const {
  SdfResult r;
  const double d = unsignedDistance(p, &r.closest);
  const bool inside = windingNumber(p) > 0.5;
  r.distance = inside ? -d : d;
  if (d > 1e-12) {
    r.normal = (p - r.closest) / d * (inside ? -1.0 : 1.0);
  }
  return r;
}

GridSdf::GridSdf(const Sdf& src, double cell, double margin) : cell_(cell) {
  if (!(cell > 0)) throw ConfigError("GridSdf: cell size must be > 0 m");
  src_lo_ = src.boundsMin();
  src_hi_ = src.boundsMax();
  origin_ = src_lo_ - Vec3::Constant(margin);
  const Vec3 ext = src_hi_ - src_lo_ + Vec3::Constant(2 * margin);
  nx_ = static_cast<int>(std::ceil(ext.x() / cell)) + 1;
  ny_ = static_cast<int>(std::ceil(ext.y() / cell)) + 1;
  nz_ = static_cast<int>(std::ceil(ext.z() / cell)) + 1;
  grid_hi_ = origin_ + cell * Vec3(nx_ - 1, ny_ - 1, nz_ - 1);
  values_.resize(static_cast<std::size_t>(nx_) * ny_ * nz_);
  for (int k = 0; k < nz_; ++k) {
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        values_[(static_cast<std::size_t>(k) * ny_ + j) * nx_ + i] =
            static_cast<float>(src.distance(origin_ + cell * Vec3(i, j, k)));
      }
    }
  }
}

double GridSdf::lookup(const Vec3& p) const {
  const Vec3 g = (p - origin_) / cell_;
  const int i = std::clamp(static_cast<int>(std::floor(g.x())), 0, nx_ - 2);
  const int j = std::clamp(static_cast<int>(std::floor(g.y())), 0, ny_ - 2);
  const int k = std::clamp(static_cast<int>(std::floor(g.z())), 0, nz_ - 2);
  const double fx = g.x() - i, fy = g.y() - j, fz = g.z() - k;
  auto at = [&](int a, int b, int c) { return static_cast<double>(values_[(static_cast<std::size_t>(c) * ny_ + b) * nx_ + a]); };
  const double c00 = at(i, j, k) * (1 - fx) + at(i + 1, j, k) * fx;
  const double c10 = at(i, j + 1, k) * (1 - fx) + at(i + 1, j + 1, k) * fx;
  const double c01 = at(i, j, k + 1) * (1 - fx) + at(i + 1, j, k + 1) * fx;
  const double c11 = at(i, j + 1, k + 1) * (1 - fx) + at(i + 1, j + 1, k + 1) * fx;
  return (c00 * (1 - fy) + c10 * fy) * (1 - fz) + (c01 * (1 - fy) + c11 * fy) * fz;
}

double GridSdf::distance(const Vec3& p) const {
  const Vec3 c = p.cwiseMax(origin_).cwiseMin(grid_hi_);
  return lookup(c) + (p - c).norm();
}

SdfResult GridSdf::query(const Vec3& p) const {
  SdfResult r;
  const Vec3 c = p.cwiseMax(origin_).cwiseMin(grid_hi_);
  // Normal: central differences of the trilinear field (half a cell).
  const double h = 0.5 * cell_;
  Vec3 grad(lookup(c + Vec3(h, 0, 0)) - lookup(c - Vec3(h, 0, 0)), lookup(c + Vec3(0, h, 0)) - lookup(c - Vec3(0, h, 0)),
            lookup(c + Vec3(0, 0, h)) - lookup(c - Vec3(0, 0, h)));
  const double gn = grad.norm();
  r.normal = gn > 1e-12 ? Vec3(grad / gn) : Vec3::UnitZ();
  const double dc = lookup(c);
  r.closest = c - dc * r.normal;
  r.distance = dc + (p - c).norm();
  return r;
}

std::unique_ptr<Sdf> makeAnalyticSdf(const ObjectSpec& o) {
  switch (o.kind) {
    case ObjectSpec::Kind::Box: return std::make_unique<BoxSdf>(o.size);
    case ObjectSpec::Kind::Sphere: return std::make_unique<SphereSdf>(o.radius);
    case ObjectSpec::Kind::Cylinder: return std::make_unique<CylinderSdf>(o.radius, o.length);
    case ObjectSpec::Kind::Torus: return std::make_unique<TorusSdf>(o.major_radius, o.minor_radius);
    default: return std::make_unique<ConvexSdf>(o.mesh_vertices, o.mesh_triangles);
  }
}

std::unique_ptr<Sdf> makeObjectSdf(const ObjectSpec& o, double cell, bool force_grid) {
  const bool polyhedron = o.kind == ObjectSpec::Kind::Tetrahedron || o.kind == ObjectSpec::Kind::Octahedron ||
                          o.kind == ObjectSpec::Kind::Icosahedron;
  if (!polyhedron) {
    auto exact = makeAnalyticSdf(o);
    if (!force_grid) return exact;
    return std::make_unique<GridSdf>(*exact, cell, 0.04);
  }
  // Polyhedra (and any user mesh): sampled from the triangle mesh itself.
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;
  model::surfaceMesh(o, 96, v, t);
  const MeshSdf mesh(v, t);
  return std::make_unique<GridSdf>(mesh, cell, 0.04);
}

}  // namespace humanoid_skills::features
