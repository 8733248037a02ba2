#include "algorithms/mrpt/holonomic_bridge.h"

#include <algorithm>
#include <cmath>

namespace oabench::mrpt_adapter {

namespace {

// What a trace shows for "nothing sensed above (below) within the footprint".
constexpr double kReportedClearanceCap_m = 100.0;

// MRPT's horizontal choice as a robot-frame unit direction.
Eigen::Vector3d HorizontalChoice(HolonomicEngine& engine, const AvoiderInput& input,
                                 const AdapterParameters& parameters, std::vector<double>* scan,
                                 HolonomicStep* step) {
  const HorizontalScanOptions options{static_cast<int>(parameters.sectors),
                                      parameters.reference_distance_m,
                                      input.robot.radius_m + parameters.slice_margin_m};
  // The footprint F = R + margin, as for the vertical clearance: a 3 deg scan can leave a corner
  // between its rays just outside the sphere's own disc (the thesis' two doorways: a sweep of R
  // passed it and the robot touched it at 0.002 m/s).
  step->slice_points =
      BuildHorizontalScan(input.points_R, step->frame,
                          input.robot.radius_m + parameters.footprint_margin_m, options, scan);
  // MRPT's methods divide by the obstacle distance (VFF: 1 / d): keep contact finite.
  for (double& value : *scan) value = std::max(value, 1e-6);

  const double x = input.goal_R.dot(step->frame.forward_R) / parameters.reference_distance_m;
  const double y = input.goal_R.dot(step->frame.left_R) / parameters.reference_distance_m;
  const double length = std::hypot(x, y);
  const double cut = length > 1.0 ? 1.0 / length : 1.0;
  engine.Navigate(*scan, x * cut, y * cut, &step->answer);
  const double angle = step->answer.direction_rad;
  return std::isfinite(angle) ? DirectionOfAngle(step->frame, angle) : step->frame.forward_R;
}

}  // namespace

void RunHolonomicStep(HolonomicEngine& engine, const AvoiderInput& input,
                      const AdapterParameters& parameters, std::vector<double>* scan,
                      HolonomicStep* step, AvoiderOutput* output) {
  step->frame = MakeHorizontalFrame(input.R_WR);
  const Eigen::Vector3d horizontal_R = HorizontalChoice(engine, input, parameters, scan, step);
  if (parameters.mrpt_speed_cap != 0.0 && std::isfinite(step->answer.speed)) {
    output->speed_mps = std::clamp(step->answer.speed, 0.0, 1.0) * input.robot.max_speed_mps;
  }
  if (parameters.vertical_component == 0.0) {
    step->clearance = {0.0, 0.0};
    step->vertical = {input.goal_R.dot(step->frame.up_R), 0.0, 0.0};
    output->direction_R = horizontal_R;
    return;
  }
  step->clearance = MeasureVerticalClearance(input.points_R, step->frame, input.robot.radius_m,
                                             parameters.footprint_margin_m);
  output->direction_R = ComposeDirection(step->frame, horizontal_R, input.goal_R, step->clearance,
                                         parameters.vertical_security_distance_m, &step->vertical);
}

void AppendAdapterDebug(const HolonomicStep& step, AvoiderOutput* output) {
  output->debug.push_back({"slice_points", static_cast<double>(step.slice_points)});
  output->debug.push_back({"altitude_error_m", step.vertical.altitude_error_m});
  output->debug.push_back(
      {"clearance_above_m", std::min(step.clearance.above_m, kReportedClearanceCap_m)});
  output->debug.push_back(
      {"clearance_below_m", std::min(step.clearance.below_m, kReportedClearanceCap_m)});
  output->debug.push_back({"vertical_limit", step.vertical.limit});
  output->debug.push_back({"vertical_share", step.vertical.share});
}

}  // namespace oabench::mrpt_adapter
