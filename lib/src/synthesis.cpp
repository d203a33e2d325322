#include "cstab/synthesis/synthesis.hpp"

namespace cstab {

SynthesisResult synthesizeH0(const std::vector<CriterionResult>& criteria) {
  SynthesisResult s;
  bool any = false;
  for (const CriterionResult& c : criteria) {
    if ((c.id != "36" && c.id != "43") || !c.H0_max) continue;
    const H0Limit& h = *c.H0_max;
    if (h.status == H0Limit::Status::NotApplicable || h.status == H0Limit::Status::Unbounded) continue;
    if (h.status == H0Limit::Status::Infeasible) {
      s.H0_max = h;
      s.H0_max.reason = "(" + c.id + ") " + h.reason;
      s.binding = c.id;
      return s;  // nothing positive is guaranteed
    }
    if (!any || h.value < s.H0_max.value) {
      s.H0_max = h;
      s.binding = c.id;
      any = true;
    }
  }
  if (!any) {
    s.H0_max.status = H0Limit::Status::Unbounded;
    s.H0_max.reason = "neither (36) nor (43) limits H0";
    return s;
  }
  s.note = "every H0 < H0_max satisfies (" + s.binding +
           ") with the upper end of every bracket; tighter bounds could only allow a larger H0";
  return s;
}

}  // namespace cstab
