// The PD loop blocks (22) against closed forms of their impulse responses, and the gains
// that enter the criteria.
#include "cstab/lti/pd_loop.hpp"

#include <catch2/catch.hpp>

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>

using namespace cstab;
using Eigen::MatrixXd;

namespace {
MatrixXd impulse(const StateSpace& G, double t) { return G.C * (G.A * t).exp() * G.B; }
// h(t) = e^{-a t} sin(b t) / b, the impulse response of 1/(s^2 + Kv s + Kp)
double h(double Kp, double Kv, double t) {
  const double a = Kv / 2.0, b = std::sqrt(Kp - a * a);
  return std::exp(-a * t) * std::sin(b * t) / b;
}
double hdot(double Kp, double Kv, double t) {
  const double a = Kv / 2.0, b = std::sqrt(Kp - a * a);
  return std::exp(-a * t) * (std::cos(b * t) - a / b * std::sin(b * t));
}
double cothNorm(double Kp, double Kv) {  // ||1/(s^2 + Kv s + Kp)||_1 (underdamped)
  const double w = std::sqrt(Kp), z = Kv / (2.0 * w);
  return 1.0 / std::tanh(z * M_PI / (2.0 * std::sqrt(1.0 - z * z))) / Kp;
}
}  // namespace

TEST_CASE("S and T blocks have the closed-form impulse responses", "[pd_loop]") {
  PdGains K{Eigen::Vector2d(100.0, 64.0), Eigen::Vector2d(10.0, 4.0)};
  const StateSpace Sp = sensitivityS(K, EnvironmentModel::Spring);
  const StateSpace Sf = sensitivityS(K, EnvironmentModel::SpringDamper);
  const StateSpace Tp = complementaryT(K, EnvironmentModel::Spring);
  const StateSpace Tf = complementaryT(K, EnvironmentModel::SpringDamper);
  REQUIRE(Sp.outputs() == 2);
  REQUIRE(Sf.outputs() == 4);
  REQUIRE(Tp.inputs() == 2);
  REQUIRE(Tf.inputs() == 4);
  for (double t : {0.01, 0.1, 0.37, 1.0, 2.5}) {
    const MatrixXd s = impulse(Sp, t), sf = impulse(Sf, t), tp = impulse(Tp, t), tf = impulse(Tf, t);
    for (int j = 0; j < 2; ++j) {
      const double kp = K.Kp(j), kv = K.Kv(j);
      CHECK(s(j, j) == Approx(h(kp, kv, t)).margin(1e-13));
      CHECK(s(j, 1 - j) == Approx(0.0).margin(1e-14));
      CHECK(sf(2 + j, j) == Approx(hdot(kp, kv, t)).margin(1e-12));
      CHECK(tp(j, j) == Approx(kp * h(kp, kv, t)).margin(1e-11));
      // T = [1; s] [Kp, Kv] / p(s): the velocity-command column gives Kv h, Kv h'
      CHECK(tf(j, 2 + j) == Approx(kv * h(kp, kv, t)).margin(1e-12));
      CHECK(tf(2 + j, 2 + j) == Approx(kv * hdot(kp, kv, t)).margin(1e-11));
    }
  }
}

TEST_CASE("certified gains: alpha_S, alpha_T, alpha_K in both modes", "[pd_loop]") {
  PdGains K{Eigen::Vector2d(100.0, 100.0), Eigen::Vector2d(10.0, 10.0)};
  const std::vector<int> dirs{1};
  const LtiGains g = computeLtiGains(K, EnvironmentModel::Spring, LtiMode::Exact, 20.0, 2, dirs);
  const double s = cothNorm(100.0, 10.0);  // 1.389582.../Kp, not the paper's 1/Kp
  CHECK(g.alpha_S.lower <= s);
  CHECK(s <= g.alpha_S.upper);
  CHECK(g.alpha_T.lower <= 100.0 * s * (1 + 1e-12));
  CHECK(100.0 * s * (1 - 1e-12) <= g.alpha_T.upper);
  CHECK(g.alpha_K.lower <= 100.0);
  CHECK(100.0 <= g.alpha_K.upper);
  CHECK(g.alpha_K_full.upper >= std::sqrt(100.0 * 100.0 + 10.0 * 10.0));
  CHECK(g.alpha_K_full.lower <= std::sqrt(100.0 * 100.0 + 10.0 * 10.0));
  CHECK(g.alpha_H1.lower <= 1.0);
  CHECK(1.0 <= g.alpha_H1.upper);
  const LtiGains p = computeLtiGains(K, EnvironmentModel::Spring, LtiMode::Paper, 20.0, 2, dirs);
  CHECK(p.alpha_S.upper == 0.01);
  CHECK(p.alpha_T.upper == 1.0);
  CHECK(p.alpha_K.upper == 100.0);
}

TEST_CASE("per-joint gains: the worst joint dominates", "[pd_loop]") {
  // overdamped joints: each S_jj keeps its sign, so ||S_pos||_A = max_j 1/Kp_j
  PdGains K{Eigen::Vector3d(100.0, 50.0, 200.0), Eigen::Vector3d(30.0, 20.0, 40.0)};
  const LtiGains g = computeLtiGains(K, EnvironmentModel::Spring, LtiMode::Exact, 20.0, 3, {0, 1, 2});
  CHECK(g.alpha_S.lower <= 1.0 / 50.0);
  CHECK(1.0 / 50.0 <= g.alpha_S.upper);
  CHECK(g.alpha_S.upper - g.alpha_S.lower <= 1e-9 * g.alpha_S.upper);
  // each Kp_j / p_j(s) keeps its sign (norm 1), but sigma_max of the diagonal response is the
  // largest entry at each t: the norm of the max lies between max_j (= 1) and sum_j (= 3)
  CHECK(g.alpha_T.lower >= 1.0);
  CHECK(g.alpha_T.upper <= 3.0);
  CHECK(g.alpha_T.upper - g.alpha_T.lower <= 1e-9 * g.alpha_T.upper);
}

TEST_CASE("the compliance filter (45) has A-hat norm H0", "[pd_loop]") {
  const StateSpace H = complianceFilter(2, {1}, 1.9e-5, 20.0);
  const AhatResult r = ahatNorm(H);
  CHECK(r.lower <= 1.9e-5);
  CHECK(1.9e-5 <= r.upper);
  CHECK_THROWS_AS(complianceFilter(2, {1}, 1.0, -20.0), InputError);
  CHECK_THROWS_AS(sensitivityS(PdGains{Eigen::Vector2d(100.0, -1.0), Eigen::Vector2d(10.0, 10.0)},
                               EnvironmentModel::Spring),
                  InputError);
}
