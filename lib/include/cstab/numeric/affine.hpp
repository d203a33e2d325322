// First-order affine forms: x(u) in c + sum_i g_i u_i + [-e, e] for every u in [-1, 1]^n, with
// the box's variables x_i = mid_i + rad_i u_i as the noise symbols u_i (affine arithmetic, the
// non-linear terms and all rounding errors gathered in the radius e).
//
// Rigour argument. c and the g_i are binary64 numbers, taken as exact, and e >= 0 is an upper
// bound: the statement above holds for the exact function at every u of the cube. Each rule
// keeps it true for its result:
//   x +- y   c and g add in floating point, e_x + e_y plus the rounding errors, each at most
//            u |result| (u = 2^-53, round to nearest; additions are exact in the subnormal range;
//            a g_i's error multiplies |u_i| <= 1);
//   x y      c_x c_y + sum_i (c_x g_y,i + c_y g_x,i) u_i in floating point (a product's error is
//            at most u |result| + 2^-1074), and the rest, |c_x| e_y + |c_y| e_x + |L_x L_y| +
//            |L_x| e_y + e_x |L_y| + e_x e_y, where |L| = |sum_i g_i u_i| <= sum_i |g_i| and
//            L_x L_y = sum_i g_x,i g_y,i u_i^2 + sum_{i != j} g_x,i g_y,j u_i u_j: the first sum,
//            with u_i^2 in [0, 1], has its midpoint moved into c and its half-width into e;
//   sin, cos Taylor's theorem about c with the Lagrange remainder, sin(c + d) = sin c + d cos c -
//            (d^2 / 2) sin(xi), xi between c and c + d: at most d^2 / 2 max |sin| over the range
//            of x. sin c and cos c are interval enclosures (interval.hpp, widened past libm's
//            error); their radii about the midpoints used go to e. Where e alone would be wider
//            than the natural enclosure of the result (wide boxes), the result is that enclosure
//            as a constant form;
// The sums of magnitudes are plain floating-point sums of non-negative terms, widened past
// their own summation error (kSumFactor) and multiplied out with upward rounding. A form with a
// part that is not finite encloses nothing: isFinite() says so, and callers throw.
//
// Against IDual's mean-value form, whose derivative enclosures hold over the whole box and are
// carried through the chain of joints by interval arithmetic, the g_i here are the derivatives
// at the centre (thin) and only the second-order part is enclosed (bounds/certify,
// docs/bounds.md).
#pragma once

#include "cstab/numeric/dual.hpp"

#include <array>
#include <cmath>

namespace cstab {

struct IAffine {
  double c = 0.0;
  std::array<double, kMaxDual> g;
  int n = 0;       //!< number of live noise symbols (the rest have g = 0)
  double e = 0.0;  //!< radius of the remainder, >= 0

  static constexpr double kU = 1.1102230246251565e-16;  // 2^-53
  // 1 + a relative margin past the error of a plain sum of up to a few thousand non-negative
  // terms, each partial sum rounding by at most u
  static constexpr double kSumFactor = 1.0 + 1e-12;
  static constexpr double kTiny = 4.9406564584124654e-324;  // 2^-1074: a product's absolute error in underflow

  IAffine() = default;
  IAffine(double x) : c(x) {}  // NOLINT: constants have no linear part
  IAffine(const Interval& x) : c(x.mid()), e(x.rad()) {}  // NOLINT
  // The variable x over the interval X as symbol i of count: mid(X) + rad(X) u_i.
  static IAffine variable(const Interval& X, int i, int count) {
    IAffine a(X.mid());
    a.n = count;
    for (int k = 0; k < count; ++k) a.g[k] = 0.0;
    a.g[i] = X.rad();
    return a;
  }
  // (one unsigned comparison for 0 <= k < n: without it GCC 12's -Warray-bounds, in the
  // sanitizer build, saw a negative k reach g[k] through the inlined sums)
  double coeff(int k) const { return static_cast<unsigned>(k) < static_cast<unsigned>(n) ? g[static_cast<size_t>(k)] : 0.0; }
  // an upper bound on sum_i |g_i|: the linear part lies in [-s, s]
  double spread() const {
    double s = 0.0;
    for (int k = 0; k < n; ++k) s += std::fabs(g[k]);
    return rnd::mul_up(s, kSumFactor);
  }
  // the value's range over the cube
  Interval range() const {
    const double d = rnd::add_up(spread(), e);
    return Interval(c) + Interval::raw(-d, d);
  }
  // the remainder as an interval
  Interval remainder() const { return Interval::raw(-e, e); }
  bool isFinite() const {
    if (!std::isfinite(c) || !std::isfinite(e)) return false;
    for (int k = 0; k < n; ++k)
      if (!std::isfinite(g[k])) return false;
    return true;
  }

  IAffine& operator+=(const IAffine& y) { return *this = *this + y; }
  IAffine& operator-=(const IAffine& y) { return *this = *this - y; }
  IAffine& operator*=(const IAffine& y) { return *this = *this * y; }

  friend IAffine operator-(const IAffine& x) {
    IAffine z(-x.c);
    z.e = x.e;
    z.n = x.n;
    for (int k = 0; k < x.n; ++k) z.g[k] = -x.g[k];
    return z;
  }
  friend IAffine operator+(const IAffine& x, const IAffine& y) { return sum(x, y, 1.0); }
  friend IAffine operator-(const IAffine& x, const IAffine& y) { return sum(x, y, -1.0); }
  friend IAffine operator*(const IAffine& x, const IAffine& y) {
    if (y.n == 0) return scaled(x, y.c, y.e);  // a constant factor (the bodies' parameters)
    if (x.n == 0) return scaled(y, x.c, x.e);
    const int n = std::max(x.n, y.n);
    double S = 0.0;                 // magnitudes whose u-multiple bounds the rounding errors
    double dpos = 0.0, dneg = 0.0;  // sum_i g_x,i g_y,i u_i^2 lies in [dneg, dpos]
    double sx = 0.0, sy = 0.0, sxy = 0.0;
    IAffine z;
    z.n = n;
    for (int k = 0; k < n; ++k) {
      const double a = x.coeff(k), b = y.coeff(k);
      const double p1 = x.c * b, p2 = y.c * a;
      z.g[k] = p1 + p2;
      S += std::fabs(p1) + std::fabs(p2) + std::fabs(z.g[k]);
      const double ab = a * b;
      dpos += std::max(ab, 0.0);
      dneg += std::min(ab, 0.0);
      sx += std::fabs(a);
      sy += std::fabs(b);
      sxy += std::fabs(ab);
    }
    // the diagonal sum's midpoint into c: c = c_x c_y + (dpos + dneg) / 2, its half-width to e
    const double cc = x.c * y.c, half = 0.5 * (dpos + dneg);
    z.c = cc + half;
    S += std::fabs(cc) + std::fabs(half) + std::fabs(z.c) + 0.5 * (dpos - dneg) + sxy;  // the last two: the a b's errors
    const double sxu = rnd::mul_up(sx, kSumFactor), syu = rnd::mul_up(sy, kSumFactor);
    // sum_{i != j} |g_x,i| |g_y,j| = sx sy - sum_i |g_x,i g_y,i|, the latter at least sxy (1 - margin) - n 2^-1074
    const double sxy_lo = std::max(0.0, rnd::add_down(rnd::mul_down(sxy, 2.0 - kSumFactor), -(n + 1.0) * kTiny));
    const double off = std::max(0.0, rnd::add_up(rnd::mul_up(sxu, syu), -sxy_lo));
    const double terms[] = {std::fabs(x.c) * y.e, std::fabs(y.c) * x.e, 0.5 * (dpos - dneg), off, sxu * y.e, x.e * syu,
                            x.e * y.e, S * kU, (4.0 * n + 4.0) * kTiny};
    z.e = widenedSum(terms);
    return z;
  }
  friend IAffine sin(const IAffine& x) {
    const Interval C(x.c), R = x.range();
    return outer(x, sin(C), cos(C), sin(R));
  }
  friend IAffine cos(const IAffine& x) {
    const Interval C(x.c), R = x.range();
    return outer(x, cos(C), -sin(C), cos(R));
  }
  friend IAffine sqr(const IAffine& x) { return x * x; }

 private:
  // An upper bound on the exact sum of terms t_j >= 0, each a double or a product of two or
  // three non-negative doubles rounded to nearest (a sum of magnitudes in one case): such a
  // product is at most fl(.) (1 + u)^2 + 2 2^-1074, and the plain sum of N terms is within
  // (N - 1) u of its own magnitude, so kSumFactor's margin (1e-12, far above (N + 2) u for N in
  // the tens) and N 2^-1074 per product cover every rounding error: two directed roundings
  // instead of two per term (the product rule's tail was a chain of eighteen).
  template <size_t N> static double widenedSum(const double (&t)[N]) {
    double s = 0.0;
    for (double v : t) s += v;
    return rnd::add_up(rnd::mul_up(s, kSumFactor), 2.0 * static_cast<double>(N) * kTiny);
  }
  static IAffine sum(const IAffine& x, const IAffine& y, double sign) {
    IAffine z(x.c + sign * y.c);
    z.n = std::max(x.n, y.n);
    double S = std::fabs(z.c);
    for (int k = 0; k < z.n; ++k) {
      z.g[k] = x.coeff(k) + sign * y.coeff(k);
      S += std::fabs(z.g[k]);
    }
    z.e = rnd::add_up(rnd::add_up(x.e, y.e), rnd::mul_up(rnd::mul_up(S, kSumFactor), kU));
    return z;
  }
  // x times every number within ek of k
  static IAffine scaled(const IAffine& x, double k, double ek) {
    IAffine z(x.c * k);
    z.n = x.n;
    double S = std::fabs(z.c), G = 0.0;
    for (int j = 0; j < x.n; ++j) {
      z.g[j] = x.g[j] * k;
      S += std::fabs(z.g[j]);
      G += std::fabs(x.g[j]);
    }
    // (k + t)(c + L + r) - k c - k L = k r + t (c + L + r), |t| <= ek
    const double xr = rnd::add_up(rnd::add_up(std::fabs(x.c), rnd::mul_up(G, kSumFactor)), x.e);  // |x| over the cube
    const double terms[] = {std::fabs(k) * x.e, ek * xr, S * kU, (x.n + 1.0) * kTiny};
    z.e = widenedSum(terms);
    return z;
  }
  // f(x) from f(c) in F, f'(c) in D and |f''| <= mag(Range) over x's range (sin and cos, Range
  // enclosing f there): F's midpoint as the new centre, x's linear part times D's midpoint, and
  // to e: F's radius, D's radius times |L|, |D| e_x, the rounding errors and the Lagrange
  // remainder (d^2 / 2) mag(Range) with |d| <= sum |g_i| + e_x. Range itself where that is narrower.
  static IAffine outer(const IAffine& x, const Interval& F, const Interval& D, const Interval& Range) {
    const double G = x.spread();
    const double d = rnd::add_up(G, x.e);
    const double dm = D.mid();
    IAffine z(F.mid());
    z.n = x.n;
    double S = 0.0;
    for (int j = 0; j < x.n; ++j) {
      z.g[j] = x.g[j] * dm;
      S += std::fabs(z.g[j]);
    }
    const double terms[] = {F.rad(), D.rad() * G, D.mag() * x.e, S * kU, x.n * kTiny, 0.5 * d * d * Range.mag()};
    z.e = widenedSum(terms);
    if (!(rnd::add_up(z.e, z.e) <= Range.width())) return IAffine(Range);
    return z;
  }
};

inline bool operator==(const IAffine& a, const IAffine& b) { return a.c == b.c && a.e == b.e && a.n == 0 && b.n == 0; }
inline bool operator!=(const IAffine& a, const IAffine& b) { return !(a == b); }

}  // namespace cstab

namespace Eigen {
template <>
struct NumTraits<cstab::IAffine> : cstab::detail::WrappedDoubleNumTraits<cstab::IAffine, 20, 40, 80> {};
}  // namespace Eigen
