// cstab-synth PROBLEM.yaml [--bounds REPORT.json] [--json OUT]
// Evaluates the criteria (26)-(43) and synthesises the largest guaranteed H0 (DESIGN §5-§7).
// Exit codes: 0 analysis completed (whatever the verdict), 2 bad input, 3 numerical failure.
#include "cstab/bounds/certify_report.hpp"
#include "cstab/errors.hpp"
#include "cstab/io/command.hpp"
#include "cstab/io/problem.hpp"
#include "cstab/io/report.hpp"
#include "cstab/lti/pd_loop.hpp"
#include "cstab/synthesis/synthesis.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <fstream>
#include <iostream>
#include <thread>

int main(int argc, char** argv) {
  using namespace cstab;
  CLI::App app{
      "cstab-synth: evaluates the stability criteria (26), (27), (28), (36), (37), (43) of Waibel & Kazerooni (1991)\n"
      "from certified bounds and synthesises the largest compliance gain H0 that (36) and (43) guarantee."};
  std::string problem_path, bounds_path, json_path;
  double ahat_gap = AhatOptions{}.rel_gap;
  app.add_option("problem", problem_path, "problem file (YAML, DESIGN §6)")->required();
  app.add_option("--bounds", bounds_path, "certification report (JSON from cstab-certify) whose quantities override bounds:");
  app.add_option("--json", json_path, "write the synthesis report (JSON) to this file");
  app.add_option("--ahat-gap", ahat_gap, "relative gap of the certified A-hat norm brackets")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  const auto t0 = std::chrono::steady_clock::now();
  return runCommand("cstab-synth", [&]() -> int {
    const Problem p = loadProblem(problem_path);
    SynthesisReport r;
    r.problem = &p;
    r.quantities = p.bounds;
    if (!bounds_path.empty()) mergeBoundsReport(bounds_path, r.quantities);
    if (r.quantities.empty() && p.robot) {
      // no bounds given: certify them from the URDF (upper ends enter the criteria, so the
      // H0_max below can only be smaller than the one the true suprema would give)
      std::cerr << "cstab-synth: no bounds: certifying the robot quantities from " << p.robot->urdf << "\n";
      const CertificationSetup s = makeCertificationSetup(p);
      CertifyOptions copt;
      copt.rel_tol = p.rel_tol;
      copt.time_limit = p.time_limit;
      copt.progress = true;
      const CertificationReport cr = certifyAll(s, copt, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
      std::cerr << certificationTable(cr);
      r.quantities = toQuantities(cr);
      r.certified_from_model = true;
    }
    applyQuantityDefaults(p, r.quantities);
    if (!p.has_controller) throw InputError(problem_path + ": no controller: section; expected controller: {Kp: 100, Kv: 10}");
    if (!p.has_environment)
      throw InputError(problem_path + ": no environment: section; expected environment: {model: spring, stiffness: rigid}");
    if (!p.compliance)
      throw InputError(problem_path + ": no compliance: section; expected compliance: {omega: 20, directions: [y]} (H0 optional)");
    AhatOptions opt;
    opt.rel_gap = ahat_gap;
    r.lti = computeLtiGains(p.controller.gains, p.environment.model, p.lti_mode, p.compliance->omega,
                            static_cast<Eigen::Index>(p.task_space.size()), p.compliance_directions, opt);
    CriteriaInput in;
    in.q = r.quantities;
    in.lti = r.lti;
    in.env = p.environment;
    in.H0 = p.compliance->H0;
    r.criteria = evaluateCriteria(in);
    r.synthesis = synthesizeH0(r.criteria);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << synthesisTable(r);
    if (!json_path.empty()) {
      std::ofstream f(json_path);
      if (!f) throw InputError(json_path + ": cannot write the JSON report");
      f << synthesisJson(r);
    }
    return 0;
  });
}
