#include "cstab/numeric/interval.hpp"

#include <ostream>
#include <sstream>
#include <stdexcept>

namespace cstab {

using rnd::down;
using rnd::up;

Interval::Interval(double lo, double hi) : lo_(lo), hi_(hi) {
  if (!(lo <= hi)) {
    std::ostringstream os;
    os << "interval [" << lo << ", " << hi << "] has lower > upper or a NaN bound";
    throw std::domain_error(os.str());
  }
}

double Interval::mid() const {
  if (lo_ == hi_) return lo_;
  if (std::isinf(lo_) || std::isinf(hi_)) return std::isinf(lo_) && std::isinf(hi_) ? 0.0 : (std::isinf(lo_) ? hi_ : lo_);
  double m = 0.5 * lo_ + 0.5 * hi_;  // no overflow; may round, but stays within [lo, hi]
  return std::min(std::max(m, lo_), hi_);
}

double Interval::rad() const {
  const double m = mid();
  return std::max(up(hi_ - m), up(m - lo_));
}

double Interval::mig() const {
  if (contains_zero()) return 0.0;
  return std::min(std::fabs(lo_), std::fabs(hi_));
}

Interval operator/(const Interval& x, const Interval& y) {
  if (y.contains_zero()) throw std::domain_error("interval division by an interval that contains 0");
  const double a = x.lo(), b = x.hi(), c = y.lo(), d = y.hi();
  const double p1 = a / c, p2 = a / d, p3 = b / c, p4 = b / d;
  const double lo = std::min(std::min(p1, p2), std::min(p3, p4));
  const double hi = std::max(std::max(p1, p2), std::max(p3, p4));
  return Interval::raw(down(lo), up(hi));
}

Interval sqr(const Interval& x) {
  const double ml = x.mig(), mh = x.mag();
  const double lo = ml == 0.0 ? 0.0 : std::max(0.0, down(ml * ml));
  return Interval::raw(lo, up(mh * mh));
}

Interval sqrt(const Interval& x) {
  if (x.lo() < 0.0) throw std::domain_error("interval sqrt of an interval with a negative lower bound");
  return Interval::raw(rnd::sqrt_down(x.lo()), up(std::sqrt(x.hi())));
}

Interval sqrt_nonneg(const Interval& x) {
  if (x.hi() < 0.0) throw std::domain_error("sqrt_nonneg of an interval that is entirely negative");
  return Interval::raw(rnd::sqrt_down(std::max(0.0, x.lo())), up(std::sqrt(x.hi())));
}

Interval abs(const Interval& x) { return Interval::raw(x.mig(), x.mag()); }

Interval hull(const Interval& x, const Interval& y) {
  return Interval::raw(std::min(x.lo(), y.lo()), std::max(x.hi(), y.hi()));
}

Interval pow_int(const Interval& x, int k) {
  if (k < 0) throw std::domain_error("pow_int needs k >= 0");
  Interval r(1.0);
  for (int i = 0; i < k; ++i) r = r * x;
  if (k % 2 == 0) r = Interval::raw(std::max(0.0, r.lo()), r.hi());
  return r;
}

namespace {
// pi lies in [kPiLo, kPiHi]: fl(pi) = 3.141592653589793115997963... < pi.
constexpr double kPiLo = 3.141592653589793115997963468544185161590576171875;
const double kPiHi = rnd::up(kPiLo);

double widenUp(double v) {
  for (int i = 0; i < kLibmUlps; ++i) v = up(v);
  return std::min(v, 1.0);
}
double widenDown(double v) {
  for (int i = 0; i < kLibmUlps; ++i) v = down(v);
  return std::max(v, -1.0);
}
// Might [lo, hi] contain a point of the form offset + k pi with k of parity `parity`
// (0: even, 1: odd)? Conservative: true whenever an enclosure of such a point meets [lo, hi].
bool mayContain(double lo, double hi, double offset_halfpis, int parity) {
  const Interval pi(kPiLo, kPiHi);
  const Interval off = Interval(offset_halfpis) * pi / Interval(2.0);
  const Interval klo = (Interval(lo) - off) / pi, khi = (Interval(hi) - off) / pi;
  const double k0 = std::floor(klo.lo()) - 1, k1 = std::ceil(khi.hi()) + 1;
  for (double k = k0; k <= k1; k += 1.0) {
    if (static_cast<long long>(std::fabs(k)) % 2 != parity) continue;
    const Interval x = off + Interval(k) * pi;
    if (x.hi() >= lo && x.lo() <= hi) return true;
  }
  return false;
}
}  // namespace

Interval cos(const Interval& x) {
  const double a = x.lo(), b = x.hi();
  if (!(std::fabs(a) < 1e8 && std::fabs(b) < 1e8) || b - a >= 6.0) return Interval(-1.0, 1.0);
  const double ca = std::cos(a), cb = std::cos(b);
  double lo = widenDown(std::min(ca, cb)), hi = widenUp(std::max(ca, cb));
  if (mayContain(a, b, 0.0, 0)) hi = 1.0;   // 2k pi
  if (mayContain(a, b, 0.0, 1)) lo = -1.0;  // (2k+1) pi
  return Interval::raw(lo, hi);
}

Interval sin(const Interval& x) {
  const double a = x.lo(), b = x.hi();
  if (!(std::fabs(a) < 1e8 && std::fabs(b) < 1e8) || b - a >= 6.0) return Interval(-1.0, 1.0);
  if (a == 0.0 && b == 0.0) return Interval(0.0);
  const double sa = std::sin(a), sb = std::sin(b);
  double lo = widenDown(std::min(sa, sb)), hi = widenUp(std::max(sa, sb));
  if (mayContain(a, b, 1.0, 0)) hi = 1.0;   // pi/2 + 2k pi
  if (mayContain(a, b, 1.0, 1)) lo = -1.0;  // pi/2 + (2k+1) pi
  return Interval::raw(lo, hi);
}

Interval& Interval::operator/=(const Interval& y) { return *this = *this / y; }

std::ostream& operator<<(std::ostream& os, const Interval& x) {
  return os << "[" << x.lo() << ", " << x.hi() << "]";
}

IMatrix toInterval(const Eigen::MatrixXd& M) { return M.cast<Interval>(); }

Eigen::MatrixXd midpoints(const IMatrix& M) {
  Eigen::MatrixXd R(M.rows(), M.cols());
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j) R(i, j) = M(i, j).mid();
  return R;
}

double radiusNormUpper(const IMatrix& M) {
  double s = 0.0;
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      const double r = M(i, j).rad();
      s = up(s + up(r * r));
    }
  return rnd::sqrt_up(s);
}

double frobeniusUpper(const IMatrix& M) {
  double s = 0.0;
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      const double r = M(i, j).mag();
      s = up(s + up(r * r));
    }
  return rnd::sqrt_up(s);
}

double frobeniusUpper(const Eigen::MatrixXd& M) {
  double s = 0.0;
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j) s = up(s + up(M(i, j) * M(i, j)));
  return rnd::sqrt_up(s);
}

IMatrix mulExact(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  IMatrix R(A.rows(), B.cols());
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < B.cols(); ++j) {
      Interval s(0.0);
      for (Eigen::Index k = 0; k < A.cols(); ++k) s += Interval(A(i, k)) * Interval(B(k, j));
      R(i, j) = s;
    }
  return R;
}

IMatrix mul(const IMatrix& A, const IMatrix& B) {
  IMatrix R(A.rows(), B.cols());
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < B.cols(); ++j) {
      Interval s(0.0);
      for (Eigen::Index k = 0; k < A.cols(); ++k) s += A(i, k) * B(k, j);
      R(i, j) = s;
    }
  return R;
}

}  // namespace cstab
