#include "cstab/io/report.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace cstab {

using nlohmann::json;

std::string formatValue(double v, int precision) {
  if (std::isinf(v)) return v > 0 ? "unbounded" : "-unbounded";
  if (std::isnan(v)) return "NaN";  // never expected; made visible rather than hidden
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

namespace {

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json bracket(const Bracket& b) {
  json j;
  j["lower"] = num(b.lower);
  j["upper"] = num(b.upper);
  if (std::isinf(b.upper)) j["unbounded"] = true;
  j["rel_gap"] = (b.upper > 0 && std::isfinite(b.upper)) ? json((b.upper - b.lower) / b.upper) : json(nullptr);
  return j;
}

std::string h0Status(H0Limit::Status s) {
  switch (s) {
    case H0Limit::Status::Bounded: return "bounded";
    case H0Limit::Status::Unbounded: return "unbounded";
    case H0Limit::Status::Infeasible: return "infeasible";
    case H0Limit::Status::NotApplicable: return "not_applicable";
  }
  return "?";
}

Bracket alphaH(const SynthesisReport& r) {
  const double H0 = r.problem && r.problem->compliance && r.problem->compliance->H0 ? *r.problem->compliance->H0 : 0.0;
  return {r.lti.alpha_H1.lower * H0, r.lti.alpha_H1.upper * H0};
}

}  // namespace

std::string synthesisJson(const SynthesisReport& r) {
  json j;
  j["problem"] = r.problem ? r.problem->path : "";
  json lti;
  lti["alpha_S"] = bracket(r.lti.alpha_S);
  lti["alpha_T"] = bracket(r.lti.alpha_T);
  lti["alpha_K"] = bracket(r.lti.alpha_K);
  lti["alpha_K_full"] = bracket(r.lti.alpha_K_full);
  lti["alpha_H"] = bracket(alphaH(r));
  lti["alpha_H_per_unit_H0"] = bracket(r.lti.alpha_H1);
  lti["mode"] = toString(r.lti.mode);
  lti["environment_model"] = toString(r.lti.env);
  lti["certified"] = r.lti.mode == LtiMode::Exact;
  j["lti"] = lti;
  json q;
  for (const auto& [k, v] : r.quantities) {
    json e = bracket(v.value);
    e["source"] = v.source;
    q[k] = e;
  }
  j["quantities"] = q;
  json crit;
  for (const CriterionResult& c : r.criteria) {
    json e;
    e["formula"] = c.formula;
    e["verdict"] = toString(c.verdict);
    const bool evaluated = c.verdict != Verdict::NotApplicable && c.verdict != Verdict::NotEvaluated;
    e["lhs_lower"] = evaluated ? num(c.lhs_lower) : json(nullptr);
    e["lhs_upper"] = evaluated ? num(c.lhs_upper) : json(nullptr);
    e["margin"] = evaluated ? num(c.margin) : json(nullptr);
    if (!c.reason.empty()) e["reason"] = c.reason;
    json terms = json::array();
    for (const Term& t : c.terms) terms.push_back({{"term", t.name}, {"lower", num(t.lower)}, {"upper", num(t.upper)}, {"share", t.share}});
    e["terms"] = terms;
    if (c.H0_max) {
      e["H0_max"] = c.H0_max->status == H0Limit::Status::Bounded ? json(c.H0_max->value) : json(nullptr);
      e["H0_max_status"] = h0Status(c.H0_max->status);
      if (!c.H0_max->reason.empty()) e["H0_max_reason"] = c.H0_max->reason;
    }
    crit[c.id] = e;
  }
  j["criteria"] = crit;
  const H0Limit& h = r.synthesis.H0_max;
  j["H0_max"] = h.status == H0Limit::Status::Bounded ? json(h.value) : json(nullptr);
  j["H0_max_status"] = h0Status(h.status);
  if (!h.reason.empty()) j["H0_max_reason"] = h.reason;
  j["binding"] = r.synthesis.binding.empty() ? json(nullptr) : json(r.synthesis.binding);
  if (!r.synthesis.note.empty()) j["note"] = r.synthesis.note;
  if (r.certified_from_model)
    j["quantities_note"] = "certified from the model in this run; criteria use the upper ends, so H0_max can only be smaller "
                           "than the one the true suprema give";
  j["seconds"] = r.seconds;
  return j.dump(2) + "\n";
}

std::string synthesisTable(const SynthesisReport& r) {
  std::ostringstream os;
  auto br = [](const Bracket& b) {
    if (b.lower == b.upper) return formatValue(b.lower, 10);
    return "[" + formatValue(b.lower, 10) + ", " + formatValue(b.upper, 10) + "]";
  };
  os << "cstab-synth: " << (r.problem ? r.problem->path : "") << "\n";
  os << "LTI gains (A-hat norms, mode " << toString(r.lti.mode) << ", environment model " << toString(r.lti.env)
     << (r.lti.mode == LtiMode::Exact ? ", certified brackets" : ", section VII analytic values, NOT certified") << ")\n";
  os << "  alpha_S      " << br(r.lti.alpha_S) << "\n";
  os << "  alpha_T      " << br(r.lti.alpha_T) << "\n";
  os << "  alpha_K      " << br(r.lti.alpha_K) << "   (K [I 0]^T, in (43))\n";
  os << "  alpha_K_full " << br(r.lti.alpha_K_full) << "   (K, inside alpha_xi)\n";
  os << "  alpha_H / H0 " << br(r.lti.alpha_H1) << "\n";
  os << "Robot quantities\n";
  for (const auto& [k, v] : r.quantities) os << "  " << k << std::string(k.size() < 9 ? 9 - k.size() : 1, ' ') << br(v.value) << "   (" << v.source << ")\n";
  os << "Criteria (lhs < 1 is the sufficient condition)\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-5s %-14s %-14s %-14s %-14s %s\n", "eq.", "lhs_lower", "lhs_upper", "margin", "verdict", "H0_max [m/N]");
  os << line;
  for (const CriterionResult& c : r.criteria) {
    const bool ev = c.verdict != Verdict::NotApplicable && c.verdict != Verdict::NotEvaluated;
    std::string h0 = "-";
    if (c.H0_max) h0 = c.H0_max->status == H0Limit::Status::Bounded ? formatValue(c.H0_max->value) : h0Status(c.H0_max->status);
    std::snprintf(line, sizeof line, "  (%s)  %-14s %-14s %-14s %-14s %s\n", c.id.c_str(), ev ? formatValue(c.lhs_lower).c_str() : "-",
                  ev ? formatValue(c.lhs_upper).c_str() : "-", ev ? formatValue(c.margin).c_str() : "-",
                  toString(c.verdict).c_str(), h0.c_str());
    os << line;
    if (!c.reason.empty()) os << "         " << c.reason << "\n";
    if (ev && c.terms.size() > 1)
      for (const Term& t : c.terms) os << "         " << t.name << " = " << formatValue(t.upper) << " (" << formatValue(100.0 * t.share, 3) << "%)\n";
    if (c.H0_max && c.H0_max->status == H0Limit::Status::Infeasible) os << "         H0_max: " << c.H0_max->reason << "\n";
  }
  const H0Limit& h = r.synthesis.H0_max;
  if (h.status == H0Limit::Status::Bounded)
    os << "H0_max = " << formatValue(h.value) << " m/N (binding: (" << r.synthesis.binding << "))\n  " << r.synthesis.note << "\n";
  else
    os << "H0_max: " << h0Status(h.status) << " - " << h.reason << "\n";
  bool given = false;
  for (const auto& kv : r.quantities) given = given || kv.second.source == "given";
  if (r.certified_from_model)
    os << "Note: the robot quantities were certified from the model; the criteria use their upper ends, so H0_max is\n"
          "      at most the value the true suprema would give (never larger).\n";
  if (given) os << "Note: bounds given in the problem file are used as they are; a guarantee is only as good as they are.\n";
  if (r.lti.mode == LtiMode::Paper) os << "Note: analysis.lti = paper uses section VII's analytic LTI values; verdicts are not certificates.\n";
  return os.str();
}

}  // namespace cstab
