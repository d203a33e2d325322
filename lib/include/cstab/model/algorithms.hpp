// Kinematics and dynamics of a chain, written once, generic in the scalar: the same code
// runs on double (search), on cstab::Interval (certification: every operation is an
// enclosure, so the results enclose the exact values over a joint box) and on automatic-
// differentiation scalars (gradients). Spatial quantities are 6-vectors [w; v] expressed in
// the base frame at the base origin (Featherstone's notation in a fixed frame).
//
// There is no data-dependent branch on the scalar anywhere below, so an interval run never
// has to choose a branch.
#pragma once

#include "cstab/model/robot.hpp"
#include "cstab/numeric/interval.hpp"

#include <Eigen/Core>

#include <cmath>
#include <type_traits>
#include <vector>

namespace cstab {

template <class S> using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S> using Mat3 = Eigen::Matrix<S, 3, 3>;
template <class S> using Vec6 = Eigen::Matrix<S, 6, 1>;
template <class S> using Mat6 = Eigen::Matrix<S, 6, 6>;
template <class S> using VecX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <class S> using MatX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

namespace detail {
template <class S> Vec3<S> cross(const Vec3<S>& a, const Vec3<S>& b) {
  Vec3<S> r;
  r(0) = a(1) * b(2) - a(2) * b(1);
  r(1) = a(2) * b(0) - a(0) * b(2);
  r(2) = a(0) * b(1) - a(1) * b(0);
  return r;
}
template <class S> Mat3<S> skew(const Vec3<S>& a) {
  Mat3<S> K;
  K << S(0.0), -a(2), a(1), a(2), S(0.0), -a(0), -a(1), a(0), S(0.0);
  return K;
}
template <class S> Mat3<S> mul(const Mat3<S>& A, const Mat3<S>& B) {
  Mat3<S> R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = A(i, 0) * B(0, j) + A(i, 1) * B(1, j) + A(i, 2) * B(2, j);
  return R;
}
template <class S> Vec3<S> mul(const Mat3<S>& A, const Vec3<S>& b) {
  Vec3<S> r;
  for (int i = 0; i < 3; ++i) r(i) = A(i, 0) * b(0) + A(i, 1) * b(1) + A(i, 2) * b(2);
  return r;
}
template <class S> Mat3<S> cast3(const Eigen::Matrix3d& M) {
  Mat3<S> R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = S(M(i, j));
  return R;
}
template <class S> Vec3<S> cast3(const Eigen::Vector3d& v) { return Vec3<S>(S(v(0)), S(v(1)), S(v(2))); }
// Rotation by angle q about the unit axis a: I + sin q [a]x + (1 - cos q) [a]x^2 (Rodrigues).
template <class S> Mat3<S> axisRotation(const Eigen::Vector3d& a, const S& q) {
  using std::cos;
  using std::sin;
  const S s = sin(q), c1 = S(1.0) - cos(q);
  Eigen::Matrix3d K, K2;
  K << 0.0, -a(2), a(1), a(2), 0.0, -a(0), -a(1), a(0), 0.0;
  K2 = K * K;
  Mat3<S> R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = S(i == j ? 1.0 : 0.0) + s * S(K(i, j)) + c1 * S(K2(i, j));
  return R;
}
}  // namespace detail

// Frames of every moving body and of the tip, in the base frame.
template <class S> struct ChainFrames {
  std::vector<Mat3<S>> R;   //!< body i orientation
  std::vector<Vec3<S>> p;   //!< body i origin (on joint i's axis)
  std::vector<Vec3<S>> z;   //!< joint i axis, base frame
  Mat3<S> R_tip;
  Vec3<S> p_tip;
};

template <class S> ChainFrames<S> forwardKinematics(const RobotModel& m, const VecX<S>& q) {
  ChainFrames<S> f;
  Mat3<S> R = detail::cast3<S>(Eigen::Matrix3d(Eigen::Matrix3d::Identity()));
  Vec3<S> p = detail::cast3<S>(Eigen::Vector3d(Eigen::Vector3d::Zero()));
  for (int i = 0; i < m.dof(); ++i) {
    const ChainJoint& j = m.joints[i];
    const Mat3<S> Rj = detail::mul(R, detail::cast3<S>(j.R_origin));
    const Vec3<S> pj = p + detail::mul(R, detail::cast3<S>(j.p_origin));
    const Vec3<S> z = detail::mul(Rj, detail::cast3<S>(j.axis));
    if (j.kind == JointKind::Revolute) {
      R = detail::mul(Rj, detail::axisRotation<S>(j.axis, q(i)));
      p = pj;
    } else {
      R = Rj;
      p = pj + z * q(i);
    }
    f.R.push_back(R);
    f.p.push_back(p);
    f.z.push_back(z);
  }
  f.R_tip = detail::mul(R, detail::cast3<S>(m.R_tip));
  f.p_tip = p + detail::mul(R, detail::cast3<S>(m.p_tip));
  return f;
}

// Motion subspace of joint i at the base origin: [z; p x z] (revolute) or [0; z] (prismatic).
template <class S> Vec6<S> motionSubspace(const RobotModel& m, const ChainFrames<S>& f, int i) {
  Vec6<S> s;
  if (m.joints[i].kind == JointKind::Revolute) {
    s.template head<3>() = f.z[i];
    s.template tail<3>() = detail::cross(f.p[i], f.z[i]);
  } else {
    s.template head<3>() = detail::cast3<S>(Eigen::Vector3d(Eigen::Vector3d::Zero()));
    s.template tail<3>() = f.z[i];
  }
  return s;
}

// Geometric Jacobian of the tip, all six rows [v; w] in the base frame (6 x n).
template <class S> MatX<S> geometricJacobian(const RobotModel& m, const ChainFrames<S>& f) {
  const int n = m.dof();
  MatX<S> J(6, n);
  for (int i = 0; i < n; ++i) {
    Vec3<S> v, w;
    if (m.joints[i].kind == JointKind::Revolute) {
      v = detail::cross(f.z[i], Vec3<S>(f.p_tip - f.p[i]));
      w = f.z[i];
    } else {
      v = f.z[i];
      w = detail::cast3<S>(Eigen::Vector3d(Eigen::Vector3d::Zero()));
    }
    for (int r = 0; r < 3; ++r) {
      J(r, i) = v(r);
      J(3 + r, i) = w(r);
    }
  }
  return J;
}

// The task Jacobian: the rows of the geometric Jacobian selected by task_space (n x n).
template <class S> MatX<S> taskJacobian(const RobotModel& m, const ChainFrames<S>& f) {
  const MatX<S> J = geometricJacobian(m, f);
  MatX<S> Jt(m.task_rows.size(), m.dof());
  for (size_t r = 0; r < m.task_rows.size(); ++r) Jt.row(r) = J.row(m.task_rows[r]);
  return Jt;
}

// Inertial parameters of a body, linear in the physical parameters (so that an interval box
// of masses and COMs needs no division): mass m, first moment h = m c and rotational
// inertia about the frame origin I_O = I_c - m [c]x^2, all in that body's frame.
template <class S> struct BodyParams {
  S m;
  Vec3<S> h;
  Mat3<S> I_O;
};

// In S's arithmetic throughout (h = m c, I_O = I_c - m [c]x^2), so that for an interval S
// the result encloses the exact parameters of the part's doubles.
template <class S> BodyParams<S> toParams(const RigidInertia& b) {
  BodyParams<S> r;
  r.m = S(b.mass);
  const Vec3<S> c = detail::cast3<S>(b.com);
  r.h = c * r.m;
  const Mat3<S> C = detail::skew(c);
  r.I_O = detail::cast3<S>(b.inertia) - detail::mul(C, C) * r.m;
  return r;
}

// The same body seen from a frame in which its frame has rotation R and origin p:
//   h' = m p + R h,   I_O' = R I_O R^T - m [p]x^2 - ([p]x [R h]x + [R h]x [p]x).
template <class S> BodyParams<S> transformParams(const BodyParams<S>& b, const Mat3<S>& R, const Vec3<S>& p) {
  BodyParams<S> r;
  r.m = b.m;
  const Vec3<S> Rh = detail::mul(R, b.h);
  r.h = p * b.m + Rh;
  const Mat3<S> P = detail::skew(p), H = detail::skew(Rh);
  r.I_O = detail::mul(detail::mul(R, b.I_O), Mat3<S>(R.transpose())) - detail::mul(P, P) * b.m -
          (detail::mul(P, H) + detail::mul(H, P));
  return r;
}

template <class S> BodyParams<S> addParams(const BodyParams<S>& a, const BodyParams<S>& b) {
  return {a.m + b.m, a.h + b.h, a.I_O + b.I_O};
}

// The nominal (URDF) bodies of the chain: each the sum of its URDF links (ChainJoint::parts),
// moved to the body's frame in S's arithmetic. For an interval S this encloses the exact sum of
// the links' doubles, which the uncertainty set's bodies (UncertainModel::bodies, the same sum
// with some parameters replaced) also enclose: M-bar - M_pi is then that of the parameters'
// difference, with no rounding of a lumped double body between them. ChainJoint::body, the
// lumped double, serves only joints without parts (models built by hand).
// Scalars built on intervals (IDual) get the interval sums as constants: the same enclosures,
// at a twentieth of the cost.
template <class S> std::vector<BodyParams<S>> nominalBodies(const RobotModel& m) {
  std::vector<BodyParams<S>> out;
  if constexpr (!std::is_same_v<S, double> && !std::is_same_v<S, Interval> && std::is_constructible_v<S, Interval>) {
    for (const BodyParams<Interval>& b : nominalBodies<Interval>(m)) {
      BodyParams<S> c;
      c.m = S(b.m);
      for (int r = 0; r < 3; ++r) {
        c.h(r) = S(b.h(r));
        for (int k = 0; k < 3; ++k) c.I_O(r, k) = S(b.I_O(r, k));
      }
      out.push_back(c);
    }
  } else {
    auto part = [](const LinkPart& l) {
      return transformParams(toParams<S>(l.nominal), detail::cast3<S>(l.R), detail::cast3<S>(l.p));
    };
    for (const ChainJoint& j : m.joints) {
      if (j.parts.empty()) {
        out.push_back(toParams<S>(j.body));
        continue;
      }
      BodyParams<S> b = part(j.parts[0]);
      for (size_t k = 1; k < j.parts.size(); ++k) b = addParams(b, part(j.parts[k]));
      out.push_back(b);
    }
  }
  return out;
}

// Spatial inertia at the base origin, base-frame axes ([w; v] ordering):
//   [[I_O, [h]x], [[h]x^T, m 1]]  with the body's parameters moved to the base frame.
template <class S> Mat6<S> spatialInertia(const BodyParams<S>& body, const Mat3<S>& R, const Vec3<S>& p) {
  const BodyParams<S> w = transformParams(body, R, p);
  const Mat3<S> H = detail::skew(w.h);
  Mat6<S> I;
  I.template topLeftCorner<3, 3>() = w.I_O;
  I.template topRightCorner<3, 3>() = H;
  I.template bottomLeftCorner<3, 3>() = Mat3<S>(H.transpose());
  I.template bottomRightCorner<3, 3>() = detail::cast3<S>(Eigen::Matrix3d(Eigen::Matrix3d::Identity())) * w.m;
  return I;
}

// Joint-space inertia matrix M(q), composite rigid body algorithm:
// M_ij = S_i^T I^c_max(i,j) S_j with I^c_k the composite inertia of bodies k..n.
template <class S>
MatX<S> massMatrix(const RobotModel& m, const ChainFrames<S>& f, const std::vector<BodyParams<S>>& bodies) {
  const int n = m.dof();
  std::vector<Vec6<S>> Sv(n);
  std::vector<Mat6<S>> Ic(n);
  for (int i = 0; i < n; ++i) Sv[i] = motionSubspace(m, f, i);
  for (int i = n - 1; i >= 0; --i) {
    Ic[i] = spatialInertia(bodies[i], f.R[i], f.p[i]);
    if (i + 1 < n) Ic[i] = Ic[i] + Ic[i + 1];
  }
  MatX<S> M(n, n);
  for (int j = 0; j < n; ++j) {
    const Vec6<S> F = Ic[j] * Sv[j];
    for (int i = 0; i <= j; ++i) {
      S v = Sv[i](0) * F(0);
      for (int r = 1; r < 6; ++r) v = v + Sv[i](r) * F(r);
      M(i, j) = v;
      M(j, i) = v;
    }
  }
  return M;
}

// C(q, qdot): Coriolis, centrifugal and gravity torques, the recursive Newton-Euler algorithm
// at zero joint acceleration (so that M qddot + C = tau, (1)).
template <class S> MatX<S> massMatrix(const RobotModel& m, const ChainFrames<S>& f) {
  return massMatrix(m, f, nominalBodies<S>(m));
}

namespace detail {
template <class S> Vec6<S> crossMotion(const Vec6<S>& V, const Vec6<S>& X) {  // V x X (motion)
  const Vec3<S> w = V.template head<3>(), v = V.template tail<3>(), a = X.template head<3>(), b = X.template tail<3>();
  Vec6<S> r;
  r.template head<3>() = cross(w, a);
  r.template tail<3>() = cross(v, a) + cross(w, b);
  return r;
}
template <class S> Vec6<S> crossForce(const Vec6<S>& V, const Vec6<S>& F) {  // V x* F (force)
  const Vec3<S> w = V.template head<3>(), v = V.template tail<3>(), a = F.template head<3>(), b = F.template tail<3>();
  Vec6<S> r;
  r.template head<3>() = cross(w, a) + cross(v, b);
  r.template tail<3>() = cross(w, b);
  return r;
}
template <class S> S dot6(const Vec6<S>& a, const Vec6<S>& b) {  // left to right, as written out
  S v = a(0) * b(0);
  for (int r = 1; r < 6; ++r) v = v + a(r) * b(r);
  return v;
}
}  // namespace detail

template <class S>
VecX<S> biasForces(const RobotModel& m, const ChainFrames<S>& f, const VecX<S>& qd, const Eigen::Vector3d& gravity,
                   const std::vector<BodyParams<S>>& bodies) {
  const int n = m.dof();
  std::vector<Vec6<S>> Sv(n), Fv(n);
  Vec6<S> V, A;
  for (int r = 0; r < 6; ++r) V(r) = S(0.0);
  A = V;
  for (int r = 0; r < 3; ++r) A(3 + r) = S(-gravity(r));  // the base accelerates against gravity
  for (int i = 0; i < n; ++i) {
    Sv[i] = motionSubspace(m, f, i);
    V = V + Sv[i] * qd(i);
    A = A + detail::crossMotion(V, Vec6<S>(Sv[i] * qd(i)));
    const Mat6<S> I = spatialInertia(bodies[i], f.R[i], f.p[i]);
    Fv[i] = I * A + detail::crossForce(V, Vec6<S>(I * V));
  }
  VecX<S> tau(n);
  Vec6<S> Fc = Fv[n - 1];
  for (int i = n - 1; i >= 0; --i) {
    if (i < n - 1) Fc = Fc + Fv[i];
    tau(i) = detail::dot6(Sv[i], Fc);
  }
  return tau;
}

template <class S>
VecX<S> biasForces(const RobotModel& m, const ChainFrames<S>& f, const VecX<S>& qd, const Eigen::Vector3d& gravity) {
  return biasForces(m, f, qd, gravity, nominalBodies<S>(m));
}

// Body k's frame in body k-1's coordinates (body -1: the base), for the algorithms that work in
// body frames (here biasCoefficientsLocal; in the certifier M and J as well).
template <class S> struct RelFrame {
  Mat3<S> R;
  Vec3<S> p;
};
template <class S>
RelFrame<S> jointStep(const ChainJoint& jt, const S& q) {  // body k-1 -> body k (coordinates of k in k-1)
  RelFrame<S> f;
  const Mat3<S> Ro = detail::cast3<S>(jt.R_origin);
  f.p = detail::cast3<S>(jt.p_origin);
  if (jt.kind == JointKind::Revolute) {
    f.R = detail::mul(Ro, detail::axisRotation<S>(jt.axis, q));
  } else {
    f.R = Ro;
    f.p = f.p + detail::mul(Ro, detail::cast3<S>(jt.axis)) * q;
  }
  return f;
}
// step[k] = jointStep(joint k, q(k)) for k >= first: body k in body k-1's coordinates (the
// earlier entries are left unset, for algorithms that never leave body 0).
template <class S> std::vector<RelFrame<S>> jointSteps(const RobotModel& m, const VecX<S>& q, int first = 0) {
  std::vector<RelFrame<S>> step(static_cast<size_t>(m.dof()));
  for (int k = first; k < m.dof(); ++k) step[k] = jointStep<S>(m.joints[k], q(k));
  return step;
}
// The composite of bodies k..n-1 in body k's frame, carried inwards one joint at a time (one
// transform of the composite per joint). Moving each body to frame k through the product of the
// steps between costs n^2 / 2 transforms and was measured 7 % wider on the PUMA's and the
// Panda's mass matrices (docs/bounds.md).
template <class S>
std::vector<BodyParams<S>> compositeInwards(const std::vector<RelFrame<S>>& step, const std::vector<BodyParams<S>>& bodies) {
  const int n = static_cast<int>(bodies.size());
  std::vector<BodyParams<S>> comp(bodies.size());
  if (n == 0) return comp;
  comp[n - 1] = bodies[n - 1];
  for (int k = n - 2; k >= 0; --k) comp[k] = addParams(bodies[k], transformParams(comp[k + 1], step[k + 1].R, step[k + 1].p));
  return comp;
}
// The axes z[i] and origins o[i] of joints i <= k in body k's frame: joint k's own axis at the
// origin, then the steps walked inwards (body k in body i's coordinates, inverted). z and o must
// hold at least k + 1 entries.
template <class S>
void axesInFrame(const RobotModel& m, const std::vector<RelFrame<S>>& step, int k, std::vector<Vec3<S>>& z,
                 std::vector<Vec3<S>>& o) {
  const Mat3<S> I3 = detail::cast3<S>(Eigen::Matrix3d(Eigen::Matrix3d::Identity()));
  const Vec3<S> zero = detail::cast3<S>(Eigen::Vector3d(Eigen::Vector3d::Zero()));
  z[k] = detail::cast3<S>(m.joints[k].axis);
  o[k] = zero;
  Mat3<S> Rb = I3;  // body k in body i's coordinates
  Vec3<S> pb = zero;
  for (int i = k - 1; i >= 0; --i) {  // T(i -> k) = step[i+1] * T(i+1 -> k)
    pb = step[i + 1].p + detail::mul(step[i + 1].R, pb);
    Rb = detail::mul(step[i + 1].R, Rb);
    const Mat3<S> RbT = Rb.transpose();
    z[i] = detail::mul(RbT, detail::cast3<S>(m.joints[i].axis));
    o[i] = -detail::mul(RbT, pb);
  }
}
namespace detail {
// A joint's motion subspace from its axis z and origin o in some frame: [z; o x z] if revolute,
// [0; z] if prismatic.
template <class S> Vec6<S> motionVector(JointKind kind, const Vec3<S>& z, const Vec3<S>& o) {
  Vec6<S> s;
  if (kind == JointKind::Revolute) {
    s.template head<3>() = z;
    s.template tail<3>() = cross(o, z);
  } else {
    s.template head<3>() = cast3<S>(Eigen::Vector3d(Eigen::Vector3d::Zero()));
    s.template tail<3>() = z;
  }
  return s;
}
}  // namespace detail

// The bias forces as a quadratic form in theta_dot plus gravity's part,
//   C(theta, theta_dot) = sum_{a <= b} theta_dot_a theta_dot_b c_ab(theta) + g(theta),
// each coefficient directly (no differences of bias forces at unit speeds). With S_i joint i's
// motion subspace and I^c_k the composite inertia of bodies k..n-1, all in body k's frame, the
// recursive Newton-Euler algorithm sums to
//   c_ab(j) = S_j . [I^c_k (S_a x S_b) + S_a x* I^c_k S_b + S_b x* I^c_k S_a]   (a < b),
//   c_aa(j) = S_j . [S_a x* I^c_k S_a],                 k = max(a, b, j),
//   g(j)    = S_j . I^c_j a_g,   a_g = [0; -gravity] in body j's frame,
// the Christoffel form of C through composite inertias. The same numbers in exact arithmetic in
// any frame; in interval arithmetic biasCoefficientsLocal evaluates each term in the frame of the
// outermost joint it involves (the composite carried inwards as in the certifier's mass matrix),
// biasCoefficients in the frame of given ChainFrames. c is ordered by pairs (0,0), (0,1), ...,
// (0,n-1), (1,1), ..., (n-1,n-1).
template <class S> struct BiasCoefficients {
  VecX<S> g;
  std::vector<VecX<S>> c;
};
namespace detail {
// The sums above for one k: Sv[i] (i <= k) and comp (I^c_k) in one frame, ag = -gravity there.
template <class S>
void biasCoefficientsAt(int n, int k, const std::vector<Vec6<S>>& Sv, const BodyParams<S>& comp, const Vec3<S>& ag,
                        BiasCoefficients<S>& out) {
  auto inertiaTimes = [&](const Vec6<S>& X) {  // I^c_k X = [I_O w + h x v; m v - h x w]
    const Vec3<S> w = X.template head<3>(), v = X.template tail<3>();
    Vec6<S> r;
    r.template head<3>() = mul(comp.I_O, w) + cross(comp.h, v);
    r.template tail<3>() = v * comp.m - cross(comp.h, w);
    return r;
  };
  std::vector<Vec6<S>> P(static_cast<size_t>(k + 1));
  for (int i = 0; i <= k; ++i) P[i] = inertiaTimes(Sv[i]);
  Vec6<S> A;
  for (int r = 0; r < 3; ++r) {
    A(r) = S(0.0);
    A(3 + r) = ag(r);
  }
  out.g(k) = dot6(Sv[k], inertiaTimes(A));
  for (int a = 0; a <= k; ++a)
    for (int b = a; b <= k; ++b) {
      Vec6<S> Y = crossForce(Sv[a], P[b]);
      if (a < b) Y = Y + crossForce(Sv[b], P[a]) + inertiaTimes(crossMotion(Sv[a], Sv[b]));
      VecX<S>& c = out.c[static_cast<size_t>(a * n - a * (a - 1) / 2 + (b - a))];
      if (b == k) {
        for (int j = 0; j <= k; ++j) c(j) = dot6(Sv[j], Y);
      } else {
        c(k) = dot6(Sv[k], Y);
      }
    }
}
template <class S> BiasCoefficients<S> emptyCoefficients(int n) {
  BiasCoefficients<S> out;
  out.g = VecX<S>(n);
  out.c.assign(static_cast<size_t>(n * (n + 1) / 2), VecX<S>(n));
  return out;
}
}  // namespace detail

// In body frames (term by term in the outermost joint's frame), from the joint steps.
template <class S>
BiasCoefficients<S> biasCoefficientsLocal(const RobotModel& m, const std::vector<RelFrame<S>>& step,
                                          const Eigen::Vector3d& gravity, const std::vector<BodyParams<S>>& bodies) {
  const int n = m.dof();
  if (n == 0) return detail::emptyCoefficients<S>(0);
  const std::vector<BodyParams<S>> comp = compositeInwards(step, bodies);
  BiasCoefficients<S> out = detail::emptyCoefficients<S>(n);
  Vec3<S> ag;  // -gravity in body k's frame
  for (int r = 0; r < 3; ++r) ag(r) = S(-gravity(r));
  std::vector<Vec6<S>> Sv(n);
  std::vector<Vec3<S>> z(n), o(n);
  for (int k = 0; k < n; ++k) {
    ag = detail::mul(Mat3<S>(step[k].R.transpose()), ag);
    axesInFrame(m, step, k, z, o);  // motion subspaces of joints i <= k in body k's frame
    for (int i = 0; i <= k; ++i) Sv[i] = detail::motionVector(m.joints[i].kind, z[i], o[i]);
    detail::biasCoefficientsAt(n, k, Sv, comp[k], ag, out);
  }
  return out;
}
template <class S>
BiasCoefficients<S> biasCoefficientsLocal(const RobotModel& m, const VecX<S>& q, const Eigen::Vector3d& gravity,
                                          const std::vector<BodyParams<S>>& bodies) {
  return biasCoefficientsLocal(m, jointSteps(m, q), gravity, bodies);
}

// In the base frame, from given frames (spatial quantities about the frames' origin).
template <class S>
BiasCoefficients<S> biasCoefficients(const RobotModel& m, const ChainFrames<S>& f, const Eigen::Vector3d& gravity,
                                     const std::vector<BodyParams<S>>& bodies) {
  const int n = m.dof();
  BiasCoefficients<S> out = detail::emptyCoefficients<S>(n);
  if (n == 0) return out;
  std::vector<Vec6<S>> Sv(n);
  for (int i = 0; i < n; ++i) Sv[i] = motionSubspace(m, f, i);
  Vec3<S> ag;
  for (int r = 0; r < 3; ++r) ag(r) = S(-gravity(r));
  BodyParams<S> comp = transformParams(bodies[n - 1], f.R[n - 1], f.p[n - 1]);
  for (int k = n - 1; k >= 0; --k) {
    if (k < n - 1) comp = addParams(comp, transformParams(bodies[k], f.R[k], f.p[k]));
    detail::biasCoefficientsAt(n, k, Sv, comp, ag, out);
  }
  return out;
}

}  // namespace cstab
