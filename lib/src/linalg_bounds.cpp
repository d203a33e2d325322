#include "cstab/numeric/linalg_bounds.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <stdexcept>

namespace cstab {

using rnd::down;
using rnd::up;

EigenvalueBounds symmetricEigenvalueBounds(const IMatrix& S) {
  const Eigen::Index n = S.rows();
  if (n != S.cols()) throw std::invalid_argument("symmetricEigenvalueBounds: matrix is not square");
  if (n == 0) return {0.0, 0.0};
  Eigen::MatrixXd Sm = midpoints(S);
  Sm = (0.5 * (Sm + Sm.transpose())).eval();
  // distance from Sm to any member: |x - Sm_ij| <= d_ij = max(|hi - m|, |m - lo|), so in spectral
  // norm at most ||d||_F, and at most ||d||_2 (|Delta| <= d entrywise: ||Delta||_2 <= || |Delta| ||_2
  // <= ||d||_2), which is the Perron root of the symmetric d' = max(d, d^T) >= d and is bounded
  // by Collatz-Wielandt's max_i (d' v)_i / v_i for any positive v (a few power steps find a good
  // one). Up to sqrt(n) below the Frobenius norm where the radii are spread unevenly.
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

  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Sm);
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
