#include "cstab/lti/pd_loop.hpp"

#include "cstab/errors.hpp"
#include "cstab/numeric/linalg_bounds.hpp"

#include <cmath>

namespace cstab {

using Eigen::Index;
using Eigen::MatrixXd;

std::string toString(EnvironmentModel m) { return m == EnvironmentModel::Spring ? "spring" : "spring_damper"; }
std::string toString(LtiMode m) { return m == LtiMode::Exact ? "exact" : "paper"; }

namespace {
void checkGains(const PdGains& K) {
  if (K.Kp.size() == 0 || K.Kp.size() != K.Kv.size())
    throw InputError("PD gains: Kp and Kv must have one entry per joint");
  for (Index i = 0; i < K.Kp.size(); ++i)
    if (!(K.Kp(i) > 0.0) || !(K.Kv(i) > 0.0) || !std::isfinite(K.Kp(i)) || !std::isfinite(K.Kv(i)))
      throw InputError("PD gains must be positive finite numbers");
}
// closed loop x' = (A0 - B0 K) x + ...,  x = q = [theta; theta_dot]   (11)-(12) with (3)
MatrixXd closedLoopA(const PdGains& K) {
  const Index n = K.joints();
  MatrixXd A = MatrixXd::Zero(2 * n, 2 * n);
  for (Index i = 0; i < n; ++i) {
    A(i, n + i) = 1.0;
    A(n + i, i) = -K.Kp(i);
    A(n + i, n + i) = -K.Kv(i);
  }
  return A;
}
MatrixXd B0(Index n) {
  MatrixXd B = MatrixXd::Zero(2 * n, n);
  B.bottomRows(n).setIdentity();
  return B;
}
MatrixXd outputRows(Index n, EnvironmentModel env) {
  if (env == EnvironmentModel::Spring) {
    MatrixXd C = MatrixXd::Zero(n, 2 * n);
    C.leftCols(n).setIdentity();  // position rows [I 0]
    return C;
  }
  return MatrixXd::Identity(2 * n, 2 * n);
}
}  // namespace

StateSpace sensitivityS(const PdGains& K, EnvironmentModel env) {
  checkGains(K);
  const Index n = K.joints();
  const MatrixXd C = outputRows(n, env);
  return StateSpace(closedLoopA(K), B0(n), C, MatrixXd::Zero(C.rows(), n));  // S = [I + DK]^-1 D (22)
}

StateSpace complementaryT(const PdGains& K, EnvironmentModel env) {
  checkGains(K);
  const Index n = K.joints();
  MatrixXd Kmat(n, 2 * n);  // K = [Kp Kv]
  Kmat << K.Kp.asDiagonal().toDenseMatrix(), K.Kv.asDiagonal().toDenseMatrix();
  MatrixXd B = B0(n) * Kmat;  // input q_e through K
  if (env == EnvironmentModel::Spring) B = B.leftCols(n).eval();  // position columns: T acts on [I 0]^T Delta_q
  const MatrixXd C = outputRows(n, env);
  return StateSpace(closedLoopA(K), B, C, MatrixXd::Zero(C.rows(), B.cols()));  // T = [I + DK]^-1 DK (22)
}

StateSpace complianceFilter(Index n, const std::vector<int>& directions, double H0, double omega) {
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw InputError("compliance filter: omega must be a positive number (rad/s); H = H0/(s/omega + 1) has its pole at -omega");
  const Index k = static_cast<Index>(directions.size());
  MatrixXd A = MatrixXd::Zero(k, k), B = MatrixXd::Zero(k, n), C = MatrixXd::Zero(n, k);
  for (Index i = 0; i < k; ++i) {
    A(i, i) = -omega;                     // (45): H0 omega / (s + omega)
    B(i, directions[i]) = omega;
    C(directions[i], i) = H0;
  }
  return StateSpace(A, B, C, MatrixXd::Zero(n, n));
}

LtiGains computeLtiGains(const PdGains& K, EnvironmentModel env, LtiMode mode, double omega, Index task_dims,
                         const std::vector<int>& directions, const AhatOptions& opt) {
  checkGains(K);
  LtiGains g;
  g.mode = mode;
  g.env = env;
  const Index n = K.joints();
  // alpha_K: K [I 0]^T = Kp (static, diagonal), sigma_max = max Kp          (40)-(43)
  const Interval kp = sigmaMaxBracket(MatrixXd(K.Kp.asDiagonal()));
  MatrixXd Kmat(n, 2 * n);
  Kmat << K.Kp.asDiagonal().toDenseMatrix(), K.Kv.asDiagonal().toDenseMatrix();
  const Interval kf = sigmaMaxBracket(Kmat);  // alpha_K of (4), (B3)
  if (mode == LtiMode::Paper) {
    // section VII: alpha_S = 1/Kp, alpha_T = 1.0, alpha_K = Kp (analytic, scalar Kp)
    const double kpmin = K.Kp.minCoeff(), kpmax = K.Kp.maxCoeff();
    g.alpha_S = Bracket::exact(1.0 / kpmin);
    g.alpha_T = Bracket::exact(1.0);
    g.alpha_K = Bracket::exact(kpmax);
    g.alpha_K_full = Bracket::exact(kpmax);
    g.alpha_H1 = Bracket::exact(1.0);
    return g;
  }
  g.S_detail = ahatNorm(sensitivityS(K, env), opt);
  g.T_detail = ahatNorm(complementaryT(K, env), opt);
  g.H_detail = ahatNorm(complianceFilter(task_dims, directions, 1.0, omega), opt);
  g.alpha_S = {g.S_detail.lower, g.S_detail.upper};
  g.alpha_T = {g.T_detail.lower, g.T_detail.upper};
  g.alpha_H1 = {g.H_detail.lower, g.H_detail.upper};
  g.alpha_K = {kp.lo(), kp.hi()};
  g.alpha_K_full = {kf.lo(), kf.hi()};
  return g;
}

}  // namespace cstab
