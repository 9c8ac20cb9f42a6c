#pragma once
/// A plain, slow reference for the cubic harmonics (tests and bench/features_cost only): each K is
/// expanded once in real tesseral spherical harmonics built from std::sph_legendre (coefficients by
/// quadrature), then evaluated function by function, term by term.
#include <Eigen/Core>
#include <vector>

#include "humanoid_skills/features/cubic_harmonics.h"

namespace humanoid_skills::features {

/// Real orthonormal spherical harmonic Y_l^m at polar angle theta, azimuth phi (std::sph_legendre).
double tesseralHarmonic(int l, int m, double theta, double phi);

class ReferenceHarmonics {
 public:
  explicit ReferenceHarmonics(const CubicHarmonics& table);
  /// K_i(u) for a unit u, one function at a time.
  double evaluate(int i, const Eigen::Vector3d& u) const;
  /// Expansion coefficients of function i over m' = -l .. l.
  const std::vector<double>& coefficients(int i) const { return coeff_[i]; }

 private:
  std::vector<int> degree_;
  std::vector<std::vector<double>> coeff_;
};

/// Product Gauss-Legendre (in cos theta) x uniform (in phi) quadrature on the unit sphere: exact for
/// polynomials of degree < 2 n_theta in cos theta and trigonometric degree < n_phi in phi.
struct SphereQuadrature {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;  ///< sum to 4 pi
  SphereQuadrature(int n_theta, int n_phi);
};

}  // namespace humanoid_skills::features
