// Certified brackets against dense sampling, closed forms, the paper's grid, and a broken
// enclosure that the sampling must catch.
#include "cstab/bounds/certify.hpp"
#include "cstab/bounds/refine.hpp"
#include "cstab/errors.hpp"
#include "cstab/model/model_problem.hpp"
#include "cstab/numeric/affine.hpp"
#include "cstab/numeric/linalg_bounds.hpp"
#include "tr_reference.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <cmath>
#include <random>

using namespace cstab;

namespace {
struct Setup {
  Problem p;
  RobotModel m;
  Workspace w;
  UncertainModel u;
  BoundsProblem bp;
  explicit Setup(const std::string& path)
      : p(loadProblem(path)), m(loadProblemRobot(p)), w(m, p.workspace.value_or(WorkspaceSpec{}), p.path) {
    if (p.has_uncertainty) u = UncertainModel(m, p.uncertainty, p.path);
    bp.workspace = &w;
    bp.uncertainty = &u;
  }
};
// Writes a problem file whose robot is a bundled URDF (absolute path) and returns its path.
std::string writeProblem(const std::string& name, const std::string& urdf, const std::string& rest) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream f(path);
  f << "robot: {urdf: " << std::filesystem::current_path().string() << "/data/robots/" << urdf << ", " << rest;
  return path;
}
// Writes data/robots/ROBOT with joint JOINT's origin element `from` replaced by `to` to the temp
// directory as NAME and returns its path; fails the test when the joint has no such origin.
std::string writeUrdfWithOrigin(const std::string& robot, const std::string& joint, const std::string& from,
                                const std::string& to, const std::string& name) {
  std::ifstream in(std::filesystem::current_path() / "data/robots" / robot);
  std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = urdf.find(from, urdf.find("<joint name=\"" + joint + "\""));
  REQUIRE(at != std::string::npos);
  urdf.replace(at, from.size(), to);
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << urdf;
  return path;
}
// lambda_min(M_pi(q)) in floating point (the base-frame CRBA, checked against KDL).
double lambdaMinOf(const Setup& s, const Eigen::VectorXd& q, const Eigen::VectorXd& pi) {
  const Eigen::MatrixXd M = massMatrix(s.m, forwardKinematics<double>(s.m, q), s.u.bodies<double>(s.m, pi));
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff();
}
// `count` random configurations of W (rejection sampling in the joint limits).
std::vector<Eigen::VectorXd> sampleW(const Workspace& w, long count, unsigned seed) {
  std::mt19937 rng(seed);
  const VecX<Interval> lim = w.limitBox();
  std::vector<std::uniform_real_distribution<double>> u;
  for (int i = 0; i < lim.size(); ++i) u.emplace_back(lim(i).lo(), lim(i).hi());
  std::vector<Eigen::VectorXd> out;
  Eigen::VectorXd q(lim.size());
  for (long t = 0; static_cast<long>(out.size()) < count && t < 1000 * count; ++t) {
    for (int i = 0; i < lim.size(); ++i) q(i) = u[i](rng);
    if (w.contains(q)) out.push_back(q);
  }
  return out;
}
// `count` configurations uniform in m's joint limits (a workspace with no region: sampleW
// rejects none)
std::vector<Eigen::VectorXd> sampleLimits(const RobotModel& m, long count, unsigned seed) {
  return sampleW(Workspace(m, WorkspaceSpec{}, "limits"), count, seed);
}
// Largest value of the quantity over random points of its domain W x V x Pi: the given
// configurations of W, speeds uniform in the ball V, parameters uniform in the box Pi.
double denseMax(const BoundsProblem& bp, QuantityKind k, const std::vector<Eigen::VectorXd>& thetas, unsigned seed,
                Eigen::VectorXd* arg = nullptr) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const VariableLayout L = layoutOf(bp, k);
  const VecX<Interval> D = domainBox(bp, k);
  const double s = bp.workspace->maxJointSpeed();
  double best = 0.0;
  Eigen::VectorXd z(L.size());
  for (const Eigen::VectorXd& q : thetas) {
    z.head(L.n) = q;
    if (L.nv) {
      Eigen::VectorXd d(L.nv);
      for (int i = 0; i < L.nv; ++i) d(i) = g(rng);
      z.segment(L.n, L.nv) = d / d.norm() * s * std::pow(u01(rng), 1.0 / L.nv);
    }
    for (int i = L.n + L.nv; i < L.size(); ++i) z(i) = D(i).lo() + (D(i).hi() - D(i).lo()) * u01(rng);
    if (!inDomain(bp, k, z)) continue;
    const double v = quantityAt(bp, k, z);
    if (v > best) {
      best = v;
      if (arg) *arg = z;
    }
  }
  return best;
}
Eigen::VectorXd witnessZ(const QuantityResult& r) {
  Eigen::VectorXd z(r.witness_theta.size() + r.witness_theta_dot.size() + r.witness_params.size());
  z << r.witness_theta, r.witness_theta_dot, r.witness_params;
  return z;
}
const std::vector<QuantityKind> kAll = {QuantityKind::AlphaM,  QuantityKind::AlphaJI, QuantityKind::AlphaJ,
                                        QuantityKind::BetaKin, QuantityKind::AlphaM1, QuantityKind::AlphaM2,
                                        QuantityKind::AlphaDC};
}  // namespace

// Every bundled problem: each quantity's bracket holds 10^5 random points of its domain, the
// witness lies in the domain and attains `lower`. Big robots get short time limits (their
// brackets are then wider, status time_limit, and must still hold every sample).
TEST_CASE("bundled problems: 10^5 random points of W x V x Pi never exceed upper", "[bounds][soundness]") {
  struct Case {
    const char* path;
    double rel_tol, time_limit;
    long samples;
  };
  const std::vector<Case> cases = {{"data/problems/planar2r.yaml", 1e-6, 10, 100000},
                                   {"data/problems/minnesota2.yaml", 1e-6, 10, 100000},
                                   {"data/problems/elbow3.yaml", 1e-4, 3, 100000},
                                   {"data/problems/puma560.yaml", 1e-3, 1, 100000},
                                   {"data/problems/panda.yaml", 1e-3, 1, 100000}};
  for (const Case& c : cases) {
    const Setup s(c.path);
    CertifyOptions opt;
    opt.rel_tol = c.rel_tol;
    opt.time_limit = c.time_limit;
    const std::vector<Eigen::VectorXd> thetas = sampleW(s.w, c.samples, 7);
    REQUIRE(static_cast<long>(thetas.size()) == c.samples);
    for (QuantityKind k : kAll) {
      const QuantityResult r = certifyQuantity(s.bp, k, opt);
      INFO(c.path << " " << r.key << " [" << r.lower << ", " << r.upper << "] " << r.status << " cells " << r.cells);
      if (r.status == "unbounded") {  // proved; the witness is near the singular configuration
        CHECK(s.w.contains(r.witness_theta));
        continue;
      }
      CHECK(inDomain(s.bp, k, witnessZ(r)));
      CHECK(quantityAt(s.bp, k, witnessZ(r)) == Approx(r.lower).epsilon(1e-12));
      CHECK(r.lower <= r.upper);
      Eigen::VectorXd arg;
      const double d = denseMax(s.bp, k, thetas, 7, &arg);
      INFO("dense max " << d << " at " << arg.transpose());
      CHECK(d <= r.upper);
      if (r.status == "certified") CHECK(r.rel_gap <= c.rel_tol);
    }
  }
}

TEST_CASE("the planar problems close every bracket to 1e-6", "[bounds][tightness]") {
  for (const char* path : {"data/problems/planar2r.yaml", "data/problems/minnesota2.yaml"}) {
    const Setup s(path);
    CertifyOptions opt;
    opt.rel_tol = 1e-6;
    opt.time_limit = 10;
    for (QuantityKind k : kAll) {
      const QuantityResult r = certifyQuantity(s.bp, k, opt);
      INFO(path << " " << r.key << " [" << r.lower << ", " << r.upper << "] " << r.status);
      CHECK(r.status == "certified");
      CHECK(r.rel_gap <= 1e-6);
    }
  }
}

// The enclosure itself, box by box: random sub-boxes of the domain (sides from 1e-4 to 1 of
// the domain's), random points in each; no point may exceed the box's upper bound. With the
// test-only shrink the same check must fail. `enough` is passed on: +inf lets every enclosure
// stop at its first bound, which must hold as well.
bool enclosuresHold(const BoundsProblem& bp, QuantityKind k, unsigned seed, double max_exp = 0.0, double min_exp = -4.0,
                    double enough = -std::numeric_limits<double>::infinity(), long* checked = nullptr) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const VecX<Interval> D = domainBox(bp, k);
  const VariableLayout L = layoutOf(bp, k);
  const std::vector<Eigen::VectorXd> inW = sampleW(*bp.workspace, 30, seed);  // every other box is around one
  if (checked) *checked = 0;
  for (int t = 0; t < 60; ++t) {
    const double scale = std::pow(10.0, max_exp + (min_exp - max_exp) * u01(rng));
    VecX<Interval> b(D.size());
    for (int i = 0; i < D.size(); ++i) {
      const double side = D(i).hi() - D(i).lo(), w = side * scale;
      double lo = D(i).lo() + (side - w) * u01(rng);
      if (t % 2 == 1 && i < L.n && !inW.empty()) lo = std::max(D(i).lo(), inW[t / 2 % inW.size()](i) - w * u01(rng));
      b(i) = Interval(lo, std::max(lo, std::min(D(i).hi(), lo + w)));
    }
    const double up = upperOverBox(bp, k, b, true, nullptr, enough);
    for (int j = 0; j < 50; ++j) {
      Eigen::VectorXd z(D.size());
      for (int i = 0; i < D.size(); ++i) z(i) = b(i).lo() + (b(i).hi() - b(i).lo()) * u01(rng);
      if (j == 0)
        for (int i = 0; i < D.size(); ++i) z(i) = b(i).mid();
      // corners and rest: some coordinates at an end of the box or, where it holds 0, at 0 (the
      // vertex-by-vertex parameters and the Coulomb branches at theta_dot = 0 live there)
      if (j % 3 == 1)
        for (int i = 0; i < D.size(); ++i) {
          const double r = u01(rng);
          if (r < 0.2) z(i) = b(i).lo();
          else if (r < 0.4) z(i) = b(i).hi();
          else if (r < 0.6 && b(i).contains(0.0)) z(i) = 0.0;
        }
      // with inner speeds, W's multipliers or W's bound on ||x|| an enclosure holds over the
      // box's part in W x V x Pi
      const bool in = inDomain(bp, k, z);
      if (!in && L.inDomainOnly()) continue;
      if (checked && in) ++*checked;
      const double v = quantityAt(bp, k, z);
      if (std::isfinite(v) && v > up) return false;
    }
  }
  return true;
}

TEST_CASE("box enclosures hold random points of their boxes; a shrunk enclosure is caught", "[bounds][soundness][broken]") {
  for (const char* path : {"data/problems/planar2r.yaml", "data/problems/elbow3.yaml", "data/problems/puma560.yaml"}) {
    const Setup s(path);
    for (QuantityKind k : kAll) {
      if ((k == QuantityKind::AlphaM1 || k == QuantityKind::AlphaDC) && !s.bp.uncertain()) continue;
      INFO(path << " " << quantityKey(k));
      long checked = 0;
      CHECK(enclosuresHold(s.bp, k, 11, 0.0, -4.0, -std::numeric_limits<double>::infinity(), &checked));
      CHECK(checked >= 40);  // points of the domain (few of the 6-joint arms' speed boxes lie in the ball)
      CHECK(enclosuresHold(s.bp, k, 12, -3.0, -7.0));
      CHECK(enclosuresHold(s.bp, k, 13, 0.0, -4.0, std::numeric_limits<double>::infinity()));  // first bounds only
      testing::setEnclosureShrink(0.01);  // 1 % too small: some (small, tight) box must show it
      CHECK_FALSE(enclosuresHold(s.bp, k, 12, -3.0, -7.0));
      testing::setEnclosureShrink(0.0);
    }
  }
}

// alpha_dC resolves the speeds inside each box (a search over sub-boxes of the speed ball): the
// worst case sits on the ball's surface, so boxes straddling it are checked with points on the
// sphere, at the parameter box's corners and on both sides of theta_dot_j = 0 (the Coulomb law)
// The enclosures are second order: the excess of a box's bound over the quantity's maximum on
// the box (its vertices and random points; a near-linear function peaks at a vertex) falls like
// the square of the width. A first-order bound (say, a second-order path that silently returns
// +inf or is skipped) falls like the width and fails the factor below.
TEST_CASE("box enclosures are second order: a 4x smaller box has a much smaller excess", "[bounds][order]") {
  struct Case {
    const char* path;
    std::vector<QuantityKind> kinds;
  };
  const std::vector<Case> cases = {
      {"data/problems/planar2r.yaml",
       {QuantityKind::AlphaM, QuantityKind::AlphaJI, QuantityKind::AlphaJ, QuantityKind::BetaKin, QuantityKind::AlphaM2}},
      {"data/problems/elbow3.yaml", {QuantityKind::AlphaM, QuantityKind::AlphaJI, QuantityKind::AlphaJ, QuantityKind::AlphaM2}}};
  for (const Case& c : cases) {
    const Setup s(c.path);
    for (QuantityKind k : c.kinds) {
      INFO(c.path << " " << quantityKey(k));
      const VariableLayout L = layoutOf(s.bp, k);
      const VecX<Interval> D = domainBox(s.bp, k);
      std::mt19937 rng(31);
      std::uniform_real_distribution<double> u01(0.0, 1.0);
      auto excess = [&](const Eigen::VectorXd& z, double h) {
        VecX<Interval> b = D;
        for (int i = 0; i < L.n; ++i) b(i) = Interval(z(i) - h, z(i) + h);
        for (int i = L.n; i < L.size(); ++i) b(i) = Interval(z(i));  // parameters at a point
        double vmax = -std::numeric_limits<double>::infinity();
        for (unsigned mask = 0; mask < (1u << L.n); ++mask) {
          Eigen::VectorXd v = z;
          for (int i = 0; i < L.n; ++i) v(i) = (mask >> i) & 1u ? b(i).hi() : b(i).lo();
          vmax = std::max(vmax, quantityAt(s.bp, k, v));
        }
        for (int j = 0; j < 200; ++j) {
          Eigen::VectorXd v = z;
          for (int i = 0; i < L.n; ++i) v(i) = b(i).lo() + (b(i).hi() - b(i).lo()) * u01(rng);
          vmax = std::max(vmax, quantityAt(s.bp, k, v));
        }
        return upperOverBox(s.bp, k, b) - vmax;
      };
      double log_ratio = 0.0;
      int used = 0;
      for (const Eigen::VectorXd& q : sampleW(s.w, 20, 37)) {
        Eigen::VectorXd z(L.size());
        z.head(L.n) = q;
        for (int i = L.n; i < L.size(); ++i) z(i) = D(i).mid();
        const double e1 = excess(z, 0.02), e2 = excess(z, 0.005);
        REQUIRE(std::isfinite(e1));
        CHECK(e2 >= 0.0);
        if (e1 > 0.0 && e2 > 0.0) {
          log_ratio += std::log(e1 / e2);
          ++used;
        }
      }
      REQUIRE(used >= 10);
      const double ratio = std::exp(log_ratio / used);
      INFO("excess(h = 0.02) / excess(h = 0.005), geometric mean over " << used << " boxes: " << ratio);
      CHECK(ratio > 8.0);  // 16 for second order, 4 for first
    }
  }
}

TEST_CASE("alpha_dC's inner speed search holds points on the speed sphere", "[bounds][soundness]") {
  for (const char* path : {"data/problems/elbow3.yaml", "data/problems/puma560.yaml"}) {
    const Setup s(path);
    const QuantityKind k = QuantityKind::AlphaDC;
    const VariableLayout L = layoutOf(s.bp, k);
    const VecX<Interval> D = domainBox(s.bp, k);
    const double R = s.bp.workspace->maxJointSpeed();
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::normal_distribution<double> g01(0.0, 1.0);
    long checked = 0;
    const std::vector<Eigen::VectorXd> inW = sampleW(s.w, 40, 21);
    for (int t = 0; t < 40; ++t) {
      const double w = std::pow(10.0, -3.0 * u01(rng));  // theta sides 1e-3 to 1 rad, around a point of W
      VecX<Interval> b = D;
      for (int i = 0; i < L.n; ++i) {
        const double lo = std::max(D(i).lo(), inW[t](i) - w * u01(rng));
        b(i) = Interval(lo, std::min(D(i).hi(), lo + w));
      }
      Eigen::VectorXd u(L.nv);
      for (int i = 0; i < L.nv; ++i) u(i) = g01(rng);
      u *= R / u.norm();
      const double ws = R * std::pow(10.0, -2.0 * u01(rng));  // speed sides 0.01 R to R, around a point of the sphere
      for (int i = 0; i < L.nv; ++i) b(L.n + i) = Interval(u(i) - 0.5 * ws, u(i) + 0.5 * ws);
      const double up = upperOverBox(s.bp, k, b);
      INFO(path << " box " << t << " upper " << up);
      for (int j = 0; j < 200; ++j) {
        Eigen::VectorXd z(L.size());
        for (int i = 0; i < L.size(); ++i) z(i) = b(i).lo() + b(i).width() * u01(rng);
        if (j % 2 == 0) {  // on the sphere, if that stays in the box
          const Eigen::VectorXd v = z.segment(L.n, L.nv);
          z.segment(L.n, L.nv) = v * (R * (1.0 - 1e-15) / v.norm());
        }
        for (int i = L.n + L.nv; i < L.size(); ++i)
          if (u01(rng) < 0.7) z(i) = u01(rng) < 0.5 ? b(i).lo() : b(i).hi();
        bool in_box = true;
        for (int i = 0; i < L.size(); ++i) in_box = in_box && b(i).contains(z(i));
        if (!in_box || !inDomain(s.bp, k, z)) continue;
        ++checked;
        CHECK(quantityAt(s.bp, k, z) <= up);
      }
    }
    CHECK(checked > 1000);
  }
}

// W's theta_1-invariant constraints (alpha_dC's enclosures subtract multiples of them): every
// point of W satisfies them, and their constants agree with an independent computation in long
// double (farthest polygon vertex; nearest point of the edges by dense sampling)
TEST_CASE("W's theta_1-invariant constraints hold on W and match the polygon", "[bounds][domain]") {
  for (const char* path : {"data/problems/elbow3.yaml", "data/problems/puma560.yaml", "data/problems/panda.yaml"}) {
    const Setup s(path);
    const InvariantConstraints c = invariantConstraints(s.bp);
    INFO(path);
    if (std::string(path).find("panda") != std::string::npos) {  // its chain starts at joint 2, a horizontal axis:
      CHECK(c.in_joint_frame);  // its constraints are checked in "... in joint 1's frame (the Panda)"
      continue;
    }
    CHECK_FALSE(c.in_joint_frame);
    REQUIRE(c.radial);  // the first joint turns about the vertical through the origin
    const std::vector<Eigen::Vector2d>& P = s.w.polygon();
    long double far = 0.0L, near = 1e300L;
    for (size_t i = 0; i < P.size(); ++i) {
      const Eigen::Vector2d& a = P[i];
      const Eigen::Vector2d& b = P[(i + 1) % P.size()];
      far = std::max(far, (long double)a(0) * a(0) + (long double)a(1) * a(1));
      for (int k = 0; k <= 10000; ++k) {
        const long double t = k / 10000.0L, x = a(0) + t * (b(0) - a(0)), y = a(1) + t * (b(1) - a(1));
        near = std::min(near, x * x + y * y);
      }
    }
    CHECK(c.rho2_max >= far);
    CHECK(c.rho2_max <= far * (1 + 1e-12L));
    CHECK(c.rho2_min <= near);
    CHECK(c.rho2_min >= near * (1 - 1e-6L));  // the sampled edge point is within 1e-4 of an edge's length
    for (const Eigen::VectorXd& q : sampleW(s.w, 20000, 5)) {
      const auto f = forwardKinematics<double>(s.m, q);
      const double r2 = f.p_tip(c.u) * f.p_tip(c.u) + f.p_tip(c.v) * f.p_tip(c.v);
      CHECK(r2 <= c.rho2_max);
      CHECK(r2 >= c.rho2_min);
      if (c.height) CHECK((f.p_tip(c.z) >= c.z_lo && f.p_tip(c.z) <= c.z_hi));
    }
  }
}

TEST_CASE("W's theta_1-invariant constraints in joint 1's frame (the Panda)", "[bounds][domain]") {
  // The Panda's chain starts at joint 2, about a horizontal axis (the base frame's y up to the
  // URDF's rounding of pi/2): the tip's coordinate along it and its squared distance from it
  // must not change with theta_1, and every configuration of W must satisfy their ranges, which
  // for this W (x in [0.40, 0.65], y in [-0.20, 0.20], z in [-0.15, 0.15]) are about
  // y in [-0.20, 0.20] and x^2 + z^2 in [0.16, 0.4450].
  const Setup s("data/problems/panda.yaml");
  const InvariantConstraints ic = invariantConstraints(s.bp);
  REQUIRE(ic.in_joint_frame);
  REQUIRE((ic.radial && ic.height));
  CHECK(ic.z_lo == Approx(-0.20).margin(1e-9));
  CHECK(ic.z_hi == Approx(0.20).margin(1e-9));
  CHECK(ic.rho2_min == Approx(0.16).margin(1e-9));
  CHECK(ic.rho2_max == Approx(0.65 * 0.65 + 0.15 * 0.15).margin(1e-9));
  auto invariants = [&](const Eigen::VectorXd& q, Interval& axial, Interval& r2) {
    const auto f = forwardKinematics<double>(s.m, q);
    const Vec3<Interval> y = invariantFrame(ic, Vec3<Interval>(Interval(f.p_tip(0)), Interval(f.p_tip(1)), Interval(f.p_tip(2))));
    axial = y(ic.z);
    r2 = sqr(y(ic.u)) + sqr(y(ic.v));
  };
  const VecX<Interval> lim = s.w.limitBox();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int t = 0; t < 200; ++t) {
    Eigen::VectorXd q(lim.size());
    for (int i = 0; i < q.size(); ++i) q(i) = lim(i).lo() + lim(i).width() * u01(rng);
    Interval a0, r0, a1, r1;
    invariants(q, a0, r0);
    q(0) = lim(0).lo() + lim(0).width() * u01(rng);
    invariants(q, a1, r1);
    CHECK(a1.mid() == Approx(a0.mid()).margin(1e-12));
    CHECK(r1.mid() == Approx(r0.mid()).margin(1e-12));
    // joint 2's axis is the base frame's +y, the joint frame's origin the base's: the axial
    // coordinate is the tip's y and the squared distance its x^2 + z^2
    const auto f = forwardKinematics<double>(s.m, q);
    CHECK(a1.mid() == Approx(f.p_tip(1)).margin(1e-9));
    CHECK(r1.mid() == Approx(f.p_tip(0) * f.p_tip(0) + f.p_tip(2) * f.p_tip(2)).margin(1e-9));
  }
  long checked = 0;
  for (const Eigen::VectorXd& q : sampleW(s.w, 2000, 3)) {
    Interval a, r2;
    invariants(q, a, r2);
    CHECK(a.hi() >= ic.z_lo);
    CHECK(a.lo() <= ic.z_hi);
    CHECK(r2.hi() >= ic.rho2_min);
    CHECK(r2.lo() <= ic.rho2_max);
    ++checked;
  }
  CHECK(checked == 2000);
}

TEST_CASE("contracting a box by W's theta_1-invariant constraints keeps every configuration of W in it", "[bounds][domain]") {
  // The branch-and-bound shrinks boxes on W's boundary (contractByInvariantW); a shrunk box must
  // hold every configuration of W that the box held, and a box called empty none.
  // The Panda's joint 2 is horizontal, and elbow3 with its first joint moved off the polygon's
  // origin turns about a vertical axis through (0.05, 0.02): both take their constraints in
  // joint 1's frame.
  const std::string offaxis_urdf = writeUrdfWithOrigin("elbow3.urdf", "yaw", "<origin xyz=\"0 0 0.3\" rpy=\"0 0 0\"/>",
                                                       "<origin xyz=\"0.05 0.02 0.3\" rpy=\"0 0 0\"/>",
                                                       "cstab-test-elbow3-offaxis.urdf");
  const std::string offaxis = (std::filesystem::temp_directory_path() / "cstab-test-elbow3-offaxis.yaml").string();
  std::ofstream(offaxis) << "robot: {urdf: " << offaxis_urdf
                         << ", base: base_link, tip: tool, task_space: [x, y, z]}\n"
                            "workspace: {polygon: [[0.30, -0.15], [0.50, -0.15], [0.50, 0.15], [0.30, 0.15]], "
                            "height: [0.10, 0.30]}\n";
  for (const std::string& path : {std::string("data/problems/elbow3.yaml"), std::string("data/problems/puma560.yaml"),
                                  std::string("data/problems/panda.yaml"), offaxis}) {
    const Setup s(path);
    const InvariantConstraints ic = invariantConstraints(s.bp);
    REQUIRE((ic.radial && ic.height));
    CHECK(ic.in_joint_frame == (path == "data/problems/panda.yaml" || path == offaxis));
    const VecX<Interval> lim = s.w.limitBox();
    const int n = static_cast<int>(lim.size());
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    // box centres where a constraint is active: bisection between a configuration of W and one
    // that violates a constraint
    auto meets = [&](const Eigen::VectorXd& q) {
      const auto f = forwardKinematics<double>(s.m, q);
      const Vec3<Interval> y = invariantFrame(ic, Vec3<Interval>(Interval(f.p_tip(0)), Interval(f.p_tip(1)), Interval(f.p_tip(2))));
      const double r2 = y(ic.u).mid() * y(ic.u).mid() + y(ic.v).mid() * y(ic.v).mid();
      return r2 >= ic.rho2_min && r2 <= ic.rho2_max && y(ic.z).mid() >= ic.z_lo && y(ic.z).mid() <= ic.z_hi;
    };
    std::vector<Eigen::VectorXd> centres;
    for (const Eigen::VectorXd& a : sampleW(s.w, 120, 13)) {
      Eigen::VectorXd b(n);
      do
        for (int i = 0; i < n; ++i) b(i) = lim(i).lo() + (lim(i).hi() - lim(i).lo()) * u01(rng);
      while (meets(b));
      Eigen::VectorXd in = a, out = b;
      for (int it = 0; it < 40; ++it) {
        const Eigen::VectorXd mid = 0.5 * (in + out);
        (meets(mid) ? in : out) = mid;
      }
      centres.push_back(in);
    }
    long kept = 0, lost = 0, shrunk = 0, emptied = 0;
    for (size_t t = 0; t < centres.size(); ++t) {
      const double h = std::pow(10.0, -2.0 + 1.5 * u01(rng));  // half-widths 0.01 to 0.3
      VecX<Interval> box(n);
      for (int i = 0; i < n; ++i) box(i) = Interval(std::max(lim(i).lo(), centres[t](i) - h), std::min(lim(i).hi(), centres[t](i) + h));
      VecX<Interval> cut = box;
      const bool nonempty = contractByInvariantW(s.bp, ic, n, cut);
      emptied += !nonempty;
      double ratio = 1.0;
      for (int i = 0; i < n; ++i) {
        CHECK(cut(i).lo() >= box(i).lo());
        CHECK(cut(i).hi() <= box(i).hi());
        if (box(i).width() > 0.0) ratio *= cut(i).width() / box(i).width();
      }
      shrunk += nonempty && ratio < 0.9;
      for (int j = 0; j < 2000; ++j) {
        Eigen::VectorXd q(n);
        for (int i = 0; i < n; ++i) q(i) = box(i).lo() + box(i).width() * u01(rng);
        if (!s.w.contains(q)) continue;
        bool in = nonempty;
        for (int i = 0; i < n && in; ++i) in = cut(i).contains(q(i));
        (in ? kept : lost) += 1;
      }
    }
    INFO(path << ": " << kept << " points of W kept, " << lost << " lost; " << shrunk << " boxes shrunk, " << emptied
              << " emptied");
    CHECK(lost == 0);
    CHECK(kept > 10000);
    CHECK(shrunk > 20);  // the contraction does something, so the check above can fail
  }
}

TEST_CASE("the tip's affine form over a box holds every tip position of the box", "[bounds][domain]") {
  // tipAffineForm: x(theta) in x0 + sum_i g_i (theta_i - c_i) + r over the box (contractByInvariantW's
  // last test of W's boundary). Checked at random points of random boxes against the KDL-checked
  // forward kinematics; with r halved about its middle some of them must fall outside (so a
  // remainder half as wide as it should be would be caught), and on boxes up to 0.1 rad the form's
  // hull is narrower than the interval forward kinematics'.
  for (const std::string path : {"data/problems/elbow3.yaml", "data/problems/puma560.yaml", "data/problems/panda.yaml"}) {
    const Setup s(path);
    const VecX<Interval> lim = s.w.limitBox();
    const int n = static_cast<int>(lim.size());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    long inside = 0, outside = 0, missed_half_r = 0;
    double width_affine = 0.0, width_interval = 0.0;
    for (int t = 0; t < 300; ++t) {
      const double h = std::pow(10.0, -2.0 + 2.0 * u01(rng));  // half-widths 0.01 to 1
      VecX<Interval> box(n);
      for (int i = 0; i < n; ++i) {
        const double c = lim(i).lo() + lim(i).width() * u01(rng);
        box(i) = Interval(std::max(lim(i).lo(), c - h), std::min(lim(i).hi(), c + h));
      }
      const AffineTip a = tipAffineForm(s.m, box);
      REQUIRE(a.g.size() == static_cast<size_t>(n));
      if (h <= 0.1) {
        const Vec3<Interval> xi = forwardKinematics<Interval>(s.m, box).p_tip;
        for (int r = 0; r < 3; ++r) {
          Interval hull = a.x0(r) + a.r(r);
          for (int i = 0; i < n; ++i) hull += a.g[static_cast<size_t>(i)](r) * (box(i) - Interval(a.c(i)));
          width_affine += hull.width();
          width_interval += xi(r).width();
        }
      }
      for (int j = 0; j < 200; ++j) {
        Eigen::VectorXd q(n);
        for (int i = 0; i < n; ++i) q(i) = box(i).lo() + box(i).width() * u01(rng);
        const Eigen::Vector3d x = forwardKinematics<double>(s.m, q).p_tip;
        bool in = true, in_half = true;
        for (int r = 0; r < 3; ++r) {
          Interval lin = a.x0(r);
          for (int i = 0; i < n; ++i) lin += a.g[static_cast<size_t>(i)](r) * (Interval(q(i)) - Interval(a.c(i)));
          in = in && (lin + a.r(r)).contains(x(r));
          const Interval half = Interval(a.r(r).mid()) + Interval(-0.5 * a.r(r).rad(), 0.5 * a.r(r).rad());
          in_half = in_half && (lin + half).contains(x(r));
        }
        (in ? inside : outside) += 1;
        missed_half_r += !in_half;
      }
    }
    INFO(path << ": " << inside << " tip positions inside, " << outside << " outside; " << missed_half_r
              << " outside with r halved; hull widths " << width_affine << " (affine) and " << width_interval
              << " (interval)");
    CHECK(outside == 0);
    CHECK(missed_half_r > 0);
    CHECK(width_affine < width_interval);
  }
}

TEST_CASE("the mass matrix's affine form over a box holds M at every point of the box", "[bounds][affine]") {
  // The CRBA over IAffine (numeric/affine.hpp), twice: the world-frame CRBA of the model, and
  // the body-frame variant alpha_M's enclosure runs (testing::massMatrixAffine, its own sums and
  // identities). Each must hold M(theta) in c + sum_i g_i u_i + [-e, e] entry by entry, theta_i =
  // mid_i + rad_i u_i. Checked at random points of random boxes against the floating-point CRBA
  // (itself KDL-checked); with e an eighth of itself some entries must fall outside (the largest
  // share of e used at a sampled point was 0.26-0.57 of it on these robots, so a remainder too
  // small by a factor 8 would be caught); on boxes up to 0.1 rad the forms' ranges are narrower
  // than the interval CRBA's. The body-frame CRBA over interval duals (testing::massMatrixDual)
  // must hold M in its value.
  for (const std::string path : {"data/problems/elbow3.yaml", "data/problems/puma560.yaml", "data/problems/panda.yaml"}) {
    const Setup s(path);
    const VecX<Interval> lim = s.w.limitBox();
    const int n = static_cast<int>(lim.size());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    long points = 0, outside[2] = {0, 0}, missed_eighth_e[2] = {0, 0}, dual_outside = 0;
    double width_affine[2] = {0.0, 0.0}, width_interval = 0.0;
    for (int t = 0; t < 200; ++t) {
      const double h = std::pow(10.0, -3.0 + 3.0 * u01(rng));  // half-widths 0.001 to 1
      VecX<Interval> box(n);
      VecX<IAffine> qa(n);
      for (int i = 0; i < n; ++i) {
        const double c = lim(i).lo() + lim(i).width() * u01(rng);
        box(i) = Interval(std::max(lim(i).lo(), c - h), std::min(lim(i).hi(), c + h));
        qa(i) = IAffine::variable(box(i), i, n);
      }
      const MatX<IAffine> forms[2] = {massMatrix(s.m, forwardKinematics<IAffine>(s.m, qa)),
                                      cstab::testing::massMatrixAffine(s.m, qa)};
      VecX<IDual> qd(n);
      for (int i = 0; i < n; ++i) qd(i) = IDual::variable(box(i), i, n);
      const MatX<IDual> Md = cstab::testing::massMatrixDual(s.m, qd);  // its value: an interval enclosure
      for (const MatX<IAffine>& Ma : forms)
        for (Eigen::Index a = 0; a < Ma.rows(); ++a)
          for (Eigen::Index b = 0; b < Ma.cols(); ++b) REQUIRE(Ma(a, b).isFinite());
      if (h <= 0.1) {
        const MatX<Interval> Mi = massMatrix(s.m, forwardKinematics<Interval>(s.m, box));
        for (Eigen::Index a = 0; a < Mi.rows(); ++a)
          for (Eigen::Index b = 0; b < Mi.cols(); ++b) {
            for (int f = 0; f < 2; ++f) width_affine[f] += forms[f](a, b).range().width();
            width_interval += Mi(a, b).width();
          }
      }
      for (int j = 0; j < 50; ++j) {
        Eigen::VectorXd q(n), uu(n);
        for (int i = 0; i < n; ++i) {
          q(i) = box(i).lo() + box(i).width() * u01(rng);
          uu(i) = qa(i).g[static_cast<size_t>(i)] > 0.0 ? (q(i) - qa(i).c) / qa(i).g[static_cast<size_t>(i)] : 0.0;
        }
        const Eigen::MatrixXd M = massMatrix(s.m, forwardKinematics<double>(s.m, q));
        ++points;
        for (Eigen::Index a = 0; a < M.rows(); ++a)
          for (Eigen::Index b = 0; b < M.cols(); ++b)  // the same slack as below
            dual_outside += !(Md(a, b).v.lo() - 1e-13 <= M(a, b) && M(a, b) <= Md(a, b).v.hi() + 1e-13);
        for (int k = 0; k < 2; ++k) {
          bool in = true, in_eighth = true;
          for (Eigen::Index a = 0; a < M.rows(); ++a)
            for (Eigen::Index b = 0; b < M.cols(); ++b) {
              const IAffine& f = forms[k](a, b);
              // the linear part at u in long double; 1e-13 of slack for the floating-point CRBA's
              // own rounding (the remainders checked are 1e-7 and more)
              long double lin = f.c;
              for (int i = 0; i < f.n; ++i) lin += static_cast<long double>(f.g[static_cast<size_t>(i)]) * uu(i);
              const long double d = std::fabs(static_cast<long double>(M(a, b)) - lin);
              in = in && d <= f.e + 1e-13L;
              in_eighth = in_eighth && d <= 0.125L * f.e;
            }
          outside[k] += !in;
          missed_eighth_e[k] += !in_eighth;
        }
      }
    }
    CHECK(dual_outside == 0);
    for (int k = 0; k < 2; ++k) {
      INFO(path << (k ? " body-frame" : " world-frame") << " form: " << outside[k] << " of " << points
                << " points outside; " << missed_eighth_e[k] << " outside with e an eighth of itself; range widths "
                << width_affine[k] << " (affine) and " << width_interval << " (interval)");
      CHECK(outside[k] == 0);
      CHECK(missed_eighth_e[k] > 0);
      CHECK(width_affine[k] < width_interval);
    }
  }
}

// Around alpha_dC's worst case (a corner of W, on the speed sphere, where the enclosure's
// multiplier bounds work hardest): small boxes hold the witness and random points of the domain
TEST_CASE("alpha_dC's enclosures hold around its worst case", "[bounds][soundness]") {
  const Setup s("data/problems/elbow3.yaml");
  const QuantityKind k = QuantityKind::AlphaDC;
  CertifyOptions opt;
  opt.time_limit = 2;
  const QuantityResult r = certifyQuantity(s.bp, k, opt);
  const Eigen::VectorXd zw = witnessZ(r);
  const VariableLayout L = layoutOf(s.bp, k);
  const VecX<Interval> D = domainBox(s.bp, k);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  long checked = 0;
  for (int t = 0; t < 60; ++t) {
    const double w = std::pow(10.0, -1.0 - 3.0 * u01(rng));
    VecX<Interval> b = D;
    for (int i = 0; i < L.n + L.nv; ++i) {
      const double lo = zw(i) - w * u01(rng);
      b(i) = Interval(std::max(D(i).lo(), lo), std::min(D(i).hi(), lo + w));
    }
    const double up = upperOverBox(s.bp, k, b);
    INFO("box " << t << " width " << w << " upper " << up);
    CHECK(quantityAt(s.bp, k, zw) <= up);
    for (int j = 0; j < 100; ++j) {
      Eigen::VectorXd z(L.size());
      for (int i = 0; i < L.size(); ++i) z(i) = b(i).lo() + b(i).width() * u01(rng);
      for (int i = L.n + L.nv; i < L.size(); ++i) z(i) = u01(rng) < 0.5 ? b(i).lo() : b(i).hi();
      if (!inDomain(s.bp, k, z)) continue;
      ++checked;
      CHECK(quantityAt(s.bp, k, z) <= up);
    }
  }
  CHECK(checked > 500);
}

// alpha_dC over wide boxes of theta with the whole speed ball: the ball bound (upperDcInner's
// ballBound) takes the quadratic part of C-bar - C over the ball, where the sub-boxes' bounds
// took it over the ball's bounding box. Every bound must hold points of the box in W x V x Pi
// (half of them on the speed sphere, most parameters at a vertex); on the PUMA the geometric
// mean of upper / sampled maximum is also bounded (the test below), and the bound without the
// ball part fails that.
static double dcWideBoxesHold(const char* path, double h, int count, unsigned seed, long* checked) {
  const Setup s(path);
  const QuantityKind k = QuantityKind::AlphaDC;
  const VariableLayout L = layoutOf(s.bp, k);
  const VecX<Interval> D = domainBox(s.bp, k);
  const double R = s.bp.workspace->maxJointSpeed();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> g01(0.0, 1.0);
  double log_ratio = 0.0;
  int used = 0;
  for (const Eigen::VectorXd& q : sampleW(s.w, count, seed)) {
    VecX<Interval> b = D;  // the whole speed ball and parameter box
    for (int i = 0; i < L.n; ++i) b(i) = Interval(std::max(D(i).lo(), q(i) - h), std::min(D(i).hi(), q(i) + h));
    const double up = upperOverBox(s.bp, k, b);
    REQUIRE(std::isfinite(up));
    double vmax = 0.0;
    for (int j = 0; j < 400; ++j) {
      Eigen::VectorXd z(L.size());
      for (int i = 0; i < L.n; ++i) z(i) = b(i).lo() + b(i).width() * u01(rng);
      Eigen::VectorXd u(L.nv);
      for (int i = 0; i < L.nv; ++i) u(i) = g01(rng);
      const double r = j % 2 == 0 ? R * (1.0 - 1e-15) : R * std::pow(u01(rng), 1.0 / L.nv);  // on the sphere, or in the ball
      z.segment(L.n, L.nv) = u * (r / u.norm());
      for (int i = L.n + L.nv; i < L.size(); ++i)
        z(i) = u01(rng) < 0.7 ? (u01(rng) < 0.5 ? D(i).lo() : D(i).hi()) : D(i).lo() + (D(i).hi() - D(i).lo()) * u01(rng);
      if (!inDomain(s.bp, k, z)) continue;
      ++*checked;
      const double v = quantityAt(s.bp, k, z);
      INFO(path << " theta " << q.transpose() << ": upper " << up);
      CHECK(v <= up);
      vmax = std::max(vmax, v);
    }
    if (vmax > 0.0) {
      log_ratio += std::log(up / vmax);
      ++used;
    }
  }
  REQUIRE(used > 0);
  return std::exp(log_ratio / used);
}

// The speeds that maximise alpha_dC's norm at z (theta and pi fixed) on the speed sphere: projected
// gradient ascent (central differences, backtracking) from random directions, with joint
// at_rest's speed held at 0 if given. A lower bound of the maximum over the ball, close to it,
// where random directions fall short in 6 dimensions.
static double dcSpeedAscent(const BoundsProblem& bp, const VariableLayout& L, Eigen::VectorXd z, std::mt19937& rng,
                            int at_rest = -1) {
  const QuantityKind k = QuantityKind::AlphaDC;
  const double R = bp.workspace->maxJointSpeed() * (1.0 - 1e-12);
  std::normal_distribution<double> g01(0.0, 1.0);
  auto at = [&](Eigen::VectorXd u) {
    z.segment(L.n, L.nv) = u * (R / u.norm());
    return quantityAt(bp, k, L, z);
  };
  double best = 0.0;
  for (int start = 0; start < 6; ++start) {
    Eigen::VectorXd u(L.nv);
    for (int i = 0; i < L.nv; ++i) u(i) = i == at_rest ? 0.0 : g01(rng);
    u.normalize();
    double f = at(u), step = 0.5;
    for (int it = 0; it < 60 && step > 1e-9; ++it) {
      Eigen::VectorXd g = Eigen::VectorXd::Zero(L.nv);
      for (int i = 0; i < L.nv; ++i) {
        if (i == at_rest) continue;  // that joint's speed stays 0
        Eigen::VectorXd a = u, b = u;
        a(i) += 1e-6;
        b(i) -= 1e-6;
        g(i) = (at(a) - at(b)) / 2e-6;
      }
      g -= u.dot(g) * u;  // along the sphere
      if (g.norm() == 0.0) break;
      Eigen::VectorXd t = (u + step * g / g.norm()).normalized();
      const double ft = at(t);
      if (ft > f) {
        u = t;
        f = ft;
        step *= 1.5;
      } else {
        step *= 0.5;
      }
    }
    best = std::max(best, f);
  }
  return best;
}

// Narrow boxes of theta, each with the whole speed ball and a point of the parameters (the
// payload's heaviest end, where alpha_dC is largest): the bound of the gravity part is then
// nearly exact and the speeds' part decides, so a ball bound that dropped or shrank one of its
// speed terms falls below the maximum over the sphere at the box's centre, which the ascent finds.
static void dcNarrowBoxesHold(const char* path, double h, int count, unsigned seed) {
  const Setup s(path);
  const QuantityKind k = QuantityKind::AlphaDC;
  const VariableLayout L = layoutOf(s.bp, k);
  const VecX<Interval> D = domainBox(s.bp, k);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (const Eigen::VectorXd& q : sampleW(s.w, count, seed)) {
    Eigen::VectorXd z(L.size());
    z.head(L.n) = q;
    z.segment(L.n, L.nv).setZero();
    for (int i = L.n + L.nv; i < L.size(); ++i) z(i) = u01(rng) < 0.5 ? D(i).lo() : D(i).hi();
    if (s.u.payloadMass() >= 0) z(L.n + L.nv + s.u.payloadMass()) = D(L.n + L.nv + s.u.payloadMass()).hi();
    VecX<Interval> b = D;
    for (int i = 0; i < L.n; ++i) b(i) = Interval(std::max(D(i).lo(), q(i) - h), std::min(D(i).hi(), q(i) + h));
    for (int i = L.n + L.nv; i < L.size(); ++i) b(i) = Interval(z(i));
    const double up = upperOverBox(s.bp, k, b);
    const double v = dcSpeedAscent(s.bp, L, z, rng);
    INFO(path << " theta " << q.transpose() << ": upper " << up << ", ascent " << v << ", at rest "
              << quantityAt(s.bp, k, L, z));
    CHECK(v <= up);
  }
}

TEST_CASE("alpha_dC's bound over the speed ball holds on narrow boxes at the maximising speeds", "[bounds][soundness]") {
  dcNarrowBoxesHold("data/problems/puma560.yaml", 0.002, 10, 51);
  dcNarrowBoxesHold("data/problems/elbow3.yaml", 0.002, 10, 53);
}

TEST_CASE("alpha_dC's bound over the speed ball holds at rest on a friction joint whose speeds start at 0", "[bounds][soundness]") {
  // A box whose elbow speeds are [0, R] has the Coulomb branches +1 and 0 (at rest) only. The
  // ball bound may drop sign 0 only where -1 is taken too (v at rest is the midpoint of the two
  // branches): here it must keep it. elbow3 with slow speeds and a large Coulomb coefficient,
  // so that the speeds' terms do not hide the difference: with gravity's elbow torque g_e > 0,
  // the branch +1 alone gives |g_e - c| < |g_e|. Checked at the centres of narrow boxes, the
  // parameter box's vertices and the speeds that maximise the norm with the elbow at rest
  // (dcSpeedAscent).
  const Setup s(writeProblem("cstab-test-elbow3-coulomb.yaml", "elbow3.urdf",
                             "base: base_link, tip: tool, task_space: [x, y, z]}\n"
                             "workspace: {polygon: [[0.30, -0.15], [0.50, -0.15], [0.50, 0.15], [0.30, 0.15]], "
                             "height: [0.10, 0.30], max_joint_speed: 0.05}\n"
                             "uncertainty: {payload: {link: tool, mass: [0.0, 0.5], com: [0, 0, 0]}, "
                             "friction: {elbow: {viscous: [0.0, 0.2], coulomb: [0.9, 1.0]}}}\n"));
  const QuantityKind k = QuantityKind::AlphaDC;
  const VariableLayout L = layoutOf(s.bp, k);
  const VecX<Interval> D = domainBox(s.bp, k);
  const double R = s.bp.workspace->maxJointSpeed();
  const std::vector<int> fj = s.u.frictionJoints();
  REQUIRE(fj.size() == 1);
  const int j = fj[0];
  std::mt19937 rng(57);
  long checked = 0;
  for (const Eigen::VectorXd& q : sampleW(s.w, 8, 57)) {
    for (double side : {1.0, -1.0}) {
      VecX<Interval> b = D;
      for (int i = 0; i < L.n; ++i) b(i) = Interval(std::max(D(i).lo(), q(i) - 0.002), std::min(D(i).hi(), q(i) + 0.002));
      b(L.n + j) = side > 0.0 ? Interval(0.0, R) : Interval(-R, 0.0);
      const double up = upperOverBox(s.bp, k, b);
      for (unsigned mask = 0; mask < (1u << L.np); ++mask) {  // the parameter box's vertices
        Eigen::VectorXd z(L.size());
        z.head(L.n) = q;
        z.segment(L.n, L.nv).setZero();
        for (int i = 0; i < L.np; ++i) z(L.n + L.nv + i) = (mask >> i) & 1u ? D(L.n + L.nv + i).hi() : D(L.n + L.nv + i).lo();
        if (!inDomain(s.bp, k, z)) continue;
        ++checked;
        const double v = dcSpeedAscent(s.bp, L, z, rng, j);
        INFO("theta " << q.transpose() << ", elbow speeds on the " << (side > 0.0 ? "positive" : "negative")
                      << " side: upper " << up << ", ascent at rest " << v);
        CHECK(v <= up);
      }
    }
  }
  CHECK(checked > 100);
}

TEST_CASE("alpha_dC's second-order trust-region bound holds every member's value and stays close on narrow ranges",
          "[bounds][soundness]") {
  // G(t) = Gc + sum_i D_i t_i over t in [-h, h]^k and b over a box: every member's value (the
  // secular equation's maximiser, tr_reference.hpp) must lie below the bound. The bound is made
  // for a G with one dominant eigenvalue (alpha_dC's P near the Panda's witness: 3.9, then a
  // trailing block the 2 x 2 reduction takes as mu I): there, on the narrow ranges, it must come
  // within 2 % of the largest sampled value (+ 0.01).
  std::mt19937 rng(67);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  auto sym = [&](int n, double s) {
    Eigen::MatrixXd M(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) M(i, j) = s * N(rng);
    return Eigen::MatrixXd(M + M.transpose());
  };
  long finite = 0;
  for (int trial = 0; trial < 48; ++trial) {
    const int n = 2 + trial % 6, k = 1 + trial % 4;
    const double h = trial % 2 ? 0.002 : 0.1;
    const bool dominant = trial % 4 < 2;
    Eigen::MatrixXd Gc = sym(n, dominant ? 0.1 : 1.0);
    if (dominant) {
      Eigen::VectorXd v(n);
      for (int i = 0; i < n; ++i) v(i) = N(rng);
      Gc += 8.0 * v.normalized() * v.normalized().transpose();
    }
    std::vector<Eigen::MatrixXd> Dp(k);
    std::vector<IMatrix> D(k);
    VecX<Interval> T(k);
    for (int i = 0; i < k; ++i) {
      Dp[i] = sym(n, 3.0);
      D[i] = toInterval(Dp[i]);
      T(i) = Interval(-h, h);
    }
    Eigen::VectorXd bc(n);
    IVector b(n);
    for (int i = 0; i < n; ++i) {
      bc(i) = 2.0 * N(rng);
      b(i) = Interval(bc(i) - h, bc(i) + h);
    }
    const double u = testing::trustRegionSecondOrder(toInterval(Gc), D, T, b);
    if (!std::isfinite(u)) continue;
    ++finite;
    double top = -std::numeric_limits<double>::infinity();
    for (int s = 0; s < 300; ++s) {
      Eigen::MatrixXd G = Gc;
      for (int i = 0; i < k; ++i) G += Dp[i] * (h * (s % 2 ? (U(rng) < 0.0 ? -1.0 : 1.0) : U(rng)));
      Eigen::VectorXd bm = bc;
      for (int i = 0; i < n; ++i) bm(i) += h * (s % 2 ? (U(rng) < 0.0 ? -1.0 : 1.0) : U(rng));
      const double v = static_cast<double>(trValueAt(G, bm, trMaximiser(G, bm)));
      INFO("trial " << trial << " (n " << n << ", h " << h << "): bound " << u << ", member value " << v);
      REQUIRE(v <= u + 1e-12 * (1.0 + std::fabs(v)));
      top = std::max(top, v);
    }
    if (dominant && h < 0.01) CHECK(u <= top + 0.02 * std::fabs(top) + 0.01);
  }
  CHECK(finite >= 40);
}

TEST_CASE("alpha_dC's bound over the speed ball comes within 1e-3 of the Panda's worst case on a narrow box there",
          "[bounds][soundness]") {
  // Boxes around the global search's witness (theta, the payload's centre of mass at the top of
  // its range), 1e-4 and 2e-3 wide, with the whole speed ball, the payload's mass and the friction
  // coefficients over their ranges. Their upper ends must hold the maximum over the sphere at the
  // centre, at every vertex of the parameters (the ascent). On the narrower one the upper end
  // must come within the problem's rel_tol (1e-3) of it, or the branch-and-bound cannot settle
  // the boxes around the worst case at any width: with 2 a^T L theta_dot and the cross term
  // bounded apart it was 1.0018 times it, with the trust-region bound over the friction ranges
  // 1.0013, now 1.00085. On the wider one, 1.0023 with trustRegionUpper alone, 1.00165 with
  // trustRegionSecondOrder.
  const Setup s("data/problems/panda.yaml");
  const QuantityKind k = QuantityKind::AlphaDC;
  const VariableLayout L = layoutOf(s.bp, k);
  const VecX<Interval> D = domainBox(s.bp, k);
  Eigen::VectorXd q(6);
  q << 0.19121732226360477, 0.013180161703301718, -1.8143424349395652, -2.8973, 2.4476261457221202, 2.8945249212768687;
  REQUIRE(L.n == 6);
  const int o = L.n + L.nv;
  const int cz = o + s.u.payloadMass() + 3;
  std::mt19937 rng(61);
  for (const auto& [h, ratio] : {std::pair{1e-4, 1.001}, std::pair{2e-3, 1.002}}) {
    VecX<Interval> b = D;
    for (int i = 0; i < L.n; ++i) b(i) = Interval(std::max(D(i).lo(), q(i) - h), std::min(D(i).hi(), q(i) + h));
    b(cz) = Interval(D(cz).hi() - h, D(cz).hi());
    double best = 0.0;
    long checked = 0;
    for (unsigned mask = 0; mask < (1u << L.np); ++mask) {
      Eigen::VectorXd z(L.size());
      for (int i = 0; i < L.n; ++i) z(i) = b(i).mid();
      z.segment(L.n, L.nv).setZero();
      for (int i = 0; i < L.np; ++i) z(o + i) = (mask >> i) & 1u ? b(o + i).hi() : b(o + i).lo();
      if (!inDomain(s.bp, k, z)) continue;
      ++checked;
      best = std::max(best, dcSpeedAscent(s.bp, L, z, rng));
    }
    REQUIRE(checked > 0);
    // `enough` at the rel_tol above the maximum, as the branch-and-bound asks near the worst case
    const double up = upperOverBox(s.bp, k, b, true, nullptr, best * 1.001);
    INFO("half-width " << h << ": upper " << up << ", ascent " << best << ", ratio " << up / best);
    CHECK(best <= up);
    CHECK(up <= best * ratio);
  }
}

TEST_CASE("alpha_dC's bound over the speed ball holds on wide boxes and stays near the sampled maximum", "[bounds][soundness]") {
  long checked = 0;
  const double puma = dcWideBoxesHold("data/problems/puma560.yaml", 0.1, 12, 41, &checked);
  const double elbow = dcWideBoxesHold("data/problems/elbow3.yaml", 0.15, 12, 43, &checked);  // friction, a link mass
  dcWideBoxesHold("data/problems/panda.yaml", 0.02, 6, 47, &checked);  // friction, 6 joints
  INFO("upper / sampled maximum, geometric mean: PUMA " << puma << ", elbow3 " << elbow);
  CHECK(checked > 5000);
  CHECK(puma <= 1.4);  // 1.24 with the ball bound, 1.62 without
}

// The payload point's position (centre of mass c in its link's frame) at q, from the forward
// kinematics alone
Eigen::Vector3d payloadPoint(const RobotModel& m, const PayloadSite& site, const Eigen::VectorXd& q, const Eigen::Vector3d& c) {
  const ChainFrames<double> f = forwardKinematics<double>(m, q);
  const size_t b = static_cast<size_t>(site.body);
  return Eigen::Vector3d(f.p[b] + f.R[b] * (site.p + site.R * c));
}
// planar 2R with a point payload of 0..1 kg at the tool, 0.4 m beyond the elbow and 0.5 m beyond
// the shoulder: the payload caps' closed forms
std::string planar2rPayloadAtTool() {
  return writeProblem("cstab-test-2r-payload.yaml", "planar2r.urdf",
                      "base: base_link, tip: tool, task_space: [x, y]}\n"
                      "workspace: {polygon: [[0.3, 0.1], [0.7, 0.1], [0.7, 0.5], [0.3, 0.5]], max_joint_speed: 1.0}\n"
                      "uncertainty: {payload: {link: tool, mass: [0.0, 1.0], com: [0, 0, 0]}}\n");
}

TEST_CASE("the payload's acceleration gain bounds its point's velocity-product acceleration and meets a straight planar arm's",
          "[bounds][soundness]") {
  // alpha_dC's cap on C's quadratic part for a point-mass payload, m ||J|| kappa ||theta_dot||^2,
  // rests on ||a|| <= kappa ||theta_dot||^2 for the payload point's acceleration a at theta_ddot =
  // 0 (payloadAccelerationGain). Checked against a computed here from the forward kinematics
  // alone, as the second central difference of the point's position along theta + t u (where
  // theta_ddot = 0), at random configurations of the joint limits, unit speeds and centres of mass
  auto accel = [&](const RobotModel& m, const PayloadSite& site, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                   const Eigen::Vector3d& c) {
    const double h = 1e-3;
    return Eigen::Vector3d((payloadPoint(m, site, q + h * u, c) - 2.0 * payloadPoint(m, site, q, c) + payloadPoint(m, site, q - h * u, c)) / (h * h));
  };
  std::mt19937 rng(127);
  std::normal_distribution<double> g01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  // (elbow3's forearm mass is uncertain too: no cap there, checked below)
  CHECK_FALSE(std::isfinite(testing::payloadAccelerationGain(Setup("data/problems/elbow3.yaml").bp)));
  for (const char* file : {"data/problems/panda.yaml", "data/problems/puma560.yaml"}) {
    const Setup s(file);
    const PayloadSite site = layoutOf(s.bp, QuantityKind::AlphaDC).payload;
    REQUIRE(site.body >= 0);
    const double kappa = testing::payloadAccelerationGain(s.bp);
    REQUIRE(std::isfinite(kappa));
    const VecX<Interval> P = s.u.box();
    const int pm = s.u.payloadMass();
    double worst = 0.0;
    for (const Eigen::VectorXd& q : sampleLimits(s.m, 3000, 131)) {
      Eigen::VectorXd u(s.m.dof());
      for (int i = 0; i < u.size(); ++i) u(i) = g01(rng);
      u.normalize();
      Eigen::Vector3d c;
      for (int r = 0; r < 3; ++r) c(r) = P(pm + 1 + r).lo() + (P(pm + 1 + r).hi() - P(pm + 1 + r).lo()) * u01(rng);
      worst = std::max(worst, accel(s.m, site, q, u, c).norm());
    }
    INFO(file << ": kappa " << kappa << ", sampled largest ||a|| at unit speed " << worst);
    CHECK(worst <= kappa * (1.0 + 1e-6));
    CHECK(worst >= 0.3 * kappa);  // configuration-independent, but not vacuous: 0.46 (Panda), 0.49 (PUMA)
  }
  {  // planar 2R, the payload at the tool (0.4 m beyond the elbow, 0.5 m beyond the shoulder): at
     // theta_2 = 0 both centripetal terms point along the arm, ||a|| = u^T [[0.9, 0.4], [0.4, 0.4]] u
     // for u >= 0, and kappa is that matrix's lambda_max, attained at its Perron vector
    const Setup s(planar2rPayloadAtTool());
    const PayloadSite site = layoutOf(s.bp, QuantityKind::AlphaDC).payload;
    REQUIRE(site.body == 1);
    Eigen::Matrix2d Q;
    Q << 0.9, 0.4, 0.4, 0.4;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(Q);
    const double exact = es.eigenvalues()(1);
    const Eigen::VectorXd u = es.eigenvectors().col(1).cwiseAbs();
    const double kappa = testing::payloadAccelerationGain(s.bp);
    const double at = accel(s.m, site, Eigen::Vector2d(0.3, 0.0), u, Eigen::Vector3d::Zero()).norm();
    INFO("planar 2R: kappa " << kappa << ", closed form " << exact << ", ||a|| straight " << at);
    CHECK(kappa >= exact);
    CHECK(kappa == Approx(exact).epsilon(1e-12));
    CHECK(at <= kappa * (1.0 + 1e-6));
    CHECK(at == Approx(kappa).epsilon(1e-6));  // a kappa 1e-5 too small fails the check above
  }
  // and alpha_dC's enclosures with the cap hold on the Panda's wide boxes, where it binds
  long checked = 0;
  const double ratio = dcWideBoxesHold("data/problems/panda.yaml", 0.3, 6, 137, &checked);
  INFO("Panda, half-width 0.3: upper / sampled maximum, geometric mean " << ratio);
  CHECK(checked > 1000);
  CHECK(ratio <= 1.65);  // 1.47 with the payload's structure in the cross term and in a (2026-12-25, eleventh
                         // session), 1.73 with the cross term's alone; 1.81 with J's Gram matrix in the cap; 1.84 since theta_7 is dropped and the cap uses the box
                        // (2026-12-25); 2.05 with the configuration-free cap, 3.76 without
}

TEST_CASE("the payload's cap over a box bounds ||J|| and ||a|| at its points and is exact for a straight planar arm",
          "[bounds][soundness]") {
  // payloadCapOver: ||J||^2 <= j2 and ||a|| <= kappa ||theta_dot||^2 over a box, from the box's
  // distances of the payload point from each axis and J's Gram matrix. Checked against J and the point's Hessian
  // computed here by central differences of the forward kinematics alone, at random points of
  // random boxes, with the unit speeds that maximise ||a|| found by a projected gradient ascent
  struct Derivs {
    Eigen::MatrixXd J;                     // 3 x n
    std::vector<Eigen::Vector3d> H;        // n x n, row-major: d^2 p / dtheta_i dtheta_l
  };
  auto derivs = [&](const RobotModel& m, const PayloadSite& site, const Eigen::VectorXd& q, const Eigen::Vector3d& c) {
    const int n = m.dof();
    const double h = 1e-4, h2 = 1e-3;
    Derivs d{Eigen::MatrixXd(3, n), std::vector<Eigen::Vector3d>(static_cast<size_t>(n * n))};
    auto e = [&](int i, double t) { Eigen::VectorXd x = Eigen::VectorXd::Zero(n); x(i) = t; return x; };
    for (int i = 0; i < n; ++i) d.J.col(i) = (payloadPoint(m, site, q + e(i, h), c) - payloadPoint(m, site, q - e(i, h), c)) / (2.0 * h);
    for (int i = 0; i < n; ++i)
      for (int l = 0; l < n; ++l)
        d.H[static_cast<size_t>(i * n + l)] = (payloadPoint(m, site, q + e(i, h2) + e(l, h2), c) - payloadPoint(m, site, q + e(i, h2) - e(l, h2), c) -
                                               payloadPoint(m, site, q - e(i, h2) + e(l, h2), c) + payloadPoint(m, site, q - e(i, h2) - e(l, h2), c)) /
                                              (4.0 * h2 * h2);
    return d;
  };
  auto accelAt = [](const Derivs& d, const Eigen::VectorXd& u) {
    const Eigen::Index n = u.size();
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index l = 0; l < n; ++l) a += u(i) * u(l) * d.H[static_cast<size_t>(i * n + l)];
    return a;
  };
  std::mt19937 rng(149);
  std::normal_distribution<double> g01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto maxAccel = [&](const Derivs& d, int n) {  // sup ||a|| over unit u, from below
    double best = 0.0;
    for (int start = 0; start < 3; ++start) {
      Eigen::VectorXd u(n);
      for (int i = 0; i < n; ++i) u(i) = g01(rng);
      u.normalize();
      for (int it = 0; it < 60; ++it) {
        const Eigen::Vector3d a = accelAt(d, u);
        best = std::max(best, a.norm());
        Eigen::VectorXd grad(n);  // of ||a||^2 / 4
        for (int i = 0; i < n; ++i) {
          grad(i) = 0.0;
          for (int l = 0; l < n; ++l) grad(i) += a.dot(d.H[static_cast<size_t>(i * n + l)]) * u(l);
        }
        u = (u + 2.0 * grad).normalized();
      }
    }
    return best;
  };
  for (const char* file : {"data/problems/panda.yaml", "data/problems/puma560.yaml"}) {
    const Setup s(file);
    const VariableLayout L = layoutOf(s.bp, QuantityKind::AlphaDC);
    REQUIRE(L.payload.body >= 0);
    const VecX<Interval> D = domainBox(s.bp, QuantityKind::AlphaDC);
    const VecX<Interval> P = s.u.box();
    const int pm = s.u.payloadMass(), n = s.m.dof();
    const double global = testing::payloadAccelerationGain(s.bp);
    for (double half : {0.05, 0.3}) {
      double log_k = 0.0, log_j = 0.0;
      int boxes = 0, below_global = 0;
      for (const Eigen::VectorXd& q0 : sampleLimits(s.m, 40, 151)) {
        VecX<Interval> box = D;
        for (int i = 0; i < n; ++i) box(i) = Interval(std::max(D(i).lo(), q0(i) - half), std::min(D(i).hi(), q0(i) + half));
        const auto [j2, kappa] = testing::payloadCapOver(s.bp, box);
        REQUIRE(std::isfinite(j2));
        REQUIRE(std::isfinite(kappa));
        below_global += kappa < 0.9 * global;
        double jmax = 0.0, amax = 0.0;
        for (int t = 0; t < 12; ++t) {
          Eigen::VectorXd q(n);
          for (int i = 0; i < n; ++i) q(i) = box(i).lo() + (box(i).hi() - box(i).lo()) * u01(rng);
          Eigen::Vector3d c;
          for (int r = 0; r < 3; ++r) c(r) = P(pm + 1 + r).lo() + (P(pm + 1 + r).hi() - P(pm + 1 + r).lo()) * u01(rng);
          const Derivs d = derivs(s.m, L.payload, q, c);
          const double jn2 = std::pow(Eigen::JacobiSVD<Eigen::MatrixXd>(d.J).singularValues()(0), 2);
          const double an = maxAccel(d, n);
          INFO(file << ", half-width " << half << ", theta " << q.transpose() << ": ||J||^2 " << jn2 << " <= " << j2 << ", ||a|| "
                    << an << " <= " << kappa);
          CHECK(jn2 <= j2 * (1.0 + 1e-6));
          CHECK(an <= kappa * (1.0 + 1e-4));
          jmax = std::max(jmax, jn2);
          amax = std::max(amax, an);
        }
        log_j += std::log(j2 / jmax);
        log_k += std::log(kappa / amax);
        ++boxes;
      }
      const double rj = std::exp(log_j / boxes), rk = std::exp(log_k / boxes);
      INFO(file << ", half-width " << half << ": geometric means of j2 / sampled max " << rj << ", kappa / sampled max " << rk
                << "; " << below_global << " of " << boxes << " boxes below 0.9 of the configuration-free kappa " << global);
      if (half < 0.1) {  // measured: j2 1.26 and 1.09 (1.76 and 1.63 before the Gram bound), kappa 1.81 and
                         // 1.69 (Panda, PUMA); 40 and 32 boxes
        CHECK(below_global > boxes / 2);
        CHECK(rj <= 1.5);
        CHECK(rk <= 2.5);
      }
    }
  }
  {  // planar 2R, the payload at the tool: at theta_2 = 0 the arm is straight, J has rank one (so
     // ||J||_F = ||J||) and every Hessian term points along it, so on the point box both are exact:
     // j2 = 0.9^2 + 0.4^2 and kappa = lambda_max([[0.9, 0.4], [0.4, 0.4]])
    const Setup s(planar2rPayloadAtTool());
    VecX<Interval> box = domainBox(s.bp, QuantityKind::AlphaDC);
    box(0) = Interval(0.3);
    box(1) = Interval(0.0);
    const auto [j2, kappa] = testing::payloadCapOver(s.bp, box);
    Eigen::Matrix2d Q;
    Q << 0.9, 0.4, 0.4, 0.4;
    const double exact = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(Q).eigenvalues()(1);
    INFO("planar 2R straight: j2 " << j2 << ", kappa " << kappa << " against " << exact);
    CHECK(j2 >= 0.97);
    CHECK(j2 == Approx(0.97).epsilon(1e-12));
    CHECK(kappa >= exact);
    CHECK(kappa == Approx(exact).epsilon(1e-12));
    box(1) = Interval(1.0);  // bent: the elbow's distance from the shoulder axis, |0.5 + 0.4 e^(i 1)|
    const double d1 = std::sqrt(0.25 + 0.16 + 0.4 * std::cos(1.0));
    Q(0, 0) = d1;
    const auto [j2_bent, kappa_bent] = testing::payloadCapOver(s.bp, box);
    CHECK(kappa_bent == Approx(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(Q).eigenvalues()(1)).epsilon(1e-12));
    // and j2 is ||J||^2 = lambda_max(J^T J), J^T J = [[d1^2, r1 . r2], [r1 . r2, 0.16]] with r1 = 0.5 +
    // 0.4 e^i and r2 = 0.4 e^i (the Gram matrix's bound, payloadColumns), below ||J||_F^2 = d1^2 + 0.16
    Eigen::Matrix2d G;
    G << d1 * d1, 0.2 * std::cos(1.0) + 0.16, 0.2 * std::cos(1.0) + 0.16, 0.16;
    const double jexact = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(G).eigenvalues()(1);
    INFO("planar 2R bent: j2 " << j2_bent << " against " << jexact << ", ||J||_F^2 " << d1 * d1 + 0.16);
    CHECK(j2_bent >= jexact * (1.0 - 1e-12));
    CHECK(j2_bent == Approx(jexact).epsilon(1e-12));
    CHECK(jexact < 0.96 * (d1 * d1 + 0.16));  // 0.748 against 0.786: the check above tells the two apart
  }
}

TEST_CASE("the payload's cross form and gravity torques are alpha_dC's at points and hold them over wide boxes",
          "[bounds][soundness]") {
  // payloadCrossForm: P = -2 m sum_j a_j T_j from the triple products of the payload's Jacobian
  // columns and axes (payloadColumns), which the ball bound takes for the cross term 2 a . Q[u, u]
  // of ||a + Q[u, u]||^2. Q[u, u] is computed here from alpha_dC's own vector (the difference
  // bodies' bias forces): (v(u) + v(-u)) / 2 - v(0) is its part even in the speeds, which friction
  // (odd) does not enter. a is any vector: the form is linear in it.
  std::mt19937 rng(157);
  std::normal_distribution<double> g01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (const char* file : {"data/problems/panda.yaml", "data/problems/puma560.yaml"}) {
    const Setup s(file);
    const VariableLayout L = layoutOf(s.bp, QuantityKind::AlphaDC);
    REQUIRE(L.payload.body >= 0);
    const VecX<Interval> D = domainBox(s.bp, QuantityKind::AlphaDC);
    const int n = L.n, off = L.n + L.nv;
    auto quadAt = [&](Eigen::VectorXd z, const Eigen::VectorXd& u) {  // Q[u, u] at z's theta and pi
      z.segment(L.n, L.nv) = u;
      const Eigen::VectorXd vp = testing::dcVectorAt(s.bp, z);
      z.segment(L.n, L.nv) = -u;
      const Eigen::VectorXd vm = testing::dcVectorAt(s.bp, z);
      z.segment(L.n, L.nv).setZero();
      return Eigen::VectorXd(0.5 * (vp + vm) - testing::dcVectorAt(s.bp, z));
    };
    auto exactP = [&](const Eigen::VectorXd& z, const Eigen::VectorXd& a) {  // by polarization
      Eigen::MatrixXd P(n, n);
      for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k) {
          const Eigen::VectorXd ei = Eigen::VectorXd::Unit(n, i), ek = Eigen::VectorXd::Unit(n, k);
          P(i, k) = 2.0 * a.dot(quadAt(z, ei + ek) - quadAt(z, ei - ek)) / 4.0;
        }
      return P;
    };
    auto randomZ = [&](const VecX<Interval>& box) {
      Eigen::VectorXd z = Eigen::VectorXd::Zero(L.size());
      for (int i = 0; i < L.size(); ++i)
        if (i < L.n || i >= off) z(i) = box(i).lo() + (box(i).hi() - box(i).lo()) * u01(rng);
      return z;
    };
    // at points: the form is the exact one
    double worst = 0.0;
    for (int t = 0; t < 30; ++t) {
      Eigen::VectorXd z = randomZ(D);
      if (L.drop_last) z(n - 1) = 0.0;  // held at 0 in the enclosures: C does not depend on it
      VecX<Interval> box(L.size());
      for (int i = 0; i < L.size(); ++i) box(i) = i < L.n || i >= off ? Interval(z(i)) : D(i);
      Eigen::VectorXd a(n);
      VecX<Interval> ai(n);
      for (int j = 0; j < n; ++j) ai(j) = Interval(a(j) = 10.0 * g01(rng));
      const IMatrix P = testing::payloadCrossForm(s.bp, box, ai);
      REQUIRE(P.rows() == n);
      const Eigen::MatrixXd E = exactP(z, a);
      double scale = 0.0, diff = 0.0;
      for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k) {
          scale = std::max(scale, std::fabs(E(i, k)));
          diff = std::max({diff, std::fabs(P(i, k).mid() - E(i, k)), P(i, k).width()});
        }
      INFO(file << " theta " << z.head(n).transpose() << ": cross form off by " << diff << " of " << scale);
      CHECK(diff <= 1e-6 * std::max(scale, 1.0));  // the polarization's rounding; a form 1 % off fails it
      worst = std::max(worst, diff / std::max(scale, 1.0));
      // and gravity's part, v at rest (friction is 0 there), is payloadGravityOver's m J^T g
      const VecX<Interval> g = testing::payloadGravityOver(s.bp, box);
      REQUIRE(g.size() == n);
      z.segment(L.n, L.nv).setZero();
      const Eigen::VectorXd v0 = testing::dcVectorAt(s.bp, z);
      for (int j = 0; j < n; ++j) {
        INFO(file << " theta " << z.head(n).transpose() << ", joint " << j << ": gravity " << v0(j) << " against ["
                  << g(j).lo() << ", " << g(j).hi() << "]");
        CHECK(std::fabs(g(j).mid() - v0(j)) <= 1e-9 * (1.0 + v0.norm()));
        CHECK(g(j).width() <= 1e-9 * (1.0 + v0.norm()));
      }
    }
    INFO(file << ": largest relative difference at points " << worst);
    CHECK(worst > 0.0);  // computed: the two are independent
    // over boxes: every sampled u^T P u lies in the form's enclosure, and lambda_max's bound stays
    // near the sampled lambda_max
    for (double half : {0.05, 0.3}) {
      double log_r = 0.0;
      int boxes = 0;
      for (const Eigen::VectorXd& q0 : sampleLimits(s.m, 12, 163)) {
        VecX<Interval> box = D;
        for (int i = 0; i < n; ++i) box(i) = Interval(std::max(D(i).lo(), q0(i) - half), std::min(D(i).hi(), q0(i) + half));
        Eigen::VectorXd a(n);
        VecX<Interval> ai(n);
        for (int j = 0; j < n; ++j) ai(j) = Interval(a(j) = 10.0 * g01(rng));
        const IMatrix P = testing::payloadCrossForm(s.bp, box, ai);
        REQUIRE(P.rows() == n);
        const double bound = symmetricEigenvalueBounds(P).max_upper;
        REQUIRE(std::isfinite(bound));
        double lmax = -1e300;
        for (int t = 0; t < 10; ++t) {
          Eigen::VectorXd z = randomZ(box);
          if (L.drop_last) z(n - 1) = 0.0;
          Eigen::VectorXd u(n);
          for (int i = 0; i < n; ++i) u(i) = g01(rng);
          u.normalize();
          const double v = 2.0 * a.dot(quadAt(z, u));
          z.segment(L.n, L.nv).setZero();
          const Eigen::VectorXd v0 = testing::dcVectorAt(s.bp, z);
          const VecX<Interval> g = testing::payloadGravityOver(s.bp, box);
          REQUIRE(g.size() == n);
          for (int j = 0; j < n; ++j) {
            INFO(file << ", half-width " << half << ", theta " << z.head(n).transpose() << ", joint " << j << ": gravity " << v0(j)
                      << " against [" << g(j).lo() << ", " << g(j).hi() << "]");
            CHECK(v0(j) <= g(j).hi() + 1e-9 * (1.0 + std::fabs(v0(j))));
            CHECK(v0(j) >= g(j).lo() - 1e-9 * (1.0 + std::fabs(v0(j))));
          }
          Interval f(0.0);
          for (int i = 0; i < n; ++i)
            for (int k = 0; k < n; ++k) f += Interval(u(i)) * Interval(u(k)) * P(i, k);
          INFO(file << ", half-width " << half << ", theta " << z.head(n).transpose() << ": 2 a . Q[u, u] " << v << " in ["
                    << f.lo() << ", " << f.hi() << "]");
          CHECK(v <= f.hi() + 1e-7 * (1.0 + std::fabs(v)));
          CHECK(v >= f.lo() - 1e-7 * (1.0 + std::fabs(v)));
          const double l = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(exactP(z, a)).eigenvalues()(n - 1);
          CHECK(l <= bound + 1e-7 * (1.0 + std::fabs(l)));
          lmax = std::max(lmax, l);
        }
        if (lmax > 0.0) {
          log_r += std::log(bound / lmax);
          ++boxes;
        }
      }
      REQUIRE(boxes > 0);
      const double r = std::exp(log_r / boxes);
      INFO(file << ", half-width " << half << ": lambda_max's bound / sampled maximum, geometric mean " << r << " over " << boxes
                << " boxes");
      // measured (natural interval enclosures of the triples, random a): 3.68 and 8.03 on the Panda,
      // 2.59 and 3.59 on the PUMA at half-widths 0.05 and 0.3
      CHECK(r <= (half < 0.1 ? 4.5 : 10.0));
    }
  }
}

TEST_CASE("alpha_dC's bound on the payload's gravity and Coulomb torques holds sampled sums and closes on narrow boxes",
          "[bounds][soundness]") {
  // payloadGravityBound: sum_j (m |gJ_j| + mu_j)^2 <= bound over a box, gJ = J^T g in affine form on
  // pieces of it (the ball bound's ||a||^2 on every Coulomb branch, |Coulomb_j| <= mu_j). Checked
  // against alpha_dC's own vector at rest (dcVectorAt: the difference bodies' gravity torques,
  // friction 0), at random points of boxes of several widths with the payload's centre of mass
  // whole; and on narrow boxes, the bound against the largest sampled sum.
  std::mt19937 rng(173);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (const char* file : {"data/problems/panda.yaml", "data/problems/puma560.yaml"}) {
    const Setup s(file);
    const VariableLayout L = layoutOf(s.bp, QuantityKind::AlphaDC);
    REQUIRE(L.payload.body >= 0);
    const VecX<Interval> D = domainBox(s.bp, QuantityKind::AlphaDC);
    const int n = L.n, off = L.n + L.nv, mass = off + s.u.payloadMass();
    for (double half : {0.003, 0.05, 0.4}) {
      double log_r = 0.0, log_p = 0.0;  // bound / sampled maximum; 8 pieces' bound / one piece's
      int boxes = 0;
      for (const Eigen::VectorXd& q0 : sampleLimits(s.m, 10, 179)) {
        VecX<Interval> box = D;
        for (int i = 0; i < n; ++i) box(i) = Interval(std::max(D(i).lo(), q0(i) - half), std::min(D(i).hi(), q0(i) + half));
        VecX<Interval> mu(n);
        Eigen::VectorXd mud(n);
        for (int j = 0; j < n; ++j) mu(j) = Interval(mud(j) = 0.5 * u01(rng));
        // payloadGravityOver: payloadColumns' m J^T g met with the pieces' hull (the cap's 8 pieces)
        const VecX<Interval> gbox = testing::payloadGravityOver(s.bp, box);
        REQUIRE(gbox.size() == n);
        double one = 0.0;
        for (int pieces : {1, 8}) {
          const double bound = testing::payloadGravityBound(s.bp, box, mu, pieces);
          if (pieces == 1) one = bound;
          REQUIRE(std::isfinite(bound));
          double top = 0.0;
          for (int t = 0; t < 60; ++t) {
            Eigen::VectorXd z = Eigen::VectorXd::Zero(L.size());
            for (int i = 0; i < L.size(); ++i)
              if (i < L.n || i >= off) z(i) = box(i).lo() + (box(i).hi() - box(i).lo()) * (t % 4 == 0 ? std::round(u01(rng)) : u01(rng));
            if (L.drop_last) z(n - 1) = 0.0;  // held at 0 in the enclosures: gravity does not depend on it
            z(mass) = box(mass).hi();
            const Eigen::VectorXd v0 = testing::dcVectorAt(s.bp, z);
            double sum = 0.0;
            for (int j = 0; j < n; ++j) sum += (std::fabs(v0(j)) + mud(j)) * (std::fabs(v0(j)) + mud(j));
            INFO(file << ", half-width " << half << ", " << pieces << " pieces, theta " << z.head(n).transpose() << ": sum "
                      << sum << " against the bound " << bound);
            CHECK(sum <= bound * (1.0 + 1e-9));
            top = std::max(top, sum);
            for (int j = 0; j < n; ++j) {
              INFO("joint " << j << ": gravity " << v0(j) << " against [" << gbox(j).lo() << ", " << gbox(j).hi() << "]");
              CHECK(v0(j) <= gbox(j).hi() + 1e-9 * (1.0 + std::fabs(v0(j))));
              CHECK(v0(j) >= gbox(j).lo() - 1e-9 * (1.0 + std::fabs(v0(j))));
            }
          }
          if (pieces == 8) {
            log_r += std::log(bound / top);
            log_p += std::log(bound / one);
            ++boxes;
          }
        }
      }
      const double r = std::exp(log_r / boxes), rp = std::exp(log_p / boxes);
      INFO(file << ", half-width " << half << ": bound / sampled maximum, geometric mean " << r << "; 8 pieces / 1 piece " << rp
                << " (" << boxes << " boxes)");
      // measured (2026-12-25): the Panda 1.0017, 1.030, 2.53 and the PUMA 1.0020, 1.055, 1.23 at
      // half-widths 0.003, 0.05, 0.4 (60 samples: on the widest boxes the sampled maximum is low);
      // 8 pieces against one, 0.997, 0.937, 0.424 and 0.999, 0.974, 0.507
      CHECK(r <= (half < 0.01 ? 1.01 : half < 0.1 ? 1.1 : 3.5));
      CHECK(rp <= (half < 0.1 ? 1.0 : 0.7));
    }
  }
}

TEST_CASE("alpha_dC's W multipliers with theta_n dropped and the tip off the last axis: the enclosures hold",
          "[bounds][soundness]") {
  // The PUMA with its flange frame (the tip) moved off joint 6's axis: C-bar - C_pi still does not
  // depend on theta_6 (the last body is symmetric), so alpha_dC drops it, but W's constraints,
  // which its enclosures subtract with multipliers, do. Boxes around the worst case, theta_6 whole
  // (it is never split), against random points of their part in W x V x Pi.
  const std::string offtip_urdf = writeUrdfWithOrigin("puma560.urdf", "flange_joint", "<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>",
                                                      "<origin xyz=\"0.15 0 0.05\" rpy=\"0 0 0\"/>",
                                                      "cstab-test-puma-offtip.urdf");
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  std::ofstream(dir / "cstab-test-puma-offtip.yaml")
      << "robot: {urdf: " << offtip_urdf
      << ", base: base_link, tip: flange, task_space: [x, y, z, rx, ry, rz]}\n"
         "workspace: {polygon: [[0.35, -0.15], [0.65, -0.15], [0.65, 0.15], [0.35, 0.15]], height: [0.0, 0.1], "
         "max_joint_speed: 1.0}\n"
         "uncertainty: {payload: {link: link6, mass: [0.0, 1.0], com: [0, 0, [0.0, 0.05]]}}\n";
  const Setup s((dir / "cstab-test-puma-offtip.yaml").string());
  const QuantityKind k = QuantityKind::AlphaDC;
  const VariableLayout L = layoutOf(s.bp, k);
  REQUIRE(L.drop_last);
  REQUIRE(L.w_multipliers);
  // centres: the largest values among random points of the domain (configurations of W, speeds
  // on the sphere, parameters at vertices), deterministic unlike a time-limited search
  const VecX<Interval> D = domainBox(s.bp, k);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> g01(0.0, 1.0);
  std::vector<std::pair<double, Eigen::VectorXd>> pts;
  for (const Eigen::VectorXd& q : sampleW(s.w, 400, 17)) {
    Eigen::VectorXd z(L.size());
    z.head(L.n) = q;
    for (int i = L.n; i < L.n + L.nv; ++i) z(i) = g01(rng);
    z.segment(L.n, L.nv) *= 0.9999 / z.segment(L.n, L.nv).norm();
    for (int i = L.n + L.nv; i < L.size(); ++i) z(i) = u01(rng) < 0.5 ? D(i).lo() : D(i).hi();
    if (inDomain(s.bp, k, z)) pts.emplace_back(quantityAt(s.bp, k, z), z);
  }
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  REQUIRE(pts.size() >= 40);
  long checked = 0, above = 0;
  double worst = 0.0;
  for (int t = 0; t < 40; ++t) {
    const Eigen::VectorXd& zw = pts[t].second;
    const double w = std::pow(10.0, -1.0 - 2.0 * u01(rng));
    VecX<Interval> b = D;
    for (int i = 0; i < L.n + L.nv; ++i) {
      if (i == L.n - 1) continue;  // theta_6 whole
      const double lo = zw(i) - w * u01(rng);
      b(i) = Interval(std::max(D(i).lo(), lo), std::min(D(i).hi(), lo + w));
    }
    const double up = upperOverBox(s.bp, k, b);
    for (int j = 0; j < 3000; ++j) {
      // between the centre (speed on V's sphere) and a random point of the box, mostly near the
      // centre: few points of the box are in W, since theta_6 swings the tip
      const double f = std::pow(u01(rng), 3.0);
      Eigen::VectorXd z(L.size());
      for (int i = 0; i < L.size(); ++i) z(i) = zw(i) + f * (b(i).lo() + b(i).width() * u01(rng) - zw(i));
      for (int i = L.n + L.nv; i < L.size(); ++i) z(i) = u01(rng) < 0.5 ? b(i).lo() : b(i).hi();
      const double sn = z.segment(L.n, L.nv).norm();  // onto the speed ball, if still in the box
      if (sn > 1.0) z.segment(L.n, L.nv) /= sn;
      bool in_box = true;
      for (int i = L.n; i < L.n + L.nv; ++i) in_box = in_box && b(i).contains(z(i));
      if (!in_box || !inDomain(s.bp, k, z)) continue;
      ++checked;
      const double v = quantityAt(s.bp, k, z);
      worst = std::max(worst, v / up);
      above += v > up;
    }
  }
  INFO(checked << " points, largest value / upper " << worst);
  CHECK(checked > 20000);  // of 120 000
  CHECK(above == 0);
}

TEST_CASE("planar 2R, joint limits only: the brackets hold the closed forms", "[bounds][closed-form]") {
  // sigma_min(J) and sigma_max(M) depend on q2 only; over q2 in [0.05, 3.09] the worst
  // sigma_max(J^-1) is at q2 = 0.05 (det J = l1 l2 sin q2) and the largest lambda_max(M) at the
  // most stretched elbow q2 = 0.05 as well (M11 decreases in q2 on [0, pi]).
  const Setup s(writeProblem("cstab-test-2r-limits.yaml", "planar2r.urdf",
                             "base: base_link, tip: tool, task_space: [x, y]}\n"
                             "workspace: {joint_limits: [[-1.0, 1.0], [0.05, 3.09]]}\n"));
  CertifyOptions opt;
  opt.rel_tol = 1e-6;
  const double l1 = 0.5, l2 = 0.4, m2 = 1.5, c1 = 0.25, c2 = 0.2, m1 = 2.0;
  const double I1 = m1 * l1 * l1 / 12, I2 = m2 * l2 * l2 / 12;
  auto closedM = [&](double q2) {
    const double a = I1 + I2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * std::cos(q2));
    const double b = I2 + m2 * (c2 * c2 + l1 * c2 * std::cos(q2)), c = I2 + m2 * c2 * c2;
    return 0.5 * (a + c) + std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  };
  auto closedJI = [&](double q2) {
    const double a = l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(q2), b = l2 * l2 + l1 * l2 * std::cos(q2), c = l2 * l2;
    const double lmin = 0.5 * (a + c) - std::sqrt(0.25 * (a - c) * (a - c) + b * b);  // of J^T J
    return 1.0 / std::sqrt(lmin);
  };
  const QuantityResult rM = certifyQuantity(s.bp, QuantityKind::AlphaM, opt);
  INFO("alpha_M [" << rM.lower << ", " << rM.upper << "] closed form " << closedM(0.05));
  CHECK(rM.lower <= closedM(0.05) * (1 + 1e-12));
  CHECK(closedM(0.05) <= rM.upper);
  const QuantityResult rJ = certifyQuantity(s.bp, QuantityKind::AlphaJI, opt);
  INFO("alpha_JI [" << rJ.lower << ", " << rJ.upper << "] closed form " << closedJI(0.05));
  CHECK(rJ.lower <= closedJI(0.05) * (1 + 1e-12));
  CHECK(closedJI(0.05) <= rJ.upper);
  CHECK(rJ.rel_gap <= 1e-6);
  // Ipopt's local refinement, from an interior point, climbs to the same worst case (q2 = 0.05)
  for (QuantityKind k : {QuantityKind::AlphaM, QuantityKind::AlphaJI}) {
    Eigen::VectorXd z(2);
    z << 0.3, 1.5;
    double v = quantityAt(s.bp, k, z);
    const double closed = k == QuantityKind::AlphaM ? closedM(0.05) : closedJI(0.05);
    INFO(quantityKey(k) << " from " << v << ", closed form " << closed);
    REQUIRE(refineWitness(s.bp, k, z, v));
    INFO("refined to " << v << " at " << z.transpose());
    CHECK(s.w.contains(z));
    CHECK(v <= closed * (1 + 1e-12));
    CHECK(v == Approx(closed).epsilon(1e-6));  // an interior-point method stops ~1e-9 inside a bound
    CHECK(v == Approx(quantityAt(s.bp, k, z)).epsilon(1e-15));
  }
}

TEST_CASE("Ipopt's refinement keeps to the polygon and never beats a certified upper end", "[bounds][refine]") {
  // minnesota2: an L-shaped contact region (two convex pieces); every quantity, from each of
  // a few seeds of W
  const Setup s("data/problems/minnesota2.yaml");
  CertifyOptions opt;
  opt.rel_tol = 1e-6;
  int improved = 0;
  for (QuantityKind k : {QuantityKind::AlphaM, QuantityKind::AlphaJI, QuantityKind::AlphaJ, QuantityKind::BetaKin}) {
    const QuantityResult r = certifyQuantity(s.bp, k, opt);
    for (const Eigen::VectorXd& seed : s.w.seeds(6)) {
      Eigen::VectorXd z = seed;
      double v = quantityAt(s.bp, k, z);
      const double v0 = v;
      if (refineWitness(s.bp, k, z, v)) ++improved;
      INFO(r.key << " from " << v0 << " to " << v << " at " << z.transpose() << ", certified [" << r.lower << ", "
                 << r.upper << "]");
      CHECK(s.w.contains(z));
      CHECK(v >= v0);
      CHECK(v <= r.upper);
    }
  }
  CHECK(improved > 0);
}

TEST_CASE("the parameters enter M affinely: lambda_min(M_pi) is least at a vertex of Pi", "[bounds][vertex]") {
  // The vertex-by-vertex enclosure of alpha_M2 rests on this (lambda_min of an affine matrix is
  // concave); a centre of mass that varies makes the model non-affine, and the certifier must
  // not use vertices then.
  const Setup s("data/problems/elbow3.yaml");
  const VecX<Interval> P = s.u.box();
  CHECK(s.u.affineOver(P));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const std::vector<Eigen::VectorXd> thetas = sampleW(s.w, 200, 9);
  for (const Eigen::VectorXd& q : thetas) {
    double vmin = std::numeric_limits<double>::infinity();
    for (unsigned mask = 0; mask < (1u << P.size()); ++mask) {
      Eigen::VectorXd pi(P.size());
      for (int i = 0; i < P.size(); ++i) pi(i) = (mask >> i) & 1u ? P(i).hi() : P(i).lo();
      vmin = std::min(vmin, lambdaMinOf(s, q, pi));
    }
    for (int t = 0; t < 20; ++t) {
      Eigen::VectorXd pi(P.size());
      for (int i = 0; i < P.size(); ++i) pi(i) = P(i).lo() + (P(i).hi() - P(i).lo()) * u01(rng);
      CHECK(lambdaMinOf(s, q, pi) >= vmin - 1e-12);
    }
  }
  const Setup c(writeProblem("cstab-test-elbow3-com.yaml", "elbow3.urdf",
                             "base: base_link, tip: tool, task_space: [x, y, z]}\n"
                             "workspace: {polygon: [[0.30, -0.15], [0.50, -0.15], [0.50, 0.15], [0.30, 0.15]]}\n"
                             "uncertainty: {links: {forearm: {mass: [1.8, 2.4], com_offset: [[-0.02, 0.02], 0, 0]}}}\n"));
  CHECK_FALSE(c.u.affineOver(c.u.box()));
}

TEST_CASE("alpha_dC is convex in each mass: the norm of C-bar - C_pi is largest at one of its ends", "[bounds][vertex]") {
  // alpha_dC's enclosures take every mass (UncertainModel::isMass) vertex by vertex, centres of
  // mass varying or not. The premise, on random points: moving one mass inside its range never
  // gives more than the larger of its two ends.
  const std::string rest = "base: base_link, tip: tool, task_space: [x, y, z]}\nworkspace: {polygon: [[0.2, -0.3], [0.6, -0.3], "
                           "[0.6, 0.3], [0.2, 0.3]], height: [0.0, 0.4]}\n"
                           "uncertainty: {links: {upper_arm: {mass: [1.0, 3.0], com_offset: [[-0.05, 0.05], 0, 0]}, "
                           "forearm: {mass: [1.5, 2.5], inertia: {ixx: [0.01, 0.02], iyy: 0.02, izz: 0.01, ixy: 0, ixz: 0, iyz: 0}}}, "
                           "payload: {link: tool, mass: [0.0, 0.5], com: [[-0.02, 0.02], 0, [0.0, 0.05]]}}\n";
  const Setup s(writeProblem("cstab-test-dc-masses.yaml", "elbow3.urdf", rest));
  int masses = 0, checked = 0, above = 0;
  const VecX<Interval> D = domainBox(s.bp, QuantityKind::AlphaDC);
  const VariableLayout L = layoutOf(s.bp, QuantityKind::AlphaDC);
  std::mt19937 rng(29);
  for (int i = 0; i < L.np; ++i) {
    if (!s.u.isMass(i)) continue;
    ++masses;
    const int zi = L.n + L.nv + i;
    for (int t = 0; t < 200; ++t) {
      Eigen::VectorXd z(D.size());
      for (int j = 0; j < D.size(); ++j) z(j) = std::uniform_real_distribution<double>(D(j).lo(), D(j).hi())(rng);
      z.segment(L.n, L.nv) *= 1.0 / std::sqrt(static_cast<double>(L.nv));  // inside the speed ball
      z(zi) = D(zi).lo();
      const double lo = quantityAt(s.bp, QuantityKind::AlphaDC, z);
      z(zi) = D(zi).hi();
      const double hi = quantityAt(s.bp, QuantityKind::AlphaDC, z);
      for (double f : {0.1, 0.3, 0.5, 0.7, 0.9}) {
        z(zi) = D(zi).lo() + f * (D(zi).hi() - D(zi).lo());
        const double v = quantityAt(s.bp, QuantityKind::AlphaDC, z);
        ++checked;
        above += v > std::max(lo, hi) * (1.0 + 1e-12) + 1e-12;
      }
    }
  }
  CHECK_FALSE(s.u.isMass(L.np - 1));  // the payload's centre of mass is not a mass
  INFO(masses << " masses, " << checked << " interior points, " << above << " above both ends");
  CHECK(masses == 3);
  CHECK(above == 0);
}

TEST_CASE("a mass only makes M grow: lambda_min(M_pi) is least at the lightest masses", "[bounds][vertex]") {
  // alpha_M2's enclosure holds the masses of UncertainModel::growingMasses at their lower ends
  // (and drops the payload's centre of mass when its mass can be 0): this is the premise.
  const Setup puma("data/problems/puma560.yaml"), elbow("data/problems/elbow3.yaml");
  CHECK(puma.u.growingMasses() == std::vector<int>{puma.u.payloadMass()});
  CHECK(elbow.u.growingMasses().size() == 2);  // the forearm (inertia scaled with its mass) and the payload
  const Setup expl(writeProblem("cstab-test-elbow3-inertia.yaml", "elbow3.urdf",
                                "base: base_link, tip: tool, task_space: [x, y, z]}\n"
                                "workspace: {polygon: [[0.30, -0.15], [0.50, -0.15], [0.50, 0.15], [0.30, 0.15]]}\n"
                                "uncertainty: {links: {forearm: {mass: [1.0, 3.0], com_offset: [[-0.05, 0.05], 0, 0], "
                                "inertia: {ixx: [0.01, 0.02], iyy: 0.01, izz: 0.002, ixy: 0, ixz: 0, iyz: 0}}}}\n"));
  CHECK(expl.u.growingMasses().size() == 1);  // an explicit inertia: a point mass at the centre of mass
  // a thin rod's inertia, semidefinite and singular (no inertia about its axis), scaled with its
  // mass: it grows too (every principal minor >= 0; a leading-minor test refused it)
  std::string rod_path;
  {
    std::ifstream in(std::filesystem::current_path() / "data/robots/elbow3.urdf");
    std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string from = "ixx=\"0.002\" ixy=\"0.0002\" ixz=\"0\" iyy=\"0.015\"";
    const size_t at = urdf.find(from);
    REQUIRE(at != std::string::npos);
    urdf.replace(at, from.size(), "ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0.015\"");
    const std::string urdf_path = (std::filesystem::temp_directory_path() / "cstab-test-elbow3-rod.urdf").string();
    std::ofstream(urdf_path) << urdf;
    rod_path = (std::filesystem::temp_directory_path() / "cstab-test-elbow3-rod.yaml").string();
    std::ofstream(rod_path) << "robot: {urdf: " << urdf_path << ", base: base_link, tip: tool, task_space: [x, y, z]}\n"
                            << "workspace: {polygon: [[0.30, -0.15], [0.50, -0.15], [0.50, 0.15], [0.30, 0.15]]}\n"
                            << "uncertainty: {links: {forearm: {mass: [1.0, 3.0]}}}\n";
  }
  const Setup rod(rod_path);
  CHECK(rod.u.growingMasses().size() == 1);
  for (const Setup* s : {&puma, &elbow, &expl, &rod}) {
    const VecX<Interval> P = s->u.box();
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    long lighter = 0;
    for (const Eigen::VectorXd& q : sampleW(s->w, 300, 19)) {
      Eigen::VectorXd pi(P.size());
      for (int i = 0; i < P.size(); ++i) pi(i) = P(i).lo() + (P(i).hi() - P(i).lo()) * u01(rng);
      Eigen::VectorXd light = pi;
      for (int i : s->u.growingMasses()) light(i) = P(i).lo() + (pi(i) - P(i).lo()) * u01(rng);  // any smaller mass
      const double a = lambdaMinOf(*s, q, pi), b = lambdaMinOf(*s, q, light);
      CHECK(a >= b * (1.0 - 1e-12));
      lighter += b < a * (1.0 - 1e-9);
    }
    CHECK(lighter > 100);  // and a smaller mass does lower it somewhere (the check above can fail)
  }
}

// Quantity k over boxes of half-width h in the angles around `count` configurations of W
// (clipped to the joint limits) and, where param_h > 0, of param_h times each parameter's range
// around a random point of Pi (else all of Pi): every finite upper bound must hold `samples`
// random points of its box, half of them with the payload's mass at one end of the box (the
// lightest for alpha_M2, where its worst case lies; the heaviest for alpha_M1, where it tends to
// be largest; no such points without a payload); with within > 0 it must also be within that
// factor of the sampled maximum. Returns the number of boxes with a finite bound; `worst` gets
// the largest upper / sampled maximum.
static int boxesHold(const char* path, QuantityKind k, double h, int count, unsigned seed_w, unsigned seed, int samples,
                     double within, double param_h = 0.0, double* worst = nullptr, int* tried = nullptr) {
  const Setup s(path);
  const VecX<Interval> D = domainBox(s.bp, k);
  const VariableLayout L = layoutOf(s.bp, k);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int mass = s.u.payloadMass() >= 0 ? L.n + s.u.payloadMass() : -1;  // its index in z, or -1
  int finite = 0;
  if (worst) *worst = 0.0;
  const std::vector<Eigen::VectorXd> thetas = sampleW(s.w, count, seed_w);  // up to count (rejection sampling)
  if (tried) *tried = static_cast<int>(thetas.size());
  for (const Eigen::VectorXd& q : thetas) {
    VecX<Interval> b = D;
    for (int i = 0; i < L.n; ++i) b(i) = Interval(std::max(D(i).lo(), q(i) - h), std::min(D(i).hi(), q(i) + h));
    if (param_h > 0.0)
      for (int i = L.n; i < D.size(); ++i) {
        const double w = D(i).hi() - D(i).lo();  // not width(), which rounds up (a fixed parameter: 0)
        const double c = std::min(D(i).lo() + w * u01(rng), D(i).hi()), r = param_h * w;
        b(i) = Interval(std::max(D(i).lo(), c - r), std::min(D(i).hi(), c + r));
      }
    const double up = upperOverBox(s.bp, k, b);
    if (!std::isfinite(up)) continue;
    ++finite;
    double vmax = 0.0;
    for (int j = 0; j < samples; ++j) {
      Eigen::VectorXd z(D.size());
      for (int i = 0; i < D.size(); ++i) z(i) = b(i).lo() + (b(i).hi() - b(i).lo()) * u01(rng);
      if (mass >= 0 && j % 2 == 0) z(mass) = k == QuantityKind::AlphaM1 ? b(mass).hi() : b(mass).lo();
      vmax = std::max(vmax, quantityAt(s.bp, k, z));
    }
    INFO(path << " theta " << q.transpose() << ": upper " << up << ", sampled max " << vmax);
    CHECK(vmax <= up);
    if (within > 0.0) CHECK(up <= within * vmax);
    if (worst && vmax > 0.0) *worst = std::max(*worst, up / vmax);
  }
  return finite;
}

// boxesHold over `count` boxes (up to: rejection sampling in W): at least min_tried of them, a
// finite bound on at least finite_share of those, and none more than `within` times its sampled
// maximum.
static void checkBoxes(const char* path, QuantityKind k, double h, int count, unsigned seed_w, unsigned seed, int samples,
                double param_h, int min_tried, double finite_share, double within) {
  double worst = 0.0;
  int tried = 0;
  const int finite = boxesHold(path, k, h, count, seed_w, seed, samples, 0.0, param_h, &worst, &tried);
  INFO(path << " " << quantityKey(k) << ": " << finite << " of " << tried << " boxes finite; largest upper / sampled max "
            << worst);
  CHECK(tried >= min_tried);
  CHECK(finite >= finite_share * tried);
  CHECK(worst <= within);
}

TEST_CASE("alpha_M2 of the 6-joint arm: the deflated eigenvalue bound is finite on small boxes and holds", "[bounds][soundness]") {
  // The PUMA's M has eigenvalues from about 3 down to 4e-5 (the flange's inertia about its
  // axis): one absolute perturbation radius over M's trailing block never proves lambda_min > 0
  // on a box wider than about 1e-4 rad. Bounding it direction by direction (deflation) does at
  // 0.04 rad, and close to the value.
  CHECK(boxesHold("data/problems/puma560.yaml", QuantityKind::AlphaM2, 0.02, 12, 29, 23, 300, 1.01) == 12);
}

TEST_CASE("alpha_M2 of the 6-joint arm: the relative (congruence) bound proves lambda_min > 0 on wide boxes and holds",
          "[bounds][soundness]") {
  // On 0.4 rad boxes the PUMA's shoulder entries vary by far more than the wrist's eigenvalue
  // (4e-5), so neither Weyl's radius nor the deflation proves M_pi positive definite there (none
  // of these boxes had a finite bound before lambdaMinRelative). Measured against the diagonal
  // of its rows and columns (X M X^T, X the inverse Cholesky factor at the centre), the variation
  // is below 1 on most of them.
  const int finite = boxesHold("data/problems/puma560.yaml", QuantityKind::AlphaM2, 0.2, 24, 37, 31, 400, 0.0);
  INFO(finite << " of 24 boxes with a finite bound");
  CHECK(2 * finite >= 24);
}

TEST_CASE("alpha_M2 of the 6-joint arm: the scaled deflation is second order on 0.2 rad boxes and holds",
          "[bounds][soundness]") {
  // lambdaMinRelativeSecondOrder: X M X^T scaled so that the smallest direction keeps a gap to
  // the others, then deflated. The relative bound alone is first order (its excess is the
  // relative variation of every direction, tens of per cent on such boxes) and the unscaled
  // deflation fails where the shoulder's variation swamps the gap lambda_2 - lambda_1.
  double worst = 0.0;
  const int finite = boxesHold("data/problems/puma560.yaml", QuantityKind::AlphaM2, 0.1, 16, 47, 53, 300, 0.0, 0.0, &worst);
  INFO(finite << " of 16 boxes finite; largest upper / sampled max " << worst);
  CHECK(finite == 16);
  CHECK(worst <= 1.01);
}

TEST_CASE("alpha_M2 of the 6-joint arm: the relative bounds on M-bar's affine form stay near the value on wide boxes, and hold",
          "[bounds][soundness]") {
  // At the lightest payload (mass 0) M_pi is M-bar, whose affine form (thin slopes at the centre,
  // one remainder) varies less over a box than IDual's mean-value form (derivatives over the
  // whole box): on 0.5 rad boxes the relative bounds on the affine form keep lambda_min(M_pi)
  // near the centre's. Without them (4272855) the largest upper / sampled maximum here was 1.072,
  // with them 1.006.
  double worst = 0.0;
  const int finite = boxesHold("data/problems/puma560.yaml", QuantityKind::AlphaM2, 0.25, 16, 83, 89, 300, 0.0, 0.0, &worst);
  INFO(finite << " of 16 boxes finite; largest upper / sampled max " << worst);
  CHECK(finite >= 12);
  CHECK(worst <= 1.03);
}

TEST_CASE("alpha_M1 of the 6-joint arm: the centred solve holds and stays near the sampled maximum", "[bounds][soundness]") {
  // X(z) = X(c) + M_pi(z)^-1 K(z) with K = O(width) (m1Centred): the interval solve over the box
  // multiplies only K, so its overestimation is second order in the width. On these 0.025 rad
  // boxes (parameters: 2.5 % of their ranges) the largest upper / sampled maximum was 1.24
  // without the solve (norm bounds only) and 1.14 with it.
  double worst = 0.0;
  const int finite =
      boxesHold("data/problems/puma560.yaml", QuantityKind::AlphaM1, 0.0125, 16, 41, 43, 300, 0.0, 0.0125, &worst);
  INFO(finite << " of 16 boxes finite; largest upper / sampled max " << worst);
  CHECK(finite == 16);
  CHECK(worst <= 1.19);
}

TEST_CASE("alpha_M1 with a point-mass payload: Woodbury's form holds over wide payload ranges and stays near",
          "[bounds][soundness]") {
  // M_pi = M-bar + m J^T J, so X = -Y P(m) J with the mass only in the 3 x 3 P (payloadWoodbury),
  // and the mass's range costs one Loewner term (payloadMassTerm). The direct solve with M_pi
  // over the mass's range had bounds of hundreds of times the value at a single configuration.
  // Boxes of 0.01 rad in the angles and half of each parameter's range, half the samples at the
  // heaviest payload: the largest upper / sampled maximum was 13.7 before, 3.14 with it.
  {  // the form itself, in floating point, against the direct M_pi^-1 (M-bar - M_pi) of quantityAt
    const Setup s("data/problems/puma560.yaml");
    const VecX<Interval> D = domainBox(s.bp, QuantityKind::AlphaM1);
    const int n = s.bp.robot().dof();
    std::mt19937 rng(73);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    int compared = 0;
    for (const Eigen::VectorXd& q : sampleW(s.w, 200, 79)) {
      Eigen::VectorXd z(D.size());
      z.head(n) = q;
      for (int i = n; i < D.size(); ++i) z(i) = D(i).lo() + (D(i).hi() - D(i).lo()) * u01(rng);
      const double direct = quantityAt(s.bp, QuantityKind::AlphaM1, z), woodbury = alphaM1WoodburyAt(s.bp, z);
      INFO("theta " << q.transpose() << ", pi " << z.tail(D.size() - n).transpose());
      CHECK(woodbury == Approx(direct).epsilon(1e-8));
      compared += direct > 1.0;  // and not only where the payload is light
    }
    CHECK(compared > 50);
  }
  checkBoxes("data/problems/puma560.yaml", QuantityKind::AlphaM1, 0.005, 12, 59, 61, 400, 0.25, 10, 1.0, 4.0);
}

TEST_CASE("alpha_M1 with a point-mass payload: the square-root bounds hold on wide boxes and stay within 3x",
          "[bounds][soundness]") {
  // M_pi = M-bar + B B^T (B = m^1/2 J^T) with M-bar >= 0 gives ||X|| <= (alpha_M2 m ||J||^2)^1/2,
  // the square root of the ratio bound sigma_max(M-bar - M_pi) alpha_M2 (some 10^4 on such
  // boxes, where alpha_M2 is 1 / the flange's inertia about its axis), and with the payload on
  // the flange's axis alpha_M2 gives way to 1 / lambda_min of the Schur complement without
  // that axis (payloadSchurFactor). 0.2 rad boxes over the whole payload set: the largest upper /
  // sampled maximum was 2857 with the ratio, 34.9 with the first square-root bound alone, 18.4
  // with both, 9.21 since the bounds take lambda_min of M-bar (or of its complement) with the
  // factor 1/4 of the lemma below, and 4.84 since the complement's bound is the pencil's
  // (S-bar >= mu (I + b b^T / d^2), the lemma after it) instead of (1 + ||b||^2 / d^2) / lambda_min;
  // 3.22 since m ||J||^2 takes sigma_max(M_pi - M-bar)'s bound where J J^T's is larger, 2.28 since
  // also the bound from M_pi - M-bar's affine form.
  checkBoxes("data/problems/puma560.yaml", QuantityKind::AlphaM1, 0.1, 12, 67, 71, 400, 0.0, 10, 0.5, 3.0);
  // mass ranges half as wide, mostly above 0: M-bar's Schur form (with the quarter) holds for
  // every mass of the box; 32.7 without it, 4.67 with it, 3.31 with sigma_max(M_pi - M-bar),
  // 2.70 with its affine form
  checkBoxes("data/problems/puma560.yaml", QuantityKind::AlphaM1, 0.1, 12, 67, 71, 400, 0.25, 10, 0.5, 3.0);
}

TEST_CASE("alpha_M1's chord form in the payload's mass: its remainder's bound holds and is nearly attained",
          "[bounds][soundness]") {
  // P(m) = m (I + m G)^-1 is concave in m, so X(m) = (1 - t) X(m0) + t X(m1) - Y E(m) J with
  // E(m) = (m - m0)(m1 - m) G A(m0) A(m) A(m1) (payloadMassTerm's chord): the bound on ||Y E J||
  // over a box against X computed directly (base-frame CRBA, M_pi^-1 M-bar - I) at points of the
  // box, masses inside the range. The largest ratio is 0.62 on these boxes: a bound a quarter of
  // this one (h^2 / 16 for h^2 / 4) would fail.
  Setup s("data/problems/puma560.yaml");
  const int n = s.m.dof(), pm = s.u.payloadMass();
  const VecX<Interval> Pi = s.u.box();
  const VecX<Interval> lim = s.w.limitBox();
  std::mt19937 rng(907);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto xOf = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& pi) {
    const ChainFrames<double> F = forwardKinematics<double>(s.m, q);
    const Eigen::MatrixXd Mpi = massMatrix(s.m, F, s.u.bodies<double>(s.m, pi));
    return Eigen::MatrixXd(Mpi.ldlt().solve(massMatrix(s.m, F)) - Eigen::MatrixXd::Identity(n, n));
  };
  double worst = 0.0;
  for (int t = 0; t < 16; ++t) {
    VecX<Interval> box(n + Pi.size());
    for (int i = 0; i < n; ++i) {
      const double c = uni(lim(i).lo(), lim(i).hi());
      box(i) = Interval(c - 0.01, c + 0.01);
    }
    for (int i = 0; i < Pi.size(); ++i) box(n + i) = Pi(i);
    const double m0 = uni(0.0, 0.7), m1 = uni(m0 + 0.2, 1.0);
    box(n + pm) = Interval(m0, m1);
    const double z0 = uni(0.0, 0.045);
    box(n + pm + 3) = Interval(z0, z0 + 0.005);
    const double chord = testing::payloadChordBound(s.bp, box);
    REQUIRE(std::isfinite(chord));
    for (int r = 0; r < 30; ++r) {
      Eigen::VectorXd q(n), pi(Pi.size());
      for (int i = 0; i < n; ++i) q(i) = uni(box(i).lo(), box(i).hi());
      for (int i = 0; i < Pi.size(); ++i) pi(i) = uni(box(n + i).lo(), box(n + i).hi());
      pi(pm) = m0;
      const Eigen::MatrixXd X0 = xOf(q, pi);
      pi(pm) = m1;
      const Eigen::MatrixXd X1 = xOf(q, pi);
      for (double f : {0.25, 0.5, 0.75}) {
        pi(pm) = m0 + f * (m1 - m0);
        const Eigen::MatrixXd R = xOf(q, pi) - (1.0 - f) * X0 - f * X1;
        const double rn = Eigen::JacobiSVD<Eigen::MatrixXd>(R).singularValues()(0);
        INFO("box " << t << ", mass " << pi(pm) << " in [" << m0 << ", " << m1 << "]: " << rn << " > " << chord);
        CHECK(rn <= chord);
        worst = std::max(worst, rn / chord);
      }
    }
  }
  INFO("largest remainder / bound: " << worst);
  CHECK(worst >= 0.3);
}

TEST_CASE("alpha_M1's Schur factor: its pencil eigenvalue holds over the box and is proved close to the centre's",
          "[bounds][soundness]") {
  // payloadSchurFactor proves S-bar >= frac mu (I + b b^T / d^2) over a box, mu the centre's pencil
  // eigenvalue and frac the largest of 0.995, 0.95, 0.8, 0.4 that its relative bounds prove. Its
  // factor f = 1 / (4 frac mu) (the lightest mass 0: the quarter) must then be at most 1 / (4 mu(z))
  // at every point z of the box, mu(z) computed here from the base-frame CRBA; on boxes 0.004 rad
  // wide it must be within 1 % of the centre's (0.8 and 0.4 alone left it 25 % above).
  Setup s("data/problems/puma560.yaml");
  const int n = s.m.dof(), pm = s.u.payloadMass(), e = n - 1;  // the payload sits on the flange's axis
  const VecX<Interval> Pi = s.u.box();
  const VecX<Interval> lim = s.w.limitBox();
  std::mt19937 rng(911);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto muOf = [&](const Eigen::VectorXd& q) {
    const Eigen::MatrixXd M = massMatrix(s.m, forwardKinematics<double>(s.m, q));
    const Eigen::VectorXd b = M.col(e).head(e);
    const double d = M(e, e);
    const Eigen::MatrixXd S = M.topLeftCorner(e, e) - b * b.transpose() / d;
    const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(e, e) + b * b.transpose() / (d * d);
    return Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(S, P, Eigen::EigenvaluesOnly).eigenvalues()(0);
  };
  int finite = 0;
  for (double h : {0.002, 0.02, 0.2, 0.6}) {
    for (int t = 0; t < 8; ++t) {
      VecX<Interval> box(n + Pi.size());
      Eigen::VectorXd c(n);
      for (int i = 0; i < n; ++i) {
        c(i) = uni(lim(i).lo() + h, lim(i).hi() - h);
        box(i) = Interval(c(i) - h, c(i) + h);
      }
      for (int i = 0; i < Pi.size(); ++i) box(n + i) = Pi(i);
      REQUIRE(box(n + pm).lo() == 0.0);
      const double f = testing::payloadSchurFactor(s.bp, box);
      if (h < 0.1) REQUIRE(std::isfinite(f));
      if (!std::isfinite(f)) continue;
      ++finite;
      const double proved = 1.0 / (4.0 * f);
      for (int r = 0; r < 40; ++r) {
        Eigen::VectorXd q(n);
        for (int i = 0; i < n; ++i) q(i) = uni(box(i).lo(), box(i).hi());
        const double mu = muOf(q);
        INFO("h " << h << ", box " << t << ": mu " << mu << " < proved " << proved);
        CHECK(mu >= proved * (1.0 - 1e-9));
      }
      if (h < 0.01) {
        const double mu_c = muOf(c);
        INFO("h " << h << ", box " << t << ": proved " << proved << " against the centre's " << mu_c);
        CHECK(proved >= 0.99 * mu_c);
      }
    }
  }
  CHECK(finite >= 16);
}

TEST_CASE("alpha_M1's frozen-inertia bound: exact at points, holds over boxes, closes near the value on narrow ones",
          "[bounds][soundness]") {
  // frozenInertiaBound freezes M-bar at the box's centre (its variation over the angles a relative
  // perturbation eps, paid as kappa ||B||) and cuts the payload's mass and centre of mass into
  // cells of 3 x 3 forms (Woodbury, the Schur complement on the flange's axis). At a point it is
  // sigma_max(X) itself, which checks the algebra against quantityAt's direct M_pi^-1 (M-bar -
  // M_pi); over a box it must hold against dense samples (each box's payload swept on a grid at
  // random angles), and on boxes 0.001 rad wide over the whole payload set it must close within
  // 2 % of the sampled maximum (the square-root bounds gave such boxes 16.42 against some 12.7).
  // The Panda's M-bar varies faster against itself (eps about 0.004 on boxes 0.001 rad wide,
  // against the PUMA's 0.001 on its top boxes 0.0006-0.015 rad wide): it is checked for soundness
  // only, its narrow boxes closing to 4-12 % above the sampled maximum.
  for (const char* path : {"data/problems/puma560.yaml", "data/problems/panda.yaml"}) {
    const bool puma = std::string(path).find("puma") != std::string::npos;
    Setup s(path);
    const VariableLayout L = layoutOf(s.bp, QuantityKind::AlphaM1);
    REQUIRE(L.payload.body >= 0);
    const VecX<Interval> D = domainBox(s.bp, QuantityKind::AlphaM1);
    const int n = L.n, im = L.n + L.nv + s.u.payloadMass(), icz = im + 3;
    std::mt19937 rng(523);
    auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    auto mid = [](const VecX<Interval>& b) {
      Eigen::VectorXd c(b.size());
      for (Eigen::Index i = 0; i < b.size(); ++i) c(i) = b(i).mid();
      return c;
    };
    auto randomCentre = [&](double h) {
      Eigen::VectorXd c = mid(D);
      for (int i = 0; i < n; ++i) c(i) = uni(D(i).lo() + h, D(i).hi() - h);
      return c;
    };
    for (int t = 0; t < 12; ++t) {  // points: the bound is the value
      Eigen::VectorXd z = randomCentre(0.0);
      z(im) = uni(D(im).lo(), D(im).hi());
      z(icz) = uni(D(icz).lo(), D(icz).hi());
      VecX<Interval> pt(z.size());
      for (Eigen::Index i = 0; i < z.size(); ++i) pt(i) = Interval(z(i));
      const double f = testing::frozenInertiaBound(s.bp, pt, std::numeric_limits<double>::infinity(), 1), v = quantityAt(s.bp, QuantityKind::AlphaM1, z);
      INFO(path << ": point " << t << ", value " << v);
      CHECK(f >= v * (1.0 - 1e-12));
      CHECK(f <= v * (1.0 + 1e-6) + 1e-12);
    }
    for (double h : {0.004, 0.02}) {  // one payload: the angles' part alone, against the box's corners
      for (int t = 0; t < 6; ++t) {
        const Eigen::VectorXd c = randomCentre(h);
        VecX<Interval> box = D;
        for (int i = 0; i < n; ++i) box(i) = Interval(c(i) - h, c(i) + h);
        box(im) = Interval(uni(D(im).lo(), D(im).hi()));
        box(icz) = Interval(uni(D(icz).lo(), D(icz).hi()));
        Eigen::VectorXd z = mid(box);
        double smax = 0.0;
        for (unsigned corner = 0; corner < (1u << n); ++corner) {
          for (int i = 0; i < n; ++i) z(i) = (corner >> i) & 1u ? box(i).hi() : box(i).lo();
          smax = std::max(smax, quantityAt(s.bp, QuantityKind::AlphaM1, z));
        }
        const double f = testing::frozenInertiaBound(s.bp, box, std::numeric_limits<double>::infinity(), 1);
        INFO(path << ": one payload, h " << h << ", box " << t << ": bound " << f << ", largest at a corner " << smax);
        CHECK(f >= smax * (1.0 - 1e-9));
      }
    }
    int closed = 0;
    for (double h : {0.0005, 0.004, 0.02}) {
      for (int t = 0; t < 6; ++t) {
        const Eigen::VectorXd c = randomCentre(h);
        VecX<Interval> box = D;
        for (int i = 0; i < n; ++i) box(i) = Interval(c(i) - h, c(i) + h);
        if (t % 2) {  // a part of the payload set
          const double m0 = uni(D(im).lo(), D(im).hi()), cz0 = uni(D(icz).lo(), D(icz).hi());
          box(im) = Interval(m0, uni(m0, D(im).hi()));
          box(icz) = Interval(cz0, uni(cz0, D(icz).hi()));
        }
        double smax = 0.0;
        for (int r = 0; r < 24; ++r) {
          Eigen::VectorXd z = mid(box);
          for (int i = 0; i < n; ++i) z(i) = uni(box(i).lo(), box(i).hi());
          for (int a = 0; a <= 4; ++a)
            for (int b = 0; b <= 20; ++b) {
              z(im) = box(im).lo() + box(im).width() * (r % 2 ? a / 4.0 : uni(0.0, 1.0));
              z(icz) = box(icz).lo() + box(icz).width() * b / 20.0;
              smax = std::max(smax, quantityAt(s.bp, QuantityKind::AlphaM1, z));
            }
        }
        const double f = testing::frozenInertiaBound(s.bp, box, 1.01 * smax, 4096);
        INFO(path << ": h " << h << ", box " << t << ": bound " << f << ", sampled max " << smax);
        CHECK(f >= smax * (1.0 - 1e-9));
        if (puma && h < 0.001 && t % 2 == 0) {
          CHECK(f <= 1.02 * smax);
          ++closed;
        }
      }
    }
    CHECK(closed == (puma ? 3 : 0));
  }
}

// The square-root lemmas' random cases: A (n x n) = Q diag(ev) Q^T with Q orthogonal and
// eigenvalues ev over five decades, and B (n x 3) at a scale from 1e-3 to 1e3.
struct LemmaCase {
  Eigen::MatrixXd A, B;
  Eigen::VectorXd ev;
};
static LemmaCase randomLemmaCase(std::mt19937& rng, std::normal_distribution<double>& g, int n) {
  Eigen::MatrixXd Q = Eigen::MatrixXd::NullaryExpr(n, n, [&]() { return g(rng); });
  Q = Eigen::HouseholderQR<Eigen::MatrixXd>(Q).householderQ();
  LemmaCase c;
  c.ev.resize(n);
  for (int i = 0; i < n; ++i) c.ev(i) = std::pow(10.0, -5.0 + 5.0 * std::uniform_real_distribution<double>(0.0, 1.0)(rng));
  c.A = Q * c.ev.asDiagonal() * Q.transpose();
  const double scale = std::pow(10.0, -3.0 + 6.0 * std::uniform_real_distribution<double>(0.0, 1.0)(rng));
  c.B = scale * Eigen::MatrixXd::NullaryExpr(n, 3, [&]() { return g(rng); });
  return c;
}

TEST_CASE("the square-root bounds' lemma: ||(A + B B^T)^-1 B||^2 <= 1 / (4 lambda_min(A)), attained", "[bounds]") {
  // With W = A^-1/2 B, (A + B B^T)^-1 B = A^-1/2 W (I + W^T W)^-1, whose singular values are
  // s / (1 + s^2) <= 1/2 (payloadSchurFactor, alpha_M1's square-root bound). Random A with
  // eigenvalues over five decades, B of 3 columns at scales from 1e-3 to 1e3; then the case
  // that attains it: B = u along A's smallest eigenvector u with ||A^-1/2 B|| = 1.
  std::mt19937 rng(211);
  std::normal_distribution<double> g(0.0, 1.0);
  double worst = 0.0;
  for (int t = 0; t < 300; ++t) {
    const LemmaCase c = randomLemmaCase(rng, g, 6);
    const Eigen::MatrixXd Mp = c.A + c.B * c.B.transpose();
    const Eigen::MatrixXd X = Mp.ldlt().solve(c.B);
    const double s2 = Eigen::JacobiSVD<Eigen::MatrixXd>(X).singularValues()(0);
    const double r = s2 * s2 * 4.0 * c.ev.minCoeff();
    worst = std::max(worst, r);
  }
  INFO("largest ||(A + B B^T)^-1 B||^2 4 lambda_min(A): " << worst);
  CHECK(worst <= 1.0 + 1e-9);
  CHECK(worst >= 0.5);  // the random cases come near it (0.997 with this seed)
  // attained: A = diag(1e-4, 1, 2, 3), B = 1e-2 e_1 (s = 1)
  Eigen::MatrixXd A = Eigen::Vector4d(1e-4, 1.0, 2.0, 3.0).asDiagonal();
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(4, 1);
  B(0, 0) = 1e-2;
  const Eigen::MatrixXd X = (A + B * B.transpose()).ldlt().solve(B);
  CHECK(X.squaredNorm() * 4.0 * 1e-4 == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("the frozen-inertia perturbation: ||P^1/2 (X_r - X_f)|| <= ||P^1/2 L^-T|| eps / (2 (1 - eps)) ||B||",
          "[bounds]") {
  // frozenInertiaBound's kappa: with S_f = L L^T, S-bar = L (I + E) L^T (||E|| <= eps < 1),
  // S = S-bar + B B^T and X = S^-1 B B^T, X_f = (S_f + B B^T)^-1 B B^T, the difference is
  // -L^-T T^-1 E T0^-1 W B^T (W = L^-1 B, T0 = I + W W^T, T = T0 + E), at most ||L^-T|| ||E|| / (2 (1 -
  // eps)) ||B|| (||T0^-1 W|| <= 1/2), and P^1/2 (any P > 0) multiplies both sides. Random S_f with
  // eigenvalues over five decades (randomLemmaCase), E of norm eps in 1e-4..0.5, P = I + b b^T /
  // d^2 at random; the ratio of the two sides comes near 1 (0.49 with this seed), so a kappa
  // several times too small, or 0, fails here.
  std::mt19937 rng(613);
  std::normal_distribution<double> g(0.0, 1.0);
  double worst = 0.0;
  for (int t = 0; t < 400; ++t) {
    const int r = 5;
    const LemmaCase c = randomLemmaCase(rng, g, r);
    const Eigen::MatrixXd L = Eigen::LLT<Eigen::MatrixXd>(c.A).matrixL();
    Eigen::MatrixXd E = Eigen::MatrixXd::NullaryExpr(r, r, [&]() { return g(rng); });
    E = (E + E.transpose()).eval();
    const double eps = std::pow(10.0, -4.0 + 3.7 * std::uniform_real_distribution<double>(0.0, 1.0)(rng));
    E *= eps / Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(E).eigenvalues().cwiseAbs().maxCoeff();
    const Eigen::MatrixXd Sbar = L * (Eigen::MatrixXd::Identity(r, r) + E) * L.transpose();
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(r, [&]() { return g(rng); });
    const double d = std::exp(g(rng));
    const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(r, r) + b * b.transpose() / (d * d);
    const Eigen::MatrixXd P12 = Eigen::LLT<Eigen::MatrixXd>(P).matrixL().transpose();  // ||P^1/2 y|| = ||P12 y||
    const Eigen::MatrixXd BB = c.B * c.B.transpose();
    const Eigen::MatrixXd X = (Sbar + BB).ldlt().solve(BB), Xf = (c.A + BB).ldlt().solve(BB);
    const Eigen::MatrixXd Lit = L.transpose().triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(r, r));
    auto norm = [](const Eigen::MatrixXd& M) { return Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues()(0); };
    const double bound = norm(P12 * Lit) * eps / (2.0 * (1.0 - eps)) * norm(c.B);
    worst = std::max(worst, norm(P12 * (X - Xf)) / bound);
  }
  INFO("largest ||P^1/2 (X_r - X_f)|| / bound: " << worst);
  CHECK(worst <= 1.0 + 1e-6);
  CHECK(worst >= 0.3);
}

TEST_CASE("the Schur form's pencil: ||M^-1 B||^2 <= 1 / (4 mu) where S-bar >= mu (I + b b^T / d^2), B's row e zero",
          "[bounds]") {
  // payloadSchurFactor: with M-bar = [A b; b^T d] (axis e last) and B = [B_r; 0],
  // M^-1 B = [S^-1 B_r; -b^T S^-1 B_r / d] for M = M-bar + B B^T, S = S-bar + B_r B_r^T, so
  // ||M^-1 B||^2 = ||P^1/2 S^-1 B_r||^2 with P = I + b b^T / d^2, and S-bar >= mu P gives at most
  // 1 / (4 mu) (the lemma above in P^-1/2's coordinates); S >= mu_S P gives at most 1 / mu_S. mu
  // is proved as [A - mu I, b; b^T, d^2 / (d + mu)] > 0, whose complement is S-bar - mu P. Random
  // M-bar with eigenvalues over five decades (randomLemmaCase), axis e the last.
  std::mt19937 rng(307);
  std::normal_distribution<double> g(0.0, 1.0);
  double worst = 0.0, worst_full = 0.0, gain = 0.0;
  int apart = 0;
  for (int t = 0; t < 300; ++t) {
    const int n = 6, r = n - 1;
    LemmaCase c = randomLemmaCase(rng, g, n);
    const Eigen::MatrixXd& Mbar = c.A;
    Eigen::MatrixXd& B = c.B;
    B.row(n - 1).setZero();
    const Eigen::MatrixXd A = Mbar.topLeftCorner(r, r);
    const Eigen::VectorXd b = Mbar.col(n - 1).head(r);
    const double d = Mbar(n - 1, n - 1);
    const Eigen::MatrixXd Sbar = A - b * b.transpose() / d, Br = B.topRows(r);
    const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(r, r) + b * b.transpose() / (d * d);
    const double mu = Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(Sbar, P).eigenvalues()(0);
    const double muS = Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(Sbar + Br * Br.transpose(), P).eigenvalues()(0);
    const Eigen::MatrixXd X = (Mbar + B * B.transpose()).ldlt().solve(B);
    const double s = Eigen::JacobiSVD<Eigen::MatrixXd>(X).singularValues()(0);
    worst = std::max(worst, s * s * 4.0 * mu);
    worst_full = std::max(worst_full, s * s * muS);
    // never looser than the Cauchy-Schwarz factor (1 + ||b||^2 / d^2) / lambda_min(S-bar)
    const double ls = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Sbar).eigenvalues()(0);
    const double cs = (1.0 + b.squaredNorm() / (d * d)) / ls;
    CHECK(1.0 / mu <= cs * (1.0 + 1e-9));
    gain = std::max(gain, cs * mu);
    // the corner: [A - mu' I, b; b^T, d^2 / (d + mu')]'s complement is S-bar - mu' P
    const double m2 = 0.5 * mu;
    const Eigen::MatrixXd Cmp = A - m2 * Eigen::MatrixXd::Identity(r, r) - b * b.transpose() / (d * d / (d + m2));
    CHECK((Cmp - (Sbar - m2 * P)).norm() <= 1e-9 * (Sbar.norm() + m2 * P.norm()));
    // and the certifier's proof (payloadSchurFactor's step, on the point matrix M-bar, axis e
    // last): S-bar >= lam P just below mu and not just above, S-bar >= lam I likewise about
    // lambda_min(S-bar); a pencil proof that kept the corner d would pass above mu wherever
    // lambda_min(S-bar) > mu
    CHECK(testing::schurComplementAbove(Mbar, n - 1, 0.99 * mu, true));
    CHECK_FALSE(testing::schurComplementAbove(Mbar, n - 1, 1.01 * mu, true));
    CHECK(testing::schurComplementAbove(Mbar, n - 1, 0.99 * ls, false));
    CHECK_FALSE(testing::schurComplementAbove(Mbar, n - 1, 1.01 * ls, false));
    apart += ls > 1.02 * mu;
  }
  CHECK(apart > 100);  // cases where the two proofs differ
  INFO("largest ||M^-1 B||^2 4 mu: " << worst << ", with S's own pencil ||M^-1 B||^2 mu_S: " << worst_full
                                     << ", largest gain over the Cauchy-Schwarz factor " << gain);
  CHECK(worst <= 1.0 + 1e-9);
  CHECK(worst_full <= 1.0 + 1e-9);
  CHECK(worst >= 0.5);  // the random cases come near the bound
  CHECK(gain > 2.0);    // and the pencil is much tighter than the old factor on some of them
}

TEST_CASE("the global lambda_min bound holds at every configuration and is exact for parallel axes without mass",
          "[bounds][soundness]") {
  // theta_dot^T M theta_dot >= sum_b mu_b ||omega_b||^2 >= lambda_min(N) ||theta_dot||^2
  // (globalLambdaMin): all axes parallel is the worst case, so a planar arm whose links have no
  // mass and isotropic inertias has M = N and meets the bound exactly
  {
    const RobotModel m = loadUrdfChain("data/robots/panda.urdf", "panda_link1", "panda_link8");
    const double lg = globalLambdaMin(m);
    CHECK(lg > 0.0);
    double lmin = std::numeric_limits<double>::infinity();
    for (const Eigen::VectorXd& q : sampleLimits(m, 20000, 83)) {
      const Eigen::MatrixXd M = massMatrix(m, forwardKinematics<double>(m, q));
      lmin = std::min(lmin, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues()(0));
    }
    INFO("Panda: bound " << lg << ", sampled lambda_min " << lmin);
    CHECK(lg <= lmin);
    CHECK(lg >= 0.05 * lmin);  // loose, but not vacuous
  }
  {
    std::ifstream in(std::filesystem::current_path() / "data/robots/planar2r.urdf");
    std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto replace = [&](const std::string& from, const std::string& to) {
      const size_t at = urdf.find(from);
      REQUIRE(at != std::string::npos);
      urdf.replace(at, from.size(), to);
    };
    replace("<mass value=\"2.0\"/>", "<mass value=\"0\"/>");
    replace("<mass value=\"1.5\"/>", "<mass value=\"0\"/>");
    replace("ixx=\"0.0001\" ixy=\"0\" ixz=\"0\" iyy=\"0.041666666666666664\" iyz=\"0\" izz=\"0.041666666666666664\"",
            "ixx=\"0.04\" ixy=\"0\" ixz=\"0\" iyy=\"0.04\" iyz=\"0\" izz=\"0.04\"");
    replace("ixx=\"0.0001\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.02\"",
            "ixx=\"0.02\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.02\"");
    const std::string path = (std::filesystem::temp_directory_path() / "cstab-test-massless-2r.urdf").string();
    std::ofstream(path) << urdf;
    const RobotModel m = loadUrdfChain(path, "base_link", "tool");
    // M = [[0.06, 0.02], [0.02, 0.02]] at every theta: lambda_min = 0.04 - sqrt(0.0008)
    const double exact = 0.04 - std::sqrt(0.0008);
    const Eigen::MatrixXd M = massMatrix(m, forwardKinematics<double>(m, Eigen::Vector2d(0.3, -1.2)));
    CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues()(0) == Approx(exact).epsilon(1e-12));
    CHECK(globalLambdaMin(m) <= exact);
    CHECK(globalLambdaMin(m) == Approx(exact).epsilon(1e-9));
    // a negative mass takes kinetic energy away below what the inertias alone give: the bound
    // needs every body physical and gives none otherwise. The URDF loader refuses a negative
    // mass, so the model is changed by hand: link 2 of -0.1 kg at its centre, 0.2 m out
    RobotModel neg = m;
    int changed = 0;
    for (LinkPart& part : neg.joints[1].parts)
      if (part.link == "link2") {
        part.nominal.mass = -0.1;
        ++changed;
      }
    REQUIRE(changed == 1);
    const Eigen::MatrixXd Mn = massMatrix(neg, forwardKinematics<double>(neg, Eigen::Vector2d(0.3, -1.2)));
    CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Mn).eigenvalues()(0) < exact);
    CHECK(globalLambdaMin(neg) == 0.0);
  }
  {  // the PUMA's first link has the singular inertia diag(0, 0, 0.35): mu_1 = 0 makes N singular, no bound
    const RobotModel m = loadUrdfChain("data/robots/puma560.urdf", "base_link", "flange");
    CHECK(globalLambdaMin(m) == 0.0);
  }
}

// K(q) = sum_b J_w,b^T R_b I_b R_b^T J_w,b, the mass matrix of the bodies' central inertias alone,
// in floating point from forwardKinematics' axes and orientations and the lumped bodies'
// inertias (not from the enclosures' central inertias)
Eigen::MatrixXd rotationalMassMatrix(const RobotModel& m, const ChainFrames<double>& f) {
  const int n = m.dof();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  for (int b = 0; b < n; ++b) {
    Eigen::MatrixXd Jw = Eigen::MatrixXd::Zero(3, n);  // body b's angular-velocity Jacobian
    for (int i = 0; i <= b; ++i) Jw.col(i) = f.z[static_cast<size_t>(i)];
    const Eigen::Matrix3d& R = f.R[static_cast<size_t>(b)];
    K += Jw.transpose() * R * m.joints[static_cast<size_t>(b)].body.inertia * R.transpose() * Jw;
  }
  return K;
}

TEST_CASE("the chain's lambda_min floor holds at sampled configurations, meets a planar arm's closed form and the PUMA's value",
          "[bounds][soundness]") {
  // lambda_min(M) >= lambda_min(K) >= lambda_min(N), K the mass matrix of the central inertias
  // alone and N that of mu_b I (mu_b <= lambda_min of body b's), proved at every theta at once by
  // chainLambdaMinFloor. Checked against M, K and N at random configurations, K and N built here
  // from forwardKinematics' axes and orientations and the lumped bodies' inertias in floating
  // point (not from the enclosures' central inertias)
  struct Sampled {
    double N = std::numeric_limits<double>::infinity(), K = N, M = N;
  };
  auto sampled = [](const RobotModel& m, int count, unsigned seed) {
    const int n = m.dof();
    std::vector<double> mu;
    for (const ChainJoint& j : m.joints) mu.push_back(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(j.body.inertia).eigenvalues()(0));
    Sampled out;
    auto lmin = [](const Eigen::MatrixXd& A) { return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues()(0); };
    for (const Eigen::VectorXd& q : sampleLimits(m, count, seed)) {
      const ChainFrames<double> f = forwardKinematics<double>(m, q);
      const Eigen::MatrixXd K = rotationalMassMatrix(m, f);
      Eigen::MatrixXd N = Eigen::MatrixXd::Zero(n, n);
      for (int b = 0; b < n; ++b) {
        Eigen::MatrixXd Jw = Eigen::MatrixXd::Zero(3, n);  // body b's angular-velocity Jacobian
        for (int i = 0; i <= b; ++i) Jw.col(i) = f.z[static_cast<size_t>(i)];
        N += mu[static_cast<size_t>(b)] * Jw.transpose() * Jw;
      }
      out.N = std::min(out.N, lmin(N));
      out.K = std::min(out.K, lmin(K));
      out.M = std::min(out.M, lmin(massMatrix(m, f)));
    }
    return out;
  };
  auto floorOf = [](const Setup& s) {
    const VariableLayout L = layoutOf(s.bp, QuantityKind::AlphaM2);
    REQUIRE(L.rotational_inertias.size() == static_cast<size_t>(s.m.dof()));
    return chainLambdaMinFloor(s.m, L.rotational_inertias, L.nominal_inertias_psd);
  };
  {  // consecutive axes perpendicular: at least the least lambda_min(N), several times the global
     // bound (all axes parallel), and about half of lambda_min(M)
    const Setup s("data/problems/panda.yaml");
    const double f = floorOf(s), g = globalLambdaMin(s.m);
    const Sampled at = sampled(s.m, 20000, 101);
    INFO("Panda: floor " << f << ", global " << g << ", sampled lambda_min of N " << at.N << ", K " << at.K << ", M " << at.M);
    CHECK(f <= at.K);
    CHECK(f <= at.M);
    CHECK(f >= 0.98 * at.N);
    CHECK(f >= 3.0 * g);
    // the split's cap (chainLambdaMinFloor): within a few per cent of the sampled minimum of K,
    // where the greedy split alone stopped at about 0.6 of it
    CHECK(f >= 0.85 * at.K);
  }
  {  // the PUMA: the floor is lambda_min(M) itself (the flange's inertia about its axis), where
     // the global bound is 0 (link 1's singular inertia)
    const Setup s("data/problems/puma560.yaml");
    const double f = floorOf(s);
    const Sampled at = sampled(s.m, 4000, 103);
    INFO("PUMA: floor " << f << ", sampled lambda_min of N " << at.N << ", K " << at.K << ", M " << at.M);
    CHECK(f <= at.K);
    CHECK(f <= at.M);
    CHECK(f >= 0.999 * at.M);
    CHECK(globalLambdaMin(s.m) == 0.0);
    // without the flange's axis (payloadSchurFactor's): lambda_min of M's Schur complement
    const VariableLayout L = layoutOf(s.bp, QuantityKind::AlphaM1);
    const int e = s.m.dof() - 1;
    const double fs = chainLambdaMinFloor(s.m, L.rotational_inertias, L.nominal_inertias_psd, e);
    double ls = std::numeric_limits<double>::infinity();
    for (const Eigen::VectorXd& q : sampleLimits(s.m, 4000, 109)) {
      const Eigen::MatrixXd M = massMatrix(s.m, forwardKinematics<double>(s.m, q));
      const Eigen::MatrixXd S = M.topLeftCorner(e, e) - M.topRightCorner(e, 1) * M.bottomLeftCorner(1, e) / M(e, e);
      ls = std::min(ls, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S).eigenvalues()(0));
    }
    INFO("PUMA without the flange's axis: floor " << fs << ", sampled lambda_min of the Schur complement " << ls);
    CHECK(fs <= ls);
    CHECK(fs >= 0.8 * ls);
    CHECK(fs >= 10.0 * f);
  }
  {  // parallel axes: K is constant, [[I_1 + I_2, I_2], [I_2, I_2]] with I_b body b's inertia about
     // the axis (z)
    const Setup s("data/problems/planar2r.yaml");
    const double I1 = s.m.joints[0].body.inertia(2, 2), I2 = s.m.joints[1].body.inertia(2, 2);
    const double exact = 0.5 * ((I1 + 2.0 * I2) - std::sqrt(I1 * I1 + 4.0 * I2 * I2));
    const double f = floorOf(s);
    const Sampled at = sampled(s.m, 1000, 107);
    INFO("planar 2R: floor " << f << ", closed form " << exact << ", relative " << (exact - f) / exact << ", sampled M " << at.M);
    CHECK(f <= exact);
    CHECK(f == Approx(exact).epsilon(1e-7));
    CHECK(f <= at.M);
  }
}

TEST_CASE("the chain's pencil floor without the payload's axis holds at sampled configurations", "[bounds][soundness]") {
  // chainLambdaMinFloor with a corner d >= M-bar's d = M_ee at every theta proves K - mu diag(1, ..,
  // w, .., 1) >= 0 with w >= d / (d + mu) on axis e, hence S-bar >= mu (I + b b^T / d^2), which
  // alpha_M1's Schur form takes as 1 / (4 mu). Checked at random configurations of the joint
  // limits against both, with M-bar and K built here in floating point; on the Panda (a small
  // wrist inertia d) against the factor (1 + ||b||^2 / d^2) / lambda_min that it replaces
  auto lmin = [](const Eigen::MatrixXd& A) { return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues()(0); };
  for (const char* file : {"data/problems/panda.yaml", "data/problems/puma560.yaml"}) {
    const Setup s(file);
    const int n = s.m.dof(), e = n - 1;
    const VariableLayout L = layoutOf(s.bp, QuantityKind::AlphaM1);
    const VecX<Interval> lim = Workspace(s.m, WorkspaceSpec{}, "limits").limitBox();
    // the last axis's d is its body's inertia about it, the same at every theta
    Eigen::VectorXd q0(n);
    for (int i = 0; i < n; ++i) q0(i) = lim(i).mid();
    const double d = massMatrix(s.m, forwardKinematics<double>(s.m, q0))(e, e);
    const double mu = chainLambdaMinFloor(s.m, L.rotational_inertias, L.nominal_inertias_psd, e, d * (1.0 + 1e-12));
    const double plain = chainLambdaMinFloor(s.m, L.rotational_inertias, L.nominal_inertias_psd, e);
    REQUIRE(mu > 0.0);
    double pencil = std::numeric_limits<double>::infinity(), k_form = pencil, d_spread = 0.0;
    std::vector<double> gains;
    for (const Eigen::VectorXd& q : sampleLimits(s.m, 3000, 113)) {
      const ChainFrames<double> f = forwardKinematics<double>(s.m, q);
      const Eigen::MatrixXd M = massMatrix(s.m, f), K = rotationalMassMatrix(s.m, f);
      d_spread = std::max(d_spread, std::fabs(M(e, e) - d) / d);
      const Eigen::VectorXd b = M.col(e).head(e);
      const Eigen::MatrixXd S = M.topLeftCorner(e, e) - b * b.transpose() / M(e, e);
      const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(e, e) + b * b.transpose() / (M(e, e) * M(e, e));
      pencil = std::min(pencil, Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(S, P).eigenvalues()(0));
      Eigen::MatrixXd Kw = K;  // K - mu diag(1, .., w, .., 1), what the recursion proves, relative to mu
      Kw.diagonal().array() -= mu;
      Kw(e, e) += mu - mu * d / (d + mu);
      k_form = std::min(k_form, lmin(Kw) / mu);
      // the floor's factor against the one it replaces: (1 + ||b||^2 / d^2) / plain over 1 / mu
      gains.push_back((1.0 + b.squaredNorm() / (M(e, e) * M(e, e))) * mu / plain);
    }
    std::sort(gains.begin(), gains.end());
    const double gain = gains[gains.size() / 2];  // the median
    INFO(file << ": pencil floor " << mu << ", sampled pencil eigenvalue " << pencil << ", least lambda_min(K - mu W) / mu "
              << k_form << ", plain floor " << plain << ", median factor ratio " << gain << " (least " << gains.front() << ")" << ", d spread " << d_spread);
    CHECK(d_spread < 1e-9);
    CHECK(mu <= pencil);
    CHECK(k_form >= -1e-9);
    if (std::string(file) == "data/problems/panda.yaml") {
      CHECK(mu >= 0.5 * pencil);
      CHECK(gain >= 2.5);  // 3.5 (the least 1.09, where b is small)
    } else {
      CHECK(mu >= 0.8 * pencil);
    }
  }
  {  // parallel axes: K = [[I_1 + I_2, I_2], [I_2, I_2]] is constant and the recursion exact, so
     // the floor is the largest mu with K - mu diag(1, d / (d + mu)) >= 0, found here by bisection
     // in floating point (d M-bar's corner, with the point masses)
    const Setup s("data/problems/planar2r.yaml");
    const VariableLayout L = layoutOf(s.bp, QuantityKind::AlphaM1);
    const double I1 = s.m.joints[0].body.inertia(2, 2), I2 = s.m.joints[1].body.inertia(2, 2);
    const double d = massMatrix(s.m, forwardKinematics<double>(s.m, Eigen::VectorXd::Zero(2)))(1, 1);
    REQUIRE(d > I2);
    auto psd = [&](double mu) {
      Eigen::Matrix2d K;
      K << I1 + I2 - mu, I2, I2, I2 - mu * d / (d + mu);
      return K(1, 1) > 0.0 && K.determinant() >= 0.0;
    };
    double lo = 0.0, hi = I1 + I2;
    for (int it = 0; it < 200; ++it) (psd(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    const double mu = chainLambdaMinFloor(s.m, L.rotational_inertias, L.nominal_inertias_psd, 1, d);
    INFO("planar 2R: pencil floor " << mu << ", closed form " << lo << ", plain " << chainLambdaMinFloor(s.m, L.rotational_inertias, L.nominal_inertias_psd, 1));
    CHECK(mu <= lo);
    CHECK(mu == Approx(lo).epsilon(1e-7));
  }
}

TEST_CASE("the chain's floor on a box of angles holds at sampled configurations of the box and is tighter on narrow ones",
          "[bounds][soundness]") {
  // chainLambdaMinOnBox keeps a joint's anisotropy over a narrow range of its angle: checked
  // against lambda_min(K) sampled in each box (K built in floating point), and against the
  // floor over all angles, which it should beat on narrow boxes where K is well above it
  const Setup s("data/problems/panda.yaml");
  const int n = s.m.dof();
  const VariableLayout L = layoutOf(s.bp, QuantityKind::AlphaM2);
  REQUIRE(L.rotational_inertias.size() == static_cast<size_t>(n));
  const double global = chainLambdaMinFloor(s.m, L.rotational_inertias, L.nominal_inertias_psd);
  const VecX<Interval> lim = Workspace(s.m, WorkspaceSpec{}, "limits").limitBox();
  auto lmin = [](const Eigen::MatrixXd& A) { return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues()(0); };
  std::mt19937 rng(113);
  for (double h : {0.02, 0.1, 0.3, 0.7}) {
    int beats = 0, above = 0;
    double ratio_sum = 0.0;
    const int boxes = 8;
    for (int t = 0; t < boxes; ++t) {
      VecX<Interval> box(n);
      Eigen::VectorXd c(n);
      for (int i = 0; i < n; ++i) {
        c(i) = std::uniform_real_distribution<double>(lim(i).lo() + h, lim(i).hi() - h)(rng);
        box(i) = Interval(c(i) - h, c(i) + h);
      }
      const double at_centre = lmin(rotationalMassMatrix(s.m, forwardKinematics<double>(s.m, c)));
      const double f = chainLambdaMinOnBox(s.m, L.rotational_inertias, box, 0.0, at_centre, 30);
      double sampled = at_centre;
      for (int r = 0; r < 400; ++r) {
        Eigen::VectorXd q(n);
        for (int i = 0; i < n; ++i) q(i) = std::uniform_real_distribution<double>(box(i).lo(), box(i).hi())(rng);
        if (r < 2 * n) q(r / 2) = r % 2 ? box(r / 2).hi() : box(r / 2).lo();  // the ends of each range
        sampled = std::min(sampled, lmin(rotationalMassMatrix(s.m, forwardKinematics<double>(s.m, q))));
      }
      INFO("half-width " << h << ", box " << t << ": floor " << f << ", sampled lambda_min(K) " << sampled
                         << ", over all angles " << global);
      CHECK(f <= sampled);
      ratio_sum += f / sampled;
      beats += f > global;
      above += sampled > 1.2 * global;
    }
    INFO("half-width " << h << ": mean floor / sampled " << ratio_sum / boxes << ", " << beats << " of " << above
                       << " boxes well above the global floor beat it");
    if (h <= 0.1) {
      CHECK(ratio_sum / boxes >= 0.95);  // 0.925 and 0.897 without T's own turn (rho), 0.994 and 0.962 with it
      CHECK(beats >= above);
    }
  }
  // no bound forms without the chain's axes, nor with a target it cannot prove
  CHECK(chainLambdaMinOnBox(s.m, {}, lim, 0.0, 1.0, 10) == 0.0);
  CHECK(chainLambdaMinOnBox(s.m, L.rotational_inertias, lim, 0.0, 10.0, 0, 1.0) == 0.0);
}

TEST_CASE("alpha_M2 and alpha_M1 of the 7-joint arm are finite on boxes of any width, and hold", "[bounds][soundness]") {
  // globalLambdaMin bounds alpha_M2 on every box (the relative bounds need narrow ones on the
  // Panda: none of its 0.4 rad boxes had a finite bound before), and alpha_M1's square-root
  // bound takes it with a configuration-independent ||J|| (payloadJacobianNorm2)
  for (QuantityKind k : {QuantityKind::AlphaM2, QuantityKind::AlphaM1}) {
    int tried = 0;
    const int finite = boxesHold("data/problems/panda.yaml", k, 0.2, 8, 89, 97, 300, 0.0, 0.0, nullptr, &tried);
    INFO(quantityKey(k) << ": " << finite << " of " << tried << " boxes finite");
    CHECK(tried >= 6);
    CHECK(finite == tried);
  }
}

TEST_CASE("alpha_M2 of the 7-joint arm: M's rotational part bounds it near the value on boxes of 0.1 rad, and holds",
          "[bounds][soundness]") {
  // lambda_min(M) >= lambda_min(K), K the mass matrix of the central inertias alone: the
  // Panda's smallest eigenvalue is mostly the wrist's rotation, and K's enclosures hold on
  // boxes where M's relative bounds prove nothing and only globalLambdaMin (some 6 times below
  // the value) is left
  checkBoxes("data/problems/panda.yaml", QuantityKind::AlphaM2, 0.05, 12, 61, 67, 300, 0.0, 10, 1.0, 2.0);
}

TEST_CASE("the paper's grid under-estimates; the certified bracket contains every grid value", "[bounds][grid]") {
  const Setup s("data/problems/minnesota2.yaml");
  CertifyOptions opt;
  opt.rel_tol = 1e-6;
  const QuantityResult r = certifyQuantity(s.bp, QuantityKind::AlphaJI, opt);
  for (long N : {30L, 300L}) {
    const QuantityResult g = gridEstimate(s.bp, QuantityKind::AlphaJI, N);
    INFO("grid " << N << ": " << g.lower << " certified [" << r.lower << ", " << r.upper << "]");
    CHECK(g.lower <= r.upper);
    CHECK(g.status == "heuristic");
  }
  CHECK(r.rel_gap <= 1e-6);
  CHECK(gridEstimate(s.bp, QuantityKind::AlphaJI, 30).lower < 0.95 * r.lower);  // 30 x 30 misses by > 5 %
}

TEST_CASE("a deliberately broken enclosure is refused by the branch-and-bound's self-check", "[bounds][broken]") {
  // Every box's enclosure must hold the value at the box's centre; with every upper end 1 %
  // too small some box fails that and certification stops with a numerical failure instead
  // of printing a wrong certificate.
  for (QuantityKind k : {QuantityKind::AlphaM, QuantityKind::AlphaJI, QuantityKind::AlphaJ, QuantityKind::BetaKin,
                         QuantityKind::AlphaM2}) {
    const Setup s("data/problems/planar2r.yaml");
    CertifyOptions opt;
    opt.rel_tol = 1e-6;
    CHECK_NOTHROW(certifyQuantity(s.bp, k, opt));
    testing::setEnclosureShrink(0.01);
    CHECK_THROWS_AS(certifyQuantity(s.bp, k, opt), NumericalError);
    testing::setEnclosureShrink(0.0);
  }
}

TEST_CASE("two branch-and-bound workers: valid brackets, and a failed self-check still stops", "[bounds][threads]") {
  const Setup s("data/problems/elbow3.yaml");
  const std::vector<Eigen::VectorXd> thetas = sampleW(s.w, 20000, 13);
  for (QuantityKind k : {QuantityKind::AlphaM, QuantityKind::AlphaJI, QuantityKind::AlphaM2, QuantityKind::AlphaM1}) {
    CertifyOptions opt;
    opt.rel_tol = 1e-4;
    opt.time_limit = 3;
    const QuantityResult r1 = certifyQuantity(s.bp, k, opt);
    opt.threads = 2;
    const QuantityResult r2 = certifyQuantity(s.bp, k, opt);
    INFO(r1.key << " 1 worker [" << r1.lower << ", " << r1.upper << "] " << r1.status << "; 2 workers [" << r2.lower
                << ", " << r2.upper << "] " << r2.status);
    CHECK(r2.lower <= r1.upper);  // both are brackets of the same supremum
    CHECK(r1.lower <= r2.upper);
    CHECK(denseMax(s.bp, k, thetas, 13) <= r2.upper);
    CHECK(inDomain(s.bp, k, witnessZ(r2)));
    if (r1.status == "certified") CHECK(r2.status == "certified");
    if (r2.status == "certified") CHECK(r2.rel_gap <= 1e-4);
  }
  const Setup planar("data/problems/planar2r.yaml");
  CertifyOptions opt;
  opt.threads = 2;
  opt.rel_tol = 1e-6;
  testing::setEnclosureShrink(0.01);
  CHECK_THROWS_AS(certifyQuantity(planar.bp, QuantityKind::AlphaJI, opt), NumericalError);
  testing::setEnclosureShrink(0.0);
}

TEST_CASE("a singular configuration inside W makes alpha_JI unbounded, with a witness", "[bounds][unbounded]") {
  const Setup s(writeProblem("cstab-test-2r-singular.yaml", "planar2r.urdf",
                             "base: base_link, tip: tool, task_space: [x, y]}\n"
                             "workspace: {joint_limits: [[-0.5, 0.5], [-0.3, 0.4]]}\n"));  // q2 = 0 (stretched) inside
  CertifyOptions opt;
  opt.time_limit = 10;
  const QuantityResult r = certifyQuantity(s.bp, QuantityKind::AlphaJI, opt);
  CHECK(r.status == "unbounded");
  CHECK(s.w.contains(r.witness_theta));
}

TEST_CASE("a spatial arm whose contact region reaches the stretched-out arm: alpha_JI unbounded", "[bounds][unbounded]") {
  const Setup s("tests/data/elbow3-singular.yaml");
  CertifyOptions opt;
  opt.time_limit = 10;
  const QuantityResult r = certifyQuantity(s.bp, QuantityKind::AlphaJI, opt);
  CHECK(r.status == "unbounded");
  CHECK(s.w.contains(r.witness_theta));
  CHECK(quantityAt(s.bp, QuantityKind::AlphaJI, r.witness_theta) > 1e6);  // the witness is nearly singular
}

TEST_CASE("theta_1 is dropped from alpha_dC exactly when C does not depend on it", "[bounds][model]") {
  // The flag (an exact test on the first axis and gravity) against the model itself: C at two
  // values of theta_1, everything else equal.
  int dropped = 0, kept = 0;
  for (const char* path : {"data/problems/planar2r.yaml", "data/problems/minnesota2.yaml", "data/problems/elbow3.yaml",
                           "data/problems/puma560.yaml", "data/problems/panda.yaml"}) {
    const Setup s(path);
    const bool drop = layoutOf(s.bp, QuantityKind::AlphaDC).drop_first;
    (drop ? dropped : kept)++;
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double diff = 0.0, scale = 0.0;
    for (int t = 0; t < 20; ++t) {
      Eigen::VectorXd q(s.m.dof()), qd(s.m.dof());
      for (int i = 0; i < q.size(); ++i) {
        q(i) = u(rng);
        qd(i) = u(rng);
      }
      const Eigen::VectorXd c0 = biasForces(s.m, forwardKinematics<double>(s.m, q), qd, s.m.gravity);
      q(0) += 1.3;
      const Eigen::VectorXd c1 = biasForces(s.m, forwardKinematics<double>(s.m, q), qd, s.m.gravity);
      diff = std::max(diff, (c1 - c0).norm());
      scale = std::max(scale, c0.norm());
    }
    INFO(path << ": drop_first " << drop << ", |C(theta_1 + 1.3) - C(theta_1)| up to " << diff << " of " << scale);
    CHECK(drop == (diff <= 1e-12 * scale));
  }
  CHECK(dropped > 0);
  CHECK(kept > 0);
}

TEST_CASE("joints proved not to move the tip do not move it", "[bounds][model]") {
  // the exact test against forward kinematics: moving such a joint leaves the tip where it is;
  // moving any other joint moves it somewhere in the random configurations tried
  int fixed = 0;
  for (const char* path : {"data/problems/planar2r.yaml", "data/problems/elbow3.yaml", "data/problems/puma560.yaml",
                           "data/problems/panda.yaml"}) {
    const Setup s(path);
    const std::vector<bool> moves = jointsMovingTip(s.m);
    REQUIRE(static_cast<int>(moves.size()) == s.m.dof());
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int j = 0; j < s.m.dof(); ++j) {
      double shift = 0.0;
      for (int t = 0; t < 20; ++t) {
        Eigen::VectorXd q(s.m.dof());
        for (int i = 0; i < q.size(); ++i) q(i) = u(rng);
        const Eigen::Vector3d p0 = forwardKinematics<double>(s.m, q).p_tip;
        q(j) += 0.7;
        shift = std::max(shift, (forwardKinematics<double>(s.m, q).p_tip - p0).norm());
      }
      INFO(path << " joint " << j << " moves_tip " << moves[j] << ", largest tip shift " << shift);
      if (!moves[j]) {
        ++fixed;
        CHECK(shift <= 1e-12);
      } else {
        CHECK(shift > 1e-6);
      }
    }
  }
  CHECK(fixed >= 3);  // the PUMA's wrist
}

TEST_CASE("the certifier's M (local frames) and M1 agree with the KDL-checked model", "[bounds][model]") {
  // quantityAt computes M column by column in body frames; the model library's massMatrix
  // (checked against KDL in test_model) works in the base frame. They must agree.
  for (const char* path : {"data/problems/elbow3.yaml", "data/problems/puma560.yaml", "data/problems/panda.yaml"}) {
    const Setup s(path);
    std::mt19937 rng(3);
    const VecX<Interval> D = domainBox(s.bp, QuantityKind::AlphaM1);
    const VariableLayout L = layoutOf(s.bp, QuantityKind::AlphaM1);
    for (int t = 0; t < 50; ++t) {
      Eigen::VectorXd z(D.size());
      for (int i = 0; i < D.size(); ++i) z(i) = std::uniform_real_distribution<double>(D(i).lo(), D(i).hi())(rng);
      const Eigen::VectorXd q = z.head(L.n), pi = z.tail(L.np);
      const auto F = forwardKinematics<double>(s.m, q);
      const Eigen::MatrixXd Mbar = massMatrix(s.m, F);
      const Eigen::MatrixXd Mpi = massMatrix(s.m, F, s.u.bodies<double>(s.m, pi));
      const double lmax = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Mbar).eigenvalues().maxCoeff();
      const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Mpi).eigenvalues().minCoeff();
      const Eigen::MatrixXd X = Mpi.llt().solve(Mbar) - Eigen::MatrixXd::Identity(L.n, L.n);
      const double m1 = Eigen::JacobiSVD<Eigen::MatrixXd>(X).singularValues()(0);
      INFO(path << " at " << z.transpose());
      CHECK(quantityAt(s.bp, QuantityKind::AlphaM, q) == Approx(lmax).epsilon(1e-10));
      CHECK(quantityAt(s.bp, QuantityKind::AlphaM2, z) == Approx(1.0 / lmin).epsilon(1e-8));
      CHECK(quantityAt(s.bp, QuantityKind::AlphaM1, z) == Approx(m1).epsilon(1e-8));
    }
  }
}

TEST_CASE("C's coefficients (body and base frames) agree with the KDL-checked biasForces; their intervals and duals hold",
          "[bounds][model]") {
  // alpha_dC's enclosure takes C = sum_{a <= b} theta_dot_a theta_dot_b c_ab + g from
  // biasCoefficientsLocal and biasCoefficients (Christoffel sums through composite inertias)
  // and intersects them, so both are checked on their own against biasForces (the recursive
  // Newton-Euler algorithm in the base frame, checked against KDL in test_model): floating point,
  // interval enclosures over boxes against points inside, and dual derivatives against central
  // differences.
  for (const char* path : {"data/problems/planar2r.yaml", "data/problems/elbow3.yaml", "data/problems/puma560.yaml",
                           "data/problems/panda.yaml"}) {
    const Setup s(path);
    const int n = s.m.dof();
    const VecX<Interval> P = s.u.box();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
    auto quadratic = [&](const auto& C, const Eigen::VectorXd& qd, auto value) {  // sum qd_a qd_b c_ab + g
      Eigen::VectorXd v(n);
      for (int j = 0; j < n; ++j) v(j) = value(C.g(j));
      int k = 0;
      for (int a = 0; a < n; ++a)
        for (int b = a; b < n; ++b, ++k)
          for (int j = 0; j < n; ++j) v(j) += qd(a) * qd(b) * value(C.c[k](j));
      return v;
    };
    auto id = [](double x) { return x; };
    int outside = 0;
    double worst = 0.0, worst_d = 0.0;
    for (int t = 0; t < 30; ++t) {
      Eigen::VectorXd q(n), qd(n), pi(P.size());
      for (int i = 0; i < n; ++i) {
        q(i) = 3.0 * u(rng);
        qd(i) = u(rng);
      }
      for (int i = 0; i < P.size(); ++i) pi(i) = P(i).lo() + (P(i).hi() - P(i).lo()) * u01(rng);
      const std::vector<BodyParams<double>> B = s.u.bodies<double>(s.m, pi);
      const auto F = forwardKinematics<double>(s.m, q);
      const Eigen::VectorXd C = biasForces(s.m, F, qd, s.m.gravity, B);
      for (const Eigen::VectorXd& c : {quadratic(biasCoefficientsLocal<double>(s.m, q, s.m.gravity, B), qd, id),
                                       quadratic(biasCoefficients<double>(s.m, F, s.m.gravity, B), qd, id)})
        worst = std::max(worst, (c - C).norm() / (1.0 + C.norm()));
      // intervals over a box of half-width 0.05 in theta around q, the whole parameter box
      VecX<Interval> qb(n);
      for (int i = 0; i < n; ++i) qb(i) = Interval(q(i) - 0.05, q(i) + 0.05);
      const std::vector<BodyParams<Interval>> BI = s.u.bodies<Interval>(s.m, VecX<Interval>(P));
      const BiasCoefficients<Interval> encs[2] = {biasCoefficientsLocal<Interval>(s.m, qb, s.m.gravity, BI),
                                                  biasCoefficients<Interval>(s.m, forwardKinematics<Interval>(s.m, qb), s.m.gravity, BI)};
      for (int k = 0; k < 10; ++k) {
        Eigen::VectorXd qk(n), pk(P.size());
        for (int i = 0; i < n; ++i) qk(i) = q(i) + 0.05 * u(rng);
        for (int i = 0; i < P.size(); ++i) pk(i) = P(i).lo() + (P(i).hi() - P(i).lo()) * u01(rng);
        const std::vector<BodyParams<double>> Bk = s.u.bodies<double>(s.m, pk);
        const BiasCoefficients<double> ck = biasCoefficientsLocal<double>(s.m, qk, s.m.gravity, Bk);
        for (const BiasCoefficients<Interval>& e : encs)
          for (int j = 0; j < n; ++j) {
            outside += !e.g(j).contains(ck.g(j));
            for (size_t p = 0; p < ck.c.size(); ++p) outside += !e.c[p](j).contains(ck.c[p](j));
          }
      }
      // derivatives in theta at q (duals over the point) against central differences of C
      VecX<IDual> qD(n);
      for (int i = 0; i < n; ++i) qD(i) = IDual::variable(Interval(q(i)), i, n);
      std::vector<BodyParams<IDual>> BD;
      for (const BodyParams<double>& b : B) {
        BodyParams<IDual> d;
        d.m = IDual(b.m);
        for (int r = 0; r < 3; ++r) {
          d.h(r) = IDual(b.h(r));
          for (int c = 0; c < 3; ++c) d.I_O(r, c) = IDual(b.I_O(r, c));
        }
        BD.push_back(d);
      }
      const BiasCoefficients<IDual> dual = biasCoefficientsLocal<IDual>(s.m, qD, s.m.gravity, BD);
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd qp = q, qm = q;
        qp(j) += 1e-6;
        qm(j) -= 1e-6;
        const Eigen::VectorXd fd = (biasForces(s.m, forwardKinematics<double>(s.m, qp), qd, s.m.gravity, B) -
                                    biasForces(s.m, forwardKinematics<double>(s.m, qm), qd, s.m.gravity, B)) / 2e-6;
        const Eigen::VectorXd dj = quadratic(dual, qd, [j](const IDual& x) { return x.deriv(j).mid(); });
        worst_d = std::max(worst_d, (dj - fd).norm() / (1.0 + fd.norm()));
      }
    }
    INFO(path << ": relative difference " << worst << ", derivatives " << worst_d << ", points outside " << outside);
    CHECK(worst < 1e-12);
    CHECK(worst_d < 1e-6);
    CHECK(outside == 0);
  }
}

TEST_CASE("the certifier's J^T J and tip position (a body frame) agree with the KDL-checked base-frame kinematics", "[bounds][model]") {
  // alpha_J and alpha_JI take J^T J with J's rows in a middle body's frame where the task rows
  // allow it (each block [v; w] whole or absent); the model library's geometricJacobian
  // (checked against KDL in test_model) works in the base frame. G and its derivatives must
  // agree with it, and so must the quantities.
  for (const char* path : {"data/problems/planar2r.yaml", "data/problems/elbow3.yaml", "data/problems/puma560.yaml",
                           "data/problems/panda.yaml"}) {
    const Setup s(path);
    std::mt19937 rng(5);
    const VecX<Interval> D = domainBox(s.bp, QuantityKind::AlphaJ);
    for (int t = 0; t < 50; ++t) {
      Eigen::VectorXd q(D.size());
      for (int i = 0; i < D.size(); ++i) q(i) = std::uniform_real_distribution<double>(D(i).lo(), D(i).hi())(rng);
      const Eigen::MatrixXd J = taskJacobian(s.m, forwardKinematics<double>(s.m, q));
      const Eigen::MatrixXd JtJ = J.transpose() * J;
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
      INFO(path << " at " << q.transpose());
      CHECK(quantityAt(s.bp, QuantityKind::AlphaJ, q) == Approx(svd.singularValues()(0)).epsilon(1e-10));
      const auto F = forwardKinematics<double>(s.m, q);  // beta_Kin: the tip's position, in a body frame too
      double x2 = 0.0;
      for (int row : s.m.task_rows)
        if (row < 3) x2 += F.p_tip(row) * F.p_tip(row);
      CHECK(quantityAt(s.bp, QuantityKind::BetaKin, q) == Approx(std::sqrt(x2)).epsilon(1e-12));
      CHECK(quantityAt(s.bp, QuantityKind::AlphaJI, q) ==
            Approx(1.0 / svd.singularValues()(svd.singularValues().size() - 1)).epsilon(1e-7));
      Eigen::MatrixXd G;
      std::vector<Eigen::MatrixXd> dG;
      REQUIRE(gMatrixAndDerivatives(s.bp, QuantityKind::AlphaJ, q, G, dG));
      CHECK((G - JtJ).norm() <= 1e-12 * JtJ.norm());
      const VariableLayout L = layoutOf(s.bp, QuantityKind::AlphaJ);
      for (int i = 0; i < L.n; ++i) {  // central differences of the base-frame J^T J
        if ((L.drop_first && i == 0) || (L.drop_last && i == L.n - 1)) continue;
        const double h = 1e-6;
        Eigen::VectorXd a = q, b = q;
        a(i) += h;
        b(i) -= h;
        const Eigen::MatrixXd Ja = taskJacobian(s.m, forwardKinematics<double>(s.m, a));
        const Eigen::MatrixXd Jb = taskJacobian(s.m, forwardKinematics<double>(s.m, b));
        const Eigen::MatrixXd fd = (Ja.transpose() * Ja - Jb.transpose() * Jb) / (2.0 * h);
        CHECK((dG[i] - fd).norm() <= 1e-6 * (1.0 + fd.norm()));
      }
    }
  }
}

TEST_CASE("beta_Kin's bound from W alone: the polygon's farthest vertex and the height range", "[bounds][soundness]") {
  // Every configuration of W has its task position in the polygon (and height range), so
  // ||x||^2 is at most the largest vertex norm plus the larger height squared: the enclosures
  // take that bound. It must hold on dense samples of W, be attained on the bundled problems
  // (their farthest corner is reachable: the brackets close in one box), and be absent where
  // W leaves a translational row free.
  for (const char* path : {"data/problems/planar2r.yaml", "data/problems/elbow3.yaml", "data/problems/puma560.yaml",
                           "data/problems/panda.yaml"}) {
    const Setup s(path);
    const VariableLayout L = layoutOf(s.bp, QuantityKind::BetaKin);
    INFO(path);
    REQUIRE(std::isfinite(L.x_norm2_over_w));
    double vmax = 0.0;
    for (const Eigen::VectorXd& q : sampleW(s.w, 20000, 41)) vmax = std::max(vmax, quantityAt(s.bp, QuantityKind::BetaKin, q));
    CHECK(vmax * vmax <= L.x_norm2_over_w);
    CHECK(vmax * vmax >= 0.9 * L.x_norm2_over_w);  // and not a loose bound
  }
  const Setup free(writeProblem("cstab-test-elbow3-noheight.yaml", "elbow3.urdf",
                                "base: base_link, tip: tool, task_space: [x, y, z]}\n"
                                "workspace: {polygon: [[0.30, -0.15], [0.50, -0.15], [0.50, 0.15], [0.30, 0.15]]}\n"));
  CHECK_FALSE(std::isfinite(layoutOf(free.bp, QuantityKind::BetaKin).x_norm2_over_w));  // z is free in W
}

TEST_CASE("theta_1 slices keep every configuration of W and an inside slice is inside", "[bounds][domain]") {
  // classifyOverFirst replaces splitting theta_1 in the heap for quantities that do not depend
  // on it: the slices it drops must hold no configuration of W, and a box it calls inside must
  // have one theta_1 (the first candidate) that puts every point of the other angles in W
  int classes[3] = {0, 0, 0};
  for (const char* path : {"data/problems/minnesota2.yaml", "data/problems/elbow3.yaml"}) {
    const Setup s(path);
    const QuantityKind k = QuantityKind::AlphaM2;
    const VariableLayout L = layoutOf(s.bp, k);
    REQUIRE(L.drop_first);
    const VecX<Interval> D = domainBox(s.bp, k);
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int t = 0; t < 400; ++t) {
      VecX<Interval> box = D;
      for (int i = 0; i < L.n; ++i) {  // theta_1: a random range; the others: narrow, at random
        const double w = i == 0 ? D(i).width() * u01(rng) : D(i).width() * 0.1 * u01(rng);
        const double lo = D(i).lo() + (D(i).width() - w) * u01(rng);
        box(i) = Interval(lo, lo + w);
      }
      VecX<Interval> out = box;
      std::vector<Interval> slices;
      std::vector<double> theta1;
      BoxClass c = classifyOverFirst(s.bp, L, out, slices, theta1, jointsMovingTip(s.m));
      if (t % 2 == 1 && c != BoxClass::Outside) {
        // a half of that box (in theta_1, then in theta_2), starting from its slices, as the
        // branch-and-bound hands them on
        box = out;
        box(0) = Interval(out(0).lo(), out(0).mid());
        box(1) = Interval(out(1).mid(), out(1).hi());
        out = box;
        c = classifyOverFirst(s.bp, L, out, slices, theta1, jointsMovingTip(s.m));
      }
      ++classes[static_cast<int>(c)];
      INFO(path << " box " << t << " class " << static_cast<int>(c) << ", " << slices.size() << " slices");
      for (const Interval& sl : slices) CHECK((sl.lo() >= out(0).lo() && sl.hi() <= out(0).hi()));
      for (int j = 0; j < 2000; ++j) {
        Eigen::VectorXd q(L.n);
        for (int i = 0; i < L.n; ++i) q(i) = box(i).lo() + box(i).width() * u01(rng);
        if (s.w.contains(q)) {
          CHECK(c != BoxClass::Outside);
          bool held = false;
          for (const Interval& sl : slices) held = held || sl.contains(q(0));
          CHECK(held);
        }
        if (c == BoxClass::Inside) {
          q(0) = theta1.front();
          CHECK(s.w.contains(q));
        }
      }
    }
  }
  // the boxes tried reach all three classes
  CHECK(classes[static_cast<int>(BoxClass::Inside)] > 10);
  CHECK(classes[static_cast<int>(BoxClass::Outside)] > 10);
  CHECK(classes[static_cast<int>(BoxClass::Boundary)] > 10);
}

// The largest of change(q0, q1, theta_dot, bodies) over 200 random configurations q0, speeds in
// [-1, 1] and parameters of s's uncertainty set, q1 being q0 with theta_n moved to a random
// angle: how much a quantity varies with the last joint (change: its relative size).
template <class Change> double largestChangeWithLast(const Setup& s, unsigned seed, Change change) {
  const VecX<Interval> P = s.u.box();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const VecX<Interval> lim = s.w.limitBox();
  const Eigen::Index n = lim.size();
  double worst = 0.0;
  for (int t = 0; t < 200; ++t) {
    Eigen::VectorXd q(n), qd(n), pi(P.size());
    for (Eigen::Index i = 0; i < n; ++i) {
      q(i) = lim(i).lo() + (lim(i).hi() - lim(i).lo()) * u01(rng);
      qd(i) = 2.0 * u01(rng) - 1.0;
    }
    for (Eigen::Index i = 0; i < P.size(); ++i) pi(i) = P(i).lo() + (P(i).hi() - P(i).lo()) * u01(rng);
    Eigen::VectorXd q1 = q;
    q1(n - 1) = lim(n - 1).lo() + (lim(n - 1).hi() - lim(n - 1).lo()) * u01(rng);
    worst = std::max(worst, change(q, q1, qd, s.u.bodies<double>(s.m, pi)));
  }
  return worst;
}

TEST_CASE("an axisymmetric last body: M, M_pi and C_pi do not depend on theta_n, and the check says so only where it holds",
          "[bounds][invariance]") {
  // alpha_M, alpha_M1, alpha_M2 and alpha_dC drop theta_n (VariableLayout::drop_last) where
  // UncertainModel::bodySymmetricAboutAxis proves the last body symmetric about its axis for every
  // pi: the PUMA's flange, whose payload sits on the axis. The invariance is checked here on
  // random configurations and parameters, independently of the check.
  auto variesWithLast = [](const Setup& s, unsigned seed) {  // max relative change of M_pi, C_pi as theta_n moves
    return largestChangeWithLast(s, seed, [&](const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, const Eigen::VectorXd& qd,
                                              const std::vector<BodyParams<double>>& bodies) {
      const auto F0 = forwardKinematics<double>(s.m, q0), F1 = forwardKinematics<double>(s.m, q1);
      const Eigen::MatrixXd M0 = massMatrix(s.m, F0, bodies), M1 = massMatrix(s.m, F1, bodies);
      const Eigen::VectorXd C0 = biasForces(s.m, F0, qd, s.m.gravity, bodies);  // alpha_dC drops theta_n too
      const Eigen::VectorXd C1 = biasForces(s.m, F1, qd, s.m.gravity, bodies);
      return std::max((M1 - M0).norm() / M0.norm(), (C1 - C0).norm() / (1.0 + C0.norm()));
    });
  };
  const Setup puma("data/problems/puma560.yaml");
  const int last = puma.m.dof() - 1;
  CHECK(puma.u.bodySymmetricAboutAxis(puma.m, last));
  CHECK(UncertainModel().bodySymmetricAboutAxis(puma.m, last));  // the nominal flange
  CHECK(puma.u.bodySymmetricAboutAxis(puma.m, last - 1));  // link 5 is symmetric about its axis too
  CHECK_FALSE(puma.u.bodySymmetricAboutAxis(puma.m, 2));  // link 3 (the forearm) is not
  for (QuantityKind k : {QuantityKind::AlphaM, QuantityKind::AlphaM1, QuantityKind::AlphaM2, QuantityKind::AlphaDC})
    CHECK(layoutOf(puma.bp, k).drop_last);
  CHECK(variesWithLast(puma, 3) < 1e-13);

  const std::string arm = "base: base_link, tip: flange, task_space: [x, y, z, rx, ry, rz]}\n"
                          "workspace: {polygon: [[0.35, -0.15], [0.65, -0.15], [0.65, 0.15], [0.35, 0.15]], height: [0.0, 0.1]}\n";
  const Setup off(writeProblem("cstab-test-puma-offaxis.yaml", "puma560.urdf",
                               arm + "uncertainty: {payload: {link: link6, mass: [0.0, 1.0], com: [[0.0, 0.02], 0, [0.0, 0.05]]}}\n"));
  CHECK_FALSE(off.u.bodySymmetricAboutAxis(off.m, last));
  CHECK_FALSE(layoutOf(off.bp, QuantityKind::AlphaM2).drop_last);
  CHECK_FALSE(layoutOf(off.bp, QuantityKind::AlphaDC).drop_last);
  CHECK(layoutOf(off.bp, QuantityKind::AlphaM).drop_last);  // M-bar is the nominal arm's
  CHECK(variesWithLast(off, 5) > 1e-6);  // the invariance test above can fail
  const Setup expl(writeProblem("cstab-test-puma-inertia.yaml", "puma560.urdf",
                                arm + "uncertainty: {links: {link6: {inertia: {ixx: [1.4e-4, 1.6e-4], iyy: 1.5e-4, izz: 4e-5, "
                                      "ixy: 0, ixz: 0, iyz: 0}}}}\n"));
  CHECK_FALSE(expl.u.bodySymmetricAboutAxis(expl.m, last));
  const Setup mass(writeProblem("cstab-test-puma-mass.yaml", "puma560.urdf",
                                arm + "uncertainty: {links: {link6: {mass: [0.05, 0.2], com_offset: [0, 0, [-0.01, 0.01]]}}}\n"));
  CHECK(mass.u.bodySymmetricAboutAxis(mass.m, last));  // a scaled inertia and a centre of mass along the axis
  CHECK(variesWithLast(mass, 7) < 1e-13);
  for (const char* path : {"data/problems/planar2r.yaml", "data/problems/elbow3.yaml", "data/problems/panda.yaml"}) {
    const Setup s(path);
    CAPTURE(path);
    CHECK_FALSE(s.u.bodySymmetricAboutAxis(s.m, s.m.dof() - 1));
    CHECK(variesWithLast(s, 9) > 1e-6);
  }
}

TEST_CASE("alpha_dC drops theta_n where what pi changes in the last body is symmetric: C-bar - C_pi does not depend on it",
          "[bounds][invariance]") {
  // C is linear in the body parameters, so C-bar - C_pi is the bias force of the difference bodies:
  // on the Panda, the payload (a point on the flange's axis), although link 7 itself is not
  // symmetric (the test above). Checked here on random configurations, speeds and parameters,
  // independently of UncertainModel::bodySymmetricAboutAxis(..., changes_only).
  auto differenceVariesWithLast = [](const Setup& s, unsigned seed) {  // max relative change of C-bar - C_pi
    return largestChangeWithLast(s, seed, [&](const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, const Eigen::VectorXd& qd,
                                              const std::vector<BodyParams<double>>& bodies) {
      auto delta = [&](const Eigen::VectorXd& at) {
        const auto F = forwardKinematics<double>(s.m, at);
        return Eigen::VectorXd(biasForces(s.m, F, qd, s.m.gravity) - biasForces(s.m, F, qd, s.m.gravity, bodies));
      };
      const Eigen::VectorXd d0 = delta(q0);
      return (delta(q1) - d0).norm() / (1e-3 + d0.norm());
    });
  };
  const Setup panda("data/problems/panda.yaml");
  const int last = panda.m.dof() - 1;
  CHECK_FALSE(panda.u.bodySymmetricAboutAxis(panda.m, last));
  CHECK(panda.u.bodySymmetricAboutAxis(panda.m, last, true));
  CHECK(layoutOf(panda.bp, QuantityKind::AlphaDC).drop_last);
  CHECK_FALSE(layoutOf(panda.bp, QuantityKind::AlphaM1).drop_last);  // M_pi^-1 M-bar needs both bodies symmetric
  const double dv = differenceVariesWithLast(panda, 11);
  INFO("Panda: C-bar - C_pi moves by " << dv << " (relative) with theta_n");
  CHECK(dv < 1e-10);  // rounding: the difference cancels the whole arm's bias forces

  const std::string arm = "base: panda_link1, tip: panda_link8, task_space: [x, y, z, rx, ry, rz]}\n"
                          "workspace: {polygon: [[0.40, -0.20], [0.65, -0.20], [0.65, 0.20], [0.40, 0.20]], height: [-0.15, 0.15]}\n";
  // the payload 1 cm off the axis; link 7's mass uncertain (its centre of mass is off the axis)
  for (const std::string& u : {std::string("uncertainty: {payload: {link: panda_link7, mass: [0.0, 1.0], com: [0.01, 0, [0.05, 0.15]]}}\n"),
                               std::string("uncertainty: {links: {panda_link7: {mass: [0.5, 0.9]}}}\n")}) {
    const Setup s(writeProblem("cstab-test-panda-difference.yaml", "panda.urdf", arm + u));
    CAPTURE(u);
    CHECK_FALSE(s.u.bodySymmetricAboutAxis(s.m, last, true));
    CHECK_FALSE(layoutOf(s.bp, QuantityKind::AlphaDC).drop_last);
    CHECK(differenceVariesWithLast(s, 13) > 1e-6);  // the check above can fail
  }
  // the PUMA's flange with a scaled link mass, symmetric itself: dropped either way
  const Setup puma("data/problems/puma560.yaml");
  CHECK(puma.u.bodySymmetricAboutAxis(puma.m, puma.m.dof() - 1, true));
  CHECK(differenceVariesWithLast(puma, 15) < 1e-10);
}
