#include "algorithms/orm/decision_map.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "algorithms/orm/subspaces.h"

namespace oabench::orm {

void BuildDecisionMap(const OrmAvoider& avoider, const Eigen::Vector3d& goal_R, double radius_m,
                      double security_distance_m, const DecisionMapOptions& options,
                      DecisionMap* out) {
  const int rows = static_cast<int>(std::lround(std::numbers::pi / options.cell_size_rad));
  if (rows < 2 || std::abs(rows * options.cell_size_rad - std::numbers::pi) > 1e-9) {
    throw std::invalid_argument("BuildDecisionMap: cell_size_rad must divide pi");
  }
  const int columns = 2 * rows;
  const double step = options.cell_size_rad;
  out->rows = rows;
  out->columns = columns;
  out->cell_size_rad = step;
  const int cells = rows * columns;
  out->range_m.assign(cells, std::numeric_limits<double>::infinity());
  out->s1.assign(cells, 0);
  out->s2.assign(cells, 0);
  out->boundary.assign(cells, 0);

  // The sub goal stage, as the avoider left it.
  out->goal_R = goal_R;
  out->selection = avoider.selection();
  const SubgoalSelector& selector = avoider.selector();
  out->candidates.clear();
  const auto positions = selector.candidates();
  const auto kinds = selector.candidate_kinds();
  for (size_t k = 0; k < positions.size(); ++k) {
    const bool tried = static_cast<int>(k) < selector.tried_count();
    out->candidates.push_back({positions[k], kinds[k], tried,
                               tried && selector.candidate_reachable(static_cast<int>(k))});
  }

  // The direction stage again, for its constraints (the avoider keeps its solver private).
  DirectionSolver solver(avoider.solver_options());
  const SectorMatrix& sectors = avoider.sectors();
  solver.Solve(sectors.points(), avoider.selection().target_R, radius_m, security_distance_m,
               &out->solution, sectors.occupied_sectors(), avoider.last_up_R());
  const DirectionSolution& own = avoider.solution();
  out->matches_avoider = out->solution.case_number == own.case_number &&
                         (out->solution.direction_R - own.direction_R).norm() < 1e-12;
  const SubspacePlanes& planes = solver.planes();
  const auto constraints = solver.constraints();
  out->constraints_per_subspace = {0, 0, 0, 0};
  for (const MotionConstraint& c : constraints) ++out->constraints_per_subspace[c.subspace];

  for (int r = 0; r < rows; ++r) {
    const double psi = std::numbers::pi / 2 - (r + 0.5) * step;
    for (int c = 0; c < columns; ++c) {
      const double theta = std::numbers::pi - (c + 0.5) * step;
      const Eigen::Vector3d v(std::cos(psi) * std::cos(theta), std::cos(psi) * std::sin(theta),
                              std::sin(psi));
      const int cell = r * columns + c;
      const auto [i, j] = sectors.SectorOf(v);
      out->range_m[cell] = sectors.range(i, j);
      const bool left = planes.IsLeft(v);
      std::uint8_t s1 = 0;
      std::uint8_t s2 = 0;
      for (const MotionConstraint& constraint : constraints) {
        const std::uint8_t bit = static_cast<std::uint8_t>(1u << constraint.subspace);
        if (constraint.InS2(v)) s2 |= bit;
        // InS1 (planes.IsLeft(v) == left && InDPlus(v)) with IsLeft(v) computed once per cell.
        if (left == constraint.left && constraint.InDPlus(v)) s1 |= bit;
      }
      out->s1[cell] = s1;
      out->s2[cell] = s2;
    }
  }
  // S_bound^G: in G's S2 union, in no S1 of G, next to a cell outside G's S2 union (4-neighbours;
  // azimuth wraps, and a polar row's neighbour across the pole is the opposite column).
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const int cell = r * columns + c;
      const std::uint8_t inside = out->s2[cell] & ~out->s1[cell];
      if (!inside) continue;
      std::uint8_t outside_next = 0;
      const int left_c = (c + 1) % columns;
      const int right_c = (c + columns - 1) % columns;
      const int across = (c + columns / 2) % columns;
      outside_next |= ~out->s2[r * columns + left_c];
      outside_next |= ~out->s2[r * columns + right_c];
      outside_next |= ~out->s2[(r > 0 ? r - 1 : 0) * columns + (r > 0 ? c : across)];
      outside_next |=
          ~out->s2[(r + 1 < rows ? r + 1 : rows - 1) * columns + (r + 1 < rows ? c : across)];
      out->boundary[cell] = inside & outside_next & 0x0f;
    }
  }
}

}  // namespace oabench::orm
