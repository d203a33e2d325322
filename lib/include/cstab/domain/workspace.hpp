// The workspace W of DESIGN §2: joint limits intersected with {theta : the tip, projected on
// the first two task coordinates, lies in the polygon, and its third translational
// coordinate lies in the height range if one is given}, and the velocity set
// V = {||theta_dot|| <= max_joint_speed}.
//
// The polygon is a CGAL polygon; every geometric decision uses CGAL's exact predicates on
// the double coordinates (Epick kernel), so "inside" and "outside" answers about boxes are
// proofs when the tip position comes from the interval kinematics. CGAL stays in the .cpp.
#pragma once

#include "cstab/io/problem.hpp"
#include "cstab/model/algorithms.hpp"
#include "cstab/numeric/interval.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace cstab {

enum class BoxClass { Inside, Outside, Boundary };

class Workspace {
 public:
  // Validates the polygon (at least 3 vertices, simple; either orientation) and the height
  // range. Throws InputError naming `where` (the problem file) and, for a polygon that is
  // not simple, the crossing edges.
  Workspace(const RobotModel& robot, const WorkspaceSpec& spec, const std::string& where);
  ~Workspace();
  Workspace(Workspace&&) noexcept;
  Workspace& operator=(Workspace&&) noexcept;

  const RobotModel& robot() const { return robot_; }
  double maxJointSpeed() const { return max_joint_speed_; }
  bool hasPolygon() const;
  // The planar test point of a configuration (first two task coordinates) and the height.
  bool containsTaskPoint(double u, double v) const;  // polygon only (boundary counts as inside)
  bool contains(const Eigen::VectorXd& theta) const;  // limits, polygon and height
  // Proven classification of a joint box (interval kinematics + exact predicates).
  BoxClass classify(const VecX<Interval>& box) const;
  // Joint limits as a box.
  VecX<Interval> limitBox() const;
  // Configurations inside W for seeding global search: points of a constrained Delaunay
  // triangulation of the polygon mapped to joint space by inverse kinematics, plus samples.
  // Throws InputError when no configuration within the joint limits reaches W.
  std::vector<Eigen::VectorXd> seeds(int count, unsigned seed = 1) const;
  // A convex partition of the polygon (counter-clockwise pieces), for linear constraints.
  std::vector<std::vector<Eigen::Vector2d>> convexPieces() const;
  const std::vector<Eigen::Vector2d>& polygon() const { return polygon_; }
  // Which rows of the tip position W tests: the polygon's plane (u, v) and the height axis.
  int planeRowU() const { return plane_u_; }
  int planeRowV() const { return plane_v_; }
  int heightRow() const { return height_axis_; }
  bool hasHeight() const { return has_height_; }
  double heightLo() const { return height_lo_; }
  double heightHi() const { return height_hi_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RobotModel robot_;
  std::vector<Eigen::Vector2d> polygon_;
  bool has_height_ = false;
  double height_lo_ = 0.0, height_hi_ = 0.0;
  int plane_u_ = 0, plane_v_ = 1, height_axis_ = 2;  // rows of the tip position
  double max_joint_speed_ = 0.0;
  std::string where_;
};

}  // namespace cstab
