#include "humanoid_skills/features/cubic_harmonics.h"

#include <fstream>
#include <sstream>

#include "humanoid_skills/common/errors.h"

namespace humanoid_skills::features {

std::string HarmonicInfo::name() const { return "K_" + std::to_string(l) + "^" + std::to_string(m); }

std::vector<std::pair<int, int>> defaultExcludedHarmonics() { return {{2, -1}, {4, -4}, {4, -2}, {6, -6}, {6, -3}}; }

CubicHarmonics CubicHarmonics::load(const std::string& path, int max_degree,
                                    const std::vector<std::pair<int, int>>& excluded) {
  if (max_degree < 0 || max_degree > 6) {
    throw ConfigError(path + ": degree " + std::to_string(max_degree) + " is outside the table's 0..6");
  }
  std::ifstream f(path);
  if (!f) throw ConfigError(path + ": cannot open the cubic harmonics table");
  CubicHarmonics h;
  h.max_degree_ = max_degree;
  for (int d = 0; d <= max_degree; ++d) {
    for (int a = d; a >= 0; --a) {
      for (int b = d - a; b >= 0; --b) h.exponents_.push_back({a, b, d - a - b});
    }
  }
  std::string line;
  int line_no = 0, current_l = -1, row_in_l = 0;
  std::vector<int> count(7, 0);
  while (std::getline(f, line)) {
    ++line_no;
    if (line.rfind("l=", 0) != 0) continue;
    const auto colon = line.find(':');
    const auto keq = line.find("K =");
    if (keq == std::string::npos) continue;  // the "l=N: ... functions" summary lines
    (void)colon;
    std::istringstream in(line.substr(2));
    int l = -1;
    std::string irrep, partner;
    in >> l >> irrep >> partner;
    const std::string where = path + ":" + std::to_string(line_no);
    if (l < 0 || l > 6) throw ConfigError(where + ": bad degree");
    if (l != current_l) {
      current_l = l;
      row_in_l = 0;
    }
    const int m = row_in_l - l;
    ++row_in_l;
    ++count[l];
    if (l > max_degree) continue;
    bool skip = false;
    for (const auto& e : excluded) skip = skip || (e.first == l && e.second == m);
    if (skip) continue;
    Polynomial p = parsePolynomial(line.substr(keq + 3), where);
    // Homogenize: on the unit sphere x^2 + y^2 + z^2 = 1, so a lower-degree term times r^2 is the
    // same function; r^l K is then a homogeneous degree-l polynomial.
    const Polynomial r2 = Polynomial::variable(0) * Polynomial::variable(0) +
                          Polynomial::variable(1) * Polynomial::variable(1) +
                          Polynomial::variable(2) * Polynomial::variable(2);
    Polynomial hom;
    for (const auto& [e, c] : p.terms) {
      const int d = e[0] + e[1] + e[2];
      if ((l - d) % 2 != 0 || d > l) throw ConfigError(where + ": term of degree " + std::to_string(d) + " in an l=" + std::to_string(l) + " function");
      Polynomial t;
      t.terms[e] = c;
      for (int k = 0; k < (l - d) / 2; ++k) t = t * r2;
      hom = hom + t;
    }
    h.info_.push_back({l, m, irrep, partner});
    h.polys_.push_back(hom);
  }
  for (int l = 0; l <= max_degree; ++l) {
    if (count[l] != 2 * l + 1) {
      throw ConfigError(path + ": l=" + std::to_string(l) + " has " + std::to_string(count[l]) + " functions, expected " +
                        std::to_string(2 * l + 1));
    }
  }
  // Dense coefficient rows over the monomials of each function's own degree.
  for (std::size_t i = 0; i < h.polys_.size(); ++i) {
    const int l = h.info_[i].l;
    int start = 0;
    for (int d = 0; d < l; ++d) start += (d + 1) * (d + 2) / 2;
    const int n = (l + 1) * (l + 2) / 2;
    std::vector<double> row(n, 0.0);
    for (int k = 0; k < n; ++k) {
      auto it = h.polys_[i].terms.find(h.exponents_[start + k]);
      if (it != h.polys_[i].terms.end()) row[k] = it->second;
    }
    h.row_start_.push_back(start);
    h.rows_.push_back(row);
  }
  return h;
}

void CubicHarmonics::monomials(const Eigen::Vector3d& u, double* out) const {
  double px[7], py[7], pz[7];
  px[0] = py[0] = pz[0] = 1.0;
  for (int k = 1; k <= max_degree_; ++k) {
    px[k] = px[k - 1] * u.x();
    py[k] = py[k - 1] * u.y();
    pz[k] = pz[k - 1] * u.z();
  }
  for (std::size_t k = 0; k < exponents_.size(); ++k) {
    const auto& e = exponents_[k];
    out[k] = px[e[0]] * py[e[1]] * pz[e[2]];
  }
}

namespace {
// acc[k] += sum_j w[j] x[j]^a y[j]^b z[j]^c for every monomial k = (a, b, c) of degree <= deg,
// in exponents_ order, for n <= 64 directions. One function (cloned for AVX2 and the baseline) so
// that the short loops over j stay inlined and vectorized.
__attribute__((target_clones("avx2", "default"))) void accumulateAll(const double* __restrict ux,
                                                                      const double* __restrict uy,
                                                                      const double* __restrict uz,
                                                                      const double* __restrict w, int n, int deg,
                                                                      double* __restrict acc) {
  double px[7][64], py[7][64], pz[7][64], wx[64];
  for (int j = 0; j < n; ++j) px[0][j] = py[0][j] = pz[0][j] = 1.0;
  for (int a = 1; a <= deg; ++a) {
    for (int j = 0; j < n; ++j) {
      px[a][j] = px[a - 1][j] * ux[j];
      py[a][j] = py[a - 1][j] * uy[j];
      pz[a][j] = pz[a - 1][j] * uz[j];
    }
  }
  int k = 0;
  for (int d = 0; d <= deg; ++d) {
    for (int a = d; a >= 0; --a) {
      for (int j = 0; j < n; ++j) wx[j] = w[j] * px[a][j];
      for (int b = d - a; b >= 0; --b) {
        const double* yb = py[b];
        const double* zc = pz[d - a - b];
        double s = 0.0;
        for (int j = 0; j < n; ++j) s += wx[j] * yb[j] * zc[j];
        acc[k++] += s;
      }
    }
  }
}
}  // namespace

void CubicHarmonics::accumulateMonomials(const double* ux, const double* uy, const double* uz, const double* w,
                                         int n, double* acc) const {
  accumulateAll(ux, uy, uz, w, n, max_degree_, acc);
}

void CubicHarmonics::fromMonomials(const double* mono, double* out) const {
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const double* m = mono + row_start_[i];
    const std::vector<double>& r = rows_[i];
    double s = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k) s += r[k] * m[k];
    out[i] = s;
  }
}

void CubicHarmonics::evaluate(const Eigen::Vector3d& u, double* out) const {
  double mono[84];
  monomials(u, mono);
  fromMonomials(mono, out);
}

}  // namespace humanoid_skills::features
