// Certifying every quantity of a problem (DESIGN §3) and the certification report (§6, §7).
#pragma once

#include "cstab/bounds/certify.hpp"
#include "cstab/criteria/criteria.hpp"
#include "cstab/io/problem.hpp"

#include <memory>
#include <string>
#include <vector>

namespace cstab {

// Everything a certification run needs, loaded from a problem file with robot:.
struct CertificationSetup {
  const Problem* problem = nullptr;
  std::unique_ptr<RobotModel> robot;
  std::unique_ptr<Workspace> workspace;
  std::unique_ptr<UncertainModel> uncertainty;
  BoundsProblem bounds;
};
// Throws InputError when the problem has no robot: or its model does not fit.
CertificationSetup makeCertificationSetup(const Problem& p);

// The quantities cstab-certify reports, in report order. alpha_Kin is reported as alpha_J
// (the incremental gain of the kinematics for a spring environment, DESIGN §3 note).
const std::vector<QuantityKind>& certifiedKinds();

struct CertificationReport {
  std::vector<QuantityResult> results;  //!< alpha_Kin included (a copy of alpha_J, key renamed)
  double seconds = 0.0;
  int threads = 1;
};

// Certifies every quantity, one after the other, each with `threads` branch-and-bound workers
// (CertifyOptions::threads) for up to its time limit.
// `only` (keys of DESIGN §3; empty: all) restricts the quantities; alpha_Kin comes with alpha_J.
CertificationReport certifyAll(const CertificationSetup& s, const CertifyOptions& opt, int threads,
                               const std::vector<std::string>& only = {});

std::string certificationJson(const CertificationReport& r, const Problem& p);
std::string certificationTable(const CertificationReport& r);

// The brackets as criteria inputs (source "certified" / "time_limit" / "unbounded").
Quantities toQuantities(const CertificationReport& r);

}  // namespace cstab
