#include "humanoid_skills/features/reference_harmonics.h"

#include <cmath>

namespace humanoid_skills::features {

double tesseralHarmonic(int l, int m, double theta, double phi) {
  const unsigned am = static_cast<unsigned>(std::abs(m));
  const double p = std::sph_legendre(static_cast<unsigned>(l), am, theta);
  if (m == 0) return p;
  return m > 0 ? std::sqrt(2.0) * p * std::cos(am * phi) : std::sqrt(2.0) * p * std::sin(am * phi);
}

SphereQuadrature::SphereQuadrature(int n_theta, int n_phi) {
  // Gauss-Legendre nodes by Newton iteration on P_n.
  std::vector<double> x(n_theta), w(n_theta);
  for (int i = 0; i < n_theta; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (n_theta + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n_theta; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n_theta * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[i] = z;
    w[i] = 2.0 / ((1 - z * z) * dp * dp);
  }
  for (int i = 0; i < n_theta; ++i) {
    const double st = std::sqrt(1 - x[i] * x[i]);
    for (int k = 0; k < n_phi; ++k) {
      const double phi = 2 * M_PI * k / n_phi;
      points.emplace_back(st * std::cos(phi), st * std::sin(phi), x[i]);
      weights.push_back(w[i] * 2 * M_PI / n_phi);
    }
  }
}

ReferenceHarmonics::ReferenceHarmonics(const CubicHarmonics& table) {
  const SphereQuadrature q(16, 32);
  for (int i = 0; i < table.size(); ++i) {
    const int l = table.functions()[i].l;
    degree_.push_back(l);
    std::vector<double> c(2 * l + 1, 0.0);
    for (std::size_t k = 0; k < q.points.size(); ++k) {
      const Eigen::Vector3d& u = q.points[k];
      const double theta = std::acos(std::clamp(u.z(), -1.0, 1.0)), phi = std::atan2(u.y(), u.x());
      const double kval = table.polynomial(i).evaluate(u.x(), u.y(), u.z());
      for (int m = -l; m <= l; ++m) c[m + l] += q.weights[k] * kval * tesseralHarmonic(l, m, theta, phi);
    }
    coeff_.push_back(c);
  }
}

double ReferenceHarmonics::evaluate(int i, const Eigen::Vector3d& u) const {
  const int l = degree_[i];
  const double theta = std::acos(std::clamp(u.z(), -1.0, 1.0)), phi = std::atan2(u.y(), u.x());
  double s = 0.0;
  for (int m = -l; m <= l; ++m) s += coeff_[i][m + l] * tesseralHarmonic(l, m, theta, phi);
  return s;
}

}  // namespace humanoid_skills::features
