// Global search for the worst case (the lower end of a bracket and its witness), DESIGN §3.
// NLopt's GN_DIRECT_L over the quantity's box, then local refinement (LN_SBPLX, derivative-
// free: sigma_max is not smooth where singular values cross) from the workspace's seed points
// and from the best global point, every evaluation kept inside W x V x Pi; last, Ipopt on the
// smooth formulation with the workspace's constraints (bounds/refine.hpp). Plain floating
// point: the result is a witness and its value, never a certificate (status "heuristic").
#pragma once

#include "cstab/bounds/certify.hpp"

namespace cstab {

struct SearchOptions {
  double time_limit = 2.0;  //!< seconds in total
  int seeds = 16;           //!< workspace seed points for local refinement
  int global_evals_per_dim = 2000;  //!< DIRECT-L evaluations, per variable
  int local_evals_per_dim = 300;    //!< each local refinement's evaluations, per variable
};

QuantityResult globalSearch(const BoundsProblem& p, QuantityKind k, const SearchOptions& opt = {});

}  // namespace cstab
