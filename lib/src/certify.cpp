#include "cstab/bounds/certify.hpp"

#include "cstab/bounds/refine.hpp"
#include "cstab/bounds/search.hpp"

#include "cstab/errors.hpp"
#include "cstab/model/algorithms.hpp"
#include "cstab/numeric/affine.hpp"
#include "cstab/numeric/dual.hpp"
#include "cstab/numeric/linalg_bounds.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <type_traits>
#include <atomic>
#include <optional>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <mutex>
#include <queue>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace cstab {

namespace {
std::atomic<double> g_enclosure_shrink{0.0};
}  // namespace
void testing::setEnclosureShrink(double shrink) { g_enclosure_shrink = shrink; }

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::vector<int> translationalRows(const RobotModel& m) {
  std::vector<int> r;
  for (int row : m.task_rows)
    if (row < 3) r.push_back(row);
  return r;
}

// Each quantity is phi(lambda_max(G(z))) for a symmetric G and a monotone phi:
enum class Phi {
  Identity,    // alpha_M = lambda_max(M)
  InvNeg,      // alpha_M2 = 1 / lambda_min(M) = 1 / -lambda_max(-M)
  Sqrt,        // alpha_J, beta_Kin, alpha_M1, alpha_dC: sqrt of lambda_max of a Gram matrix
  InvSqrtNeg,  // alpha_JI = 1 / sqrt(lambda_min(J^T J))
};
Phi phiOf(QuantityKind k) {
  switch (k) {
    case QuantityKind::AlphaM: return Phi::Identity;
    case QuantityKind::AlphaM2: return Phi::InvNeg;
    case QuantityKind::AlphaJI: return Phi::InvSqrtNeg;
    default: return Phi::Sqrt;
  }
}
// phi applied to an upper bound of lambda_max(G): an upper bound of the quantity.
double phiUpper(Phi f, double lam) {
  switch (f) {
    case Phi::Identity: return lam;
    case Phi::Sqrt: return rnd::sqrt_up(std::max(0.0, lam));
    case Phi::InvNeg: return -lam > 0.0 ? rnd::div_up(1.0, -lam) : kInf;
    case Phi::InvSqrtNeg: {
      const double s = rnd::sqrt_down(-lam);
      return s > 0.0 ? rnd::div_up(1.0, s) : kInf;
    }
  }
  return kInf;
}
double phiValue(Phi f, double lam) {
  switch (f) {
    case Phi::Identity: return lam;
    case Phi::Sqrt: return std::sqrt(std::max(0.0, lam));
    case Phi::InvNeg: return -lam > 0.0 ? 1.0 / -lam : kInf;
    case Phi::InvSqrtNeg: return -lam > 0.0 ? 1.0 / std::sqrt(-lam) : kInf;
  }
  return kInf;
}

bool isZero(const Interval& t) { return t.lo() == 0.0 && t.hi() == 0.0; }

// Two enclosures of one value (a mean-value form and the natural one): their intersection
// encloses it too. They are disjoint only through a bug elsewhere; then their hull, and the
// branch-and-bound's self-check will tell.
Interval meet(const Interval& a, const Interval& b) {
  const double lo = std::max(a.lo(), b.lo()), hi = std::min(a.hi(), b.hi());
  return lo <= hi ? Interval(lo, hi) : hull(a, b);
}
// the smaller of two upper bounds, ignoring one that is NaN
double tighter(double a, double b) { return std::isnan(a) ? b : std::isnan(b) ? a : std::min(a, b); }

inline double square(double x) { return x * x; }
inline Interval square(const Interval& x) { return sqr(x); }  // non-negative, tighter than x * x
inline IDual square(const IDual& x) { return sqr(x); }
inline IAffine square(const IAffine& x) { return sqr(x); }

template <class S> MatX<S> gram(const MatX<S>& A) {  // A^T A
  MatX<S> G(A.cols(), A.cols());
  for (Eigen::Index i = 0; i < A.cols(); ++i)
    for (Eigen::Index j = 0; j <= i; ++j) {
      S s = i == j ? square(A(0, i)) : A(0, i) * A(0, j);
      for (Eigen::Index r = 1; r < A.rows(); ++r) s = s + (i == j ? square(A(r, i)) : A(r, i) * A(r, j));
      G(i, j) = s;
      G(j, i) = s;
    }
  return G;
}

inline double midOf(double x) { return x; }
inline double midOf(const Interval& x) { return x.mid(); }
inline double midOf(const IDual& x) { return x.v.mid(); }

// A^-1 B for a symmetric positive definite A by Gaussian elimination without pivoting (the
// pivots of an SPD matrix are positive); in interval arithmetic a pivot that contains 0
// throws std::domain_error, which the caller turns into "no bound from this box".
template <class S> MatX<S> solveSpd(MatX<S> A, MatX<S> B) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index c = 0; c < n; ++c) {
    for (Eigen::Index r = c + 1; r < n; ++r) {
      const S f = A(r, c) / A(c, c);
      for (Eigen::Index j = c; j < n; ++j) A(r, j) = A(r, j) - f * A(c, j);
      for (Eigen::Index j = 0; j < B.cols(); ++j) B(r, j) = B(r, j) - f * B(c, j);
    }
  }
  for (Eigen::Index c = n - 1; c >= 0; --c) {
    for (Eigen::Index j = 0; j < B.cols(); ++j) {
      S s = B(c, j);
      for (Eigen::Index k = c + 1; k < n; ++k) s = s - A(c, k) * B(k, j);
      B(c, j) = s / A(c, c);
    }
  }
  return B;
}

// Does the quantity stay the same when joint 1 moves? M(theta) never depends on theta_1 (a
// rotation or translation of the whole chain). J^T J does not when joint 1 is prismatic, or
// when it is revolute and rotating about its axis maps the selected task rows to themselves:
// within the translational and within the rotational rows, a selection of one coordinate
// needs the axis along it, a selection of two needs the axis along the third, and all three or
// none always do. The axis is checked exactly (interval arithmetic, zero components must be
// exact zeros), so that dropping theta_1 stays rigorous. Used to remove theta_1 from the
// enclosures, where it only costs width.
bool firstJointInvariant(const RobotModel& m, QuantityKind k) {
  if (m.dof() == 0) return false;
  if (k == QuantityKind::AlphaM || k == QuantityKind::AlphaM1 || k == QuantityKind::AlphaM2) return true;
  const bool bias = k == QuantityKind::AlphaDC;
  if (k != QuantityKind::AlphaJ && k != QuantityKind::AlphaJI && !bias) return false;
  const ChainJoint& j = m.joints[0];
  if (j.kind != JointKind::Revolute) return true;  // a translation of the whole chain changes neither
  Interval z0[3];  // the first axis in the base frame
  for (int r = 0; r < 3; ++r) {
    z0[r] = Interval(0.0);
    for (int c = 0; c < 3; ++c) z0[r] += Interval(j.R_origin(r, c)) * Interval(j.axis(c));
  }
  auto zero = [&](int r) { return z0[r].lo() == 0.0 && z0[r].hi() == 0.0; };
  if (bias) {
    // C-bar - C_pi: the Coriolis and centrifugal terms do not depend on a rotation of the whole
    // chain about the first axis, and gravity's torques do not either when gravity lies along
    // that axis (checked exactly: axis x g has every component exactly 0)
    const Eigen::Vector3d& g = m.gravity;
    for (int r = 0; r < 3; ++r) {
      const int a = (r + 1) % 3, b = (r + 2) % 3;
      const Interval c = z0[a] * Interval(g(b)) - z0[b] * Interval(g(a));
      if (!(c.lo() == 0.0 && c.hi() == 0.0)) return false;
    }
    return true;
  }
  for (int block = 0; block < 2; ++block) {
    bool sel[3] = {false, false, false};
    int count = 0;
    for (int row : m.task_rows)
      if (row / 3 == block) {
        sel[row % 3] = true;
        ++count;
      }
    if (count == 0 || count == 3) continue;
    int along = -1;  // the coordinate the axis must be parallel to
    for (int r = 0; r < 3; ++r)
      if (sel[r] == (count == 1)) along = r;
    for (int r = 0; r < 3; ++r)
      if (r != along && !zero(r)) return false;
  }
  return true;
}


// M and C do not depend on the point about which the spatial quantities are taken (every body
// position shifted by the same constant vector o gives the same joint-space M and C in exact
// arithmetic). In interval arithmetic the choice matters a lot: lever arms from the base
// origin multiply the angle uncertainty, and products like m [p]x^2 cancel. So positions are
// taken relative to the joint origin (at the box centre, a plain double: any o is valid)
// that is nearest, mass-weighted, to the bodies' centres of mass.
template <class S> void shiftToMassCentreJoint(const RobotModel& m, ChainFrames<S>& F) {
  const int n = m.dof();
  if (n < 2) return;
  std::vector<Eigen::Vector3d> p(n), c(n);
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix3d R;
    for (int a = 0; a < 3; ++a) {
      p[i](a) = midOf(F.p[i](a));
      for (int b = 0; b < 3; ++b) R(a, b) = midOf(F.R[i](a, b));
    }
    c[i] = p[i] + R * m.joints[i].body.com;
  }
  int best = 0;
  double bestv = std::numeric_limits<double>::infinity();
  for (int j = 0; j < n; ++j) {
    double v = 0.0;
    for (int i = 0; i < n; ++i) v += m.joints[i].body.mass * (c[i] - p[j]).squaredNorm();
    if (v < bestv) {
      bestv = v;
      best = j;
    }
  }
  const Eigen::Vector3d o = p[best];
  for (auto& pi : F.p)
    for (int a = 0; a < 3; ++a) pi(a) = pi(a) - S(o(a));
  for (int a = 0; a < 3; ++a) F.p_tip(a) = F.p_tip(a) - S(o(a));
}

// Does the quantity stay the same when the last joint moves? The tip position and the task
// Jacobian do not when the last joint is revolute and the tip lies on its axis (then neither
// p_tip nor any joint axis moves with it): checked exactly, as above. M-bar and M_pi, and so
// C-bar - C_pi, do not when the last body is symmetric about that axis, nominally and for every
// pi (UncertainModel::bodySymmetricAboutAxis: the PUMA's flange with its payload on the axis),
// whatever the tip does; C-bar - C_pi also where only what pi changes in that body is symmetric
// (the Panda's payload on its flange's axis).
bool lastJointInvariant(const BoundsProblem& p, QuantityKind k) {
  const RobotModel& m = p.robot();
  if (m.dof() < 2) return false;
  if (k == QuantityKind::AlphaDC && p.uncertain())
    // C-bar - C_pi is C of the difference bodies (C is linear in the body parameters), so only
    // the last body's difference must be symmetric: the Panda's payload on its flange's axis,
    // whatever the link itself is like. C(theta, theta_dot) of a symmetric last body does not
    // depend on theta_n: it comes from M (Lagrange: dM/dt theta_dot - d(theta_dot^T M
    // theta_dot / 2)/dtheta) and from the potential, whose last centre of mass lies on the
    // axis; only theta_dot_n stays. Friction does not depend on theta.
    return p.uncertainty->bodySymmetricAboutAxis(m, m.dof() - 1, true);
  if (k == QuantityKind::AlphaM || k == QuantityKind::AlphaM1 || k == QuantityKind::AlphaM2 || k == QuantityKind::AlphaDC) {
    const UncertainModel none;  // the nominal body
    const bool nominal = none.bodySymmetricAboutAxis(m, m.dof() - 1);
    if (k == QuantityKind::AlphaM || !p.uncertain() || !nominal) return nominal;
    // M1 compares M-bar with M_pi, M_pi^-1 (M-bar - M_pi): both bodies must be symmetric.
    return p.uncertainty->bodySymmetricAboutAxis(m, m.dof() - 1);
  }
  if (k != QuantityKind::AlphaJ && k != QuantityKind::AlphaJI && k != QuantityKind::BetaKin) return false;
  const ChainJoint& j = m.joints[m.dof() - 1];
  if (j.kind != JointKind::Revolute) return false;
  const Eigen::Vector3d& a = j.axis;
  const Eigen::Vector3d& t = m.p_tip;  // the tip in the last body's frame
  // a x t == 0 exactly: every product pair must agree to the bit, with no rounding
  for (int r = 0; r < 3; ++r) {
    const Interval c = Interval(a((r + 1) % 3)) * Interval(t((r + 2) % 3)) - Interval(a((r + 2) % 3)) * Interval(t((r + 1) % 3));
    if (!(c.lo() == 0.0 && c.hi() == 0.0)) return false;
  }
  return true;
}

// An upper bound of x_u^2 + x_v^2 over the polygon (either term optional; rounded upwards): its
// farthest vertex from the origin, a convex function's maximum over a convex polygon.
double polygonNorm2Upper(const std::vector<Eigen::Vector2d>& P, bool u = true, bool v = true) {
  Interval r(0.0);
  for (const Eigen::Vector2d& c : P) {
    Interval s(0.0);
    if (u) s += sqr(Interval(c(0)));
    if (v) s += sqr(Interval(c(1)));
    r = hull(r, s);
  }
  return r.hi();
}

// Which joints move the tip's position (and so can change whether a configuration is in W).
// Joint j does not when it is revolute and the tip, fixed in body j's frame because no later
// joint moves it, lies on joint j's axis: checked exactly in interval arithmetic from the
// tip's position in the last body's frame back towards the base (a wrist whose axes meet at
// the tip: the PUMA's three last joints). Anything not proved exact counts as moving the tip.
}  // namespace

std::vector<bool> jointsMovingTip(const RobotModel& m) {
  const int n = m.dof();
  std::vector<bool> moves(n, true);
  Vec3<Interval> t = detail::cast3<Interval>(m.p_tip);  // the tip in body j's frame
  for (int j = n - 1; j >= 0; --j) {
    const ChainJoint& jt = m.joints[j];
    if (jt.kind != JointKind::Revolute) break;
    bool on_axis = true;
    for (int r = 0; r < 3 && on_axis; ++r) {
      const Interval c = Interval(jt.axis((r + 1) % 3)) * t((r + 2) % 3) - Interval(jt.axis((r + 2) % 3)) * t((r + 1) % 3);
      on_axis = c.lo() == 0.0 && c.hi() == 0.0;
    }
    if (!on_axis) break;
    moves[j] = false;
    t = Vec3<Interval>(detail::mul(detail::cast3<Interval>(jt.R_origin), t) + detail::cast3<Interval>(jt.p_origin));
  }
  return moves;
}

namespace {
// invariantConstraints in joint 1's frame (InvariantConstraints::in_joint_frame), for a revolute
// joint 1 whose axis is a unit coordinate axis k of its frame (exactly) and a W bounded in
// height. The tip there is y = R0^-1 (x - p0), with R0 and p0 the joint's origin. R0^-1 is
// enclosed from C = R0^T: with E = I - C R0, R0^-1 = (I - E)^-1 C, whose entries differ from
// C's by at most |E| |C| / (1 - |E|) (infinity norms). y_k and y_u^2 + y_v^2 (u, v the other
// two) do not depend on theta_1. y is affine in x, so y_k's range over W's prism (the polygon's
// vertices times the height range's ends) is the hull over its vertices, and so is the upper
// end of y_u^2 + y_v^2, which is convex in x; its lower end is mig(y_u)^2 + mig(y_v)^2.
InvariantConstraints inJointFrame(const Workspace& w, const ChainJoint& j) {
  InvariantConstraints c;
  const std::vector<Eigen::Vector2d>& P = w.polygon();
  if (!w.hasHeight() || P.size() < 3) return c;
  int k = -1;
  for (int r = 0; r < 3; ++r) {
    if (j.axis(r) == 0.0) continue;
    if (k >= 0 || std::fabs(j.axis(r)) != 1.0) return c;
    k = r;
  }
  if (k < 0) return c;
  Eigen::Matrix<Interval, 3, 3> Rinv;
  double nE = 0.0, nC = 0.0;
  for (int r = 0; r < 3; ++r) {
    double rowE = 0.0, rowC = 0.0;
    for (int s = 0; s < 3; ++s) {
      Interval e(r == s ? 1.0 : 0.0);
      for (int t = 0; t < 3; ++t) e -= Interval(j.R_origin(t, r)) * Interval(j.R_origin(t, s));  // (C R0)_rs
      rowE = (Interval(rowE) + Interval(e.mag())).hi();
      rowC = (Interval(rowC) + Interval(std::fabs(j.R_origin(s, r)))).hi();
    }
    nE = std::max(nE, rowE);
    nC = std::max(nC, rowC);
  }
  if (!(nE < 0.5)) return c;  // not a rotation
  const double rho = (Interval(nE) * Interval(nC) / (Interval(1.0) - Interval(nE))).hi();
  for (int r = 0; r < 3; ++r)
    for (int s = 0; s < 3; ++s) Rinv(r, s) = Interval(j.R_origin(s, r)) + Interval(-rho, rho);
  c.in_joint_frame = true;
  c.to_joint = Rinv;
  c.origin = j.p_origin;
  c.z = k;
  c.u = (k + 1) % 3;
  c.v = (k + 2) % 3;
  bool first = true;
  Interval axial, radial, yu, yv;
  for (const Eigen::Vector2d& q : P)
    for (double h : {w.heightLo(), w.heightHi()}) {
      Vec3<Interval> x;
      x(w.planeRowU()) = Interval(q(0));
      x(w.planeRowV()) = Interval(q(1));
      x(w.heightRow()) = Interval(h);
      const Vec3<Interval> y = invariantFrame(c, x);
      const Interval r2 = sqr(y(c.u)) + sqr(y(c.v));
      axial = first ? y(k) : hull(axial, y(k));
      radial = first ? r2 : hull(radial, r2);
      yu = first ? y(c.u) : hull(yu, y(c.u));
      yv = first ? y(c.v) : hull(yv, y(c.v));
      first = false;
    }
  c.height = true;
  c.z_lo = axial.lo();
  c.z_hi = axial.hi();
  c.radial = true;
  c.rho2_max = radial.hi();
  c.rho2_min = std::max(0.0, (sqr(Interval(yu.mig())) + sqr(Interval(yv.mig()))).lo());
  return c;
}

// the tip in the constraints' frame (invariantFrame), for the interval duals of the contraction too
template <class S> Vec3<S> toInvariantFrame(const InvariantConstraints& ic, const Vec3<S>& x) {
  if (!ic.in_joint_frame) return x;
  Vec3<S> y;
  for (int r = 0; r < 3; ++r) {
    y(r) = S(ic.to_joint(r, 0)) * (x(0) - S(Interval(ic.origin(0))));
    for (int s = 1; s < 3; ++s) y(r) = y(r) + S(ic.to_joint(r, s)) * (x(s) - S(Interval(ic.origin(s))));
  }
  return y;
}
}  // namespace

Vec3<Interval> invariantFrame(const InvariantConstraints& ic, const Vec3<Interval>& x) { return toInvariantFrame(ic, x); }

InvariantConstraints invariantConstraints(const BoundsProblem& p) {
  InvariantConstraints c;
  const Workspace& w = *p.workspace;
  const RobotModel& m = p.robot();
  if (m.dof() == 0 || m.joints[0].kind != JointKind::Revolute) return c;
  c.u = w.planeRowU();
  c.v = w.planeRowV();
  c.z = w.heightRow();
  const ChainJoint& j = m.joints[0];
  Interval a[3];  // the first axis in the base frame
  for (int r = 0; r < 3; ++r) {
    a[r] = Interval(0.0);
    for (int k = 0; k < 3; ++k) a[r] += Interval(j.R_origin(r, k)) * Interval(j.axis(k));
  }
  auto zero = [](const Interval& x) { return x.lo() == 0.0 && x.hi() == 0.0; };
  if (!(zero(a[c.u]) && zero(a[c.v]))) return inJointFrame(w, j);  // not the height axis
  if (j.p_origin(c.u) != 0.0 || j.p_origin(c.v) != 0.0) return inJointFrame(w, j);  // off the origin
  if (w.hasHeight()) {
    c.height = true;
    c.z_lo = w.heightLo();
    c.z_hi = w.heightHi();
  }
  const std::vector<Eigen::Vector2d>& P = w.polygon();
  if (P.size() >= 3) {
    c.radial = true;
    double lo = kInf;
    for (size_t i = 0; i < P.size(); ++i) {
      const Eigen::Vector2d& A = P[i];
      const Eigen::Vector2d& B = P[(i + 1) % P.size()];
      const Interval ax(A(0)), ay(A(1)), dx = Interval(B(0)) - ax, dy = Interval(B(1)) - ay;
      const Interval a2 = sqr(ax) + sqr(ay), b2 = sqr(Interval(B(0))) + sqr(Interval(B(1)));
      // a lower bound of the squared distance from the axis to edge AB: to its nearer end where
      // the foot of the perpendicular is proved off the edge, else to its line
      const Interval ad = ax * dx + ay * dy, bd = Interval(B(0)) * dx + Interval(B(1)) * dy;
      double e;
      if (ad.lo() >= 0.0) e = a2.lo();
      else if (bd.hi() <= 0.0) e = b2.lo();
      else e = (sqr(ax * dy - ay * dx) / (sqr(dx) + sqr(dy))).lo();
      lo = std::min(lo, e);
    }
    c.rho2_max = polygonNorm2Upper(P);
    c.rho2_min = w.containsTaskPoint(0.0, 0.0) ? 0.0 : std::max(0.0, lo);
  }
  return c;
}

namespace {

// M(theta) with column j computed in the frame of body j ("local frames"). M_ij is a scalar,
// so any frame gives the same value in exact arithmetic; in interval arithmetic the base frame
// makes every rotation carry the uncertainty of all joints before it and every lever arm the
// distance from the base, while in body j's frame column j only involves the joints between i
// and n, with short lever arms. This is what makes the enclosures of M tight enough for the
// 3- to 7-joint arms. The composite of bodies k >= j is carried inwards joint by joint, and the
// axes of joints i < j into body j's frame one step per column.
// The sums take few operations (these CRBAs were most of alpha_M's time on the Panda, and
// IDual's products in the 6 x 6 form used before for the other quantities a quarter of the
// PUMA's alpha_M1): the same quantities in the same frames, by identities exact in real
// arithmetic:
// - a body moved by (R, p) (transformParams): with h = R h_0 and [a]x [b]x = b a^T - (a . b) 1,
//     I_O' = R I_O R^T + m (|p|^2 1 - p p^T) + 2 (p . h) 1 - (h p^T + p h^T),
//   its symmetric half only, the diagonal without the cancelling squares (u, v the other axes):
//     I_O'_aa = (R I_O R^T)_aa + m (p_u^2 + p_v^2) + 2 (p_u h_u + p_v h_v);
// - the axes of joints i < j in body j's frame from those in body j-1's, one step per column
//   (z <- R_j^T z, o <- R_j^T (o - p_j)) instead of the product of the steps for every column;
// - F = I^c_j S_j = [I_O w + h x v; m v - h x w] for S_j = [w; v], without the 6x6 matrix.
template <class S> BodyParams<S> movedBody(const BodyParams<S>& b, const Mat3<S>& R, const Vec3<S>& p) {
  BodyParams<S> r;
  r.m = b.m;
  const Vec3<S> h = detail::mul(R, b.h);
  r.h = p * b.m + h;
  const Mat3<S> T = detail::mul(R, b.I_O);
  for (int a = 0; a < 3; ++a) {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    r.I_O(a, a) = T(a, 0) * R(a, 0) + T(a, 1) * R(a, 1) + T(a, 2) * R(a, 2) + b.m * (square(p(u)) + square(p(v))) +
                  S(2.0) * (p(u) * h(u) + p(v) * h(v));
    for (int c = a + 1; c < 3; ++c) {
      r.I_O(a, c) = T(a, 0) * R(c, 0) + T(a, 1) * R(c, 1) + T(a, 2) * R(c, 2) - b.m * (p(a) * p(c)) - (h(a) * p(c) + p(a) * h(c));
      r.I_O(c, a) = r.I_O(a, c);
    }
  }
  return r;
}
template <class S> Vec3<S> transposeTimes(const Mat3<S>& R, const Vec3<S>& x) {  // R^T x
  Vec3<S> y;
  for (int a = 0; a < 3; ++a) y(a) = R(0, a) * x(0) + R(1, a) * x(1) + R(2, a) * x(2);
  return y;
}
template <class S>
MatX<S> massMatrixLocal(const RobotModel& m, const std::vector<RelFrame<S>>& step, const std::vector<BodyParams<S>>& bodies) {
  const int n = m.dof();
  std::vector<BodyParams<S>> comp(static_cast<size_t>(n));  // bodies j..n-1 in body j's frame
  comp[n - 1] = bodies[n - 1];
  for (int k = n - 2; k >= 0; --k) comp[k] = addParams(bodies[k], movedBody(comp[k + 1], step[k + 1].R, step[k + 1].p));
  std::vector<Vec3<S>> z(static_cast<size_t>(n)), o(static_cast<size_t>(n));  // joints i <= j in body j's frame
  MatX<S> M(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < j; ++i) {
      z[i] = transposeTimes(step[j].R, z[i]);
      o[i] = transposeTimes(step[j].R, Vec3<S>(o[i] - step[j].p));
    }
    z[j] = detail::cast3<S>(m.joints[j].axis);
    o[j] = detail::cast3<S>(Eigen::Vector3d(Eigen::Vector3d::Zero()));
    const Vec6<S> Sj = detail::motionVector(m.joints[j].kind, z[j], o[j]);
    const Vec3<S> w = Sj.template head<3>(), v = Sj.template tail<3>();
    const BodyParams<S>& c = comp[j];
    Vec6<S> F;
    F.template head<3>() = detail::mul(c.I_O, w) + detail::cross(c.h, v);
    F.template tail<3>() = v * c.m - detail::cross(c.h, w);
    M(j, j) = detail::dot6(Sj, F);
    for (int i = j - 1; i >= 0; --i) {
      M(i, j) = detail::dot6(detail::motionVector(m.joints[i].kind, z[i], o[i]), F);
      M(j, i) = M(i, j);
    }
  }
  return M;
}

template <class S>
MatX<S> massMatrixLocal(const RobotModel& m, const VecX<S>& q, const std::vector<BodyParams<S>>& bodies) {
  return massMatrixLocal(m, jointSteps(m, q, 1), bodies);  // M never needs body 0 in the base
}

// The task Jacobian with both row blocks [v; w] expressed in the frame of body k instead of the
// base frame: a rotation R of both blocks, so J^T J is the same matrix in exact arithmetic
// whenever the task rows take each block whole or not at all (localJacobianFrame). As for M,
// the base frame makes every axis carry the uncertainty of all joints before it; in body k's
// frame the axes of joints i > k carry joints k+1..i and those of joints i < k joints i+1..k.
// Which k is best was measured with a development probe (not in the repo) on the PUMA's and
// the Panda's boxes of half-width 0.05: the excess of alpha_J's enclosure over the centre's
// value was 0.014 and 0.023 in body 2's frame, 0.048 and 0.060 in the base frame, and worse in
// the frames nearer the tip. So: the middle of the chain, rounded towards the base.
int middleBody(const RobotModel& m) { return m.dof() < 4 ? m.dof() / 2 : (m.dof() - 1) / 2; }
int localJacobianFrame(const RobotModel& m) {
  bool whole[2] = {true, true};
  for (int block = 0; block < 2; ++block) {
    int count = 0;
    for (int row : m.task_rows) count += row / 3 == block;
    whole[block] = count == 0 || count == 3;
  }
  if (!whole[0] || !whole[1] || m.dof() < 2) return -1;  // a rotation would mix selected and dropped rows
  return middleBody(m);
}
template <class S> MatX<S> taskJacobianLocal(const RobotModel& m, const VecX<S>& q, int k) {
  const int n = m.dof();
  const std::vector<RelFrame<S>> step = jointSteps(m, q, 1);
  const Mat3<S> I3 = detail::cast3<S>(Eigen::Matrix3d(Eigen::Matrix3d::Identity()));
  const Vec3<S> zero = detail::cast3<S>(Eigen::Vector3d(Eigen::Vector3d::Zero()));
  std::vector<Vec3<S>> z(n), o(n);  // joint axes and origins in body k's frame
  axesInFrame(m, step, k, z, o);  // joints i <= k
  Mat3<S> R = I3;  // body j in body k's coordinates, j > k
  Vec3<S> p = zero;
  for (int j = k + 1; j < n; ++j) {
    p = p + detail::mul(R, step[j].p);
    R = detail::mul(R, step[j].R);
    z[j] = detail::mul(R, detail::cast3<S>(m.joints[j].axis));
    o[j] = p;
  }
  const Vec3<S> tip = p + detail::mul(R, detail::cast3<S>(m.p_tip));
  MatX<S> Jt(static_cast<Eigen::Index>(m.task_rows.size()), n);
  for (int i = 0; i < n; ++i) {
    Vec3<S> v = z[i], w = zero;  // prismatic: [axis; 0]
    if (m.joints[i].kind == JointKind::Revolute) {
      v = detail::cross(z[i], Vec3<S>(tip - o[i]));
      w = z[i];
    }
    for (size_t r = 0; r < m.task_rows.size(); ++r) {
      const int row = m.task_rows[r];
      Jt(static_cast<Eigen::Index>(r), i) = row < 3 ? v(row) : w(row - 3);
    }
  }
  return Jt;
}

// The tip's position relative to the base origin, in body k's frame: a rotation of the base-frame
// position, so its norm (beta_Kin, when the task takes x, y and z) is the same in exact
// arithmetic, with the axes carrying fewer joints' uncertainty (as taskJacobianLocal).
template <class S> VecX<S> tipPositionLocal(const RobotModel& m, const VecX<S>& q, int k) {
  const int n = m.dof();
  const std::vector<RelFrame<S>> step = jointSteps(m, q);
  const Mat3<S> I3 = detail::cast3<S>(Eigen::Matrix3d(Eigen::Matrix3d::Identity()));
  const Vec3<S> zero = detail::cast3<S>(Eigen::Vector3d(Eigen::Vector3d::Zero()));
  Mat3<S> R = I3;  // body j in body k's coordinates, j > k
  Vec3<S> p = zero;
  for (int j = k + 1; j < n; ++j) {
    p = p + detail::mul(R, step[j].p);
    R = detail::mul(R, step[j].R);
  }
  const Vec3<S> tip = p + detail::mul(R, detail::cast3<S>(m.p_tip));
  Mat3<S> Rb = I3;  // body k in the base's coordinates
  Vec3<S> pb = zero;
  for (int i = k; i >= 0; --i) {
    pb = step[i].p + detail::mul(step[i].R, pb);
    Rb = detail::mul(step[i].R, Rb);
  }
  const Vec3<S> base = -detail::mul(Mat3<S>(Rb.transpose()), pb);  // the base origin in body k's frame
  VecX<S> v(3);
  for (int r = 0; r < 3; ++r) v(r) = tip(r) - base(r);
  return v;
}

// A^-1 B = (Y A)^-1 (Y B) with Y the floating-point inverse of A's midpoint (exact for any
// non-singular Y): interval Gaussian elimination on Y A, which is close to the identity, does
// not blow up the way it does on a wide A with a small eigenvalue.
template <class S> MatX<S> solvePreconditioned(const MatX<S>& A, const MatX<S>& B) {
  const Eigen::Index n = A.rows();
  Eigen::MatrixXd Am(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) Am(i, j) = midOf(A(i, j));
  const Eigen::MatrixXd Y = Am.inverse();
  if (!Y.allFinite()) return solveSpd<S>(A, B);
  auto premul = [&](const MatX<S>& X) {
    MatX<S> R(n, X.cols());
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < X.cols(); ++j) {
        S v = S(Y(i, 0)) * X(0, j);
        for (Eigen::Index k = 1; k < n; ++k) v = v + S(Y(i, k)) * X(k, j);
        R(i, j) = v;
      }
    return R;
  };
  return solveSpd<S>(premul(A), premul(B));  // Y A is close to I: no pivoting needed
}

// Nominal minus actual body parameters: M and C are linear in them (for fixed theta and
// theta_dot), so M-bar - M_pi and C-bar - C_pi are computed directly, without cancellation.
template <class S> std::vector<BodyParams<S>> differenceBodies(const BoundsProblem& p, const VecX<S>& pi) {
  const RobotModel& m = p.robot();
  std::vector<BodyParams<S>> d = nominalBodies<S>(m);
  const std::vector<BodyParams<S>> a = p.uncertain() ? p.uncertainty->bodies<S>(m, pi) : d;  // none: 0
  for (size_t i = 0; i < d.size(); ++i) d[i] = {d[i].m - a[i].m, d[i].h - a[i].h, d[i].I_O - a[i].I_O};
  return d;
}

// Each entry's value of an IDual matrix A(z), z a box's duals (dualsOver), met with its
// mean-value form A(c) + sum_k dA/dz_k (z_k - c_k), Ac = A at the centre c of z's values (the
// derivatives enclose those over the box, so this holds by the mean-value theorem). On a wide
// box a mass matrix's natural enclosure is far wider than that, and a solve with it fails
// where the mean-value form's succeeds. The derivatives are kept.
void meetMeanValue(MatX<IDual>& A, const IMatrix& Ac, const VecX<IDual>& z) {
  std::vector<Interval> T(kMaxDual, Interval(0.0));  // the offset z_k - c_k of the variable in slot k
  for (Eigen::Index i = 0; i < z.size(); ++i)
    for (int k = 0; k < z(i).n; ++k)
      if (z(i).d[k].lo() == 1.0 && z(i).d[k].hi() == 1.0) T[k] = z(i).v - Interval(z(i).v.mid());
  for (Eigen::Index a = 0; a < A.rows(); ++a)
    for (Eigen::Index b = 0; b < A.cols(); ++b) {
      Interval mv = Ac(a, b);
      for (int k = 0; k < A(a, b).n; ++k)
        if (!isZero(T[k])) mv += A(a, b).d[k] * T[k];
      A(a, b).v = meet(A(a, b).v, mv);
    }
}
// The centre of z's values as point intervals
template <class S> VecX<Interval> valueCentre(const VecX<S>& z) {
  VecX<Interval> c(z.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) c(i) = Interval(midOf(z(i)));
  return c;
}

// The site of a point-mass payload that is the only change to the bodies (VariableLayout::payload)
PayloadSite payloadSite(const BoundsProblem& p) {
  PayloadSite s;
  if (!p.uncertain() || !p.uncertainty->onlyPayloadInBodies()) return s;
  if (!(p.uncertainty->box()(p.uncertainty->payloadMass()).lo() >= 0.0)) return s;  // the forms need m >= 0
  const RobotModel& m = p.robot();
  for (int j = 0; j < m.dof(); ++j)
    for (const LinkPart& part : m.joints[static_cast<size_t>(j)].parts)
      if (part.link == p.uncertainty->payloadLink()) {
        s.body = j;
        s.R = part.R;
        s.p = part.p;
      }
  return s;
}

// True when every nominal body of the chain is proved to have a positive semidefinite spatial
// inertia (mass >= 0 and a positive semidefinite central inertia): then M-bar(theta) =
// sum_b J_b^T I_b J_b >= 0 at every theta, with no proof per box.
bool nominalInertiasPsd(const RobotModel& m) {
  for (const ChainJoint& j : m.joints)
    for (const LinkPart& part : j.parts)
      if (!(part.nominal.mass >= 0.0) || !provedPositiveSemidefinite3(part.nominal.inertia)) return false;
  return true;
}

// The central inertia I_O - [h]^T [h] / m of a body (m, h = m c, I_O about its frame's origin),
// enclosed: for every member of the body's enclosure the central inertia of that member. Throws
// std::domain_error where it is not formed: a mass not proved >= 0, or one that may be 0 with a
// first moment that may not.
Mat3<Interval> centralInertia(const BodyParams<Interval>& b) {
  if (!(b.m.lo() >= 0.0)) throw std::domain_error("centralInertia: a mass not proved >= 0");
  if (b.m.hi() == 0.0) {  // no mass: no point-mass part, if no first moment either
    for (int r = 0; r < 3; ++r)
      if (!isZero(b.h(r))) throw std::domain_error("centralInertia: a first moment without mass");
    return b.I_O;
  }
  const Interval hh = sqr(b.h(0)) + sqr(b.h(1)) + sqr(b.h(2));
  Mat3<Interval> I = b.I_O;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) I(r, c) -= (Interval(r == c ? 1.0 : 0.0) * hh - b.h(r) * b.h(c)) / b.m;  // throws if m may be 0
  return I;
}

// The bodies below M_pi at every theta and pi, where the payload is the only uncertain body or
// there is none: the same parameters that alpha_M2's enclosures use (the uncertainty set's
// bodies, from the URDF's parts in interval arithmetic, with no payload; else nominalBodies, the
// same sums), so that M_pi - M(these) is exactly a point mass's mass matrix, >= 0.
std::vector<BodyParams<Interval>> bodiesBelowMpi(const BoundsProblem& p) {
  if (!p.uncertain()) return nominalBodies<Interval>(p.robot());
  VecX<Interval> pi0(p.uncertainty->dim());
  const Eigen::VectorXd nom = p.uncertainty->nominalPoint();
  for (Eigen::Index i = 0; i < pi0.size(); ++i) pi0(i) = Interval(nom(i));
  pi0(p.uncertainty->payloadMass()) = Interval(0.0);  // a payload of mass 0 adds nothing
  return p.uncertainty->bodies<Interval>(p.robot(), pi0);
}

// A lower bound on lambda_min(M(theta)) at every theta, M the mass matrix of `bodies` on the
// chain's revolute joints; 0 where none forms. The kinetic energy of body b is
// 1/2 m_b ||v_c||^2 + 1/2 omega_b^T I_b omega_b >= 1/2 mu_b ||omega_b||^2, mu_b >= 0 a lower bound
// on the smallest eigenvalue of its central inertia I_b (centralInertia; no bound unless every
// m_b >= 0 and every mu_b >= 0 is proved), and omega_b = sum_{i <= b} z_i theta_dot_i. So
// theta_dot^T M theta_dot >= sum_b mu_b ||omega_b||^2, and with theta_dot_b = +-||omega_b -
// omega_{b-1}|| / ||z_b|| (omega_0 = 0) the worst case over every sequence of vectors omega_b,
// coordinate by coordinate, is that of all axes parallel:
//   lambda_min(M) >= lambda_min(N) min_b ||z_b||^2,   N_ij = sum_{b >= max(i, j)} mu_b,
// N = Delta^-T diag(mu) Delta^-1 with Delta the difference operator. Configuration-independent,
// so loose (the Panda: several times below its smallest eigenvalue over W), but it holds on
// boxes of any width, where the bounds that rest on M at the box's centre prove nothing.
double globalLambdaMinOf(const RobotModel& m, const std::vector<BodyParams<Interval>>& bodies) try {
  const int n = m.dof();
  if (n == 0 || static_cast<int>(bodies.size()) != n) return 0.0;
  std::vector<double> mu(static_cast<size_t>(n), 0.0);
  double zmin = kInf;  // min_b ||z_b||^2, rounded down
  for (int b = 0; b < n; ++b) {
    const ChainJoint& j = m.joints[static_cast<size_t>(b)];
    if (j.kind != JointKind::Revolute) return 0.0;
    const Eigen::Vector3d& a = j.axis;
    const Interval a2 = sqr(Interval(a(0))) + sqr(Interval(a(1))) + sqr(Interval(a(2)));
    zmin = std::min(zmin, a2.lo());
    const double lb = symmetricEigenvalueBounds(IMatrix(centralInertia(bodies[static_cast<size_t>(b)]))).min_lower;
    // the kinetic energy bound needs every body's to be >= 0: a non-physical body gives no bound
    if (!(lb >= 0.0)) return 0.0;
    mu[static_cast<size_t>(b)] = lb;
  }
  IMatrix N(n, n);
  std::vector<Interval> nu(static_cast<size_t>(n + 1), Interval(0.0));  // nu_k = sum_{b >= k} mu_b
  for (int k = n - 1; k >= 0; --k) nu[static_cast<size_t>(k)] = nu[static_cast<size_t>(k + 1)] + Interval(mu[static_cast<size_t>(k)]);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < n; ++c) N(i, c) = nu[static_cast<size_t>(std::max(i, c))];
  const double lN = symmetricEigenvalueBounds(N).min_lower;
  if (!(lN > 0.0) || !(zmin > 0.0)) return 0.0;
  return (Interval(lN) * Interval(zmin)).lo();
} catch (const std::domain_error&) {  // no central inertia or eigenvalue bound formed: no bound
  return 0.0;
}
}  // namespace

double globalLambdaMin(const RobotModel& m) { return globalLambdaMinOf(m, nominalBodies<Interval>(m)); }

namespace {

template <class S> MatX<S> matMul(const MatX<S>& A, const MatX<S>& B) {  // left to right, no blocking
  MatX<S> C(A.rows(), B.cols());
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < B.cols(); ++j) {
      S v = A(i, 0) * B(0, j);
      for (Eigen::Index k = 1; k < A.cols(); ++k) v = v + A(i, k) * B(k, j);
      C(i, j) = v;
    }
  return C;
}

// J (3 x n): the payload point's Jacobian in the frame of the body that carries it
template <class S>
MatX<S> payloadJacobian(const BoundsProblem& p, const PayloadSite& site, const std::vector<RelFrame<S>>& step, const VecX<S>& pi) {
  const RobotModel& m = p.robot();
  const int n = m.dof(), b = site.body, pm = p.uncertainty->payloadMass();
  std::vector<Vec3<S>> z(static_cast<size_t>(n)), o(static_cast<size_t>(n));
  axesInFrame(m, step, b, z, o);  // joints i <= b in body b's frame
  const Vec3<S> c(pi(pm + 1), pi(pm + 2), pi(pm + 3));
  const Vec3<S> pb = Vec3<S>(detail::cast3<S>(site.p) + detail::mul(detail::cast3<S>(site.R), c));
  MatX<S> J(3, n);
  for (int i = 0; i < n; ++i) {
    Vec3<S> col = detail::cast3<S>(Eigen::Vector3d(Eigen::Vector3d::Zero()));
    if (i <= b)
      col = m.joints[static_cast<size_t>(i)].kind == JointKind::Revolute ? detail::cross(z[i], Vec3<S>(pb - o[i])) : z[i];
    for (int r = 0; r < 3; ++r) J(r, i) = col(r);
  }
  return J;
}

Interval norm3(const Vec3<Interval>& v) { return sqrt_nonneg(sqr(v(0)) + sqr(v(1)) + sqr(v(2))); }
// Configuration-independent sizes along the chain up to the payload's body b, from the triangle
// inequality: rho[i] >= ||p - o_i|| (the joint offsets between joint i and body b plus ||p|| in
// b's frame) and zeta[i] = ||z_i|| (joint i's axis, rotated with its frame), for i = 0..b. `ok`
// false (and nothing filled) without a payload body or with a prismatic joint up to it.
struct PayloadReaches {
  bool ok = false;
  std::vector<Interval> rho, zeta;
};
PayloadReaches payloadReaches(const BoundsProblem& p, const PayloadSite& site, const VecX<Interval>& pi) {
  PayloadReaches out;
  if (site.body < 0) return out;
  const RobotModel& m = p.robot();
  const int pm = p.uncertainty->payloadMass();
  const Vec3<Interval> c(Interval(pi(pm + 1).mag()), Interval(pi(pm + 2).mag()), Interval(pi(pm + 3).mag()));
  Interval reach = norm3(detail::cast3<Interval>(site.p)) + norm3(c);  // ||R c|| = ||c||
  std::vector<Interval> r(static_cast<size_t>(site.body + 1)), z(r.size());
  for (int i = site.body; i >= 0; --i) {  // reach: from joint i's origin to the payload's point
    const ChainJoint& j = m.joints[static_cast<size_t>(i)];
    if (j.kind != JointKind::Revolute) return out;
    r[static_cast<size_t>(i)] = reach;
    z[static_cast<size_t>(i)] = norm3(detail::cast3<Interval>(j.axis));
    reach += norm3(detail::cast3<Interval>(j.p_origin));  // joint i's origin in body i-1's frame
  }
  out.ok = true;
  out.rho = std::move(r);
  out.zeta = std::move(z);
  return out;
}
// An upper bound on ||J||^2 (payloadJacobian) at every configuration, for wide boxes where J's
// interval enclosure is poor: column i is z_i x (p - o_i), so ||J||^2 <= ||J||_F^2 <= sum_i
// ||z_i||^2 ||p - o_i||^2 with payloadReaches' sizes. +inf where they are not formed.
double payloadJacobianNorm2(const PayloadReaches& pr) {
  if (!pr.ok) return kInf;
  Interval f2(0.0);
  for (size_t i = 0; i < pr.rho.size(); ++i) f2 += sqr(pr.zeta[i]) * sqr(pr.rho[i]);
  return f2.hi();
}
// An upper bound kappa on ||a|| / ||theta_dot||^2 at every configuration, a the payload point's
// acceleration at theta_ddot = 0 (its velocity product terms): alpha_dC's quadratic part for a
// point-mass payload is m J^T a, so ||Q[theta_dot, theta_dot]|| <= m ||J|| kappa ||theta_dot||^2.
// With r_i = p - o_i and omega_i = sum_{l <= i} theta_dot_l z_l (z_i is fixed in bodies i - 1 and
// i, o_i moves with them),
//   a = sum_i theta_dot_i [(omega_{i-1} x z_i) x r_i + z_i x (omega_{i-1} x r_i) + z_i x sum_{l >= i} theta_dot_l z_l x r_l],
// and the first two add up to z_i (omega . r_i) - r_i (z_i . omega), of norm at most ||z_i||
// ||omega|| ||r_i|| (split omega along z_i and across it: the two parts are orthogonal). So with
// w_l = ||z_l|| |theta_dot_l| and ||omega_{i-1}|| <= sum_{l < i} w_l,
//   ||a|| <= sum_i w_i [rho_i sum_{l < i} w_l + sum_{l >= i} w_l rho_l] = w^T Q w,  Q_il = rho_max(i, l),
// and w^T Q w <= lambda_max(Q) ||w||^2 <= lambda_max(Q) max_l ||z_l||^2 ||theta_dot||^2. +inf
// where payloadReaches' sizes are not formed. Configuration-independent: it serves boxes wide in
// several angles, where the interval recursion of C's coefficients wraps (the Panda's).
double payloadAccelerationGain(const PayloadReaches& pr) {
  if (!pr.ok) return kInf;
  const Eigen::Index k = static_cast<Eigen::Index>(pr.rho.size());
  IMatrix Q(k, k);
  double z2 = 0.0;  // max_l ||z_l||^2, rounded up
  for (Eigen::Index i = 0; i < k; ++i) {
    z2 = std::max(z2, sqr(pr.zeta[static_cast<size_t>(i)]).hi());
    for (Eigen::Index l = 0; l < k; ++l) Q(i, l) = pr.rho[static_cast<size_t>(std::max(i, l))];
  }
  const double lq = symmetricEigenvalueBounds(Q).max_upper;
  if (!(lq >= 0.0) || !std::isfinite(lq)) return kInf;
  return (Interval(lq) * Interval(z2)).hi();
}
// Bounds on the columns J_l = z_l x (p - o_l) of the payload point's Jacobian over a box of angles
// (step: jointSteps over it), for a chain of revolute joints up to the payload's body b
// (payloadReaches' `ok`):
// - d_l >= ||J_l||, the point's distance from axis l times ||z_l||. Each J_l is formed in body l's
//   own frame, where z_l is the joint's fixed axis and o_l = 0: the point's position there wraps
//   only through the joints l + 1..b, not through the whole chain as in one common frame.
// - gram >= ||J||^2 = lambda_max(G), from the Gram matrix G_il = J_i . J_l, which does not depend
//   on the frame: each J_l is then only turned, as a free vector, into the frames of the earlier
//   bodies, so that J_i . J_l (i <= l) is taken in body i's frame and wraps only through the
//   joints i + 1..l. Both Weyl's bound on G's enclosure and lambda_max of the entrywise
//   magnitudes |G_il| <= A_il (Perron-Frobenius: rho(G) <= rho(|G|) <= rho(A) = lambda_max(A)
//   for a symmetric A >= 0) bound lambda_max(G); the smaller is taken, with each |G_il| also
//   capped by d_i d_l. Where the columns are far from parallel this beats the Frobenius norm
//   sum_l d_l^2 (the Panda's top boxes after 60 s: sampled ||J||^2 0.81, ||J||_F^2 1.20). +inf
//   where no bound is formed.
// - With `triples`: T[j](i, k) = J_j . (z_min(i, k) x J_max(i, k)), the point's Hessian
//   d^2 p / dtheta_i dtheta_k = z_min x J_max (payloadCapOver) along J_j, so that a . J^T H[u, u] =
//   u^T (sum_j a_j T[j]) u for any a. Each triple product z_i . (J_k x J_j) is taken in the frame of
//   body min(i, j) (all three vectors are there after the turns of the joints up to max(i, j, k)),
//   capped by ||z_i|| d_k d_j. Empty where an entry is not formed (a NaN bound).
// - With `triples` also gJ(j) = J_j . g (g the chain's gravity, in its base frame: the columns
//   turned into it by the first joint's step, which `step` must then hold), capped by d_j ||g||: a point of mass m adds
//   -m J^T g to C's gravity torques (the bias forces accelerate the base against gravity).
//   Empty where an entry is not formed.
struct PayloadColumns {
  std::vector<double> d;
  double gram = kInf;
  std::vector<IMatrix> T;
  VecX<Interval> gJ;
};
PayloadColumns payloadColumns(const BoundsProblem& p, const PayloadSite& site, const std::vector<RelFrame<Interval>>& step,
                              const VecX<Interval>& pi, bool triples = false) {
  const RobotModel& m = p.robot();
  const int pm = p.uncertainty->payloadMass(), b = site.body;
  const Vec3<Interval> c(pi(pm + 1), pi(pm + 2), pi(pm + 3));
  Vec3<Interval> pl = Vec3<Interval>(detail::cast3<Interval>(site.p) + detail::mul(detail::cast3<Interval>(site.R), c));
  PayloadColumns out;
  out.d.resize(static_cast<size_t>(b + 1));
  std::vector<Vec3<Interval>> col(static_cast<size_t>(b + 1));  // J_l in the current body's frame
  std::vector<Vec3<Interval>> axis(triples ? col.size() : 0);   // z_l in the current body's frame
  std::vector<Interval> zn(axis.size());                         // ||z_l||
  IMatrix G(b + 1, b + 1);
  bool gram = true, triple = triples;  // every entry of G (of T) enclosed
  if (triples) out.T.assign(static_cast<size_t>(b + 1), IMatrix(b + 1, b + 1));
  auto capped = [](const Interval& v, double cap, bool& ok) {
    const double lo = std::max(v.lo(), -cap), hi = std::min(v.hi(), cap);
    if (lo <= hi) return Interval(lo, hi);
    ok = false;  // NaN bounds
    return Interval(0.0);
  };
  auto dot = [](const Vec3<Interval>& x, const Vec3<Interval>& y) { return x(0) * y(0) + x(1) * y(1) + x(2) * y(2); };
  for (int l = b; l >= 0; --l) {
    const size_t ul = static_cast<size_t>(l);
    col[ul] = detail::cross(detail::cast3<Interval>(m.joints[ul].axis), pl);  // o_l = 0 in body l's frame
    out.d[ul] = norm3(col[ul]).hi();
    for (int i = l; i <= b; ++i) {
      const size_t ui = static_cast<size_t>(i);
      G(l, i) = G(i, l) = capped(dot(col[ul], col[ui]), (Interval(out.d[ul]) * Interval(out.d[ui])).hi(), gram);
    }
    if (triples) {
      axis[ul] = detail::cast3<Interval>(m.joints[ul].axis);
      zn[ul] = norm3(axis[ul]);
      // the triples whose least body index min(i, j) is l: i = l, or j = l and i > l
      for (int i = l; i <= b; ++i)
        for (int k = i; k <= b; ++k) {
          const Vec3<Interval> zxk = detail::cross(axis[static_cast<size_t>(i)], col[static_cast<size_t>(k)]);
          for (int j = l; j <= b; ++j) {
            if (i != l && j != l) continue;
            const double cap = (zn[static_cast<size_t>(i)] * Interval(out.d[static_cast<size_t>(k)]) * Interval(out.d[static_cast<size_t>(j)])).hi();
            IMatrix& Tj = out.T[static_cast<size_t>(j)];
            Tj(i, k) = Tj(k, i) = capped(dot(col[static_cast<size_t>(j)], zxk), cap, triple);
          }
        }
    }
    if (l == 0) break;
    const RelFrame<Interval>& st = step[ul];  // into body l - 1
    pl = st.p + detail::mul(st.R, pl);
    for (int i = l; i <= b; ++i) col[static_cast<size_t>(i)] = detail::mul(st.R, col[static_cast<size_t>(i)]);
    for (size_t i = ul; i < axis.size(); ++i) axis[i] = detail::mul(st.R, axis[i]);
  }
  if (!triple) out.T.clear();
  if (triples && !step.empty()) {  // the columns are in body 0's frame: into the base's
    const Vec3<Interval> g = detail::cast3<Interval>(m.gravity);
    const double gn = norm3(g).hi();
    bool ok = true;
    out.gJ.resize(b + 1);
    for (int j = 0; j <= b; ++j)
      out.gJ(j) = capped(dot(detail::mul(step[0].R, col[static_cast<size_t>(j)]), g), (Interval(out.d[static_cast<size_t>(j)]) * Interval(gn)).hi(), ok);
    if (!ok) out.gJ.resize(0);
  }
  if (!gram) return out;
  IMatrix A(b + 1, b + 1);
  for (int i = 0; i <= b; ++i)
    for (int l = 0; l <= b; ++l) A(i, l) = Interval(G(i, l).mag());
  try {
    out.gram = std::min(symmetricEigenvalueBounds(G).max_upper, symmetricEigenvalueBounds(A).max_upper);
  } catch (const std::domain_error&) {  // InconclusiveBound: no Gram bound
  }
  return out;
}
// alpha_M1 for a point-mass payload of mass m at c (in its link's frame), the only uncertain body
// parameters: M_pi = M-bar + m J^T J with J (3 x n) the Jacobian of the payload's point, here in
// its body's frame (X below does not depend on the frame). With
//   Y = M-bar^-1 J^T (n x 3),   G = J Y (3 x 3, symmetric),   P(m) = m (I + m G)^-1,
// M_pi Y P = J^T (I + m G) P = m J^T, so Woodbury's identity gives
//   X = M_pi^-1 M-bar - I = -M_pi^-1 m J^T J = -Y P J,                                       (8)
// and det M_pi = det M-bar det(I + m G) (Sylvester): the solves below prove M_pi regular. The
// mass enters through the 3 x 3 P only, not through an n x n solve with M_pi over the mass's
// range, whose interval hull (the wrist's entries growing many times over) swamps the solve.
// dP/dm = (I + m G)^-2 >= 0, so P is Loewner-increasing in m (payloadMassTerm).
template <class S> struct PayloadWoodbury {
  MatX<S> J, Y, G;
};
template <class S>
PayloadWoodbury<S> payloadWoodbury(const BoundsProblem& p, const PayloadSite& site, const std::vector<RelFrame<S>>& step,
                                   const VecX<S>& pi, const MatX<S>& Mbar) {
  PayloadWoodbury<S> w;
  w.J = payloadJacobian(p, site, step, pi);
  w.Y = solvePreconditioned<S>(Mbar, MatX<S>(w.J.transpose()));
  w.G = matMul(w.J, w.Y);
  for (int a = 0; a < 3; ++a)
    for (int c2 = a + 1; c2 < 3; ++c2) w.G(c2, a) = w.G(a, c2);  // each encloses the same entry
  return w;
}
template <class S> MatX<S> identityPlus(const MatX<S>& G, const S& mass) {  // I + m G
  MatX<S> A(G.rows(), G.cols());
  for (Eigen::Index a = 0; a < G.rows(); ++a)
    for (Eigen::Index c = 0; c < G.cols(); ++c) A(a, c) = G(a, c) * mass + S(a == c ? 1.0 : 0.0);
  return A;
}
template <class S> MatX<S> scaledIdentity(Eigen::Index n, const S& mass) {  // m I
  MatX<S> B = MatX<S>::Constant(n, n, S(0.0));
  for (Eigen::Index a = 0; a < n; ++a) B(a, a) = mass;
  return B;
}
template <class S> MatX<S> payloadP(const MatX<S>& G, const S& mass) {  // m (I + m G)^-1
  return solvePreconditioned<S>(identityPlus(G, mass), scaledIdentity<S>(G.rows(), mass));
}

// meet (above) for the values and derivatives of two enclosures of one function
inline IDual meet(const IDual& a, const IDual& b) {
  IDual r(meet(a.v, b.v));
  r.n = std::max(a.n, b.n);
  for (int k = 0; k < r.n; ++k) r.d[k] = meet(a.deriv(k), b.deriv(k));
  return r;
}

// Holds the angles the quantity does not depend on (VariableLayout::drop_first, drop_last) at 0:
// exact, see firstJointInvariant and lastJointInvariant.
template <class S> void zeroInvariantAngles(const VariableLayout& L, VecX<S>& q) {
  if (L.drop_first) q(0) = S(0.0);
  if (L.drop_last) q(L.n - 1) = S(0.0);
}
// The joint steps over a box's angles (those the quantity does not depend on at 0), from joint
// `first` on (jointSteps)
std::vector<RelFrame<Interval>> payloadStepsOver(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box,
                                                 int first = 1) {
  VecX<Interval> q = box.head(L.n);
  zeroInvariantAngles(L, q);
  return jointSteps(p.robot(), q, first);
}
// J's interval enclosure over a box of alpha_M1's layout
IMatrix payloadJacobianOver(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box) {
  return payloadJacobian<Interval>(p, L.payload, payloadStepsOver(p, L, box), VecX<Interval>(box.tail(L.np)));
}
// ||J||^2 over the box, given J's enclosure there and its columns' bounds: the smallest of J J^T's
// eigenvalue bound, the configuration-independent payloadJacobianNorm2 (the tighter one where J's
// enclosure is wide) and the Gram matrix's bound (payloadColumns)
double payloadJacobianNorm2Over(const PayloadReaches& pr, const IMatrix& J, const PayloadColumns& cols) {
  return std::min({symmetricEigenvalueBounds(mul(J, IMatrix(J.transpose()))).max_upper, payloadJacobianNorm2(pr), cols.gram});
}

// alpha_dC: a point-mass payload's gravity torques gJ = J^T g (J its point's Jacobian, g the
// chain's gravity: payloadColumns' gJ) over a box, as first-order affine forms (IAffine) on
// pieces of it. The symbols are the box's free angles up to the payload's body and its centre of
// mass's free coordinates; the mass is left out (the torques are m gJ). Over a piece,
//   gJ(theta, c) in c0 + G u + [-e, e],   u in [-1, 1]^K,
// so for m in [0, mtop] and any Coulomb torques |cs_j| <= mu_j (every branch of their law),
//   ||m gJ - cs|| <= max_u ||mtop |c0 + G u| + mu|| + mtop ||e||,
// and the maximum of that convex function of u over the cube is at one of its 2^K vertices
// (gravityTorqueBound). On the Panda's wide boxes at the top of its heap after 60 s (0.2-1.4 rad
// in five angles), the mean-value bound of ||a||^2 there is 111, the interval columns' 106, the
// affine form's 102 on the box and 90 on 16 pieces, against 82.5 at 20 000 sampled points
// (docs/bounds.md, "||a||^2 on wide boxes").
struct GravityForm {
  Eigen::VectorXd c, e;  // (n) the forms' centres (exact) and remainders' radii (upper bounds)
  Eigen::MatrixXd G;     // (n x K) their coefficients (exact)
  VecX<Interval> range;  // (n) each torque's range over the piece
};
struct GravityPieces {
  std::vector<GravityForm> f;  // empty where not formed
  VecX<Interval> hull;         // (n) each torque's range over the box: the hull of the pieces'
};
// The box's variables that are symbols of gravityForm: the free angles up to the payload's body
// (angles held at 0 by the layout are not), and the payload's free centre-of-mass coordinates
std::vector<int> gravitySymbols(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box) {
  std::vector<int> v;
  for (int i = 0; i <= L.payload.body && i < L.n; ++i) {
    if ((L.drop_first && i == 0) || (L.drop_last && i == L.n - 1)) continue;
    if (box(i).width() > 0.0) v.push_back(i);
  }
  const int pm = L.n + L.nv + p.uncertainty->payloadMass();
  for (int i = pm + 1; i <= pm + 3; ++i)
    if (box(i).width() > 0.0) v.push_back(i);
  return v;
}
// gJ's affine form over a piece (vars: gravitySymbols of the box it is cut from); throws
// std::domain_error where the form is not finite
GravityForm gravityForm(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& piece, const std::vector<int>& vars) {
  const RobotModel& m = p.robot();
  const PayloadSite& site = L.payload;
  const int n = L.n, b = site.body, K = static_cast<int>(vars.size());
  const int pm = L.n + L.nv + p.uncertainty->payloadMass();
  VecX<IAffine> z(piece.size());
  for (Eigen::Index i = 0; i < piece.size(); ++i) z(i) = IAffine(piece(i));
  for (int k = 0; k < K; ++k) z(vars[static_cast<size_t>(k)]) = IAffine::variable(piece(vars[static_cast<size_t>(k)]), k, K);
  VecX<IAffine> q = z.head(n);
  zeroInvariantAngles(L, q);
  const Vec3<IAffine> com(z(pm + 1), z(pm + 2), z(pm + 3));
  std::vector<RelFrame<IAffine>> st(static_cast<size_t>(b + 1));
  std::vector<Vec3<IAffine>> pos(st.size());
  Vec3<IAffine> pl = Vec3<IAffine>(detail::cast3<IAffine>(site.p) + detail::mul(detail::cast3<IAffine>(site.R), com));
  for (int l = b; l >= 0; --l) {
    st[static_cast<size_t>(l)] = jointStep<IAffine>(m.joints[static_cast<size_t>(l)], q(l));
    pos[static_cast<size_t>(l)] = pl;
    pl = st[static_cast<size_t>(l)].p + detail::mul(st[static_cast<size_t>(l)].R, pl);
  }
  Vec3<IAffine> gl = detail::cast3<IAffine>(m.gravity);
  std::vector<IAffine> torque(st.size());
  for (int l = 0; l <= b; ++l) {
    gl = detail::mul(Mat3<IAffine>(st[static_cast<size_t>(l)].R.transpose()), gl);
    const Vec3<IAffine> cl = detail::cross(detail::cast3<IAffine>(m.joints[static_cast<size_t>(l)].axis), pos[static_cast<size_t>(l)]);
    torque[static_cast<size_t>(l)] = cl(0) * gl(0) + cl(1) * gl(1) + cl(2) * gl(2);
  }
  GravityForm f{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::MatrixXd::Zero(n, K), VecX<Interval>::Constant(n, Interval(0.0))};
  for (int j = 0; j <= b && j < n; ++j) {  // the joints after the payload's body do not move it: 0 there
    const IAffine& t = torque[static_cast<size_t>(j)];
    if (!t.isFinite()) throw std::domain_error("gravityForm: the form overflowed");
    f.c(j) = t.c;
    f.e(j) = t.e;
    for (int k = 0; k < K; ++k) f.G(j, k) = t.coeff(k);
    f.range(j) = t.range();
  }
  return f;
}
// sup over a piece (formTorqueBound; gravityTorqueBound: the largest over the pieces) of
// sum_j (mtop |gJ_j| + mu_j)^2 (mtop, mu_j >= 0), from the vertices of each
// piece's cube and the remainders' norm. The vertices are visited in Gray-code order, each from the
// last by one symbol's sign (v_j += or -= 2 G_jk), in floating point: after at most 2^K + K such
// additions, each of terms at most 2 S_j in magnitude (S_j = |c_j| + sum_k |G_jk|), v_j is within
// (2^K + K) u 2 S_j of the exact vertex value (u = 2^-53), so |gJ_j| <= |v_j| + delta_j with
// delta_j = 4 (2^K + K + 1) u S_j rounded up. The rest is sums and products of non-negative
// numbers, each within a factor 1 + u of the exact one, so the largest vertex sum times 1 + 1e-12
// (far past (1 + u)^(n + 5)), plus 1e-300 for underflow, bounds it.
double formTorqueBound(const GravityForm& f, double mt, const Eigen::VectorXd& mus) {  // one piece's
  const Eigen::Index n = f.c.size();
  const int K = static_cast<int>(f.G.cols());
  const std::uint32_t count = std::uint32_t{1} << K;
  Eigen::VectorXd delta(n), v(n);
  Interval e2(0.0);
  for (Eigen::Index j = 0; j < n; ++j) {
    double sj = std::fabs(f.c(j));
    for (int k = 0; k < K; ++k) sj = rnd::add_up(sj, std::fabs(f.G(j, k)));
    delta(j) = rnd::mul_up(4.0 * (static_cast<double>(count) + K + 1) * IAffine::kU, sj);
    e2 += sqr(Interval(f.e(j)));
    v(j) = f.c(j);
    for (int k = 0; k < K; ++k) v(j) -= f.G(j, k);  // the vertex u = (-1, .., -1)
  }
  const Eigen::MatrixXd G2 = 2.0 * f.G;  // exact
  double top = 0.0;
  std::uint32_t signs = 0;
  for (std::uint32_t i = 0;; ++i) {
    double s = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double a = mt * (std::fabs(v(j)) + delta(j)) + mus(j);
      s += a * a;
    }
    if (!(s <= kInf)) return kInf;  // NaN (an overflow): no bound (std::max would skip it)
    top = std::max(top, s);
    if (i + 1 == count) break;
    const int k = __builtin_ctz(i + 1);  // the Gray code's next change: symbol k's sign
    signs ^= std::uint32_t{1} << k;
    if ((signs >> k) & 1u)
      v += G2.col(k);
    else
      v -= G2.col(k);
  }
  const double b = sqr(sqrt_nonneg(Interval(rnd::add_up(rnd::mul_up(top, 1.0 + 1e-12), 1e-300))) + Interval(mt) * sqrt_nonneg(e2)).hi();
  return std::isnan(b) ? kInf : b;
}
double gravityTorqueBound(const GravityPieces& P, const Interval& mtop, const VecX<Interval>& mu) {
  if (P.f.empty()) return kInf;
  Eigen::VectorXd mus(mu.size());
  for (Eigen::Index j = 0; j < mu.size(); ++j) mus(j) = mu(j).mag();
  double worst = 0.0;
  for (const GravityForm& f : P.f) worst = std::max(worst, formTorqueBound(f, mtop.mag(), mus));
  return worst;
}
// gJ on pieces of the box: the piece with the largest bound (mtop = 1, no Coulomb) is halved
// along the symbol with the largest linear spread, sum_j |G_jk| (the remainder shrinks with the
// products of the spreads), until `budget` pieces. Empty where the form is not formed: more
// than 12 symbols (4096 vertices), or an overflow.
// The pieces alpha_dC's payload cap takes: 8 and 16 gave 11.28 and 11.26 in the Panda's 60 s
// (41 509 and 34 561 boxes; 11.69 in 49 597 without the forms)
constexpr int kGravityPieces = 8;
GravityPieces payloadGravityPieces(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box, int budget) {
  GravityPieces out;
  const std::vector<int> vars = gravitySymbols(p, L, box);
  if (L.payload.body < 0 || vars.size() > 12 || budget < 1) return out;
  struct Piece {
    VecX<Interval> b;
    GravityForm f;
    double bound;
    bool operator<(const Piece& o) const { return bound < o.bound; }
  };
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(L.n);
  auto make = [&](const VecX<Interval>& b) {
    Piece pc{b, gravityForm(p, L, b, vars), 0.0};
    pc.bound = formTorqueBound(pc.f, 1.0, none);
    return pc;
  };
  try {
    std::priority_queue<Piece> heap;
    heap.push(make(box));
    while (static_cast<int>(heap.size()) < budget) {
      Piece top = heap.top();
      const Eigen::MatrixXd& G = top.f.G;
      int k = -1;
      double best = 0.0;
      for (Eigen::Index c = 0; c < G.cols(); ++c) {
        const double s = G.col(c).cwiseAbs().sum();
        if (s > best) best = s, k = static_cast<int>(c);
      }
      if (k < 0) break;  // nothing left to cut
      heap.pop();
      const int i = vars[static_cast<size_t>(k)];
      const double mid = top.b(i).mid();
      VecX<Interval> lo = top.b, hi = top.b;
      lo(i) = Interval(top.b(i).lo(), mid);
      hi(i) = Interval(mid, top.b(i).hi());
      heap.push(make(lo));
      heap.push(make(hi));
    }
    out.hull = VecX<Interval>(L.n);
    bool first = true;
    while (!heap.empty()) {
      const GravityForm& f = heap.top().f;
      for (int j = 0; j < L.n; ++j) out.hull(j) = first ? f.range(j) : hull(out.hull(j), f.range(j));
      first = false;
      out.f.push_back(f);
      heap.pop();
    }
  } catch (const std::domain_error&) {  // an overflow, or an interval operation without a bound: none
    out = GravityPieces{};
  }
  return out;
}

// alpha_dC's payload cap over a box of its layout: ||J||^2 <= j2 and ||a|| <= kappa ||theta_dot||^2
// at every point of the box (a, J: payloadAccelerationGain's), both +inf where not formed.
// - j2: the smaller of payloadJacobianNorm2Over (with the Gram matrix's bound) and ||J||_F^2 <=
//   sum_l d_l^2 (payloadColumns).
// - kappa: for i <= l the point's Hessian is d^2 p / dtheta_i dtheta_l = z_i x J_l (a turn about
//   an earlier axis turns z_l and r_l with it), so for unit speeds u
//     a = sum_{i, l} u_i u_l z_min(i, l) x J_max(i, l),   ||a|| <= |u|^T D |u| <= lambda_max(D),
//   D_il = ||z_min(i, l)|| d_max(i, l) >= 0, so lambda_max(D) = ||D|| grows with its entries. The
//   box's own distances from the axes, where payloadAccelerationGain has the chain's reaches
//   rho_l >= ||p - o_l|| at every configuration; the smaller is taken.
// - T: payloadColumns' triples, for the ball bound's cross term (empty where not formed).
struct PayloadCap {
  double j2 = kInf, kappa = kInf;
  std::vector<IMatrix> T;
  VecX<Interval> gJ;  // payloadColumns' J^T g, one entry per joint (empty where not formed), met with gravity's hull
  GravityPieces gravity;  // gJ in affine form on pieces of the box (payloadGravityPieces)
};
PayloadCap payloadCapOver(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box) {
  PayloadCap cap;
  if (L.payload.body < 0) return cap;
  const VecX<Interval> pi = box.tail(L.np);
  const PayloadReaches pr = payloadReaches(p, L.payload, pi);
  if (!pr.ok) return cap;  // a prismatic joint
  cap.kappa = payloadAccelerationGain(pr);
  const std::vector<RelFrame<Interval>> step = payloadStepsOver(p, L, box, 0);  // with the base's step, for gJ
  PayloadColumns cols = payloadColumns(p, L.payload, step, pi, true);
  cap.T = std::move(cols.T);
  if (cols.gJ.size() > 0) {  // the joints after the payload's body do not move it: 0 there
    cap.gJ = VecX<Interval>::Constant(L.n, Interval(0.0));
    cap.gJ.head(cols.gJ.size()) = cols.gJ;
    cap.gravity = payloadGravityPieces(p, L, box, kGravityPieces);
    if (cap.gravity.hull.size() == L.n)
      for (int j = 0; j < L.n; ++j) cap.gJ(j) = meet(cap.gJ(j), cap.gravity.hull(j));
  }
  cap.j2 = payloadJacobianNorm2Over(pr, payloadJacobian<Interval>(p, L.payload, step, pi), cols);
  const std::vector<double>& d = cols.d;
  const Eigen::Index k = static_cast<Eigen::Index>(d.size());
  const std::vector<Interval>& zeta = pr.zeta;  // ||z_i||
  IMatrix D(k, k);
  Interval f2(0.0);
  for (Eigen::Index l = 0; l < k; ++l) {
    const Interval dl(d[static_cast<size_t>(l)]);
    f2 += sqr(dl);
    for (Eigen::Index i = 0; i <= l; ++i) D(i, l) = D(l, i) = Interval((zeta[static_cast<size_t>(i)] * dl).hi());
  }
  cap.j2 = std::min(cap.j2, f2.hi());
  const double ld = symmetricEigenvalueBounds(D).max_upper;
  if (ld >= 0.0 && std::isfinite(ld)) cap.kappa = std::min(cap.kappa, ld);
  return cap;
}

// C-bar(theta, theta_dot) - C_pi(theta, theta_dot) without friction, with or without gravity's
// part: Coriolis, centrifugal and gravity torques of the difference bodies (the positions taken
// from the joint nearest the centres of mass: shiftToMassCentreJoint). Floating point and the
// local search's duals at a point; alpha_dC's enclosures use deltaBiasCoefficients.
template <class S>
VecX<S> deltaBias(const BoundsProblem& p, const VariableLayout& L, VecX<S> q, const VecX<S>& qd, const VecX<S>& pi,
                  bool with_gravity) {
  const RobotModel& m = p.robot();
  zeroInvariantAngles(L, q);
  const Eigen::Vector3d g = with_gravity ? m.gravity : Eigen::Vector3d(Eigen::Vector3d::Zero());
  ChainFrames<S> F = forwardKinematics<S>(m, q);
  shiftToMassCentreJoint(m, F);  // exact in real arithmetic: C does not depend on the origin
  return biasForces(m, F, qd, g, differenceBodies<S>(p, pi));
}

// The coefficients of C-bar - C_pi without friction as a quadratic form in theta_dot plus
// gravity's part (biasCoefficients: sum_{a <= b} theta_dot_a theta_dot_b c_ab + g), for
// intervals: the intersection of the body-frame and the base-frame (shifted) forms. A
// development probe (not in the repo) over 20 random boxes of half-width 0.02-0.3 on the PUMA,
// the Panda and elbow3 measured them 2-3x narrower than the bias forces at unit speeds and their
// differences, which this replaces in alpha_dC's enclosure, at a fifth of the cost. The
// kinematics depend on theta only, so a box computes them once for all its parameter vertices.
template <class S> struct DcKinematics {
  std::vector<RelFrame<S>> step;  // for the body-frame form
  ChainFrames<S> F;               // for the base-frame form, shifted (shiftToMassCentreJoint)
};
template <class S> DcKinematics<S> dcKinematics(const BoundsProblem& p, const VariableLayout& L, VecX<S> q) {
  const RobotModel& m = p.robot();
  zeroInvariantAngles(L, q);
  DcKinematics<S> k{jointSteps(m, q), forwardKinematics<S>(m, q)};
  shiftToMassCentreJoint(m, k.F);
  return k;
}
template <class S>
BiasCoefficients<S> deltaBiasCoefficients(const BoundsProblem& p, const DcKinematics<S>& kin, const VecX<S>& pi) {
  const RobotModel& m = p.robot();
  const std::vector<BodyParams<S>> d = differenceBodies<S>(p, pi);
  BiasCoefficients<S> c = biasCoefficientsLocal<S>(m, kin.step, m.gravity, d);
  const BiasCoefficients<S> b = biasCoefficients<S>(m, kin.F, m.gravity, d);
  for (Eigen::Index j = 0; j < c.g.size(); ++j) c.g(j) = meet(c.g(j), b.g(j));
  for (size_t k = 0; k < c.c.size(); ++k)
    for (Eigen::Index j = 0; j < c.g.size(); ++j) c.c[k](j) = meet(c.c[k](j), b.c[k](j));
  return c;
}

template <class S>
MatX<S> gMatrix(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const VecX<S>& z,
                bool as_vector = false);

// beta_Kin and alpha_dC are norms of a vector v(z) (the tip's task position; C-bar - C_pi), and
// G = v^T v (1 x 1): v itself, generic in S.
bool isVectorNorm(QuantityKind k) { return k == QuantityKind::BetaKin || k == QuantityKind::AlphaDC; }
template <class S>
VecX<S> normVector(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const VecX<S>& z) {
  const MatX<S> v = gMatrix<S>(p, k, L, z, true);
  return VecX<S>(v.col(0));
}

// The symmetric matrix G(z) whose lambda_max gives the quantity (see Phi), generic in S. With
// `as_vector` (beta_Kin, alpha_dC only) the column v instead of G = v^T v.
template <class S>
MatX<S> gMatrix(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const VecX<S>& z,
                bool as_vector) {
  const RobotModel& m = p.robot();
  VecX<S> q = z.head(L.n);
  zeroInvariantAngles(L, q);
  if (k == QuantityKind::AlphaDC) {  // C-bar(theta, theta_dot) - C_pi(theta, theta_dot),  (9)
    const VecX<S> qd = z.segment(L.n, L.nv);
    const VecX<S> pi = z.tail(L.np);
    VecX<S> d = deltaBias<S>(p, L, q, qd, pi, true);
    if (L.np) d = d - p.uncertainty->frictionTorque(pi, qd, nullptr);  // Coulomb: sign(theta_dot)
    const MatX<S> v = d;
    return as_vector ? v : gram(v);
  }
  const bool jacobian = k == QuantityKind::AlphaJ || k == QuantityKind::AlphaJI;
  const int jframe = jacobian ? localJacobianFrame(m) : -1;  // J^T J in a body frame where that is exact
  const bool local_tip = k == QuantityKind::BetaKin && translationalRows(m).size() == 3 && m.dof() >= 2;
  const bool needs_frames =
      !(k == QuantityKind::AlphaM || k == QuantityKind::AlphaM1 || k == QuantityKind::AlphaM2) && jframe < 0 && !local_tip;
  ChainFrames<S> F;
  if (needs_frames) F = forwardKinematics<S>(m, q);
  auto actualBodies = [&]() {
    if (L.np == 0) return nominalBodies<S>(m);
    return p.uncertainty->bodies<S>(m, VecX<S>(z.tail(L.np)));
  };
  switch (k) {
    case QuantityKind::AlphaM: return massMatrixLocal(m, q, nominalBodies<S>(m));
    case QuantityKind::AlphaM2: return MatX<S>(-massMatrixLocal(m, q, actualBodies()));
    case QuantityKind::AlphaJ: return gram(jframe >= 0 ? taskJacobianLocal(m, q, jframe) : taskJacobian(m, F));
    case QuantityKind::AlphaJI: return MatX<S>(-gram(jframe >= 0 ? taskJacobianLocal(m, q, jframe) : taskJacobian(m, F)));
    case QuantityKind::BetaKin: {
      const std::vector<int> rows = translationalRows(m);
      if (local_tip) {  // ||x|| whole: any frame gives it
        const MatX<S> v = tipPositionLocal(m, q, middleBody(m));
        return as_vector ? v : gram(v);
      }
      MatX<S> v(static_cast<Eigen::Index>(rows.size()), 1);
      for (size_t r = 0; r < rows.size(); ++r) v(static_cast<Eigen::Index>(r), 0) = F.p_tip(rows[r]);
      return as_vector ? v : gram(v);
    }
    case QuantityKind::AlphaM1: {  // X = M_pi^-1 M-bar - I,  (8)
      const std::vector<RelFrame<S>> step = jointSteps(m, q, 1);
      if constexpr (std::is_same_v<S, Interval> || std::is_same_v<S, IDual>) {
        // enclosures only: floating point (the witnesses, the soundness tests' samples) keeps the
        // direct form below, an independent computation of the same X
        const PayloadSite& site = L.payload;
        if (site.body >= 0) {
          const VecX<S> pi = z.tail(L.np);
          MatX<S> Mbar = massMatrixLocal(m, step, nominalBodies<S>(m)), Mpi = massMatrixLocal(m, step, actualBodies());
          if constexpr (std::is_same_v<S, IDual>) {  // both solves below with the mean-value enclosures
            const VecX<Interval> zc = valueCentre(z);
            VecX<Interval> qc = zc.head(L.n);
            zeroInvariantAngles(L, qc);
            const std::vector<RelFrame<Interval>> step_c = jointSteps(m, qc, 1);
            meetMeanValue(Mbar, massMatrixLocal(m, step_c, nominalBodies<Interval>(m)), z);
            meetMeanValue(Mpi, massMatrixLocal(m, step_c, p.uncertainty->bodies<Interval>(m, VecX<Interval>(zc.tail(L.np)))), z);
          }
          MatX<S> Gw;  // X = -Y P J, where M-bar and I + m G are proved regular
          try {
            const PayloadWoodbury<S> w = payloadWoodbury<S>(p, site, step, pi, Mbar);
            Gw = gram(matMul(matMul(w.Y, payloadP<S>(w.G, pi(p.uncertainty->payloadMass()))), w.J));
          } catch (const std::domain_error&) {
          }
          // and the direct form below: each encloses the same X^T X (this one throws where M_pi is
          // not proved regular either)
          MatX<S> Gd;
          try {
            Gd = gram(solvePreconditioned<S>(Mpi, massMatrixLocal(m, step, differenceBodies<S>(p, pi))));
          } catch (const std::domain_error&) {
            if (Gw.size() == 0) throw;
            return Gw;
          }
          if (Gw.size() == 0) return Gd;
          for (Eigen::Index a = 0; a < Gw.rows(); ++a)
            for (Eigen::Index b = 0; b < Gw.cols(); ++b) Gw(a, b) = meet(Gw(a, b), Gd(a, b));
          return Gw;
        }
      }
      // M_pi^-1 M-bar - I = M_pi^-1 (M-bar - M_pi)
      return gram(solvePreconditioned<S>(massMatrixLocal(m, step, actualBodies()),
                                         massMatrixLocal(m, step, differenceBodies<S>(p, VecX<S>(z.tail(L.np))))));
    }
    case QuantityKind::AlphaDC: break;  // above
  }
  throw std::logic_error("gMatrix: unknown quantity");
}

// The symmetrised midpoint of an interval matrix: the floating-point matrix the eigensolvers see.
Eigen::MatrixXd symmetricMidpoint(const IMatrix& M) {
  const Eigen::MatrixXd Mm = midpoints(M);
  return 0.5 * (Mm + Mm.transpose());
}

// The Householder H = I - 2 u u^T / (u^T u), u = v + s e1 (s the sign of v_0), for a unit vector
// v: exactly orthogonal and symmetric for any non-zero u (the enclosure holds that matrix), its
// first column -s v up to rounding of v (which only costs tightness).
IMatrix householderTo(const Eigen::VectorXd& v) {
  const Eigen::Index n = v.size();
  const double s = v(0) >= 0.0 ? 1.0 : -1.0;
  Eigen::VectorXd u = v;
  u(0) += s;
  VecX<Interval> U(n);
  Interval uu(0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    U(i) = Interval(u(i));
    uu += sqr(U(i));
  }
  const Interval two_over = Interval(2.0) / uu;
  IMatrix H(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) H(i, j) = Interval(i == j ? 1.0 : 0.0) - two_over * U(i) * U(j);
  return H;
}

// The first step of lambdaMaxSecondOrder's deflation, for G = Gc + sum_i D_i t_i with t in T
// (n >= 2): H the Householder of the top eigenvector of Gc's midpoint, every member's H G H in
// B = Bc + sum_i Dh_i t_i (Bc = H Gc H, Dh_i = H D_i H, formed only where T_i is not 0), beta >=
// B_00 and e2 >= ||B_0,rest||^2, and the midpoint's eigenvalues (ascending). ok false where the
// eigensolver fails.
struct TopSplit {
  bool ok = false;
  IMatrix H, Bc, B;
  std::vector<IMatrix> Dh;
  Eigen::VectorXd lc;
  double beta = kInf;
  Interval e2 = Interval(0.0);
  // the trailing blocks, for the deflation's next level (Dh's only where T_i is not 0: the
  // others are never read)
  IMatrix trailingBc() const { return Bc.bottomRightCorner(Bc.rows() - 1, Bc.cols() - 1); }
  std::vector<IMatrix> trailingD(const VecX<Interval>& T) const {
    std::vector<IMatrix> Dt(Dh.size());
    for (size_t i = 0; i < Dh.size(); ++i)
      if (!isZero(T(static_cast<Eigen::Index>(i)))) Dt[i] = Dh[i].bottomRightCorner(Dh[i].rows() - 1, Dh[i].cols() - 1);
    return Dt;
  }
};
TopSplit topSplit(const IMatrix& Gc, const std::vector<IMatrix>& D, const VecX<Interval>& T) {
  TopSplit r;
  const Eigen::Index n = Gc.rows();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(symmetricMidpoint(Gc));
  if (es.info() != Eigen::Success) return r;
  Eigen::VectorXd v = es.eigenvectors().col(n - 1);
  v /= v.norm();
  r.H = householderTo(v);
  r.Bc = mul(mul(r.H, Gc), r.H);
  r.B = r.Bc;
  r.Dh.resize(D.size());
  for (size_t i = 0; i < D.size(); ++i) {
    if (isZero(T(static_cast<Eigen::Index>(i)))) continue;
    r.Dh[i] = mul(mul(r.H, D[i]), r.H);
    for (Eigen::Index a = 0; a < n; ++a)
      for (Eigen::Index b = 0; b < n; ++b) r.B(a, b) += r.Dh[i](a, b) * T(static_cast<Eigen::Index>(i));
  }
  r.beta = r.B(0, 0).hi();
  for (Eigen::Index j = 1; j < n; ++j) {
    const double mg = std::max(r.B(0, j).mag(), r.B(j, 0).mag());
    r.e2 += sqr(Interval(mg));
  }
  r.lc = es.eigenvalues();
  r.ok = true;
  return r;
}

// lambda_max of every symmetric matrix G = Gc + sum_i D_i t_i with t in T (second order; see
// the header). Gc, D_i are interval matrices; returns +inf if no bound can be formed.
//
// An exactly orthogonal Householder H (built from the midpoint's top eigenvector) turns every
// member into H G H = [b e^T; e G'] with b <= beta, ||e|| <= E and lambda_max(G') <= mu, so
//   lambda_max(G) <= lambda_max([beta E; E mu])
// (x^T G x <= beta x0^2 + 2 |x0| E |y| + mu |y|^2 for a unit x = (x0, y)). mu comes from the
// same bound applied to G' = H Gc H + sum_i (H D_i H) t_i restricted to the trailing block, and
// so on down to 1 x 1 (deflation): each level keeps the mean-value structure, so a graded
// matrix whose eigenvalues span many decades (a 6-joint arm's M, from 3 kg m^2 at the shoulder
// to 4e-5 at the flange) is bounded direction by direction, where one absolute perturbation
// radius over the trailing block (Weyl) would swamp its small eigenvalues.
double lambdaMaxSecondOrder(const IMatrix& Gc, const std::vector<IMatrix>& D, const VecX<Interval>& T) {
  const Eigen::Index n = Gc.rows();
  if (n == 1) {
    Interval g = Gc(0, 0);
    for (size_t i = 0; i < D.size(); ++i)
      if (!isZero(T(i))) g += D[i](0, 0) * T(i);
    return g.hi();
  }
  const TopSplit sp = topSplit(Gc, D, T);
  if (!sp.ok) return kInf;
  const IMatrix& B = sp.B;
  const double beta = sp.beta;
  const Interval& e2 = sp.e2;
  // Both bound lambda_max(G'): one perturbation radius over the block (Weyl), and the deflation,
  // which costs more. The deflation is tried only where the block is graded: some of its
  // eigenvalues (at the centre) are far larger in magnitude than its top one l2 and the gap to
  // the top of G, so Weyl's radius, set by the large ones, is poor for l2. And only where
  // Weyl's mu fails to separate G' from beta, or leaves a visible term e^2 / (beta - mu) while
  // lying far above l2 compared with the gap beta - mu. (A matrix without scale disparity, such
  // as alpha_J's J^T J, is left to Weyl: the deflation costs there without gaining.)
  if (!std::isfinite(beta) || !std::isfinite(e2.hi())) return kInf;
  double mu = kInf;
  if (n > 2) {
    try {
      mu = symmetricEigenvalueBounds(IMatrix(B.bottomRightCorner(n - 1, n - 1))).max_upper;
    } catch (const InconclusiveBound&) {  // no Weyl bound (see symmetricEigenvalueBounds): deflate instead
    }
  }
  const Eigen::VectorXd& lc = sp.lc;  // ascending
  const double l2 = lc(n - 2);
  const bool graded = std::max(std::fabs(lc(0)), std::fabs(l2)) > 8.0 * (std::fabs(l2) + std::fabs(lc(n - 1) - l2));
  if (!std::isfinite(mu) ||  // a 1 x 1 block (exact, cheap), or Weyl failed
      (graded && (!(mu < beta) || (e2.hi() > 1e-6 * (beta - mu) * (std::fabs(beta) + std::sqrt(e2.hi())) &&
                                   mu - l2 > 0.5 * (beta - mu))))) {
    mu = tighter(mu, lambdaMaxSecondOrder(sp.trailingBc(), sp.trailingD(T), T));
  }
  if (!std::isfinite(mu)) return kInf;
  // lambda_max <= (beta + mu + sqrt((beta - mu)^2 + 4 e^2)) / 2, increasing in beta, mu, e^2
  const Interval bI(beta), mI(mu);
  const Interval r = (bI + mI + sqrt_nonneg(sqr(bI - mI) + Interval(4.0) * Interval(e2.hi()))) / Interval(2.0);
  return r.hi();
}

// sup over unit w of b . w + w^T G w, for every symmetric G = Gc + sum_i D_i t_i with t in T and
// every b in the interval vector b (second order in G; +inf where no bound forms). With the
// exactly orthogonal Householder H of lambdaMaxSecondOrder (from the midpoint's top eigenvector)
// and x = H w = (x0, y): w^T G w = x^T (H G H) x <= beta x0^2 + 2 E |x0| |y| + mu |y|^2 (beta, E,
// mu as there, mu by Weyl's bound and the deflation on the trailing block) and b . w = (H b) . x
// <= c1 |x0| + c2 |y| (c1 = |(H b)_0|, c2 = ||(H b)_rest||), so the value is at most the 2 x 2
// trust-region value of ([beta E; E mu], (c1, c2)) over s^2 + t^2 <= 1 (trustRegionUpper). It
// keeps the mean-value structure of G where trustRegionUpper takes G's enclosure, whose width
// over a box of a few milliradians already swamps what b's direction gains.
double trustRegionSecondOrder(const IMatrix& Gc, const std::vector<IMatrix>& D, const VecX<Interval>& T,
                              const IVector& b) {
  const Eigen::Index n = Gc.rows();
  if (n < 2) return kInf;
  const TopSplit sp = topSplit(Gc, D, T);
  if (!sp.ok) return kInf;
  const IMatrix& H = sp.H;
  const double beta = sp.beta;
  const Interval& e2 = sp.e2;
  double mu = kInf;
  try {
    mu = symmetricEigenvalueBounds(IMatrix(sp.B.bottomRightCorner(n - 1, n - 1))).max_upper;
  } catch (const InconclusiveBound&) {  // the deflation below may still bound it
  }
  mu = tighter(mu, lambdaMaxSecondOrder(sp.trailingBc(), sp.trailingD(T), T));
  if (!std::isfinite(mu) || !std::isfinite(beta) || !std::isfinite(e2.hi())) return kInf;
  Interval hb0(0.0), rest2(0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    Interval hb(0.0);
    for (Eigen::Index j = 0; j < n; ++j) hb += H(i, j) * b(j);
    if (i == 0)
      hb0 = hb;
    else
      rest2 += sqr(hb);
  }
  IMatrix M2(2, 2);
  const Interval E = sqrt_nonneg(Interval(e2.hi()));
  M2(0, 0) = Interval(beta);
  M2(1, 1) = Interval(mu);
  M2(0, 1) = M2(1, 0) = Interval(E.hi());
  IVector c(2);
  c << Interval(hb0.mag()), Interval(sqrt_nonneg(rest2).hi());
  return trustRegionUpper(M2, c);
}

// The congruence that lambdaMinRelative and m1Centred scale a symmetric positive definite M by:
// X the inverse of the floating-point Cholesky factor of M's (symmetrised) midpoint, X and X^T as
// point interval matrices, and an upper bound on lambda_max(X^T X) = ||X||^2. False where the
// midpoint is not numerically positive definite or no finite bound forms; any X is exact for
// the identities that use it, which need only that it is non-singular.
struct Congruence {
  IMatrix X, Xt;
  double lXX;
};
// Any finite point X as a Congruence (false where no finite positive bound on ||X||^2 forms).
bool congruenceFrom(const Eigen::MatrixXd& X, Congruence& c) {
  if (!X.allFinite()) return false;
  c.X = toInterval(X);
  c.Xt = toInterval(Eigen::MatrixXd(X.transpose()));
  c.lXX = symmetricEigenvalueBounds(mul(c.Xt, c.X)).max_upper;
  return c.lXX > 0.0 && std::isfinite(c.lXX);
}
bool congruenceOf(const IMatrix& M, Congruence& c) {
  const Eigen::Index n = M.rows();
  const Eigen::LLT<Eigen::MatrixXd> llt(symmetricMidpoint(M));
  if (llt.info() != Eigen::Success) return false;
  return congruenceFrom(llt.matrixL().solve(Eigen::MatrixXd::Identity(n, n)), c);
}

// X M X^T for every M of a box (Congruence c), M in Mbox and in Mc + sum_i D_i t_i (t in T): the
// natural enclosure met with the mean-value one
IMatrix congruentEnclosure(const Congruence& c, const IMatrix& Mc, const IMatrix& Mbox, const std::vector<IMatrix>& D,
                           const VecX<Interval>& T) {
  IMatrix A = mul(mul(c.X, Mbox), c.Xt);
  IMatrix Amv = mul(mul(c.X, Mc), c.Xt);
  for (size_t i = 0; i < D.size(); ++i)
    if (!isZero(T(static_cast<Eigen::Index>(i)))) Amv += mul(mul(c.X, D[i]), c.Xt) * T(static_cast<Eigen::Index>(i));
  for (Eigen::Index a = 0; a < A.rows(); ++a)
    for (Eigen::Index b = 0; b < A.cols(); ++b) A(a, b) = meet(A(a, b), Amv(a, b));
  return A;
}

// A lower bound on lambda_min of every symmetric M over a box, M in Mbox and in Mc + sum_i D_i t_i
// (t in T), relative to the scale of each direction: for any non-singular point matrix X,
// M = S A S^T with S = X^-1 and A = X M X^T, and by Ostrowski's theorem lambda_min(M) = theta
// lambda_min(A) with theta >= lambda_min(S S^T) = 1 / lambda_max(X^T X) when lambda_min(A) > 0. With
// X the inverse of the floating-point Cholesky factor of M's midpoint at the centre, A is close
// to I, and each entry of M's variation is measured against the diagonal of its rows and
// columns: a graded M (a 6-joint arm's, 3 kg m^2 at the shoulder, 4e-5 at the wrist) is proved
// positive definite on boxes where an absolute radius (Weyl) set by the shoulder's entries
// swamps the wrist's eigenvalue. First order in the width (the eigenvectors' turning costs
// theta), so it serves wide boxes; lambdaMaxSecondOrder serves narrow ones. Returns -inf if
// no positive bound is formed.
double lambdaMinRelative(const IMatrix& Mc, const IMatrix& Mbox, const std::vector<IMatrix>& D, const VecX<Interval>& T) {
  Congruence c;
  if (!congruenceOf(Mc, c)) return -kInf;
  const IMatrix A = congruentEnclosure(c, Mc, Mbox, D, T);
  const double lA = symmetricEigenvalueBounds(A).min_lower;  // proves X non-singular when > 0
  if (!(lA > 0.0)) return -kInf;
  return (Interval(lA) / Interval(c.lXX)).lo();
}

// The same lower bound, to second order in the width: with Mc = V diag(lambda) V^T (floating
// point, ascending) take X = diag(s) V^T, s_1^2 = 1 / lambda_1 and s_i^2 = rho / lambda_i (i >= 2),
// rho = lambda_2 / lambda_1, so that s_i <= s_1 and A = X M X^T is near diag(1, rho, ..., rho) at
// the centre: each direction is scaled to its own size, as in lambdaMinRelative, but the smallest
// keeps a gap rho - 1 to the others. Then lambda_min(A) >= -lambdaMaxSecondOrder(-A) (the
// deflation: the eigenvector's turning costs e^2 / gap, not e), and lambda_min(M) >= lambda_min(A)
// / lambda_max(X^T X) by Ostrowski's theorem as above. Where the centre's two smallest
// eigenvalues are close (rho < 2) the gap is too small to gain: -inf, as where no positive
// bound is formed.
double lambdaMinRelativeSecondOrder(const IMatrix& Mc, const std::vector<IMatrix>& D, const VecX<Interval>& T) {
  const Eigen::Index n = Mc.rows();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(symmetricMidpoint(Mc));
  if (es.info() != Eigen::Success) return -kInf;
  const Eigen::VectorXd& lam = es.eigenvalues();
  if (!(lam(0) > 0.0) || !(lam(1) >= 2.0 * lam(0))) return -kInf;
  const double rho = lam(1) / lam(0);
  Eigen::VectorXd s(n);
  s(0) = 1.0 / std::sqrt(lam(0));
  for (Eigen::Index i = 1; i < n; ++i) s(i) = std::min(s(0), std::sqrt(rho / lam(i)));
  Congruence c;
  if (!congruenceFrom(s.asDiagonal() * es.eigenvectors().transpose(), c)) return -kInf;
  const IMatrix negAc = -mul(mul(c.X, Mc), c.Xt);
  std::vector<IMatrix> negDA(D.size());
  for (size_t i = 0; i < D.size(); ++i)
    if (!isZero(T(i))) negDA[i] = -mul(mul(c.X, D[i]), c.Xt);  // others are never read
  const double lA = -lambdaMaxSecondOrder(negAc, negDA, T);  // proves X non-singular when > 0
  if (!(lA > 0.0)) return -kInf;
  return (Interval(lA) / Interval(c.lXX)).lo();
}

Eigen::VectorXd centre(const VecX<Interval>& b) {
  Eigen::VectorXd c(b.size());
  for (int i = 0; i < b.size(); ++i) c(i) = b(i).mid();
  return c;
}

// The variables of a box as interval duals. Only the sides that vary get a derivative slot
// (slot[i], or -1): a fixed variable, or one the quantity does not depend on (theta_1, theta_n
// of VariableLayout), is a constant, so that each operation carries only the live derivatives.
struct DualSlots {
  std::vector<int> slot;
  int count = 0;
  Interval deriv(const IDual& x, int i) const { return slot[i] < 0 ? Interval(0.0) : x.deriv(slot[i]); }
};
// A variable of the box that the quantity's enclosure treats as a constant: fixed in the box, or
// an angle the quantity does not depend on (theta_1, theta_n of VariableLayout).
bool constantIn(const VariableLayout& L, const VecX<Interval>& box, int i) {
  return box(i).lo() == box(i).hi() || (L.drop_first && i == 0) || (L.drop_last && i == L.n - 1);
}
// The widest angle of the box that is not constant in it (constantIn), or -1
int widestFreeAngle(const VariableLayout& L, const VecX<Interval>& box) {
  int widest = -1;
  double w = -1.0;
  for (int i = 0; i < L.n; ++i)
    if (!constantIn(L, box, i) && box(i).width() > w) {
      w = box(i).width();
      widest = i;
    }
  return widest;
}
DualSlots dualSlots(const VariableLayout& L, const VecX<Interval>& box, bool all = false) {
  DualSlots S;
  S.slot.assign(box.size(), -1);
  for (int i = 0; i < static_cast<int>(box.size()); ++i) {
    if (all || !constantIn(L, box, i)) S.slot[i] = S.count++;
  }
  return S;
}
VecX<IDual> dualsOver(const VecX<Interval>& box, const DualSlots& S) {
  VecX<IDual> Z(box.size());
  for (Eigen::Index i = 0; i < box.size(); ++i)
    Z(i) = S.slot[i] < 0 ? IDual(box(i)) : IDual::variable(box(i), S.slot[i], S.count);
  return Z;
}

// A box's centre C (point intervals) and offsets T = box - C, for the mean-value forms
// f(z) in f(C) + sum_i df/dz_i(box) T_i. T_i is [0, 0] for a fixed variable.
struct Centred {
  VecX<Interval> C, T;
};
Centred centredOffsets(const VecX<Interval>& box) {
  const Eigen::VectorXd c = centre(box);
  Centred out{VecX<Interval>(box.size()), VecX<Interval>(box.size())};
  for (Eigen::Index i = 0; i < box.size(); ++i) {
    out.C(i) = Interval(c(i));
    out.T(i) = box(i) - out.C(i);
  }
  return out;
}

// The mean-value form Ac + sum_i D_i T_i of a matrix over a box (Centred's offsets T).
IMatrix meanValueForm(const IMatrix& Ac, const std::vector<IMatrix>& D, const VecX<Interval>& T) {
  IMatrix A = Ac;
  for (size_t i = 0; i < D.size(); ++i)
    if (!isZero(T(static_cast<Eigen::Index>(i)))) A += D[i] * T(static_cast<Eigen::Index>(i));
  return A;
}

// The side whose slope smears a matrix most: the largest w_i max_ab |D_i(a, b)| s_a s_b over the
// sides with w_i >= 0 (w_i the side's width, or 1 where D_i is already a slope times the
// half-width; s a scale per row, 1 by default), the first of equal ones; side -1 where none is.
struct Smear {
  int side = -1;
  double value = -1.0;
};
Smear largestSmear(const std::vector<IMatrix>& D, const Eigen::VectorXd& w, const Eigen::VectorXd* s = nullptr) {
  Smear out;
  for (size_t i = 0; i < D.size(); ++i) {
    const Eigen::Index ii = static_cast<Eigen::Index>(i);
    if (w(ii) < 0.0) continue;
    double g = 0.0;
    for (Eigen::Index a = 0; a < D[i].rows(); ++a)
      for (Eigen::Index b = 0; b < D[i].cols(); ++b) g = std::max(g, s ? D[i](a, b).mag() * (*s)(a) * (*s)(b) : D[i](a, b).mag());
    if (g * w(ii) > out.value) out = {static_cast<int>(i), g * w(ii)};
  }
  return out;
}
// largestSmear's weights for slopes over a box: each side's width, -1 for a fixed one.
Eigen::VectorXd sideWidths(const VecX<Interval>& box) {
  Eigen::VectorXd w(box.size());
  for (Eigen::Index i = 0; i < box.size(); ++i) w(i) = box(i).lo() == box(i).hi() ? -1.0 : box(i).width();
  return w;
}

// A matrix of interval duals in N variables as its value and its partial derivatives D_i.
struct SplitDual {
  IMatrix value;
  std::vector<IMatrix> D;
};
// alpha_M's G = M-bar over a box in first-order affine form (numeric/affine.hpp): every member
// lies in Gc + sum_i D_i u_i with u_i in U_i = [-1, 1] for the box's free angles (their dual
// slots) and U_i = 0 for the fixed ones, the form lambdaMaxSecondOrder takes.
struct AffineMatrix {
  IMatrix Gc;
  std::vector<IMatrix> D;
  VecX<Interval> U;
};
}  // namespace
MatX<IAffine> testing::massMatrixAffine(const RobotModel& m, const VecX<IAffine>& q) {
  return cstab::massMatrixLocal(m, q, nominalBodies<IAffine>(m));
}
MatX<IDual> testing::massMatrixDual(const RobotModel& m, const VecX<IDual>& q) {
  return cstab::massMatrixLocal(m, q, nominalBodies<IDual>(m));
}
namespace {
// M-bar over the box in affine form; with payload_delta, M_pi - M-bar at the box's parameters
AffineMatrix affineMassForm(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box,
                            bool payload_delta = false) {
  const DualSlots S = dualSlots(L, box);
  if (S.count > kMaxDual) throw std::logic_error("affineMassForm: more than kMaxDual free variables");
  const int N = static_cast<int>(box.size());
  VecX<IAffine> z(N);
  for (int i = 0; i < N; ++i) z(i) = S.slot[i] < 0 ? IAffine(box(i)) : IAffine::variable(box(i), S.slot[i], S.count);
  const RobotModel& m = p.robot();
  VecX<IAffine> q = z.head(L.n);
  zeroInvariantAngles(L, q);
  const std::vector<RelFrame<IAffine>> step = jointSteps(m, q, 1);
  std::vector<BodyParams<IAffine>> bodies;
  if (payload_delta) {  // M_pi - M-bar: the payload's point mass alone, on its site's body (L.payload), every other body empty
    const BodyParams<IAffine> empty{IAffine(0.0), Vec3<IAffine>::Constant(IAffine(0.0)), Mat3<IAffine>::Constant(IAffine(0.0))};
    bodies.assign(m.joints.size(), empty);
    const PayloadSite& site = L.payload;
    const BodyParams<IAffine> point = p.uncertainty->payloadPoint(VecX<IAffine>(z.tail(L.np)));
    bodies[static_cast<size_t>(site.body)] = transformParams(point, detail::cast3<IAffine>(site.R), detail::cast3<IAffine>(site.p));
  } else {
    bodies = nominalBodies<IAffine>(m);
  }
  const MatX<IAffine> G = massMatrixLocal(m, step, bodies);
  const Eigen::Index n = G.rows();
  AffineMatrix out{IMatrix(n, n), std::vector<IMatrix>(N, IMatrix::Constant(n, n, Interval(0.0))), VecX<Interval>(N)};
  for (int i = 0; i < N; ++i) out.U(i) = S.slot[i] < 0 ? Interval(0.0) : Interval(-1.0, 1.0);
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b < n; ++b) {
      if (!G(a, b).isFinite()) throw std::domain_error("affineMassForm: the form overflowed");
      out.Gc(a, b) = Interval(G(a, b).c) + G(a, b).remainder();
      for (int i = 0; i < N; ++i)
        if (S.slot[i] >= 0) out.D[i](a, b) = Interval(G(a, b).coeff(S.slot[i]));
    }
  return out;
}

SplitDual splitDual(const MatX<IDual>& GD, const DualSlots& S) {
  const int N = static_cast<int>(S.slot.size());
  SplitDual out{IMatrix(GD.rows(), GD.cols()), std::vector<IMatrix>(N, IMatrix(GD.rows(), GD.cols()))};
  for (Eigen::Index a = 0; a < GD.rows(); ++a)
    for (Eigen::Index b = 0; b < GD.cols(); ++b) {
      out.value(a, b) = GD(a, b).v;
      for (int i = 0; i < N; ++i) out.D[i](a, b) = S.deriv(GD(a, b), i);
    }
  return out;
}

// chainLambdaMinFloor's proof at one lam (see the header), for the quadratic form
// sum_b w_b^T I_b w_b with w_b = w_{b-1} + a_b t_b body b's angular velocity in its own frame and
// I_b = inertia[b] (a central inertia, or mu_b I). P = P_k in body k's frame bounds below what
// bodies k+1..n contribute, given w_k. Eliminating joint k's rate t from (w + a t)^T Q (w + a t) -
// lam t^2 (Q = I_k + P, w = w_{k-1} in body k's axes) needs the pivot d = a^T Q a - lam > 0 and
// leaves w^T T w, T = Q - Q a a^T Q / d; in body k-1's frame that is Ro Rot_a(theta_k) T
// Rot_a(theta_k)^T Ro^T. Any L = alpha I + (beta - alpha) a a^T with T - L >= 0 commutes with Rot_a,
// so P_{k-1} = Ro L Ro^T bounds it below at every theta_k; the elimination is monotone in P, so the
// bound carries down the chain, and the last pivot (joint 1, w_0 = 0) > 0 proves the form - lam
// ||t||^2 >= 0. alpha and beta come from floating point (the largest next pivot along joint k-1's
// axis, over a scan of the split delta in [A - alpha I, t; t^T, tau - beta] >= 0 with tau - beta =
// delta, alpha = lambda_min(A - t t^T / delta), in a basis (E, a)); T - L >= 0 is proved in
// interval arithmetic, as every pivot is. Joint free_axis's rate carries no - lam t^2: the form
// then proves K - lam diag(1, .., 0, .., 1) >= 0, the Schur complement without that axis >= lam I.
//
// With `angles` (a box's joint angles), a joint k >= 1 whose range is [c - h, c + h] with h <= pi/4
// may instead take a bound for that range only: in the basis (E, a), T >= diag(X, beta) with X = A
// - t t^T / delta (proved as above), and for |theta - c| <= h, Rot(theta - c) X Rot(theta - c)^T >=
// X - g(h) r I, r the norm of X's traceless part (which turns by 2 (theta - c); cos 2 s D_c + sin 2 s
// D_c' >= D_c - (1 - cos 2 h + sin 2 h) r I), so P_{k-1} = Ro Rot_a(c) L' Rot_a(c)^T Ro^T with L' =
// E (X - g r I) E^T + beta a a^T. It keeps the anisotropy that the invariant L gives up, at a cost
// of O(h). Or T itself, turned: Rot(s) T Rot(s)^T >= T - rho I for |s| <= h, rho = 2 r_A sin h +
// 2 sin(h / 2) ||t|| (r_A the norm of A's traceless part), which gives up no split at all, so
// P_{k-1} = Ro Rot_a(c) (T - rho I) Rot_a(c)^T Ro^T; the larger next pivot chooses between the
// three. `scan` is the number of deltas tried,
// up to cap |tau| (tau = a^T T a < 0 for lam > 0): the largest next pivot alone is a greedy
// choice, and a large delta that serves it (the next axis perpendicular to a) leaves beta = tau -
// delta, along a, far below what the joints further in can make up for.
bool chainFloorHolds(const RobotModel& m, const std::vector<IMatrix>& inertia, double lam, int free_axis = -1,
                     const VecX<Interval>* angles = nullptr, int scan = 257, double cap = kInf, double free_weight = 0.0) {
  const int n = m.dof();
  IMatrix P = IMatrix::Constant(3, 3, Interval(0.0));
  for (int k = n - 1; k >= 0; --k) {
    const Eigen::Vector3d& ad = m.joints[static_cast<size_t>(k)].axis;
    const IMatrix a = toInterval(Eigen::MatrixXd(ad));
    const IMatrix Q = P + inertia[static_cast<size_t>(k)];
    const IMatrix Qa = mul(Q, a);
    const Interval d = a(0, 0) * Qa(0, 0) + a(1, 0) * Qa(1, 0) + a(2, 0) * Qa(2, 0) - Interval(lam) * Interval(k == free_axis ? free_weight : 1.0);
    if (!(d.lo() > 0.0)) return false;
    if (k == 0) return true;
    IMatrix T(3, 3);
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) T(j, i) = T(i, j) = Q(i, j) - Qa(i, 0) * Qa(j, 0) / d;
    const Eigen::Matrix3d Tm = symmetricMidpoint(T);
    const Eigen::Vector3d e1 = ad.unitOrthogonal(), e2 = ad.cross(e1);
    Eigen::Matrix<double, 3, 2> E;
    E << e1, e2;
    const Eigen::Matrix2d A = E.transpose() * Tm * E;
    const Eigen::Vector2d t = E.transpose() * Tm * ad;
    const double tau = ad.dot(Tm * ad);
    const Eigen::Matrix3d& Ro = m.joints[static_cast<size_t>(k)].R_origin;
    const double c = (Ro.transpose() * m.joints[static_cast<size_t>(k - 1)].axis).dot(ad), c2 = c * c, s2 = 1.0 - c2;
    const double scale = std::max(std::fabs(tau), A.norm());
    if (!(scale > 0.0) || !std::isfinite(scale)) return false;
    // the box's own range of theta_k, where it is narrow: its centre c, g(h) rounded up, and the
    // next axis in the frame turned by c (in floating point: it only chooses)
    double cen = 0.0, gh = kInf;
    Eigen::Vector2d gE = Eigen::Vector2d::Zero();
    Eigen::Vector3d gn = Eigen::Vector3d::Zero();
    if (angles && std::isfinite((*angles)(k).lo()) && std::isfinite((*angles)(k).hi())) {
      const Interval& th = (*angles)(k);
      cen = th.mid();
      const Interval h(std::max(rnd::up(th.hi() - cen), rnd::up(cen - th.lo())));
      if (h.hi() <= 0.78) {  // below pi/4
        gh = (Interval(1.0) - cos(Interval(2.0) * h) + sin(Interval(2.0) * h)).hi();
        gn = Eigen::AngleAxisd(cen, ad).toRotationMatrix().transpose() * Ro.transpose() *
             m.joints[static_cast<size_t>(k - 1)].axis;
        gE = E.transpose() * gn;
      }
    }
    double best = -kInf, alpha = 0.0, beta = 0.0;
    bool ranged = false, keep = false;
    Eigen::Matrix2d X = Eigen::Matrix2d::Zero();
    // T itself, turned over the range: for |s| <= h, Rot(s) T Rot(s)^T - T has E-block norm 2 r_A
    // |sin s| (A's traceless part turns by 2 s) and off-diagonal t - Rot(s) t of norm 2 |sin(s/2)|
    // ||t||, so Rot(s) T Rot(s)^T >= T - rho I, rho = 2 r_A sin h + 2 sin(h/2) ||t||: no split
    double rho_f = kInf;
    if (std::isfinite(gh)) {
      const double hf = std::max((*angles)(k).hi() - cen, cen - (*angles)(k).lo());
      rho_f = 2.0 * std::sqrt(0.25 * (A(0, 0) - A(1, 1)) * (A(0, 0) - A(1, 1)) + A(0, 1) * A(0, 1)) * std::sin(hf) +
              2.0 * std::sin(0.5 * hf) * t.norm();
      const double v = gn.dot(Tm * gn) - rho_f;
      if (v > best) {
        best = v;
        keep = true;
      }
    }
    for (int i = 0; i < scan; ++i) {  // delta from 1e-12 to 1e4 times the scale
      const double delta = scale * std::pow(10.0, -12.0 + 16.0 * i / std::max(1, scan - 1));
      const Eigen::Matrix2d Xd = A - t * t.transpose() / delta;
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(Xd);
      const double al = es.eigenvalues()(0);
      const double be = tau - delta;
      if (delta > cap * std::fabs(tau)) break;
      if (al * s2 + be * c2 > best) {
        best = al * s2 + be * c2;
        alpha = al;
        beta = be;
        ranged = keep = false;
      }
      if (std::isfinite(gh)) {  // X - g r I, r = (l_max - l_min) / 2, along the next axis
        const double r = 0.5 * (es.eigenvalues()(1) - al);
        const double v = gE.dot(Xd * gE) - gh * r * gE.squaredNorm() + be * c2;
        if (v > best) {
          best = v;
          beta = be;
          X = Xd;
          ranged = true;
          keep = false;
        }
      }
    }
    const IMatrix aat = mul(a, IMatrix(a.transpose()));
    const IMatrix EI = toInterval(Eigen::MatrixXd(E));
    // Rot_a(c) with cos c and sin c enclosed: an enclosure of the exact turn by c
    const auto turnByCentre = [&]() {
      const Interval cc = cos(Interval(cen)), sc = sin(Interval(cen));
      IMatrix Rc = aat;  // a a^T + cos c (I - a a^T) + sin c [a]x
      const IMatrix ax = toInterval(Eigen::MatrixXd(detail::skew(Vec3<double>(ad))));
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) Rc(i, j) += cc * (Interval(i == j ? 1.0 : 0.0) - aat(i, j)) + sc * ax(i, j);
      return IMatrix(mul(toInterval(Eigen::MatrixXd(Ro)), Rc));
    };
    if (keep) {
      // rho in interval arithmetic over every symmetric member of T: A's off-diagonal entries
      // hulled, h and sin rounded outward
      const IMatrix AI = mul(mul(IMatrix(EI.transpose()), T), EI);
      const IMatrix tI = mul(mul(IMatrix(EI.transpose()), T), a);
      const Interval a01 = hull(AI(0, 1), AI(1, 0));
      const Interval rA = sqrt(sqr((AI(0, 0) - AI(1, 1)) / Interval(2.0)) + sqr(a01));
      const Interval tn = sqrt(sqr(tI(0, 0)) + sqr(tI(1, 0)));
      const Interval& th = (*angles)(k);
      const Interval h(std::max(rnd::up(th.hi() - cen), rnd::up(cen - th.lo())));
      const Interval rho = Interval(2.0) * rA * sin(h) + Interval(2.0) * sin(h / Interval(2.0)) * tn;
      IMatrix Tr = T;
      for (int i = 0; i < 3; ++i) Tr(i, i) -= Interval(rho.hi());
      const IMatrix RoR = turnByCentre();
      P = mul(mul(RoR, Tr), IMatrix(RoR.transpose()));
      continue;
    }
    if (!ranged) {
      alpha -= 1e-9 * scale;  // a margin for T - L's proof
      beta -= 1e-9 * scale;
      IMatrix L = toInterval(Eigen::MatrixXd(Eigen::Matrix3d::Identity() * alpha));
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) L(i, j) += (Interval(beta) - Interval(alpha)) * aat(i, j);
      if (!(symmetricEigenvalueBounds(IMatrix(T - L)).min_lower >= 0.0)) return false;
      const IMatrix RoI = toInterval(Eigen::MatrixXd(Ro));
      P = mul(mul(RoI, L), IMatrix(RoI.transpose()));
      continue;
    }
    X(0, 1) = X(1, 0) = 0.5 * (X(0, 1) + X(1, 0));  // symmetric, for r below
    X -= 1e-9 * scale * Eigen::Matrix2d::Identity();
    beta -= 1e-9 * scale;
    // T >= D = E X E^T + beta a a^T, proved; then Rot_a(theta) D Rot_a(theta)^T >= Rot_a(c) L'
    // Rot_a(c)^T over the range, with r >= the norm of X's traceless part
    IMatrix D = mul(mul(EI, toInterval(Eigen::MatrixXd(X))), IMatrix(EI.transpose()));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) D(i, j) += Interval(beta) * aat(i, j);
    if (!(symmetricEigenvalueBounds(IMatrix(T - D)).min_lower >= 0.0)) return false;
    const Interval r = sqrt(sqr((Interval(X(0, 0)) - Interval(X(1, 1))) / Interval(2.0)) + sqr(Interval(0.5 * (X(0, 1) + X(1, 0)))));
    if (X(0, 1) != X(1, 0)) return false;  // symmetric by construction; else r would not bound it
    const IMatrix EEt = mul(EI, IMatrix(EI.transpose()));
    IMatrix Lr = D;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Lr(i, j) -= Interval(gh) * r * EEt(i, j);
    const IMatrix RoR = turnByCentre();
    P = mul(mul(RoR, Lr), IMatrix(RoR.transpose()));
  }
  return true;
}
}  // namespace

namespace {
// every joint revolute about a coordinate axis (+-1 in one entry, exactly): Rot_a a = a, a a^T is
// exact, and the basis E of chainFloorHolds is exactly orthonormal
bool chainAxesExact(const RobotModel& m) {
  for (const ChainJoint& j : m.joints) {
    const Eigen::Vector3d& a = j.axis;
    const int ones = (std::fabs(a(0)) == 1.0) + (std::fabs(a(1)) == 1.0) + (std::fabs(a(2)) == 1.0);
    const int zeros = (a(0) == 0.0) + (a(1) == 0.0) + (a(2) == 0.0);
    if (j.kind != JointKind::Revolute || ones != 1 || zeros != 2) return false;
  }
  return true;
}
}  // namespace

double chainLambdaMinFloor(const RobotModel& m, const std::vector<Mat3<Interval>>& central_inertias, bool inertias_psd,
                           int free_axis, double corner) try {
  const int n = m.dof();
  if (n == 0 || static_cast<int>(central_inertias.size()) != n || free_axis >= n || (free_axis >= 0 && n < 2)) return 0.0;
  if (!chainAxesExact(m)) return 0.0;
  // the recursion for K (each body's central inertia, in its frame) and for N (mu_b I)
  std::vector<IMatrix> K(static_cast<size_t>(n)), N(static_cast<size_t>(n));
  bool with_N = true;
  for (int b = 0; b < n; ++b) {
    K[static_cast<size_t>(b)] = IMatrix(central_inertias[static_cast<size_t>(b)]);
    double lb = -kInf;
    try {
      lb = symmetricEigenvalueBounds(K[static_cast<size_t>(b)]).min_lower;
    } catch (const std::domain_error&) {
    }
    if (!(lb >= 0.0)) {
      // N needs every body's kinetic energy >= 0, as in globalLambdaMin: a singular inertia (the
      // PUMA's link 1) counts as 0 where the caller proved every inertia >= 0
      with_N = with_N && inertias_psd && std::isfinite(lb);
      lb = 0.0;
    }
    N[static_cast<size_t>(b)] = toInterval(Eigen::MatrixXd(Eigen::Matrix3d::Identity() * lb));
  }
  // the largest lam that the recursion proves, by bisection below the last diagonal entry (an
  // upper bound on lambda_min); a bound that does not form is not proved
  auto largest = [&](const std::vector<IMatrix>& I) {
    const Eigen::Vector3d& an = m.joints[static_cast<size_t>(n - 1)].axis;
    double hi0 = (an.transpose() * symmetricMidpoint(I[static_cast<size_t>(n - 1)]) * an)(0, 0);
    if (free_axis >= 0) {  // lambda_min(S) <= lambda_max(K) <= trace(K) <= n sum_b trace(I_b)
      hi0 = 0.0;
      for (const IMatrix& Ib : I) hi0 += static_cast<double>(n) * symmetricMidpoint(Ib).trace();
    }
    if (!(hi0 > 0.0) || !std::isfinite(hi0)) return 0.0;
    double out = 0.0;
    // the best over a few caps on the split (chainFloorHolds): on the Panda 0.3 gives K's bound
    // 2.81e-3 where no cap gives 1.87e-3; on the PUMA's complement no cap does best
    for (double cap : {0.1, 0.2, 0.3, 0.5, 1.0, 2.0, kInf}) {
      auto holds = [&](double lam) {
        try {
          // the pencil's weight d / (d + lam) on the free axis, rounded up (it grows with d)
          const double w = corner > 0.0 ? (Interval(corner) / (Interval(corner) + Interval(lam))).hi() : 0.0;
          return chainFloorHolds(m, I, lam, free_axis, nullptr, 257, cap, w);
        } catch (const std::domain_error&) {
          return false;
        }
      };
      double lo = 0.0, hi = hi0;
      if (holds(hi)) lo = hi;
      for (int it = 0; it < 48 && lo < hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (holds(mid) ? lo : hi) = mid;
      }
      out = std::max(out, lo);
    }
    return out;
  };
  const double lo = std::max(largest(K), with_N ? largest(N) : 0.0);
  // the steps' origin rotations are orthogonal only to rounding: a relative margin far above it
  return lo > 0.0 ? rnd::down(lo * (1.0 - 1e-9)) : 0.0;  // (rnd::down(0) is below 0)
} catch (const std::domain_error&) {  // an eigenvalue bound that did not form: no floor
  return 0.0;
}

double chainLambdaMinOnBox(const RobotModel& m, const std::vector<Mat3<Interval>>& central_inertias,
                           const VecX<Interval>& angles, double lo, double hi, int steps, double target) try {
  const int n = m.dof();
  if (n == 0 || static_cast<int>(central_inertias.size()) != n || angles.size() < n || !chainAxesExact(m)) return 0.0;
  std::vector<IMatrix> K;
  for (const Mat3<Interval>& I : central_inertias) K.emplace_back(IMatrix(I));
  const VecX<Interval> q = angles.head(n);
  auto holds = [&](double lam) {
    try {
      return chainFloorHolds(m, K, lam, -1, &q, 33, 0.5);
    } catch (const std::domain_error&) {
      return false;
    }
  };
  // as in chainLambdaMinFloor, a relative margin for the origin rotations' rounding: lam is
  // proved, lam (1 - 1e-9) returned (the target is raised to stay above it after the margin)
  const double margin = 1.0 - 1e-9;
  lo = std::max(lo, 0.0);
  if (std::isfinite(target) && target > 0.0) {
    const double t = target * (1.0 + 4e-9);
    if (t > lo && t <= hi) {
      if (holds(t)) return rnd::down(t * margin);
      hi = t;
    }
  }
  double best = 0.0;
  for (int it = 0; it < steps && lo < hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (holds(mid)) best = lo = mid;
    else hi = mid;
  }
  return best > 0.0 ? rnd::down(best * margin) : 0.0;  // (rnd::down(0) is below 0)
} catch (const std::domain_error&) {
  return 0.0;
}

namespace {
// alpha_M2's use of chainLambdaMinOnBox on a box (a joint with an invariant angle, which the
// layout fixes, counts as free): above `have` (already proved), below lambda_min(M) at the box's
// centre, 1 / enough tried first, so that a box it settles costs one pass.
double chainFloorOnBox(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box, double have, double enough) {
  const int n = p.robot().dof();
  VecX<Interval> q = box.head(n);
  if (L.drop_first) q(0) = Interval(-kInf, kInf);
  if (L.drop_last) q(n - 1) = Interval(-kInf, kInf);
  const double at_centre = quantityAt(p, QuantityKind::AlphaM2, L, centre(box));
  const double hi = at_centre > 0.0 && std::isfinite(at_centre) ? 1.0 / at_centre : 0.0;
  const double target = std::isfinite(enough) && enough > 0.0 ? (Interval(1.0) / Interval(enough)).hi() : 0.0;
  return chainLambdaMinOnBox(p.robot(), L.rotational_inertias, q, have, hi, 5, target);
}
}  // namespace

namespace {

// det(J) at a point in interval arithmetic (Gaussian elimination, partial pivoting on the
// midpoints); an interval that contains 0 means "sign unknown".
Interval detAt(const RobotModel& m, const Eigen::VectorXd& q) {
  VecX<Interval> Q(q.size());
  for (int i = 0; i < q.size(); ++i) Q(i) = Interval(q(i));
  IMatrix A = taskJacobian(m, forwardKinematics<Interval>(m, Q));
  const Eigen::Index n = A.rows();
  Interval det(1.0);
  for (Eigen::Index c = 0; c < n; ++c) {
    Eigen::Index piv = c;
    for (Eigen::Index r = c + 1; r < n; ++r)
      if (std::fabs(A(r, c).mid()) > std::fabs(A(piv, c).mid())) piv = r;
    if (piv != c) {
      A.row(c).swap(A.row(piv));
      det = -det;
    }
    if (A(c, c).contains_zero()) return Interval(-kInf, kInf);
    det = det * A(c, c);
    for (Eigen::Index r = c + 1; r < n; ++r) {
      const Interval f = A(r, c) / A(c, c);
      for (Eigen::Index j = c; j < n; ++j) A(r, j) = A(r, j) - f * A(c, j);
    }
  }
  return det;
}

// A proof that J is singular somewhere in W near z: two points a, b on a short coordinate
// segment through z, with the whole segment's box proved inside W and det J of opposite,
// proved signs at a and b (intermediate value theorem). Returns false when no such pair is
// found (which proves nothing).
bool proveSingularNear(const BoundsProblem& p, const VariableLayout& L, const Eigen::VectorXd& z) {
  const RobotModel& m = p.robot();
  for (double h = 1e-9; h <= 1.1e-2; h *= 10.0)
    for (int i = 0; i < L.n; ++i) {
      Eigen::VectorXd a = z.head(L.n), b = a;
      a(i) -= h;
      b(i) += h;
      VecX<Interval> box(L.n);
      for (int j = 0; j < L.n; ++j) box(j) = Interval(std::min(a(j), b(j)), std::max(a(j), b(j)));
      const Interval da = detAt(m, a), db = detAt(m, b);
      if (!((da.positive() && db.negative()) || (da.negative() && db.positive()))) continue;
      if (p.workspace->classify(box) == BoxClass::Inside) return true;
    }
  return false;
}

Eigen::VectorXd taskX(const RobotModel& m, const Eigen::VectorXd& q) {
  const auto f = forwardKinematics<double>(m, q);
  const std::vector<int> rows = translationalRows(m);
  Eigen::VectorXd x(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) x(i) = f.p_tip(rows[i]);
  return x;
}

// Proven classification of a z box against W x V x Pi (Pi is the box itself).
// The class against W x V of a z box whose theta part has class c against W.
BoxClass withSpeeds(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box, BoxClass c) {
  if (c == BoxClass::Outside || L.nv == 0 || L.inner_speeds) return c;  // inner: the enclosure meets V
  Interval lo2(0.0), hi2(0.0);
  for (int i = 0; i < L.nv; ++i) {
    lo2 += sqr(Interval(box(L.n + i).mig()));
    hi2 += sqr(Interval(box(L.n + i).mag()));
  }
  const Interval s2 = sqr(Interval(p.workspace->maxJointSpeed()));
  if (lo2.lo() > s2.hi()) return BoxClass::Outside;  // every speed in the box is too fast
  if (hi2.hi() > s2.lo()) return BoxClass::Boundary;
  return c;
}
BoxClass classifyZ(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box) {
  return withSpeeds(p, L, box, p.workspace->classify(VecX<Interval>(box.head(L.n))));
}

// Shrinks the speeds of a box to the speed ball's bounding box given the others:
// theta_dot_i^2 <= s^2 - sum_{j != i} mig(theta_dot_j)^2 (outward rounded). Only points outside V
// are removed, so a set of boxes that covered W x V x Pi still does. False when the box misses V.
bool contractToBall(double max_speed, VecX<Interval>& qd) {
  const Interval s2 = sqr(Interval(max_speed));
  for (Eigen::Index i = 0; i < qd.size(); ++i) {
    Interval others(0.0);
    for (Eigen::Index j = 0; j < qd.size(); ++j)
      if (j != i) others += sqr(Interval(qd(j).mig()));
    const double r2 = (s2 - others).hi();
    if (r2 < 0.0) return false;
    const double r = sqrt_nonneg(Interval(r2)).hi();
    Interval& x = qd(i);
    const double lo = std::max(x.lo(), -r), hi = std::min(x.hi(), r);
    if (lo > hi) return false;
    x = Interval(lo, hi);
  }
  return true;
}
bool contractSpeeds(const BoundsProblem& p, const VariableLayout& L, VecX<Interval>& box) {
  if (L.nv == 0) return true;
  VecX<Interval> qd = box.segment(L.n, L.nv);
  if (!contractToBall(p.workspace->maxJointSpeed(), qd)) return false;
  box.segment(L.n, L.nv) = qd;
  return true;
}

// Heuristic local ascent from a witness, staying in the domain (coordinate steps, shrinking).
void localAscent(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, Eigen::VectorXd& z, double& v) {
  double step = 1e-2;
  for (int it = 0; it < 2000 && step > 1e-13; ++it) {
    bool improved = false;
    for (int i = 0; i < z.size(); ++i)
      for (double s : {step, -step}) {
        Eigen::VectorXd t = z;
        t(i) += s;
        if (!inDomain(p, L, t)) continue;
        const double tv = quantityAt(p, k, L, t);
        if (std::isfinite(tv) && tv > v) {
          v = tv;
          z = t;
          improved = true;
        }
      }
    if (!improved) step *= 0.5;
  }
}

struct Box {
  VecX<Interval> b;
  double upper;
  int split;  //!< suggested variable to bisect, or -1
  double size;  //!< sum of the sides scaled to the domain: among equal uppers (+inf), big boxes first
  BoxClass cls;
  int depth;
  std::vector<Interval> slices;  //!< theta_1 slices not proved outside W (classifyOverFirst), else empty
  bool operator<(const Box& o) const { return upper < o.upper || (upper == o.upper && size < o.size); }
};

void fillWitness(const BoundsProblem& p, const VariableLayout& L, const Eigen::VectorXd& z, QuantityResult& r) {
  r.witness_theta = z.head(L.n);
  r.witness_theta_dot = z.segment(L.n, L.nv);
  r.witness_params = z.tail(L.np);
  r.witness_x = taskX(p.robot(), r.witness_theta);
}
}  // namespace

std::string quantityKey(QuantityKind k) {
  switch (k) {
    case QuantityKind::AlphaM: return "alpha_M";
    case QuantityKind::AlphaJI: return "alpha_JI";
    case QuantityKind::AlphaJ: return "alpha_J";
    case QuantityKind::BetaKin: return "beta_Kin";
    case QuantityKind::AlphaM1: return "alpha_M1";
    case QuantityKind::AlphaM2: return "alpha_M2";
    case QuantityKind::AlphaDC: return "alpha_dC";
  }
  return "?";
}

namespace {
// sup over W of ||x||^2 (x: the translational task rows) bounded from W's definition alone: the
// polygon bounds its plane's rows (a convex function of them is largest at a vertex) and the
// height range the height row. +inf when a translational row is bounded by neither.
double xNorm2OverW(const Workspace& w) {
  const double inf = std::numeric_limits<double>::infinity();
  if (!w.hasPolygon()) return inf;
  bool in_u = false, in_v = false, in_h = false;
  for (int row : translationalRows(w.robot())) {
    if (row == w.planeRowU()) in_u = true;
    else if (row == w.planeRowV()) in_v = true;
    else if (w.hasHeight() && row == w.heightRow()) in_h = true;
    else return inf;
  }
  Interval total(polygonNorm2Upper(w.polygon(), in_u, in_v));
  if (in_h) total += hull(sqr(Interval(w.heightLo())), sqr(Interval(w.heightHi())));
  return total.hi();
}
}  // namespace

VariableLayout layoutOf(const BoundsProblem& p, QuantityKind k) {
  VariableLayout L;
  L.n = p.robot().dof();
  const bool uses_pi = k == QuantityKind::AlphaM1 || k == QuantityKind::AlphaM2 || k == QuantityKind::AlphaDC;
  if (uses_pi && p.uncertain()) L.np = p.uncertainty->dim();
  if (k == QuantityKind::AlphaDC) L.nv = L.n;
  L.inner_speeds = k == QuantityKind::AlphaDC && L.nv > 0;
  L.drop_first = firstJointInvariant(p.robot(), k);
  L.drop_last = lastJointInvariant(p, k);
  if (k == QuantityKind::BetaKin) L.x_norm2_over_w = xNorm2OverW(*p.workspace);
  const bool mass_matrix = k == QuantityKind::AlphaM || k == QuantityKind::AlphaM1 || k == QuantityKind::AlphaM2;
  if (mass_matrix || k == QuantityKind::AlphaDC) L.payload = payloadSite(p);  // alpha_dC: its cap on C's quadratic part
  if (mass_matrix) {
    L.nominal_inertias_psd = nominalInertiasPsd(p.robot());
    // a payload only adds to M: lambda_min(M_pi) >= lambda_min(M-bar) >= globalLambdaMin
    // (a payload's mass >= 0 is the parser's rule; checked again, as everything below rests on it)
    const bool below_known = !p.uncertain() || (p.uncertainty->onlyPayloadInBodies() &&
                                                p.uncertainty->box()(p.uncertainty->payloadMass()).lo() >= 0.0);
    if (k != QuantityKind::AlphaM && below_known) {
      const std::vector<BodyParams<Interval>> below = bodiesBelowMpi(p);
      L.lambda_min_floor = globalLambdaMinOf(p.robot(), below);
      try {
        for (const BodyParams<Interval>& b : below) L.rotational_inertias.push_back(centralInertia(b));
      } catch (const std::domain_error&) {  // a body with no central inertia: no such bound
        L.rotational_inertias.clear();
      }
    }
  }
  if (L.drop_first && k == QuantityKind::AlphaDC) {  // (tried on alpha_M1's matrices: no gain)
    L.w_constraints = invariantConstraints(p);
    L.w_multipliers = L.w_constraints.radial || L.w_constraints.height;
  }
  return L;
}

namespace {
// quantityAt and inDomain for a layout computed once (certifyQuantity's hot path)
}  // namespace

double quantityAt(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const Eigen::VectorXd& z) {
  if ((k == QuantityKind::AlphaM1 || k == QuantityKind::AlphaDC) && !p.uncertain()) return 0.0;  // by definition
  const Eigen::MatrixXd G = gMatrix<double>(p, k, L, z);
  double lam;
  if (G.rows() == 1) {
    lam = G(0, 0);
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(G, Eigen::EigenvaluesOnly);
    lam = es.eigenvalues().maxCoeff();
  }
  return phiValue(phiOf(k), lam);
}
bool inDomain(const BoundsProblem& p, const VariableLayout& L, const Eigen::VectorXd& z) {
  if (!p.workspace->contains(z.head(L.n))) return false;
  if (L.nv && z.segment(L.n, L.nv).norm() > p.workspace->maxJointSpeed()) return false;
  if (L.np) {
    const VecX<Interval> P = p.uncertainty->box();
    for (int i = 0; i < L.np; ++i)
      if (!P(i).contains(z(L.n + L.nv + i))) return false;
  }
  return true;
}

double quantityAt(const BoundsProblem& p, QuantityKind k, const Eigen::VectorXd& z) {
  return quantityAt(p, k, layoutOf(p, k), z);
}

double alphaM1WoodburyAt(const BoundsProblem& p, const Eigen::VectorXd& z) {
  const VariableLayout L = layoutOf(p, QuantityKind::AlphaM1);
  const PayloadSite& site = L.payload;
  if (site.body < 0) return std::numeric_limits<double>::quiet_NaN();
  const RobotModel& m = p.robot();
  Eigen::VectorXd q = z.head(L.n);
  zeroInvariantAngles(L, q);
  const std::vector<RelFrame<double>> step = jointSteps(m, q, 1);
  const Eigen::VectorXd pi = z.tail(L.np);
  const PayloadWoodbury<double> w = payloadWoodbury<double>(p, site, step, pi, massMatrixLocal(m, step, nominalBodies<double>(m)));
  const Eigen::MatrixXd X = w.Y * payloadP<double>(w.G, pi(p.uncertainty->payloadMass())) * w.J;
  return Eigen::JacobiSVD<Eigen::MatrixXd>(X).singularValues()(0);
}

bool gMatrixAndDerivatives(const BoundsProblem& p, QuantityKind k, const Eigen::VectorXd& z, Eigen::MatrixXd& G,
                           std::vector<Eigen::MatrixXd>& dG) {
  return gMatrixAndDerivatives(p, k, layoutOf(p, k), z, G, dG);
}

bool gMatrixAndDerivatives(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const Eigen::VectorXd& z,
                           Eigen::MatrixXd& G, std::vector<Eigen::MatrixXd>& dG) {
  const int N = L.size();
  if (N > kMaxDual || z.size() != N) return false;
  if ((k == QuantityKind::AlphaM1 || k == QuantityKind::AlphaDC) && !p.uncertain()) return false;
  VecX<Interval> zb(N);
  for (int i = 0; i < N; ++i) zb(i) = Interval(z(i));
  SplitDual S;
  try {
    const DualSlots slots = dualSlots(L, zb, true);  // a point: every derivative is wanted
    S = splitDual(gMatrix<IDual>(p, k, L, dualsOver(zb, slots)), slots);
  } catch (const std::domain_error&) {
    return false;
  }
  auto mid = [](const IMatrix& A) {
    Eigen::MatrixXd out = A.unaryExpr([](const Interval& x) { return x.mid(); });
    return Eigen::MatrixXd(0.5 * (out + out.transpose()));
  };
  G = mid(S.value);
  dG.clear();
  for (const IMatrix& D : S.D) dG.push_back(mid(D));
  return G.allFinite();
}

bool inDomain(const BoundsProblem& p, QuantityKind k, const Eigen::VectorXd& z) {
  return inDomain(p, layoutOf(p, k), z);
}

VecX<Interval> domainBox(const BoundsProblem& p, QuantityKind k) {
  const VariableLayout L = layoutOf(p, k);
  VecX<Interval> b(L.size());
  b.head(L.n) = p.workspace->limitBox();
  const double s = p.workspace->maxJointSpeed();
  for (int i = 0; i < L.nv; ++i) b(L.n + i) = Interval(-s, s);
  if (L.np) {
    b.tail(L.np) = p.uncertainty->box();
    if (k != QuantityKind::AlphaDC)  // friction does not enter M: fix it, so that nobody splits it
      for (int i = 0; i < L.np; ++i)
        if (p.uncertainty->isFriction(i)) b(L.n + L.nv + i) = Interval(b(L.n + L.nv + i).lo());
  }
  return b;
}

namespace {
constexpr int kMaxVertexDims = 6;  // 64 vertices
constexpr int kSplitWidestAll = -2;  // split suggestion: the widest side, parameters included

// The parameters that vary in `box` when the quantity's supremum over them is attained at a
// vertex of the box: the model is affine in pi there (UncertainModel::affineOver), and
// alpha_M2 = 1 / lambda_min(M_pi) (lambda_min of an affine symmetric matrix is concave, so its
// minimum over the box is at a vertex) or alpha_dC = ||C-bar - C_pi|| (a norm of an affine
// function is convex). Empty otherwise.
std::vector<int> vertexDims(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const VecX<Interval>& box) {
  std::vector<int> out;
  if (L.np == 0 || !(k == QuantityKind::AlphaM2 || k == QuantityKind::AlphaDC)) return out;
  auto varies = [&](int i) { return box(i).lo() != box(i).hi(); };
  auto friction = [&](int i) { return p.uncertainty->isFriction(i - L.n - L.nv); };
  // friction enters C-bar - C_pi affinely whatever the body parameters do (for fixed theta and
  // theta_dot): with the speeds resolved inside the enclosure (upperDcInner) its vertices are
  // cheap. Without, interval evaluation over its range is nearly exact already, and measured on
  // elbow3 its vertices cost more than they save.
  const bool friction_vertices = k == QuantityKind::AlphaDC && L.inner_speeds;
  const bool bodies_affine = p.uncertainty->affineOver(VecX<Interval>(box.tail(L.np)));
  // alpha_dC is convex in each mass separately (UncertainModel::isMass), centres of mass varying
  // or not: a coordinate-wise convex function is largest at a vertex of those coordinates
  auto mass = [&](int i) { return k == QuantityKind::AlphaDC && p.uncertainty->isMass(i - L.n - L.nv); };
  for (int i = L.n + L.nv; i < L.size(); ++i)
    if (varies(i) && (friction(i) ? friction_vertices : bodies_affine || mass(i))) out.push_back(i);
  if (static_cast<int>(out.size()) > kMaxVertexDims) out.clear();
  return out;
}
// Vertex `mask` of the box's sides `dims` (bit j: the upper end of side dims[j]): of a box, or
// of a point z of the box (the other coordinates kept).
VecX<Interval> vertexOf(VecX<Interval> b, const std::vector<int>& dims, unsigned mask) {
  for (size_t j = 0; j < dims.size(); ++j) b(dims[j]) = Interval((mask >> j) & 1u ? b(dims[j]).hi() : b(dims[j]).lo());
  return b;
}
Eigen::VectorXd vertexOf(Eigen::VectorXd z, const VecX<Interval>& b, const std::vector<int>& dims, unsigned mask) {
  for (size_t j = 0; j < dims.size(); ++j) z(dims[j]) = (mask >> j) & 1u ? b(dims[j]).hi() : b(dims[j]).lo();
  return z;
}

double upperCore(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const VecX<Interval>& box,
                 bool second_order, int* split_dim, double enough = -kInf, bool woodbury_mass = true,
                 bool affine_m2 = true);

// The branches of the Coulomb law over the box, one sign vector each (alpha_dC with friction):
// sign(theta_dot_j) is +1, -1 or, at rest, any value of [-1, 1]. The quantity is a norm of a
// function affine in that value, so its supremum over [-1, 1] is at -1 or +1; the branches of
// a box are the signs its theta_dot_j can take (0 included, the value the point evaluation uses
// at rest), and on each the function is smooth: the second-order form applies. With
// `omit_rest`, a joint whose speeds take both signs gets only the branches +1 and -1, for
// callers that bound each branch's smooth function over all of qd: at rest the function is
// their midpoint, so its norm is at most the larger of theirs.
std::vector<Eigen::VectorXd> coulombBranches(const BoundsProblem& p, const VecX<Interval>& qd, bool omit_rest = false) {
  std::vector<Eigen::VectorXd> out;
  if (qd.size() == 0 || !p.uncertain()) return out;
  out.push_back(Eigen::VectorXd::Zero(qd.size()));
  for (int j : p.uncertainty->frictionJoints()) {
    const Interval v = qd(j);
    std::vector<double> signs;
    if (v.hi() > 0.0) signs.push_back(1.0);
    if (v.lo() < 0.0) signs.push_back(-1.0);
    if (v.contains(0.0) && !(omit_rest && v.lo() < 0.0 && v.hi() > 0.0)) signs.push_back(0.0);
    std::vector<Eigen::VectorXd> next;
    for (const Eigen::VectorXd& b : out)
      for (double sg : signs) {
        Eigen::VectorXd c = b;
        c(j) = sg;
        next.push_back(c);
      }
    out.swap(next);
  }
  return out;
}

// The tip's position in the base frame, from the tip inwards: p <- p_origin + R_origin Rot(axis,
// q) p, the rotation applied to the vector (Rodrigues) rather than composed into frames. Exact in
// real arithmetic like forwardKinematics' p_tip, but its natural interval enclosure is far
// wider on wide boxes (docs/bounds.md: forwardKinematics in the contraction
// saved boxes on elbow3 and the PUMA's alpha_M but cost the PUMA's alpha_M2 throughput).
template <class S> Vec3<S> tipPositionInwards(const RobotModel& m, const VecX<S>& q) {
  Vec3<S> p = detail::cast3<S>(m.p_tip);
  for (int k = m.dof() - 1; k >= 0; --k) {
    const ChainJoint& j = m.joints[k];
    const Vec3<S> a = detail::cast3<S>(j.axis);
    Vec3<S> v;
    if (j.kind == JointKind::Revolute) {
      using std::cos;
      using std::sin;
      const Vec3<S> ap = detail::cross(a, p);
      v = p + ap * sin(q(k)) + detail::cross(a, ap) * (S(1.0) - cos(q(k)));
    } else {
      v = p + a * q(k);
    }
    p = detail::mul(detail::cast3<S>(j.R_origin), v) + detail::cast3<S>(j.p_origin);
  }
  return p;
}

// W's theta_1-invariant constraint functions g in [lo, hi] (InvariantConstraints: rho^2 and the
// height of the tip), from the tip's position over a box (xb, with dual slots) and at its centre
// (xc)
struct InvariantG {
  IDual over;
  Interval at_c, range;
  bool lower = true;  //!< false: the lower end is vacuous (rho^2 >= 0)
};
std::vector<InvariantG> invariantG(const InvariantConstraints& ic, const Vec3<IDual>& xb_base, const Vec3<Interval>& xc_base) {
  const Vec3<IDual> xb = toInvariantFrame(ic, xb_base);
  const Vec3<Interval> xc = toInvariantFrame(ic, xc_base);
  std::vector<InvariantG> gs;
  if (ic.radial)
    gs.push_back({sqr(xb(ic.u)) + sqr(xb(ic.v)), sqr(xc(ic.u)) + sqr(xc(ic.v)), Interval(ic.rho2_min, ic.rho2_max),
                  ic.rho2_min > 0.0});
  if (ic.height) gs.push_back({xb(ic.z), xc(ic.z), Interval(ic.z_lo, ic.z_hi)});
  return gs;
}
}  // namespace

namespace {
// Cuts the variables idx[j] of `box` by a linear form l0 + sum_j a_j (box(idx[j]) - c_j) that
// must lie in `range`: box(idx[s]) - c_s in (range - l0 - sum_{j != s} a_j (box(idx[j]) - c_j)) / a_s
// wherever 0 is not in a_s, one variable after another. The form (a mean-value or an affine form
// about c) holds on every sub-box with the same c and a. False where a cut leaves nothing.
bool cutByLinearForm(const Interval& range, const Interval& l0, const std::vector<Interval>& a, const std::vector<int>& idx,
                     const std::vector<double>& c, VecX<Interval>& box) {
  const size_t ns = idx.size();
  for (size_t s = 0; s < ns; ++s) {
    if (a[s].contains_zero()) continue;
    Interval rest = l0;
    for (size_t r = 0; r < ns; ++r)
      if (r != s) rest += a[r] * (box(idx[r]) - Interval(c[r]));
    const Interval x = Interval(c[s]) + (range - rest) / a[s];
    const double lo = std::max(box(idx[s]).lo(), x.lo()), hi = std::min(box(idx[s]).hi(), x.hi());
    if (!(lo <= hi)) return false;
    box(idx[s]) = Interval(lo, hi);
  }
  return true;
}

// W's theta_1-invariant constraints on the affine form of the tip (tipAffineForm) over the box
// `q` of angles it was built on, y = y0 + sum_i g_i t_i + r in the constraints' frame, t = theta -
// x.c. Each constraint is a linear form d . y in [lo, hi] that every configuration of W
// satisfies: the height, y's row z, in [z_lo, z_hi]; and for rho^2 <= rho2_max, with any direction
// d of the radial plane, d . y <= ||d|| rho <= ||d|| rho_max (Cauchy-Schwarz), d being the
// direction of y0's radial part (near the nearest point of a thin box's zonotope). Each form cuts
// q (cutByLinearForm, as contractByInvariantW's mean-value form does, here with thin
// coefficients): false where no configuration of the box meets one. rho^2 >= rho2_min by the
// interval hull of the radial pair.
bool affineContractInvariantW(const InvariantConstraints& ic, const AffineTip& x, VecX<Interval>& q) {
  const Mat3<Interval> Rj = ic.in_joint_frame ? ic.to_joint : detail::cast3<Interval>(Eigen::Matrix3d(Eigen::Matrix3d::Identity()));
  const Vec3<Interval> y0 = toInvariantFrame(ic, x.x0), yr = detail::mul(Rj, x.r);
  std::vector<int> idx;  // the angles of width > 0
  std::vector<double> c;
  std::vector<Vec3<Interval>> yg;
  for (int i = 0; i < static_cast<int>(x.g.size()); ++i)
    if (q(i).lo() != q(i).hi()) {
      idx.push_back(i);
      c.push_back(x.c(i));
      yg.push_back(detail::mul(Rj, x.g[static_cast<size_t>(i)]));
    }
  // f(y) = l0 + sum_j a_j t_j for a linear f (d . y, or one row of y), and its range over q
  struct Linear {
    Interval l0, total;
    std::vector<Interval> a;
  };
  auto linear = [&](auto f) {
    Linear l{f(y0) + f(yr), Interval(0.0), std::vector<Interval>(idx.size())};
    l.total = l.l0;
    for (size_t j = 0; j < idx.size(); ++j) {
      l.a[j] = f(yg[j]);
      l.total += l.a[j] * (q(idx[j]) - Interval(c[j]));
    }
    return l;
  };
  auto along = [](const Vec3<Interval>& d) {
    return [d](const Vec3<Interval>& v) { return d(0) * v(0) + d(1) * v(1) + d(2) * v(2); };
  };
  auto row = [](int r) { return [r](const Vec3<Interval>& v) { return v(r); }; };
  auto contract = [&](const Vec3<Interval>& d, const Interval& range) {
    const Linear l = linear(along(d));
    if (l.total.lo() > range.hi() || l.total.hi() < range.lo()) return false;
    if (range.lo() <= l.total.lo() && l.total.hi() <= range.hi()) return true;  // satisfied over the box
    return cutByLinearForm(range, l.l0, l.a, idx, c, q);
  };
  auto unit = [](int row) {
    Vec3<Interval> e = Vec3<Interval>::Constant(Interval(0.0));
    e(row) = Interval(1.0);
    return e;
  };
  if (ic.height && !contract(unit(ic.z), Interval(ic.z_lo, ic.z_hi))) return false;
  if (ic.radial) {
    const double du = y0(ic.u).mid(), dv = y0(ic.v).mid();
    if (du != 0.0 || dv != 0.0) {
      Vec3<Interval> d = Vec3<Interval>::Constant(Interval(0.0));
      d(ic.u) = Interval(du);
      d(ic.v) = Interval(dv);
      const Interval dmax = sqrt_nonneg(sqr(d(ic.u)) + sqr(d(ic.v))) * sqrt_nonneg(Interval(ic.rho2_max));
      if (!contract(d, Interval(-dmax.hi(), dmax.hi()))) return false;
    }
    if (ic.rho2_min > 0.0 && (sqr(linear(row(ic.u)).total) + sqr(linear(row(ic.v)).total)).hi() < ic.rho2_min) return false;
  }
  return true;
}
}  // namespace

bool contractByInvariantW(const BoundsProblem& p, const InvariantConstraints& ic, int n, VecX<Interval>& box,
                          bool* unresolved) {
  if (unresolved) *unresolved = false;
  if (!ic.radial && !ic.height) return true;
  std::vector<int> th;  // dual slot -> angle: those of width > 0 (theta_1 excluded: g does not depend on it)
  for (int i = 1; i < n; ++i)
    if (box(i).lo() != box(i).hi()) th.push_back(i);
  const int ns = static_cast<int>(th.size());
  if (ns == 0 || ns > kMaxDual) {
    if (unresolved) *unresolved = true;  // not examined
    return true;
  }
  VecX<IDual> qb(n);
  VecX<Interval> qc(n);
  std::vector<double> c(ns);
  for (int i = 0; i < n; ++i) {
    qb(i) = IDual(box(i));
    qc(i) = box(i);
  }
  qb(0) = IDual(0.0);  // invariant: see invariantConstraints
  qc(0) = Interval(0.0);
  for (int s = 0; s < ns; ++s) {
    c[s] = box(th[s]).mid();
    qb(th[s]) = IDual::variable(box(th[s]), s, ns);
    qc(th[s]) = Interval(c[s]);
  }
  bool open = false;  // a constraint not proved satisfied
  for (const InvariantG& g : invariantG(ic, tipPositionInwards<IDual>(p.robot(), qb), tipPositionInwards<Interval>(p.robot(), qc))) {
    if (g.over.v.lo() > g.range.hi() || g.over.v.hi() < g.range.lo()) return false;  // proved outside W
    if (g.range.lo() <= g.over.v.lo() && g.over.v.hi() <= g.range.hi()) continue;     // proved satisfied
    if (unresolved) *unresolved = true;
    open = true;
    std::vector<Interval> G(static_cast<size_t>(ns));
    for (int s = 0; s < ns; ++s) G[static_cast<size_t>(s)] = g.over.deriv(s);
    if (!cutByLinearForm(g.range, g.at_c, G, th, c, box)) return false;
  }
  if (open) {  // and the affine form of the tip over the contracted box
    VecX<Interval> q = box.head(n);
    q(0) = Interval(0.0);
    if (!affineContractInvariantW(ic, tipAffineForm(p.robot(), q), q)) return false;
    for (int i = 1; i < n; ++i) box(i) = q(i);
  }
  return true;
}

namespace {

// alpha_dC with the speeds resolved inside the enclosure (VariableLayout::inner_speeds).
// Without friction, C-bar - C_pi is a quadratic form in theta_dot plus gravity's part,
//   v(theta, theta_dot) = sum_{a <= b} theta_dot_a theta_dot_b c_ab(theta) + g(theta),
// so each box computes, once per vertex of its body parameters, c_ab and g at the centre
// theta_c and their derivatives over the box's theta (interval duals; deltaBiasCoefficients,
// the Christoffel form through composite inertias, in body frames and in the base frame,
// intersected). For theta_dot in a
// sub-box S of the speed ball and t = theta - theta_c in T, by the mean-value theorem
//   dv/dt_s           in sum_{a <= b} S_a S_b dc_ab/dtheta_s(box) + dg/dtheta_s(box),
//   dv/dtheta_dot_a   in sum_b (1 + [a = b]) S_b c_ab(box) - d friction / dtheta_dot_a,
//   v                 in sum S_a S_b c_ab(box) + g(box) - friction(S),
// and ||v||^2 <= ||v(theta_c, s_c)||^2 + sum over all variables of (offset) 2 sum_j v_j dv_j
// (normSquaredSecondOrder's form), on each branch of the Coulomb law and at each vertex of the
// friction parameters (the norm of a function affine in them is convex). One sub-box costs a
// few hundred interval operations instead of a bias-force evaluation, so a small best-first
// search over sub-boxes of the ball runs inside each box: until its bound is at most `enough`,
// or theta's offsets smear the top sub-box more than its speeds do (the box must be split in
// theta: `split_dim`), or 2048 sub-boxes. The result, the largest bound left, is an upper bound
// of ||v|| over the box intersected with V. `hint` receives the sub-box centre of largest value
// (theta_dot and parameters; theta is the box centre's) as a witness candidate.
// W's theta_1-invariant constraints h <= 0 that a box may violate (those not proved satisfied
// over it): h at the box centre and dh/dz_i over the box (zero for the variables it does not
// depend on), for the multiplier bounds (VariableLayout::w_multipliers). Empty unless the layout
// asks for them.
struct ActiveConstraint {
  Interval hc;
  std::vector<Interval> dh;  // [z index]
};
// th: dual slot -> theta index and qb: theta over the box with those slots (upperDcInner's)
std::vector<ActiveConstraint> activeConstraints(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box,
                                                const std::vector<int>& th, VecX<IDual> qb) {
  std::vector<ActiveConstraint> out;
  if (!L.w_multipliers) return out;
  const InvariantConstraints& ic = L.w_constraints;
  if (!ic.radial && !ic.height) return out;
  const int n = L.n;
  const int ns = static_cast<int>(th.size());
  // h at the centre in the slot angles only: the others keep their range (theta_n where the
  // quantity drops it, although W's constraints move with it when the tip is off its axis), so
  // that h(z) lies in hc + sum over the slots of dh (z - c) for every z of the box
  VecX<Interval> qc = box.head(n);
  for (int i : th)
    if (i < n) qc(i) = Interval(box(i).mid());
  qb(0) = IDual(0.0);  // invariant: see invariantConstraints
  qc(0) = Interval(0.0);
  const ChainFrames<IDual> Fb = forwardKinematics<IDual>(p.robot(), qb);
  const ChainFrames<Interval> Fc = forwardKinematics<Interval>(p.robot(), qc);
  auto add = [&](const IDual& hb, const Interval& hcv) {
    if (!(hb.v.hi() > 0.0)) return;  // proved satisfied over the box
    ActiveConstraint a{hcv, std::vector<Interval>(box.size(), Interval(0.0))};
    for (int s = 0; s < ns; ++s) a.dh[th[s]] = hb.deriv(s);
    out.push_back(std::move(a));
  };
  for (const InvariantG& g : invariantG(ic, Fb.p_tip, Fc.p_tip)) {  // h = g - hi <= 0 and lo - g <= 0
    add(g.over - IDual(g.range.hi()), g.at_c - Interval(g.range.hi()));
    if (g.lower) add(IDual(g.range.lo()) - g.over, Interval(g.range.lo()) - g.at_c);
  }
  return out;
}

// Multipliers mu >= 0 for the active constraints that cancel a gradient g (midpoint estimates,
// over the variables where `use` holds) along theirs: least squares over each single constraint
// and each pair (two meet at a corner of W), those with every mu > 0. Any mu >= 0 is valid; these
// only make the bounds tight.
std::vector<std::vector<double>> multiplierCandidates(const std::vector<double>& g, const std::vector<ActiveConstraint>& active,
                                                      const std::vector<bool>& use) {
  std::vector<std::vector<double>> out;
  const size_t m = active.size();
  auto dot = [&](auto fa, auto fb) {
    double r = 0.0;
    for (size_t i = 0; i < g.size(); ++i)
      if (use[i]) r += fa(i) * fb(i);
    return r;
  };
  auto h = [&](size_t c) { return [&, c](size_t i) { return active[c].dh[i].mid(); }; };
  auto gf = [&](size_t i) { return g[i]; };
  for (size_t a = 0; a < m; ++a) {
    const double hh = dot(h(a), h(a)), fh = dot(gf, h(a));
    if (hh > 0.0 && fh > 0.0) {
      std::vector<double> mu(m, 0.0);
      mu[a] = fh / hh;
      out.push_back(mu);
    }
    for (size_t b = a + 1; b < m; ++b) {
      const double aa = hh, bb = dot(h(b), h(b)), ab = dot(h(a), h(b)), fa = fh, fb = dot(gf, h(b));
      const double det = aa * bb - ab * ab;
      if (!(det > 1e-12 * aa * bb)) continue;
      const double ma = (fa * bb - fb * ab) / det, mb = (fb * aa - fa * ab) / det;
      if (!(ma > 0.0 && mb > 0.0)) continue;
      std::vector<double> mu(m, 0.0);
      mu[a] = ma;
      mu[b] = mb;
      out.push_back(mu);
    }
  }
  return out;
}

struct DcExpansion {
  std::vector<IVector> c, cbox;          // c_ab at theta_c; over the box
  std::vector<std::vector<IVector>> dc;  // [pair][slot]: dc_ab/dz_th[slot] over the box
  IVector g, gbox;
  std::vector<IVector> dg;  // [slot]
};

double upperDcInner(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box, double enough,
                    int* split_dim, Eigen::VectorXd* hint) {
  if (split_dim) *split_dim = -1;
  if (!p.uncertain()) return 0.0;  // the actual robot is the nominal one
  const int n = L.n;
  const double R = p.workspace->maxJointSpeed();
  VecX<Interval> S0 = box.segment(L.n, L.nv);
  if (!contractToBall(R, S0)) return 0.0;  // no speed of the box is in V: nothing to bound
  const Centred ct = centredOffsets(box);
  // parameter vertices: body parameters (the masses; all of them where the model is affine in
  // them) and friction
  std::vector<int> bodyV, fricV;
  const std::vector<int> vdims = vertexDims(p, QuantityKind::AlphaDC, L, box);
  for (int i : vdims) (p.uncertainty->isFriction(i - L.n - L.nv) ? fricV : bodyV).push_back(i);
  // dual slot -> z index: the angles that vary and that the quantity depends on, then the body
  // parameters that vary and are not taken vertex by vertex (centres of mass, inertias), so that
  // their widths enter the mean-value forms (second order) and can be split like an angle
  std::vector<int> th;
  for (int i = 0; i < n; ++i)
    if (box(i).lo() != box(i).hi() && !(L.drop_first && i == 0) && !(L.drop_last && i == n - 1)) th.push_back(i);
  for (int i = L.n + L.nv; i < L.size(); ++i)
    if (box(i).lo() != box(i).hi() && !p.uncertainty->isFriction(i - L.n - L.nv) &&
        std::find(vdims.begin(), vdims.end(), i) == vdims.end())
      th.push_back(i);
  const int ns = static_cast<int>(th.size());
  if (n + ns > kMaxDual) return kInf;  // more variables than the duals carry: no bound from this box
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) pairs.emplace_back(a, b);
  const int np = static_cast<int>(pairs.size());
  VecX<IDual> qb(n);  // theta over the box, the varying angles as dual variables
  for (int i = 0; i < n; ++i) qb(i) = IDual(box(i));
  for (int s = 0; s < ns; ++s)
    if (th[s] < n) qb(th[s]) = IDual::variable(box(th[s]), s, ns);
  const std::vector<ActiveConstraint> active = activeConstraints(p, L, box, th, qb);
  // the kinematics at the centre and over the box, shared by the vertices below
  const DcKinematics<Interval> Kc = dcKinematics<Interval>(p, L, VecX<Interval>(ct.C.head(n)));
  const DcKinematics<IDual> Kd = dcKinematics<IDual>(p, L, qb);
  // expansions, one per vertex of the body parameters
  std::vector<DcExpansion> X;
  std::vector<VecX<Interval>> bodyPi;
  for (unsigned bm = 0; bm < (1u << bodyV.size()); ++bm) {
    const VecX<Interval> pib = VecX<Interval>(vertexOf(box, bodyV, bm).tail(L.np));
    bodyPi.push_back(pib);
    DcExpansion E;
    VecX<IDual> pid(L.np);  // the parameters over the box, the slot ones as dual variables
    VecX<Interval> pic = pib;  // and at the centre
    for (int i = 0; i < L.np; ++i) pid(i) = IDual(pib(i));
    for (int s = 0; s < ns; ++s)
      if (th[s] >= n) {
        const int i = th[s] - L.n - L.nv;
        pid(i) = IDual::variable(pib(i), s, ns);
        pic(i) = ct.C(th[s]);
      }
    // an IVector's value and slot derivatives from duals; the value over the box intersected
    // with the mean-value form from the centre
    auto fill = [&](const VecX<Interval>& at_c, const VecX<IDual>& over, IVector& cc, IVector& cb, std::vector<IVector>& d) {
      cc = at_c;
      d.assign(ns, IVector(n));
      cb = IVector(n);
      for (int j = 0; j < n; ++j) {
        Interval mv = at_c(j);
        for (int s = 0; s < ns; ++s) {
          d[s](j) = over(j).deriv(s);
          mv += d[s](j) * ct.T(th[s]);
        }
        cb(j) = meet(mv, over(j).v);
      }
    };
    const BiasCoefficients<Interval> Cc = deltaBiasCoefficients<Interval>(p, Kc, pic);
    const BiasCoefficients<IDual> Cd = deltaBiasCoefficients<IDual>(p, Kd, pid);
    fill(Cc.g, Cd.g, E.g, E.gbox, E.dg);
    E.c.resize(np);
    E.cbox.resize(np);
    E.dc.resize(np);
    for (int k = 0; k < np; ++k) fill(Cc.c[k], Cd.c[k], E.c[k], E.cbox[k], E.dc[k]);  // pairs in biasCoefficients' order
    X.push_back(std::move(E));
  }
  // friction parameter vertices (at most 2^6; beyond, their ranges as intervals)
  if (fricV.size() > 6) fricV.clear();
  const int cnt = n + ns;  // dual slots of a sub-box: speeds, then the offsets of th
  struct Sub {
    VecX<Interval> S;
    int bv = 0;
    unsigned fv = 0;
    double upper = kInf, smear_theta = 0.0, smear_speed = 0.0, point = -kInf;
    double ball = kInf;  // ballBound of its body vertex: holds for every sub-box
    double own = kInf;   // the sub-box's own bound (upper is the smaller of it and ball)
    int split_speed = -1, split_theta = -1, ball_split = -1;
    Eigen::VectorXd sp;  // the point evaluated (in V and in S), or empty
    bool operator<(const Sub& o) const { return upper < o.upper; }
  };
  std::vector<int> fricRel;  // friction vertex dims within pi
  for (int i : fricV) fricRel.push_back(i - L.n - L.nv);
  auto piOf = [&](int bv, unsigned fv) { return vertexOf(bodyPi[bv], fricRel, fv); };
  // sup of ||v||^2 over the sub-box's part in W, for v given by its value vc at the centre and
  // its duals vd over the sub-box (slots: the speeds, then the offsets of th; offs[q] the
  // sub-box's offset from the centre along slot q): the mean-value bound of ||v||^2 - lambda h
  // with h one of W's constraints (h <= 0 on W, so this bounds ||v||^2 over the box's part in W
  // for any lambda >= 0; lambda = 0: none), lambda chosen to cancel the gradient along h's: a box
  // across W's boundary, where the worst case sits, then loses the first-order excess of its
  // part outside W. Also the smears (|dq| |offset| summed over the speed and the theta slots)
  // of the bound used, with the slot of the largest of each, and v's enclosure.
  struct SqBound {
    double u = kInf, sm_speed = 0.0, sm_theta = 0.0;
    int sp_speed = -1, sp_theta = -1;
    VecX<Interval> v;
    std::vector<double> sm;  // the smear of each slot
  };
  auto sqNormBound = [&](const VecX<Interval>& vc, const VecX<IDual>& vd, const std::vector<Interval>& offs) {
    SqBound r;
    Interval first(0.0), g2(0.0);
    r.v.resize(n);
    for (int j = 0; j < n; ++j) {
      Interval mv = vc(j);
      for (int q = 0; q < cnt; ++q) mv += vd(j).deriv(q) * offs[q];
      r.v(j) = meet(mv, vd(j).v);
      first += sqr(Interval(r.v(j).mag()));
      g2 += sqr(vc(j));
    }
    std::vector<Interval> dgs(cnt);
    for (int q = 0; q < cnt; ++q) {
      dgs[q] = Interval(0.0);
      if (isZero(offs[q])) continue;
      for (int j = 0; j < n; ++j) dgs[q] += Interval(2.0) * r.v(j) * vd(j).deriv(q);
    }
    r.u = std::isnan(first.hi()) ? kInf : first.hi();  // NaN: no bound
    std::vector<std::vector<double>> mus{std::vector<double>(active.size(), 0.0)};  // first: none
    if (!active.empty()) {
      std::vector<double> gz(box.size(), 0.0);
      for (int s2 = 0; s2 < ns; ++s2) gz[th[s2]] = dgs[n + s2].mid();
      std::vector<bool> use(box.size(), false);
      for (int s2 = 0; s2 < ns; ++s2) use[th[s2]] = true;
      for (auto& mu : multiplierCandidates(gz, active, use)) mus.push_back(std::move(mu));
    }
    for (size_t c = 0; c < mus.size(); ++c) {
      Interval b = g2;
      for (size_t a = 0; a < active.size(); ++a)
        if (mus[c][a] > 0.0) b -= Interval(mus[c][a]) * active[a].hc;
      double s_sp = 0.0, s_th = 0.0, m_sp = -1.0, m_th = -1.0;
      int p_sp = -1, p_th = -1;
      std::vector<double> sms(cnt, 0.0);
      for (int q = 0; q < cnt; ++q) {
        if (isZero(offs[q])) continue;
        Interval dq = dgs[q];
        if (q >= n)
          for (size_t a = 0; a < active.size(); ++a)
            if (mus[c][a] > 0.0) dq -= Interval(mus[c][a]) * active[a].dh[th[q - n]];
        b += dq * offs[q];
        const double sm = dq.mag() * offs[q].mag();
        sms[q] = sm;
        if (q < n) {
          s_sp += sm;
          if (sm > m_sp) m_sp = sm, p_sp = q;
        } else {
          s_th += sm;
          if (sm > m_th) m_th = sm, p_th = th[q - n];
        }
      }
      if (c == 0 || b.hi() < r.u) {
        r.u = std::min(r.u, b.hi());
        r.sm_speed = s_sp;
        r.sm_theta = s_th;
        r.sp_speed = p_sp;
        r.sp_theta = p_th;
        r.sm = std::move(sms);
      }
    }
    return r;
  };
  // sup of ||v|| over the box's part in W x V (the whole ball ||theta_dot|| <= R, not a sub-box
  // of it) for one vertex of the body parameters (its expansion E, its parameters pif), from
  // v = a + L theta_dot + Q[theta_dot, theta_dot]: a = g - c sign (gravity, and Coulomb friction
  // on one branch of its law), L = -diag(viscous) (friction acts joint by joint), Q_j the
  // symmetric matrix of the c_ab of output j. Expanding ||v||^2:
  //   ||a||^2                                      the mean-value bound above, without speed slots
  // + 2 a^T L theta_dot                            <= 2 R ||a o viscous||
  // + theta_dot^T (2 sum_j a_j Q_j) theta_dot      <= R^2 max(0, lambda_max)
  // + ||L theta_dot + Q[theta_dot, theta_dot]||^2  <= (R max |viscous| + R^2 sqrt(sum_j ||Q_j||^2))^2
  // with a and Q_j enclosed over the box, the friction parameters over their ranges, lambda_max
  // by the smaller of Weyl's bound and the mean-value form's (lambdaMaxSecondOrder) and ||Q_j||
  // by Weyl's. The second and third lines, with ||L theta_dot||^2 from the fourth, are also bounded
  // together (trustRegionUpper), below. The Coulomb branches are coulombBranches' with omit_rest:
  // each bounds its smooth function over the whole ball.
  // Why: the sub-boxes' bounds take the speeds as a box, whose corners lie at sqrt(n) R, and
  // their quadratic part over the box costs up to n times its part over the ball; on wide boxes
  // of theta, where no speed is split, that swamped the bound (PUMA: the speeds change alpha_dC
  // by a few per cent near its worst case, and this part doubled the bound). `split` gets the
  // angle to bisect for this bound.
  // For a point-mass payload, the only change to the bodies: ||Q[u, u]|| <= m ||J|| kappa for unit
  // speeds over the box (payloadCapOver), m the vertex's largest mass; +inf without such a payload.
  // The cap (PayloadCap: also the triples and J^T g that the ball bound takes), with jk = ||J||
  // kappa, is formed once per box, where a ball bound is first asked for; it stays empty where
  // payloadCapOver forms nothing
  struct BoxPayload {
    PayloadCap cap;
    double jk = kInf;
  };
  std::optional<BoxPayload> payload;
  auto payloadOf = [&]() -> const BoxPayload& {
    if (!payload) {
      payload.emplace();
      try {
        payload->cap = payloadCapOver(p, L, box);
        const PayloadCap& cap = payload->cap;
        if (std::isfinite(cap.j2) && std::isfinite(cap.kappa))
          payload->jk = (sqrt_nonneg(Interval(std::max(cap.j2, 0.0))) * Interval(cap.kappa)).hi();
      } catch (const std::domain_error&) {  // InconclusiveBound, or an interval operation without a bound: no cap
        payload->cap = PayloadCap{};
      }
    }
    return *payload;
  };
  auto qcapOf = [&](int bv) {
    const double jk = payloadOf().jk;
    if (!std::isfinite(jk)) return kInf;
    return (Interval(bodyPi[static_cast<size_t>(bv)](p.uncertainty->payloadMass()).mag()) * Interval(jk)).hi();
  };
  auto ballBound = [&](const DcExpansion& E, const VecX<Interval>& pif, double qc, int& split) -> double {
    try {
      // Q_j over the box, at the centre, and its derivatives along the slots (c_ab split
      // between (a, b) and (b, a))
      auto symmetricOf = [&](auto coef) {
        std::vector<IMatrix> out(n, IMatrix(n, n));
        for (int k = 0; k < np; ++k) {
          const int a = pairs[k].first, b = pairs[k].second;
          for (int j = 0; j < n; ++j) {
            const Interval c = coef(k, j);
            out[j](a, b) = a == b ? c : Interval(0.5) * c;
            out[j](b, a) = out[j](a, b);
          }
        }
        return out;
      };
      const std::vector<IMatrix> Q = symmetricOf([&](int k, int j) { return E.cbox[k](j); });
      const std::vector<IMatrix> Qc = symmetricOf([&](int k, int j) { return E.c[k](j); });
      std::vector<std::vector<IMatrix>> dQ(ns);  // [slot][j]
      for (int s = 0; s < ns; ++s) dQ[s] = symmetricOf([&](int k, int j) { return E.dc[k][s](j); });
      VecX<Interval> T(ns);
      for (int s = 0; s < ns; ++s) T(s) = ct.T(th[s]);
      std::vector<double> dqF(ns, 0.0);  // sum_j ||dQ_j/dz_s||_F^2, for the split choice below
      for (int s = 0; s < ns; ++s)
        for (int j = 0; j < n; ++j)
          for (int a = 0; a < n; ++a)
            for (int b = 0; b < n; ++b) dqF[s] += square(dQ[s][j](a, b).mag());
      Interval qn2(0.0);
      for (int j = 0; j < n; ++j) {
        const EigenvalueBounds eb = symmetricEigenvalueBounds(Q[j]);
        qn2 += sqr(Interval(std::max(std::fabs(eb.min_lower), std::fabs(eb.max_upper))));
      }
      const Eigen::VectorXd no_sign = Eigen::VectorXd::Zero(n);
      const VecX<Interval> viscous = p.uncertainty->frictionTorque<Interval>(pif, VecX<Interval>::Constant(n, Interval(1.0)), &no_sign);
      double vmax = 0.0;
      for (int j = 0; j < n; ++j) vmax = std::max(vmax, viscous(j).mag());
      const Interval Ri(R), R2 = sqr(Ri);
      // sup ||Q[u, u]|| over unit u: Weyl's on each Q_j, or the payload's cap qc
      const Interval qn(std::min(sqrt_nonneg(qn2).hi(), qc));
      std::vector<Interval> offs(cnt, Interval(0.0));
      for (int s = 0; s < ns; ++s) offs[n + s] = ct.T(th[s]);
      // the payload's structure (PayloadCap), where formed: its triples, and J^T g to meet a with
      const PayloadCap& pc = payloadOf().cap;
      const std::vector<IMatrix>& crossT = pc.T;
      const bool gmeet = !crossT.empty() && pc.gJ.size() == n;
      const Interval mass = gmeet ? pif(p.uncertainty->payloadMass()) : Interval(0.0);
      // ||a||^2 <= sum_j (m |gJ_j| + |c_j|)^2 on every Coulomb branch (c_j the Coulomb coefficients,
      // |Coulomb_j| <= |c_j|), from gJ's affine forms on pieces of the box (gravityTorqueBound)
      double gravity_bound = kInf;
      if (gmeet && !pc.gravity.f.empty()) {
        const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
        const VecX<Interval> c = p.uncertainty->frictionTorque<Interval>(pif, VecX<Interval>::Constant(n, Interval(0.0)), &ones);
        VecX<Interval> mu(n);
        for (int j = 0; j < n; ++j) mu(j) = Interval(c(j).mag());
        gravity_bound = gravityTorqueBound(pc.gravity, Interval(mass.mag()), mu);
      }
      double worst = -kInf;
      for (const Eigen::VectorXd& sigma : coulombBranches(p, S0, true)) {
        const VecX<Interval> cs = p.uncertainty->frictionTorque<Interval>(pif, VecX<Interval>::Constant(n, Interval(0.0)), &sigma);
        VecX<IDual> ad(n);
        VecX<Interval> ac(n);
        for (int j = 0; j < n; ++j) {
          IDual x(gmeet ? meet(E.gbox(j) - cs(j), mass * pc.gJ(j) - cs(j)) : E.gbox(j) - cs(j));
          x.n = cnt;
          for (int q = 0; q < cnt; ++q) x.d[q] = Interval(0.0);
          for (int s = 0; s < ns; ++s) x.d[n + s] = E.dg[s](j);
          ad(j) = x;
          ac(j) = E.g(j) - cs(j);
        }
        SqBound A = sqNormBound(ac, ad, offs);
        // ||a||^2 <= Au: the mean-value bound, or for a point-mass payload m, the only change to the
        // bodies, (m ||J|| ||g|| + ||Coulomb||)^2 (gravity's part is m J^T g in the payload body's frame),
        // or sum_j a_j^2 with a_j's enclosure met with m (J^T g)_j - Coulomb_j (payloadColumns)
        double Au = A.u;
        if (gmeet) {
          Interval s2(0.0);
          for (int j = 0; j < n; ++j) {
            A.v(j) = meet(A.v(j), mass * pc.gJ(j) - cs(j));
            s2 += sqr(Interval(A.v(j).mag()));
          }
          if (s2.hi() < Au) Au = s2.hi();  // not NaN
        }
        if (!crossT.empty() && std::isfinite(pc.j2) && pc.j2 >= 0.0) {
          Interval c2(0.0);
          for (int j = 0; j < n; ++j) c2 += sqr(Interval(cs(j).mag()));
          const Interval gn = norm3(detail::cast3<Interval>(p.robot().gravity));
          const Interval mg = Interval(pif(p.uncertainty->payloadMass()).mag()) * sqrt_nonneg(Interval(pc.j2)) * gn;
          const double ag = sqr(mg + sqrt_nonneg(c2)).hi();
          if (ag < Au) Au = ag;
        }
        if (gravity_bound < Au) Au = gravity_bound;  // not NaN
        // P = 2 sum_j a_j Q_j over the box, at the centre, and dP/dz_s = 2 sum_j (da_j/dz_s Q_j + a_j dQ_j/dz_s)
        Interval lin(0.0);
        IMatrix P = IMatrix::Constant(n, n, Interval(0.0)), Pc = P;
        std::vector<IMatrix> dP(ns, P);
        for (int j = 0; j < n; ++j) {
          lin += sqr(Interval((A.v(j) * viscous(j)).mag()));
          const Interval a2 = Interval(2.0) * A.v(j);
          P += a2 * Q[j];
          Pc += (Interval(2.0) * ac(j)) * Qc[j];
          for (int s = 0; s < ns; ++s) dP[s] += (Interval(2.0) * E.dg[s](j)) * Q[j] + a2 * dQ[s][j];
        }
        double cross = std::min(symmetricEigenvalueBounds(P).max_upper, lambdaMaxSecondOrder(Pc, dP, T));
        // theta_dot^T P theta_dot = 2 a . Q[theta_dot, theta_dot] <= 2 ||a|| qn ||theta_dot||^2,
        // with ||a||^2 <= A.u on the box's part in W (Cauchy-Schwarz)
        if (std::isfinite(Au) && Au >= 0.0)
          cross = std::min(cross, (Interval(2.0) * sqrt_nonneg(Interval(Au)) * qn).hi());
        // and for a point-mass payload m, the only change to the bodies: Q[u, u] = -m J^T H[u, u]
        // (H the point's Hessian; C-bar - C_pi is the bias of a point of mass -m), so theta_dot^T P
        // theta_dot = -2 m (J a) . H[theta_dot, theta_dot] = theta_dot^T (-2 m sum_j a_j T_j) theta_dot
        // (payloadColumns' triples), with a over the box. It keeps the directions of J a and H
        // together, where Cauchy-Schwarz takes the product of their norms
        IMatrix Ptr = P;  // the enclosure of P that the trust-region bound below takes
        if (!crossT.empty()) {
          const Interval m2 = Interval(-2.0) * pif(p.uncertainty->payloadMass());
          IMatrix Ps = IMatrix::Constant(n, n, Interval(0.0));
          const Eigen::Index k = static_cast<Eigen::Index>(crossT.size());
          for (Eigen::Index j = 0; j < k; ++j) {
            const Interval w = m2 * A.v(j);
            for (Eigen::Index a = 0; a < k; ++a)
              for (Eigen::Index b = 0; b < k; ++b) Ps(a, b) += w * crossT[static_cast<size_t>(j)](a, b);
          }
          try {
            const double b = symmetricEigenvalueBounds(Ps).max_upper;
            if (b < cross) cross = b;  // not NaN
          } catch (const std::domain_error&) {  // no eigenvalue bound: the others stand
          }
          Ptr = Ps;
        }
        // The terms of ||v||^2 that are linear and quadratic in theta_dot, 2 a^T L theta_dot +
        // theta_dot^T (P + L^2) theta_dot (||L theta_dot||^2 taken from the quartic term): apart,
        // 2 R ||a o viscous|| + R^2 max(0, lambda_max(P)) + R^2 vmax^2; together, the trust-region
        // bound of R b . w + R^2 w^T (P + L^2) w over unit w, b = 2 L a = -2 viscous o a, which keeps
        // the directions of b and of P's top eigenvectors together (near the Panda's witness, where
        // the two are 1.18 and 3.90, it takes about 0.15 off their sum)
        // Taken only where it may settle the box (it can take off at most the terms in b and L^2,
        // and it costs about 5 % of the boxes of the Panda's 60 s run, where it seldom can), or
        // where no `enough` is asked for.
        const Interval lin_part = Interval(2.0) * Ri * sqrt_nonneg(lin) + R2 * sqr(Interval(vmax));
        // the rest of the quartic term, (R vmax + R^2 qn)^2 - R^2 vmax^2
        const Interval rest = Interval(2.0) * Ri * Interval(vmax) * R2 * qn + sqr(R2 * qn);
        double quad = (lin_part + R2 * Interval(std::max(0.0, cross))).hi();
        const double e2 = enough > 0.0 ? sqr(Interval(enough)).lo() : -kInf;
        const double t_apart = (Interval(Au) + Interval(quad) + rest).hi();
        const bool may_settle = !(enough > 0.0) || (t_apart > e2 && (Interval(t_apart) - lin_part).lo() <= e2);
        if (may_settle) {
          try {
            IMatrix Pt = Ptr;
            IVector bt(n);
            for (int j = 0; j < n; ++j) {
              Pt(j, j) += sqr(viscous(j));
              bt(j) = Ri * (Interval(-2.0) * viscous(j) * A.v(j));
            }
            double tr = trustRegionUpper(R2 * Pt, bt);
            IMatrix Pct = Pc;  // and to second order in the angles, from P's centre and slopes
            for (int j = 0; j < n; ++j) Pct(j, j) += sqr(viscous(j));
            std::vector<IMatrix> dPt(ns);
            for (int s = 0; s < ns; ++s) dPt[s] = R2 * dP[s];
            tr = tighter(tr, trustRegionSecondOrder(R2 * Pct, dPt, T, bt));
            if (tr < quad) quad = tr;  // not NaN
          } catch (const std::domain_error&) {  // no eigenvalue bound: the terms apart stand
          }
        }
        const double t = (Interval(Au) + Interval(quad) + rest).hi();
        if (std::isnan(t)) return kInf;  // no bound from this branch
        if (t > worst) {
          worst = t;
          // the slot whose first-order share of the bound is the largest: ||a||^2's, the cross
          // term's (R^2 ||dP/dz_s|| |t_s|) and the quartic term's
          // (2 R^4 sqrt(sum_j ||Q_j||^2) ||dQ/dz_s|| |t_s|, Frobenius norms)
          double top = 0.0;
          split = -1;
          for (int s = 0; s < ns; ++s) {
            if (isZero(T(s))) continue;
            double dp = 0.0;
            for (int a = 0; a < n; ++a)
              for (int b = 0; b < n; ++b) dp += square(dP[s](a, b).mag());
            const double sm = A.sm[n + s] + T(s).mag() * (R2.hi() * std::sqrt(dp) + 2.0 * R2.hi() * R2.hi() * std::sqrt(qn2.hi() * dqF[s]));
            if (sm > top) top = sm, split = th[s];
          }
        }
      }
      return worst > -kInf ? phiUpper(Phi::Sqrt, worst) : kInf;  // no branch taken: no bound
    } catch (const std::domain_error&) {  // InconclusiveBound, or an interval operation without a bound
      return kInf;
    }
  };
  auto applyBall = [](Sub& e) {
    if (e.ball < e.upper) {
      e.upper = e.ball;
      e.split_theta = e.ball_split;
    }
  };
  auto evalSub = [&](Sub& e) {
    const DcExpansion& E = X[e.bv];
    const VecX<Interval> pif = piOf(e.bv, e.fv);
    VecX<IDual> pid(L.np);
    for (int i = 0; i < L.np; ++i) pid(i) = IDual(pif(i));
    VecX<IDual> qd(n);
    for (int a = 0; a < n; ++a) qd(a) = IDual::variable(e.S(a), a, cnt);
    const Eigen::VectorXd sc = centre(e.S);
    VecX<Interval> sci(n);
    for (int a = 0; a < n; ++a) sci(a) = Interval(sc(a));
    // the smooth part (no friction) over the sub-box, as duals, and at its centre
    VecX<IDual> v0(n);
    VecX<Interval> vc0(n);
    for (int j = 0; j < n; ++j) {
      IDual gj(E.gbox(j));
      gj.n = cnt;
      for (int k = 0; k < cnt; ++k) gj.d[k] = Interval(0.0);
      for (int s = 0; s < ns; ++s) gj.d[n + s] = E.dg[s](j);
      v0(j) = gj;
      vc0(j) = E.g(j);
    }
    // v0 += theta_dot_a theta_dot_b c_ab, as the dual product of the speeds' product (speed
    // slots only) and c_ab (theta slots only) would give it, without its zero products; for a = b
    // with the square's enclosure, which is narrower where S_a holds 0
    for (int k = 0; k < np; ++k) {
      const int a = pairs[k].first, b = pairs[k].second;
      const Interval qq = a == b ? sqr(e.S(a)) : e.S(a) * e.S(b);
      const Interval twoSa = Interval(2.0) * e.S(a);
      const Interval qqc = sci(a) * sci(b);
      for (int j = 0; j < n; ++j) {
        const Interval& c = E.cbox[k](j);
        IDual& v = v0(j);
        v.v += qq * c;
        if (a == b) {
          v.d[a] += twoSa * c;
        } else {
          v.d[a] += e.S(b) * c;
          v.d[b] += e.S(a) * c;
        }
        for (int s = 0; s < ns; ++s) v.d[n + s] += qq * E.dc[k][s](j);
        vc0(j) += qqc * E.c[k](j);
      }
    }
    double best = -kInf;
    for (const Eigen::VectorXd& sigma : coulombBranches(p, e.S)) {
      const VecX<IDual> vd = v0 - p.uncertainty->frictionTorque<IDual>(pid, qd, &sigma);
      const VecX<Interval> vc = vc0 - p.uncertainty->frictionTorque<Interval>(pif, sci, &sigma);
      std::vector<Interval> offs(cnt);
      for (int q = 0; q < cnt; ++q) offs[q] = q < n ? e.S(q) - sci(q) : ct.T(th[q - n]);
      const SqBound sb = sqNormBound(vc, vd, offs);
      if (!(sb.u <= best)) {
        best = sb.u;
        e.smear_speed = sb.sm_speed;
        e.smear_theta = sb.sm_theta;
        e.split_speed = sb.sp_speed;
        e.split_theta = sb.sp_theta;
      }
    }
    e.upper = e.own = phiUpper(Phi::Sqrt, std::isnan(best) ? kInf : best);
    applyBall(e);
    // a point of S in V (the centre, or the centre pulled onto the sphere if that stays in S):
    // its value at theta_c, for the search's stopping test and as witness candidate
    Eigen::VectorXd pt = sc;
    const double nrm = pt.norm();
    if (nrm > R) pt *= std::nextafter(R / nrm, 0.0);
    bool ok = pt.norm() <= R;
    for (int a = 0; a < n && ok; ++a) ok = e.S(a).contains(pt(a));
    e.sp.resize(0);
    if (ok) {
      VecX<Interval> pti(n);
      for (int a = 0; a < n; ++a) pti(a) = Interval(pt(a));
      Eigen::VectorXd sg(n);
      for (int a = 0; a < n; ++a) sg(a) = pt(a) > 0.0 ? 1.0 : pt(a) < 0.0 ? -1.0 : 0.0;
      VecX<Interval> vp = VecX<Interval>(E.g);
      for (int k = 0; k < np; ++k)
        for (int j = 0; j < n; ++j) vp(j) += pti(pairs[k].first) * pti(pairs[k].second) * E.c[k](j);
      vp = vp - p.uncertainty->frictionTorque<Interval>(pif, pti, &sg);
      double s2 = 0.0;
      for (int j = 0; j < n; ++j) s2 += square(vp(j).mid());
      e.point = std::sqrt(s2);
      e.sp = pt;
    }
  };
  std::priority_queue<Sub> heap;
  double lower = -kInf;
  const Sub* best_sub = nullptr;
  Sub best_point;
  auto keep = [&](Sub&& e) {  // an evaluated sub-box: its point as witness candidate, then the heap
    if (e.sp.size() && e.point > lower) {
      lower = e.point;
      best_point = e;
      best_sub = &best_point;
    }
    heap.push(std::move(e));
  };
  auto add = [&](Sub&& e) {
    evalSub(e);
    keep(std::move(e));
  };
  // the whole ball, once per vertex of the friction coefficients; the ball bound only where
  // one of them is not settled by its own bound (it costs about as much as they do on elbow3)
  for (int bv = 0; bv < static_cast<int>(X.size()); ++bv) {
    std::vector<Sub> roots;
    bool settled = true;
    for (unsigned fv = 0; fv < (1u << fricV.size()); ++fv) {
      Sub e;
      e.S = S0;
      e.bv = bv;
      e.fv = fv;
      evalSub(e);
      settled = settled && !(e.upper > enough);
      roots.push_back(std::move(e));
    }
    if (!settled) {
      int ball_split = -1;
      const double ball = ballBound(X[bv], bodyPi[bv], qcapOf(bv), ball_split);
      // Where it leaves the box within 1 % of `enough`, the ball bound again at each vertex of
      // the friction coefficients, each root's own (||v||^2 is convex in them, as in evalSub):
      // it costs one ball bound per vertex, and takes the coefficients' ranges out of a's
      // enclosure and of the trust-region bound's b (near the Panda's witness 9.4105 -> 9.4060)
      const bool per_vertex = !fricV.empty() && ball > enough && enough > 0.0 && ball <= 1.01 * enough;
      for (Sub& e : roots) {
        e.ball = ball;
        e.ball_split = ball_split;
        if (per_vertex) {
          int sv = -1;
          const double bf = ballBound(X[bv], piOf(bv, e.fv), qcapOf(bv), sv);
          if (bf < e.ball) e.ball = bf, e.ball_split = sv;
        }
        applyBall(e);
      }
    }
    for (Sub& e : roots) keep(std::move(e));
  }
  for (int count = 0; count < 2048; count += 2) {
    const Sub& top = heap.top();
    if (!(top.upper > enough)) break;                    // the box is settled
    if (std::isfinite(top.upper) && top.upper - lower <= 1e-9 * top.upper) break;  // resolved to rounding
    if (top.smear_theta >= top.smear_speed) break;       // theta must be split
    // the ball bound decides, and halving speeds (which removes about their smear from the
    // sub-boxes' own bounds, in ||v||^2) would not bring this one below it soon
    if (top.upper < top.own && square(top.own) - square(top.upper) > top.smear_speed) break;
    const int d = top.split_speed;
    if (d < 0) break;
    const double mid = top.S(d).mid();
    if (!(mid > top.S(d).lo() && mid < top.S(d).hi())) break;
    Sub t = top;
    heap.pop();
    for (int h = 0; h < 2; ++h) {
      Sub c = t;
      c.S(d) = h == 0 ? Interval(t.S(d).lo(), mid) : Interval(mid, t.S(d).hi());
      if (contractToBall(R, c.S)) add(std::move(c));
    }
    if (heap.empty()) return 0.0;  // unreachable: the halves cover the part of S in V
  }
  const Sub& top = heap.top();
  if (split_dim) *split_dim = top.split_theta;
  if (hint && best_sub) {
    *hint = centre(box);
    hint->segment(L.n, L.nv) = best_sub->sp;
    const VecX<Interval> pif = piOf(best_sub->bv, best_sub->fv);
    for (int i = 0; i < L.np; ++i) (*hint)(L.n + L.nv + i) = pif(i).mid();
  }
  return top.upper;
}

// alpha_M2 = 1 / lambda_min(M_pi) over a box is at most its value over the box with every mass
// that only makes M_pi grow (UncertainModel::growingMasses) held at the box's lower end, and with
// the payload's centre of mass held at its centre when that end is 0 (then nothing depends on it).
// So these sides are never split either.
VecX<Interval> lightestMasses(const BoundsProblem& p, const VariableLayout& L, VecX<Interval> box) {
  const int o = L.n + L.nv;
  for (int i : p.uncertainty->growingMasses()) box(o + i) = Interval(box(o + i).lo());
  const int pm = p.uncertainty->payloadMass();
  if (pm >= 0 && box(o + pm).hi() == 0.0)
    for (int j = 1; j <= 3; ++j) box(o + pm + j) = Interval(box(o + pm + j).mid());
  return box;
}

double upperUnshrunkAt(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const VecX<Interval>& box,
                       bool second_order, int* split_dim, double enough, bool affine_m2 = true);

// alpha_M1's frozen-inertia bound (below, with the payload's cells it may spend)
double frozenInertiaBound(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box, double enough,
                          int max_cells);
constexpr int kFrozenCells = 256;

// sup over the box of the quantity, without the test-only shrink: alpha_dC by its inner search,
// alpha_M2 at the lightest masses, then (upperUnshrunkAt) vertex by vertex of the parameter box
// where vertexDims allows it (exact: the supremum over those parameters is at a vertex)
double upperUnshrunk(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const VecX<Interval>& box,
                     bool second_order, int* split_dim, double enough = -kInf, Eigen::VectorXd* hint = nullptr,
                     bool affine_m2 = true) {
  // alpha_dC's layout always has inner speeds (layoutOf): its speeds, friction and Coulomb
  // branches are searched inside upperDcInner
  if (k == QuantityKind::AlphaDC) return upperDcInner(p, L, box, enough, split_dim, hint);
  if (k == QuantityKind::AlphaM2 && L.np) {
    const VecX<Interval> light = lightestMasses(p, L, box);
    bool moved = false;  // a hint costs the caller an evaluation: only where it differs from the box
    for (int i = L.n + L.nv; i < L.size(); ++i) moved = moved || !(light(i) == box(i));
    if (hint && moved) *hint = centre(light);  // where the box's worst case may lie: a witness candidate
    return upperUnshrunkAt(p, k, L, light, second_order, split_dim, enough, affine_m2);
  }
  if (k == QuantityKind::AlphaM1 && L.payload.body >= 0) {
    // where the other enclosures leave the box unsettled, the frozen-inertia bound, and the
    // widest free angle split: it resolves the payload's parameters itself, and the others'
    // bound on such a box (the square-root bounds') does not shrink with them
    const double u = upperUnshrunkAt(p, k, L, box, second_order, split_dim, enough, affine_m2);
    if (u <= enough) return u;
    const double f = frozenInertiaBound(p, L, box, enough, kFrozenCells);
    const int widest = widestFreeAngle(L, box);
    if (split_dim && f < u && widest >= 0) *split_dim = widest;
    return tighter(u, f);
  }
  return upperUnshrunkAt(p, k, L, box, second_order, split_dim, enough, affine_m2);
}

double upperUnshrunkAt(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const VecX<Interval>& box,
                       bool second_order, int* split_dim, double enough, bool affine_m2) {
  const std::vector<int> V = vertexDims(p, k, L, box);
  if (V.empty()) return upperCore(p, k, L, box, second_order, split_dim, enough, true, affine_m2);
  double u = -kInf;
  for (unsigned mask = 0; mask < (1u << V.size()); ++mask) {
    int sd = -1;
    const double uv = upperCore(p, k, L, vertexOf(box, V, mask), second_order, &sd, enough, true, affine_m2);
    if (!(uv <= u)) {  // also takes a NaN or +inf
      u = uv;
      if (split_dim) *split_dim = sd;
    }
  }
  return u;
}

// sigma_max(M-bar - M_pi) over the box (first order; at the vertices of the parameter box
// when the model is affine in pi there, sigma_max of an affine matrix being convex)
double sigmaMaxDeltaM(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box) {
  const std::vector<int> V = vertexDims(p, QuantityKind::AlphaM2, L, box);  // M1's layout is M2's; parameters only
  VecX<Interval> q = box.head(L.n);
  zeroInvariantAngles(L, q);
  const std::vector<RelFrame<Interval>> step = jointSteps(p.robot(), q, 1);
  double smax = -kInf;
  for (unsigned mask = 0; mask < (1u << V.size()); ++mask) {
    const VecX<Interval> pi = vertexOf(box, V, mask).tail(L.np);
    smax = std::max(smax, sigmaMaxBracket(massMatrixLocal(p.robot(), step, differenceBodies<Interval>(p, pi))).hi());
  }
  return smax;
}

// sigma_max(X), X = M_pi^-1 M-bar - I, over the box in centred form, given lambda_min(M_pi) >=
// lmin > 0 over it. With c the centre, X(z) - X(c) = M_pi(z)^-1 K(z),
//   K(z) = [M-bar(z) - M-bar(c)] - [M_pi(z) - M_pi(c)] W,   W = M_pi(c)^-1 M-bar(c),
// and by the mean-value theorem K(z) lies in sum_i (z_i - c_i) (dM-bar/dz_i - dM_pi/dz_i W) with the
// derivatives enclosed over the box. So sigma_max(X(z)) <= sigma_max(X(c)) + sigma_max(K) / lmin:
// first order in the width, but with a small constant where the ratio bound is O(1). Also
// sigma_max(X(z)) <= sigma_max(X(c) + E) with E the interval solve of M_pi(box) E = K (below).
double m1Centred(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box, double lmin) {
  const int N = L.size();
  const DualSlots slots = dualSlots(L, box);
  if (slots.count > kMaxDual || !(lmin > 0.0)) return kInf;
  const RobotModel& m = p.robot();
  const VecX<IDual> Z = dualsOver(box, slots);
  VecX<IDual> qd = Z.head(L.n);
  zeroInvariantAngles(L, qd);
  const std::vector<RelFrame<IDual>> step_d = jointSteps(m, qd, 1);
  const SplitDual Mbar = splitDual(massMatrixLocal(m, step_d, nominalBodies<IDual>(m)), slots);
  const SplitDual Mpi = splitDual(massMatrixLocal(m, step_d, p.uncertainty->bodies<IDual>(m, VecX<IDual>(Z.tail(L.np)))), slots);
  const Centred ct = centredOffsets(box);
  VecX<Interval> qc = ct.C.head(L.n);
  zeroInvariantAngles(L, qc);
  const std::vector<RelFrame<Interval>> step_c = jointSteps(m, qc, 1);
  const IMatrix Mbar_c = massMatrixLocal(m, step_c, nominalBodies<Interval>(m));
  const IMatrix Mpi_c = massMatrixLocal(m, step_c, p.uncertainty->bodies<Interval>(m, VecX<Interval>(ct.C.tail(L.np))));
  const IMatrix W = solvePreconditioned<Interval>(Mpi_c, Mbar_c);  // throws if M_pi(c) is not proved regular
  const Eigen::Index n = W.rows();
  IMatrix Xc = W;
  for (Eigen::Index i = 0; i < n; ++i) Xc(i, i) -= Interval(1.0);
  IMatrix K = IMatrix::Constant(n, n, Interval(0.0));
  for (int i = 0; i < N; ++i) {
    if (isZero(ct.T(i))) continue;
    const IMatrix DpW = mul(Mpi.D[i], W);
    for (Eigen::Index a = 0; a < n; ++a)
      for (Eigen::Index b = 0; b < n; ++b) K(a, b) += (Mbar.D[i](a, b) - DpW(a, b)) * ct.T(i);
  }
  double kmax = (sigmaMaxBracket(K) / Interval(lmin)).hi();  // sigma_max(M_pi(z)^-1 K) <= ||K|| / lambda_min
  // or, with Y the congruence of M_pi(c) and A = Y M_pi Y^T over the box, M_pi^-1 K = Y^T A^-1 (Y K),
  // so sigma_max <= ||Y|| ||Y K|| / lambda_min(A) (lambdaMinRelative's scaling: K's rows along the
  // shoulder are no longer multiplied by the wrist's 1 / lambda_min)
  try {  // InconclusiveBound: keep the first bound
    Congruence y;
    if (congruenceOf(Mpi_c, y)) {
      const double lA = symmetricEigenvalueBounds(mul(mul(y.X, Mpi.value), y.Xt)).min_lower;
      if (lA > 0.0) {
        const Interval alt = sqrt_nonneg(Interval(y.lXX)) * sigmaMaxBracket(mul(y.X, K)) / Interval(lA);
        if (std::isfinite(alt.hi())) kmax = std::min(kmax, alt.hi());
      }
    }
  } catch (const std::domain_error&) {
  }
  double bound = (sigmaMaxBracket(Xc) + Interval(kmax)).hi();
  // or X(z) in X(c) + M_pi^-1 K, the solve over the box (solvePreconditioned: the scale of each
  // direction is kept) applied to K, which is O(width): the solve's overestimation then costs
  // O(width^2) instead of multiplying the whole of M-bar - M_pi, as the direct enclosure does
  try {
    IMatrix E = solvePreconditioned<Interval>(Mpi.value, K);
    for (Eigen::Index a = 0; a < n; ++a)
      for (Eigen::Index b = 0; b < n; ++b) E(a, b) += Xc(a, b);
    bound = std::min(bound, sigmaMaxBracket(E).hi());
  } catch (const std::domain_error&) {  // M_pi not proved regular over the box: the bounds above
  }
  return bound;
}
}  // namespace

namespace {
double upperOverBox(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const VecX<Interval>& box,
                    bool second_order, int* split_dim, double enough, Eigen::VectorXd* hint = nullptr) {
  if (split_dim) *split_dim = -1;
  const double u = upperUnshrunk(p, k, L, box, second_order, split_dim, enough, hint);
  const double shrink = g_enclosure_shrink.load(std::memory_order_relaxed);
  return (shrink != 0.0 && std::isfinite(u)) ? u * (1.0 - shrink) : u;  // test-only breakage
}
}  // namespace

double upperOverBox(const BoundsProblem& p, QuantityKind k, const VecX<Interval>& box, bool second_order,
                    int* split_dim, double enough) {
  return upperOverBox(p, k, layoutOf(p, k), box, second_order, split_dim, enough);
}

namespace {
// Upper bound of ||v(z)||^2 over the box for beta_Kin and alpha_dC, second order. With c the
// centre and t = z - c, each component's mean-value enclosure v_j in v_j(c) + sum_i dv_j/dz_i t_i
// (derivatives over the box; intersected with the natural enclosure) gives
//   ||v||^2 <= sum_j mag(v_j)^2                              (first order), and
//   ||v||^2 in ||v(c)||^2 + sum_i t_i 2 sum_j v_j dv_j/dz_i  (mean value on v^T v, second order:
//                                                            v_j -> v_j(c) as the box shrinks),
// the second being the older form with the natural enclosure of v replaced by the tighter v_j.
double normSquaredSecondOrder(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const VecX<Interval>& box,
                              int* split_dim) {
  const int N = L.size();
  const DualSlots slots = dualSlots(L, box);
  const VecX<IDual> vd = normVector<IDual>(p, k, L, dualsOver(box, slots));
  const Centred ct = centredOffsets(box);
  const VecX<Interval>& C = ct.C;
  const VecX<Interval>& T = ct.T;
  const VecX<Interval> vc = normVector<Interval>(p, k, L, C);
  const Eigen::Index nv = vd.size();
  VecX<Interval> v(nv);
  Interval first(0.0), g(0.0);
  for (Eigen::Index j = 0; j < nv; ++j) {
    Interval mv = vc(j);
    for (int i = 0; i < N; ++i)
      if (!isZero(T(i))) mv += slots.deriv(vd(j), i) * T(i);
    v(j) = meet(mv, vd(j).v);
    first += sqr(Interval(v(j).mag()));
    g += sqr(vc(j));
  }
  double smax = -1.0;
  for (int i = 0; i < N; ++i) {
    if (isZero(T(i))) continue;
    Interval dg(0.0);
    for (Eigen::Index j = 0; j < nv; ++j) dg += Interval(2.0) * v(j) * slots.deriv(vd(j), i);
    g += dg * T(i);
    const double sm = dg.mag() * box(i).width();  // the smear of v^T v along z_i
    if (split_dim && sm > smax) {
      smax = sm;
      *split_dim = i;
    }
  }
  return std::min(first.hi(), g.hi());
}

// alpha_M1 with a point-mass payload (payloadWoodbury) over a box whose mass spans [m0, m1]:
// X(m) = -Y P(m) J and, P being Loewner-increasing in m, P(m) = P(m1) - Delta with
// 0 <= Delta <= D = P(m1) - P(m0) for every theta and c of the box. So
//   ||X(m)|| <= ||X(m1)|| + ||Y Delta^1/2|| ||Delta^1/2 J||
//            <= ||X(m1)|| + sqrt(lambda_max(Y D Y^T) lambda_max(J^T D J)),
// or, without the Cauchy-Schwarz step (tighter on the PUMA's wide boxes in a probe),
//   X(m) - X(m1) = (m1 - m) Y (I + m G)^-1 (I + m1 G)^-1 J,   ||.|| <= (m1 - m0) sup ||...||,
// and this returns the smaller second term's supremum over the box: the rest of the box is
// enclosed at m = m1 alone. It needs I + m G regular for every m in [m0, m1] (for the
// monotonicity): G >= 0, i.e. M-bar positive definite over the box, which the solve (M-bar
// regular over the box) and M-bar positive definite at the centre prove (its eigenvalues are
// continuous and never 0). M-bar over the box is its mean-value enclosure met with the natural
// one (meetMeanValue). +inf where that is not proved; `smear_dim` gets the variable that smears
// M-bar most against its diagonal.
// The chord form, second order in the mass's width h = m1 - m0: with t = (m - m0) / h, P's
// eigenvalues f(m) = m / (1 + m g) (g an eigenvalue of G) are concave in m, and exactly
//   f(m) - (1 - t) f(m0) - t f(m1) = (m - m0)(m1 - m) g / ((1 + m0 g)(1 + m g)(1 + m1 g)),
// so P(m) = (1 - t) P(m0) + t P(m1) + E(m), E(m) = (m - m0)(m1 - m) G A(m0) A(m) A(m1) with
// A(m) = (I + m G)^-1 (all of them functions of G, so they commute), 0 <= (m - m0)(m1 - m) <=
// h^2 / 4, and E(m) <= (h^2 / 4) G A(m0)^2 A(m1) =: E-hat. Hence
//   ||X(m)|| <= max(||X(m0)||, ||X(m1)||) + ||Y E(m) J||,
//   ||Y E J|| <= (h^2 / 4) ||Y G A(m0) A(m) A(m1) J||, and <= (lambda_max(Y E-hat Y^T)
//   lambda_max(J^T E-hat J))^1/2 (E >= 0: Cauchy-Schwarz as above),
// the first with A(m) enclosed over the mass's range. `chord` gets the smaller of the two last
// bounds (+inf where none formed); upperCore adds it to the larger of the ends' enclosures. On a
// PUMA box of the plateau (docs/bounds.md) 16 x 2 pieces over cz and the mass settle it where
// the first-order term needed 32 x 8.
double payloadMassTerm(const BoundsProblem& p, const VariableLayout& L, const PayloadSite& site, const VecX<Interval>& box,
                       int* smear_dim, double* chord) {
  if (chord) *chord = kInf;
  const RobotModel& m = p.robot();
  const int im = L.n + L.nv + p.uncertainty->payloadMass();
  VecX<Interval> q = box.head(L.n);
  zeroInvariantAngles(L, q);
  VecX<Interval> qc = centredOffsets(box).C.head(L.n);
  zeroInvariantAngles(L, qc);
  try {
    if (!(symmetricEigenvalueBounds(massMatrixLocal(m, qc, nominalBodies<Interval>(m))).min_lower > 0.0))
      return kInf;
    IMatrix Mbar;  // over the box: the mean-value enclosure where it is tighter (meetMeanValue)
    {
      const DualSlots slots = dualSlots(L, box);
      if (slots.count <= kMaxDual) {
        const VecX<IDual> Z = dualsOver(box, slots);
        VecX<IDual> qd = Z.head(L.n);
        zeroInvariantAngles(L, qd);
        MatX<IDual> Md = massMatrixLocal(m, qd, nominalBodies<IDual>(m));
        meetMeanValue(Md, massMatrixLocal(m, qc, nominalBodies<Interval>(m)), Z);
        Mbar = Md.unaryExpr([](const IDual& x) { return x.v; });
        // the variable that smears M-bar most against its diagonal (where the solve fails, the
        // side to split; cf. alpha_M2's in upperCore)
        double smax = -1.0;
        for (int i = 0; i < L.size() && smear_dim; ++i) {
          if (slots.slot[i] < 0) continue;
          double g = 0.0;
          for (Eigen::Index a = 0; a < Mbar.rows(); ++a)
            for (Eigen::Index b = 0; b < Mbar.cols(); ++b)
              g = std::max(g, Md(a, b).deriv(slots.slot[i]).mag() /
                                  std::sqrt(std::max(Mbar(a, a).mig() * Mbar(b, b).mig(), 1e-300)));
          if (g * box(i).width() > smax) {
            smax = g * box(i).width();
            *smear_dim = i;
          }
        }
      } else {
        Mbar = massMatrixLocal(m, q, nominalBodies<Interval>(m));
      }
    }
    const PayloadWoodbury<Interval> w = payloadWoodbury<Interval>(p, site, jointSteps(m, q, 1), VecX<Interval>(box.tail(L.np)), Mbar);
    // D = m1 (I + m1 G)^-1 - m0 (I + m0 G)^-1 = (m1 - m0) [(I + m0 G)(I + m1 G)]^-1 (the factors
    // commute): one solve, without the cancellation of two enclosures that each carry G's width
    const Interval m0(box(im).lo()), m1(box(im).hi());
    const IMatrix D = solvePreconditioned<Interval>(IMatrix(identityPlus(w.G, m0 + m1) + mul(w.G, w.G) * (m0 * m1)),
                                                    scaledIdentity(3, m1 - m0));
    const IMatrix Jt = w.J.transpose(), Yt = w.Y.transpose();
    const double a = symmetricEigenvalueBounds(mul(mul(w.Y, D), Yt)).max_upper;
    const double b = symmetricEigenvalueBounds(mul(mul(Jt, D), w.J)).max_upper;
    double term = kInf;
    if (std::isfinite(a) && std::isfinite(b)) term = sqrt_nonneg(Interval(std::max(a, 0.0)) * Interval(std::max(b, 0.0))).hi();
    // or directly: X(m) - X(m1) = (m1 - m) Y (I + m G)^-1 (I + m1 G)^-1 J, with (I + m G)^-1
    // enclosed over the mass's range (Am), and the chord form's term (above)
    const IMatrix I3 = scaledIdentity(3, Interval(1.0));
    try {
      const IMatrix Am = solvePreconditioned<Interval>(identityPlus(w.G, Interval(box(im).lo(), box(im).hi())), I3);
      const IMatrix A1 = solvePreconditioned<Interval>(identityPlus(w.G, m1), I3);
      const double direct = (Interval(m1 - m0) * sigmaMaxBracket(mul(mul(w.Y, mul(Am, A1)), w.J))).hi();
      term = tighter(term, direct);
      if (chord) {
        const Interval q4 = sqr(m1 - m0) / Interval(4.0);
        const IMatrix A0 = solvePreconditioned<Interval>(identityPlus(w.G, m0), I3);
        const IMatrix GA0 = mul(w.G, A0);
        *chord = (q4 * sigmaMaxBracket(mul(mul(w.Y, mul(mul(GA0, Am), A1)), w.J))).hi();
        IMatrix Eh = mul(mul(GA0, A0), A1);  // symmetric: each entry and its mirror enclose one value
        for (int r = 0; r < 3; ++r)
          for (int c = r + 1; c < 3; ++c) Eh(r, c) = Eh(c, r) = meet(Eh(r, c), Eh(c, r));
        const double ya = symmetricEigenvalueBounds(mul(mul(w.Y, Eh), Yt)).max_upper;
        const double jb = symmetricEigenvalueBounds(mul(mul(Jt, Eh), w.J)).max_upper;
        if (std::isfinite(ya) && std::isfinite(jb))
          *chord = tighter(*chord, (q4 * sqrt_nonneg(Interval(std::max(ya, 0.0)) * Interval(std::max(jb, 0.0)))).hi());
      }
    } catch (const std::domain_error&) {
    }
    if (chord && std::isnan(*chord)) *chord = kInf;
    return term;
  } catch (const std::domain_error&) {  // M-bar or I + m G not proved regular (InconclusiveBound too)
    return kInf;
  }
}

// M's rotational part K(theta) = sum_b J_w,b^T R_b I_b R_b^T J_w,b, J_w,b the angular-velocity
// Jacobian of body b and I_b its inertia about its centre of mass (VariableLayout::
// rotational_inertias: of the bodies below M_pi): the mass matrix of the bodies with their
// masses set to 0 and these inertias kept (the inertia about any point of a massless body).
// M_pi - K is at least the mass matrix of point masses m_b at the centres of mass, >= 0 for
// masses >= 0; so lambda_min(M_pi) >= lambda_min(K). On the Panda the wrist's smallest
// eigenvalue is mostly rotational: over W, lambda_min(K) stayed close to lambda_min(M-bar) in a
// throwaway probe, far above globalLambdaMin. K's entries are inertias, with no lever
// arms, and vary with the axes' directions alone: its enclosures hold on wider boxes.
template <class S> std::vector<BodyParams<S>> rotationalBodies(const VariableLayout& L) {
  std::vector<BodyParams<S>> out(L.rotational_inertias.size());
  for (size_t j = 0; j < out.size(); ++j) {
    out[j].m = S(0.0);
    out[j].h = detail::cast3<S>(Eigen::Vector3d(Eigen::Vector3d::Zero()));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out[j].I_O(r, c) = S(L.rotational_inertias[j](r, c));
  }
  return out;
}

// A lower bound on lambda_min(K) over the box's angles by alpha_M2's relative bounds (first
// and second order), -inf where no positive one forms: a lower bound on lambda_min(M_pi) too.
double rotationalLambdaMin(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box) {
  const RobotModel& m = p.robot();
  const VecX<Interval> qbox = box.head(L.n);
  const DualSlots slots = dualSlots(L, qbox);
  if (slots.count > kMaxDual) return -kInf;
  try {
    VecX<IDual> qd = dualsOver(qbox, slots);
    zeroInvariantAngles(L, qd);
    const SplitDual KD = splitDual(massMatrixLocal(m, qd, rotationalBodies<IDual>(L)), slots);
    const Centred ct = centredOffsets(qbox);
    VecX<Interval> qc = ct.C;
    zeroInvariantAngles(L, qc);
    const IMatrix Kc = massMatrixLocal(m, qc, rotationalBodies<Interval>(L));
    double lb = lambdaMinRelative(Kc, KD.value, KD.D, ct.T);
    try {
      lb = std::max(lb, lambdaMinRelativeSecondOrder(Kc, KD.D, ct.T));
    } catch (const std::domain_error&) {
    }
    return lb;
  } catch (const std::domain_error&) {
    return -kInf;
  }
}

// M_pi over the box is M-bar's mass matrix (nominalBodies, whose enclosure affineMassForm takes)
// exactly: no uncertainty set, or the payload its only uncertain body and the box's payload
// mass exactly 0 (lightestMasses puts alpha_M2 there), where the payload adds m (.) = 0
bool mpiIsNominal(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box) {
  if (!p.uncertain()) return true;
  if (!p.uncertainty->onlyPayloadInBodies() || !L.np) return false;
  const Interval mass = box(L.n + L.nv + p.uncertainty->payloadMass());
  return mass.lo() == 0.0 && mass.hi() == 0.0;
}

// With M = [A b; b^T d] over a box (axis e last in the notation; Mc at the centre, Mbox over the
// box, D its derivatives along the offsets T, dbox M_ee's enclosure, > 0) and S = A - b b^T / d:
// proves S - lam I > 0 (pencil false: M - lam diag(1_r, 0) > 0, Schur) or S - lam P > 0 with
// P = I + b b^T / d^2 (pencil true: the corner d replaced by d^2 / (d + lam), whose complement
// A - lam I - b b^T (d + lam) / d^2 is S - lam P), with alpha_M2's relative bounds, first then
// second order. d^2 / (d + lam) increases with d > 0, and its slope is 1 - lam^2 / (d + lam)^2
// times d's.
bool schurComplementAbove(const IMatrix& Mc, const IMatrix& Mbox, const std::vector<IMatrix>& D, const VecX<Interval>& T,
                          Eigen::Index e, const Interval& dbox, double lam, bool pencil) {
  IMatrix Ms = Mc, Mb = Mbox;
  std::vector<IMatrix> Ds = D;
  for (Eigen::Index a = 0; a < Mc.rows(); ++a)
    if (a != e) {
      Ms(a, a) -= Interval(lam);
      Mb(a, a) -= Interval(lam);
    }
  if (pencil) {
    if (!(Mc(e, e).lo() > 0.0) || !(dbox.lo() > 0.0)) return false;
    const Interval li(lam);
    auto corner = [&](const Interval& X) {  // d^2 / (d + lam) over X > 0: at its ends
      const Interval lo(X.lo()), hi(X.hi());
      return Interval((sqr(lo) / (lo + li)).lo(), (sqr(hi) / (hi + li)).hi());
    };
    Ms(e, e) = corner(Mc(e, e));
    Mb(e, e) = corner(dbox);
    const Interval slope = Interval(1.0) - sqr(li / (dbox + li));
    for (IMatrix& X : Ds) X(e, e) = slope * X(e, e);
  }
  double lmin = lambdaMinRelative(Ms, Mb, Ds, T);
  if (!(lmin > 0.0)) {
    try {
      lmin = lambdaMinRelativeSecondOrder(Ms, Ds, T);
    } catch (const std::domain_error&) {
    }
  }
  return lmin > 0.0;
}

}  // namespace
bool testing::schurComplementAbove(const Eigen::MatrixXd& M, Eigen::Index e, double lam, bool pencil) {
  IMatrix Mi(M.rows(), M.cols());
  for (Eigen::Index a = 0; a < M.rows(); ++a)
    for (Eigen::Index b = 0; b < M.cols(); ++b) Mi(a, b) = Interval(M(a, b));
  return cstab::schurComplementAbove(Mi, Mi, {}, VecX<Interval>(0), e, Mi(e, e), lam, pencil);
}
namespace {

// The one column of the payload's Jacobian (3 x n) that is exactly 0 over a box (the payload on
// that joint's axis), or -1 where none or more than one is
int onlyZeroColumn(const IMatrix& J) {
  int e = -1, zeros = 0;
  for (Eigen::Index i = 0; i < J.cols(); ++i)
    if (isZero(J(0, i)) && isZero(J(1, i)) && isZero(J(2, i))) {
      e = static_cast<int>(i);
      ++zeros;
    }
  return zeros == 1 ? e : -1;
}

// The largest of a few fractions of a floating-point eigenvalue at which `proves` proves a lower
// bound, or 0. 0.8 first, then 0.4 where it fails: a box that proves neither (all of the
// Panda's in its first 10 s) pays two proofs, as before. Where 0.8 holds, 0.995 and then 0.95:
// payloadSchurFactor's factors go as 1 / frac, and the PUMA's narrow boxes prove 0.999.
template <class Proves> double provedFraction(const Proves& proves) {
  if (!proves(0.8)) return proves(0.4) ? 0.4 : 0.0;
  if (proves(0.995)) return 0.995;
  return proves(0.95) ? 0.95 : 0.8;
}

// The square-root bound of alpha_M1 (upperCore) with alpha_M2 = lambda_max(M_pi^-1) replaced,
// where the payload's Jacobian J has one column e exactly 0 over the box (the PUMA's flange
// axis, with the payload on it): then B = m^1/2 J^T has row e zero, and with r the other rows,
// M_pi = [A b; b^T d] (the e row last), S = A - b b^T / d its Schur complement,
//   M_pi^-1 B = [S^-1 B_r; -b^T S^-1 B_r / d],   ||M_pi^-1 B|| <= (1 + ||b||^2 / d^2)^1/2 ||S^-1 B_r||,
// and S = S-bar + B_r B_r^T >= B_r B_r^T gives ||S^-1 B_r||^2 <= lambda_max(S^-1). S >= lam I
// holds where M_pi - lam diag(1_r, 0) is positive definite (Schur again), proved with
// alpha_M2's relative bounds at the box's lightest masses (S only grows with M_pi). So
//   ||X||^2 <= (1 + ||b||^2 / d^2) / lam  m ||J||^2,
// and this returns the factor (1 + ||b||^2 / d^2) / lam, +inf where it is not proved. b and d
// are M-bar's (row e of B B^T is zero). lambda_max(S^-1) is the wrist's, not the flange's
// inertia about its own axis, which alpha_M2 carries: some 30 times smaller on the PUMA.
// Where lam bounds S-bar itself (the chain's floor; the relative bounds where the box's lightest
// mass is 0), a quarter of that: with W = S-bar^-1/2 B_r, S^-1 B_r = S-bar^-1/2 W (I + W^T W)^-1,
// whose singular values s / (1 + s^2) are at most 1/2, so ||S^-1 B_r||^2 <= 1 / (4 lam).
double payloadSchurFactor(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box, const IMatrix& J) {
  const Eigen::Index n = J.cols();
  const int e = onlyZeroColumn(J);
  if (e < 0) return kInf;
  // S-bar >= mu P at every theta of the joint limits (the pencil form below, from the chain): a
  // per-run constant, so it is the value of every exit below that proves nothing of its own. It
  // has no factor (1 + ||b||^2 / d^2), which is large where d is a small wrist inertia: about 23
  // on a top box of the Panda's heap, whose Schur floor's factor was 1431 against the pencil's 60.9
  const double pencil_floored = L.schur_axis == e && L.schur_pencil_floor > 0.0
                                    ? (Interval(0.25) / Interval(L.schur_pencil_floor)).hi()
                                    : kInf;
  const VecX<Interval> light = lightestMasses(p, L, box);
  const DualSlots slots = dualSlots(L, light);
  if (slots.count > kMaxDual) return pencil_floored;
  try {
    const SplitDual GD = splitDual(gMatrix<IDual>(p, QuantityKind::AlphaM2, L, dualsOver(light, slots)), slots);
    const Centred ct = centredOffsets(light);
    IMatrix Mc = -gMatrix<Interval>(p, QuantityKind::AlphaM2, L, ct.C), Mbox = -GD.value;
    std::vector<IMatrix> DM(GD.D.size());
    for (size_t i = 0; i < GD.D.size(); ++i) DM[i] = -GD.D[i];
    // lam from the centre's S in floating point, proved at a fraction of it
    const Eigen::MatrixXd Mm = symmetricMidpoint(Mc);
    Eigen::MatrixXd Sc(n - 1, n - 1);
    std::vector<Eigen::Index> r;
    for (Eigen::Index i = 0; i < n; ++i)
      if (i != e) r.push_back(i);
    for (Eigen::Index a = 0; a < n - 1; ++a)
      for (Eigen::Index b = 0; b < n - 1; ++b) Sc(a, b) = Mm(r[a], r[b]) - Mm(r[a], e) * Mm(r[b], e) / Mm(e, e);
    const double lc = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Sc, Eigen::EigenvaluesOnly).eigenvalues()(0);
    // ||b||^2 and d over the box (the natural enclosure met with the mean-value one)
    const IMatrix Mmv = meanValueForm(Mc, DM, ct.T);
    const Interval d = meet(Mbox(e, e), Mmv(e, e));
    Interval b2(0.0);
    for (Eigen::Index a : r) b2 += sqr(Interval(meet(Mbox(a, e), Mmv(a, e)).mag()));
    if (!(d.lo() > 0.0)) return pencil_floored;
    // quarter: lam bounds S-bar, not only S (above); 0.25 is exact
    auto factor = [&](double lam, bool quarter) {
      return ((Interval(1.0) + b2 / sqr(Interval(d.lo()))) / Interval(lam) * Interval(quarter ? 0.25 : 1.0)).hi();
    };
    // S-bar >= schur_floor I at every theta (chainLambdaMinFloor without axis e, on K <= M-bar; the
    // complement is monotone): a bound on boxes of any width, the relative ones below on narrow boxes
    const double floored =
        std::min(pencil_floored, L.schur_axis == e && L.schur_floor > 0.0 ? factor(L.schur_floor, true) : kInf);
    const bool light_is_nominal = mpiIsNominal(p, L, light);  // then the relative bounds prove S-bar >= lam
    auto proves = [&](double lam, bool pencil) { return schurComplementAbove(Mc, Mbox, DM, ct.T, e, d, lam, pencil); };
    // The pencil: ||M_pi^-1 B||^2 = ||P^1/2 S^-1 B_r||^2, and where S >= mu P (P^-1/2 S P^-1/2 >=
    // mu I) this is at most 1 / mu (S >= B_r B_r^T, as above, in P^-1/2's coordinates), a quarter
    // of it where S-bar >= mu P. mu >= lambda_min(S) / (1 + ||b||^2 / d^2) always, and where b
    // misses the complement's weakest direction (the PUMA's wrist) mu is about lambda_min(S):
    // twice to three times smaller a factor than (1 + ||b||^2 / d^2) / lam. mu from the centre's
    // pencil in floating point, proved at a fraction of it; the corner needs d > 0 at the centre.
    if (Mc(e, e).lo() > 0.0) {
      Eigen::VectorXd bc(n - 1);
      for (Eigen::Index a = 0; a < n - 1; ++a) bc(a) = Mm(r[a], e);
      const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(n - 1, n - 1) + bc * bc.transpose() / square(Mm(e, e));
      const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(Sc, P, Eigen::EigenvaluesOnly);
      const double mu = ges.info() == Eigen::Success ? ges.eigenvalues()(0) : 0.0;
      if (mu > 0.0 && std::isfinite(mu))
        if (const double frac = provedFraction([&](double f) { return proves(f * mu, true); }); frac > 0.0)
          return std::min(floored, (Interval(1.0) / Interval(frac * mu) * Interval(light_is_nominal ? 0.25 : 1.0)).hi());
    }
    if (!(lc > 0.0)) return floored;
    if (const double frac = provedFraction([&](double f) { return proves(f * lc, false); }); frac > 0.0)
      return std::min(floored, factor(frac * lc, light_is_nominal));
    return floored;
  } catch (const std::domain_error&) {
  }
  return pencil_floored;
}

// lambda_max(T Q) over every T >= 0 in T and Q > 0 in Q (interval matrices): with Lq the
// floating-point Cholesky factor of Q's midpoint (a point matrix), T Q is similar to
// Lq^T T Lq Lq^-1 Q Lq^-T, and lambda_max(A B) <= lambda_max(A) lambda_max(B) for A, B >= 0;
// Lq^-1 by forward substitution in interval arithmetic. Where Q's midpoint has no Cholesky factor,
// lambda_max(T) lambda_max(Q).
double lambdaMaxProduct(const IMatrix& T, const IMatrix& Q) {
  const Eigen::Index k = Q.rows();
  auto nonneg = [](double x) { return Interval(std::max(x, 0.0)); };
  const Eigen::LLT<Eigen::MatrixXd> llt(symmetricMidpoint(Q));
  if (llt.info() != Eigen::Success)
    return (nonneg(symmetricEigenvalueBounds(T).max_upper) * nonneg(symmetricEigenvalueBounds(Q).max_upper)).hi();
  const Eigen::MatrixXd Lq = llt.matrixL();
  IMatrix Li = IMatrix::Constant(k, k, Interval(0.0));
  for (Eigen::Index c = 0; c < k; ++c)
    for (Eigen::Index r = c; r < k; ++r) {
      Interval s(r == c ? 1.0 : 0.0);
      for (Eigen::Index j = c; j < r; ++j) s -= Interval(Lq(r, j)) * Li(j, c);
      Li(r, c) = s / Interval(Lq(r, r));
    }
  const IMatrix Lqi = toInterval(Lq);
  const double a = symmetricEigenvalueBounds(mul(mul(IMatrix(Lqi.transpose()), T), Lqi)).max_upper;
  const double b = symmetricEigenvalueBounds(mul(mul(Li, Q), IMatrix(Li.transpose()))).max_upper;
  return (nonneg(a) * nonneg(b)).hi();
}

// Each of a symmetric matrix's two enclosures of one entry met
template <class S> MatX<S> symmetricMeet(MatX<S> A) {
  for (Eigen::Index a = 0; a < A.rows(); ++a)
    for (Eigen::Index b = a + 1; b < A.cols(); ++b) A(a, b) = A(b, a) = meet(A(a, b), A(b, a));
  return A;
}

// The 3 x 3 forms of frozenInertiaBound's X_f, generic in S: with J_r the payload's Jacobian
// without column e (all of it where r is every column), Y = N_s J_r^T, H = J_r Y and
// P = m (I + m H)^-1, T = P Y^T P_c Y P and Q = J_r J_r^T, so that ||P_c^1/2 X_f||^2 =
// lambda_max(T Q) (below).
template <class S>
void frozenPayloadForms(const BoundsProblem& p, const PayloadSite& site, const std::vector<RelFrame<S>>& step,
                        const VecX<S>& pi, const std::vector<int>& r, const MatX<S>& Ns, const VecX<S>& b, const S& d,
                        MatX<S>& T, MatX<S>& Q) {
  const MatX<S> J = payloadJacobian<S>(p, site, step, pi);
  const Eigen::Index nr = static_cast<Eigen::Index>(r.size());
  MatX<S> Jr(3, nr), Jrt(nr, 3);
  for (Eigen::Index a = 0; a < nr; ++a)
    for (Eigen::Index k = 0; k < 3; ++k) Jrt(a, k) = Jr(k, a) = J(k, r[static_cast<size_t>(a)]);
  const MatX<S> Y = matMul(Ns, Jrt), Yt = Y.transpose();
  const MatX<S> P = symmetricMeet(payloadP<S>(symmetricMeet(matMul(Jr, Y)), pi(p.uncertainty->payloadMass())));
  MatX<S> K = matMul(Yt, Y);  // Y^T P Y, P = I + b b^T / d^2 (b empty: P = I)
  if (b.size()) {
    const MatX<S> yb = matMul(Yt, MatX<S>(b));
    const S d2 = square(d);
    for (Eigen::Index i = 0; i < 3; ++i)
      for (Eigen::Index j = 0; j < 3; ++j) K(i, j) += yb(i, 0) * yb(j, 0) / d2;
  }
  T = symmetricMeet(matMul(matMul(P, symmetricMeet(K)), P));
  Q = symmetricMeet(matMul(Jr, Jrt));
}

// alpha_M1 with the nominal inertia frozen (a point-mass payload the only uncertainty: M_pi =
// M-bar + B B^T, B = m^1/2 J^T, X = M_pi^-1 B B^T). The square-root bounds (upperCore) give every
// box whose own enclosures fail one value that does not shrink with it; this one does, and it
// resolves the payload's mass and centre of mass inside the box, where they enter through 3 x 3
// matrices only.
// - Frozen M-bar. X_c is the inverse of the floating-point Cholesky factor of M-bar's centre,
//   M_f = (X_c^T X_c)^-1 exactly, and E = X_c M-bar X_c^T - I over the box's angles (the affine
//   form, met with its natural enclosure) has its eigenvalues in [-eps_lo, eps_hi], eps the
//   larger: (1 - eps_lo) M_f <= M-bar <= (1 + eps) M_f, and so for the Schur complements on axis e
//   (monotone, and exact on multiples): (1 - eps_lo) S_f <= S-bar <= (1 + eps) S_f, with
//   S_f^-1 = N_s the (r, r) block of X_c^T X_c.
// - Axis e. Where J's column e is 0 over the box (the payload on the last joint's axis), with
//   M-bar = [A b; b^T d] (e last), S = S-bar + B_r B_r^T and P = I + b b^T / d^2,
//   M_pi^-1 B = [S^-1 B_r; -b^T S^-1 B_r / d], so ||X|| = ||P^1/2 X_r||, X_r = S^-1 B_r B_r^T;
//   elsewhere r is every axis and P = I.
// - The perturbation. With S_f = L L^T, S-bar = L (I + E_s) L^T (-eps_lo I <= E_s <= eps I),
//   W = L^-1 B_r, T0 = I + W W^T and T = T0 + E_s >= (1 - eps_lo) I: X_r - X_f = -S^-1 (S-bar -
//   S_f) X_f = -L^-T T^-1 E_s T0^-1 W B_r^T with X_f = (S_f + B_r B_r^T)^-1 B_r B_r^T, and
//   ||T0^-1 W|| = max s / (1 + s^2) <= 1/2, so
//     ||X|| <= ||P^1/2 X_f|| + kappa ||B_r||,  kappa = (lambda_max(P) lambda_max(N_s))^1/2 eps / (2 (1 - eps_lo)).
// - X_f = m N_s J_r^T (I + m H)^-1 J_r with H = J_r N_s J_r^T (Woodbury), so ||P^1/2 X_f||^2 =
//   lambda_max(T Q) with T and Q of frozenPayloadForms (P from M-bar's b and d, which depend on the
//   angles only): their mean-value forms over the box, met with IDual's enclosures, and
//   lambdaMaxProduct. At a point (eps = 0) the bound is sigma_max(X) itself.
// The payload's mass and centre of mass are then cut into cells, the worst first (its widest side
// relative to the uncertainty set's), until every cell is at most `enough` (the quantity, not its
// square), or `max_cells` cells are spent, or no cells can settle the box: the worst cell's bound
// at its own centre (the angles alone) is above `enough` (tried at 1, 16 and 256 cells), or its
// value at the centre of the box's angles is. Returns the worst cell's bound (+inf where eps_lo >=
// 1 or no form is proved). On the PUMA's top boxes after 60 s (docs/bounds.md) it gives 13.02-13.3
// where the square-root bounds gave 16.42.
double frozenInertiaBound(const BoundsProblem& p, const VariableLayout& L, const VecX<Interval>& box, double enough,
                          int max_cells) {
  const RobotModel& m = p.robot();
  const PayloadSite& site = L.payload;
  if (site.body < 0) return kInf;
  const int n = L.n, pm = p.uncertainty->payloadMass();
  const DualSlots slots = dualSlots(L, box);
  if (slots.count > kMaxDual) return kInf;
  try {
    VecX<Interval> angles = box;  // M-bar's form over the angles only
    for (int i = n; i < box.size(); ++i) angles(i) = Interval(box(i).lo());
    const AffineMatrix A = affineMassForm(p, L, angles);
    Congruence cg;
    if (!congruenceOf(A.Gc, cg)) return kInf;
    const IMatrix Mbox = meanValueForm(A.Gc, A.D, A.U);
    IMatrix E = congruentEnclosure(cg, A.Gc, Mbox, A.D, A.U);
    for (Eigen::Index a = 0; a < n; ++a) E(a, a) -= Interval(1.0);
    const EigenvalueBounds eb = symmetricEigenvalueBounds(E);
    const double eps_lo = std::max(0.0, -eb.min_lower), eps = std::max(eps_lo, eb.max_upper);
    if (!(eps_lo < 1.0) || !std::isfinite(eps)) return kInf;
    const IMatrix J = payloadJacobianOver(p, L, box);
    const int e = onlyZeroColumn(J);
    std::vector<int> r;
    for (int i = 0; i < n; ++i)
      if (i != e) r.push_back(i);
    const Eigen::Index nr = static_cast<Eigen::Index>(r.size());
    const IMatrix XtX = mul(cg.Xt, cg.X);
    IMatrix Ns(nr, nr);
    for (Eigen::Index a = 0; a < nr; ++a)
      for (Eigen::Index b = 0; b < nr; ++b) Ns(a, b) = XtX(r[static_cast<size_t>(a)], r[static_cast<size_t>(b)]);
    // b and d (P's) at the centre's angles and as duals over the box's: M-bar does not depend on
    // the payload, so once for every cell
    VecX<Interval> bC(e >= 0 ? nr : 0);
    VecX<IDual> bD(bC.size());
    Interval dC(1.0), lP(1.0);
    IDual dD(Interval(1.0));
    // the angles are the box's in every cell: their steps at the centre and as duals, once
    VecX<Interval> qc = centredOffsets(box).C.head(n);
    zeroInvariantAngles(L, qc);
    const std::vector<RelFrame<Interval>> stepC = jointSteps(m, qc, 1);
    VecX<IDual> qd = dualsOver(box, slots).head(n);
    zeroInvariantAngles(L, qd);
    const std::vector<RelFrame<IDual>> stepD = jointSteps(m, qd, 1);
    if (e >= 0) {
      const Interval d = Mbox(e, e);
      if (!(d.lo() > 0.0)) return kInf;
      const IMatrix Mc = massMatrixLocal(m, stepC, nominalBodies<Interval>(m));
      const MatX<IDual> MD = massMatrixLocal(m, stepD, nominalBodies<IDual>(m));
      Interval b2(0.0);
      for (Eigen::Index a = 0; a < nr; ++a) {
        const int ra = r[static_cast<size_t>(a)];
        bC(a) = Mc(ra, e);
        bD(a) = MD(ra, e);
        b2 += sqr(Interval(Mbox(ra, e).mag()));
      }
      dC = Mc(e, e);
      dD = MD(e, e);
      lP = Interval(1.0) + b2 / sqr(Interval(d.lo()));  // lambda_max(P) over the box
    }
    const Interval kappa = sqrt_nonneg(lP * Interval(symmetricEigenvalueBounds(Ns).max_upper)) * Interval(eps) /
                           (Interval(2.0) * (Interval(1.0) - Interval(eps_lo)));
    MatX<IDual> NsD(nr, nr);
    for (Eigen::Index a = 0; a < nr; ++a)
      for (Eigen::Index b = 0; b < nr; ++b) NsD(a, b) = IDual(Ns(a, b));
    // ||X|| <= lambda_max(T Q)^1/2 + kappa (m lambda_max(Q))^1/2
    auto bound = [&](const IMatrix& T, const IMatrix& Q, double mass) {
      const Interval lQ(std::max(0.0, symmetricEigenvalueBounds(Q).max_upper));
      return sqrt_nonneg(Interval(lambdaMaxProduct(T, Q))) + kappa * sqrt_nonneg(Interval(mass) * lQ);
    };
    struct Cell {
      VecX<Interval> b;
      double upper, at_centre;  // the quantity's bound over the cell; the same bound at its centre
    };
    auto evaluate = [&](const VecX<Interval>& cb) -> Cell {
      Cell c{cb, kInf, kInf};
      try {
        const VecX<Interval> pc = centredOffsets(cb).C.tail(L.np);
        IMatrix Tc, Qc;
        frozenPayloadForms<Interval>(p, site, stepC, pc, r, Ns, bC, dC, Tc, Qc);
        c.at_centre = bound(Tc, Qc, pc(pm).hi()).hi();
        const VecX<IDual> z = dualsOver(cb, slots);
        MatX<IDual> TD, QD;
        frozenPayloadForms<IDual>(p, site, stepD, VecX<IDual>(z.tail(L.np)), r, NsD, bD, dD, TD, QD);
        meetMeanValue(TD, Tc, z);
        meetMeanValue(QD, Qc, z);
        const auto value = [](const IDual& x) { return x.v; };
        const IMatrix T = TD.unaryExpr(value), Q = QD.unaryExpr(value);
        c.upper = bound(T, Q, cb(n + L.nv + pm).hi()).hi();
      } catch (const std::domain_error&) {  // a pivot not proved non-zero: +inf, to be cut
      }
      return c;
    };
    auto worse = [](const Cell& a, const Cell& b) { return a.upper < b.upper; };
    std::priority_queue<Cell, std::vector<Cell>, decltype(worse)> cells(worse);
    cells.push(evaluate(box));
    const VecX<Interval>& U = p.uncertainty->box();
    const int first = n + L.nv + pm;  // the payload's mass, then its centre of mass
    int spent = 1, next_floor = 1;
    while (spent < max_cells && !(cells.top().upper <= enough) && !(cells.top().at_centre > enough)) {
      const Cell& top = cells.top();
      if (spent >= next_floor) {  // the worst cell at its centre's parameters over the box's angles:
        // above `enough`, no cells settle the box (its angles must be narrower). At 1, 16 and 256 cells.
        VecX<Interval> pt = top.b;
        for (int i = first; i < first + 4; ++i) pt(i) = Interval(top.b(i).mid());
        ++spent;
        next_floor *= 16;
        if (!(evaluate(pt).upper <= enough)) break;
      }
      int dim = -1;
      double w = 0.0;
      for (int i = first; i < first + 4; ++i) {
        const double wi = top.b(i).width() / std::max(U(i - n - L.nv).width(), 1e-300);
        if (top.b(i).lo() < top.b(i).hi() && wi > w) {
          w = wi;
          dim = i;
        }
      }
      if (dim < 0) break;
      const double mid = top.b(dim).mid();
      if (!(mid > top.b(dim).lo() && mid < top.b(dim).hi())) break;
      VecX<Interval> lo = top.b, hi = top.b;
      lo(dim) = Interval(top.b(dim).lo(), mid);
      hi(dim) = Interval(mid, top.b(dim).hi());
      cells.pop();
      cells.push(evaluate(lo));
      cells.push(evaluate(hi));
      spent += 2;
    }
    return cells.top().upper;
  } catch (const std::domain_error&) {
  }
  return kInf;
}

double upperCore(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const VecX<Interval>& box,
                 bool second_order, int* split_dim, double enough, bool woodbury_mass, bool affine_m2) {
  if (split_dim) *split_dim = -1;
  if (k == QuantityKind::AlphaM1 && L.np && woodbury_mass) {
    const PayloadSite& site = L.payload;
    const int im = site.body >= 0 ? L.n + L.nv + p.uncertainty->payloadMass() : -1;
    // the mass's range by payloadMassTerm, the rest at its top; on a narrow range the mean-value
    // form over the whole box (the mass one of its variables) is second order and cheaper alone
    const double m_range = im >= 0 ? p.uncertainty->box()(im - L.n - L.nv).width() : 0.0;
    if (im >= 0 && box(im).lo() < box(im).hi() && box(im).width() > m_range / 16.0) {
      int smear = -1;
      double chord = kInf;
      const double dm = payloadMassTerm(p, L, site, box, &smear, &chord);
      if (!std::isfinite(dm)) {  // M-bar not proved regular: the direct form alone, split where M-bar smears most
        int sd_all = -1;
        const double all = upperCore(p, k, L, box, second_order, &sd_all, enough, false);
        if (split_dim) *split_dim = smear >= 0 && !(all <= enough) ? smear : sd_all;
        return all;
      }
      {
        VecX<Interval> top = box;
        top(im) = Interval(box(im).hi());
        int sd = -1;
        const double main = upperCore(p, k, L, top, second_order, &sd, enough - std::min(dm, chord));
        double u = (Interval(main) + Interval(dm)).hi();
        if (chord < dm && !(u <= enough) && main + chord <= enough) {  // the chord form: the box's lightest mass too
          VecX<Interval> bottom = box;
          bottom(im) = Interval(box(im).lo());
          const double low = upperCore(p, k, L, bottom, second_order, nullptr, enough - chord);
          u = std::min(u, (Interval(std::max(main, low)) + Interval(chord)).hi());
        }
        if (split_dim) {  // the mass where its term is more than the rest's excess over the centre
          const double fc = quantityAt(p, k, L, centre(top));
          *split_dim = !(u - main <= main - fc) ? im : sd;
        }
        if (u <= enough) return u;
        // not settled: the enclosure over the whole box (the mass a variable of its mean-value
        // form) may still be tighter, on boxes where M-bar's solve is only just proved regular
        int sd_all = -1;
        const double all = upperCore(p, k, L, box, second_order, &sd_all, enough, /*woodbury_mass=*/false);
        if (!(all < u)) return u;
        if (split_dim) *split_dim = sd_all;
        return all;
      }
    }
  }
  const int N = L.size();
  if (dualSlots(L, box).count > kMaxDual) second_order = false;
  double lam = kInf;
  try {
    if (second_order && isVectorNorm(k)) {
      lam = normSquaredSecondOrder(p, k, L, box, split_dim);
    } else if (!second_order) {
      lam = symmetricEigenvalueBounds(gMatrix<Interval>(p, k, L, box)).max_upper;
    } else if (k == QuantityKind::AlphaM) {
      // M in its affine form (affineMassForm): lambda_max of the form's range first, then the
      // deflation of M(c) + R + sum_i D_i u_i (second order, the slopes at the centre). Against
      // IDual's mean-value form (the branch below, which alpha_M took before), a lower upper end
      // at equal time on the Panda and fewer boxes on the PUMA (docs/bounds.md, "The mass
      // matrix's affine form").
      const AffineMatrix A = affineMassForm(p, L, box);
      const Eigen::Index n = A.Gc.rows();
      lam = symmetricEigenvalueBounds(meanValueForm(A.Gc, A.D, A.U)).max_upper;  // the form's range
      if (!(phiUpper(phiOf(k), lam) <= enough)) lam = tighter(lam, lambdaMaxSecondOrder(A.Gc, A.D, A.U));
      if (split_dim && !(phiUpper(phiOf(k), lam) <= enough)) {
        // not settled: split along the largest slope at the centre (D_i, the slope times the
        // half-width), unless the remainder is larger than every slope's part. The slopes miss
        // the curvature at a maximum, where they vanish (splitting by them alone left plateaus
        // of boxes on the PUMA): there, where IDual's mean-value form says M smears most (width
        // times |dM/dz_i| over the box), and its value, the natural enclosure, is one more bound.
        Eigen::VectorXd live(N);  // the slopes carry the half-width already
        for (int i = 0; i < N; ++i) live(i) = isZero(A.U(i)) ? -1.0 : 1.0;
        const Smear slope = largestSmear(A.D, live);
        if (slope.side >= 0) *split_dim = slope.side;
        const double smax = slope.value;
        double rmax = 0.0;
        for (Eigen::Index a = 0; a < n; ++a)
          for (Eigen::Index b = 0; b < n; ++b) rmax = std::max(rmax, A.Gc(a, b).rad());
        if (rmax > smax) {
          const DualSlots slots = dualSlots(L, box);
          VecX<IDual> qd = dualsOver(box, slots).head(L.n);  // G = M-bar
          zeroInvariantAngles(L, qd);
          const SplitDual GD = splitDual(massMatrixLocal(p.robot(), qd, nominalBodies<IDual>(p.robot())), slots);
          lam = tighter(lam, symmetricEigenvalueBounds(GD.value).max_upper);
          const Smear smear = largestSmear(GD.D, sideWidths(box));
          if (smear.side >= 0) *split_dim = smear.side;
        }
      }
    } else {
      const DualSlots slots = dualSlots(L, box);
      const SplitDual GD = splitDual(gMatrix<IDual>(p, k, L, dualsOver(box, slots)), slots);
      const IMatrix& Gbox = GD.value;
      const std::vector<IMatrix>& D = GD.D;
      const Eigen::Index n = Gbox.rows();
      lam = n == 1 ? Gbox(0, 0).hi() : symmetricEigenvalueBounds(Gbox).max_upper;
      if (split_dim) {  // the variable whose uncertainty smears G the most (width x |dG/dz_i|)
        // alpha_M2 bounds the smallest eigenvalue of M_pi, whose entries span decades (a 6-joint
        // arm: 3 kg m^2 at the shoulder, 1e-3 at the wrist): what matters there is the smear
        // relative to the diagonal, |dG_ab/dz_i| / sqrt(|G_aa G_bb|), or the shoulder's angles,
        // which smear the large entries most, would always be split first
        Eigen::VectorXd scale = Eigen::VectorXd::Ones(n);
        if (k == QuantityKind::AlphaM2)
          for (Eigen::Index a = 0; a < n; ++a) scale(a) = 1.0 / std::sqrt(std::max(Gbox(a, a).mig(), 1e-300));
        const Smear smear = largestSmear(D, sideWidths(box), &scale);
        if (smear.side >= 0) *split_dim = smear.side;
      }
      if (!(phiUpper(phiOf(k), lam) <= enough)) {  // else the first-order bound settles the box
        const Centred ct = centredOffsets(box);
        const IMatrix Gc = gMatrix<Interval>(p, k, L, ct.C);
        bool unscaled = true;  // the deflation of G itself, last
        // G = -M_pi, M_pi in Mc + sum_i DM_i T_i (met with Mbox): the relative bounds, for wide
        // boxes; an eigensolver that gives up in one leaves the next its turn. Returns the scaled
        // deflation's bound (+inf where it formed none).
        auto relative = [&](const IMatrix& Mc, const IMatrix& Mbox, const std::vector<IMatrix>& DM, const VecX<Interval>& T) {
          double scaled = kInf;
          try {
            lam = tighter(lam, -lambdaMinRelative(Mc, Mbox, DM, T));
          } catch (const std::domain_error&) {
          }
          if (!(phiUpper(phiOf(k), lam) <= enough)) {
            try {
              scaled = -lambdaMinRelativeSecondOrder(Mc, DM, T);
              lam = tighter(lam, scaled);
            } catch (const std::domain_error&) {
            }
          }
          return scaled;
        };
        if (k == QuantityKind::AlphaM2 && n > 1) {
          std::vector<IMatrix> DM(D.size());
          for (size_t i = 0; i < D.size(); ++i) DM[i] = -D[i];
          // where the scaled deflation forms a bound, the unscaled one below settled no box it left
          // on the PUMA (the same 80 873 boxes to 1e-3) and only cost time: skipped
          unscaled = !std::isfinite(relative(IMatrix(-Gc), IMatrix(-Gbox), DM, ct.T));
        }
        // where M_pi is M-bar over the box (mpiIsNominal), the same two bounds on its affine form
        // (affineMassForm: thin slopes at the centre, one remainder), tighter than IDual's
        // mean-value form on wide boxes: on the PUMA's boxes 0.6 rad wide in theta_2..5 they kept
        // lambda_min close to the centre's where IDual's kept about half (a probe). The unscaled
        // deflation's turn stays IDual's. (second_order here: at most kMaxDual free variables.)
        if (k == QuantityKind::AlphaM2 && affine_m2 && n > 1 && !(phiUpper(phiOf(k), lam) <= enough) &&
            mpiIsNominal(p, L, box)) {
          try {
            const AffineMatrix A = affineMassForm(p, L, box);
            relative(A.Gc, meanValueForm(A.Gc, A.D, A.U), A.D, A.U);
          } catch (const std::domain_error&) {
          }
        }
        if (unscaled && !(phiUpper(phiOf(k), lam) <= enough)) lam = tighter(lam, lambdaMaxSecondOrder(Gc, D, ct.T));
      }
    }
  } catch (const std::domain_error&) {
    // an interval pivot or divisor contained 0 somewhere: keep whatever bound was formed
    if (second_order && !std::isfinite(lam)) {
      try {
        lam = symmetricEigenvalueBounds(gMatrix<Interval>(p, k, L, box)).max_upper;
      } catch (const std::domain_error&) {
        lam = kInf;
      }
    }
  }
  if (k == QuantityKind::AlphaM1 && L.np && !(phiUpper(phiOf(k), std::isnan(lam) ? kInf : lam) <= enough)) {
    // sigma_max(M_pi^-1 (M-bar - M_pi)) <= sigma_max(M-bar - M_pi) / lambda_min(M_pi) = sigma_max(M-bar
    // - M_pi) alpha_M2: finite as soon as lambda_min(M_pi) > 0 is proved, long before the solve
    // above closes on wide boxes; both factors at the vertices of the parameter box where the
    // model is affine there
    try {
      int m2_split = -1;  // where the solve above failed, split where lambda_min(M_pi) is smeared most
      // (M2's layout is M1's; without the affine form, whose cost bought alpha_M1 nothing: on the
      // PUMA, 85 055 boxes and 104.06 in 120 s with it at acab671 against 90 441 and 103.31
      // without at 4272855, one run each)
      const double m2 = upperUnshrunk(p, QuantityKind::AlphaM2, L, box, second_order, &m2_split, -kInf, nullptr, false);
      // while lambda_min(M_pi) > 0 is not proved, split where it is smeared most; after that the
      // solve's failure is the widths of theta and pi together: the widest side
      if (split_dim && *split_dim < 0) *split_dim = std::isfinite(m2) ? kSplitWidestAll : m2_split;
      const double smax = sigmaMaxDeltaM(p, L, box);
      if (std::isfinite(m2) && std::isfinite(smax)) lam = tighter(lam, sqr(Interval(smax) * Interval(m2)).hi());
      const PayloadSite& site = L.payload;
      if (std::isfinite(m2) && site.body >= 0 && L.nominal_inertias_psd) {
        // X = M_pi^-1 B B^T with B = m^1/2 J^T and M_pi = M-bar + B B^T >= B B^T (M-bar >= 0), so
        // B^T M_pi^-1 B <= I and B^T M_pi^-2 B <= lambda_max(M_pi^-1) B^T M_pi^-1 B: hence
        //   ||X|| <= ||M_pi^-1 B|| ||B|| <= (alpha_M2 m lambda_max(J J^T))^1/2,
        // the square root of the ratio bound above (whose sigma_max(M-bar - M_pi) is m ||J||^2)
        const VecX<Interval> pib = box.tail(L.np);
        const std::vector<RelFrame<Interval>> steps = payloadStepsOver(p, L, box);
        const IMatrix J = payloadJacobian<Interval>(p, site, steps, pib);
        const PayloadReaches reaches = payloadReaches(p, site, pib);
        // the columns' bounds need a chain of revolute joints (reaches.ok); without, no Gram bound
        const double sJ = payloadJacobianNorm2Over(reaches, J, reaches.ok ? payloadColumns(p, site, steps, pib) : PayloadColumns{});
        const int im = L.n + L.nv + p.uncertainty->payloadMass();
        const Interval mtop(box(im).hi());
        // m ||J||^2 = sigma_max(M_pi - M-bar) <= smax, M's own enclosure in local frames: on the
        // PUMA's boxes wide in the wrist's angles a third of mtop times J J^T's bound (a probe)
        const double mJ2 = std::min((mtop * Interval(std::max(sJ, 0.0))).hi(), std::isfinite(smax) ? smax : kInf);
        // every bound below is a factor times m ||J||^2: the smallest factor, then the product
        double factor = m2;
        // and with W = M-bar^-1/2 B, M_pi^-1 B = M-bar^-1/2 W (I + W^T W)^-1, whose singular values
        // s / (1 + s^2) are at most 1/2: ||X||^2 <= lambda_max(M-bar^-1) m ||J||^2 / 4, with
        // lambda_max(M-bar^-1) <= 1 / the chain's floor at every theta, and <= alpha_M2 where the
        // box's lightest mass is 0 (M_pi there is M-bar)
        const bool light_nominal = mpiIsNominal(p, L, lightestMasses(p, L, box));
        double inv_nominal = light_nominal ? m2 : kInf;
        if (L.lambda_min_floor > 0.0)
          inv_nominal = std::min(inv_nominal, (Interval(1.0) / Interval(L.lambda_min_floor)).hi());
        if (std::isfinite(inv_nominal)) factor = tighter(factor, (Interval(inv_nominal) * Interval(0.25)).hi());
        factor = tighter(factor, payloadSchurFactor(p, L, box, J));
        // and M-bar's Schur form, where the box's lightest mass is above 0: b and d are M-bar's at
        // every mass and S = S-bar + B_r B_r^T, so S-bar's bound holds for all of them, with the
        // quarter (without it, the heavier half of a split mass range was bounded some 7 times
        // above the whole range's on the PUMA's wide boxes, and a mass split gained nothing)
        if (!light_nominal) {
          VecX<Interval> bare = box;
          bare(im) = Interval(0.0);
          if (mpiIsNominal(p, L, lightestMasses(p, L, bare))) factor = tighter(factor, payloadSchurFactor(p, L, bare, J));
        }
        auto timesMJ = [&](double m_j2) { return (Interval(factor) * Interval(m_j2)).hi(); };  // rounded up
        if (std::isfinite(mJ2)) lam = tighter(lam, timesMJ(mJ2));
        VecX<Interval> top = box;
        top(im) = mtop;
        if (!(phiUpper(phiOf(k), lam) <= enough) && std::isfinite(factor) && dualSlots(L, top).count <= kMaxDual) {
          // not settled: lambda_max(M_pi - M-bar) at the top mass (m J^T J grows with m) from its
          // affine form over the box's angles and centre of mass, as alpha_M bounds M-bar's; on
          // the PUMA's top boxes (0.6 rad in theta_4) 0.656 against sigmaMaxDeltaM's 0.783 and
          // the sampled 0.653, but 3.9 against 1.70 on the Panda's, some 1.4 rad wide
          try {
            const AffineMatrix A = affineMassForm(p, L, top, /*payload_delta=*/true);
            const double range = symmetricEigenvalueBounds(meanValueForm(A.Gc, A.D, A.U)).max_upper;
            lam = tighter(lam, timesMJ(tighter(range, lambdaMaxSecondOrder(A.Gc, A.D, A.U))));
          } catch (const std::domain_error&) {
          }
        }
      }
      if (std::isfinite(m2) && m2 > 0.0) {
        const double lmin = (Interval(1.0) / Interval(m2)).lo();
        const double centred = m1Centred(p, L, box, lmin);
        if (std::isfinite(centred)) lam = tighter(lam, sqr(Interval(centred)).hi());
      }
    } catch (const std::domain_error&) {
    }
  }
  if (std::isnan(lam)) lam = kInf;
  if (k == QuantityKind::BetaKin) lam = std::min(lam, L.x_norm2_over_w);  // over the box's part in W
  // alpha_M2 where M's own enclosures proved no lambda_min > 0: the smears that chose the split
  // are of a bound that failed, and such a box settles only once about every angle is narrower
  // (the Panda's wide boxes, docs/bounds.md): split the widest free angle rather than one angle
  // again (the heap's widest side, -1, which takes the parameters too, did less: 338.96 against
  // 336.41 on the Panda in 300 s)
  if (k == QuantityKind::AlphaM2 && split_dim && !(lam < 0.0)) {
    const int widest = widestFreeAngle(L, box);
    if (widest >= 0) *split_dim = widest;
  }
  if (k == QuantityKind::AlphaM2 && L.lambda_min_floor > 0.0) lam = tighter(lam, -L.lambda_min_floor);  // any box
  // lambda_min(M_pi) >= lambda_min(M-bar) >= lambda_min(K), where M's own bound and the floor are
  // unsettled and more than 1.25 times the centre's value: K is below M, so only a loose bound of
  // M leaves it room (the PUMA's alpha_M2 boxes, within 1e-3 of the value, would pay and gain nothing)
  if (k == QuantityKind::AlphaM2 && !L.rotational_inertias.empty() && !(phiUpper(phiOf(k), lam) <= enough) &&
      !(phiUpper(phiOf(k), lam) <= 1.25 * quantityAt(p, k, L, centre(box)))) {
    const double lk = rotationalLambdaMin(p, L, box);
    if (lk > 0.0) lam = tighter(lam, -lk);
  }
  // still unsettled (a wide box): the chain's floor over the box's own angles
  if (k == QuantityKind::AlphaM2 && !L.rotational_inertias.empty() && !(phiUpper(phiOf(k), lam) <= enough)) {
    const double lb = chainFloorOnBox(p, L, box, lam < 0.0 ? -lam : 0.0, enough);
    if (lb > 0.0) lam = tighter(lam, -lb);
  }
  return phiUpper(phiOf(k), lam);
}
}  // namespace

// The class of a z box for a quantity that does not depend on theta_1 (VariableLayout::drop_first):
// that of its projection, i.e. whether some theta_1 of the box's range puts the rest of it in
// W x V. theta_1 is cut into slices here rather than split in the heap, where boxes that differ
// only in theta_1 would each carry the same enclosure. `slices` (in: the parent's, empty for
// the whole of box(0); out: the box's) are bisected breadth first until one is proved inside W
// (then every point of the other variables has a theta_1 in W), or they are as narrow as the
// box's other angles that move the tip, or a budget of classifications is spent; slices proved outside W go
// (exact: only points outside W are removed) and box(0) shrinks to the hull of the others.
// A box passes its slices to its halves, so the refinement goes on over the generations.
// `theta1` gets the middles of the slices, the inside one first: candidates for the centre.
BoxClass classifyOverFirst(const BoundsProblem& p, const VariableLayout& L, VecX<Interval>& box,
                           std::vector<Interval>& slices, std::vector<double>& theta1,
                           const std::vector<bool>& moves_tip, int max_calls) {
  constexpr int kMaxSlices = 32;
  double wmin = 0.0;  // as narrow as the other angles that move the tip (jointsMovingTip)
  for (int i = 1; i < L.n; ++i)
    if (moves_tip[i]) wmin = std::max(wmin, box(i).width());
  std::deque<Interval> pending;
  if (slices.empty()) {
    pending.push_back(box(0));
  } else {
    for (const Interval& s : slices) {  // the parent's slices, cut to this box's range
      const double lo = std::max(s.lo(), box(0).lo()), hi = std::min(s.hi(), box(0).hi());
      if (lo <= hi) pending.push_back(Interval(lo, hi));
    }
  }
  std::vector<Interval> kept;
  bool inside = false;
  theta1.clear();
  VecX<Interval> q = box.head(L.n);
  for (int calls = 0; !pending.empty();) {
    const Interval s = pending.front();
    pending.pop_front();
    if (inside || calls >= max_calls) {  // not examined: kept whole
      kept.push_back(s);
      continue;
    }
    q(0) = s;
    const BoxClass c = p.workspace->classify(q);
    ++calls;
    if (c == BoxClass::Outside) continue;
    if (c == BoxClass::Inside) {
      inside = true;
      theta1.insert(theta1.begin(), s.mid());
    } else if (s.width() > wmin && s.mid() > s.lo() && s.mid() < s.hi()) {
      pending.push_back(Interval(s.lo(), s.mid()));
      pending.push_back(Interval(s.mid(), s.hi()));
      continue;
    } else {
      theta1.push_back(s.mid());
    }
    kept.push_back(s);
  }
  if (kept.empty()) {
    slices.clear();
    return BoxClass::Outside;
  }
  std::sort(kept.begin(), kept.end(), [](const Interval& a, const Interval& b) { return a.lo() < b.lo(); });
  slices.clear();  // touching slices merged while there are too many
  for (const Interval& s : kept) {
    if (!slices.empty() && kept.size() > static_cast<size_t>(kMaxSlices) && slices.back().hi() >= s.lo())
      slices.back() = Interval(slices.back().lo(), std::max(slices.back().hi(), s.hi()));
    else
      slices.push_back(s);
  }
  box(0) = Interval(slices.front().lo(), slices.back().hi());
  theta1.push_back(box(0).lo());  // where a slice at the floating-point resolution touches W
  theta1.push_back(box(0).hi());
  return withSpeeds(p, L, box, inside ? BoxClass::Inside : BoxClass::Boundary);
}

// The chain's floors (chainLambdaMinFloor) that alpha_M2's and alpha_M1's enclosures use, once per
// run: a bisection of passes along the chain each, about 90 ms on the Panda, too costly for
// layoutOf's per-point callers. Where the bodies below M_pi are known (layoutOf).
namespace {
void addChainFloors(const BoundsProblem& p, QuantityKind k, VariableLayout& L) {
  if ((k == QuantityKind::AlphaM2 || k == QuantityKind::AlphaM1) && !L.rotational_inertias.empty()) {
    // the chain's floor of M-bar, where it beats globalLambdaMin's
    L.lambda_min_floor = std::max(L.lambda_min_floor, chainLambdaMinFloor(p.robot(), L.rotational_inertias, L.nominal_inertias_psd));
    if (k == QuantityKind::AlphaM1 && L.payload.body >= 0) {  // for payloadSchurFactor's axis
      L.schur_axis = L.payload.body;
      L.schur_floor = chainLambdaMinFloor(p.robot(), L.rotational_inertias, L.nominal_inertias_psd, L.schur_axis);
      // the pencil's floor, with M-bar's corner d at its upper end over the joint limits (exact
      // where the axis is the last: its body's inertia about it, the same at every theta)
      try {
        const VecX<Interval> q = p.workspace->limitBox();  // a continuous joint: one whole turn
        const double d_hi = massMatrixLocal(p.robot(), q, bodiesBelowMpi(p))(L.schur_axis, L.schur_axis).hi();
        if (d_hi > 0.0 && std::isfinite(d_hi))
          L.schur_pencil_floor = chainLambdaMinFloor(p.robot(), L.rotational_inertias, L.nominal_inertias_psd, L.schur_axis, d_hi);
      } catch (const std::domain_error&) {
      }
    }
  }
}
}  // namespace

QuantityResult certifyQuantity(const BoundsProblem& p, QuantityKind k, const CertifyOptions& opt) {
  const auto t0 = Clock::now();
  VariableLayout L = layoutOf(p, k);
  addChainFloors(p, k, L);
  QuantityResult res;
  res.key = quantityKey(k);
  if ((k == QuantityKind::AlphaM1 || k == QuantityKind::AlphaDC) && !p.uncertain()) {
    res.status = "certified";  // the actual robot is the nominal one: M1 = 0, dC = 0 exactly
    res.note = "no uncertainty set: the actual robot is the nominal one";
    const std::vector<Eigen::VectorXd> s = p.workspace->seeds(1);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(L.size());
    z.head(L.n) = s.front();
    fillWitness(p, L, z, res);
    res.seconds = since(t0);
    return res;
  }
  double best = -kInf;
  Eigen::VectorXd witness;
  // z as a witness candidate; v is its value when the caller has it already
  auto consider = [&](const Eigen::VectorXd& z, double v = std::numeric_limits<double>::quiet_NaN()) {
    if (!inDomain(p, L, z)) return;
    if (std::isnan(v)) v = quantityAt(p, k, L, z);
    if (!std::isfinite(v)) return;  // a floating-point singular J proves nothing: the boxes decide
    if (v > best || witness.size() == 0) {
      best = v;
      witness = z;
    }
  };
  const VecX<Interval> D0 = domainBox(p, k);
  // variables the quantity depends on (an invariant theta_1 or theta_n matters only for W)
  std::vector<bool> relevant(D0.size(), true);
  if (L.drop_first) relevant[0] = false;
  if (L.drop_last) relevant[L.n - 1] = false;
  const std::vector<int> vdims = vertexDims(p, k, L, D0);  // enclosed vertex by vertex: never split
  for (int i : vdims) relevant[i] = false;
  if (L.inner_speeds) {  // resolved inside the enclosure: never split
    for (int i = L.n; i < L.n + L.nv; ++i) relevant[i] = false;
    for (int i = 0; i < L.np; ++i)
      if (p.uncertainty->isFriction(i)) relevant[L.n + L.nv + i] = false;
  }
  const std::vector<bool> moves_tip = jointsMovingTip(p.robot());  // the angles that decide W
  // theta_1 matters only for W: resolved inside each box's classification, never split in the heap
  const bool project_first = L.drop_first && moves_tip[0];
  // W's theta_1-invariant constraints, which shrink the boxes on W's boundary
  // (contractByInvariantW), where the first joint turns about the height axis or about a
  // coordinate axis of its own frame (the Panda's)
  const InvariantConstraints w_inv = invariantConstraints(p);
  const bool contract_w = w_inv.radial || w_inv.height;
  // A box on W's boundary alternates its splits: the smear's choice, then the widest angle that
  // moves the tip, which resolves W. Not when the smear chose an angle that does not move the
  // tip (the PUMA's wrist) and every angle that does is already narrower: the contraction and
  // theta_1's slices have resolved what such an angle could, and halving it again would waste
  // every second generation (PUMA alpha_J, 30 s on one worker: gap 0.044 before, certified 1e-3
  // after; docs/bounds.md, "Boundary splits").
  const int first_tip_angle = project_first ? 1 : 0;  // theta_1 is resolved by its slices
  auto tipAnglesNarrower = [&](const VecX<Interval>& b, int split) {
    if (split < 0 || split >= L.n || moves_tip[split]) return false;
    for (int i = first_tip_angle; i < L.n; ++i)
      if (moves_tip[i] && !(b(i).width() < b(split).width())) return false;
    return true;
  };
  std::priority_queue<Box> heap;
  // One box's evaluation, without shared state (workers run it in parallel): its class, the
  // value at its centre (for parameters enclosed vertex by vertex, the best of the vertices at
  // the centre's theta; evaluated once, as witness candidate and for the self-check) and its
  // enclosure. `prune_below` is a witness value known when the evaluation started.
  struct Evaluated {
    bool keep = false;
    Box box;
    Eigen::VectorXd c;
    double vc = std::numeric_limits<double>::quiet_NaN();
    bool c_in = false;  //!< c lies in the domain
  };
  auto evaluate = [&](VecX<Interval> b, int depth, double prune_below, std::vector<Interval> slices,
                      const Eigen::VectorXd& known) {  // known: the witness whose value is prune_below
    Evaluated e;
    if (!contractSpeeds(p, L, b)) return e;  // the box misses the speed ball
    // W's theta_1-invariant constraints first: they shrink a box across them, and while a box
    // still crosses one, no theta_1 can put all of it in W, so its theta_1 slices are examined
    // only briefly (for slices outside W), not cut down to the other angles' widths
    bool crosses = false;
    if (contract_w && !contractByInvariantW(p, w_inv, L.n, b, &crosses)) return e;
    std::vector<double> theta1;
    const BoxClass cls = project_first ? classifyOverFirst(p, L, b, slices, theta1, moves_tip, crosses ? 4 : 64)
                                       : classifyZ(p, L, b);
    if (cls == BoxClass::Outside) return e;
    e.c = centre(b);
    if (project_first) {  // the first theta_1 candidate that puts the centre in W (a witness)
      e.c(0) = theta1.front();
      for (size_t i = 0; i < theta1.size() && i < 8; ++i) {
        Eigen::VectorXd t = e.c;
        t(0) = theta1[i];
        if (inDomain(p, L, t)) {
          e.c = t;
          break;
        }
      }
    }
    e.vc = quantityAt(p, k, L, e.c);
    if (!vdims.empty()) {
      const Eigen::VectorXd c0 = e.c;
      for (unsigned mask = 0; mask < (1u << vdims.size()); ++mask) {
        const Eigen::VectorXd cv = vertexOf(c0, b, vdims, mask);
        const double v = quantityAt(p, k, L, cv);
        if (v > e.vc) {
          e.vc = v;
          e.c = cv;
        }
      }
    }
    int split = -1;
    // a box whose bound cannot beat a value attained in the domain is dropped: the witness, or
    // the centre's value when the centre is in the domain (and only then: outside W x V x Pi it
    // is no lower bound of the supremum)
    bool& c_in = e.c_in;
    c_in = inDomain(p, L, e.c);
    const double attained = std::isfinite(e.vc) && e.vc > prune_below && c_in ? e.vc : prune_below;
    Eigen::VectorXd hint;  // alpha_dC: the enclosure's best speeds and parameters, a witness candidate
    const double u = upperOverBox(p, k, L, b, opt.second_order, &split, attained, &hint);
    if (hint.size()) {
      Eigen::VectorXd t = e.c;
      t.tail(L.nv + L.np) = hint.tail(L.nv + L.np);
      if (inDomain(p, L, t)) {
        const double v = quantityAt(p, k, L, t);
        if (v > e.vc || !c_in) {
          e.vc = v;
          e.c = t;
          c_in = true;
        }
      }
    }
    // self-check: an enclosure of the box must hold the value at its centre (or at the point
    // evaluated instead), in or out of W; where the enclosures use W's constraints
    // (VariableLayout::inDomainOnly) only when that point lies in the domain. A sound enclosure never fails this; a broken one
    // (a bug, or the test-only shrink) does.
    if ((c_in || !L.inDomainOnly()) && std::isfinite(e.vc) && e.vc > u * (1.0 + 1e-9) + 1e-300)
      throw NumericalError("the enclosure of " + res.key + " over a box is below the value at its centre (" +
                           std::to_string(u) + " < " + std::to_string(e.vc) + "): the certificate would be wrong");
    // and the value at the witness, where the box holds it (a point of the domain, so this holds
    // for every layout; the coordinates the quantity does not depend on are not compared). This
    // catches a broken enclosure of a box whose centre lies outside W, where the check above is
    // skipped for enclosures that hold only inside the domain.
    if (known.size() && std::isfinite(prune_below) && u < prune_below * (1.0 - 1e-9) - 1e-300) {
      bool holds = true;
      for (int i = 0; i < b.size() && holds; ++i)
        if (relevant[i] || i >= L.n) holds = b(i).contains(known(i));
      if (holds)
        throw NumericalError("the enclosure of " + res.key + " over a box is below the value at the witness inside it (" +
                             std::to_string(u) + " < " + std::to_string(prune_below) + "): the certificate would be wrong");
    }
    if (std::isfinite(u) && u <= attained) return e;  // cannot beat a witness
    double size = 0.0;
    for (int i = 0; i < b.size(); ++i) size += b(i).width() / std::max(D0(i).width(), 1e-300);
    // boxes on the boundary of W alternate: the smear's choice, then the widest angle that
    // moves the tip (which resolves the classification), unless those are narrower already
    const bool resolve_w = cls == BoxClass::Boundary && depth % 2 != 0 && !tipAnglesNarrower(b, split);
    e.keep = true;
    e.box = Box{b, u, resolve_w ? -1 : split, size, cls, depth, std::move(slices)};
    return e;
  };
  // its result, with the shared state held: the witness candidate, then the box unless pruned
  auto apply = [&](Evaluated& e) {
    if (e.c_in && std::isfinite(e.vc) && (e.vc > best || witness.size() == 0)) {  // consider(), domain known
      best = e.vc;
      witness = e.c;
    }
    if (e.keep && !(std::isfinite(e.box.upper) && e.box.upper <= best)) heap.push(std::move(e.box));
  };
  auto push = [&](const VecX<Interval>& b, int depth) {
    Evaluated e = evaluate(b, depth, best, {}, witness);
    apply(e);
  };
  for (const Eigen::VectorXd& s : p.workspace->seeds(8)) {  // throws when W is empty
    Eigen::VectorXd z = centre(D0);
    z.head(L.n) = s;
    consider(z);
  }
  {  // global search (NLopt): a good witness early prunes more boxes. Its 16 seeds (the default;
    // 8 before) found the Panda's alpha_dC witness 9.398 where 8 found 9.269.
    SearchOptions so;
    so.time_limit = std::min(1.0, 0.05 * opt.time_limit);
    const QuantityResult g = globalSearch(p, k, so);
    if (g.witness_theta.size()) {
      Eigen::VectorXd z(L.size());
      z << g.witness_theta, g.witness_theta_dot, g.witness_params;
      consider(z);
    }
  }
  if (witness.size()) localAscent(p, k, L, witness, best);
  // coordinate ascent, then Ipopt (0.5 s), from the witness
  auto polishWitness = [&]() {
    localAscent(p, k, L, witness, best);
    RefineOptions ro;
    ro.time_limit = 0.5;
    refineWitness(p, k, witness, best, ro);
  };
  bool unbounded = false;
  auto trySingular = [&]() {
    if (k == QuantityKind::AlphaJI && witness.size() && !unbounded && proveSingularNear(p, L, witness)) unbounded = true;
  };
  trySingular();
  if (!unbounded) push(D0, 0);
  double last_progress = 0.0;
  long cells = 1;
  double best_at_last_try = best;
  res.status = "certified";
  // Best-first over opt.threads workers sharing the heap. A worker pops the top box, splits it
  // and evaluates both halves without the lock; the boxes in flight count towards the upper
  // end (`inflight`), so the stopping test never misses a region, and on a stop every worker
  // first puts its halves back: the heap then covers the whole domain again.
  std::mutex mu;
  std::condition_variable cv;
  std::multiset<double> inflight;
  int busy = 0;
  bool stop = unbounded;
  std::exception_ptr failure;
  std::vector<Box> unsplittable;  // boxes at the floating-point resolution (their upper ends count in U)
  double U_final = -kInf;
  bool refined_at_final = false;
  long next_climb = 1024;
  // the stopping test: the bracket [best, U] meets rel_tol (or both ends are 0)
  auto closed = [&](double U) {
    return (best > 0.0 && std::isfinite(U) && (U - best) <= opt.rel_tol * U) || (best == 0.0 && U <= 0.0);
  };
  auto worker = [&]() {
    std::unique_lock<std::mutex> lk(mu);
    while (!stop) {
      if (heap.empty()) {
        if (busy == 0) {  // nothing left to split: the witness is the supremum, or the boxes at resolution decide
          if (!unsplittable.empty() && !closed(U_final)) res.status = "time_limit";
          break;
        }
        cv.wait(lk);
        continue;
      }
      double U = std::max(heap.top().upper, U_final);
      if (!inflight.empty()) U = std::max(U, *inflight.rbegin());
      if (closed(U)) break;
      if (since(t0) > opt.time_limit || cells >= opt.max_boxes) {
        res.status = "time_limit";
        break;
      }
      if (k == QuantityKind::AlphaJI && !std::isfinite(U) && best > 10.0 * best_at_last_try) {
        best_at_last_try = best;  // the witness moved towards a singularity: try to prove one
        localAscent(p, k, L, witness, best);
        trySingular();
        if (unbounded) break;
      }
      Box top = heap.top();
      heap.pop();
      // alpha_JI: a sign change of det J between two opposite corners of a box inside W proves
      // a singular configuration in W (intermediate value theorem on the segment between them)
      if (k == QuantityKind::AlphaJI && !std::isfinite(top.upper) && classifyZ(p, L, top.b) == BoxClass::Inside) {
        Eigen::VectorXd lo(L.n), hi(L.n);
        for (int i = 0; i < L.n; ++i) {
          lo(i) = top.b(i).lo();
          hi(i) = top.b(i).hi();
        }
        const Interval d0 = detAt(p.robot(), lo), d1 = detAt(p.robot(), hi);
        if ((d0.positive() && d1.negative()) || (d0.negative() && d1.positive())) {
          unbounded = true;
          witness = centre(top.b);
          heap.push(top);
          break;
        }
      }
      // split the widest side, widths of speeds and parameters scaled to those of the angles
      int dim = top.split;
      if (dim == 0 && project_first) dim = -1;  // theta_1 is resolved by classifyOverFirst
      const bool widest = dim < 0;
      double wmax = -1.0;
      for (int i = 0; i < top.b.size() && widest; ++i) {
        if (top.b(i).lo() == top.b(i).hi()) continue;  // a fixed variable
        if (i == 0 && project_first) continue;  // resolved by classifyOverFirst
        if (!relevant[i] && top.cls != BoxClass::Boundary) continue;  // the quantity does not depend on it
        // a box on the boundary of W x V: only theta and theta_dot decide its class, and wide
        // angles are what make enclosures infinite; parameters are split by their smear, or where
        // the enclosure asked for the widest side of all (kSplitWidestAll)
        if (top.cls == BoxClass::Boundary && i >= L.n + L.nv && top.split != kSplitWidestAll) continue;
        // nor, on the boundary, an angle that does not move the tip (it cannot resolve W)
        if (top.cls == BoxClass::Boundary && i < L.n && !moves_tip[i] && !relevant[i]) continue;
        if (top.cls == BoxClass::Boundary && i < L.n && !moves_tip[i] && top.split != kSplitWidestAll &&
            top.depth % 2 != 0) continue;
        if (i >= L.n + L.nv && !relevant[i]) continue;  // parameters enclosed vertex by vertex
        if (i >= L.n && !relevant[i] && L.inner_speeds) continue;  // speeds and friction: inside the enclosure
        const double w = top.b(i).width() / std::max(D0(i).width(), 1e-300);
        if (w > wmax) {
          wmax = w;
          dim = i;
        }
      }
      auto splittable = [&](int d) {
        const double m = top.b(d).mid();
        return m > top.b(d).lo() && m < top.b(d).hi();
      };
      if (dim < 0 || !splittable(dim)) {  // none, or at the floating-point resolution: the widest side that is not
        double w_alt = -1.0;
        dim = -1;
        for (int i = 0; i < top.b.size(); ++i) {
          // a variable the quantity does not depend on only where it can resolve W (theta_1 on
          // the boundary: the classification's slices may not have resolved it yet); splitting
          // it elsewhere would only double boxes with the same enclosure
          const bool decides_w = top.cls == BoxClass::Boundary && i < L.n && moves_tip[i];
          if (!splittable(i) || (!relevant[i] && !decides_w)) continue;
          const double w = top.b(i).width() / std::max(D0(i).width(), 1e-300);
          if (w > w_alt) {
            w_alt = w;
            dim = i;
          }
        }
      }
      if (dim < 0) {  // no side can be split: the box stays, its upper end counting in U
        unsplittable.push_back(top);
        U_final = std::max(U_final, top.upper);
        if (!refined_at_final && witness.size()) {  // the supremum is near: make sure the witness gets there
          refined_at_final = true;
          polishWitness();
        }
        continue;
      }
      const double mid = top.b(dim).mid();
      VecX<Interval> a = top.b, b = top.b;
      a(dim) = Interval(top.b(dim).lo(), mid);
      b(dim) = Interval(mid, top.b(dim).hi());
      const auto slot = inflight.insert(top.upper);
      ++busy;
      const double prune_below = best;
      const Eigen::VectorXd known = witness;  // its point, copied with the lock held
      lk.unlock();
      Evaluated ea, eb;
      std::exception_ptr err;
      try {
        ea = evaluate(a, top.depth + 1, prune_below, top.slices, known);
        eb = evaluate(b, top.depth + 1, prune_below, top.slices, known);
      } catch (...) {
        err = std::current_exception();
      }
      lk.lock();
      inflight.erase(slot);
      --busy;
      if (err) {
        if (!failure) failure = err;
        heap.push(top);  // keeps the heap a cover of the domain
        break;
      }
      // a half lies in its parent: the parent's bound holds for it too (enclosures need not be
      // monotone, the inner searches of alpha_dC least of all)
      for (Evaluated* e : {&ea, &eb})
        if (e->keep) e->box.upper = std::min(e->box.upper, top.upper);
      apply(ea);
      apply(eb);
      cells += 2;
      cv.notify_all();
      // now and then (at 2^k boxes) a local ascent from the box that holds U: the worst case may
      // sit where no box centre falls in W (a corner of W), and a better witness prunes more
      if (cells >= next_climb && !heap.empty()) {
        next_climb *= 2;
        const VecX<Interval> tb = heap.top().b;
        const unsigned seed = static_cast<unsigned>(cells);
        ++busy;
        lk.unlock();
        Eigen::VectorXd z;
        double v = -kInf;
        try {
          std::mt19937 rng(seed);
          std::uniform_real_distribution<double> u01(0.0, 1.0);
          Eigen::VectorXd t(tb.size());
          for (int j = 0; j < 64; ++j) {
            for (int i = 0; i < tb.size(); ++i) t(i) = tb(i).lo() + (tb(i).hi() - tb(i).lo()) * u01(rng);
            if (!inDomain(p, L, t)) continue;
            const double tv = quantityAt(p, k, L, t);
            if (std::isfinite(tv) && tv > v) {
              v = tv;
              z = t;
            }
          }
          if (z.size()) localAscent(p, k, L, z, v);
        } catch (...) {
          err = std::current_exception();
        }
        lk.lock();
        --busy;
        if (err) {
          if (!failure) failure = err;
          break;
        }
        if (z.size()) consider(z, v);
      }
      if (opt.progress && since(t0) - last_progress > 1.0) {
        last_progress = since(t0);
        std::fprintf(stderr, "  %s: %ld boxes, bracket [%.9g, %.9g], %.1f s\n", res.key.c_str(), cells, best,
                     heap.empty() ? best : heap.top().upper, last_progress);
      }
    }
    stop = true;  // whoever leaves first stops the others; they put their halves back first
    cv.notify_all();
  };
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < std::max(1, opt.threads); ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
  }
  const bool at_resolution = !unsplittable.empty();
  for (Box& b : unsplittable) heap.push(std::move(b));  // the heap covers the domain again
  if (failure) std::rethrow_exception(failure);
  if (witness.size() == 0)
    throw InputError("no configuration of the workspace was found for " + res.key + "; expected a reachable W");
  if (!unbounded) polishWitness();  // a box centre may have beaten the global search's witness
  fillWitness(p, L, witness, res);
  res.cells = cells;
  res.lower = best;
  if (unbounded) {
    res.status = "unbounded";
    res.lower = kInf;
    res.upper = kInf;
    res.rel_gap = kInf;
    res.note = "det J changes sign between two points of a segment proved inside W: a singular configuration lies in W (witness: the most singular point found)";
  } else {
    res.upper = heap.empty() ? best : std::max(best, heap.top().upper);
    if (res.upper == 0.0 && res.lower == 0.0)
      res.rel_gap = 0.0;
    else
      res.rel_gap = (res.upper > 0.0 && std::isfinite(res.upper)) ? (res.upper - res.lower) / res.upper : kInf;
    if (!std::isfinite(res.upper)) res.note = "no finite upper bound was reached within the limits";
    if (at_resolution && res.note.empty()) res.note = "boxes reached the floating-point resolution";
    // the last refinement of the witness may close a bracket that the loop left open (an
    // upper end is a proof whenever it was reached; the tolerance is met or not by the pair)
    if (res.status == "time_limit" && std::isfinite(res.upper) && res.rel_gap <= opt.rel_tol) {
      res.status = "certified";
      res.note = "closed by the final refinement of the witness";
    }
  }
  res.seconds = since(t0);
  return res;
}

QuantityResult gridEstimate(const BoundsProblem& p, QuantityKind k, long N) {
  const auto t0 = Clock::now();
  const VariableLayout L = layoutOf(p, k);
  const VecX<Interval> D0 = domainBox(p, k);
  long total = 1;
  for (int i = 0; i < L.n; ++i) total *= N;
  QuantityResult res;
  res.key = quantityKey(k);
  res.status = "heuristic";
  double best = -kInf;
  Eigen::VectorXd z = centre(D0), bestz;
  for (long idx = 0; idx < total; ++idx) {
    long r = idx;
    for (int i = 0; i < L.n; ++i) {
      const long j = r % N;
      r /= N;
      z(i) = N == 1 ? D0(i).mid() : D0(i).lo() + (D0(i).hi() - D0(i).lo()) * static_cast<double>(j) / (N - 1);
    }
    if (!inDomain(p, L, z)) continue;
    ++res.cells;
    const double v = quantityAt(p, k, L, z);
    if (v > best) {
      best = v;
      bestz = z;
    }
  }
  res.lower = best;
  res.upper = kInf;  // a grid proves nothing about the supremum
  if (bestz.size()) fillWitness(p, L, bestz, res);
  res.seconds = since(t0);
  return res;
}

double testing::payloadChordBound(const BoundsProblem& p, const VecX<Interval>& box) {
  const VariableLayout L = layoutOf(p, QuantityKind::AlphaM1);
  if (L.payload.body < 0 || box.size() != L.size()) return kInf;
  double chord = kInf;
  payloadMassTerm(p, L, L.payload, box, nullptr, &chord);  // no smear: only the chord is asked for
  return chord;
}

std::pair<double, double> testing::payloadCapOver(const BoundsProblem& p, const VecX<Interval>& box) {
  const PayloadCap cap = cstab::payloadCapOver(p, layoutOf(p, QuantityKind::AlphaDC), box);
  return {cap.j2, cap.kappa};
}
IMatrix testing::payloadCrossForm(const BoundsProblem& p, const VecX<Interval>& box, const VecX<Interval>& a) {
  const VariableLayout L = layoutOf(p, QuantityKind::AlphaDC);
  const int n = L.n;
  if (box.size() != L.size() || a.size() != n) return IMatrix(0, 0);
  const PayloadCap cap = cstab::payloadCapOver(p, L, box);
  if (cap.T.empty()) return IMatrix(0, 0);
  IMatrix P = IMatrix::Constant(n, n, Interval(0.0));
  const Interval m2 = Interval(-2.0) * box(L.n + L.nv + p.uncertainty->payloadMass());  // as ballBound forms it
  for (size_t j = 0; j < cap.T.size(); ++j)
    for (Eigen::Index r = 0; r < cap.T[j].rows(); ++r)
      for (Eigen::Index c = 0; c < cap.T[j].cols(); ++c) P(r, c) += m2 * a(static_cast<Eigen::Index>(j)) * cap.T[j](r, c);
  return P;
}
VecX<Interval> testing::payloadGravityOver(const BoundsProblem& p, const VecX<Interval>& box) {
  const VariableLayout L = layoutOf(p, QuantityKind::AlphaDC);
  if (box.size() != L.size() || L.payload.body < 0) return VecX<Interval>(0);
  const PayloadCap cap = cstab::payloadCapOver(p, L, box);
  if (cap.gJ.size() != L.n) return VecX<Interval>(0);
  return VecX<Interval>(box(L.n + L.nv + p.uncertainty->payloadMass()) * cap.gJ.array());  // as ballBound forms it
}
double testing::payloadGravityBound(const BoundsProblem& p, const VecX<Interval>& box, const VecX<Interval>& mu, int pieces) {
  const VariableLayout L = layoutOf(p, QuantityKind::AlphaDC);
  if (box.size() != L.size() || L.payload.body < 0 || mu.size() != L.n) return kInf;
  return gravityTorqueBound(payloadGravityPieces(p, L, box, pieces), Interval(box(L.n + L.nv + p.uncertainty->payloadMass()).mag()), mu);
}
Eigen::VectorXd testing::dcVectorAt(const BoundsProblem& p, const Eigen::VectorXd& z) {
  const VariableLayout L = layoutOf(p, QuantityKind::AlphaDC);
  return normVector<double>(p, QuantityKind::AlphaDC, L, z);
}
double testing::payloadAccelerationGain(const BoundsProblem& p) {
  if (!p.uncertain()) return kInf;
  return cstab::payloadAccelerationGain(payloadReaches(p, payloadSite(p), p.uncertainty->box()));  // the anonymous namespace's
}
double testing::payloadSchurFactor(const BoundsProblem& p, const VecX<Interval>& box) {
  const VariableLayout L = layoutOf(p, QuantityKind::AlphaM1);
  if (L.payload.body < 0 || box.size() != L.size()) return kInf;
  return cstab::payloadSchurFactor(p, L, box, payloadJacobianOver(p, L, box));  // the anonymous namespace's
}

double testing::frozenInertiaBound(const BoundsProblem& p, const VecX<Interval>& box, double enough, int max_cells) {
  const VariableLayout L = layoutOf(p, QuantityKind::AlphaM1);
  if (L.payload.body < 0 || box.size() != L.size()) return kInf;
  return cstab::frozenInertiaBound(p, L, box, enough, max_cells);
}

double testing::trustRegionSecondOrder(const IMatrix& Gc, const std::vector<IMatrix>& D, const VecX<Interval>& T,
                                       const IVector& b) {
  if (Gc.rows() != Gc.cols() || b.size() != Gc.rows() || static_cast<size_t>(T.size()) != D.size()) return kInf;
  return cstab::trustRegionSecondOrder(Gc, D, T, b);
}

}  // namespace cstab
