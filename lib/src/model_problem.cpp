#include "cstab/model/model_problem.hpp"

#include "cstab/errors.hpp"

namespace cstab {

RobotModel loadProblemRobot(const Problem& p) {
  if (!p.robot) throw InputError(p.path + ": no robot: section; expected robot: {urdf: ..., base: ..., tip: ..., task_space: [...]}");
  RobotModel m = loadUrdfChain(p.robot->urdf, p.robot->base, p.robot->tip);
  m.gravity = Eigen::Vector3d(p.robot->gravity[0], p.robot->gravity[1], p.robot->gravity[2]);
  m.task_rows = taskRows(p.robot->task_space, m.dof(), p.path);
  if (p.workspace && !p.workspace->joint_limits.empty()) {
    if (static_cast<int>(p.workspace->joint_limits.size()) != m.dof())
      throw InputError(p.path + ": workspace.joint_limits has " + std::to_string(p.workspace->joint_limits.size()) +
                       " entries but the chain has " + std::to_string(m.dof()) + " joints; expected one [lo, hi] per joint");
    for (int i = 0; i < m.dof(); ++i) {
      m.joints[i].lower = p.workspace->joint_limits[i][0];
      m.joints[i].upper = p.workspace->joint_limits[i][1];
      m.joints[i].limited = true;
    }
  }
  return m;
}

}  // namespace cstab
