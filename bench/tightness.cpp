// The tightness suite (issue 4): for each bundled problem and quantity, the paper's grid at
// about 10^2, 10^4 and 10^6 points and its shortfall against the certified upper end; the
// global search's lower end and time; the certified bracket, its gap, cells and time; and
// the cost of certification against rel_tol. Writes CSV files and prints Markdown tables.
//   tightness OUTDIR [--quick] [--time-limit S]
#include "cstab/bounds/certify_report.hpp"
#include "cstab/bounds/search.hpp"
#include "cstab/io/problem.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace cstab;

namespace {
std::string fmt(double v, int p = 7) {
  if (!std::isfinite(v)) return "none";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", p, v);
  return b;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: tightness OUTDIR [--quick] [--time-limit S]\n";
    return 2;
  }
  const std::string out = argv[1];
  bool quick = false;
  double tl = -1.0;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    if (a == "--time-limit" && i + 1 < argc) tl = std::atof(argv[++i]);
  }
  const std::vector<std::string> problems = {"data/problems/planar2r.yaml", "data/problems/minnesota2.yaml",
                                             "data/problems/elbow3.yaml", "data/problems/puma560.yaml",
                                             "data/problems/panda.yaml"};
  std::ofstream csv(out + "/tightness.csv");
  csv << "problem,joints,quantity,grid_1e2,grid_1e4,grid_1e6,shortfall_1e2,shortfall_1e4,shortfall_1e6,grid_1e6_seconds,"
         "search_lower,search_seconds,lower,upper,rel_gap,status,cells,seconds\n";
  std::cout << "| problem | n | quantity | grid 1e2 | grid 1e4 | grid 1e6 | short 1e6 | search lower (s) | certified [lower, upper] | gap | status | cells | s |\n";
  std::cout << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::ofstream cost(out + "/cost.csv");
  cost << "problem,joints,quantity,rel_tol,upper,rel_gap,status,cells,seconds\n";
  for (const std::string& path : problems) {
    const Problem p = loadProblem(path);
    const CertificationSetup s = makeCertificationSetup(p);
    const int n = s.robot->dof();
    std::string name = path.substr(path.rfind('/') + 1);
    name = name.substr(0, name.size() - 5);
    for (QuantityKind k : certifiedKinds()) {
      if ((k == QuantityKind::AlphaM1 || k == QuantityKind::AlphaDC) && !s.bounds.uncertain()) continue;
      double grid[3];
      double g6_seconds = 0.0;
      const double totals[3] = {1e2, 1e4, quick ? 1e5 : 1e6};
      for (int g = 0; g < 3; ++g) {
        const long N = std::max(2L, std::lround(std::pow(totals[g], 1.0 / n)));
        const QuantityResult r = gridEstimate(s.bounds, k, N);
        grid[g] = r.lower;
        if (g == 2) g6_seconds = r.seconds;
      }
      SearchOptions so;
      so.time_limit = 2.0;
      const QuantityResult gs = globalSearch(s.bounds, k, so);
      CertifyOptions opt;
      opt.rel_tol = p.rel_tol;
      opt.time_limit = tl > 0 ? tl : p.time_limit;
      const QuantityResult c = certifyQuantity(s.bounds, k, opt);
      auto shortfall = [&](double g) { return std::isfinite(c.upper) && c.upper > 0 ? (c.upper - g) / c.upper : NAN; };
      csv << name << "," << n << "," << c.key << "," << fmt(grid[0], 10) << "," << fmt(grid[1], 10) << "," << fmt(grid[2], 10) << ","
          << fmt(shortfall(grid[0]), 4) << "," << fmt(shortfall(grid[1]), 4) << "," << fmt(shortfall(grid[2]), 4) << ","
          << fmt(g6_seconds, 3) << "," << fmt(gs.lower, 10) << "," << fmt(gs.seconds, 3) << "," << fmt(c.lower, 10) << ","
          << fmt(c.upper, 10) << "," << fmt(c.rel_gap, 3) << "," << c.status << "," << c.cells << "," << fmt(c.seconds, 4) << "\n";
      std::cout << "| " << name << " | " << n << " | " << c.key << " | " << fmt(grid[0]) << " | " << fmt(grid[1]) << " | "
                << fmt(grid[2]) << " | " << (std::isfinite(shortfall(grid[2])) ? fmt(100 * shortfall(grid[2]), 3) + " %" : "-")
                << " | " << fmt(gs.lower) << " (" << fmt(gs.seconds, 2) << ") | "
                << (c.status == "unbounded" ? std::string("unbounded") : "[" + fmt(c.lower) + ", " + fmt(c.upper) + "]") << " | "
                << fmt(c.rel_gap, 2) << " | " << c.status << " | " << c.cells << " | " << fmt(c.seconds, 3) << " |\n";
      std::cout.flush();
      // cost against rel_tol, for the 2- and 3-joint problems' alpha_M and alpha_JI
      if (n <= 3 && (k == QuantityKind::AlphaM || k == QuantityKind::AlphaJI)) {
        for (double tol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
          CertifyOptions o2;
          o2.rel_tol = tol;
          o2.time_limit = tl > 0 ? tl : 60.0;
          const QuantityResult r = certifyQuantity(s.bounds, k, o2);
          cost << name << "," << n << "," << r.key << "," << tol << "," << fmt(r.upper, 10) << "," << fmt(r.rel_gap, 3) << ","
               << r.status << "," << r.cells << "," << fmt(r.seconds, 4) << "\n";
        }
      }
    }
  }
  std::cout << "\nwritten: " << out << "/tightness.csv, " << out << "/cost.csv\n";
  return 0;
}
