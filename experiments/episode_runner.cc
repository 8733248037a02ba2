#include "experiments/episode_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>

#include "algorithms/motion_law.h"

namespace oabench {

namespace {

// The sensor's rays in each cell of the law's d_obs estimate when the sensor is noisy
// (algorithms/obstacle_distance.h); an exact sensor's nearest point is the nearest obstacle.
constexpr int kNoisyObstacleDistanceCellRays = 3;

ObstacleDistanceEstimator MakeObstacleDistanceEstimator(const SensorSpec& sensor) {
  return ObstacleDistanceEstimator(
      sensor.resolution_deg * std::numbers::pi / 180.0,
      sensor.noise_stddev_m > 0.0 ? kNoisyObstacleDistanceCellRays : 1);
}

Eigen::Vector3d UnitOrZero(const Eigen::Vector3d& v) {
  const double n = v.norm();
  return n > 1e-12 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
}

// A small epsilon keeps float accumulation of the period from adding a step at the limit.
constexpr double kTimeEpsilon_s = 1e-9;

}  // namespace

EpisodeSimulation::EpisodeSimulation(SimulatedWorld& world, Avoider& avoider,
                                     const EpisodeOptions& options)
    : world_(world),
      avoider_(avoider),
      options_(options),
      law_(world.scene().motion),
      obstacle_distance_(MakeObstacleDistanceEstimator(world.scene().sensor)),
      time_limit_s_(options.time_limit_s.value_or(world.scene().time_limit_s)),
      rng_(options.seed) {
  const Scene& scene = world_.scene();
  if (options_.motion_law) law_.kind = *options_.motion_law;
  if (options_.d_obs_from) law_.d_obs_from = *options_.d_obs_from;
  if (options_.slow_down) law_.slow_down_inside_security_distance = *options_.slow_down;
  pose_ = MakeLevelPose(scene.start_position_W, scene.start_heading_W);
  clearance_m_ = world_.collision().Clearance(pose_.position_W, scene.robot_radius_m);
  trace_.min_clearance_m = clearance_m_;
  input_.robot = {scene.robot_radius_m, law_.max_speed_mps, law_.max_turn_rate_radps};
  avoider_.Reset();
  if (ReachedGoal()) Finish(EpisodeOutcome::kSuccess);
}

bool EpisodeSimulation::ReachedGoal() const {
  const Scene& scene = world_.scene();
  return (pose_.position_W - scene.goal_position_W).norm() <= scene.goal_tolerance_m;
}

void EpisodeSimulation::Finish(EpisodeOutcome outcome) {
  done_ = true;
  trace_.outcome = outcome;
  trace_.end_time_s = time_s_;
  trace_.end_position_W = pose_.position_W;
}

void EpisodeSimulation::Step() {
  if (done_) return;
  if (time_s_ >= time_limit_s_ - kTimeEpsilon_s) return Finish(EpisodeOutcome::kTimeout);
  const Scene& scene = world_.scene();
  const double radius_m = scene.robot_radius_m;

  world_.sensor().Scan(pose_.position_W, pose_.R_WR, rng_, &points_R_);
  const SensorFaultCounts& faults = world_.sensor().last_faults();
  trace_.sensor_nan_points += faults.nan_points;
  trace_.sensor_inf_points += faults.inf_points;
  trace_.sensor_spikes += faults.spikes;
  trace_.sensor_empty_scans += faults.empty_scans;
  input_.points_R = points_R_;
  input_.goal_R = pose_.R_WR.transpose() * (scene.goal_position_W - pose_.position_W);
  input_.time_s = time_s_;
  input_.position_W = pose_.position_W;
  input_.R_WR = pose_.R_WR;
  input_.speed_mps = speed_mps_;

  const auto started = std::chrono::steady_clock::now();
  try {
    avoider_.Step(input_, &output_);
  } catch (const std::exception& e) {
    if (options_.observer) options_.observer->OnStep(input_, nullptr, e.what());
    trace_.error = std::string("avoider '") + std::string(avoider_.name()) +
                   "' failed at t=" + std::to_string(time_s_) + " s: " + e.what();
    return Finish(EpisodeOutcome::kError);
  }
  const auto elapsed = std::chrono::steady_clock::now() - started;
  if (options_.observer) options_.observer->OnStep(input_, &output_, {});

  // d_obs as the robot can know it, from its own scan (not the simulator's ground truth).
  const double sensed_clearance_m = obstacle_distance_.DistanceFromCentre(points_R_) - radius_m;
  const MotionCommand command =
      ComputeMotionCommand(output_.direction_R, sensed_clearance_m, radius_m, law_,
                           output_.speed_mps.value_or(std::numeric_limits<double>::infinity()));
  const Eigen::Vector3d direction_W = pose_.R_WR * output_.direction_R;

  if (trace_.rows.empty()) {
    for (const DebugField& field : output_.debug) trace_.debug_names.emplace_back(field.name);
  }
  TraceRow& row = trace_.rows.emplace_back();
  row.time_s = time_s_;
  row.position_W = pose_.position_W;
  row.heading_W = pose_.heading_W();
  row.goal_direction_W = UnitOrZero(scene.goal_position_W - pose_.position_W);
  row.direction_W = direction_W;
  row.speed_mps = command.speed_mps;
  row.turn_rate_radps = command.turn_rate_radps;
  row.clearance_m = clearance_m_;
  row.sensed_clearance_m = sensed_clearance_m;
  row.compute_time_us = std::chrono::duration<double, std::micro>(elapsed).count();
  row.status = static_cast<int>(output_.status);
  row.sensed_points = static_cast<int>(points_R_.size());
  // Toward an obstacle: moving straight along the chosen direction, the robot would touch an
  // obstacle before it had covered the distance to the goal (or the sensor's range, if less).
  // Bounding by the goal distance keeps the enclosing walls of a closed scene, which every
  // direction meets eventually, from counting.
  const double lookahead_m =
      std::min(scene.sensor.range_m, (scene.goal_position_W - pose_.position_W).norm());
  row.toward_obstacle = world_.collision().SweptSphereCollides(
      pose_.position_W, pose_.position_W + lookahead_m * direction_W, radius_m);
  row.debug.reserve(trace_.debug_names.size());
  for (size_t k = 0; k < trace_.debug_names.size(); ++k) {
    // An avoider whose record changes shape mid-episode gets NaN for the missing fields.
    row.debug.push_back(k < output_.debug.size() ? output_.debug[k].value
                                                 : std::numeric_limits<double>::quiet_NaN());
  }

  // The last period is cut at the time limit, so an episode never runs past it.
  const double period_s = std::min(scene.control_period_s, time_limit_s_ - time_s_);
  const double translation_m = command.speed_mps * period_s;
  const double turn_rad = command.turn_rate_radps * period_s;
  const int substeps =
      std::max({1,
                static_cast<int>(
                    std::ceil(translation_m / (options_.max_substep_translation_radii * radius_m))),
                static_cast<int>(std::ceil(turn_rad / options_.max_substep_turn_rad))});
  const double dt_s = period_s / substeps;
  for (int k = 0; k < substeps; ++k) {
    const RobotPose next = AdvancePose(pose_, command, direction_W, law_.kind, dt_s);
    // The integrator moves in straight chords, so the capsule of each chord is the exact swept
    // volume of the simulated motion.
    // On a collision the episode ends at the end of the colliding sub-step, and its end
    // position is the last collision-free pose (the start of that sub-step).
    if (world_.collision().SweptSphereCollides(pose_.position_W, next.position_W, radius_m)) {
      time_s_ += dt_s;
      trace_.min_clearance_m = std::min(trace_.min_clearance_m, 0.0);
      return Finish(EpisodeOutcome::kCollision);
    }
    trace_.path_length_m += (next.position_W - pose_.position_W).norm();
    pose_ = next;
    time_s_ += dt_s;
    trace_.left_bounds |= !scene.bounds_W.contains(pose_.position_W);
    clearance_m_ = world_.collision().Clearance(pose_.position_W, radius_m);
    trace_.min_clearance_m = std::min(trace_.min_clearance_m, clearance_m_);
    if (ReachedGoal()) return Finish(EpisodeOutcome::kSuccess);
  }
  speed_mps_ = command.speed_mps;
}

EpisodeTrace RunEpisode(SimulatedWorld& world, Avoider& avoider, const EpisodeOptions& options) {
  EpisodeSimulation simulation(world, avoider, options);
  while (!simulation.done()) simulation.Step();
  return simulation.TakeTrace();
}

}  // namespace oabench
