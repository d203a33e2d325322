// Certified bracket on the A-hat (L1) norm of a stable LTI system (DESIGN section 4):
//
//   ||G||_A = integral_0^inf sigma_max(g(t)) dt + sigma_max(D),   g(t) = C e^{At} B.
//
// It upper-bounds the L-infinity-induced gain for Euclidean signal norms (appendix A,
// (A5)-(A7)). The method is in docs/ahat.md; in short:
//  - exact power-of-two balancing and a split into decoupled blocks (sigma_max of a
//    block-diagonal response is the largest block's), identical blocks counted once;
//  - per block, a Lyapunov certificate P (verified in interval arithmetic) gives a norm
//    in which e^{At} contracts, so the states e^{A t_k} B on a grid are propagated with a
//    rigorous error that does not grow; on each grid interval a degree-24 Taylor model of
//    g with a rigorous remainder;
//  - on each cell of an adaptive partition, a bracket of the integral of the norm:
//    exact |integral of g| where a scalar g keeps its sign, high-order Taylor integration
//    of ||v(t)|| for vector rows/columns (sigma_max of a 2x2 block is half the sum of two
//    such norms), and first-order bounds otherwise; cells with the largest gap are split
//    until the relative gap is reached;
//  - a tail bound for [T, inf) from the contraction rate.
// Every rounding is outward; nothing here samples.
#pragma once

#include "cstab/lti/statespace.hpp"

namespace cstab {

struct AhatOptions {
  double rel_gap = 1e-9;        //!< stop when (upper - lower) / upper <= rel_gap
  long max_cells = 2000000;     //!< refinement budget; the bracket stays valid when it runs out
  //! Test-only: shrink the upper bound by this relative amount after computing it. A
  //! non-zero value breaks the certificate on purpose, so that tests can show they catch it.
  double testing_shrink = 0.0;
};

struct AhatResult {
  double lower = 0.0;             //!< certified: lower <= ||G||_A
  double upper = 0.0;             //!< certified: ||G||_A <= upper
  double rel_gap = 0.0;           //!< (upper - lower) / upper (0 when upper == 0)
  bool reached = false;           //!< rel_gap <= the requested gap
  double feedthrough_lower = 0.0; //!< sigma_max(D) bracket
  double feedthrough_upper = 0.0;
  double horizon = 0.0;           //!< T: [T, inf) is covered by the tail bound
  double tail_upper = 0.0;        //!< bound on the integral over [T, inf)
  long cells = 0;                 //!< cells of the final partition
  int blocks = 0;                 //!< decoupled blocks found
  int distinct_blocks = 0;        //!< after removing identical copies
};

// Throws UnstableSystem (an InputError) for a system with an eigenvalue in the closed right
// half-plane, NumericalError when the decay of e^{At} cannot be certified.
AhatResult ahatNorm(const StateSpace& G, const AhatOptions& opt = {});

}  // namespace cstab
