#pragma once

#include <cstdint>
#include <ostream>
#include <string_view>

#include "environments/plan_cache.h"
#include "environments/reference_planner.h"
#include "environments/scene.h"
#include "environments/simulated_world.h"
#include "experiments/episode_recording.h"
#include "metrics/episode_metrics.h"
#include "metrics/episode_trace.h"

namespace oabench {

// The scene's reference path and the facts the metrics need beyond the trace.
struct EpisodeReference {
  ReferencePath path;  // path.solved == false: the scene is unsolvable for the planner
  EpisodeContext context;
};

// The reference path with the default planner settings (ReferencePlannerSettings{}, the same
// for every episode of a scene, whatever the episode's seed), from `cache` or planned and stored
// there on first use; and the metrics' context: the reference length to the goal region
// (plan length - goal tolerance), the scene's v_max and motion-law Ds, the goal, and whether the
// straight line to the goal is blocked.
EpisodeReference PrepareEpisodeReference(const SimulatedWorld& world,
                                         const PlanCache& cache = PlanCache::Default());

// The result of one episode as `oabench episode --json` prints it, one JSON object: the fields
// of docs/contract.md, then every other metric of metrics/README.md, the reference's
// status, planner and length, and the avoider's parameters as it ran (`parameter.KEY`, as
// `oabench step --json` has them). reference_length_m and path_length_ratio are null for a
// scene the planner found unsolvable.
void WriteEpisodeJson(const Scene& scene, std::string_view avoider,
                      const ParameterValues& parameters, std::uint64_t seed,
                      const MotionLawParameters& law,
                      const EpisodeTrace& trace, const EpisodeReference& reference,
                      std::ostream& out);

// The same, as one human-readable line (and the error, if any).
void WriteEpisodeText(const Scene& scene, std::string_view avoider, const EpisodeTrace& trace,
                      std::ostream& out);

}  // namespace oabench
