// Worst-case robot quantities (DESIGN §3) as brackets
//   lower  <=  sup over the domain of q  <=  upper.
//
// The domain of a quantity is a box of variables z = (theta, theta_dot, pi) restricted to
// W x V x Pi: theta always; theta_dot for alpha_dC only; pi (the uncertainty box) for alpha_M1,
// alpha_M2 and alpha_dC when the problem has an uncertainty set.
//
// `lower` is the value at a witness z in the domain, found from the seeds of the workspace,
// the centres of the boxes that the branch-and-bound visits and a local ascent (plain
// floating point: never a certificate, only a point that attains the value). `upper` is the
// largest enclosure over the boxes that are not proved outside the domain, from a best-first
// branch-and-bound. Each quantity is written as a monotone function of lambda_max of a
// symmetric matrix G(z) (M, -M, J^T J, -J^T J, X^T X, ...), and each box's enclosure of
// lambda_max(G) is the smaller of
//   - the rigorous eigenvalue bound of the interval matrix G(box) (first order), and
//   - a second-order bound: G(z) lies in G(c) + sum_i dG/dz_i(box) (z_i - c_i) (mean value
//     theorem, derivatives from interval dual numbers), rotated by an exactly orthogonal
//     Householder matrix whose first column is the floating-point top eigenvector at the
//     centre; then lambda_max <= (b + m + sqrt((b - m)^2 + 4 e^2)) / 2 with b the (1,1) entry,
//     e the norm of the rest of the first row and m the eigenvalue bound of the trailing block
//     (the Schur-complement argument; see docs/bounds.md).
// Every operation is outward-rounded (numeric/interval.hpp), so `upper` is a proof.
#pragma once

#include "cstab/domain/workspace.hpp"
#include "cstab/model/affine_tip.hpp"
#include "cstab/model/uncertainty.hpp"
#include "cstab/numeric/affine.hpp"

#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

namespace cstab {

enum class QuantityKind { AlphaM, AlphaJI, AlphaJ, BetaKin, AlphaM1, AlphaM2, AlphaDC };
std::string quantityKey(QuantityKind k);

struct BoundsProblem {
  const Workspace* workspace = nullptr;
  const UncertainModel* uncertainty = nullptr;  //!< null or empty: the actual robot is the nominal one
  const RobotModel& robot() const { return workspace->robot(); }
  bool uncertain() const { return uncertainty && !uncertainty->empty(); }
};

struct CertifyOptions {
  double rel_tol = 1e-4;
  double time_limit = 60.0;     //!< seconds for each quantity
  long max_boxes = 50000000;
  bool progress = false;        //!< progress on stderr for runs longer than a second
  bool second_order = true;     //!< use the second-order enclosure (off: first order only)
  int threads = 1;              //!< branch-and-bound workers for this quantity (sharing one heap)
};

namespace testing {
// Test-only switch: every box enclosure's upper end (upperOverBox) is multiplied by
// (1 - shrink). A non-zero value breaks the certificate on purpose, so that the test suite can
// show that it catches a broken enclosure. Never set outside tests.
void setEnclosureShrink(double shrink);
// alpha_M's mass matrix in affine form over the angles q (the body-frame CRBA of its enclosure,
// with the nominal bodies), for the tests that check it against the floating-point CRBA.
MatX<IAffine> massMatrixAffine(const RobotModel& m, const VecX<IAffine>& q);
// the same CRBA over interval duals (alpha_M's mean-value form where the affine one's remainder
// dominates)
MatX<IDual> massMatrixDual(const RobotModel& m, const VecX<IDual>& q);
// alpha_M1's Schur form (payloadSchurFactor) on one point matrix M = [A b; b^T d] (axis e): is
// S = A - b b^T / d proved above lam I (pencil false) or above lam (I + b b^T / d^2) (pencil true)?
bool schurComplementAbove(const Eigen::MatrixXd& M, Eigen::Index e, double lam, bool pencil);
// alpha_M1's chord form for a point-mass payload over a box of its layout (theta, then the
// parameters, as upperOverBox takes it) whose mass spans [m0, m1]: an upper bound on
// ||X(m) - (1 - t) X(m0) - t X(m1)||, t = (m - m0) / (m1 - m0), over the box; +inf where none
// formed or the payload is not the only uncertain body.
double payloadChordBound(const BoundsProblem& p, const VecX<Interval>& box);
// alpha_M1's Schur factor (payloadSchurFactor) over such a box, without the chain's floor: a
// bound f with ||M_pi^-1 B||^2 <= f (B = m^1/2 J^T) at every point of the box, +inf where none
// is proved. Where the box's lightest mass is 0, 1 / (4 f) is a lower bound on the pencil
// eigenvalue mu = lambda_min(S-bar, I + b b^T / d^2) over the box.
double payloadSchurFactor(const BoundsProblem& p, const VecX<Interval>& box);
// alpha_M1's frozen-inertia bound (frozenInertiaBound) over such a box: an upper bound on
// sigma_max(X) over it, its payload cells cut until every one is at most `enough` or `max_cells`
// are spent; +inf where none is formed or the payload is not the only uncertain body.
double frozenInertiaBound(const BoundsProblem& p, const VecX<Interval>& box, double enough, int max_cells);
// alpha_dC's cap on a point-mass payload's velocity-product acceleration (payloadAccelerationGain)
// over the whole uncertainty box: kappa with ||a|| <= kappa ||theta_dot||^2 at every configuration,
// a the payload point's acceleration at theta_ddot = 0; +inf where none is formed.
double payloadAccelerationGain(const BoundsProblem& p);
// alpha_dC's cap over a box of its layout (payloadCapOver): {j2, kappa} with ||J||^2 <= j2 and
// ||a|| <= kappa ||theta_dot||^2 at every point of the box; +inf where none is formed.
std::pair<double, double> payloadCapOver(const BoundsProblem& p, const VecX<Interval>& box);
// alpha_dC's cross term for a point-mass payload over such a box, for a vector a given over it:
// the matrix P = -2 m sum_j a_j T_j (payloadColumns' triples, m the box's payload mass) with
// 2 a . Q[u, u] = u^T P u, Q C-bar - C_pi's quadratic part; 0 x 0 where it is not formed.
IMatrix payloadCrossForm(const BoundsProblem& p, const VecX<Interval>& box, const VecX<Interval>& a);
// alpha_dC's gravity torques for a point-mass payload over such a box: m J^T g (payloadColumns'
// gJ, m the box's payload mass); empty where not formed.
VecX<Interval> payloadGravityOver(const BoundsProblem& p, const VecX<Interval>& box);
// alpha_dC's bound on sum_j (m |gJ_j| + mu_j)^2 over such a box, gJ = J^T g in affine form on
// `pieces` pieces of it (payloadGravityPieces, gravityTorqueBound; m the box's largest payload
// mass, mu_j >= 0); +inf where not formed.
double payloadGravityBound(const BoundsProblem& p, const VecX<Interval>& box, const VecX<Interval>& mu, int pieces);
// alpha_dC's vector C-bar(theta, theta_dot) - C_pi(theta, theta_dot) plus friction at z (its
// layout), in floating point: quantityAt is its norm.
Eigen::VectorXd dcVectorAt(const BoundsProblem& p, const Eigen::VectorXd& z);
// alpha_dC's second-order trust-region bound: an upper bound on sup over unit w of b . w + w^T G w
// for every symmetric G = Gc + sum_i D_i t_i with t in T and every b in the interval vector b;
// +inf where none forms.
double trustRegionSecondOrder(const IMatrix& Gc, const std::vector<IMatrix>& D, const VecX<Interval>& T, const IVector& b);
}  // namespace testing

// Constraints h(theta) <= 0 that every configuration of W satisfies and that do not depend on
// theta_1, for quantities that drop it (alpha_dC uses them in its enclosures): when joint 1 turns
// about the height axis through the origin (checked exactly), the tip's squared distance rho^2
// from that axis and its height are invariant, and W lies in rho2_min <= rho^2 <= rho2_max (the
// polygon's nearest and farthest points from the axis, rounded outwards) and in the height
// range. radial and height say which hold; neither where the check fails.
//
// Where joint 1 turns about another axis (the Panda's joint 2, horizontal) or about a vertical
// axis off the polygon's origin, the same holds in joint 1's frame (in_joint_frame): with
// y = to_joint (x - origin) the tip there (to_joint encloses the inverse of the joint's origin
// rotation), y's coordinate along the joint's axis (row z, in the height's role) and its squared
// distance from the axis (rows u and v) do not depend on theta_1. Their ranges over W come from
// the vertices of W's prism, the polygon times the height range, which is required there.
struct InvariantConstraints {
  bool radial = false, height = false;
  double rho2_min = 0.0, rho2_max = 0.0, z_lo = 0.0, z_hi = 0.0;
  int u = 0, v = 1, z = 2;  //!< rows of the tip position: the radial pair and the axial row
  bool in_joint_frame = false;
  Eigen::Matrix<Interval, 3, 3> to_joint = Eigen::Matrix<Interval, 3, 3>::Constant(Interval(0.0));
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
};
// The tip's position x (base frame) in the frame where ic's constraints are stated: x itself, or
// joint 1's frame (InvariantConstraints::in_joint_frame). Interval enclosure.
Vec3<Interval> invariantFrame(const InvariantConstraints& ic, const Vec3<Interval>& x);
// Where a point-mass payload is the only change to the bodies (UncertainModel::
// onlyPayloadInBodies): the chain body that carries it (-1 otherwise) and its link's placement
// in that body's frame.
struct PayloadSite {
  int body = -1;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

// How a quantity's variables z are laid out: theta (n), then theta_dot (nv), then pi (np).
struct VariableLayout {
  int n = 0, nv = 0, np = 0;
  // The quantity does not depend on theta_1 (theta_n): it is held at 0 in the enclosures and
  // split only to resolve W (checked exactly on the URDF's axes, see docs/bounds.md).
  bool drop_first = false, drop_last = false;
  // alpha_dC: the speeds are resolved inside each box's enclosure (a search over sub-boxes of
  // the speed ball, see docs/bounds.md), never split by the branch-and-bound, and do not enter
  // a box's class against W x V.
  bool inner_speeds = false;
  // The enclosures subtract multiples of W's theta_1-invariant constraints (InvariantConstraints)
  // and so hold only over the part of a box in W x V x Pi (alpha_dC, where they exist).
  bool w_multipliers = false;
  InvariantConstraints w_constraints;  //!< those constraints (computed once, where w_multipliers)
  // beta_Kin: an upper bound of ||x||^2 over W from the workspace alone (the polygon's farthest
  // vertex and the height range's larger end, rounded upwards), +inf where W does not bound
  // every translational task row. The enclosures take the smaller of it and their own bound.
  double x_norm2_over_w = std::numeric_limits<double>::infinity();
  // alpha_M, alpha_M1, alpha_M2: facts of the problem alone that the mass-matrix enclosures use
  // on every box, computed once here rather than per box.
  // Every nominal body has a mass >= 0 and a central inertia proved positive semidefinite
  // (provedPositiveSemidefinite3), so M-bar(theta) >= 0 at every theta.
  bool nominal_inertias_psd = false;
  // A lower bound on lambda_min(M-bar), the payload-free mass matrix, at every theta, and so on
  // lambda_min(M_pi) at every pi (globalLambdaMin where the payload is the only uncertain body, or
  // there is none; 0 for no bound). certifyQuantity raises it to chainLambdaMinFloor's where that
  // is higher. It must stay M-bar's: alpha_M1's square-root bounds take a quarter of 1 / it,
  // which a bound of M_pi at a positive mass would not allow.
  double lambda_min_floor = 0.0;
  // Under the same condition: the central inertias (about each body's centre of mass, in its
  // frame) of the bodies below M_pi, enclosed, with lambda_min(M_pi) >= lambda_min(K) for K the
  // mass matrix of these inertias alone (its rotational part); empty for no such bound.
  std::vector<Mat3<Interval>> rotational_inertias;
  // alpha_M1 (set by certifyQuantity, not by layoutOf): a lower bound on lambda_min of M-bar's
  // Schur complement without joint schur_axis's row and column at every theta
  // (chainLambdaMinFloor; 0 for none), for the payload's body where the payload lies on its axis.
  int schur_axis = -1;
  double schur_floor = 0.0;
  // and mu with S-bar >= mu (I + b b^T / d^2) at every theta, b and d M-bar's column and diagonal
  // entry of that axis (chainLambdaMinFloor with d's upper end as its corner; 0 for none)
  double schur_pencil_floor = 0.0;
  PayloadSite payload;  //!< alpha_M, alpha_M1, alpha_M2 and alpha_dC: payloadSite
  // The enclosures hold only over the part of a box in W x V x Pi, not over all of it.
  bool inDomainOnly() const { return inner_speeds || w_multipliers || x_norm2_over_w < std::numeric_limits<double>::infinity(); }
  int size() const { return n + nv + np; }
};
VariableLayout layoutOf(const BoundsProblem& p, QuantityKind k);

struct QuantityResult {
  std::string key;
  double lower = 0.0, upper = 0.0, rel_gap = 0.0;
  std::string status;              //!< certified, time_limit, unbounded (heuristic for a grid)
  Eigen::VectorXd witness_theta;   //!< a configuration in W attaining `lower`
  Eigen::VectorXd witness_theta_dot;  //!< alpha_dC only
  Eigen::VectorXd witness_params;  //!< pi at the witness (empty without uncertainty)
  Eigen::VectorXd witness_x;       //!< task coordinates (translational rows) at witness_theta
  long cells = 0;                  //!< boxes processed
  double seconds = 0.0;
  std::string note;
};

// Value of the quantity at one point z of its layout (double; +inf where alpha_JI is singular).
double quantityAt(const BoundsProblem& p, QuantityKind k, const Eigen::VectorXd& z);
// The same for a layout computed once (layoutOf(p, k)): for callers that evaluate many points.
double quantityAt(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const Eigen::VectorXd& z);
// alpha_M1 at z (its layout) by Woodbury's form X = -Y P J, which the enclosures use where a
// point-mass payload is the only change to the bodies; NaN where it is not. quantityAt's direct
// form M_pi^-1 (M-bar - M_pi) is the independent computation the tests compare it with.
double alphaM1WoodburyAt(const BoundsProblem& p, const Eigen::VectorXd& z);
// A lower bound on lambda_min(M-bar(theta)) that holds at every theta (revolute joints, every
// body's central inertia positive definite; 0 otherwise): alpha_M2's enclosure on boxes of any
// width where no payload-free body parameter is uncertain.
double globalLambdaMin(const RobotModel& m);
// A lower bound on lambda_min(M-bar(theta)) at every theta from the chain's rotational part:
// M-bar - K >= 0 for K the mass matrix of the bodies' central inertias alone (central_inertias,
// in the bodies' frames, enclosed; masses >= 0), and K >= N with N that of mu_b I, mu_b <= the
// smallest principal inertia. K - lam I >= 0 (and N - lam I >= 0) is proved at every theta at
// once by eliminating the joint rates from the tip inwards, each body's 3 x 3 form bounded below
// by one invariant under its joint's rotation, for the largest lam a bisection finds.
// globalLambdaMin takes the worst of all axis sequences (all parallel); this keeps the angles
// between consecutive axes, which the joints do not change: several times higher on the Panda,
// whose consecutive axes are perpendicular, and lambda_min(M) itself on the PUMA. 0 where no
// bound forms (a prismatic joint, an axis other than a coordinate axis); N's bound needs every
// mu_b >= 0, or = 0 where inertias_psd says every central inertia is >= 0. With free_axis >= 0:
// the same bound on lambda_min of M-bar's Schur complement without that joint's row and column
// (the complement is monotone, so M-bar >= K gives S(M-bar) >= S(K)), K - lam diag(1, .., 0, .., 1)
// >= 0 being what the recursion proves. With free_axis >= 0 and corner > 0, at least M-bar's entry
// d of that axis at every theta: the pencil's floor instead, S(M-bar) >= lam (I + b b^T / d^2) with
// b M-bar's column of the axis, from K - lam diag(1, .., w, .., 1) >= 0, w >= corner / (corner +
// lam) (M-bar - lam diag(1, .., d / (d + lam), .., 1) has that complement less lam P).
double chainLambdaMinFloor(const RobotModel& m, const std::vector<Mat3<Interval>>& central_inertias,
                           bool inertias_psd, int free_axis = -1, double corner = 0.0);
// The same recursion for K over a box of joint angles (angles; an unbounded range counts as any
// angle): a joint whose range has half-width h <= 0.78 may keep the anisotropy of its body's
// 3 x 3 form, turned to the range's centre, at a cost of O(h) (docs/bounds.md). Returns a lam
// with K(theta) - lam I >= 0 proved at every theta of the box: `target` if that is proved (and
// in (lo, hi]), else the best of `steps` bisection steps on [lo, hi] (0 for none proved).
// alpha_M2's enclosure uses it on boxes its other bounds leave unsettled.
double chainLambdaMinOnBox(const RobotModel& m, const std::vector<Mat3<Interval>>& central_inertias,
                           const VecX<Interval>& angles, double lo, double hi, int steps, double target = 0.0);
// Is z in W x V x Pi (floating-point test, as for witnesses)?
bool inDomain(const BoundsProblem& p, QuantityKind k, const Eigen::VectorXd& z);
bool inDomain(const BoundsProblem& p, const VariableLayout& L, const Eigen::VectorXd& z);
// The initial box of z: joint limits, [-s, s]^n for the speeds, the uncertainty box.
VecX<Interval> domainBox(const BoundsProblem& p, QuantityKind k);
// Rigorous upper bound of the quantity over the points of a box of z that lie in W x V x Pi.
// Unless the layout says VariableLayout::inDomainOnly it holds over the whole box; otherwise
// points of the box outside V or W may exceed it.
// With split_dim, also suggests the variable to bisect (largest width x |dG/dz_i|; -1 if none,
// -2 for the widest side with the parameters included). A caller that will drop the box when the
// bound is at most `enough` lets the enclosure stop at the first of its bounds that is.
double upperOverBox(const BoundsProblem& p, QuantityKind k, const VecX<Interval>& box, bool second_order = true,
                    int* split_dim = nullptr, double enough = -std::numeric_limits<double>::infinity());

// The symmetric matrix G(z) whose lambda_max gives the quantity (a monotone function of it, see
// docs/bounds.md), and its partial derivatives dG/dz_i, at a point: floating point, from
// interval duals over the degenerate box {z}, for gradient-based local search only. Returns
// false when the layout has more than kMaxDual variables or G cannot be formed at z.
bool gMatrixAndDerivatives(const BoundsProblem& p, QuantityKind k, const Eigen::VectorXd& z, Eigen::MatrixXd& G,
                           std::vector<Eigen::MatrixXd>& dG);
bool gMatrixAndDerivatives(const BoundsProblem& p, QuantityKind k, const VariableLayout& L, const Eigen::VectorXd& z,
                           Eigen::MatrixXd& G, std::vector<Eigen::MatrixXd>& dG);

// Which joints move the tip's position (and so can decide whether a configuration is in W):
// false for a revolute joint whose axis goes through the tip whatever the later joints do
// (checked exactly; anything not proved counts as moving the tip). Boxes on the boundary of W
// are not split along the others to resolve W.
std::vector<bool> jointsMovingTip(const RobotModel& m);

// W's constraints that do not depend on theta_1, where joint 1 is revolute about the height axis
// through the origin of the polygon's plane (checked exactly), or about a coordinate axis of its
// own frame with W bounded in height (in joint 1's frame); none (radial = height = false)
// otherwise. Necessary for every configuration of W.
InvariantConstraints invariantConstraints(const BoundsProblem& p);

// Shrinks the angles of a box so that it still holds every configuration of the box in W, by
// W's theta_1-invariant constraints (InvariantConstraints: rho^2 in [rho2_min, rho2_max], the
// height in [z_lo, z_hi]; necessary for W whether or not the quantity drops theta_1). Each
// constraint g in [lo, hi] in mean-value form about the box's centre c,
//   g(theta) in g(c) + sum_i G_i (theta_i - c_i),   G_i enclosing dg/dtheta_i over the box,
// gives theta_i - c_i in ([lo, hi] - g(c) - sum_{j != i} G_j (theta_j - c_j)) / G_i wherever
// 0 is not in G_i (the mean-value form holds on every sub-box, with the same c and G). A box
// across W's boundary so loses, to second order in its width, the part outside W that its
// enclosure would otherwise count. Last, where a constraint is not proved satisfied, the same
// cuts with the tip's affine form (tipAffineForm), whose coefficients are thin: the height, and
// rho <= rho_max as d . y <= ||d|| rho_max for the direction d of the centre's radial part
// (Cauchy-Schwarz). Returns false when the box holds no configuration of W.
// `unresolved` (optional) is set when some constraint is not proved satisfied over the box.
bool contractByInvariantW(const BoundsProblem& p, const InvariantConstraints& ic, int n, VecX<Interval>& box,
                          bool* unresolved = nullptr);

// The class of a z box against W x V for a quantity that does not depend on theta_1
// (drop_first), i.e. of its projection along theta_1: Inside when some theta_1 of the box puts
// every point of the other variables in W, Outside when none puts any. theta_1 is cut into
// `slices` (in: a parent box's, or empty for all of box(0); out: those not proved outside W,
// the others removing only points outside W) and box(0) shrinks to their hull. `theta1` gets
// candidate values for the box's centre (an inside slice's middle first). Slices are cut until
// they are as narrow as the other angles that move the tip (`moves_tip`, from jointsMovingTip),
// or `max_calls` classifications are spent (the slices not examined are kept).
BoxClass classifyOverFirst(const BoundsProblem& p, const VariableLayout& L, VecX<Interval>& box,
                           std::vector<Interval>& slices, std::vector<double>& theta1,
                           const std::vector<bool>& moves_tip, int max_calls = 64);

// Certified bracket of the supremum over the quantity's domain. Without uncertainty,
// alpha_M1 and alpha_dC are exactly 0 (status certified, no cells).
QuantityResult certifyQuantity(const BoundsProblem& p, QuantityKind k, const CertifyOptions& opt);

// The paper's method: the largest value on an evenly spaced grid of N points per joint
// (within the limits, keeping configurations in W; speeds and parameters at the centre of
// their boxes). Heuristic: `upper` is +inf.
QuantityResult gridEstimate(const BoundsProblem& p, QuantityKind k, long N);

}  // namespace cstab
