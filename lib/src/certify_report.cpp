#include "cstab/bounds/certify_report.hpp"

#include "cstab/errors.hpp"
#include "cstab/io/report.hpp"
#include "cstab/model/model_problem.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace cstab {

CertificationSetup makeCertificationSetup(const Problem& p) {
  if (!p.robot) throw InputError(p.path + ": no robot: section; expected robot: {urdf: ..., base: ..., tip: ..., task_space: [...]}");
  CertificationSetup s;
  s.problem = &p;
  s.robot = std::make_unique<RobotModel>(loadProblemRobot(p));
  s.workspace = std::make_unique<Workspace>(*s.robot, p.workspace.value_or(WorkspaceSpec{}), p.path);
  s.uncertainty = p.has_uncertainty ? std::make_unique<UncertainModel>(*s.robot, p.uncertainty, p.path)
                                    : std::make_unique<UncertainModel>();
  s.bounds.workspace = s.workspace.get();
  s.bounds.uncertainty = s.uncertainty.get();
  s.workspace->seeds(1);  // throws InputError when no configuration reaches W
  return s;
}

const std::vector<QuantityKind>& certifiedKinds() {
  static const std::vector<QuantityKind> k = {QuantityKind::AlphaM,  QuantityKind::AlphaJI, QuantityKind::AlphaJ,
                                              QuantityKind::BetaKin, QuantityKind::AlphaM1, QuantityKind::AlphaM2,
                                              QuantityKind::AlphaDC};
  return k;
}

CertificationReport certifyAll(const CertificationSetup& s, const CertifyOptions& opt, int threads,
                               const std::vector<std::string>& only) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<QuantityKind> kinds;
  for (QuantityKind k : certifiedKinds()) {
    const std::string key = quantityKey(k);
    bool want = only.empty();
    for (const std::string& o : only) want = want || o == key || (o == "alpha_Kin" && k == QuantityKind::AlphaJ);
    if (want) kinds.push_back(k);
  }
  // one quantity at a time, each with every thread: a quantity's time limit then buys it the
  // whole machine, and the slowest quantity, which sets the run's length, is not left to one
  // core while the others idle (on the PUMA, alpha_dC shared the two cores with alpha_M1 and
  // ended at its limit with gap 0.0061; alone on two it certifies)
  threads = std::max(1, threads);
  CertifyOptions each = opt;
  each.threads = threads;
  std::vector<QuantityResult> res;
  for (QuantityKind k : kinds) res.push_back(certifyQuantity(s.bounds, k, each));
  CertificationReport r;
  r.threads = threads;
  for (size_t i = 0; i < kinds.size(); ++i) {
    r.results.push_back(res[i]);
    const bool spring = !s.problem || !s.problem->has_environment || s.problem->environment.model == EnvironmentModel::Spring;
    if (kinds[i] == QuantityKind::AlphaJ && spring) {  // alpha_Kin: the incremental gain of the kinematics
      // for a spring environment (positions only) the Lipschitz constant of theta -> x over W
      // is alpha_J (DESIGN §3 note); with damping the map includes theta_dot -> J theta_dot and
      // alpha_Kin is not reported (give it under bounds:)
      QuantityResult kin = res[i];
      kin.key = "alpha_Kin";
      kin.note = "the Lipschitz constant of the kinematics over W: alpha_J (DESIGN §3 note)";
      kin.seconds = 0.0;
      r.results.push_back(kin);
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

namespace {
nlohmann::json vec(const Eigen::VectorXd& v) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) j.push_back(v(i));
  return j;
}
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

std::string certificationJson(const CertificationReport& r, const Problem& p) {
  nlohmann::json j;
  j["problem"] = p.path;
  j["rel_tol"] = p.rel_tol;
  j["seconds"] = r.seconds;
  j["threads"] = r.threads;
  j["certified_means"] =
      "upper >= the true supremum in exact arithmetic (outward-rounded interval branch-and-bound); lower is the value at "
      "the witness, which lies in the domain; null means unbounded or no finite bound";
  nlohmann::json q = nlohmann::json::object();
  for (const QuantityResult& x : r.results) {
    nlohmann::json e;
    e["lower"] = num(x.lower);
    e["upper"] = num(x.upper);
    e["rel_gap"] = num(x.rel_gap);
    e["status"] = x.status;
    nlohmann::json w;
    w["theta"] = vec(x.witness_theta);
    w["x"] = vec(x.witness_x);
    if (x.witness_theta_dot.size()) w["theta_dot"] = vec(x.witness_theta_dot);
    w["params"] = vec(x.witness_params);
    e["witness"] = w;
    e["cells"] = x.cells;
    e["seconds"] = x.seconds;
    if (!x.note.empty()) e["note"] = x.note;
    q[x.key] = e;
  }
  j["quantities"] = q;
  return j.dump(2) + "\n";
}

std::string certificationTable(const CertificationReport& r) {
  std::ostringstream os;
  char line[512];
  std::snprintf(line, sizeof line, "%-10s %-16s %-16s %-9s %-11s %-9s %-8s  %s\n", "quantity", "lower", "upper", "gap",
                "status", "cells", "seconds", "witness theta -> x");
  os << line;
  for (const QuantityResult& x : r.results) {
    std::ostringstream wit;
    wit << "[";
    for (int i = 0; i < x.witness_theta.size(); ++i) wit << (i ? ", " : "") << formatValue(x.witness_theta(i), 5);
    wit << "] -> [";
    for (int i = 0; i < x.witness_x.size(); ++i) wit << (i ? ", " : "") << formatValue(x.witness_x(i), 5);
    wit << "]";
    const std::string up = x.status == "unbounded" ? "unbounded" : (std::isfinite(x.upper) ? formatValue(x.upper, 10) : "none");
    const std::string lo = std::isfinite(x.lower) ? formatValue(x.lower, 10) : "unbounded";
    const std::string gap = std::isfinite(x.rel_gap) ? formatValue(x.rel_gap, 2) : "-";
    std::snprintf(line, sizeof line, "%-10s %-16s %-16s %-9s %-11s %-9ld %-8.3f  %s\n", x.key.c_str(), lo.c_str(),
                  up.c_str(), gap.c_str(), x.status.c_str(), x.cells, x.seconds, wit.str().c_str());
    os << line;
    if (!x.note.empty()) os << "           note: " << x.note << "\n";
  }
  std::snprintf(line, sizeof line, "total %.3f s on %d thread(s); upper ends are certified only where status is certified "
                                   "or time_limit (a valid, looser bracket)\n", r.seconds, r.threads);
  os << line;
  return os.str();
}

Quantities toQuantities(const CertificationReport& r) {
  Quantities q;
  for (const QuantityResult& x : r.results) {
    Bracket b;
    if (x.status == "unbounded") {
      b.lower = std::numeric_limits<double>::infinity();
      b.upper = std::numeric_limits<double>::infinity();
    } else {
      b.lower = std::max(0.0, x.lower);
      b.upper = x.upper;
    }
    q[x.key] = QuantityBracket{b, x.status == "certified" ? "certified" : "certified (" + x.status + ")"};
  }
  return q;
}

}  // namespace cstab
