#include "cstab/numeric/linalg_bounds.hpp"
#include "tr_reference.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <limits>
#include <random>

using namespace cstab;

TEST_CASE("eigenvalue bounds of random symmetric matrices contain the eigenvalues", "[linalg]") {
  std::mt19937 rng(7);
  std::normal_distribution<double> N(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 8;
    Eigen::MatrixXd M(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) M(i, j) = N(rng);
    M = (M + M.transpose()).eval();
    const EigenvalueBounds b = symmetricEigenvalueBounds(toInterval(M));
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
    REQUIRE(b.min_lower <= es.eigenvalues()(0));
    REQUIRE(b.max_upper >= es.eigenvalues()(n - 1));
    REQUIRE(es.eigenvalues()(0) - b.min_lower < 1e-12 * (1 + M.norm()));
    REQUIRE(b.max_upper - es.eigenvalues()(n - 1) < 1e-12 * (1 + M.norm()));
  }
}

TEST_CASE("eigenvalue bounds of an interval matrix cover its members", "[linalg]") {
  // [[2, e], [e, 1]] with e in [-0.5, 0.5]: lambda_max <= (3 + sqrt(1 + 4 e^2)) / 2 <= 2.2071
  IMatrix S(2, 2);
  S(0, 0) = Interval(2.0);
  S(1, 1) = Interval(1.0);
  S(0, 1) = S(1, 0) = Interval(-0.5, 0.5);
  const EigenvalueBounds b = symmetricEigenvalueBounds(S);
  REQUIRE(b.max_upper >= (3.0 + std::sqrt(2.0)) / 2.0);
  REQUIRE(b.min_lower <= (3.0 - std::sqrt(2.0)) / 2.0);
}

TEST_CASE("eigenvalue bounds of an interval matrix: the radius in spectral norm (Perron root), and every member inside",
          "[linalg]") {
  // A diagonal radius r on n = 6 diagonal entries: members' eigenvalues move by at most r, and the
  // Perron root of the radius matrix is r where its Frobenius norm is sqrt(6) r.
  const int n = 6;
  const double r = 0.1;
  IMatrix S(n, n);
  Eigen::VectorXd c(n);
  for (int i = 0; i < n; ++i) {
    c(i) = 1.0 + i;
    for (int j = 0; j < n; ++j) S(i, j) = Interval(0.0);
    S(i, i) = Interval(c(i) - r, c(i) + r);
  }
  const EigenvalueBounds b = symmetricEigenvalueBounds(S);
  CHECK(b.min_lower <= 1.0 - r);
  CHECK(b.min_lower > 1.0 - 1.01 * r);  // Frobenius: 1 - 0.245
  CHECK(b.max_upper >= n + r);
  CHECK(b.max_upper < n + 1.01 * r);
  // random symmetric interval matrices with uneven radii: random symmetric members stay inside
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int m = 2 + trial % 6;
    Eigen::MatrixXd C(m, m), R(m, m);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j <= i; ++j) {
        C(i, j) = C(j, i) = N(rng);
        R(i, j) = R(j, i) = (u01(rng) < 0.3 ? 1.0 : 1e-3) * u01(rng);
      }
    IMatrix T(m, m);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) T(i, j) = Interval(C(i, j) - R(i, j), C(i, j) + R(i, j));
    const EigenvalueBounds tb = symmetricEigenvalueBounds(T);
    for (int k = 0; k < 20; ++k) {
      Eigen::MatrixXd X(m, m);
      for (int i = 0; i < m; ++i)
        for (int j = 0; j <= i; ++j) {
          const double t = k == 0 ? (i == j ? 1.0 : 0.0) : (u01(rng) < 0.5 ? -1.0 : 1.0);  // vertices of the box
          X(i, j) = X(j, i) = C(i, j) + t * R(i, j);
        }
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(X);
      REQUIRE(tb.min_lower <= es.eigenvalues()(0));
      REQUIRE(tb.max_upper >= es.eigenvalues()(m - 1));
    }
  }
}

TEST_CASE("sigma_max bracket contains the SVD value and the 2x2 closed form", "[linalg]") {
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int p = 1 + trial % 4, m = 1 + (trial / 4) % 4;
    Eigen::MatrixXd M(p, m);
    for (int i = 0; i < p; ++i)
      for (int j = 0; j < m; ++j) M(i, j) = N(rng);
    const Interval s = sigmaMaxBracket(M);
    const double ref = Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues()(0);
    REQUIRE(s.lo() <= ref);
    REQUIRE(ref <= s.hi());
    REQUIRE(s.hi() - s.lo() < 1e-12 * (1 + ref));
    if (p == 2 && m == 2) {  // sigma_1 = (||(a+d, b-c)|| + ||(a-d, b+c)||) / 2
      const double a = M(0, 0), b = M(0, 1), c = M(1, 0), d = M(1, 1);
      const double cf = 0.5 * (std::hypot(a + d, b - c) + std::hypot(a - d, b + c));
      REQUIRE(std::fabs(cf - ref) < 1e-12 * (1 + ref));
    }
  }
}

TEST_CASE("no bound from a matrix the eigensolver cannot handle: InconclusiveBound, a domain_error", "[linalg][bad]") {
  // an entry of 1e308 overflows the midpoint's eigendecomposition: no bound can be formed, and
  // the enclosures, which treat a std::domain_error as "no bound over this box", must see one
  IMatrix S(2, 2);
  S(0, 0) = Interval(1e308);
  S(1, 1) = Interval(-1e308);
  S(0, 1) = S(1, 0) = Interval(1e308);
  CHECK_THROWS_AS(symmetricEigenvalueBounds(S), InconclusiveBound);
  CHECK_THROWS_AS(symmetricEigenvalueBounds(S), std::domain_error);
}

TEST_CASE("a 3 x 3 inertia is proved semidefinite by all its principal minors, never when it is indefinite", "[linalg]") {
  // singular but semidefinite (the PUMA's link 1): accepted
  CHECK(provedPositiveSemidefinite3(Eigen::Vector3d(0.0, 0.0, 0.35).asDiagonal()));
  CHECK(provedPositiveSemidefinite3(Eigen::Matrix3d::Zero()));
  // indefinite with every leading principal minor 0 (0, 0, 0): a leading-minors test would pass it
  CHECK_FALSE(provedPositiveSemidefinite3(Eigen::Vector3d(0.0, 1.0, -1.0).asDiagonal()));
  Eigen::Matrix3d asym = Eigen::Matrix3d::Identity();
  asym(0, 1) = 1e-3;  // not symmetric: not an inertia
  CHECK_FALSE(provedPositiveSemidefinite3(asym));
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(2, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(provedPositiveSemidefinite3(nan));
  // random rotations of diag(l): definite ones (lambda_min >= 1e-6) pass, indefinite ones never
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int definite = 0, indefinite = 0;
  for (int t = 0; t < 2000; ++t) {
    Eigen::Matrix3d A;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A(i, j) = U(rng);
    const Eigen::Matrix3d Q = Eigen::HouseholderQR<Eigen::Matrix3d>(A).householderQ();
    Eigen::Vector3d l(std::abs(U(rng)), std::abs(U(rng)), t % 2 ? 1e-6 + std::abs(U(rng)) : -1e-9 * (1 + t % 7));
    Eigen::Matrix3d I = Q * l.asDiagonal() * Q.transpose();
    I = (0.5 * (I + I.transpose())).eval();
    const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues()(0);
    INFO("lambda_min " << lmin);
    if (lmin < -1e-12) {
      ++indefinite;
      CHECK_FALSE(provedPositiveSemidefinite3(I));
    } else if (lmin > 1e-7) {
      ++definite;
      CHECK(provedPositiveSemidefinite3(I));
    }
  }
  CHECK(definite > 900);
  CHECK(indefinite > 900);
}


TEST_CASE("the trust-region bound holds the value of random point problems, within 1e-9 of it", "[linalg]") {
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0.0, 1.0);
  double worst_excess = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 8;
    Eigen::MatrixXd P(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) P(i, j) = N(rng);
    P = (P + P.transpose()).eval();
    if (trial % 3 == 1) P -= (P.norm() + 1.0) * Eigen::MatrixXd::Identity(n, n);  // negative definite
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) b(i) = N(rng) * (trial % 5 == 0 ? 0.01 : trial % 5 == 1 ? 100.0 : 1.0);
    const double u = trustRegionUpper(toInterval(P), toInterval(b));
    const long double v = trValueAt(P, b, trMaximiser(P, b));
    const double scale = 1.0 + std::fabs(static_cast<double>(v));
    REQUIRE(u >= static_cast<double>(v) - 1e-13 * scale);  // the attained value is below it
    worst_excess = std::max(worst_excess, (u - static_cast<double>(v)) / scale);
  }
  CHECK(worst_excess < 1e-9);
}

TEST_CASE("the trust-region bound keeps b and P's directions apart: a closed form", "[linalg]") {
  // sup over the unit disc of 2 w_2 + w_1^2 (P = diag(1, 0), b = (0, 2)) is 2, at w = (0, 1);
  // max(0, lambda_max) + ||b|| is 3
  IMatrix P = toInterval(Eigen::MatrixXd::Zero(2, 2));
  P(0, 0) = Interval(1.0);
  IVector b(2);
  b << Interval(0.0), Interval(2.0);
  const double u = trustRegionUpper(P, b);
  CHECK(u >= 2.0);
  CHECK(u < 2.0 + 1e-9);
  // b = 0: lambda_max's upper end, or 0 where P < 0
  b << Interval(0.0), Interval(0.0);
  CHECK(trustRegionUpper(P, b) >= 1.0);
  CHECK(trustRegionUpper(P, b) < 1.0 + 1e-9);
  IMatrix Pn = toInterval(-Eigen::MatrixXd::Identity(2, 2));
  CHECK(trustRegionUpper(Pn, b) >= 0.0);
  CHECK(trustRegionUpper(Pn, b) < 1e-9);
}

TEST_CASE("the trust-region bound of an interval problem holds every member's value", "[linalg]") {
  std::mt19937 rng(13);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 2 + trial % 6;
    const double rad = trial % 3 == 0 ? 1e-6 : trial % 3 == 1 ? 0.05 : 0.5;
    Eigen::MatrixXd Pc(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) Pc(i, j) = N(rng);
    Pc = (Pc + Pc.transpose()).eval();
    Eigen::VectorXd bc(n);
    for (int i = 0; i < n; ++i) bc(i) = N(rng);
    IMatrix P(n, n);
    IVector b(n);
    for (int i = 0; i < n; ++i) {
      b(i) = Interval(bc(i) - rad, bc(i) + rad);
      for (int j = 0; j <= i; ++j) P(i, j) = P(j, i) = Interval(Pc(i, j) - rad, Pc(i, j) + rad);
    }
    const double u = trustRegionUpper(P, b);
    double top = -std::numeric_limits<double>::infinity();
    for (int s = 0; s < 200; ++s) {  // members: the corners' signs at random, and inner points
      Eigen::MatrixXd Pm = Pc;
      Eigen::VectorXd bm = bc;
      for (int i = 0; i < n; ++i) {
        bm(i) += rad * (s % 2 ? (U(rng) < 0.0 ? -1.0 : 1.0) : U(rng));
        for (int j = 0; j <= i; ++j) Pm(i, j) = Pm(j, i) = Pc(i, j) + rad * (s % 2 ? (U(rng) < 0.0 ? -1.0 : 1.0) : U(rng));
      }
      const long double v = trValueAt(Pm, bm, trMaximiser(Pm, bm));
      REQUIRE(u >= static_cast<double>(v) - 1e-13 * (1.0 + std::fabs(static_cast<double>(v))));
      top = std::max(top, static_cast<double>(v));
    }
    if (rad < 1e-5) CHECK(u < top + 1e-4 * (1.0 + std::fabs(top)));  // narrow: close to the members' values
  }
}
