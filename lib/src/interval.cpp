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
