// cstab-certify PROBLEM.yaml [--json OUT] [--rel-tol X] [--time-limit S] [--threads N] [--only KEYS] [--grid N]
// Certified brackets [lower at a witness, certified upper] for every robot quantity of
// DESIGN §3 over the workspace, the speed ball and the uncertainty set (DESIGN §6-§8).
// Exit codes: 0 analysis completed (whatever the statuses), 2 bad input, 3 numerical failure.
#include "cstab/bounds/certify_report.hpp"
#include "cstab/errors.hpp"
#include "cstab/io/command.hpp"
#include "cstab/io/problem.hpp"
#include "cstab/io/report.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <thread>

int main(int argc, char** argv) {
  using namespace cstab;
  CLI::App app{
      "cstab-certify: certified worst-case bounds of the robot quantities (alpha_M, alpha_JI, alpha_J, alpha_Kin,\n"
      "beta_Kin, alpha_M1, alpha_M2, alpha_dC) over the workspace, by interval branch-and-bound.\n"
      "Each bracket's upper end is a proof; its lower end is attained at the printed witness."};
  std::string problem_path, json_path;
  double rel_tol = -1.0, time_limit = -1.0;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  long grid = 0;
  std::vector<std::string> only;
  app.add_option("problem", problem_path, "problem file (YAML, DESIGN §6) with robot: and workspace:")->required();
  app.add_option("--json", json_path, "write the certification report (JSON, DESIGN §6) to this file");
  app.add_option("--rel-tol", rel_tol, "relative gap (upper - lower) / upper to reach (default: the file's certify.rel_tol, else 1e-4)");
  app.add_option("--time-limit", time_limit, "seconds per quantity (default: the file's certify.time_limit, else 60)");
  app.add_option("--threads", threads, "branch-and-bound workers; the quantities are certified one after the other, each with all of them")->capture_default_str();
  app.add_option("--only", only, "certify only these quantities (comma-separated keys, e.g. alpha_M,alpha_JI)")->delimiter(',');
  app.add_option("--grid", grid, "instead of certifying, the paper's method: an evenly spaced grid of N points per joint (heuristic)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  return runCommand("cstab-certify", [&]() -> int {
    if (rel_tol != -1.0 && !(rel_tol > 0.0 && rel_tol < 1.0))
      throw InputError("--rel-tol " + std::to_string(rel_tol) + ": expected a number in (0, 1), e.g. --rel-tol 1e-6");
    if (time_limit != -1.0 && !(time_limit > 0.0 && std::isfinite(time_limit)))
      throw InputError("--time-limit: expected a positive number of seconds");
    if (threads < 1) throw InputError("--threads: expected a positive integer");
    if (grid < 0 || grid > 100000) throw InputError("--grid: expected a number of points per joint in 1..100000");
    for (const std::string& o : only) {
      bool known = o == "alpha_Kin";
      for (QuantityKind k : certifiedKinds()) known = known || o == quantityKey(k);
      if (!known)
        throw InputError("--only " + o + ": unknown quantity; expected keys among alpha_M, alpha_JI, alpha_J, alpha_Kin, "
                         "beta_Kin, alpha_M1, alpha_M2, alpha_dC");
    }
    Problem p = loadProblem(problem_path);
    const CertificationSetup s = makeCertificationSetup(p);
    CertifyOptions opt;
    opt.rel_tol = rel_tol > 0.0 ? rel_tol : p.rel_tol;
    opt.time_limit = time_limit > 0.0 ? time_limit : p.time_limit;
    opt.progress = true;
    CertificationReport r;
    if (grid > 0) {
      for (QuantityKind k : certifiedKinds()) r.results.push_back(gridEstimate(s.bounds, k, grid));
    } else {
      r = certifyAll(s, opt, threads, only);
    }
    std::cout << certificationTable(r);
    if (!json_path.empty()) {
      std::ofstream f(json_path);
      if (!f) throw InputError(json_path + ": cannot write the JSON report");
      f << certificationJson(r, p);
    }
    return 0;
  });
}
