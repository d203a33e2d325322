// Criteria and synthesis against values derived by hand from the formulas of the paper.
#include "cstab/criteria/criteria.hpp"
#include "cstab/synthesis/synthesis.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace cstab;

namespace {
LtiGains gains(double S, double T, double K, double Kfull) {
  LtiGains g;
  g.alpha_S = Bracket::exact(S);
  g.alpha_T = Bracket::exact(T);
  g.alpha_K = Bracket::exact(K);
  g.alpha_K_full = Bracket::exact(Kfull);
  g.alpha_H1 = Bracket::exact(1.0);
  return g;
}
const CriterionResult& find(const std::vector<CriterionResult>& v, const std::string& id) {
  for (const auto& c : v)
    if (c.id == id) return c;
  throw std::runtime_error("no criterion " + id);
}
Quantities q(std::initializer_list<std::pair<const char*, Bracket>> l) {
  Quantities out;
  for (const auto& [k, b] : l) out[k] = QuantityBracket{b, "test"};
  return out;
}
}  // namespace

TEST_CASE("(43) and (46) with section VII's numbers", "[criteria]") {
  CriteriaInput in;
  in.q = q({{"alpha_M", Bracket::exact(2.86)}, {"alpha_JI", Bracket::exact(13.82)}, {"alpha_M1", Bracket::exact(0.0)}});
  in.lti = gains(0.01, 1.0, 100.0, 100.0);
  in.H0 = 1.9e-5;
  const auto c = evaluateCriteria(in);
  const CriterionResult& r43 = find(c, "43");
  const double lhs = 13.82 * 13.82 * 2.86 * 100.0 * 1.9e-5;  // = 1.03785...
  CHECK(r43.lhs_lower == Approx(lhs).epsilon(1e-14));
  CHECK(r43.lhs_upper == Approx(lhs).epsilon(1e-14));
  CHECK(r43.lhs_lower <= lhs);
  CHECK(lhs <= r43.lhs_upper);
  CHECK(r43.verdict == Verdict::NotCertified);
  REQUIRE(r43.H0_max);
  const double h46 = 1.0 / (13.82 * 13.82 * 2.86 * 100.0);  // (46): 1.8307e-5 (the paper prints 1.98e-5)
  CHECK(r43.H0_max->value == Approx(h46).epsilon(1e-14));
  CHECK(r43.H0_max->value <= h46);
  const SynthesisResult s = synthesizeH0(c);
  CHECK(s.binding == "43");
  CHECK(s.H0_max.value == r43.H0_max->value);
  CHECK(find(c, "36").verdict == Verdict::NotApplicable);  // rigid
  CHECK(find(c, "27").verdict == Verdict::Certified);      // alpha_M1 = 0
}

TEST_CASE("verdict thresholds", "[criteria]") {
  CHECK(verdictFor(0.5, 0.99) == Verdict::Certified);
  CHECK(verdictFor(0.5, 1.0) == Verdict::Inconclusive);
  CHECK(verdictFor(0.99, 1.2) == Verdict::Inconclusive);
  CHECK(verdictFor(1.0, 1.2) == Verdict::NotCertified);
}

TEST_CASE("(26), (27), (28), (36), (37) at a finite stiffness, with shares and H0 limits", "[criteria]") {
  CriteriaInput in;
  // brackets: lhs_lower uses the lower ends, lhs_upper the upper ends
  in.q = q({{"alpha_M", Bracket::exact(3.0)}, {"alpha_JI", {9.0, 10.0}}, {"alpha_J", {0.8, 1.0}},
            {"alpha_Kin", {0.8, 1.0}}, {"alpha_M1", {0.0, 0.01}}, {"alpha_M2", {1.5, 2.0}}});
  in.lti = gains(0.02, 1.5, 100.0, 100.5);
  in.env.rigid = false;
  in.env.stiffness = 10.0;  // N/m: a soft environment
  in.H0 = 1e-3;
  const auto c = evaluateCriteria(in);
  // (26) upper: 0.02 (0.01*100.5 + 2*1*10*1) = 0.02 * 21.005 = 0.4201
  const CriterionResult& r26 = find(c, "26");
  CHECK(r26.lhs_upper == Approx(0.02 * (0.01 * 100.5 + 2.0 * 1.0 * 10.0 * 1.0)).epsilon(1e-13));
  CHECK(r26.lhs_lower == Approx(0.02 * (0.0 + 1.5 * 0.8 * 10.0 * 0.8)).epsilon(1e-13));
  CHECK(r26.verdict == Verdict::Certified);
  CHECK(r26.margin == Approx(1.0 - r26.lhs_upper).epsilon(1e-13));
  double share = 0.0;
  for (const Term& t : r26.terms) share += t.share;
  CHECK(share == Approx(1.0).epsilon(1e-12));
  // (27): 0.02 * 0.01 * 100.5
  CHECK(find(c, "27").lhs_upper == Approx(0.02 * 0.01 * 100.5).epsilon(1e-13));
  // (28): 0.02 * 10 * 2 * 1 * 1
  CHECK(find(c, "28").lhs_upper == Approx(0.4).epsilon(1e-13));
  // (36): (26) + 1.5 * 10 * 1e-3 * 10 * 1 = 0.4201 + 0.15
  const CriterionResult& r36 = find(c, "36");
  CHECK(r36.lhs_upper == Approx(0.4201 + 0.15).epsilon(1e-12));
  // H0_max(36) = (1 - 0.4201) / (1.5 * 10 * 10 * 1) = 0.5799 / 150
  REQUIRE(r36.H0_max);
  CHECK(r36.H0_max->status == H0Limit::Status::Bounded);
  CHECK(r36.H0_max->value == Approx(0.5799 / 150.0).epsilon(1e-12));
  // (37): (0.02*2*1 + 1.5*10*1e-3) * 10 * 1
  CHECK(find(c, "37").lhs_upper == Approx((0.04 + 0.015) * 10.0).epsilon(1e-12));
  CHECK(find(c, "37").H0_max->value == Approx((1.0 - 0.4) / 150.0).epsilon(1e-12));
  // (43): 100 * 3 * 100 * 1e-3 = 30; H0_max = 1/(100*3*100) = 3.333e-5 -> binds
  const CriterionResult& r43 = find(c, "43");
  CHECK(r43.lhs_upper == Approx(30.0).epsilon(1e-13));
  CHECK(r43.lhs_lower == Approx(81.0 * 3.0 * 100.0 * 1e-3).epsilon(1e-13));
  const SynthesisResult s = synthesizeH0(c);
  CHECK(s.binding == "43");
  CHECK(s.H0_max.value == Approx(1.0 / 30000.0).epsilon(1e-13));
}

TEST_CASE("an infeasible criterion says which term fails and never prints a negative gain", "[criteria]") {
  CriteriaInput in;
  in.q = q({{"alpha_M", Bracket::exact(3.0)}, {"alpha_JI", Bracket::exact(10.0)}, {"alpha_J", Bracket::exact(1.0)},
            {"alpha_Kin", Bracket::exact(1.0)}, {"alpha_M1", Bracket::exact(0.0)}, {"alpha_M2", Bracket::exact(2.0)}});
  in.lti = gains(0.02, 1.5, 100.0, 100.5);
  in.env.rigid = false;
  in.env.stiffness = 1e4;  // (26) = 0.02 * 2 * 1e4 = 400 > 1
  const auto c = evaluateCriteria(in);
  const CriterionResult& r36 = find(c, "36");
  CHECK(r36.verdict == Verdict::NotEvaluated);  // no H0 given
  REQUIRE(r36.H0_max);
  CHECK(r36.H0_max->status == H0Limit::Status::Infeasible);
  CHECK(r36.H0_max->reason.find("(26)") != std::string::npos);
  CHECK(r36.H0_max->reason.find("400") != std::string::npos);
  CHECK(find(c, "26").verdict == Verdict::NotCertified);
  const SynthesisResult s = synthesizeH0(c);
  CHECK(s.H0_max.status == H0Limit::Status::Infeasible);
  CHECK(s.H0_max.value == 0.0);
}

TEST_CASE("unbounded alpha_JI and missing quantities", "[criteria]") {
  CriteriaInput in;
  in.q = q({{"alpha_M", Bracket::exact(3.0)}, {"alpha_JI", {50.0, std::numeric_limits<double>::infinity()}},
            {"alpha_M1", Bracket::exact(0.0)}});
  in.lti = gains(0.01, 1.0, 100.0, 100.0);
  in.H0 = 1e-6;
  const auto c = evaluateCriteria(in);
  const CriterionResult& r43 = find(c, "43");
  CHECK(r43.verdict == Verdict::Inconclusive);  // lower end 50^2*3*100*1e-6 = 0.75 < 1
  CHECK(std::isinf(r43.lhs_upper));
  CHECK(r43.H0_max->status == H0Limit::Status::Infeasible);
  // a finite environment needs alpha_M2
  in.env.rigid = false;
  in.env.stiffness = 100.0;
  try {
    evaluateCriteria(in);
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("alpha_M2") != std::string::npos);
  }
}

TEST_CASE("spring-damper environments use sigma_max([K_e, B_e])", "[criteria]") {
  EnvironmentSpec e;
  e.rigid = false;
  e.model = EnvironmentModel::SpringDamper;
  e.stiffness = 3.0;
  e.damping = 4.0;
  CHECK(e.alphaE1().lower <= 5.0);
  CHECK(5.0 <= e.alphaE1().upper);
}
