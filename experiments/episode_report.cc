#include "experiments/episode_report.h"

#include <algorithm>
#include <optional>

#include "experiments/json_writer.h"

namespace oabench {

void WriteEpisodeJson(const Scene& scene, std::string_view avoider,
                      const ParameterValues& parameters, std::uint64_t seed,
                      const MotionLawParameters& law,
                      const EpisodeTrace& trace, const EpisodeReference& reference,
                      std::ostream& out) {
  const EpisodeMetrics metrics = ComputeEpisodeMetrics(trace, reference.context);
  JsonObjectWriter json(out);
  json.String("outcome", ToString(trace.outcome))
      .String("avoider", avoider)
      .String("scene", scene.name)
      .String("scene_file", scene.file)
      .Unsigned("seed", seed)
      .String("motion_law", ToString(law.kind))
      .String("d_obs", ToString(law.d_obs_from))
      .Number("time_s", metrics.time_s)
      .Integer("steps", metrics.steps)
      .Number("path_length_m", metrics.path_length_m)
      .Number("mean_speed_mps", metrics.mean_speed_mps)
      .Number("min_clearance_m", metrics.min_clearance_m)
      .Number("final_goal_distance_m", (trace.end_position_W - scene.goal_position_W).norm());
  json.Number("reference_length_m", reference.context.reference_length_m)
      .Number("path_length_ratio", metrics.efficiency.path_length_ratio)
      .Number("oscillation", metrics.oscillation_headline())
      .Number("goal_deviation_max_deg", metrics.goal_deviation_max_deg)
      .Number("toward_obstacle_fraction", metrics.safety.toward_obstacle_fraction)
      .Number("step_time_us_mean", metrics.step_time_us_mean)
      .Number("step_time_us_p99", metrics.step_time_us_p99);
  // Beyond the contract: every other metric of metrics/README.md.
  json.String("reference_status", reference.path.solved ? "solved" : "unsolvable")
      .String("reference_planner", reference.path.planner)
      .Number("reference_plan_length_m",
              reference.path.solved ? std::optional<double>(reference.path.length_m) : std::nullopt)
      .Number("time_to_goal_s", metrics.efficiency.time_to_goal_s)
      .Number("barn_score", metrics.efficiency.barn_score)
      .Number("inside_security_distance_fraction", metrics.safety.inside_security_distance_fraction)
      .Integer("azimuth_reversals", metrics.oscillation.azimuth_reversals)
      .Integer("elevation_reversals", metrics.oscillation.elevation_reversals)
      .Number("direction_change_deg_per_step", metrics.oscillation.direction_change_deg_per_step)
      .Number("direction_change_deg_per_m", metrics.oscillation.direction_change_deg_per_m)
      .Number("high_frequency_turn_fraction", metrics.oscillation.high_frequency_turn_fraction)
      .Number("goal_deviation_mean_deg", metrics.goal.deviation_mean_deg)
      .Number("goal_deviation_beyond_45_fraction", metrics.goal.beyond_45_deg_fraction)
      .Number("goal_deviation_beyond_90_fraction", metrics.goal.beyond_90_deg_fraction)
      .Number("progress_after_detour_m", metrics.goal.progress_after_detour_m)
      .Bool("progressed_after_detour", metrics.goal.progressed_after_detour)
      .Bool("left_bounds", trace.left_bounds)
      .Integer("sensor_faults", trace.sensor_nan_points + trace.sensor_inf_points +
                                    trace.sensor_spikes + trace.sensor_empty_scans)
      .Integer("sensor_nan_points", trace.sensor_nan_points)
      .Integer("sensor_inf_points", trace.sensor_inf_points)
      .Integer("sensor_spikes", trace.sensor_spikes)
      .Integer("sensor_empty_scans", trace.sensor_empty_scans)
      .Number("step_time_us_p50", metrics.compute.p50_us)
      .Number("step_time_us_max", metrics.compute.max_us);
  // The avoider's every parameter as it ran (defaults and --set), as `oabench step --json` names
  // them, so that a result says how to reproduce it.
  for (const auto& [key, value] : parameters) json.Number("parameter." + key, value);
  if (trace.outcome == EpisodeOutcome::kError) json.String("error", trace.error);
}

EpisodeReference PrepareEpisodeReference(const SimulatedWorld& world, const PlanCache& cache) {
  const Scene& scene = world.scene();
  EpisodeReference reference;
  reference.path = CachedReferencePath(scene, world.collision(), ReferencePlannerSettings{}, cache);
  EpisodeContext& context = reference.context;
  if (reference.path.solved) {
    // The robot succeeds on entering the goal ball, and the ball is free (the goal is a valid
    // state), so the shortest path into it is the shortest path to its centre minus its radius.
    context.reference_length_m = std::max(0.0, reference.path.length_m - scene.goal_tolerance_m);
  }
  context.max_speed_mps = scene.motion.max_speed_mps;
  context.security_distance_m = scene.motion.security_distance_m;
  context.goal_position_W = scene.goal_position_W;
  context.straight_line_blocked = world.collision().SweptSphereCollides(
      scene.start_position_W, scene.goal_position_W, scene.robot_radius_m);
  return reference;
}

void WriteEpisodeText(const Scene& scene, std::string_view avoider, const EpisodeTrace& trace,
                      std::ostream& out) {
  const EpisodeMetrics metrics = ComputeEpisodeMetrics(trace);
  out << scene.name << " / " << avoider << ": " << ToString(trace.outcome) << " after "
      << metrics.time_s << " s, " << metrics.steps << " steps, path " << metrics.path_length_m
      << " m, mean speed " << metrics.mean_speed_mps << " m/s, min clearance "
      << metrics.min_clearance_m << " m\n";
  if (trace.outcome == EpisodeOutcome::kError) out << "error: " << trace.error << "\n";
}

}  // namespace oabench
