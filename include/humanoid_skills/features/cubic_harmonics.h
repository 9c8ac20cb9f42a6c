#pragma once
/// Cubic harmonics K_l^m, l <= 6 (docs/method.md §3), read from config/features/cubic_harmonics.txt.
/// All kept functions of a direction are evaluated in one pass: the monomials x^a y^b z^c of each
/// degree are computed once and every K is a dot product with its coefficient row.
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "humanoid_skills/features/polynomial.h"

namespace humanoid_skills::features {

struct HarmonicInfo {
  int l = 0, m = 0;        ///< degree and label m = -l .. l (row order in the table)
  std::string irrep, partner;
  std::string name() const;  ///< e.g. "K_4^-1"
};

/// The paper's default exclusions: K_2^-1, K_4^-4, K_4^-2, K_6^-6, K_6^-3.
std::vector<std::pair<int, int>> defaultExcludedHarmonics();

class CubicHarmonics {
 public:
  /// Reads the table, keeps l <= max_degree minus `excluded` (l, m) pairs. Every function is stored
  /// as a homogeneous polynomial of degree l (r^l K). Throws ConfigError naming the file and line.
  static CubicHarmonics load(const std::string& table_path, int max_degree,
                             const std::vector<std::pair<int, int>>& excluded = defaultExcludedHarmonics());

  int size() const { return static_cast<int>(info_.size()); }
  int maxDegree() const { return max_degree_; }
  const std::vector<HarmonicInfo>& functions() const { return info_; }
  const Polynomial& polynomial(int i) const { return polys_[i]; }

  /// Number of monomials of all degrees 0..maxDegree() (84 for l = 6).
  int numMonomials() const { return static_cast<int>(exponents_.size()); }
  /// The monomials of u (any vector; for a unit u they are the harmonics' basis), size numMonomials().
  void monomials(const Eigen::Vector3d& u, double* out) const;
  /// All kept K(u) for a unit direction u into out[0 .. size()).
  void evaluate(const Eigen::Vector3d& u, double* out) const;
  /// acc[k] += sum_j w[j] * monomial_k(ux[j], uy[j], uz[j]) over n <= 64 directions, vectorized
  /// over j (the CHWSC sum over a hand's segments).
  void accumulateMonomials(const double* ux, const double* uy, const double* uz, const double* w, int n,
                           double* acc) const;
  /// out[i] = sum_k coefficient(i, k) * mono[k]: K from (weighted sums of) monomials.
  void fromMonomials(const double* mono, double* out) const;

 private:
  int max_degree_ = 0;
  std::vector<HarmonicInfo> info_;
  std::vector<Polynomial> polys_;
  std::vector<std::array<int, 3>> exponents_;  ///< monomial k = x^a y^b z^c, grouped by degree
  /// Per kept function: first monomial of its degree and the dense coefficients over that degree.
  std::vector<int> row_start_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace humanoid_skills::features
