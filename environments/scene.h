#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "algorithms/motion_law.h"
#include "environments/sensor_faults.h"

namespace oabench {

// Where a value came from in its file, for error messages (1-based line and column).
struct SourceMark {
  std::string file;
  int line = 0;
  int column = 0;
};
// "file:line:column".
std::string ToString(const SourceMark& mark);

struct BoxShape {
  Eigen::Vector3d size_m;  // full edge lengths along the body axes
};
struct SphereShape {
  double radius_m;
};
struct CylinderShape {
  double radius_m;
  double height_m;  // along the body z axis, centred on the origin
};
// Raw obstacle points, each a tiny sphere of kPointObstacleRadius_m. Positions are in the world.
struct PointsShape {
  std::vector<Eigen::Vector3d> points_W;
};
// A triangle mesh loaded through assimp; vertices in the body frame, already scaled.
struct MeshShape {
  std::string file;  // as resolved from the scene file's folder
  std::vector<Eigen::Vector3d> vertices_B;
  std::vector<Eigen::Vector3i> triangles;
};

// Radius of the sphere that stands for one raw obstacle point.
inline constexpr double kPointObstacleRadius_m = 0.01;

struct Obstacle {
  std::variant<BoxShape, SphereShape, CylinderShape, PointsShape, MeshShape> shape;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // body pose in the world
  SourceMark mark;                                         // where the obstacle is written
};

// An interval of accepted values. The scene loader checks a field against it with the field's
// file position; the component that takes the value checks the same interval again for specs
// built in code. One interval, so the two can never disagree.
struct NumberRange {
  double low;
  bool low_open;
  double high;
  bool high_open;

  bool Contains(double value) const {
    return std::isfinite(value) && (low_open ? value > low : value >= low) &&
           (high_open ? value < high : value <= high);
  }
  std::string ToString() const;  // "(0, 90]"
};

// The accepted values of each SensorSpec field, named by their scene-file keys. Zero fields of
// view are allowed: an elevation field of view of 0 is a horizontal ring, a 2D scanner.
struct SensorSpecRanges {
  // Below 0.1 deg the grid holds millions of rays (0.1 deg: 6.5 M), beyond any real sensor.
  static constexpr NumberRange kResolutionDeg{0.1, false, 90.0, false};
  static constexpr NumberRange kRange{0.0, true, 1e6, false};
  static constexpr NumberRange kAzimuthFovDeg{0.0, false, 360.0, false};
  static constexpr NumberRange kElevationFovDeg{0.0, false, 180.0, false};
  static constexpr NumberRange kNoiseStddev{0.0, false, 1e3, false};
  static constexpr NumberRange kDropout{0.0, false, 1.0, true};
};

// The accepted control period: at least a millisecond (a period of 1e-300 s would make an
// episode of any length never end), short enough that the sub-step count (period * speed /
// (R/4)) stays small.
inline constexpr NumberRange kControlPeriodRange_s{1e-3, false, 10.0, false};

// Physical limits of a scene, far beyond any robot's, so that no computation on them overflows
// (bounds of 1e308 m broke OMPL's state space; a speed of 1e300 m/s made the path infinite).
// Every coordinate and length (positions, bounds, sizes, radii, the goal tolerance, Ds):
inline constexpr double kMaxSceneLengthM = 1e6;
inline constexpr NumberRange kLengthRange_m{0.0, true, kMaxSceneLengthM, false};
inline constexpr NumberRange kSpeedRange_mps{0.0, true, 1e3, false};
inline constexpr NumberRange kTurnRateRange_radps{0.0, true, 1e3, false};
// Simulated time: about 11.6 days.
inline constexpr NumberRange kTimeLimitRange_s{0.0, true, 1e6, false};

// The simulated range sensor. Optional `sensor:` section of a scene.
struct SensorSpec {
  double resolution_deg = 3.0;  // the grid step in azimuth and elevation
  double range_m = 10.0;
  double azimuth_fov_deg = 360.0;    // centred on the heading
  double elevation_fov_deg = 180.0;  // centred on the horizontal
  double noise_stddev_m = 0.0;       // Gaussian range noise
  double dropout_probability = 0.0;  // chance that a ray returns nothing
  SensorFaultSpec faults;            // injected NaN/Inf points, spikes, empty scans

  // Whether a scan draws from the episode's generator (noise, dropout or a fault): the only use
  // of an episode's seed, so without them every repetition of an episode is the same.
  bool DrawsAtRandom() const {
    return noise_stddev_m > 0.0 || dropout_probability > 0.0 || faults.any();
  }
};

struct Scene {
  std::string name;
  std::string file;  // the file it was read from ("" when built in code)
  double robot_radius_m = 0.3;
  Eigen::Vector3d start_position_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d start_heading_W = Eigen::Vector3d::UnitX();  // unit
  Eigen::Vector3d goal_position_W = Eigen::Vector3d::UnitX();
  double goal_tolerance_m = 0.3;
  Eigen::AlignedBox3d bounds_W;
  double time_limit_s = 120.0;
  double control_period_s = 0.25;
  MotionLawParameters motion;  // v_max, w_max from `robot:`; Ds, law, slow-down from `control:`
  SensorSpec sensor;
  std::vector<Obstacle> obstacles;
  SourceMark start_mark;  // of start.position, for "start inside an obstacle" errors
  SourceMark goal_mark;   // of goal.position
};

}  // namespace oabench
