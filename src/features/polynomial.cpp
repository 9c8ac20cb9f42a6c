#include "humanoid_skills/features/polynomial.h"

#include <cctype>
#include <cmath>

#include "humanoid_skills/common/errors.h"

namespace humanoid_skills::features {

Polynomial Polynomial::constant(double c) {
  Polynomial p;
  if (c != 0.0) p.terms[{0, 0, 0}] = c;
  return p;
}

Polynomial Polynomial::variable(int axis) {
  Polynomial p;
  std::array<int, 3> e{0, 0, 0};
  e[axis] = 1;
  p.terms[e] = 1.0;
  return p;
}

Polynomial Polynomial::operator+(const Polynomial& o) const {
  Polynomial r = *this;
  for (const auto& [e, c] : o.terms) r.terms[e] += c;
  return r;
}

Polynomial Polynomial::operator-(const Polynomial& o) const { return *this + o.scaled(-1.0); }

Polynomial Polynomial::operator*(const Polynomial& o) const {
  Polynomial r;
  for (const auto& [e1, c1] : terms) {
    for (const auto& [e2, c2] : o.terms) {
      r.terms[{e1[0] + e2[0], e1[1] + e2[1], e1[2] + e2[2]}] += c1 * c2;
    }
  }
  return r;
}

Polynomial Polynomial::scaled(double s) const {
  Polynomial r = *this;
  for (auto& kv : r.terms) kv.second *= s;
  return r;
}

bool Polynomial::isConstant() const {
  for (const auto& [e, c] : terms) {
    if ((e[0] || e[1] || e[2]) && c != 0.0) return false;
  }
  return true;
}

double Polynomial::constantValue() const {
  auto it = terms.find({0, 0, 0});
  return it == terms.end() ? 0.0 : it->second;
}

int Polynomial::degree() const {
  int d = 0;
  for (const auto& [e, c] : terms) {
    if (c != 0.0) d = std::max(d, e[0] + e[1] + e[2]);
  }
  return d;
}

double Polynomial::evaluate(double x, double y, double z) const {
  double s = 0.0;
  for (const auto& [e, c] : terms) s += c * std::pow(x, e[0]) * std::pow(y, e[1]) * std::pow(z, e[2]);
  return s;
}

namespace {

// Recursive descent: expr = term {(+|-) term}; term = power {(*|/) power};
// power = unary [** integer]; unary = [-|+] primary; primary = number | x | y | z | pi |
// sqrt(expr) | (expr).
class Parser {
 public:
  Parser(const std::string& s, const std::string& where) : s_(s), where_(where) {}
  Polynomial parse() {
    Polynomial p = expr();
    skip();
    if (i_ != s_.size()) fail("unexpected '" + s_.substr(i_, 1) + "'");
    return p;
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw ConfigError(where_ + ": cannot parse expression at character " + std::to_string(i_) + " (" + what +
                      "): " + s_);
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(const std::string& tok) {
    skip();
    if (s_.compare(i_, tok.size(), tok) == 0) {
      i_ += tok.size();
      return true;
    }
    return false;
  }
  Polynomial expr() {
    Polynomial p = term();
    for (;;) {
      if (eat("+")) p = p + term();
      else if (eat("-")) p = p - term();
      else return p;
    }
  }
  Polynomial term() {
    Polynomial p = power();
    for (;;) {
      skip();
      if (s_.compare(i_, 2, "**") == 0) return p;  // handled in power()
      if (eat("*")) {
        p = p * power();
      } else if (eat("/")) {
        const Polynomial d = power();
        if (!d.isConstant() || d.constantValue() == 0.0) fail("division by a non-constant or zero");
        p = p.scaled(1.0 / d.constantValue());
      } else {
        return p;
      }
    }
  }
  Polynomial power() {
    Polynomial base = unary();
    if (eat("**")) {
      skip();
      std::size_t j = i_;
      while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) ++j;
      if (j == i_) fail("expected an integer exponent");
      const int n = std::stoi(s_.substr(i_, j - i_));
      i_ = j;
      Polynomial r = Polynomial::constant(1.0);
      for (int k = 0; k < n; ++k) r = r * base;
      return r;
    }
    return base;
  }
  Polynomial unary() {
    if (eat("-")) return unary().scaled(-1.0);
    if (eat("+")) return unary();
    return primary();
  }
  Polynomial primary() {
    skip();
    if (eat("(")) {
      Polynomial p = expr();
      if (!eat(")")) fail("expected ')'");
      return p;
    }
    if (eat("sqrt(")) {
      Polynomial p = expr();
      if (!eat(")")) fail("expected ')' after sqrt argument");
      if (!p.isConstant() || p.constantValue() < 0) fail("sqrt of a non-constant or negative value");
      return Polynomial::constant(std::sqrt(p.constantValue()));
    }
    if (eat("pi")) return Polynomial::constant(M_PI);
    if (i_ < s_.size() && (s_[i_] == 'x' || s_[i_] == 'y' || s_[i_] == 'z')) {
      const int axis = s_[i_] - 'x';
      ++i_;
      return Polynomial::variable(axis);
    }
    std::size_t j = i_;
    while (j < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[j])) || s_[j] == '.')) ++j;
    if (j == i_) fail("expected a number, x, y, z, pi, sqrt() or '('");
    const double v = std::stod(s_.substr(i_, j - i_));
    i_ = j;
    return Polynomial::constant(v);
  }

  const std::string& s_;
  const std::string& where_;
  std::size_t i_ = 0;
};

}  // namespace

Polynomial parsePolynomial(const std::string& e, const std::string& where) { return Parser(e, where).parse(); }

}  // namespace humanoid_skills::features
