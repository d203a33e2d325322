#include "cstab/bounds/search.hpp"

#include "cstab/bounds/refine.hpp"

#include "cstab/model/algorithms.hpp"

#include <nlopt.hpp>

#include <chrono>
#include <cmath>
#include <limits>

namespace cstab {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Objective {
  const BoundsProblem* p;
  QuantityKind k;
  const VariableLayout* L;  // computed once: layoutOf runs the model's exact invariance checks
  double best = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd arg;
  long evals = 0;
  double operator()(const std::vector<double>& x) {
    ++evals;
    const Eigen::VectorXd z = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
    if (!inDomain(*p, *L, z)) return -1e30;  // outside W x V x Pi
    const double v = quantityAt(*p, k, *L, z);
    if (!std::isfinite(v)) return 1e30;     // floating-point singular: the certifier decides
    if (v > best) {
      best = v;
      arg = z;
    }
    return v;
  }
};
double callback(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  return (*static_cast<Objective*>(data))(x);
}
}  // namespace

QuantityResult globalSearch(const BoundsProblem& p, QuantityKind k, const SearchOptions& opt) {
  const auto t0 = Clock::now();
  const VariableLayout L = layoutOf(p, k);
  const VecX<Interval> D = domainBox(p, k);
  const unsigned N = static_cast<unsigned>(L.size());
  std::vector<double> lo(N), hi(N);
  for (unsigned i = 0; i < N; ++i) {
    lo[i] = D(i).lo();
    hi[i] = D(i).hi();
  }
  Objective obj;
  obj.p = &p;
  obj.k = k;
  obj.L = &L;
  auto local = [&](std::vector<double> x, double seconds) {
    if (seconds <= 0.0) return;
    nlopt::opt o(nlopt::LN_SBPLX, N);
    o.set_lower_bounds(lo);
    o.set_upper_bounds(hi);
    o.set_max_objective(callback, &obj);
    o.set_xtol_rel(1e-12);
    o.set_maxtime(seconds);
    o.set_maxeval(opt.local_evals_per_dim * static_cast<int>(N));
    double f = 0.0;
    try {
      o.optimize(x, f);
    } catch (const std::exception&) {
      // NLopt's roundoff-limited and similar stops: the best point seen is kept in obj
    }
  };
  // 1. local refinement from the workspace's seeds (speeds and parameters at the centre)
  const std::vector<Eigen::VectorXd> seeds = p.workspace->seeds(opt.seeds);
  for (const Eigen::VectorXd& s : seeds) {
    std::vector<double> x(N);
    for (unsigned i = 0; i < N; ++i) x[i] = D(i).mid();
    for (int i = 0; i < L.n; ++i) x[i] = s(i);
    obj(x);
    local(x, 0.3 * opt.time_limit / static_cast<double>(seeds.size()));
  }
  // 2. global: DIRECT-L over the box
  {
    nlopt::opt g(nlopt::GN_DIRECT_L, N);
    g.set_lower_bounds(lo);
    g.set_upper_bounds(hi);
    g.set_max_objective(callback, &obj);
    g.set_maxtime(std::max(1e-3, 0.5 * opt.time_limit));
    g.set_maxeval(opt.global_evals_per_dim * static_cast<int>(N));
    std::vector<double> x(N);
    for (unsigned i = 0; i < N; ++i) x[i] = D(i).mid();
    double f = 0.0;
    try {
      g.optimize(x, f);
    } catch (const std::exception&) {
    }
  }
  // 3. local refinement from the best point
  if (obj.arg.size()) {
    std::vector<double> x(obj.arg.data(), obj.arg.data() + obj.arg.size());
    local(x, std::max(0.0, opt.time_limit - since(t0)));
  }
  // 4. Ipopt on the smooth formulation from the best point, with the workspace's constraints
  if (obj.arg.size()) {
    RefineOptions ro;
    ro.time_limit = std::max(0.05, std::min(1.0, opt.time_limit - since(t0)));
    refineWitness(p, k, obj.arg, obj.best, ro);  // keeps the point unless Ipopt found a better one in the domain
  }
  QuantityResult r;
  r.key = quantityKey(k);
  r.status = "heuristic";
  r.lower = obj.best;
  r.upper = std::numeric_limits<double>::infinity();
  r.cells = obj.evals;
  if (obj.arg.size()) {
    r.witness_theta = obj.arg.head(L.n);
    r.witness_theta_dot = obj.arg.segment(L.n, L.nv);
    r.witness_params = obj.arg.tail(L.np);
    const auto f = forwardKinematics<double>(p.robot(), Eigen::VectorXd(r.witness_theta));
    std::vector<double> x;
    for (int row : p.robot().task_rows)
      if (row < 3) x.push_back(f.p_tip(row));
    r.witness_x = Eigen::Map<Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  }
  r.note = "global search (NLopt DIRECT-L + SBPLX, then Ipopt): a witness, not a certificate";
  r.seconds = since(t0);
  return r;
}

}  // namespace cstab
