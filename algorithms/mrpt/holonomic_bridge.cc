#include "algorithms/mrpt/holonomic_bridge.h"

#include <algorithm>
#include <cmath>

namespace oabench::mrpt_adapter {

void DescribeScanParameters(ParameterTable& table, double* sectors, double* reference_distance_m,
                            double* slice_half_height_m) {
  table.Integer("sectors", sectors, 8, 3600,
                "N: sectors of the horizontal polar scan given to MRPT (2 pi / N each)");
  table.Real("reference_distance_m", reference_distance_m, 0.1, 1e3,
             "the scan's unit (m): MRPT sees distances over this, capped at 1");
  table.Real("slice_half_height_m", slice_half_height_m, 0.0, 1e3,
             "points within this height (m) of the robot's centre form the horizontal slice");
}

void RunHolonomicStep(HolonomicEngine& engine, const AvoiderInput& input,
                      const HorizontalScanOptions& options, std::vector<double>* scan,
                      HolonomicStep* step, AvoiderOutput* output) {
  step->frame = MakeHorizontalFrame(input.R_WR);
  step->slice_points =
      BuildHorizontalScan(input.points_R, step->frame, input.robot.radius_m, options, scan);
  // MRPT's methods divide by the obstacle distance (VFF: 1 / d): keep contact finite.
  for (double& value : *scan) value = std::max(value, 1e-6);

  const double x = input.goal_R.dot(step->frame.forward_R) / options.reference_distance_m;
  const double y = input.goal_R.dot(step->frame.left_R) / options.reference_distance_m;
  const double length = std::hypot(x, y);
  const double cut = length > 1.0 ? 1.0 / length : 1.0;
  engine.Navigate(*scan, x * cut, y * cut, &step->answer);
  const double angle = step->answer.direction_rad;
  output->direction_R =
      std::isfinite(angle) ? DirectionOfAngle(step->frame, angle) : step->frame.forward_R;
}

}  // namespace oabench::mrpt_adapter
