#include "algorithms/orm/orm_avoider.h"

#include <numbers>

namespace oabench {

namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// The neighbour grid of the solver's covered-cone test takes the sector size: a sector's point
// then lies in its sector's cell, and the 8 cells around hold the neighbouring sectors' points.
orm::DirectionSolver::Options SolverOptions(const OrmAvoider::Parameters& parameters) {
  orm::DirectionSolver::Options options;
  options.neighbour_cell_rad = parameters.sector_size_deg * kRadPerDeg;
  options.only_points_nearer_than_target = parameters.all_points_constrain == 0.0;
  options.free_directions_from_close_points = parameters.free_directions_from_close_points != 0.0;
  options.level_subspaces = parameters.level_subspaces != 0.0;
  options.case5_sign = parameters.case5_toward_target == 0.0 ? orm::Case5Sign::kSubspaceSum
                       : parameters.case5_blocked_turns != 0.0
                           ? orm::Case5Sign::kTargetUnlessBlocked
                           : orm::Case5Sign::kTarget;
  options.case5_centring = parameters.case5_centring;
  return options;
}
}  // namespace

ParameterTable OrmAvoider::Parameters::Describe() {
  ParameterTable table;
  table.Real("sector_size_deg", &sector_size_deg, 0.5, 30.0,
             "size of a sector of the spherical matrix M, deg (thesis: 3)");
  table.Real("security_distance", &security_distance, 1e-3, 10.0,
             "security distance Ds from the robot's surface, m (thesis: 0.6)");
  table.Flag("keep_subgoal", &keep_subgoal,
             "keep the previous sub goal while reachable and within the margin (0: thesis' "
             "memoryless re-selection)");
  table.Real("subgoal_margin_radii", &subgoal_margin_radii, 0.0, 20.0,
             "how much farther from the goal than the best new candidate the kept sub goal may "
             "be, in robot radii");
  table.Flag("subgoal_fit", &subgoal_fit,
             "skip gap candidates closer than R to a sensed point (0: literal rule)");
  table.Flag("subgoal_fit_edges", &subgoal_fit_edges,
             "with subgoal_fit, skip edge candidates closer than R to a sensed point too");
  table.Flag("edge_skips_holes", &edge_skips_holes,
             "an empty sector with an occupied one beyond it (a dropped return) gives no edge "
             "candidate (0: every empty neighbour is free space)");
  table.Flag("all_points_constrain", &all_points_constrain,
             "every sensed point constrains the motion (the thesis' literal rule; 0: only the "
             "points no farther than the target plus R)");
  table.Flag("free_directions_from_close_points", &free_directions_from_close_points,
             "whether free directions exist (u_dom nearest the target) or not (nearest the "
             "heading) is decided by the points inside the security zone R + Ds alone (0: by "
             "every constraining point)");
  table.Flag("level_subspaces", &level_subspaces,
             "left/right and top/down of the target and the world's vertical, whatever the "
             "heading (0: the thesis' eq. 3.4 with the robot's plane A)");
  table.Flag("case5_toward_target", &case5_toward_target,
             "case 5's line points toward the target (0: toward the sum of the four u_dom, the "
             "2D ORM's bisector)");
  table.Flag("case5_blocked_turns", &case5_blocked_turns,
             "with case5_toward_target, a line whose sweep for Ds touches a sensed point turns "
             "toward the sum of the four u_dom");
  table.Real("case5_centring", &case5_centring, 0.0, 2.0,
             "share of the four u_dom's sum across case 5's line added to it (0: the thesis' "
             "line)");
  return table;
}

void OrmAvoider::Parameters::Validate() const { CheckParameterRanges(*this, "orm"); }

OrmAvoider::OrmAvoider() : OrmAvoider(Parameters{}) {}

OrmAvoider::OrmAvoider(const Parameters& parameters)
    : parameters_((parameters.Validate(), parameters)),
      sectors_(parameters.sector_size_deg * kRadPerDeg),
      solver_(SolverOptions(parameters)) {
  selector_.set_require_fit(parameters_.subgoal_fit != 0.0);
  selector_.set_fit_edges(parameters_.subgoal_fit_edges != 0.0);
  selector_.set_skip_holes(parameters_.edge_skips_holes != 0.0);
}

void OrmAvoider::DoReset() {
  // The only memory is the kept sub goal; the rest are buffers, which need no reset.
  has_previous_ = false;
  previous_target_W_.setZero();
  previous_kind_ = orm::TargetKind::kEdgeCandidate;
  selection_ = orm::TargetSelection{};
  solution_ = orm::DirectionSolution{};
  last_up_R_ = Eigen::Vector3d::UnitZ();
}

void OrmAvoider::DoStep(const AvoiderInput& input, AvoiderOutput* output) {
  const double radius_m = input.robot.radius_m;
  sectors_.Build(input.points_R);
  // Target persistence: the previous sub goal, in this step's robot frame, unless the robot has
  // reached it (within R: then the thesis' re-selection picks the next one).
  orm::PreviousTarget previous;
  bool use_previous = false;
  if (has_previous_ && parameters_.keep_subgoal != 0.0) {
    previous.target_R = input.R_WR.transpose() * (previous_target_W_ - input.position_W);
    previous.kind = previous_kind_;
    previous.margin_m = parameters_.subgoal_margin_radii * radius_m;
    use_previous = previous.target_R.norm() > radius_m;
  }
  selector_.Select(sectors_, input.goal_R, radius_m, &selection_,
                   use_previous ? &previous : nullptr);
  has_previous_ = selection_.kind == orm::TargetKind::kGapCandidate ||
                  selection_.kind == orm::TargetKind::kEdgeCandidate;
  if (has_previous_) {
    previous_target_W_ = input.position_W + input.R_WR * selection_.target_R;
    previous_kind_ = selection_.kind;
  }
  // The solver's neighbour grid is the sector grid: each point's sector is its cell.
  last_up_R_ = input.R_WR.transpose() * Eigen::Vector3d::UnitZ();
  solver_.Solve(sectors_.points(), selection_.target_R, radius_m, parameters_.security_distance,
                &solution_, sectors_.occupied_sectors(), last_up_R_);
  output->direction_R = solution_.direction_R;
  if (selection_.kind == orm::TargetKind::kNoneReachable) {
    output->status = AvoiderStatus::kNoReachableTarget;
  }
  auto& debug = output->debug;
  debug.push_back({"case", double(solution_.case_number)});
  debug.push_back({"target_kind", double(static_cast<int>(selection_.kind))});
  debug.push_back({"target_x", selection_.target_R.x()});
  debug.push_back({"target_y", selection_.target_R.y()});
  debug.push_back({"target_z", selection_.target_R.z()});
  debug.push_back({"candidates", double(selection_.candidates)});
  debug.push_back({"candidate_rank", double(selection_.candidate_rank)});
  debug.push_back({"unfit_candidates", double(selection_.unfit_candidates)});
  debug.push_back({"kept_previous", selection_.kept_previous ? 1.0 : 0.0});
  debug.push_back({"tunnel_checks", double(selection_.tunnel_checks)});
  debug.push_back({"free_directions", solution_.free_directions_exist ? 1.0 : 0.0});
  debug.push_back({"close_points", double(solution_.close_points)});
  debug.push_back({"beyond_target_points", double(solution_.beyond_target_points)});
  debug.push_back({"case5_reversed", solution_.case5_reversed ? 1.0 : 0.0});
  static constexpr const char* kUdomNames[4][3] = {{"u_dom_TL_x", "u_dom_TL_y", "u_dom_TL_z"},
                                                   {"u_dom_TR_x", "u_dom_TR_y", "u_dom_TR_z"},
                                                   {"u_dom_DL_x", "u_dom_DL_y", "u_dom_DL_z"},
                                                   {"u_dom_DR_x", "u_dom_DR_y", "u_dom_DR_z"}};
  int in_sets = 0;
  int empty_boundaries = 0;
  for (int g = 0; g < 4; ++g) {
    for (int axis = 0; axis < 3; ++axis) {
      debug.push_back({kUdomNames[g][axis], solution_.u_dom[g][axis]});
    }
    in_sets |= solution_.target_in_subspace_set[g] ? (1 << g) : 0;
    empty_boundaries += solution_.boundary_empty[g];
  }
  // Bit g set when u_t lies in subspace g's set (TL = 1, TR = 2, DL = 4, DR = 8).
  debug.push_back({"target_in_sets", double(in_sets)});
  debug.push_back({"empty_boundaries", double(empty_boundaries)});
  debug.push_back({"sector_points", double(solution_.used_points)});
  debug.push_back({"skipped_points", double(sectors_.skipped_points() + solution_.skipped_points)});
}

}  // namespace oabench
