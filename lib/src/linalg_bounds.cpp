#include "cstab/numeric/linalg_bounds.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cstab {

using rnd::down;
using rnd::up;

namespace {
// Sm = the symmetric part of S's midpoints, and an upper bound on the spectral norm of the
// difference between Sm and any member of S: |x - Sm_ij| <= d_ij = max(|hi - m|, |m - lo|), so in
// spectral norm at most ||d||_F, and at most ||d||_2 (|Delta| <= d entrywise: ||Delta||_2 <=
// || |Delta| ||_2 <= ||d||_2), which is the Perron root of the symmetric d' = max(d, d^T) >= d and
// is bounded by Collatz-Wielandt's max_i (d' v)_i / v_i for any positive v (a few power steps
// find a good one). Up to sqrt(n) below the Frobenius norm where the radii are spread unevenly.
double symmetricRadius(const IMatrix& S, Eigen::MatrixXd& Sm) {
  const Eigen::Index n = S.rows();
  Sm = midpoints(S);
  Sm = (0.5 * (Sm + Sm.transpose())).eval();
  Eigen::MatrixXd d(n, n);
  double r2 = 0.0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      d(i, j) = std::max(up(S(i, j).hi() - Sm(i, j)), up(Sm(i, j) - S(i, j).lo()));
      r2 = up(r2 + up(d(i, j) * d(i, j)));
    }
  double r = rnd::sqrt_up(r2);
  if (n > 1 && std::isfinite(r) && r > 0.0) {
    const Eigen::MatrixXd ds = d.cwiseMax(d.transpose());
    Eigen::VectorXd v = Eigen::VectorXd::Ones(n);
    for (int it = 0; it < 8; ++it) {
      Eigen::VectorXd w = ds * v;
      const double top = w.maxCoeff();
      if (!(top > 0.0) || !std::isfinite(top)) break;
      v = w / top + Eigen::VectorXd::Constant(n, 1e-12);  // kept positive
    }
    double rho = 0.0;  // max_i (ds v)_i / v_i, rounded up
    for (Eigen::Index i = 0; i < n; ++i) {
      double s = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) s = up(s + up(ds(i, j) * v(j)));
      rho = std::max(rho, rnd::div_up(s, v(i)));
    }
    if (rho < r) r = rho;
  }
  return r;
}


// The bounds for every matrix within r of the symmetric Sm (spectral norm), from es, Sm's
// floating-point eigendecomposition (n >= 1)
EigenvalueBounds eigenvalueBoundsNear(const Eigen::MatrixXd& Sm, const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& es,
                                      double r) {
  const Eigen::Index n = Sm.rows();
  if (es.info() != Eigen::Success) throw InconclusiveBound("symmetric eigensolver failed");
  const Eigen::MatrixXd& V = es.eigenvectors();
  const Eigen::VectorXd& l = es.eigenvalues();

  // eta >= ||V^T V - I||_F
  IMatrix G = mulExact(V.transpose(), V);
  for (Eigen::Index i = 0; i < n; ++i) G(i, i) -= Interval(1.0);
  const double eta = frobeniusUpper(G);
  if (!(eta < 0.5)) throw InconclusiveBound("eigenvector basis too far from orthogonal to bound eigenvalues");

  // e >= ||Sm - V diag(l) V^T||_F
  IMatrix VL(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) VL(i, j) = Interval(V(i, j)) * Interval(l(j));
  IMatrix R = toInterval(Sm) - mul(VL, toInterval(V.transpose()));
  const double e = frobeniusUpper(R);
  const double pert = up(e + r);

  const double lmin = l(0), lmax = l(n - 1);
  const double base_min = lmin >= 0.0 ? down(lmin * down(1.0 - eta)) : down(lmin * up(1.0 + eta));
  const double base_max = lmax >= 0.0 ? up(lmax * up(1.0 + eta)) : up(lmax * down(1.0 - eta));
  return {down(base_min - pert), up(base_max + pert)};
}
}  // namespace

EigenvalueBounds symmetricEigenvalueBounds(const IMatrix& S) {
  const Eigen::Index n = S.rows();
  if (n != S.cols()) throw std::invalid_argument("symmetricEigenvalueBounds: matrix is not square");
  if (n == 0) return {0.0, 0.0};
  Eigen::MatrixXd Sm;
  const double r = symmetricRadius(S, Sm);  // every member is within r of Sm
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Sm);
  return eigenvalueBoundsNear(Sm, es, r);
}

double trustRegionUpper(const IMatrix& P, const IVector& b) {
  const Eigen::Index n = P.rows();
  if (n != P.cols() || n != b.size()) throw std::invalid_argument("trustRegionUpper: sizes differ");
  if (n == 0) return 0.0;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd Pm;
  const double rho = symmetricRadius(P, Pm);  // Pm: P's symmetrised midpoint
  const IMatrix Pi = toInterval(Pm);
  double bmag2 = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) bmag2 = up(bmag2 + up(b(i).mag() * b(i).mag()));
  const double bmag = rnd::sqrt_up(bmag2);
  if (!std::isfinite(bmag) || !std::isfinite(rho)) return kInf;
  Eigen::VectorXd bm(n);
  for (Eigen::Index i = 0; i < n; ++i) bm(i) = b(i).mid();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Pm);
  if (es.info() != Eigen::Success) throw InconclusiveBound("symmetric eigensolver failed");
  const Eigen::VectorXd yb = es.eigenvectors().transpose() * bm;
  // The dual bound with K = mu I - Q for every member Q of the interval matrix Qs (mu >= 0 and
  // mu > lbar >= lambda_max(Q): then K >= (mu - lbar) I > 0), plus `shift`, minimised over mu
  auto search = [&](const IMatrix& Qs, double lbar, double shift) {
    if (!std::isfinite(lbar)) return kInf;
    auto bound = [&](double mu) {
      const Interval gap = Interval(mu) - Interval(lbar);
      if (!(gap.lo() > 0.0)) return kInf;
      // y: (mu I - Pm) y = bm, in floating point (any y gives a bound)
      Eigen::VectorXd w(n);
      for (Eigen::Index i = 0; i < n; ++i) w(i) = yb(i) / (mu - es.eigenvalues()(i));
      const Eigen::VectorXd y = es.eigenvectors() * w;
      Interval by(0.0), yKy(0.0), r2(0.0);
      for (Eigen::Index i = 0; i < n; ++i) {
        Interval Ky = Interval(mu) * Interval(y(i));
        for (Eigen::Index j = 0; j < n; ++j) Ky -= Qs(i, j) * Interval(y(j));
        by += b(i) * Interval(y(i));
        yKy += Interval(y(i)) * Ky;
        r2 += sqr(b(i) - Ky);
      }
      const Interval s = Interval(2.0) * by - yKy + r2 / Interval(gap.lo());
      const double u = (Interval(mu) + s / Interval(4.0) + Interval(shift)).hi();
      return std::isnan(u) ? kInf : u;
    };
    // mu over (base, base + ||b||]: it holds mu = base + ||b|| / 2, where b^T K^-1 b <= ||b||^2 /
    // (mu - base) gives base + ||b||, the bound that takes b and Q apart. Where y is exact the
    // bound is convex in mu, so a golden-section search comes close to its least value; every mu
    // tried gives a valid bound
    const double base = std::max(0.0, lbar);
    const double eps = std::max(1e-12 * std::max(1.0, base + bmag), 4.0 * std::numeric_limits<double>::min());
    double lo = up(base + eps), hi = up(base + bmag + eps);
    double best = std::min(bound(lo), bound(hi));
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = bound(x1), f2 = bound(x2);
    for (int it = 0; it < 40 && hi - lo > eps; ++it) {
      if (f1 <= f2) {
        hi = x2, x2 = x1, f2 = f1;
        x1 = hi - g * (hi - lo), f1 = bound(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2;
        x2 = lo + g * (hi - lo), f2 = bound(x2);
      }
      best = std::min({best, f1, f2});
    }
    return best;
  };
  // Two ways with P's width: every member is within rho of Pm in spectral norm, so w^T P w <=
  // w^T Pm w + rho over the unit ball (the point problem (Pm, b), plus rho); or K over P itself,
  // its width then in r. The first is the tighter where P's width is spread over many entries,
  // the second where y is small along the wide ones.
  // (lambda-bar from Pm's one eigendecomposition: for Pm itself, r = 0, and for P's members, r = rho,
  // as symmetricEigenvalueBounds(Pi) and (P) would form them)
  const double shifted = search(Pi, eigenvalueBoundsNear(Pm, es, 0.0).max_upper, rho);
  if (!(rho > 0.0)) return shifted;
  return std::min(shifted, search(P, eigenvalueBoundsNear(Pm, es, rho).max_upper, 0.0));
}

Interval sigmaMaxBracket(const IMatrix& M) {
  const Eigen::Index p = M.rows(), m = M.cols();
  if (p == 0 || m == 0) return Interval(0.0);
  // upper: Gram matrix of the smaller side
  IMatrix Gm = (m <= p) ? mul(M.transpose(), M) : mul(M, M.transpose());
  const EigenvalueBounds eb = symmetricEigenvalueBounds(Gm);
  const double upper = rnd::sqrt_up(std::max(0.0, eb.max_upper));
  // lower: ||M v|| / ||v||
  Eigen::MatrixXd Mm = midpoints(M);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Mm, Eigen::ComputeThinV);
  Eigen::VectorXd v = svd.matrixV().col(0);
  double num2 = 0.0;
  for (Eigen::Index i = 0; i < p; ++i) {
    Interval s(0.0);
    for (Eigen::Index j = 0; j < m; ++j) s += M(i, j) * Interval(v(j));
    const double g = s.mig();
    num2 = down(num2 + down(g * g));
  }
  double den2 = 0.0;
  for (Eigen::Index j = 0; j < m; ++j) den2 = up(den2 + up(v(j) * v(j)));
  double lower = den2 > 0.0 ? rnd::div_down(rnd::sqrt_down(num2), rnd::sqrt_up(den2)) : 0.0;
  lower = std::max(0.0, lower);
  if (lower > upper) throw std::runtime_error("sigmaMaxBracket: lower bound exceeds upper bound (inconsistent enclosure)");
  return Interval(lower, upper);
}

Interval sigmaMaxBracket(const Eigen::MatrixXd& M) { return sigmaMaxBracket(toInterval(M)); }

bool provedPositiveSemidefinite3(const Eigen::Matrix3d& I) {
  if (!(I == I.transpose())) return false;  // NaN entries fail here too
  const Interval a(I(0, 0)), b(I(1, 1)), c(I(2, 2)), d(I(0, 1)), e(I(0, 2)), f(I(1, 2));
  const Interval det = a * (b * c - f * f) - d * (d * c - f * e) + e * (d * f - b * e);
  for (const Interval& minor : {a, b, c, a * b - d * d, a * c - e * e, b * c - f * f, det})
    if (!(minor.lo() >= 0.0)) return false;
  return true;
}

}  // namespace cstab
