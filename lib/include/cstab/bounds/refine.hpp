// Local refinement of a witness with Ipopt (the lower end of a bracket, DESIGN §3).
//
// sigma_max and lambda_max are not smooth where eigenvalues cross, so Ipopt gets the smooth
// formulation
//     maximise  u^T G(z) u   over z and a unit vector u (u^T u = 1),
// whose maximum over u is lambda_max(G(z)); the quantity is a monotone function of it
// (docs/bounds.md). The constraints are those of the domain: bounds (joint limits, speeds,
// parameters), the tip's planar point in the convex piece of the polygon that holds the start
// (CGAL's convex partition, one linear inequality per edge), the height range, and the speed
// ball ||theta_dot||^2 <= s^2. Gradients come from interval duals at the point (plain floating
// point); the Hessian from Ipopt's limited-memory quasi-Newton update.
//
// Nothing here is a certificate: the result replaces the witness only if it lies in the domain
// (the same floating-point test as every witness) and its value, recomputed by quantityAt, is
// larger.
#pragma once

#include "cstab/bounds/certify.hpp"

namespace cstab {

struct RefineOptions {
  int max_iter = 200;
  double time_limit = 1.0;  //!< seconds of Ipopt's CPU time
};

// Ipopt from z (a point of the quantity's domain, value v). Returns true and updates z and v
// when it found a better point of the domain; false otherwise (z and v untouched), including
// when the layout is too large for the derivative code or Ipopt fails.
bool refineWitness(const BoundsProblem& p, QuantityKind k, Eigen::VectorXd& z, double& v, const RefineOptions& opt = {});

}  // namespace cstab
