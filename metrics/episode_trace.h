#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace oabench {

enum class EpisodeOutcome { kSuccess, kCollision, kTimeout, kError };
std::string_view ToString(EpisodeOutcome outcome);

// One control step of an episode, as the metrics see it. Frames: world.
struct TraceRow {
  double time_s = 0.0;               // at the start of the step
  Eigen::Vector3d position_W;        // at the start of the step
  Eigen::Vector3d heading_W;         // unit, at the start of the step
  Eigen::Vector3d goal_direction_W;  // unit vector from the robot to the goal
  Eigen::Vector3d direction_W;       // the avoider's desired direction, unit
  double speed_mps = 0.0;            // commanded v
  double turn_rate_radps = 0.0;      // commanded w
  double clearance_m = 0.0;          // true clearance (FCL) at the start of the step
  double sensed_clearance_m = 0.0;   // what the motion law saw: d_obs from the scan - R
  double compute_time_us = 0.0;      // the avoider's Step() alone
  int status = 0;                    // AvoiderStatus as an integer
  int sensed_points = 0;
  // Whether the sphere moved straight along direction_W would touch an obstacle before covering
  // the distance to the goal or the sensor's range, whichever is less (the simulator knows the
  // obstacles; metrics/README.md, "Safety").
  bool toward_obstacle = false;
  std::vector<double> debug;  // values of EpisodeTrace::debug_names
};

// Everything recorded of one episode; metrics are pure functions of it.
struct EpisodeTrace {
  std::vector<std::string> debug_names;  // the avoider's debug record fields, in order
  std::vector<TraceRow> rows;
  EpisodeOutcome outcome = EpisodeOutcome::kTimeout;
  std::string error;        // only for kError
  double end_time_s = 0.0;  // when the episode ended
  Eigen::Vector3d end_position_W = Eigen::Vector3d::Zero();
  double path_length_m = 0.0;    // along the integrated (sub-step) path
  double min_clearance_m = 0.0;  // over every sub-step (FCL)
  // Whether the robot's centre ever left the scene's bounds. The simulator does not stop it
  // there (the bounds are the planner's workspace, not a wall the sensor sees); scenes that
  // must be closed have floors, ceilings or walls as obstacles.
  bool left_bounds = false;
  // Faults the simulated sensor injected over the episode (sensor.faults in the scene).
  long long sensor_nan_points = 0;
  long long sensor_inf_points = 0;
  long long sensor_spikes = 0;
  long long sensor_empty_scans = 0;
};

}  // namespace oabench

// EpisodeMetrics and ComputeEpisodeMetrics moved to metrics/episode_metrics.h; included here so
// that code written against their first home keeps compiling.
#include "metrics/episode_metrics.h"  // IWYU pragma: export
