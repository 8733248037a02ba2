#pragma once

// The one place where an oabench step meets an MRPT holonomic method (through
// holonomic_engine.h: no MRPT header reaches this tree). Included by the adapters' .cc files.

#include <vector>

#include "algorithms/avoider.h"
#include "algorithms/mrpt/holonomic_engine.h"
#include "algorithms/mrpt/horizontal_scan.h"
#include "algorithms/parameters.h"

namespace oabench::mrpt_adapter {

// The parameters every adapter shares, added to `table` (names: sectors, reference_distance_m,
// slice_half_height_m).
void DescribeScanParameters(ParameterTable& table, double* sectors, double* reference_distance_m,
                            double* slice_half_height_m);

// The last step's frame and MRPT's answer.
struct HolonomicStep {
  EngineAnswer answer;
  HorizontalFrame frame;
  int slice_points = 0;
};

// Builds the horizontal scan into `scan`, maps the goal to MRPT's normalised target (the
// goal's horizontal part over the reference distance, cut to length 1 as a target beyond the
// scan's horizon lies on it), runs the MRPT method (`navigate()` with unit speed and obstacle
// range), and writes its desired direction to `output->direction_R` (horizontal, unit; the
// heading's horizontal part when MRPT returns a non-finite angle).
void RunHolonomicStep(HolonomicEngine& engine, const AvoiderInput& input,
                      const HorizontalScanOptions& options, std::vector<double>* scan,
                      HolonomicStep* step, AvoiderOutput* output);

}  // namespace oabench::mrpt_adapter
