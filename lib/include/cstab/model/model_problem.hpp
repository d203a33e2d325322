// The nominal robot model of a problem file: the URDF chain with the problem's task space
// and gravity.
#pragma once

#include "cstab/io/problem.hpp"
#include "cstab/model/robot.hpp"

namespace cstab {

// Throws InputError when the problem has no robot:, or when the URDF, base, tip or
// task_space do not fit (the message names the problem file or the URDF).
RobotModel loadProblemRobot(const Problem& p);

}  // namespace cstab
