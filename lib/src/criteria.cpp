#include "cstab/criteria/criteria.hpp"

#include "cstab/errors.hpp"
#include "cstab/numeric/interval.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace cstab {

std::string toString(Verdict v) {
  switch (v) {
    case Verdict::Certified: return "certified";
    case Verdict::Inconclusive: return "inconclusive";
    case Verdict::NotCertified: return "not_certified";
    case Verdict::NotApplicable: return "not_applicable";
    case Verdict::NotEvaluated: return "not_evaluated";
  }
  return "?";
}

Verdict verdictFor(double lhs_lower, double lhs_upper) {
  if (lhs_upper < 1.0) return Verdict::Certified;
  if (lhs_lower < 1.0) return Verdict::Inconclusive;
  return Verdict::NotCertified;
}

Bracket EnvironmentSpec::alphaE1() const {
  if (rigid) return {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  if (model == EnvironmentModel::Spring || damping == 0.0) return Bracket::exact(stiffness);
  // sigma_max([K_e I, B_e I]) = sqrt(K_e^2 + B_e^2)
  const Interval v = sqrt(sqr(Interval(stiffness)) + sqr(Interval(damping)));
  return {v.lo(), v.hi()};
}

namespace {

const double kInf = std::numeric_limits<double>::infinity();

Interval iv(const Bracket& b) { return Interval(b.lower, b.upper); }

struct Ctx {
  const CriteriaInput& in;
  Interval get(const std::string& key, const std::string& needed_by) const {
    auto it = in.q.find(key);
    if (it == in.q.end()) {
      throw InputError("quantity '" + key + "' is needed by criterion " + needed_by +
                       " but the problem does not give it (add it under bounds:, e.g. " + key + ": 1.0 or " + key +
                       ": [0.9, 1.1])");
    }
    return iv(it->second.value);
  }
  // Names every quantity in `keys` that the input lacks, in one message.
  void need(const std::vector<std::string>& keys, const std::string& by) const {
    std::string missing;
    for (const std::string& k : keys) {
      if (k == "alpha_M1" && in.q.count("alpha_xi")) continue;
      if (!in.q.count(k)) missing += (missing.empty() ? "" : ", ") + k;
    }
    if (!missing.empty())
      throw InputError("criterion " + by + " needs " + missing +
                       ", which the problem does not give (add them under bounds:, e.g. alpha_M2: 1.0 or "
                       "alpha_M2: [0.9, 1.1])");
  }
  Interval xi(const std::string& by) const {  // alpha_xi = alpha_M1 alpha_K  (B3)
    auto it = in.q.find("alpha_xi");
    if (it != in.q.end()) return iv(it->second.value);
    return get("alpha_M1", by) * iv(in.lti.alpha_K_full);
  }
};

void finish(CriterionResult& r, const std::vector<std::pair<std::string, Interval>>& terms) {
  Interval lhs(0.0);
  for (const auto& t : terms) lhs = lhs + t.second;
  r.lhs_lower = std::max(0.0, lhs.lo());  // a sum of products of non-negative gains
  r.lhs_upper = lhs.hi();
  r.margin = std::isfinite(lhs.hi()) ? (Interval(1.0) - Interval(lhs.hi())).lo() : -kInf;
  r.verdict = verdictFor(r.lhs_lower, r.lhs_upper);
  for (const auto& t : terms) {
    Term x;
    x.name = t.first;
    x.lower = std::max(0.0, t.second.lo());  // products of non-negative gains
    x.upper = t.second.hi();
    x.share = (lhs.hi() > 0.0 && std::isfinite(lhs.hi())) ? t.second.hi() / lhs.hi() : 0.0;
    r.terms.push_back(x);
  }
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  if (std::isinf(v)) os << "unbounded";
  else os << v;
  return os.str();
}

// H0_max for lhs = a + b H0 < 1, from the upper ends.
H0Limit linearLimit(const Interval& a, const Interval& b, const std::string& base_id, const std::string& what) {
  H0Limit h;
  if (!(a.hi() < 1.0)) {
    h.status = H0Limit::Status::Infeasible;
    h.reason = "no H0 > 0 satisfies it: with H0 = 0 the lhs is " + base_id + "'s, whose upper bound " + fmt(a.hi()) +
               " is not below 1 (" + what + ")";
    return h;
  }
  if (b.hi() == 0.0) {
    h.status = H0Limit::Status::Unbounded;
    h.reason = "the compliance term vanishes: no upper limit on H0 from this criterion";
    return h;
  }
  if (!std::isfinite(b.hi())) {
    h.status = H0Limit::Status::Infeasible;
    h.reason = "the compliance term has an unbounded factor: only H0 = 0 satisfies it";
    return h;
  }
  h.status = H0Limit::Status::Bounded;
  h.value = rnd::div_down((Interval(1.0) - Interval(a.hi())).lo(), b.hi());
  return h;
}

}  // namespace

std::vector<CriterionResult> evaluateCriteria(const CriteriaInput& in) {
  const Ctx c{in};
  const Interval S = iv(in.lti.alpha_S), T = iv(in.lti.alpha_T), K = iv(in.lti.alpha_K), H1 = iv(in.lti.alpha_H1);
  const bool haveH = in.H0.has_value();  // alpha_H = H0 ||unit filter||, applied per criterion
  const bool rigid = in.env.rigid;
  const Interval E1 = rigid ? Interval(0.0) : iv(in.env.alphaE1());
  std::vector<CriterionResult> out;
  const std::string rigid_reason = "stiffness is rigid: alpha_E1 is not finite, see (43) (section VI)";

  {  // (26) alpha_S (alpha_xi + alpha_M2 alpha_J alpha_E1 alpha_Kin) < 1
    CriterionResult r;
    r.id = "26";
    r.formula = "alpha_S (alpha_xi + alpha_M2 alpha_J alpha_E1 alpha_Kin) < 1";
    if (rigid) r.reason = rigid_reason;
    else {
      c.need({"alpha_M1", "alpha_M2", "alpha_J", "alpha_Kin"}, "(26)");
      finish(r, {{"alpha_S*alpha_xi", S * c.xi("(26)")},
                 {"alpha_S*alpha_M2*alpha_J*alpha_E1*alpha_Kin",
                  S * c.get("alpha_M2", "(26)") * c.get("alpha_J", "(26)") * E1 * c.get("alpha_Kin", "(26)")}});
    }
    out.push_back(r);
  }
  {  // (27) alpha_S alpha_xi < 1
    CriterionResult r;
    r.id = "27";
    r.formula = "alpha_S alpha_xi < 1";
    c.need({"alpha_M1"}, "(27)");
    finish(r, {{"alpha_S*alpha_xi", S * c.xi("(27)")}});
    out.push_back(r);
  }
  {  // (28) alpha_S alpha_E1 < 1 / (alpha_M2 alpha_J alpha_Kin)
    CriterionResult r;
    r.id = "28";
    r.formula = "alpha_S alpha_E1 alpha_M2 alpha_J alpha_Kin < 1";
    if (rigid) {
      r.reason = rigid_reason;
    } else {
      c.need({"alpha_M2", "alpha_J", "alpha_Kin"}, "(28)");
      finish(r, {{"alpha_S*alpha_E1*alpha_M2*alpha_J*alpha_Kin",
                  S * E1 * c.get("alpha_M2", "(28)") * c.get("alpha_J", "(28)") * c.get("alpha_Kin", "(28)")}});
    }
    out.push_back(r);
  }
  for (const std::string id : {"36", "37"}) {
    // (36) alpha_S alpha_xi + (alpha_S alpha_M2 alpha_J + alpha_T alpha_JI alpha_H) alpha_E1 alpha_Kin < 1
    // (37) the same without alpha_S alpha_xi
    CriterionResult r;
    r.id = id;
    const bool full = id == "36";
    r.formula = full ? "alpha_S alpha_xi + (alpha_S alpha_M2 alpha_J + alpha_T alpha_JI alpha_H) alpha_E1 alpha_Kin < 1"
                     : "(alpha_S alpha_M2 alpha_J + alpha_T alpha_JI alpha_H) alpha_E1 alpha_Kin < 1";
    const std::string by = "(" + id + ")";
    if (rigid) {
      r.reason = rigid_reason;
      H0Limit h;
      h.status = H0Limit::Status::NotApplicable;
      h.reason = rigid_reason;
      r.H0_max = h;
      out.push_back(r);
      continue;
    }
    c.need({"alpha_M2", "alpha_J", "alpha_Kin", "alpha_JI"}, by);
    if (full) c.need({"alpha_M1"}, by);
    const Interval env = S * c.get("alpha_M2", by) * c.get("alpha_J", by) * E1 * c.get("alpha_Kin", by);
    const Interval comp1 = T * c.get("alpha_JI", by) * H1 * E1 * c.get("alpha_Kin", by);  // per unit H0
    const Interval model = full ? S * c.xi(by) : Interval(0.0);
    std::vector<std::pair<std::string, Interval>> terms;
    if (full) terms.push_back({"alpha_S*alpha_xi", model});
    terms.push_back({"alpha_S*alpha_M2*alpha_J*alpha_E1*alpha_Kin", env});
    if (haveH) {
      terms.push_back({"alpha_T*alpha_JI*alpha_H*alpha_E1*alpha_Kin", comp1 * Interval(*in.H0)});
      finish(r, terms);
    } else {
      r.verdict = Verdict::NotEvaluated;
      r.reason = "no compliance.H0 given: only H0_max is computed";
    }
    std::ostringstream what;
    what.precision(6);
    if (full) what << "alpha_S*alpha_xi = " << fmt(model.hi()) << ", ";
    what << "alpha_S*alpha_M2*alpha_J*alpha_E1*alpha_Kin = " << fmt(env.hi());
    r.H0_max = linearLimit(model + env, comp1, full ? "(26)" : "(28)", what.str());
    out.push_back(r);
  }
  {  // (43) alpha_JI alpha_M alpha_K alpha_JI alpha_H < 1
    CriterionResult r;
    r.id = "43";
    r.formula = "alpha_JI alpha_M alpha_K alpha_JI alpha_H < 1";
    c.need({"alpha_JI", "alpha_M"}, "(43)");
    const Interval JI = c.get("alpha_JI", "(43)");
    const Interval per_unit = JI * c.get("alpha_M", "(43)") * K * JI * H1;
    if (haveH) finish(r, {{"alpha_JI^2*alpha_M*alpha_K*alpha_H", per_unit * Interval(*in.H0)}});
    else {
      r.verdict = Verdict::NotEvaluated;
      r.reason = "no compliance.H0 given: only H0_max is computed";
    }
    r.H0_max = linearLimit(Interval(0.0), per_unit, "(43)", "");
    out.push_back(r);
  }
  return out;
}

}  // namespace cstab
