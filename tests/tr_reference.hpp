// Reference values for tests of the trust-region bounds (trustRegionUpper and alpha_dC's
// second-order form): the primal side, independent of the certified duals.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>

// b . w + w^T P w at w in long double (the attained value of a feasible w: a lower end of the
// trust-region value)
inline long double trValueAt(const Eigen::MatrixXd& P, const Eigen::VectorXd& b, const Eigen::VectorXd& w) {
  long double v = 0.0L;
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    v += static_cast<long double>(b(i)) * w(i);
    for (Eigen::Index j = 0; j < b.size(); ++j) v += static_cast<long double>(w(i)) * P(i, j) * w(j);
  }
  return v;
}
// The trust-region maximiser from its secular equation ||(mu I - P)^-1 b / 2|| = 1 (bisection in
// mu over P's floating-point eigendecomposition), scaled into the unit ball; the interior
// maximiser -P^-1 b / 2 where P < 0 and it lies inside. Independent of trustRegionUpper's
// certified dual: this is the primal side.
inline Eigen::VectorXd trMaximiser(const Eigen::MatrixXd& P, const Eigen::VectorXd& b) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(P);
  const Eigen::VectorXd l = es.eigenvalues(), y = es.eigenvectors().transpose() * b;
  const Eigen::Index n = b.size();
  auto wOf = [&](long double mu) {
    Eigen::VectorXd c(n);
    for (Eigen::Index i = 0; i < n; ++i) c(i) = static_cast<double>(y(i) / (2.0L * (mu - l(i))));
    return Eigen::VectorXd(es.eigenvectors() * c);
  };
  Eigen::VectorXd w;
  if (l(n - 1) < 0.0 && wOf(0.0L).norm() <= 1.0) {
    w = wOf(0.0L);
  } else {
    long double lo = std::max(0.0, l(n - 1)), hi = lo + b.norm() / 2.0 + 1.0;
    for (int it = 0; it < 200; ++it) {
      const long double mid = (lo + hi) / 2.0L;
      (wOf(mid).norm() > 1.0 ? lo : hi) = mid;
    }
    w = wOf(hi);
  }
  if (w.norm() > 1.0) w /= w.norm();
  return w;
}
