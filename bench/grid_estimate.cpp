// The paper's method (section VII) as a baseline: evaluate sigma_max(M-bar) and
// sigma_max(J^-1) on an evenly spaced joint-space grid (N points per joint, within the
// limits), keeping the configurations whose tip lies in W. A grid can only under-estimate a
// supremum: the result is HEURISTIC, never a certificate.
//   grid_estimate PROBLEM.yaml N
#include "cstab/domain/workspace.hpp"
#include "cstab/errors.hpp"
#include "cstab/model/algorithms.hpp"
#include "cstab/model/model_problem.hpp"

#include <Eigen/SVD>

#include <chrono>
#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
  using namespace cstab;
  if (argc != 3) {
    std::fprintf(stderr, "usage: grid_estimate PROBLEM.yaml N\n");
    return 2;
  }
  try {
    const Problem p = loadProblem(argv[1]);
    const RobotModel m = loadProblemRobot(p);
    const Workspace w(m, p.workspace.value_or(WorkspaceSpec{}), p.path);
    const int n = m.dof();
    const long N = std::stol(argv[2]);
    const VecX<Interval> lim = w.limitBox();
    long total = 1, inside = 0;
    for (int i = 0; i < n; ++i) total *= N;
    double aM = 0.0, aJI = 0.0;
    Eigen::VectorXd q(n), qM(n), qJ(n);
    const auto t0 = std::chrono::steady_clock::now();
    for (long idx = 0; idx < total; ++idx) {
      long r = idx;
      for (int i = 0; i < n; ++i) {
        const long k = r % N;
        r /= N;
        q(i) = N == 1 ? lim(i).mid() : lim(i).lo() + (lim(i).hi() - lim(i).lo()) * static_cast<double>(k) / (N - 1);
      }
      if (!w.contains(q)) continue;
      ++inside;
      const auto f = forwardKinematics<double>(m, q);
      const double sM = Eigen::JacobiSVD<Eigen::MatrixXd>(massMatrix(m, f)).singularValues()(0);
      const Eigen::VectorXd sJ = Eigen::JacobiSVD<Eigen::MatrixXd>(taskJacobian(m, f)).singularValues();
      const double sJI = sJ(n - 1) > 0 ? 1.0 / sJ(n - 1) : 1e300;
      if (sM > aM) { aM = sM; qM = q; }
      if (sJI > aJI) { aJI = sJI; qJ = q; }
    }
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s: grid %ld^%d = %ld points, %ld in W, %.2f s (heuristic: a grid under-estimates a supremum)\n",
                argv[1], N, n, total, inside, sec);
    if (inside == 0) return 0;
    std::printf("  alpha_M  >= %.6f kg m^2 at theta = [", aM);
    for (int i = 0; i < n; ++i) std::printf("%s%.4f", i ? ", " : "", qM(i));
    std::printf("]\n  alpha_JI >= %.6f at theta = [", aJI);
    for (int i = 0; i < n; ++i) std::printf("%s%.4f", i ? ", " : "", qJ(i));
    std::printf("]\n");
    return 0;
  } catch (const InputError& e) {
    std::cerr << "grid_estimate: error: " << e.what() << "\n";
    return 2;
  }
}
