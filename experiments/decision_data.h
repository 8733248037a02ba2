#pragma once

#include <Eigen/Core>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

#include "algorithms/avoider.h"
#include "environments/scene.h"
#include "experiments/episode_recording.h"

namespace oabench {

// One decision of an avoider, with what a picture of it needs.
struct DecisionContext {
  const Avoider* avoider = nullptr;  // after the Step() that gave `output`
  const ParameterValues* parameters = nullptr;
  const AvoiderInput* input = nullptr;
  const AvoiderOutput* output = nullptr;
  int step = -1;       // the step's index in its recording; -1 for a point file
  std::string source;  // the recording or point file, for titles
  // The scene's obstacles and the robot's positions so far (null / empty: not drawn).
  const Scene* scene = nullptr;
  std::span<const Eigen::Vector3d> trajectory_W;
  // The ORM map's cell size (rad, must divide pi); 0: orm::DecisionMapOptions' default.
  double map_cell_size_rad = 0.0;
};

// The decision as one JSON object on one line (the format experiments/plots/plot_decision.py
// reads; experiments/RECORDING.md describes it): the input (points, goal, pose), the answer
// (direction, status, debug record), the scene, and the avoider's own intermediate picture:
// for orm the angular map of orm::BuildDecisionMap (key "orm"), for vfh3d its histograms and
// thresholds ("vfh3d"), for potential_field its forces ("potential_field"). Other avoiders get
// the points and the direction only.
void WriteDecisionJson(const DecisionContext& context, std::ostream& out);

}  // namespace oabench
