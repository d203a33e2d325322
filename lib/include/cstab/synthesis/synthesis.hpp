// Gain synthesis (DESIGN §5): the largest compliance gain H0 of a filter of shape (45)
// that (36) (at the stated finite stiffness) and (43) (the rigid limit) guarantee.
//
// The criteria use the upper ends of every bracket, so H0_max is a guaranteed value: every
// H0 < H0_max is certified, and the true suprema could only allow a larger one.
#pragma once

#include "cstab/criteria/criteria.hpp"

#include <string>
#include <vector>

namespace cstab {

struct SynthesisResult {
  H0Limit H0_max;        //!< the smaller of the applicable limits
  std::string binding;   //!< "36" or "43" (empty when no limit is bounded)
  std::string note;
};

// Combines the H0 limits of (36) and (43) in `criteria` (from evaluateCriteria).
SynthesisResult synthesizeH0(const std::vector<CriterionResult>& criteria);

}  // namespace cstab
