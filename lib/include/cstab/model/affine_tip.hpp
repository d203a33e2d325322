// The tip's position over a box of joint angles as a first-order affine form, for the proofs
// about W's boundary (contractByInvariantW).
#pragma once

#include "cstab/model/algorithms.hpp"
#include "cstab/numeric/interval.hpp"

#include <Eigen/Core>

#include <vector>

namespace cstab {

// The tip's position over a box of angles as a first-order affine form (docs/bounds.md, "The
// tip's affine form"): with c the box's centre and t = theta - c in T = box - c,
//   x(theta) in x0 + sum_i g_i t_i + r   for every theta of the box,
// x0 and g_i (thin intervals) the value and the derivatives at c, r an interval vector that
// encloses the second-order terms. It is built inwards from the tip (the vector rotated joint by
// joint), with each revolute joint's
//   sin(c + t) = sin c + t cos c + e,   1 - cos(c + t) = (1 - cos c) + t sin c + e',
//   |e|, |e'| <= t^2 / 2 (Taylor: |sin''|, |cos''| <= 1),
// and each product of two affine terms keeping its linear part and enclosing the rest in r. The
// linear dependence on every angle is carried through the chain symbolically, where the interval
// and mean-value forms enclose it anew at each joint (the wrapping effect).
struct AffineTip {
  Vec3<Interval> x0, r;
  std::vector<Vec3<Interval>> g;  //!< [angle]
  Eigen::VectorXd c;              //!< the centre the form is taken about (the box's midpoints)
};
// The affine form of the tip (base frame) over a box of the chain's angles.
AffineTip tipAffineForm(const RobotModel& m, const VecX<Interval>& box);

}  // namespace cstab
