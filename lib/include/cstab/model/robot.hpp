// A serial kinematic chain from `base` to `tip`, read from a URDF (the nominal model M-bar,
// C-bar). Fixed joints are folded into the next joint's origin; links attached by fixed
// joints off the chain are lumped into the chain link they hang from; moving side branches
// are not part of the chain and are ignored (and reported in `notes`).
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace cstab {

enum class JointKind { Revolute, Prismatic };

struct RigidInertia {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      //!< in the body frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  //!< about the COM, body-frame axes
};

// Adds b to a (both in the same frame): parallel-axis theorem.
RigidInertia combine(const RigidInertia& a, const RigidInertia& b);
// The inertia of b expressed in a frame where b's frame has rotation R and origin p.
RigidInertia transformed(const RigidInertia& b, const Eigen::Matrix3d& R, const Eigen::Vector3d& p);

// One URDF link's inertia as lumped into a chain body (kept so that an uncertainty set can
// replace the nominal part by the actual one).
struct LinkPart {
  std::string link;
  RigidInertia nominal;                              //!< in the link frame (URDF <inertial>)
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();   //!< link frame -> body frame
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

struct ChainJoint {
  std::string name;
  std::string child_link;
  JointKind kind = JointKind::Revolute;
  Eigen::Matrix3d R_origin = Eigen::Matrix3d::Identity();  //!< parent body frame -> joint frame
  Eigen::Vector3d p_origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         //!< unit, in the joint frame
  double lower = -1e300, upper = 1e300;                    //!< limits (continuous: unlimited)
  bool limited = false;
  RigidInertia body;                                       //!< the child body (lumped), in its frame
  std::vector<LinkPart> parts;                             //!< the links lumped into `body`
};

struct RobotModel {
  std::string name;
  std::string base, tip;
  std::vector<ChainJoint> joints;                          //!< moving joints, base to tip
  Eigen::Matrix3d R_tip = Eigen::Matrix3d::Identity();     //!< last moving body -> tip frame
  Eigen::Vector3d p_tip = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  //!< base frame
  std::vector<int> task_rows;  //!< rows of [v; w] (0..5 for x, y, z, rx, ry, rz)
  std::vector<std::string> notes;

  int dof() const { return static_cast<int>(joints.size()); }
};

// Reads `urdf_path` and extracts the chain. Throws InputError naming the file (and the line
// where there is one): missing file, XML that is not well formed, base or tip not in the
// model, tip not below base, unsupported joint types (floating, planar).
RobotModel loadUrdfChain(const std::string& urdf_path, const std::string& base, const std::string& tip);

// Maps task-space names (x, y, z, rx, ry, rz) to rows; throws InputError unless
// the count equals the number of joints (J must be square).
std::vector<int> taskRows(const std::vector<std::string>& names, int dof, const std::string& where);

Eigen::Matrix3d rpyToMatrix(double roll, double pitch, double yaw);

}  // namespace cstab
