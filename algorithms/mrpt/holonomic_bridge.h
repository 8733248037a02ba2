#pragma once

// The one place where an oabench step meets an MRPT holonomic method (through
// holonomic_engine.h: no MRPT header reaches this tree). Included by the adapters' .cc files.

#include <vector>

#include "algorithms/avoider.h"
#include "algorithms/mrpt/adapter_parameters.h"
#include "algorithms/mrpt/holonomic_engine.h"
#include "algorithms/mrpt/horizontal_scan.h"
#include "algorithms/mrpt/vertical_component.h"

namespace oabench::mrpt_adapter {

// The last step's frame, MRPT's answer and the vertical component's decision.
struct HolonomicStep {
  EngineAnswer answer;
  HorizontalFrame frame;
  int slice_points = 0;
  VerticalClearance clearance{0.0, 0.0};
  VerticalStep vertical;
};

// One step of an MRPT peer:
//   1. the horizontal scan of the slice |p . up| <= R + slice_margin_m, for a disc of radius
//      R + footprint_margin_m, into `scan`;
//   2. MRPT's method (`navigate()` with unit speed and obstacle range) on it, the target being
//      the goal's horizontal part over the reference distance, cut to length 1 (a target
//      beyond the scan's horizon lies on it); its angle becomes a horizontal unit direction
//      (the heading's horizontal part when MRPT returns a non-finite angle);
//   3. with `vertical_component`, ComposeDirection() adds the climb or descent toward the
//      goal's altitude, limited by MeasureVerticalClearance(); without it the horizontal
//      direction is the answer.
// Writes the unit direction to `output->direction_R` and, with `mrpt_speed_cap`, MRPT's own
// speed (its desiredSpeed x the top speed) to `output->speed_mps`, a cap on the motion law's.
void RunHolonomicStep(HolonomicEngine& engine, const AvoiderInput& input,
                      const AdapterParameters& parameters, std::vector<double>* scan,
                      HolonomicStep* step, AvoiderOutput* output);

// The debug fields every peer records (README.md, "Status and debug record"), after its own.
void AppendAdapterDebug(const HolonomicStep& step, AvoiderOutput* output);

}  // namespace oabench::mrpt_adapter
