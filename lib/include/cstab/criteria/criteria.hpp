// The paper's sufficient stability conditions, evaluated from brackets (DESIGN §5).
//
// Every criterion is "lhs < 1" with an lhs that is a sum of products of non-negative gains,
// so it is increasing in every quantity: lhs_upper uses every upper end, lhs_lower every
// lower end, both in outward-rounded interval arithmetic.
//   certified      lhs_upper < 1
//   inconclusive   lhs_lower < 1 <= lhs_upper   (tighter bounds could certify)
//   not_certified  lhs_lower >= 1               (this sufficient condition cannot hold)
#pragma once

#include "cstab/lti/pd_loop.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace cstab {

enum class Verdict { Certified, Inconclusive, NotCertified, NotApplicable, NotEvaluated };
std::string toString(Verdict v);

// The robot quantities of DESIGN §3 (keys alpha_M, alpha_JI, alpha_J, alpha_Kin, alpha_M1,
// alpha_M2, alpha_dC, beta_Kin, alpha_xi) as brackets. An upper end of +infinity means
// "unbounded" and is never printed as a number.
struct QuantityBracket {
  Bracket value;
  std::string source;  //!< "given", "default: ...", "certified", ...
};
using Quantities = std::map<std::string, QuantityBracket>;

struct EnvironmentSpec {
  EnvironmentModel model = EnvironmentModel::Spring;
  bool rigid = true;
  double stiffness = 0.0;  //!< K_e, N/m (finite environments)
  double damping = 0.0;    //!< B_e, N s/m (spring_damper)
  // alpha_E1 of (18): the A-hat norm of E: K_e for a spring, sigma_max([K_e I, B_e I]) with damping.
  Bracket alphaE1() const;
};

struct Term {
  std::string name;     //!< e.g. "alpha_S*alpha_xi"
  double lower = 0.0, upper = 0.0;
  double share = 0.0;   //!< term upper / lhs upper
};

struct H0Limit {
  enum class Status { Bounded, Unbounded, Infeasible, NotApplicable };
  Status status = Status::NotApplicable;
  double value = 0.0;   //!< any H0 < value satisfies the criterion with the upper bounds
  std::string reason;   //!< for Infeasible / NotApplicable / Unbounded
};

struct CriterionResult {
  std::string id;        //!< "26", "27", "28", "36", "37", "43"
  std::string formula;   //!< the inequality in words
  Verdict verdict = Verdict::NotApplicable;
  std::string reason;    //!< why not applicable / not evaluated
  double lhs_lower = 0.0, lhs_upper = 0.0, margin = 0.0;
  std::vector<Term> terms;
  std::optional<H0Limit> H0_max;  //!< (36), (37), (43)
};

struct CriteriaInput {
  Quantities q;
  LtiGains lti;
  EnvironmentSpec env;
  std::optional<double> H0;  //!< the compliance gain to check, if any
};

// Evaluates (26), (27), (28), (36), (37), (43) in that order. Throws InputError naming a
// quantity that an applicable criterion needs and the input lacks.
std::vector<CriterionResult> evaluateCriteria(const CriteriaInput& in);

Verdict verdictFor(double lhs_lower, double lhs_upper);

}  // namespace cstab
