#include "humanoid_skills/features/surface_sampling.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/features/sdf.h"

namespace humanoid_skills::features {

using model::ObjectSpec;
using Vec3 = Eigen::Vector3d;

double meanCurvature(const ObjectSpec& o, const Vec3& p) {
  switch (o.kind) {
    case ObjectSpec::Kind::Sphere:
      return 1.0 / o.radius;
    case ObjectSpec::Kind::Cylinder: {
      // Side: H = 1 / (2 r); caps: 0 (the rim edge is a set of measure zero).
      const double rho = std::hypot(p.x(), p.y());
      const bool on_cap = std::abs(std::abs(p.z()) - o.length / 2) < 1e-9 && rho < o.radius - 1e-9;
      return on_cap ? 0.0 : 1.0 / (2.0 * o.radius);
    }
    case ObjectSpec::Kind::Torus: {
      // H = (R + 2 r cos v) / (2 r (R + r cos v)), v the tube angle (cos v = (rho - R) / r).
      const double rho = std::hypot(p.x(), p.y());
      const double cv = std::clamp((rho - o.major_radius) / o.minor_radius, -1.0, 1.0);
      return std::abs((o.major_radius + 2 * o.minor_radius * cv) /
                      (2 * o.minor_radius * (o.major_radius + o.minor_radius * cv)));
    }
    default:
      return 0.0;  // box and polyhedra: flat faces
  }
}

double curvatureWeight(double kappa, const SurfaceSamplingConfig& c) {
  if (kappa <= 0) return c.weight_floor;
  const double x = (1.0 / kappa - c.hand_length) / c.hand_length;
  return std::max(c.weight_floor, std::exp(-x * x));
}

std::vector<Vec3> sampleSurface(const ObjectSpec& o, const SurfaceSamplingConfig& c) {
  if (c.samples < 1 || c.candidates < c.samples) {
    throw ConfigError("surface sampling: need 1 <= samples <= candidates (samples " + std::to_string(c.samples) +
                      ", candidates " + std::to_string(c.candidates) + ")");
  }
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;
  model::surfaceMesh(o, 128, v, t);
  // Uniform candidates on the tessellation, projected onto the exact surface.
  std::vector<double> area(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    area[i] = 0.5 * (v[t[i][1]] - v[t[i][0]]).cross(v[t[i][2]] - v[t[i][0]]).norm();
  }
  std::mt19937_64 rng(c.seed);
  std::discrete_distribution<std::size_t> pick_tri(area.begin(), area.end());
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const auto sdf = makeAnalyticSdf(o);
  std::vector<Vec3> cand(c.candidates);
  std::vector<double> weight(c.candidates);
  for (int k = 0; k < c.candidates; ++k) {
    const auto& f = t[pick_tri(rng)];
    double a = u01(rng), b = u01(rng);
    if (a + b > 1) {
      a = 1 - a;
      b = 1 - b;
    }
    const Vec3 q = v[f[0]] + a * (v[f[1]] - v[f[0]]) + b * (v[f[2]] - v[f[0]]);
    cand[k] = sdf->query(q).closest;
    weight[k] = curvatureWeight(meanCurvature(o, cand[k]), c);
  }
  // K draws proportional to the weights.
  std::discrete_distribution<int> pick(weight.begin(), weight.end());
  std::vector<Vec3> out(c.samples);
  for (int k = 0; k < c.samples; ++k) out[k] = cand[pick(rng)];
  return out;
}

}  // namespace humanoid_skills::features
