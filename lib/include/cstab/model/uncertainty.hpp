// The actual robot as a function of a parameter vector pi (DESIGN §2, §6): M_pi(theta),
// C_pi(theta, theta_dot) for pi in the box Pi of the problem's uncertainty set. The URDF
// stays the nominal model M-bar, C-bar; the nominal point lies in Pi.
//
// Parameters, in this order: for each uncertain link its mass (when a range is given), its
// COM offset (3, when given), its inertia about the COM (6, when given; otherwise the
// nominal inertia scaled by mass / nominal mass, or kept as it is when the nominal mass is 0);
// the payload's mass and COM (4); per joint with friction the viscous and Coulomb coefficients
// (2). Friction enters C as b theta_dot + f_c sign(theta_dot), with sign hulled to [-1, 1] on
// an interval that contains 0 (the set-valued Coulomb law at rest).
#pragma once

#include "cstab/io/problem.hpp"
#include "cstab/model/algorithms.hpp"
#include "cstab/numeric/dual.hpp"
#include "cstab/numeric/interval.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace cstab {

namespace detail {
inline double signOf(double x) { return static_cast<double>((x > 0.0) - (x < 0.0)); }
inline Interval signOf(const Interval& x) {
  if (x.lo() > 0.0) return Interval(1.0);
  if (x.hi() < 0.0) return Interval(-1.0);
  if (x.lo() == 0.0 && x.hi() == 0.0) return Interval(0.0);
  return Interval(-1.0, 1.0);  // both branches: the hull
}
template <class S> S signOf(const S& x) { return S(signOf(static_cast<double>(x.value()))); }
// Interval duals: the sign with a zero derivative, which is the derivative only where the sign
// is constant over the box. Elsewhere a mean-value form would be wrong, so this throws
// std::domain_error (the enclosures then keep their first-order bound); the certifier takes
// the branches of the law in turn instead (frictionTorque's `sign`).
inline IDual signOf(const IDual& x) {
  const Interval& v = x.value();
  if (!(v.lo() > 0.0 || v.hi() < 0.0 || (v.lo() == 0.0 && v.hi() == 0.0)))
    throw std::domain_error("sign(theta_dot) is not constant over the box");
  return IDual(signOf(v));
}
}  // namespace detail

class UncertainModel {
 public:
  UncertainModel() = default;
  // Resolves link and joint names against the chain; throws InputError naming `where` and
  // the line of the entry that does not fit.
  UncertainModel(const RobotModel& robot, const UncertaintySpec& spec, const std::string& where);

  int dim() const { return static_cast<int>(lo_.size()); }
  const std::vector<std::string>& names() const { return names_; }
  VecX<Interval> box() const;
  Eigen::VectorXd nominalPoint() const;  //!< the parameters of the URDF model (clipped into the box)
  bool empty() const { return dim() == 0; }
  // True when the body parameters and the friction torques are affine in pi over `pi_box`:
  // no centre of mass varies in it (then m c and m [c]^2 are linear in the masses, and a
  // mass-scaled or explicit inertia is linear too). A norm of something affine in pi is convex
  // in pi, and lambda_min of a matrix affine in pi is concave: their worst cases over the box
  // lie at its vertices.
  bool affineOver(const VecX<Interval>& pi_box) const;
  // The masses along which M_pi only grows (Loewner order): a mass enters the body parameters as
  // m times a positive semidefinite spatial inertia (the payload and a link with an explicit
  // inertia: a point mass at its centre of mass; a link whose inertia scales with its mass: its
  // nominal unit-mass inertia, when that is proved positive semidefinite). So lambda_min(M_pi)
  // cannot decrease as one of them grows: alpha_M2's supremum over a box lies at their lower
  // ends. Indices into pi.
  const std::vector<int>& growingMasses() const { return growing_masses_; }
  // The payload's mass index (its centre of mass follows at +1..+3), or -1. At zero payload mass
  // nothing depends on its centre of mass.
  int payloadMass() const { return payload_; }
  //! The link that carries the payload (empty without one).
  const std::string& payloadLink() const { return payload_link_; }
  // True when the payload is the only change to the body parameters (no link's mass, centre of
  // mass or inertia varies): then M_pi = M-bar + m J_p^T J_p with J_p the Jacobian of the
  // payload's point (a rank-3 update; friction does not enter M).
  bool onlyPayloadInBodies() const { return payload_ >= 0 && links_.empty(); }
  // True when the body of joint j, with everything this set can change in it or add to it, is
  // symmetric about the joint's axis for every pi in the box: then turning it about that axis
  // changes neither its spatial inertia nor M_pi (nor M-bar, which is the same body at the
  // nominal point), so alpha_M, alpha_M1 and alpha_M2 do not depend on theta_j when j is the
  // last joint. A sufficient check, exact where it says yes: the axis is a coordinate axis of
  // the body frame; every URDF link lumped into the body has a signed-permutation rotation into
  // it, its centre of mass on the axis whatever its offset parameters (the two other
  // coordinates exactly 0 in interval arithmetic) and a central inertia that is diagonal with
  // equal entries across the axis (exact double comparisons); so has the payload's centre of
  // mass. An explicit inertia parameter on the body fails it. Also valid for a default-
  // constructed (empty) set: the nominal body. With changes_only, only what pi changes is
  // checked, the difference between the nominal body and the body at pi (C-bar - C_pi is the
  // bias force of those differences, linear in the body parameters): the payload, and the links
  // whose parameters vary; the other parts of the body may have any shape (a lumped body without
  // parts is still checked whole).
  bool bodySymmetricAboutAxis(const RobotModel& m, int j, bool changes_only = false) const;
  // True when parameter i is a mass (a link's or the payload's). Every body parameter is affine
  // in one mass with the other parameters fixed (linkParams: m, m c and I_c(m) - m [c]^2 with an
  // explicit, a mass-scaled or (nominal mass 0) a fixed I_c; the payload a point mass), so a norm
  // of something linear in the body parameters (C-bar - C_pi) is convex in each mass and largest
  // at one of its ends, whatever the centres of mass do.
  bool isMass(int i) const {
    if (i >= 0 && i == payload_) return true;
    for (const LinkParams& l : links_)
      if (l.mass >= 0 && i == l.mass) return true;
    return false;
  }
  //! True when parameter i is a joint's friction coefficient (it enters C only, linearly).
  bool isFriction(int i) const {
    for (const Friction& f : friction_)
      if (i == f.index || i == f.index + 1) return true;
    return false;
  }

  template <class S> std::vector<BodyParams<S>> bodies(const RobotModel& m, const VecX<S>& pi) const;
  // The payload's point mass (mass pi(payloadMass()) at its centre of mass) in its link's frame;
  // bodies() adds it to the link's joint body. Requires a payload.
  template <class S> BodyParams<S> payloadPoint(const VecX<S>& pi) const;
  // b theta_dot + f_c sign(theta_dot); with `sign` (one entry per joint) the Coulomb term uses
  // sign[j] instead of sign(theta_dot_j): a branch of the law, for enclosures that take every
  // branch in turn (a smooth function on each) instead of the hull.
  template <class S>
  VecX<S> frictionTorque(const VecX<S>& pi, const VecX<S>& qd, const Eigen::VectorXd* sign = nullptr) const;
  //! The joints with friction parameters.
  std::vector<int> frictionJoints() const {
    std::vector<int> j;
    for (const Friction& f : friction_) j.push_back(f.joint);
    return j;
  }

 private:
  struct LinkParams {
    std::string link;
    int mass = -1, com = -1, inertia = -1;  // first index in pi, or -1
  };
  struct Friction {
    int joint = 0, index = 0;
  };
  std::vector<LinkParams> links_;
  std::string payload_link_;
  int payload_ = -1;
  std::vector<Friction> friction_;
  std::vector<int> growing_masses_;
  std::vector<double> lo_, hi_, nominal_;
  std::vector<std::string> names_;

  template <class S> BodyParams<S> linkParams(const LinkPart& part, const VecX<S>& pi) const;
};

template <class S> BodyParams<S> UncertainModel::linkParams(const LinkPart& part, const VecX<S>& pi) const {
  const LinkParams* lp = nullptr;
  for (const LinkParams& l : links_)
    if (l.link == part.link) lp = &l;
  if (!lp) return toParams<S>(part.nominal);
  const RigidInertia& n0 = part.nominal;
  const S m = lp->mass >= 0 ? pi(lp->mass) : S(n0.mass);
  Vec3<S> c = detail::cast3<S>(n0.com);
  if (lp->com >= 0)
    for (int k = 0; k < 3; ++k) c(k) = c(k) + pi(lp->com + k);
  Mat3<S> Ic;
  if (lp->inertia >= 0) {
    const int b = lp->inertia;
    Ic << pi(b), pi(b + 3), pi(b + 4), pi(b + 3), pi(b + 1), pi(b + 5), pi(b + 4), pi(b + 5), pi(b + 2);
  } else if (n0.mass > 0.0) {
    Ic = detail::cast3<S>(n0.inertia) * (m / S(n0.mass));  // scales with mass
  } else {
    // a URDF link of mass 0 with an inertia: nothing to scale by, so the inertia about the centre
    // of mass stays the URDF's and a mass range adds a point mass at the centre of mass
    Ic = detail::cast3<S>(n0.inertia);
  }
  const Mat3<S> C = detail::skew(c);
  return {m, c * m, Mat3<S>(Ic - detail::mul(C, C) * m)};
}

template <class S> BodyParams<S> UncertainModel::payloadPoint(const VecX<S>& pi) const {
  const S mp = pi(payload_);
  const Vec3<S> cp(pi(payload_ + 1), pi(payload_ + 2), pi(payload_ + 3));
  const Mat3<S> Cp = detail::skew(cp);
  return {mp, cp * mp, Mat3<S>(-(detail::mul(Cp, Cp) * mp))};
}

template <class S> std::vector<BodyParams<S>> UncertainModel::bodies(const RobotModel& m, const VecX<S>& pi) const {
  std::vector<BodyParams<S>> out;
  for (const ChainJoint& j : m.joints) {
    BodyParams<S> b{S(0.0), detail::cast3<S>(Eigen::Vector3d(Eigen::Vector3d::Zero())),
                    detail::cast3<S>(Eigen::Matrix3d(Eigen::Matrix3d::Zero()))};
    for (const LinkPart& part : j.parts) {
      const Mat3<S> R = detail::cast3<S>(part.R);
      const Vec3<S> p = detail::cast3<S>(part.p);
      b = addParams(b, transformParams(linkParams(part, pi), R, p));
      if (payload_ >= 0 && part.link == payload_link_) b = addParams(b, transformParams(payloadPoint(pi), R, p));
    }
    out.push_back(b);
  }
  return out;
}

template <class S>
VecX<S> UncertainModel::frictionTorque(const VecX<S>& pi, const VecX<S>& qd, const Eigen::VectorXd* sign) const {
  VecX<S> tau(qd.size());
  for (int i = 0; i < qd.size(); ++i) tau(i) = S(0.0);
  for (const Friction& f : friction_)
    tau(f.joint) = qd(f.joint) * pi(f.index) + (sign ? S((*sign)(f.joint)) : detail::signOf(qd(f.joint))) * pi(f.index + 1);
  return tau;
}

}  // namespace cstab
