// The only translation unit that includes CGAL (it adds -frounding-math to its target).
#include "cstab/domain/workspace.hpp"

#include "cstab/errors.hpp"
#include "cstab/model/algorithms.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/partition_2.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace cstab {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Segment = K::Segment_2;
using Rect = K::Iso_rectangle_2;
using Polygon = CGAL::Polygon_2<K>;

struct Workspace::Impl {
  Polygon poly;
  std::vector<Segment> edges;
};

namespace {
std::string vertexText(const Eigen::Vector2d& p) {
  std::ostringstream os;
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}
}  // namespace

Workspace::Workspace(const RobotModel& robot, const WorkspaceSpec& spec, const std::string& where)
    : impl_(std::make_unique<Impl>()), robot_(robot), where_(where) {
  max_joint_speed_ = spec.max_joint_speed.value_or(0.0);
  // the plane: first two task coordinates (translational), the height: the remaining axis
  std::vector<int> trans;
  for (int r : robot_.task_rows)
    if (r < 3) trans.push_back(r);
  if (!spec.polygon.empty()) {
    if (trans.size() < 2)
      throw InputError(where + ": workspace.polygon needs two translational task coordinates; expected task_space "
                       "starting with two of x, y, z");
    plane_u_ = trans[0];
    plane_v_ = trans[1];
    height_axis_ = 3 - plane_u_ - plane_v_;
  }
  if (spec.height) {
    has_height_ = true;
    height_lo_ = (*spec.height)[0];
    height_hi_ = (*spec.height)[1];
  }
  for (const auto& v : spec.polygon) polygon_.emplace_back(v[0], v[1]);
  if (polygon_.empty()) return;
  if (polygon_.size() < 3)
    throw InputError(where + ": workspace.polygon has " + std::to_string(polygon_.size()) + " vertices; expected at least 3");
  for (const auto& p : polygon_) impl_->poly.push_back(Point(p.x(), p.y()));
  const size_t n = polygon_.size();
  for (size_t i = 0; i < n; ++i) impl_->edges.emplace_back(impl_->poly[i], impl_->poly[(i + 1) % n]);
  // simplicity, with the crossing edges named (edge i joins vertices i and i+1, 1-based)
  for (size_t i = 0; i < n; ++i) {
    if (impl_->edges[i].is_degenerate())
      throw InputError(where + ": workspace.polygon repeats vertex " + std::to_string(i + 1) + " " +
                       vertexText(polygon_[i]) + "; expected a simple polygon");
    for (size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      bool bad = false;
      if (!adjacent) bad = CGAL::do_intersect(impl_->edges[i], impl_->edges[j]);
      else {
        // adjacent edges may only share their common vertex: reject one folding back onto
        // the other (the far end of either lies on the other edge)
        const Segment& a = impl_->edges[i];
        const Segment& b = impl_->edges[j];
        const Point far_a = (a.source() == b.source() || a.source() == b.target()) ? a.target() : a.source();
        const Point far_b = (b.source() == a.source() || b.source() == a.target()) ? b.target() : b.source();
        bad = b.has_on(far_a) || a.has_on(far_b);
      }
      if (bad) {
        std::ostringstream os;
        os << where << ": workspace.polygon is not simple: edge " << i + 1 << " " << vertexText(polygon_[i]) << "-"
           << vertexText(polygon_[(i + 1) % n]) << " and edge " << j + 1 << " " << vertexText(polygon_[j]) << "-"
           << vertexText(polygon_[(j + 1) % n]) << " cross; expected a simple polygon (no self-intersection)";
        throw InputError(os.str());
      }
    }
  }
  if (!impl_->poly.is_simple())
    throw InputError(where + ": workspace.polygon is not simple; expected a simple polygon");
  if (impl_->poly.is_clockwise_oriented()) impl_->poly.reverse_orientation();
}

Workspace::~Workspace() = default;
Workspace::Workspace(Workspace&&) noexcept = default;
Workspace& Workspace::operator=(Workspace&&) noexcept = default;

bool Workspace::hasPolygon() const { return !polygon_.empty(); }

bool Workspace::containsTaskPoint(double u, double v) const {
  if (polygon_.empty()) return true;
  return impl_->poly.bounded_side(Point(u, v)) != CGAL::ON_UNBOUNDED_SIDE;
}

bool Workspace::contains(const Eigen::VectorXd& q) const {
  for (int i = 0; i < robot_.dof(); ++i) {
    const ChainJoint& j = robot_.joints[i];
    if (j.limited && (q(i) < j.lower || q(i) > j.upper)) return false;
  }
  if (polygon_.empty() && !has_height_) return true;
  const auto f = forwardKinematics<double>(robot_, q);
  if (!containsTaskPoint(f.p_tip(plane_u_), f.p_tip(plane_v_))) return false;
  if (has_height_ && (f.p_tip(height_axis_) < height_lo_ || f.p_tip(height_axis_) > height_hi_)) return false;
  return true;
}

VecX<Interval> Workspace::limitBox() const {
  VecX<Interval> b(robot_.dof());
  for (int i = 0; i < robot_.dof(); ++i) {
    const ChainJoint& j = robot_.joints[i];
    // continuous: one turn, [-pi, pi] rounded outwards (M_PI is the double just below pi, so
    // [-M_PI, M_PI] would miss a sliver of the circle)
    const double pi_up = std::nextafter(M_PI, 4.0);
    b(i) = j.limited ? Interval(j.lower, j.upper) : Interval(-pi_up, pi_up);
  }
  return b;
}

BoxClass Workspace::classify(const VecX<Interval>& box) const {
  bool boundary = false;
  for (int i = 0; i < robot_.dof(); ++i) {
    const ChainJoint& j = robot_.joints[i];
    if (!j.limited) continue;
    if (box(i).hi() < j.lower || box(i).lo() > j.upper) return BoxClass::Outside;
    if (box(i).lo() < j.lower || box(i).hi() > j.upper) boundary = true;
  }
  if (polygon_.empty() && !has_height_) return boundary ? BoxClass::Boundary : BoxClass::Inside;
  const auto f = forwardKinematics<Interval>(robot_, box);
  if (has_height_) {
    const Interval z = f.p_tip(height_axis_);
    if (z.hi() < height_lo_ || z.lo() > height_hi_) return BoxClass::Outside;
    if (z.lo() < height_lo_ || z.hi() > height_hi_) boundary = true;
  }
  if (!polygon_.empty()) {
    const Interval u = f.p_tip(plane_u_), v = f.p_tip(plane_v_);
    const Rect r(Point(u.lo(), v.lo()), Point(u.hi(), v.hi()));
    bool crosses = false;
    for (const Segment& e : impl_->edges)
      if (CGAL::do_intersect(e, r)) { crosses = true; break; }
    if (crosses) boundary = true;
    else if (impl_->poly.bounded_side(Point(u.lo(), v.lo())) == CGAL::ON_UNBOUNDED_SIDE)
      return BoxClass::Outside;  // no edge meets the rectangle and a corner is outside
  }
  return boundary ? BoxClass::Boundary : BoxClass::Inside;
}

std::vector<Eigen::VectorXd> Workspace::seeds(int count, unsigned seed) const {
  const int n = robot_.dof();
  std::mt19937 rng(seed);
  const VecX<Interval> lim = limitBox();
  auto randomQ = [&]() {
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q(i) = std::uniform_real_distribution<double>(lim(i).lo(), lim(i).hi())(rng);
    return q;
  };
  std::vector<Eigen::VectorXd> out;
  // targets: triangle centroids of a constrained Delaunay triangulation, and the vertices
  std::vector<Eigen::Vector3d> targets;
  if (!polygon_.empty()) {
    CGAL::Constrained_Delaunay_triangulation_2<K> cdt;
    for (size_t i = 0; i < polygon_.size(); ++i)
      cdt.insert_constraint(impl_->poly[i], impl_->poly[(i + 1) % polygon_.size()]);
    for (auto fit = cdt.finite_faces_begin(); fit != cdt.finite_faces_end(); ++fit) {
      const Point c = CGAL::centroid(fit->vertex(0)->point(), fit->vertex(1)->point(), fit->vertex(2)->point());
      if (impl_->poly.bounded_side(c) == CGAL::ON_BOUNDED_SIDE) {
        Eigen::Vector3d t = Eigen::Vector3d::Zero();
        t(plane_u_) = c.x();
        t(plane_v_) = c.y();
        t(height_axis_) = has_height_ ? 0.5 * (height_lo_ + height_hi_) : 0.0;
        targets.push_back(t);
      }
    }
  }
  // damped least squares on the constrained position rows from random starts
  auto solveIK = [&](const Eigen::Vector3d& target, Eigen::VectorXd q) -> bool {
    std::vector<int> rows{plane_u_, plane_v_};
    if (has_height_) rows.push_back(height_axis_);
    for (int it = 0; it < 100; ++it) {
      const auto f = forwardKinematics<double>(robot_, q);
      const Eigen::MatrixXd J = geometricJacobian(robot_, f);
      Eigen::VectorXd e(rows.size());
      Eigen::MatrixXd Jr(rows.size(), n);
      for (size_t r = 0; r < rows.size(); ++r) {
        e(r) = target(rows[r]) - f.p_tip(rows[r]);
        Jr.row(r) = J.row(rows[r]);
      }
      if (e.norm() < 1e-10) break;
      const Eigen::MatrixXd A = Jr * Jr.transpose() + 1e-6 * Eigen::MatrixXd::Identity(rows.size(), rows.size());
      q += Jr.transpose() * A.ldlt().solve(e);
      for (int i = 0; i < n; ++i) q(i) = std::min(std::max(q(i), lim(i).lo()), lim(i).hi());
    }
    if (contains(q)) {
      out.push_back(q);
      return true;
    }
    return false;
  };
  for (const auto& t : targets) {
    if (static_cast<int>(out.size()) >= count) break;
    for (int tries = 0; tries < 8; ++tries)
      if (solveIK(t, randomQ())) break;
  }
  for (int tries = 0; static_cast<int>(out.size()) < count && tries < 20000; ++tries) {
    const Eigen::VectorXd q = randomQ();
    if (contains(q)) out.push_back(q);
  }
  if (out.empty())
    throw InputError(where_ + ": no configuration within the joint limits reaches the workspace (polygon" +
                     std::string(has_height_ ? " and height range" : "") +
                     "); expected a contact region inside the robot's reach");
  return out;
}

std::vector<std::vector<Eigen::Vector2d>> Workspace::convexPieces() const {
  std::vector<std::vector<Eigen::Vector2d>> out;
  if (polygon_.empty()) return out;
  using Traits = CGAL::Partition_traits_2<K>;
  Traits::Polygon_2 p;
  for (auto it = impl_->poly.vertices_begin(); it != impl_->poly.vertices_end(); ++it) p.push_back(*it);
  std::vector<Traits::Polygon_2> parts;
  CGAL::optimal_convex_partition_2(p.vertices_begin(), p.vertices_end(), std::back_inserter(parts));
  for (const auto& part : parts) {
    std::vector<Eigen::Vector2d> piece;
    for (auto it = part.vertices_begin(); it != part.vertices_end(); ++it) piece.emplace_back(it->x(), it->y());
    out.push_back(piece);
  }
  return out;
}

}  // namespace cstab
