#include "environments/robot_motion.h"

#include <algorithm>
#include <cmath>

namespace oabench {

RobotPose MakeLevelPose(const Eigen::Vector3d& position_W, const Eigen::Vector3d& heading_W,
                        const Eigen::Vector3d& left_hint_W) {
  RobotPose pose;
  pose.position_W = position_W;
  const Eigen::Vector3d e_x = heading_W.normalized();
  Eigen::Vector3d e_y = Eigen::Vector3d::UnitZ().cross(e_x);
  if (e_y.norm() < 1e-9) {
    // Heading straight up or down: keep the hint's horizontal part.
    e_y = left_hint_W - left_hint_W.dot(e_x) * e_x;
    if (e_y.norm() < 1e-9) e_y = Eigen::Vector3d::UnitY();
  }
  e_y.normalize();
  pose.R_WR.col(0) = e_x;
  pose.R_WR.col(1) = e_y;
  pose.R_WR.col(2) = e_x.cross(e_y);
  return pose;
}

namespace {

// The heading turned toward `target` by at most `angle_rad`.
Eigen::Vector3d TurnToward(const Eigen::Vector3d& heading, const Eigen::Vector3d& target,
                           double angle_rad, const Eigen::Vector3d& fallback_axis) {
  Eigen::Vector3d axis = heading.cross(target);
  const double between_rad = std::atan2(axis.norm(), heading.dot(target));
  if (between_rad <= angle_rad) return target;
  if (axis.norm() < 1e-12) axis = fallback_axis;  // target straight behind
  axis.normalize();
  return Eigen::AngleAxisd(angle_rad, axis) * heading;
}

}  // namespace

RobotPose AdvancePose(const RobotPose& pose, const MotionCommand& command,
                      const Eigen::Vector3d& direction_W, MotionLawKind kind, double dt_s) {
  if (kind == MotionLawKind::kIdealHolonomic) {
    RobotPose next = MakeLevelPose(pose.position_W, direction_W, pose.R_WR.col(1));
    next.position_W += command.speed_mps * dt_s * direction_W;
    return next;
  }
  const Eigen::Vector3d heading = pose.heading_W();
  const Eigen::Vector3d axis_W = pose.R_WR * command.turn_axis_R;
  const double turn_rad = command.turn_rate_radps * dt_s;
  const Eigen::Vector3d mid_heading = TurnToward(heading, direction_W, turn_rad / 2.0, axis_W);
  const Eigen::Vector3d end_heading = TurnToward(heading, direction_W, turn_rad, axis_W);
  RobotPose next = MakeLevelPose(pose.position_W, end_heading, pose.R_WR.col(1));
  // The thesis' holonomic robot translates along the chosen direction while its front turns;
  // the non-holonomic one along its front (midpoint rule: the heading at the sub-step's middle).
  const Eigen::Vector3d& travel_W = kind == MotionLawKind::kThesis ? direction_W : mid_heading;
  next.position_W += command.speed_mps * dt_s * travel_W;
  return next;
}

}  // namespace oabench
