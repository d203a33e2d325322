#include "cstab/model/affine_tip.hpp"

namespace cstab {

namespace {
Vec3<Interval> icross(const Vec3<Interval>& a, const Vec3<Interval>& b) { return detail::cross(a, b); }
// a x f for a constant a, term by term (exact linear map: the enclosures stay sound)
AffineTip crossWith(const Vec3<Interval>& a, const AffineTip& f) {
  AffineTip o;
  o.x0 = icross(a, f.x0);
  o.r = icross(a, f.r);
  o.g.resize(f.g.size());
  for (size_t i = 0; i < f.g.size(); ++i) o.g[i] = icross(a, f.g[i]);
  return o;
}
// f (s0 + s1 t_k + e), e in E: the product's linear part, the rest in r
AffineTip timesScalar(const AffineTip& f, const Interval& s0, const Interval& s1, const Interval& E, int k,
                      const VecX<Interval>& T) {
  AffineTip o;
  const size_t n = f.g.size();
  o.x0 = f.x0 * s0;
  o.g.resize(n);
  Vec3<Interval> lin = f.x0;  // x0 + sum g_i T_i (r apart)
  for (size_t i = 0; i < n; ++i) {
    o.g[i] = f.g[i] * s0;
    lin += f.g[i] * T(static_cast<Eigen::Index>(i));
  }
  o.g[static_cast<size_t>(k)] += f.x0 * s1;
  // s1 t_k sum_i g_i t_i (t_k^2 >= 0 taken as such), f.r (s0 + s1 t_k + e), (x0 + sum g_i t_i) e
  Vec3<Interval> rest = f.r * (s0 + s1 * T(k) + E) + lin * E;
  for (size_t i = 0; i < n; ++i) {
    const Interval tt = static_cast<int>(i) == k ? sqr(T(k)) : T(static_cast<Eigen::Index>(i)) * T(k);
    rest += f.g[i] * (s1 * tt);
  }
  o.r = rest;
  return o;
}
void addTo(AffineTip& a, const AffineTip& b) {
  a.x0 += b.x0;
  a.r += b.r;
  for (size_t i = 0; i < a.g.size(); ++i) a.g[i] += b.g[i];
}
Vec3<Interval> timesMatrix(const Mat3<Interval>& R, const Vec3<Interval>& v) { return detail::mul(R, v); }
}  // namespace

AffineTip tipAffineForm(const RobotModel& m, const VecX<Interval>& box) {
  const int n = m.dof();
  AffineTip p;
  p.c.resize(n);
  VecX<Interval> T(n);
  for (int i = 0; i < n; ++i) {
    p.c(i) = box(i).mid();
    T(i) = box(i) - Interval(p.c(i));
  }
  p.x0 = detail::cast3<Interval>(m.p_tip);
  p.r = Vec3<Interval>::Constant(Interval(0.0));
  p.g.assign(static_cast<size_t>(n), Vec3<Interval>::Constant(Interval(0.0)));
  for (int k = n - 1; k >= 0; --k) {
    const ChainJoint& j = m.joints[static_cast<size_t>(k)];
    const Vec3<Interval> a = detail::cast3<Interval>(j.axis);
    const Interval c(p.c(k));
    AffineTip v = p;
    if (j.kind == JointKind::Revolute) {
      const Interval half_t2 = sqr(T(k)) / Interval(2.0);
      const Interval E(-half_t2.hi(), half_t2.hi());  // the Taylor remainders' range
      const Interval sc = sin(c), cc = cos(c);
      const AffineTip ap = crossWith(a, p);
      addTo(v, timesScalar(ap, sc, cc, E, k, T));                                  // (a x p) sin q
      addTo(v, timesScalar(crossWith(a, ap), Interval(1.0) - cc, sc, E, k, T));    // a x (a x p) (1 - cos q)
    } else {
      v.x0 += a * c;
      v.g[static_cast<size_t>(k)] += a;
    }
    const Mat3<Interval> R = detail::cast3<Interval>(j.R_origin);
    p.x0 = timesMatrix(R, v.x0) + detail::cast3<Interval>(j.p_origin);
    p.r = timesMatrix(R, v.r);
    for (int i = 0; i < n; ++i) p.g[static_cast<size_t>(i)] = timesMatrix(R, v.g[static_cast<size_t>(i)]);
  }
  return p;
}

}  // namespace cstab
