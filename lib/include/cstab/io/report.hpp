// Synthesis reports: JSON (DESIGN §6) and the table cstab-synth prints.
#pragma once

#include "cstab/criteria/criteria.hpp"
#include "cstab/io/problem.hpp"
#include "cstab/synthesis/synthesis.hpp"

#include <string>
#include <vector>

namespace cstab {

struct SynthesisReport {
  const Problem* problem = nullptr;
  Quantities quantities;                  //!< as used (given, defaults, report)
  LtiGains lti;
  std::vector<CriterionResult> criteria;
  SynthesisResult synthesis;
  double seconds = 0.0;
  bool certified_from_model = false;      //!< the quantities were certified from the URDF in this run
};

std::string synthesisJson(const SynthesisReport& r);   // pretty-printed JSON
std::string synthesisTable(const SynthesisReport& r);  // human-readable table

// Formats a number for people: "unbounded" for +inf, %.6g otherwise.
std::string formatValue(double v, int precision = 6);

}  // namespace cstab
