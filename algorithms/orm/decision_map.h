#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <numbers>
#include <vector>

#include "algorithms/orm/direction_solver.h"
#include "algorithms/orm/orm_avoider.h"
#include "algorithms/orm/subgoal_selector.h"

namespace oabench::orm {

// The angular representation of one ORM decision, as the thesis draws it (figs. 3.11-3.18):
// per cell of an azimuth x elevation grid of directions (robot frame), the matrix M's range,
// and per subspace whether the cell lies in an S1 set, in an S2 cone and on the boundary
// S_bound^G (eq. 3.18: on the boundary of the union of G's S2 cones and in no S1 of G); plus the
// sub goal selection and the direction stage's answer. For plots and debugging only: it is
// computed on demand, from the avoider's public state after a step.
struct DecisionMap {
  // Cell (r, c), index r * columns + c, is centred on elevation pi/2 - (r + 1/2) step and
  // azimuth pi - (c + 1/2) step: azimuth pi..-pi across, elevation pi/2..-pi/2 down.
  int rows = 0;
  int columns = 0;
  double cell_size_rad = 0.0;
  std::vector<double> range_m;  // range of M's sector holding the cell centre, +inf when empty
  // Bit g (g = Subspace: TL 1, TR 2, DL 4, DR 8) set when the cell centre is in G's set.
  std::vector<std::uint8_t> s1;
  std::vector<std::uint8_t> s2;
  std::vector<std::uint8_t> boundary;

  Eigen::Vector3d goal_R = Eigen::Vector3d::UnitX();
  TargetSelection selection;  // target_R, kind, ...
  // The candidate sub goals in tried order (the first `tried` were tested).
  struct Candidate {
    Eigen::Vector3d position_R;
    TargetKind kind;
    bool tried;
    bool reachable;
  };
  std::vector<Candidate> candidates;
  DirectionSolution solution;  // u_t, u_dom per subspace, u_sol, the case
  std::array<int, 4> constraints_per_subspace = {0, 0, 0, 0};
  // The direction stage solved again on the avoider's sector points gives the avoider's own
  // answer (u_sol and case): false would mean the map does not show the decision taken.
  bool matches_avoider = true;
};

struct DecisionMapOptions {
  double cell_size_rad = 2.0 * std::numbers::pi / 180.0;  // must divide pi
};

// The map of the avoider's last Step(), whose input had goal `goal_R` and robot radius
// `radius_m`; `security_distance_m` is the avoider's Ds. Solves the direction stage again (on
// sectors().points() and selection().target_R, with a DirectionSolver of its own) for the
// constraints, then classifies every cell: O(cells x constraints).
void BuildDecisionMap(const OrmAvoider& avoider, const Eigen::Vector3d& goal_R, double radius_m,
                      double security_distance_m, const DecisionMapOptions& options,
                      DecisionMap* out);

}  // namespace oabench::orm
