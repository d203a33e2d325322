// Outward-rounded interval arithmetic on binary64.
//
// Rigour argument. IEEE 754 requires +, -, *, / and sqrt to return the exact result
// rounded to nearest, so the exact result lies within half an ulp of the returned value.
// Every operation here computes its bounds in round-to-nearest and then steps each bound
// one ulp outward with std::nextafter, which encloses the exact result whatever the
// rounding direction was. Nothing depends on the FPU rounding mode, so the code stays
// correct under any optimisation level that keeps IEEE semantics (cstab is compiled with
// -ffp-contract=off and never with -ffast-math). Overflow gives an infinite bound, which is
// still an enclosure; an operation that has no real result (0 in a divisor, sqrt of a
// negative number) throws std::domain_error instead of producing NaN.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iosfwd>
#include <limits>

namespace cstab {

namespace rnd {
constexpr double kInf = std::numeric_limits<double>::infinity();
// The next binary64 number above x (std::nextafter(x, +inf), inlined: it is the hot path of
// every interval operation). NaN and +inf map to themselves.
inline double up(double x) {
  if (!(x < kInf)) return x;
  x += 0.0;  // -0 becomes +0 (round to nearest), whose successor is the smallest subnormal
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  u += 1 - ((u >> 63) << 1);  // the magnitude's bit pattern one up for x >= +0, one down for x < 0
  std::memcpy(&x, &u, sizeof u);
  return x;
}
inline double down(double x) { return -up(-x); }
// Upper bounds of x+y, x*y, x/y, sqrt(x) (one-ulp outward after round-to-nearest).
inline double add_up(double x, double y) { return up(x + y); }
inline double add_down(double x, double y) { return down(x + y); }
inline double mul_up(double x, double y) { return up(x * y); }
inline double mul_down(double x, double y) { return down(x * y); }
inline double div_up(double x, double y) { return up(x / y); }
inline double div_down(double x, double y) { return down(x / y); }
inline double sqrt_up(double x) { return up(std::sqrt(x)); }
inline double sqrt_down(double x) { return x <= 0.0 ? 0.0 : std::max(0.0, down(std::sqrt(x))); }
}  // namespace rnd

class Interval {
 public:
  Interval() : lo_(0.0), hi_(0.0) {}
  Interval(double x) : lo_(x), hi_(x) {}  // NOLINT: a double is the degenerate interval
  Interval(double lo, double hi);          // throws std::domain_error unless lo <= hi

  double lo() const { return lo_; }
  double hi() const { return hi_; }
  double mid() const;
  double rad() const;    // upper bound on max(hi - mid, mid - lo)
  double width() const { return rnd::up(hi_ - lo_); }
  double mag() const { return std::max(std::fabs(lo_), std::fabs(hi_)); }  // max |x|
  double mig() const;    // min |x|
  bool contains(double x) const { return lo_ <= x && x <= hi_; }
  bool contains_zero() const { return lo_ <= 0.0 && 0.0 <= hi_; }
  bool positive() const { return lo_ > 0.0; }
  bool negative() const { return hi_ < 0.0; }

  inline Interval& operator+=(const Interval& y);
  inline Interval& operator-=(const Interval& y);
  inline Interval& operator*=(const Interval& y);
  Interval& operator/=(const Interval& y);

  // Bounds are exact already (no rounding): used by the operators.
  static Interval raw(double lo, double hi) {
    Interval r;
    r.lo_ = lo;
    r.hi_ = hi;
    return r;
  }

 private:
  double lo_, hi_;
};

inline Interval operator-(const Interval& x) { return Interval::raw(-x.hi(), -x.lo()); }
inline Interval operator+(const Interval& x, const Interval& y) {
  // adding an exact zero is exact (keeps 0 + [0, 0] from widening)
  if (y.lo() == 0.0 && y.hi() == 0.0) return x;
  if (x.lo() == 0.0 && x.hi() == 0.0) return y;
  return Interval::raw(rnd::down(x.lo() + y.lo()), rnd::up(x.hi() + y.hi()));
}
inline Interval operator-(const Interval& x, const Interval& y) {
  if (y.lo() == 0.0 && y.hi() == 0.0) return x;
  return Interval::raw(rnd::down(x.lo() - y.hi()), rnd::up(x.hi() - y.lo()));
}
__attribute__((always_inline)) inline Interval operator*(const Interval& x, const Interval& y) {
  const double a = x.lo(), b = x.hi(), c = y.lo(), d = y.hi();
  if ((a == 0.0 && b == 0.0) || (c == 0.0 && d == 0.0)) return Interval::raw(0.0, 0.0);  // exact
  if (a == b && c == d) {  // point operands are common (data): keep them cheap
    const double p = a * c;
    if (p == 0.0 && (a == 0.0 || c == 0.0)) return Interval::raw(0.0, 0.0);
    return Interval::raw(rnd::down(p), rnd::up(p));
  }
  // By the signs, only the endpoint products that can be the hull's ends (four only when both
  // factors straddle 0). With 0 * anything taken as exactly 0 (no 0 * inf = NaN when a bound
  // overflowed) the product is monotone in each factor on each sign, so these are the min and
  // max of all four endpoint products, infinite bounds included.
  auto m = [](double u, double v) { return (u == 0.0 || v == 0.0) ? 0.0 : u * v; };
  double lo, hi;
  if (a >= 0.0) {
    lo = m(c >= 0.0 ? a : b, c);
    hi = m(d >= 0.0 ? b : a, d);
  } else if (b <= 0.0) {
    lo = m(d >= 0.0 ? a : b, d);
    hi = m(c >= 0.0 ? b : a, c);
  } else if (c >= 0.0) {
    lo = m(a, d);
    hi = m(b, d);
  } else if (d <= 0.0) {
    lo = m(b, c);
    hi = m(a, c);
  } else {
    lo = std::min(a * d, b * c);
    hi = std::max(a * c, b * d);
  }
  // an exact zero lower bound is kept when both factors are non-negative
  return Interval::raw((lo == 0.0 && a >= 0.0 && c >= 0.0) ? 0.0 : rnd::down(lo), rnd::up(hi));
}
Interval operator/(const Interval& x, const Interval& y);  // throws if 0 is in y
Interval sqr(const Interval& x);                           // x^2, tighter than x*x
Interval sqrt(const Interval& x);                          // throws if x.lo() < 0
Interval sqrt_nonneg(const Interval& x);  // for quantities known to be >= 0: clips lo at 0
Interval abs(const Interval& x);
Interval hull(const Interval& x, const Interval& y);
Interval pow_int(const Interval& x, int k);  // k >= 0
// sin and cos: endpoint values from the C library widened by kLibmUlps ulps (glibc documents
// at most 1 ulp for sin and cos on x86_64; we take 4), clipped to [-1, 1]; a range that may
// contain an extremum (pi/2 + k pi, tested with an enclosure of pi) gets the exact +-1.
Interval sin(const Interval& x);
Interval cos(const Interval& x);
constexpr int kLibmUlps = 4;
std::ostream& operator<<(std::ostream& os, const Interval& x);

inline Interval& Interval::operator+=(const Interval& y) { return *this = *this + y; }
inline Interval& Interval::operator-=(const Interval& y) { return *this = *this - y; }
inline Interval& Interval::operator*=(const Interval& y) { return *this = *this * y; }

// Equality compares bounds (used by Eigen internals only).
inline bool operator==(const Interval& a, const Interval& b) { return a.lo() == b.lo() && a.hi() == b.hi(); }
inline bool operator!=(const Interval& a, const Interval& b) { return !(a == b); }

}  // namespace cstab

namespace cstab::detail {
// Eigen's traits for a scalar that wraps doubles (Interval, IDual): only the costs differ.
template <class T, int Read, int Add, int Mul> struct WrappedDoubleNumTraits : Eigen::GenericNumTraits<double> {
  typedef T Real;
  typedef T NonInteger;
  typedef T Nested;
  typedef T Literal;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = Read, AddCost = Add, MulCost = Mul };
  static inline Real epsilon() { return T(std::numeric_limits<double>::epsilon()); }
  static inline Real dummy_precision() { return T(1e-12); }
  static inline Real highest() { return T(std::numeric_limits<double>::max()); }
  static inline Real lowest() { return T(std::numeric_limits<double>::lowest()); }
  static inline int digits10() { return 15; }
};
}  // namespace cstab::detail

namespace Eigen {
template <>
struct NumTraits<cstab::Interval> : cstab::detail::WrappedDoubleNumTraits<cstab::Interval, 2, 4, 8> {};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<cstab::Interval, double, BinaryOp> {
  typedef cstab::Interval ReturnType;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, cstab::Interval, BinaryOp> {
  typedef cstab::Interval ReturnType;
};
}  // namespace Eigen

namespace cstab {
using IMatrix = Eigen::Matrix<Interval, Eigen::Dynamic, Eigen::Dynamic>;
using IVector = Eigen::Matrix<Interval, Eigen::Dynamic, 1>;

IMatrix toInterval(const Eigen::MatrixXd& M);
Eigen::MatrixXd midpoints(const IMatrix& M);
// Upper bound on the Frobenius norm of (M - mid(M)) for every member: a bound on the
// distance, in spectral norm, from midpoints(M) to any matrix in M.
double radiusNormUpper(const IMatrix& M);
// Upper bound on the Frobenius norm of every member of M.
double frobeniusUpper(const IMatrix& M);
double frobeniusUpper(const Eigen::MatrixXd& M);
// Interval product of point matrices (encloses the exact product).
IMatrix mulExact(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
IMatrix mul(const IMatrix& A, const IMatrix& B);

}  // namespace cstab
