#include "cstab/numeric/linalg_bounds.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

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
