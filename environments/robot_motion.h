#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "algorithms/motion_law.h"

namespace oabench {

// The simulated robot's pose. R_WR's columns are the robot's axes in the world: e_x the heading,
// e_y left, e_z up. The robot never rolls: e_y stays horizontal, so e_z is as close to the world's
// up as the heading allows (the thesis' robot frame has e_z up).
struct RobotPose {
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_WR = Eigen::Matrix3d::Identity();

  Eigen::Vector3d heading_W() const { return R_WR.col(0); }
};

// A level pose with the given heading (any non-zero vector). A vertical heading keeps
// `left_hint_W` (made perpendicular) as e_y, since "level" is undefined there.
RobotPose MakeLevelPose(const Eigen::Vector3d& position_W, const Eigen::Vector3d& heading_W,
                        const Eigen::Vector3d& left_hint_W = Eigen::Vector3d::UnitY());

// Advances the pose by dt_s under a command held constant: the heading turns toward
// `direction_W` (the desired direction, world frame, unit) at command.turn_rate_radps without
// overshooting it, and the robot translates at command.speed_mps: along `direction_W` under the
// thesis' law (a straight chord), along its heading under the heading law (the heading at the
// middle of the sub-step: midpoint rule). Under the ideal holonomic law the heading snaps to the
// direction and the robot moves along it.
RobotPose AdvancePose(const RobotPose& pose, const MotionCommand& command,
                      const Eigen::Vector3d& direction_W, MotionLawKind kind, double dt_s);

}  // namespace oabench
