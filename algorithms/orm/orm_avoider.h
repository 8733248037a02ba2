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
    // new candidate. keep_subgoal = 0 gives the thesis' memoryless re-selection. The default
    // margin, 20 R (6 m), is more than any sub goal of these scenes is nearer the goal than
    // another: the kept sub goal stays until reached or unreachable, so that candidates that
    // appear and vanish from step to step (a cup's inside, a door seen obliquely) cannot take it
    // in turn.
    double keep_subgoal = 1.0;
    double subgoal_margin_radii = 20.0;
    // A candidate with a sensed point closer than R is not a target (the robot does not fit
    // there; README-selector.md). 0: the literal candidate rule.
    double subgoal_fit = 1.0;
    // The same fit rule for edge candidates (a place a diameter beside an edge point can still
    // hold a sensed point, behind a dropped return). 0: only gap candidates are tested.
    double subgoal_fit_edges = 1.0;
    // An empty sector with an occupied one beyond it is a hole in a surface (a dropped return)
    // and gives no edge candidate. 0: every empty neighbour is free space (the literal rule).
    double edge_skips_holes = 1.0;
    // Which points constrain the motion (docs/orm3d-method.md section 4): 1, every sensed point
    // (the thesis' literal rule); 0, only those no farther than the target plus R.
    double all_points_constrain = 0.0;
    // Which points decide whether free directions exist (eq. 3.19's "among close obstacles"):
    // 1, only the points inside the security zone R + Ds; 0, every constraining point.
    double free_directions_from_close_points = 1.0;
    // 1: the subspaces from the target and the world's vertical (they do not turn with the
    // robot); 0: the thesis' eq. 3.4, whose plane A is the robot's own x-z plane.
    double level_subspaces = 1.0;
    // Case 5's sign (case5_line.h): 1, toward the target; 0, toward the sum of the four u_dom
    // (the 2D ORM's bisector of the boundaries).
    double case5_toward_target = 1.0;
    // With case5_toward_target: a line whose sweep for Ds touches a sensed point is turned
    // toward the sum of the four u_dom instead.
    double case5_blocked_turns = 1.0;
    // Case 5's centring: the share of the four u_dom's sum across the line added to it (0: the
    // line of eq. 3.30 itself).
    double case5_centring = 0.5;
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
  const Parameters& parameters() const { return parameters_; }
  // The direction stage's settings, and the world's vertical in the robot frame it was last
  // given: what BuildDecisionMap() needs to solve the last step again.
  const orm::DirectionSolver::Options& solver_options() const { return solver_.options(); }
  const Eigen::Vector3d& last_up_R() const { return last_up_R_; }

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
  Eigen::Vector3d last_up_R_ = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d previous_target_W_ = Eigen::Vector3d::Zero();
  orm::TargetKind previous_kind_ = orm::TargetKind::kEdgeCandidate;
};

}  // namespace oabench
