// Cost and tightness of one box enclosure (upperOverBox) against the box's width: for random
// points z of a problem's domain W x V x Pi and boxes [z - h, z + h] (clipped to the domain), the
// number of finite bounds, the geometric mean of upper / value(z) - 1 (which includes the true
// variation over the box, so it overstates the looseness) and the time per box. A driver, not
// a Google Benchmark: one enclosure costs milliseconds, and the same boxes are used for every h.
//   enclosure_cost PROBLEM.yaml QUANTITY [BOXES]
#include "cstab/bounds/certify_report.hpp"
#include "cstab/io/problem.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

using namespace cstab;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s PROBLEM.yaml QUANTITY [BOXES]\n", argv[0]);
    return 2;
  }
  try {
    const Problem p = loadProblem(argv[1]);
    const CertificationSetup s = makeCertificationSetup(p);
    const std::string key = argv[2];
    const std::vector<QuantityKind>& kinds = certifiedKinds();
    const QuantityKind* kp = nullptr;
    for (const QuantityKind& k : kinds)
      if (quantityKey(k) == key) kp = &k;
    if (!kp) {
      std::string keys;
      for (const QuantityKind& k : kinds) keys += (keys.empty() ? "" : ", ") + quantityKey(k);
      std::fprintf(stderr, "%s: unknown quantity '%s'; expected one of %s\n", argv[0], key.c_str(), keys.c_str());
      return 2;
    }
    const QuantityKind k = *kp;
    const long boxes = argc > 3 ? std::atol(argv[3]) : 100;
    if (boxes < 1) {
      std::fprintf(stderr, "%s: BOXES must be a positive integer\n", argv[0]);
      return 2;
    }
    const VecX<Interval> dom = domainBox(s.bounds, k);
    const int N = static_cast<int>(dom.size());
    std::mt19937 rng(1);
    std::vector<Eigen::VectorXd> pts;
    for (long t = 0; static_cast<long>(pts.size()) < boxes && t < 100000000L; ++t) {
      Eigen::VectorXd z(N);
      for (int i = 0; i < N; ++i) z(i) = std::uniform_real_distribution<double>(dom(i).lo(), dom(i).hi())(rng);
      if (inDomain(s.bounds, k, z)) pts.push_back(z);
    }
    if (pts.empty()) {
      std::fprintf(stderr, "%s: no point of the domain found\n", argv[0]);
      return 1;
    }
    std::printf("| %s %s | finite | excess (geo-mean) | ms per box |\n|---|---|---|---|\n", argv[1], key.c_str());
    for (double h : {0.2, 0.05, 0.0125, 0.003}) {
      double sumlog = 0.0;
      int finite = 0;
      const auto t0 = std::chrono::steady_clock::now();
      for (const Eigen::VectorXd& z : pts) {
        VecX<Interval> b(N);
        for (int i = 0; i < N; ++i) b(i) = Interval(std::max(dom(i).lo(), z(i) - h), std::min(dom(i).hi(), z(i) + h));
        const double u = upperOverBox(s.bounds, k, b);
        const double v = quantityAt(s.bounds, k, z);
        if (std::isfinite(u) && v > 0.0) {
          ++finite;
          sumlog += std::log(u / v);
        }
      }
      const double ms = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() * 1e3 / pts.size();
      if (finite)
        std::printf("| h = %g | %d / %zu | %.4g | %.3f |\n", h, finite, pts.size(), std::exp(sumlog / finite) - 1.0, ms);
      else
        std::printf("| h = %g | 0 / %zu | none | %.3f |\n", h, pts.size(), ms);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
