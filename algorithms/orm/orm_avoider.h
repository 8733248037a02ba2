#pragma once

#include "algorithms/avoider.h"
#include "algorithms/orm/direction_solver.h"
#include "algorithms/orm/sector_matrix.h"
#include "algorithms/orm/subgoal_selector.h"
#include "algorithms/parameters.h"

namespace oabench {

// The 3D Obstacle-Restriction Method (Vikenmark 2006, extending Minguez 2005; spec
// docs/orm3d-method.md): sector matrix -> sub goal selector -> direction stage. It returns
// the direction of motion only; experiments/ applies the shared motion law (spec section 5).
//
// Status: kNoReachableTarget when no target passes the tunnel check (the goal is then used as
// the documented fallback). Memory across steps: the previous sub goal, in the world frame
// (target persistence; Reset() forgets it). An empty SD (no free direction) is the method working
// among close obstacles, not a failure: it shows in the debug record as free_directions = 0.
class OrmAvoider final : public Avoider {
 public:
  struct Parameters {
    double sector_size_deg = 3.0;    // sector size of the matrix M (thesis: 3 deg)
    double security_distance = 0.6;  // Ds, m, from the robot's surface (thesis: 0.6 = 2R)
    // Target persistence (README-selector.md): keep the previous sub goal while its tunnel is
    // POSITIVE and it is at most subgoal_margin_radii * R farther from the goal than the best
    // new candidate. keep_subgoal = 0 gives the thesis' memoryless re-selection.
    double keep_subgoal = 1.0;
    double subgoal_margin_radii = 1.0;
    // A candidate with a sensed point closer than R is not a target (the robot does not fit
    // there; README-selector.md). 0: the literal candidate rule.
    double subgoal_fit = 1.0;
    ParameterTable Describe();
    void Validate() const;
  };

  OrmAvoider();
  explicit OrmAvoider(const Parameters& parameters);
  std::string_view name() const override { return "orm"; }

  // The last step's stages, for tests, plots and benchmarks.
  const orm::SectorMatrix& sectors() const { return sectors_; }
  const orm::SubgoalSelector& selector() const { return selector_; }
  const orm::TargetSelection& selection() const { return selection_; }
  const orm::DirectionSolution& solution() const { return solution_; }

 protected:
  void DoReset() override;
  void DoStep(const AvoiderInput& input, AvoiderOutput* output) override;

 private:
  Parameters parameters_;
  orm::SectorMatrix sectors_;
  orm::SubgoalSelector selector_;
  orm::DirectionSolver solver_;
  orm::TargetSelection selection_;
  orm::DirectionSolution solution_;
  // The previous step's sub goal (world frame) and kind, when it was a gap or edge candidate.
  bool has_previous_ = false;
  Eigen::Vector3d previous_target_W_ = Eigen::Vector3d::Zero();
  orm::TargetKind previous_kind_ = orm::TargetKind::kEdgeCandidate;
};

}  // namespace oabench
