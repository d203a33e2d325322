// Rigorous bounds on eigenvalues and singular values of small dense matrices.
//
// Method (symmetric S, possibly an interval matrix): take the midpoint Sm, compute an
// approximate eigendecomposition Sm ~ V diag(l) V^T in floating point, then bound in
// interval arithmetic
//   eta = ||V^T V - I||_F   (V is nearly orthogonal),   e = ||Sm - V diag(l) V^T||_F,
//   r   = distance from Sm to any member of S (Frobenius).
// By Ostrowski's theorem the k-th eigenvalue of V diag(l) V^T is theta_k l_k with
// theta_k in [1 - eta, 1 + eta] (when eta < 1), and by Weyl's inequality every member of S
// has its k-th eigenvalue within e + r of that. Nothing here trusts the floating-point
// eigensolver beyond providing V and l.
#pragma once

#include "cstab/numeric/interval.hpp"

#include <Eigen/Core>

#include <stdexcept>

namespace cstab {

// No bound could be formed (the eigensolver failed, or its eigenvectors are too far from
// orthogonal): inconclusive, not wrong. A std::domain_error, like an interval division by an
// interval holding 0, so that an enclosure that catches those treats this box as unbounded.
class InconclusiveBound : public std::domain_error {
 public:
  using std::domain_error::domain_error;
};

struct EigenvalueBounds {
  double min_lower;  // <= lambda_min of every member
  double max_upper;  // >= lambda_max of every member
};

// S must be square; only its symmetric part is meaningful (the true matrix is assumed
// symmetric, as for Gram matrices and Lyapunov residuals). Throws InconclusiveBound when the
// eigensolver fails or its eigenvectors are too far from orthogonal to conclude (never seen
// for n <= 50 on finite matrices).
EigenvalueBounds symmetricEigenvalueBounds(const IMatrix& S);

// Upper bound on the trust-region value sup_{||w|| <= 1} b . w + w^T P w, for every member of the
// symmetric interval matrix P and the interval vector b together (equal sizes). By Lagrange's
// dual, for any mu >= 0 with K = mu I - P positive definite it is at most mu + b^T K^-1 b / 4,
// and for any y, b^T K^-1 b = 2 b . y - y^T K y + r^T K^-1 r (r = b - K y) <= 2 b . y - y^T K y +
// ||r||^2 / (mu - lambda-bar), lambda-bar symmetricEigenvalueBounds' upper end. Taken with K over
// P's members, and with K = mu I - Pm plus rho (every member of P is within rho of its midpoint
// Pm in spectral norm, the radius symmetricEigenvalueBounds takes); the smaller. All of it is
// interval arithmetic; floating point only chooses mu (a golden-section search over the bound
// itself) and y ((mu I - Pm) y = b's midpoint, solved). It keeps the directions of b and of P's
// top eigenvectors together, where max(0, lambda_max) + ||b|| takes their worst cases apart. On
// a point problem it comes within the search's tolerance of the value itself; the widths of b
// and P widen it, and it may then lie above that bound (take the smaller). Throws
// InconclusiveBound where symmetricEigenvalueBounds does; +inf on non-finite input.
double trustRegionUpper(const IMatrix& P, const IVector& b);

// Bracket [lower, upper] on sigma_max of every member of M (point or interval matrix).
// upper = sqrt of the eigenvalue bound of the smaller Gram matrix; lower = ||M v|| / ||v||
// at the floating-point top right singular vector v, using the mignitude of each entry.
Interval sigmaMaxBracket(const IMatrix& M);
Interval sigmaMaxBracket(const Eigen::MatrixXd& M);

// True when the 3 x 3 matrix I is exactly symmetric and proved positive semidefinite: every
// principal minor (the three diagonal entries, the three 2 x 2 ones and the determinant) has a
// non-negative lower end in interval arithmetic. All of them, not the leading ones only, so
// that a singular inertia such as diag(0, 0, 0.35) (the PUMA's link 1) passes and
// diag(1, 0, -1) does not. For a rigid body's central inertia (URDF <inertia>).
bool provedPositiveSemidefinite3(const Eigen::Matrix3d& I);

}  // namespace cstab
