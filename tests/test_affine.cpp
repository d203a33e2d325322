// IAffine (numeric/affine.hpp) at the level of its rounding errors: every rule must hold for the
// exact function at every point of the cube, checked here in exact rational arithmetic (GMP) for
// sums and products, in long double for sin and cos. Thin forms (no linear part, no remainder)
// make a rule's own rounding error the whole of its radius, so a rule that drops one of its
// rounding terms fails here even where the bounds tests, whose remainders are far wider, pass.
#include "cstab/numeric/affine.hpp"

#include <catch2/catch.hpp>
#include <gmpxx.h>

#include <cmath>
#include <random>
#include <vector>

using cstab::IAffine;

namespace {
struct Gen {
  std::mt19937_64 rng{20261218};
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }
  // doubles over many binades, now and then zero, exactly 1 or a power of two
  double value(int emin, int emax) {
    switch (integer(0, 9)) {
      case 0: return 0.0;
      case 1: return integer(0, 1) ? 1.0 : -1.0;
      case 2: return std::ldexp(1.0, integer(emin, emax));
      default: return std::ldexp(uniform(-1.0, 1.0), integer(emin, emax));
    }
  }
  // a form over count symbols: thin (constant, no remainder) a quarter of the time
  IAffine form(int count, int emin = -20, int emax = 20) {
    IAffine x(value(emin, emax));
    const int kind = integer(0, 3);
    if (kind == 0) return x;  // thin
    x.n = count;
    for (int k = 0; k < count; ++k) x.g[k] = integer(0, 3) == 0 ? 0.0 : value(emin - 4, emax);
    x.e = kind == 1 ? 0.0 : std::fabs(value(emin - 30, emax - 2));
    return x;
  }
  // a point of the cube: its corners half of the time
  std::vector<double> point(int count) {
    std::vector<double> u(static_cast<size_t>(count));
    for (double& t : u) t = integer(0, 1) ? (integer(0, 1) ? 1.0 : -1.0) : uniform(-1.0, 1.0);
    return u;
  }
  // where in [-e, e] the exact function sits: either end or inside
  double remainderFraction() {
    const int k = integer(0, 2);
    return k == 0 ? -1.0 : k == 1 ? 1.0 : uniform(-1.0, 1.0);
  }
};

mpq_class q(double x) { return mpq_class(x); }  // exact
// the form's linear part at u, exactly
mpq_class linear(const IAffine& x, const std::vector<double>& u) {
  mpq_class s = q(x.c);
  for (int k = 0; k < x.n; ++k) s += q(x.g[k]) * q(u[static_cast<size_t>(k)]);
  return s;
}
// a value the form stands for at u: the linear part plus t e, |t| <= 1 (t a double, exact)
mpq_class member(const IAffine& x, const std::vector<double>& u, double t) { return linear(x, u) + q(t) * q(x.e); }
bool holds(const IAffine& z, const std::vector<double>& u, const mpq_class& v) {
  const mpq_class d = v - linear(z, u);
  return abs(d) <= q(z.e);
}
}  // namespace

TEST_CASE("IAffine's sums and products enclose the exact result at points of the cube", "[affine]") {
  Gen G;
  int rounded = 0;  // thin products whose exact value is not a double: the rounding term is all there is
  for (int i = 0; i < 20000; ++i) {
    const int count = G.integer(1, 7);
    const IAffine x = G.form(count), y = G.form(count);
    const IAffine s = x + y, d = x - y, p = x * y, xx = x * x;
    REQUIRE(s.isFinite());
    REQUIRE(p.isFinite());
    for (int j = 0; j < 6; ++j) {
      const std::vector<double> u = G.point(count);
      const mpq_class X = member(x, u, G.remainderFraction()), Y = member(y, u, G.remainderFraction());
      REQUIRE(holds(s, u, X + Y));
      REQUIRE(holds(d, u, X - Y));
      REQUIRE(holds(p, u, X * Y));
      REQUIRE(holds(xx, u, X * X));
      if (x.n == 0 && x.e == 0.0 && y.n == 0 && y.e == 0.0 && X * Y != q(p.c)) ++rounded;
    }
    // and not absurdly wide: thin operands give a radius of a few ulps
    if (x.n == 0 && x.e == 0.0 && y.n == 0 && y.e == 0.0) {
      REQUIRE(p.e <= 4.0 * IAffine::kU * std::fabs(p.c) + 1e-300);
      REQUIRE(s.e <= 4.0 * IAffine::kU * std::fabs(s.c) + 1e-300);
    }
  }
  REQUIRE(rounded > 100);  // the thin cases exercise the rounding terms
}

TEST_CASE("IAffine's sin and cos enclose the long-double values at points of the cube", "[affine][trig]") {
  Gen G;
  for (int i = 0; i < 20000; ++i) {
    const int count = G.integer(1, 4);
    IAffine x = G.form(count, -12, 2);
    x.c = G.uniform(-8.0, 8.0);  // an angle
    const IAffine s = sin(x), c = cos(x);
    REQUIRE(s.isFinite());
    for (int j = 0; j < 6; ++j) {
      const std::vector<double> u = G.point(count);
      const mpq_class X = member(x, u, G.remainderFraction());
      const long double t = X.get_d() + (long double)mpq_class(X - mpq_class(X.get_d())).get_d();  // X to ~2^-106
      auto within = [&](const IAffine& z, long double v) {
        long double lin = z.c;
        for (int k = 0; k < z.n; ++k) lin += (long double)z.g[k] * (long double)u[static_cast<size_t>(k)];
        // long double's error in the sum and in sinl, cosl: a few 2^-64, far below IAffine's 2^-53 terms
        return std::fabs(v - lin) <= (long double)z.e + 1e-18L;
      };
      REQUIRE(within(s, sinl(t)));
      REQUIRE(within(c, cosl(t)));
    }
  }
}
