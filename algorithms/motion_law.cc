#include "algorithms/motion_law.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "algorithms/input_error.h"

namespace oabench {

std::string_view ToString(MotionLawKind kind) {
  switch (kind) {
    case MotionLawKind::kThesis:
      return "thesis";
    case MotionLawKind::kHeading:
      return "heading";
    case MotionLawKind::kIdealHolonomic:
      return "holonomic";
  }
  return "?";
}

std::string_view MotionLawNames() { return "'thesis', 'heading' or 'holonomic'"; }

MotionLawKind ParseMotionLawKind(std::string_view name) {
  for (MotionLawKind kind :
       {MotionLawKind::kThesis, MotionLawKind::kHeading, MotionLawKind::kIdealHolonomic}) {
    if (name == ToString(kind)) return kind;
  }
  throw InputError("motion law '" + std::string(name) + "': expected " +
                   std::string(MotionLawNames()));
}

std::string_view ToString(ObstacleDistanceFrom from) {
  return from == ObstacleDistanceFrom::kSurface ? "surface" : "centre";
}

ObstacleDistanceFrom ParseObstacleDistanceFrom(std::string_view name) {
  if (name == "surface") return ObstacleDistanceFrom::kSurface;
  if (name == "centre") return ObstacleDistanceFrom::kCentre;
  throw InputError("d_obs '" + std::string(name) + "': expected 'surface' or 'centre'");
}

MotionCommand ComputeMotionCommand(const Eigen::Vector3d& direction_R, double clearance_m,
                                   double radius_m, const MotionLawParameters& law,
                                   double speed_cap_mps) {
  constexpr double kHalfPi = std::numbers::pi / 2.0;
  MotionCommand command;
  const double d_obs_m =
      law.d_obs_from == ObstacleDistanceFrom::kCentre ? clearance_m + radius_m : clearance_m;
  const double clearance_factor =
      law.slow_down_inside_security_distance
          ? std::clamp(std::max(d_obs_m, 0.0) / law.security_distance_m, 0.0, 1.0)
          : 1.0;
  const double cos_theta = std::clamp(direction_R.x(), -1.0, 1.0);
  // atan2 of the perpendicular part keeps precision near 0 and pi, where acos loses it.
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitX().cross(direction_R);
  const double theta = std::atan2(axis.norm(), cos_theta);
  command.heading_error_rad = theta;
  if (law.kind == MotionLawKind::kIdealHolonomic) {
    command.speed_mps = std::min(law.max_speed_mps * clearance_factor, speed_cap_mps);
    return command;
  }
  command.speed_mps =
      std::min(law.max_speed_mps * std::max(0.0, kHalfPi - theta) / kHalfPi * clearance_factor,
               speed_cap_mps);
  command.turn_rate_radps = law.max_turn_rate_radps * std::min(theta, kHalfPi) / kHalfPi;
  const double axis_norm = axis.norm();
  // Straight behind, every axis perpendicular to e_x turns toward it; turn left, about e_z.
  command.turn_axis_R =
      axis_norm > 1e-12 ? Eigen::Vector3d(axis / axis_norm) : Eigen::Vector3d::UnitZ();
  return command;
}

}  // namespace oabench
