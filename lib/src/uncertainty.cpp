#include "cstab/model/uncertainty.hpp"

#include "cstab/errors.hpp"
#include "cstab/numeric/linalg_bounds.hpp"

#include <algorithm>
#include <cmath>

namespace cstab {


UncertainModel::UncertainModel(const RobotModel& robot, const UncertaintySpec& spec, const std::string& where) {
  auto at = [&](int line) { return where + (line > 0 ? ":" + std::to_string(line) : std::string()); };
  auto findPart = [&](const std::string& link) -> const LinkPart* {
    for (const ChainJoint& j : robot.joints)
      for (const LinkPart& p : j.parts)
        if (p.link == link) return &p;
    return nullptr;
  };
  auto add = [&](const std::string& name, Range r, double nominal) {
    names_.push_back(name);
    lo_.push_back(r.lo);
    hi_.push_back(r.hi);
    nominal_.push_back(std::min(std::max(nominal, r.lo), r.hi));
    return static_cast<int>(lo_.size()) - 1;
  };
  for (const LinkUncertaintySpec& l : spec.links) {
    const LinkPart* part = findPart(l.link);
    if (!part)
      throw InputError(at(l.line) + ": uncertainty.links names '" + l.link +
                       "', which is not a link of the chain that moves; expected a link between robot.base and robot.tip");
    LinkParams lp;
    lp.link = l.link;
    if (l.mass) lp.mass = add(l.link + ".mass", *l.mass, part->nominal.mass);
    if (l.mass && (l.inertia || provedPositiveSemidefinite3(part->nominal.inertia))) growing_masses_.push_back(lp.mass);
    if (l.com_offset) {
      const char* ax[3] = {"x", "y", "z"};
      for (int k = 0; k < 3; ++k) {
        const int idx = add(l.link + ".com_offset." + ax[k], (*l.com_offset)[k], 0.0);
        if (k == 0) lp.com = idx;
      }
    }
    if (l.inertia) {
      const Eigen::Matrix3d& I = part->nominal.inertia;
      const double nom[6] = {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)};
      const char* key[6] = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"};
      for (int k = 0; k < 6; ++k) {
        const int idx = add(l.link + ".inertia." + key[k], (*l.inertia)[k], nom[k]);
        if (k == 0) lp.inertia = idx;
      }
    }
    links_.push_back(lp);
  }
  if (spec.payload) {
    if (!findPart(spec.payload->link))
      throw InputError(at(spec.payload->line) + ": uncertainty.payload.link '" + spec.payload->link +
                       "' is not a link of the moving chain; expected a link between robot.base and robot.tip");
    payload_link_ = spec.payload->link;
    payload_ = add("payload.mass", spec.payload->mass, 0.0);
    growing_masses_.push_back(payload_);
    const char* ax[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) add(std::string("payload.com.") + ax[k], spec.payload->com[k], 0.0);
  }
  for (const FrictionSpec& f : spec.friction) {
    int joint = -1;
    for (int i = 0; i < robot.dof(); ++i)
      if (robot.joints[i].name == f.joint) joint = i;
    if (joint < 0)
      throw InputError(at(f.line) + ": uncertainty.friction names '" + f.joint +
                       "', which is not a moving joint of the chain; expected one of the chain's joints");
    Friction fr;
    fr.joint = joint;
    fr.index = add(f.joint + ".viscous", f.viscous, 0.0);
    add(f.joint + ".coulomb", f.coulomb, 0.0);
    friction_.push_back(fr);
  }
}

bool UncertainModel::affineOver(const VecX<Interval>& pi_box) const {
  auto fixed3 = [&](int first) {
    for (int k = 0; k < 3; ++k)
      if (pi_box(first + k).lo() != pi_box(first + k).hi()) return false;
    return true;
  };
  for (const LinkParams& l : links_)
    if (l.com >= 0 && !fixed3(l.com)) return false;
  return payload_ < 0 || fixed3(payload_ + 1);
}

bool UncertainModel::bodySymmetricAboutAxis(const RobotModel& m, int j, bool changes_only) const {
  if (j < 0 || j >= m.dof() || m.joints[j].kind != JointKind::Revolute) return false;
  const Eigen::Vector3d& axis = m.joints[j].axis;
  int a = -1;  // the coordinate axis, or -1
  for (int r = 0; r < 3; ++r)
    if (axis(r) != 0.0) a = a < 0 ? r : 3;
  if (a < 0 || a > 2) return false;
  const int b = (a + 1) % 3, c = (a + 2) % 3;
  const VecX<Interval> pi = box();
  auto exactZero = [](const Interval& x) { return x.lo() == 0.0 && x.hi() == 0.0; };
  auto signedPermutation = [](const Eigen::Matrix3d& R) {
    for (int r = 0; r < 3; ++r) {
      int nonzero = 0;
      for (int k = 0; k < 3; ++k) {
        if (R(r, k) == 0.0) continue;
        if (std::fabs(R(r, k)) != 1.0) return false;
        ++nonzero;
      }
      if (nonzero != 1) return false;
    }
    return true;
  };
  auto onAxis = [&](const LinkPart& part, const Vec3<Interval>& point) {  // a point of the link frame
    const Vec3<Interval> w = detail::mul(detail::cast3<Interval>(part.R), point) + detail::cast3<Interval>(part.p);
    return exactZero(w(b)) && exactZero(w(c));
  };
  auto symmetricInertia = [&](const Eigen::Matrix3d& I) {
    return I(a, b) == 0.0 && I(a, c) == 0.0 && I(b, c) == 0.0 && I(b, a) == 0.0 && I(c, a) == 0.0 && I(c, b) == 0.0 &&
           I(b, b) == I(c, c);
  };
  // M-bar's body is the sum of the parts (nominalBodies), so checking every part suffices; a
  // joint without parts (a model built by hand) has the lumped body instead
  const RigidInertia& lumped = m.joints[j].body;
  if (m.joints[j].parts.empty() &&
      ((lumped.mass != 0.0 && (lumped.com(b) != 0.0 || lumped.com(c) != 0.0)) || !symmetricInertia(lumped.inertia)))
    return false;
  for (const LinkPart& part : m.joints[j].parts) {
    const LinkParams* lp = nullptr;
    for (const LinkParams& l : links_)
      if (l.link == part.link) lp = &l;
    if (payload_ >= 0 && part.link == payload_link_ && hi_[payload_] > 0.0) {
      if (!signedPermutation(part.R)) return false;
      if (!onAxis(part, Vec3<Interval>(pi(payload_ + 1), pi(payload_ + 2), pi(payload_ + 3)))) return false;
    }
    if (changes_only && !(lp && (lp->mass >= 0 || lp->com >= 0 || lp->inertia >= 0))) continue;  // pi leaves it as it is
    const bool massive = part.nominal.mass != 0.0 || (lp && lp->mass >= 0 && (lo_[lp->mass] != 0.0 || hi_[lp->mass] != 0.0));
    if (!massive && part.nominal.inertia.isZero(0.0)) continue;
    if (lp && lp->inertia >= 0) return false;
    if (!signedPermutation(part.R)) return false;
    if (massive) {
      Vec3<Interval> com = detail::cast3<Interval>(part.nominal.com);
      if (lp && lp->com >= 0)
        for (int k = 0; k < 3; ++k) com(k) = com(k) + pi(lp->com + k);
      if (!onAxis(part, com)) return false;
    }
    if (!symmetricInertia(part.R * part.nominal.inertia * part.R.transpose())) return false;  // exact: a signed permutation
  }
  return true;
}

VecX<Interval> UncertainModel::box() const {
  VecX<Interval> b(dim());
  for (int i = 0; i < dim(); ++i) b(i) = Interval(lo_[i], hi_[i]);
  return b;
}

Eigen::VectorXd UncertainModel::nominalPoint() const {
  return Eigen::Map<const Eigen::VectorXd>(nominal_.data(), dim());
}

}  // namespace cstab
