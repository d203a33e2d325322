// The computed-torque PD loop of section II and the LTI gains that enter the criteria.
//
// With (2)-(3) and a PD compensator K = [Kp Kv] the linearised robot is n double
// integrators D(s) = [sI - A]^-1 B, (12)-(13), and the loop blocks are (22):
//   S = [I + D K]^-1 D      (input: disturbance acceleration, output: q = [theta; theta_dot])
//   T = [I + D K]^-1 D K    (input: command q_e, output: q)
// Which rows and columns enter a criterion depends on the environment model (DESIGN §4).
#pragma once

#include "cstab/lti/ahat.hpp"
#include "cstab/lti/statespace.hpp"

#include <Eigen/Core>

#include <string>

namespace cstab {

enum class EnvironmentModel { Spring, SpringDamper };
enum class LtiMode { Exact, Paper };

std::string toString(EnvironmentModel m);
std::string toString(LtiMode m);

struct PdGains {
  Eigen::VectorXd Kp;  //!< per-joint position gains (2), > 0
  Eigen::VectorXd Kv;  //!< per-joint velocity gains (2), > 0
  Eigen::Index joints() const { return Kp.size(); }
};

// Closed-loop state-space blocks (2n states, state = q = [theta; theta_dot]).
StateSpace sensitivityS(const PdGains& K, EnvironmentModel env);     // (22) S, position rows for Spring
StateSpace complementaryT(const PdGains& K, EnvironmentModel env);   // (22) T, position block for Spring
// The compliance filter (45): H0 / (s/omega + 1) on `directions` of n task coordinates.
StateSpace complianceFilter(Eigen::Index n, const std::vector<int>& directions, double H0, double omega);

// A bracket [lower, upper] (lower == upper for exact values).
struct Bracket {
  double lower = 0.0;
  double upper = 0.0;
  static Bracket exact(double v) { return {v, v}; }
};

// The A-hat norms that enter (26)-(43).
struct LtiGains {
  Bracket alpha_S;       //!< ||S||_A, rows per environment model (23)
  Bracket alpha_T;       //!< ||T||_A, block per environment model (33)
  Bracket alpha_K;       //!< ||K [I 0]^T||_A = sigma_max(Kp), the block in (40)-(43)
  Bracket alpha_K_full;  //!< ||K||_A = sigma_max([Kp Kv]), inside alpha_xi (B3)
  Bracket alpha_H1;      //!< ||H||_A per unit H0 (the filter (45) with H0 = 1)
  LtiMode mode = LtiMode::Exact;
  EnvironmentModel env = EnvironmentModel::Spring;
  // diagnostics of the certified computations (exact mode)
  AhatResult S_detail, T_detail, H_detail;
};

// Exact mode: certified brackets. Paper mode: section VII's analytic values
// alpha_S = 1/Kp, alpha_T = 1, alpha_K = Kp (for comparison only; not certified).
LtiGains computeLtiGains(const PdGains& K, EnvironmentModel env, LtiMode mode, double omega,
                         Eigen::Index task_dims, const std::vector<int>& directions,
                         const AhatOptions& opt = {});

}  // namespace cstab
