// The workspace W: polygon validation, proven box classification, seeds, convex pieces.
#include "cstab/domain/workspace.hpp"
#include "cstab/errors.hpp"
#include "cstab/model/model_problem.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace cstab;

namespace {
RobotModel planar() {
  RobotModel m = loadUrdfChain("data/robots/planar2r.urdf", "base_link", "tool");
  m.task_rows = {0, 1};
  return m;
}
WorkspaceSpec lshape() {
  WorkspaceSpec w;
  w.polygon = {{{0.30, 0.10}}, {{0.70, 0.10}}, {{0.70, 0.25}}, {{0.45, 0.25}}, {{0.45, 0.50}}, {{0.30, 0.50}}};
  return w;
}
double area(const std::vector<Eigen::Vector2d>& p) {
  double a = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}
}  // namespace

TEST_CASE("polygons that are not simple or too small are rejected with the crossing edges", "[domain][bad]") {
  WorkspaceSpec bow;
  bow.polygon = {{{0.3, 0.1}}, {{0.6, 0.4}}, {{0.6, 0.1}}, {{0.3, 0.4}}};
  try {
    Workspace(planar(), bow, "p.yaml");
    FAIL("no exception");
  } catch (const InputError& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.find("p.yaml") != std::string::npos);
    CHECK(msg.find("edge 1") != std::string::npos);
    CHECK(msg.find("edge 3") != std::string::npos);
  }
  WorkspaceSpec two;
  two.polygon = {{{0.3, 0.1}}, {{0.6, 0.4}}};
  CHECK_THROWS_AS(Workspace(planar(), two, "p.yaml"), InputError);
  WorkspaceSpec fold;  // a spike folding back on itself
  fold.polygon = {{{0.3, 0.1}}, {{0.6, 0.1}}, {{0.5, 0.1}}, {{0.4, 0.3}}};
  CHECK_THROWS_AS(Workspace(planar(), fold, "p.yaml"), InputError);
  // either orientation is fine
  WorkspaceSpec cw = lshape();
  std::reverse(cw.polygon.begin(), cw.polygon.end());
  CHECK_NOTHROW(Workspace(planar(), cw, "p.yaml"));
}

TEST_CASE("point membership in the L-shaped region", "[domain]") {
  const Workspace w(planar(), lshape(), "p.yaml");
  CHECK(w.containsTaskPoint(0.35, 0.45));
  CHECK(w.containsTaskPoint(0.65, 0.15));
  CHECK_FALSE(w.containsTaskPoint(0.60, 0.40));  // the notch of the L
  CHECK(w.containsTaskPoint(0.45, 0.40));        // on the boundary counts as inside
}

TEST_CASE("box classification is proven: inside boxes only hold W points, outside boxes none", "[domain][interval]") {
  const Workspace w(planar(), lshape(), "p.yaml");
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int inside = 0, outside = 0, boundary = 0;
  for (int b = 0; b < 3000; ++b) {
    const double w0 = 0.2 * u(rng), w1 = 0.2 * u(rng);
    const double c0 = -0.5 + 2.0 * u(rng), c1 = 0.1 + 2.9 * u(rng);
    VecX<Interval> box(2);
    box(0) = Interval(c0 - w0 / 2, c0 + w0 / 2);
    box(1) = Interval(c1 - w1 / 2, c1 + w1 / 2);
    const BoxClass k = w.classify(box);
    (k == BoxClass::Inside ? inside : k == BoxClass::Outside ? outside : boundary)++;
    if (k == BoxClass::Boundary) continue;
    for (int s = 0; s < 50; ++s) {
      Eigen::VectorXd q(2);
      q << box(0).lo() + u(rng) * (box(0).hi() - box(0).lo()), box(1).lo() + u(rng) * (box(1).hi() - box(1).lo());
      REQUIRE(w.contains(q) == (k == BoxClass::Inside));
    }
  }
  CHECK(inside > 10);
  CHECK(outside > 100);
  CHECK(boundary > 10);
}

TEST_CASE("seeds lie in W; convex pieces tile the polygon", "[domain]") {
  const Workspace w(planar(), lshape(), "p.yaml");
  const auto seeds = w.seeds(30);
  CHECK(seeds.size() >= 10);
  for (const auto& q : seeds) CHECK(w.contains(q));
  const auto pieces = w.convexPieces();
  CHECK(pieces.size() >= 2);  // the L is not convex
  double total = 0.0;
  for (const auto& p : pieces) {
    CHECK(area(p) > 0.0);  // counter-clockwise
    total += area(p);
  }
  CHECK(total == Approx(std::fabs(area(w.polygon()))).epsilon(1e-12));
}

TEST_CASE("a workspace that the arm cannot reach is an error that says so", "[domain][bad]") {
  WorkspaceSpec far;
  far.polygon = {{{2.0, 2.0}}, {{2.5, 2.0}}, {{2.5, 2.5}}};
  const Workspace w(planar(), far, "far.yaml");
  try {
    w.seeds(5);
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("reaches") != std::string::npos);
  }
}

TEST_CASE("a continuous joint's range covers the whole circle", "[domain][interval]") {
  RobotModel m = planar();
  m.joints[0].limited = false;  // as the URDF parser sets for a continuous joint
  const Workspace w(m, WorkspaceSpec{}, "test");
  const Interval b = w.limitBox()(0);
  // [-pi, pi] itself: M_PI is the double just below pi, so the box must reach past it
  CHECK(b.hi() > M_PI);
  CHECK(b.lo() < -M_PI);
  CHECK(b.width() < 2.0 * M_PI + 1e-12);
  CHECK(w.limitBox()(1).lo() == m.joints[1].lower);  // a limited joint keeps its limits
}
