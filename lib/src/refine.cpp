#include "cstab/bounds/refine.hpp"

#include "cstab/model/algorithms.hpp"
#include "cstab/numeric/dual.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace cstab {

namespace {
using Ipopt::Index;
using Ipopt::Number;

constexpr double kEdgeMargin = 1e-9;  // metres inside each edge of the convex piece
constexpr double kInfBound = 2e19;    // Ipopt's "no bound"

// One linear inequality (b - a) x (p - a) >= margin |b - a| per edge of a counter-clockwise
// convex piece: p on the left of every edge.
struct Edge {
  Eigen::Vector2d a, d;  // start and direction
};

// The tip position's rows that W tests and their gradients in theta, at a point.
struct TipPoint {
  Eigen::Vector3d p;
  Eigen::Matrix<double, 3, Eigen::Dynamic> dp;  // 3 x n
};
TipPoint tipPoint(const RobotModel& m, const Eigen::VectorXd& theta) {
  const int n = static_cast<int>(theta.size());
  VecX<IDual> Q(n);
  for (int i = 0; i < n; ++i) Q(i) = IDual::variable(Interval(theta(i)), i, n);
  const ChainFrames<IDual> F = forwardKinematics<IDual>(m, Q);
  TipPoint t;
  t.dp.resize(3, n);
  for (int r = 0; r < 3; ++r) {
    t.p(r) = F.p_tip(r).v.mid();
    for (int i = 0; i < n; ++i) t.dp(r, i) = F.p_tip(r).deriv(i).mid();
  }
  return t;
}

class WitnessNlp : public Ipopt::TNLP {
 public:
  WitnessNlp(const BoundsProblem& p, QuantityKind k, const Eigen::VectorXd& z0, const Eigen::VectorXd& u0,
             std::vector<Edge> edges)
      : p_(p), k_(k), L_(layoutOf(p, k)), z0_(z0), u0_(u0), edges_(std::move(edges)) {
    N_ = L_.size();
    nG_ = static_cast<int>(u0.size());
    has_height_ = p.workspace->hasHeight();
    m_ = 1 + static_cast<int>(edges_.size()) + (has_height_ ? 1 : 0) + (L_.nv ? 1 : 0);
    D_ = domainBox(p, k);
  }
  Eigen::VectorXd result;  // z at Ipopt's final point (empty if it did not finish)

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = N_ + nG_;
    m = m_;
    nnz_jac_g = m_ * n;
    nnz_h_lag = 0;  // limited-memory Hessian
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (int i = 0; i < N_; ++i) {
      x_l[i] = D_(i).lo();
      x_u[i] = D_(i).hi();
    }
    for (int i = N_; i < n; ++i) {
      x_l[i] = -kInfBound;
      x_u[i] = kInfBound;
    }
    int r = 0;
    g_l[r] = g_u[r] = 1.0;  // u^T u = 1
    ++r;
    for (const Edge& e : edges_) {
      g_l[r] = kEdgeMargin * e.d.norm();
      g_u[r] = kInfBound;
      ++r;
    }
    if (has_height_) {
      g_l[r] = p_.workspace->heightLo();
      g_u[r] = p_.workspace->heightHi();
      ++r;
    }
    if (L_.nv) {
      g_l[r] = -kInfBound;
      g_u[r] = p_.workspace->maxJointSpeed() * p_.workspace->maxJointSpeed();
      ++r;
    }
    return r == m;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (int i = 0; i < N_; ++i) x[i] = z0_(i);
    for (int i = 0; i < nG_; ++i) x[N_ + i] = u0_(i);
    return n == N_ + nG_;
  }
  bool eval_f(Index, const Number* x, bool new_x, Number& f) override {
    if (!update(x, new_x)) return false;
    f = -u_.dot(G_ * u_);
    return std::isfinite(f);
  }
  bool eval_grad_f(Index, const Number* x, bool new_x, Number* g) override {
    if (!update(x, new_x)) return false;
    for (int i = 0; i < N_; ++i) g[i] = -u_.dot(dG_[i] * u_);
    const Eigen::VectorXd Gu = G_ * u_;
    for (int i = 0; i < nG_; ++i) g[N_ + i] = -2.0 * Gu(i);
    return true;
  }
  bool eval_g(Index, const Number* x, bool new_x, Index m, Number* g) override {
    if (!update(x, new_x)) return false;
    int r = 0;
    g[r++] = u_.squaredNorm();
    const Eigen::Vector2d pt(tip_.p(p_.workspace->planeRowU()), tip_.p(p_.workspace->planeRowV()));
    for (const Edge& e : edges_) {
      const Eigen::Vector2d w = pt - e.a;
      g[r++] = e.d.x() * w.y() - e.d.y() * w.x();
    }
    if (has_height_) g[r++] = tip_.p(p_.workspace->heightRow());
    if (L_.nv) g[r++] = z_.segment(L_.n, L_.nv).squaredNorm();
    return r == m;
  }
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {
      for (Index r = 0, e = 0; r < m; ++r)
        for (Index c = 0; c < n; ++c, ++e) {
          iRow[e] = r;
          jCol[e] = c;
        }
      return true;
    }
    if (!update(x, new_x)) return false;
    std::fill(values, values + static_cast<size_t>(m) * n, 0.0);
    auto at = [&](int r, int c) -> Number& { return values[static_cast<size_t>(r) * n + c]; };
    int r = 0;
    for (int i = 0; i < nG_; ++i) at(r, N_ + i) = 2.0 * u_(i);
    ++r;
    const int ru = p_.workspace->planeRowU(), rv = p_.workspace->planeRowV();
    const Eigen::Vector2d pt(tip_.p(ru), tip_.p(rv));
    for (const Edge& e : edges_) {
      // d/dtheta of d_x (p_v - a_y) - d_y (p_u - a_x)
      for (int i = 0; i < L_.n; ++i) at(r, i) = e.d.x() * tip_.dp(rv, i) - e.d.y() * tip_.dp(ru, i);
      ++r;
    }
    if (has_height_) {
      for (int i = 0; i < L_.n; ++i) at(r, i) = tip_.dp(p_.workspace->heightRow(), i);
      ++r;
    }
    if (L_.nv) {
      for (int i = 0; i < L_.nv; ++i) at(r, L_.n + i) = 2.0 * z_(L_.n + i);
      ++r;
    }
    return r == m;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    if (n != N_ + nG_) return;
    result = Eigen::Map<const Eigen::VectorXd>(x, N_);
  }

 private:
  bool update(const Number* x, bool new_x) {
    if (!new_x && valid_) return true;
    z_ = Eigen::Map<const Eigen::VectorXd>(x, N_);
    u_ = Eigen::Map<const Eigen::VectorXd>(x + N_, nG_);
    valid_ = gMatrixAndDerivatives(p_, k_, L_, z_, G_, dG_) && G_.rows() == nG_;
    if (valid_) tip_ = tipPoint(p_.robot(), Eigen::VectorXd(z_.head(L_.n)));
    return valid_;
  }

  const BoundsProblem& p_;
  QuantityKind k_;
  VariableLayout L_;
  Eigen::VectorXd z0_, u0_;
  std::vector<Edge> edges_;
  VecX<Interval> D_;
  int N_ = 0, nG_ = 0, m_ = 0;
  bool has_height_ = false;
  bool valid_ = false;
  Eigen::VectorXd z_, u_;
  Eigen::MatrixXd G_;
  std::vector<Eigen::MatrixXd> dG_;
  TipPoint tip_;
};

// The edges of the convex piece of the polygon that holds the planar point (or, on a shared
// edge, the piece it is deepest in).
std::vector<Edge> pieceEdges(const Workspace& w, const Eigen::Vector2d& pt) {
  std::vector<Edge> best;
  double best_depth = -std::numeric_limits<double>::infinity();
  for (const std::vector<Eigen::Vector2d>& piece : w.convexPieces()) {
    std::vector<Edge> edges;
    double depth = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < piece.size(); ++i) {
      const Eigen::Vector2d a = piece[i], d = piece[(i + 1) % piece.size()] - a;
      const Eigen::Vector2d v = pt - a;
      depth = std::min(depth, (d.x() * v.y() - d.y() * v.x()) / std::max(d.norm(), 1e-300));
      edges.push_back({a, d});
    }
    if (depth > best_depth) {
      best_depth = depth;
      best = edges;
    }
  }
  return best;
}
}  // namespace

bool refineWitness(const BoundsProblem& p, QuantityKind k, Eigen::VectorXd& z, double& v, const RefineOptions& opt) {
  Eigen::MatrixXd G;
  std::vector<Eigen::MatrixXd> dG;
  if (!gMatrixAndDerivatives(p, k, z, G, dG)) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(G);
  if (es.info() != Eigen::Success) return false;
  const Eigen::VectorXd u0 = es.eigenvectors().col(G.rows() - 1);
  std::vector<Edge> edges;
  if (p.workspace->hasPolygon()) {
    const TipPoint t = tipPoint(p.robot(), Eigen::VectorXd(z.head(p.robot().dof())));
    edges = pieceEdges(*p.workspace, Eigen::Vector2d(t.p(p.workspace->planeRowU()), t.p(p.workspace->planeRowV())));
  }
  // Debian's Ipopt solves with sequential MUMPS, whose MPI stubs are not thread-safe
  // ("MPI_PACK_SIZE should not be called" and an abort when two threads are inside it): one
  // Ipopt at a time, from its creation to its destruction (the solver's destructor calls
  // MUMPS too, so the lock is taken before `app` exists and released after it is gone)
  static std::mutex ipopt_mutex;
  std::lock_guard<std::mutex> lock(ipopt_mutex);
  Ipopt::SmartPtr<WitnessNlp> nlp = new WitnessNlp(p, k, z, u0, edges);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("max_iter", opt.max_iter);
  app->Options()->SetNumericValue("max_cpu_time", opt.time_limit);
  app->Options()->SetNumericValue("tol", 1e-10);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-12);
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);  // never step outside the limits
  try {
    if (app->Initialize() != Ipopt::Solve_Succeeded) return false;
    app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  } catch (...) {
    return false;  // Ipopt's own failures: the witness stays as it was
  }
  if (nlp->result.size() != z.size()) return false;
  Eigen::VectorXd zr = nlp->result;
  const VecX<Interval> D = domainBox(p, k);
  for (int i = 0; i < zr.size(); ++i) zr(i) = std::min(std::max(zr(i), D(i).lo()), D(i).hi());
  if (!inDomain(p, k, zr)) return false;
  const double vr = quantityAt(p, k, zr);
  if (!std::isfinite(vr) || !(vr > v)) return false;
  z = zr;
  v = vr;
  return true;
}

}  // namespace cstab
