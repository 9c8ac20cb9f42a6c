#pragma once
/// Homogeneous-or-not polynomials in (x, y, z) and a small parser for the sympy-style expressions of
/// config/features/cubic_harmonics.txt (numbers, x, y, z, pi, sqrt(), + - * /, ** integer).
#include <array>
#include <map>
#include <string>

namespace humanoid_skills::features {

/// Sum of coefficient * x^a y^b z^c, keyed by (a, b, c).
struct Polynomial {
  std::map<std::array<int, 3>, double> terms;
  static Polynomial constant(double c);
  static Polynomial variable(int axis);
  Polynomial operator+(const Polynomial& o) const;
  Polynomial operator-(const Polynomial& o) const;
  Polynomial operator*(const Polynomial& o) const;
  Polynomial scaled(double s) const;
  bool isConstant() const;
  double constantValue() const;
  int degree() const;
  double evaluate(double x, double y, double z) const;
};

/// Parses an expression; throws ConfigError naming `where` and the position on a syntax error.
Polynomial parsePolynomial(const std::string& expression, const std::string& where);

}  // namespace humanoid_skills::features
