#pragma once

#include <ostream>

#include "metrics/episode_trace.h"

namespace oabench {

// Whether a trace holds the avoider's compute time per step. `oabench episode --trace` keeps it;
// a suite's traces are results, written again byte for byte by a re-run, so they leave it out
// and the suite writes it apart (WriteStepTimesCsv, experiments/suite_timings.h).
enum class ComputeTimeColumn { kKept, kLeftOut };

// Writes a trace as CSV, a row per control step: time_s, position (x_m, y_m, z_m), heading,
// desired direction (world frame), v, w, true and sensed clearance, the avoider's compute time
// (unless left out), its status, the number of sensed points, then the avoider's debug fields by
// name.
void WriteTraceCsv(const EpisodeTrace& trace, std::ostream& out,
                   ComputeTimeColumn compute_time = ComputeTimeColumn::kKept);

// The avoider's compute time per step: time_s, compute_time_us.
void WriteStepTimesCsv(const EpisodeTrace& trace, std::ostream& out);

}  // namespace oabench
