#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string_view>
#include <vector>

#include "algorithms/avoider.h"
#include "algorithms/obstacle_distance.h"
#include "environments/robot_motion.h"
#include "environments/simulated_world.h"
#include "metrics/episode_trace.h"

namespace oabench {

// Sees every control step's avoider call: what the avoider was given and what it answered (or
// the message it threw). `oabench episode --record` uses one to keep the inputs for replay.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // `output` is null when the avoider threw (then `error` holds its message).
  virtual void OnStep(const AvoiderInput& input, const AvoiderOutput* output,
                      std::string_view error) = 0;
};

struct EpisodeOptions {
  std::uint64_t seed = 0;                          // seeds the sensor's noise and dropout
  std::optional<MotionLawKind> motion_law;         // overrides the scene's `control.motion_law`
  std::optional<ObstacleDistanceFrom> d_obs_from;  // overrides the scene's `control.d_obs`
  std::optional<double> time_limit_s;              // overrides the scene's `time_limit`
  std::optional<bool> slow_down;                   // overrides the scene's `control.slow_down`
  // Integration sub-steps: each moves at most this share of the robot radius and turns at most
  // max_substep_turn_rad, so the polyline of sub-steps (which the collision check sweeps
  // exactly) follows the commanded arc closely.
  double max_substep_translation_radii = 0.25;
  double max_substep_turn_rad = 5.0 * 3.14159265358979323846 / 180.0;
  // Called after each avoider call, outside the timed part; not owned. Null: none.
  StepObserver* observer = nullptr;
};

// One closed-loop episode, a control step at a time (for benchmarks, replays and the runner).
class EpisodeSimulation {
 public:
  // Resets the avoider and places the robot at the scene's start. The world and the avoider must
  // outlive the simulation.
  EpisodeSimulation(SimulatedWorld& world, Avoider& avoider, const EpisodeOptions& options);

  // True once the episode has an outcome.
  bool done() const { return done_; }
  // One control step: sense, avoid, motion law, integrate and check in sub-steps. No-op when done.
  void Step();

  const EpisodeTrace& trace() const { return trace_; }
  EpisodeTrace TakeTrace() { return std::move(trace_); }

 private:
  void Finish(EpisodeOutcome outcome);
  bool ReachedGoal() const;

  SimulatedWorld& world_;
  Avoider& avoider_;
  EpisodeOptions options_;
  MotionLawParameters law_;
  ObstacleDistanceEstimator obstacle_distance_;  // the law's d_obs from the scan
  double time_limit_s_;
  std::mt19937_64 rng_;
  RobotPose pose_;
  double time_s_ = 0.0;
  double speed_mps_ = 0.0;
  double clearance_m_ = 0.0;
  bool done_ = false;
  std::vector<Eigen::Vector3d> points_R_;
  AvoiderInput input_;
  AvoiderOutput output_;
  EpisodeTrace trace_;
};

// Runs one closed-loop episode: sense (Bullet rays) -> avoid -> motion law -> integrate in
// sub-steps -> check each sub-step's swept sphere (FCL), until the goal is within tolerance
// (success), a collision, the time limit (timeout), or the avoider throws or breaks its contract
// (error, with the message). Never throws for anything the avoider does.
EpisodeTrace RunEpisode(SimulatedWorld& world, Avoider& avoider, const EpisodeOptions& options);

}  // namespace oabench
