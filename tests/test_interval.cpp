// Outward rounding: every operation encloses the exact result, computed here in long double
// (64-bit significand: the exact product or sum of two doubles is within 2^-11 ulp of it,
// while our bounds are at least half an ulp away from the round-to-nearest result).
#include "cstab/numeric/interval.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>
#include <algorithm>
#include <limits>

using cstab::Interval;

namespace {
bool encloses(const Interval& x, long double v) { return (long double)x.lo() <= v && v <= (long double)x.hi(); }

struct Sampler {
  std::mt19937_64 rng{12345};
  double value() {
    std::uniform_real_distribution<double> m(-1.0, 1.0);
    std::uniform_int_distribution<int> e(-30, 30);
    return std::ldexp(m(rng), e(rng));
  }
  Interval interval() {
    double a = value(), b = value();
    if (a > b) std::swap(a, b);
    return Interval(a, b);
  }
  double inside(const Interval& x) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double t = u(rng);
    const double v = x.lo() + t * (x.hi() - x.lo());
    return std::min(std::max(v, x.lo()), x.hi());
  }
};
}  // namespace

TEST_CASE("interval operations enclose the exact result at random points", "[interval]") {
  Sampler s;
  for (int i = 0; i < 20000; ++i) {
    const Interval x = s.interval(), y = s.interval();
    const double a = s.inside(x), b = s.inside(y);
    const long double A = a, B = b;
    REQUIRE(encloses(x + y, A + B));
    REQUIRE(encloses(x - y, A - B));
    REQUIRE(encloses(x * y, A * B));
    REQUIRE(encloses(sqr(x), A * A));
    if (!y.contains_zero()) REQUIRE(encloses(x / y, A / B));
    const Interval ax = abs(x);
    REQUIRE(encloses(sqrt(ax), std::sqrt((long double)s.inside(ax))) == true);
  }
}

// The outward step is std::nextafter towards +inf (and -inf), at every kind of double.
TEST_CASE("the outward step is the next double, at zeros, subnormals, extremes and infinities", "[interval]") {
  const double dmin = std::numeric_limits<double>::denorm_min(), big = std::numeric_limits<double>::max();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> xs{0.0, -0.0, dmin, -dmin, 2.0 * dmin, std::numeric_limits<double>::min(),
                         -std::numeric_limits<double>::min(), 1.0, -1.0, big, -big, inf, -inf};
  Sampler s;
  for (int i = 0; i < 20000; ++i) xs.push_back(i % 2 ? s.value() : std::ldexp(s.value(), -1040));  // some subnormal
  for (double x : xs) {
    INFO(x);
    REQUIRE(cstab::rnd::up(x) == std::nextafter(x, inf));
    REQUIRE(cstab::rnd::down(x) == std::nextafter(x, -inf));
  }
  REQUIRE(std::isnan(cstab::rnd::up(std::numeric_limits<double>::quiet_NaN())));
}

// The product takes, by the factors' signs, only the endpoint products that can be its ends:
// it must equal the one-ulp-outward hull of all four (computed here directly) for every sign
// pattern, zeros and point intervals included, and stay an enclosure with infinite bounds.
TEST_CASE("the product is the outward hull of the four endpoint products for every sign pattern", "[interval]") {
  Sampler s;
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> kind(0, 5);
  auto pick = [&]() {  // both signs, straddling, touching 0 at either end, a point, [0, 0]
    double a = std::fabs(s.value()), b = std::fabs(s.value());
    if (a > b) std::swap(a, b);
    switch (kind(rng)) {
      case 0: return Interval(a, b);
      case 1: return Interval(-b, -a);
      case 2: return Interval(-a, b);
      case 3: return Interval(0.0, b);
      case 4: return Interval(-b, 0.0);
      default: return rng() % 2 ? Interval(-a) : Interval(0.0);
    }
  };
  for (int i = 0; i < 50000; ++i) {
    const Interval x = pick(), y = pick();
    const Interval p = x * y;
    const double q[4] = {x.lo() * y.lo(), x.lo() * y.hi(), x.hi() * y.lo(), x.hi() * y.hi()};
    const double lo = *std::min_element(q, q + 4), hi = *std::max_element(q, q + 4);
    INFO(x << " * " << y << " = " << p);
    const bool zero_factor = (x.lo() == 0.0 && x.hi() == 0.0) || (y.lo() == 0.0 && y.hi() == 0.0);
    const bool exact_lo = zero_factor || (lo == 0.0 && x.lo() >= 0.0 && y.lo() >= 0.0);
    REQUIRE(p.lo() == (exact_lo ? 0.0 : cstab::rnd::down(lo)));
    REQUIRE(p.hi() == (zero_factor ? 0.0 : cstab::rnd::up(hi)));
    const long double A = s.inside(x), B = s.inside(y);
    REQUIRE(encloses(p, A * B));
  }
  const double inf = std::numeric_limits<double>::infinity();
  // infinite bounds (an overflowed enclosure): the hull of the four products with 0 * inf = 0
  const std::vector<Interval> ext{Interval(0.0, inf), Interval(-inf, 0.0), Interval(-inf, inf), Interval(1.0, inf),
                                  Interval(-inf, -2.0), Interval(0.0, 3.0), Interval(-3.0, 0.0), Interval(-1.0, 2.0),
                                  Interval(2.0), Interval(-2.0, -1.0)};
  auto g = [](double u, double v) { return (u == 0.0 || v == 0.0) ? 0.0 : u * v; };
  for (const Interval& x : ext)
    for (const Interval& y : ext) {
      const double q[4] = {g(x.lo(), y.lo()), g(x.lo(), y.hi()), g(x.hi(), y.lo()), g(x.hi(), y.hi())};
      const double lo = *std::min_element(q, q + 4), hi = *std::max_element(q, q + 4);
      const Interval p = x * y;
      INFO(x << " * " << y << " = " << p);
      REQUIRE(p.lo() == ((lo == 0.0 && x.lo() >= 0.0 && y.lo() >= 0.0) ? 0.0 : cstab::rnd::down(lo)));
      REQUIRE(p.hi() == cstab::rnd::up(hi));
    }
  const Interval w = Interval(-1.0, 2.0) * Interval(0.0, inf);
  REQUIRE((w.lo() == -inf && w.hi() == inf));
  const Interval v = Interval(0.0, 1.0) * Interval(-inf, -1.0);
  REQUIRE((v.lo() == -inf && v.hi() >= 0.0 && v.hi() <= std::numeric_limits<double>::denorm_min()));  // 0 * -inf: no NaN
}

TEST_CASE("sqrt encloses at the bounds and rejects negative arguments", "[interval]") {
  Sampler s;
  for (int i = 0; i < 20000; ++i) {
    const double a = std::fabs(s.value());
    REQUIRE(encloses(sqrt(Interval(a)), std::sqrt((long double)a)));
  }
  REQUIRE_THROWS_AS(sqrt(Interval(-1.0, 1.0)), std::domain_error);
  REQUIRE(sqrt_nonneg(Interval(-1e-300, 4.0)).hi() >= 2.0);
  REQUIRE_THROWS_AS(Interval(1.0) / Interval(-1.0, 1.0), std::domain_error);
  REQUIRE_THROWS_AS(Interval(2.0, 1.0), std::domain_error);
}

TEST_CASE("round-to-nearest without widening is caught by the enclosure check", "[interval][broken]") {
  // The same check applied to point results of round-to-nearest (no outward step) must fail
  // somewhere: this is what the outward rounding is for.
  Sampler s;
  int misses = 0;
  for (int i = 0; i < 2000; ++i) {
    const double a = s.value(), b = s.value();
    const Interval naive(a * b, a * b);
    if (!encloses(naive, (long double)a * (long double)b)) ++misses;
  }
  REQUIRE(misses > 0);
}

TEST_CASE("exact zero stays exact and the degenerate cases", "[interval]") {
  const Interval z(0.0);
  REQUIRE((z * Interval(1.0, 2.0)).hi() == 0.0);
  REQUIRE((z + Interval(1.0, 2.0)).lo() == 1.0);
  REQUIRE((Interval(3.0) * Interval(4.0)).contains(12.0));
  REQUIRE(Interval(1.0, 3.0).mid() == 2.0);
  REQUIRE(pow_int(Interval(-2.0, 1.0), 2).lo() >= 0.0);
  REQUIRE(pow_int(Interval(-2.0, 1.0), 2).hi() >= 4.0);
}

TEST_CASE("sin and cos enclose the long-double values at random points", "[interval][trig]") {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> c(-20.0, 20.0), w(0.0, 4.0), u(0.0, 1.0);
  for (int i = 0; i < 40000; ++i) {
    const double a = c(rng);
    const double width = i % 4 == 0 ? 0.0 : w(rng) * std::pow(10.0, -static_cast<int>(u(rng) * 12));
    const Interval x(a, a + width);
    const Interval s = sin(x), co = cos(x);
    for (int j = 0; j < 4; ++j) {
      const double t = x.lo() + u(rng) * (x.hi() - x.lo());
      REQUIRE(encloses(s, sinl((long double)t)));
      REQUIRE(encloses(co, cosl((long double)t)));
    }
    REQUIRE(encloses(s, sinl((long double)x.lo())));
    REQUIRE(encloses(co, cosl((long double)x.hi())));
    REQUIRE(s.lo() >= -1.0);
    REQUIRE(co.hi() <= 1.0);
  }
}

TEST_CASE("sin and cos get the exact extrema inside the range", "[interval][trig]") {
  CHECK(sin(Interval(1.5, 1.6)).hi() == 1.0);             // pi/2
  CHECK(cos(Interval(3.1, 3.2)).lo() == -1.0);            // pi
  CHECK(cos(Interval(-0.1, 0.1)).hi() == 1.0);
  CHECK(sin(Interval(-1.6, -1.5)).lo() == -1.0);
  CHECK(sin(Interval(0.1, 0.2)).hi() < 0.2);              // no extremum: tight
  CHECK(cos(Interval(0.0, 7.0)).lo() == -1.0);
}
