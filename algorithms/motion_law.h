#pragma once

#include <Eigen/Core>
#include <string_view>

namespace oabench {

// How a desired direction becomes motion. One law for every avoider, so comparisons are fair.
// Each law computes the same (v, w) of the thesis' section 3.4; they differ in how the robot
// moves under them (environments/robot_motion.h).
enum class MotionLawKind {
  // The thesis' robot (Vikenmark 2006, sections 3.4 and 4.1; docs/orm3d-method.md section 5):
  // holonomic, it translates along the desired direction at v while w turns its front toward it.
  kThesis,
  // A non-holonomic variant: it translates along its front (the heading), which w turns toward
  // the desired direction, so it swings wide while it turns.
  kHeading,
  // Ideal: moves along the desired direction at once, heading aligned with it; isolates the
  // choice of direction from turning.
  kIdealHolonomic,
};

std::string_view ToString(MotionLawKind kind);
// Throws InputError for an unknown name.
MotionLawKind ParseMotionLawKind(std::string_view name);
// "'thesis', 'heading' or 'holonomic'", for error messages.
std::string_view MotionLawNames();

// Where eq. 3.31's d_obs, the distance to the closest obstacle, is measured from. The thesis
// does not say; Ds is defined from the robot's surface.
enum class ObstacleDistanceFrom {
  kSurface,  // d_obs = clearance = distance from the centre - R
  kCentre,   // d_obs = distance from the centre
};

std::string_view ToString(ObstacleDistanceFrom from);
// Throws InputError for an unknown name.
ObstacleDistanceFrom ParseObstacleDistanceFrom(std::string_view name);

struct MotionLawParameters {
  MotionLawKind kind = MotionLawKind::kThesis;
  double max_speed_mps = 0.3;        // v_max
  double max_turn_rate_radps = 0.7;  // w_max
  double security_distance_m = 0.6;  // Ds, measured from the robot's surface
  ObstacleDistanceFrom d_obs_from = ObstacleDistanceFrom::kSurface;
  // The thesis' speed reduction inside Ds. Under it the robot approaches an obstacle straight
  // ahead ever more slowly and never touches it; turning it off lets a control avoider such as
  // `straight` drive into obstacles (to show that collisions are caught).
  bool slow_down_inside_security_distance = true;
};

// A motion command held over one control period.
struct MotionCommand {
  double speed_mps = 0.0;                                  // v >= 0: never backwards
  double turn_rate_radps = 0.0;                            // w >= 0, about turn_axis_R
  Eigen::Vector3d turn_axis_R = Eigen::Vector3d::UnitZ();  // unit
  // The angle between the heading and the desired direction (rad, in [0, pi]).
  double heading_error_rad = 0.0;
};

// Computes (v, w) from the desired direction `direction_R` (unit, robot frame) and the clearance
// to the closest sensed obstacle, `clearance_m` = distance from the robot's surface (radius
// `radius_m`; the episode estimates it from the scan: algorithms/obstacle_distance.h). `speed_cap_mps` is the avoider's own speed request, which can only lower the speed.
//
//   theta = angle(direction, e_x)
//   v = v_max * max(0, pi/2 - theta) / (pi/2) * min(1, d_obs / Ds)   (last factor: slow-down)
//   w = w_max * min(theta, pi/2) / (pi/2), about e_x x direction
//
// with d_obs = clearance_m, or clearance_m + radius_m under ObstacleDistanceFrom::kCentre.
// For kIdealHolonomic: v = v_max * min(1, d_obs / Ds) along the direction itself, w = 0.
MotionCommand ComputeMotionCommand(const Eigen::Vector3d& direction_R, double clearance_m,
                                   double radius_m, const MotionLawParameters& law,
                                   double speed_cap_mps);

}  // namespace oabench
