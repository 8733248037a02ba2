#include "algorithms/orm/covered_cones.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace oabench::orm {
namespace {
constexpr double kPi = std::numbers::pi;
// cos and sin of the margins by their series (exact in double precision for angles this small:
// the next terms are below 1e-24), so that they are compile-time constants.
constexpr double CosSmall(double x) { return 1.0 - x * x / 2.0 + x * x * x * x / 24.0; }
constexpr double SinSmall(double x) { return x - x * x * x / 6.0 + x * x * x * x * x / 120.0; }
constexpr double kCosGrow = CosSmall(CoveredCones::kGrowRad);
constexpr double kSinGrow = SinSmall(CoveredCones::kGrowRad);
constexpr double kCosShrink = CosSmall(CoveredCones::kShrinkRad);
constexpr double kSinShrink = SinSmall(CoveredCones::kShrinkRad);
static_assert(CoveredCones::kGrowRad < 1e-3 && CoveredCones::kShrinkRad < 1e-3);
// cos^2(22.5 deg): the part of the circle outside a neighbour must reach 22.5 deg either side of
// its farthest point (45 deg in all) for two covered ends to imply a covered 45 deg arc.
constexpr double kCos2HalfArc = 0.5 * (1.0 + std::numbers::sqrt2 / 2);
constexpr double kSqrtHalf = std::numbers::sqrt2 / 2;

// The directions phi = 45 e deg (e = 0 east, 2 north, 4 west, 6 south) in the frame (east,
// north) at a cone's axis.
constexpr double kEndCos[8] = {1.0, kSqrtHalf, 0.0, -kSqrtHalf, -1.0, -kSqrtHalf, 0.0, kSqrtHalf};
constexpr double kEndSin[8] = {0.0, kSqrtHalf, 1.0, kSqrtHalf, 0.0, -kSqrtHalf, -1.0, -kSqrtHalf};

// The 4 neighbours of a pattern, as (row, column) offsets: grid rows run south (row + 1: psi
// falls) and columns west (col + 1: theta falls). Neighbour n lies toward end 2 n (beside: east,
// north, west, south) or 2 n + 1 (diagonal: north-east, north-west, south-west, south-east).
constexpr int kOffsets[2][4][2] = {{{0, -1}, {-1, 0}, {0, 1}, {1, 0}},
                                   {{-1, -1}, {-1, 1}, {1, 1}, {1, -1}}};
}  // namespace

CoveredCones::CoveredCones(double cell_rad) : inv_cell_rad_(1.0 / cell_rad) {
  if (!(cell_rad > 0.0 && cell_rad <= kPi / 4)) {
    throw std::invalid_argument("CoveredCones: cell_rad must be in (0, pi/4], got " +
                                std::to_string(cell_rad));
  }
  rows_ = static_cast<int>(std::lround(kPi / cell_rad)) + 1;
  cols_ = static_cast<int>(std::lround(2.0 * kPi / cell_rad));
  const int cells = rows_ * cols_;
  owner_.assign(cells, -1);
  stamp_.assign(cells, 0);
  // Level 1: (row + column) odd, the 4 cells beside; level 2: row and column odd, the 4 cells
  // diagonal; then the same on the cells with row and column even, at twice the distance.
  std::vector<int> level(cells, kLevels + 1);
  std::vector<int> scale_of(cells, 1);  // the distance to a cell's covers, in cells
  cells_.assign(cells, CellNeighbours{});
  for (int row = 0; row < rows_; ++row) {
    for (int col = 0; col < cols_; ++col) {
      int r = row, c = col, scale = 1;
      for (int base = 0; base < kLevels; base += 2, r >>= 1, c >>= 1, scale <<= 1) {
        const int pattern = (r + c) & 1 ? 0 : (r & 1 ? 1 : -1);
        if (pattern < 0) continue;
        level[Cell(row, col)] = base + 1 + pattern;
        cells_[Cell(row, col)].pattern = pattern;
        scale_of[Cell(row, col)] = scale;
        break;
      }
    }
  }
  // A cover must lie on the grid and come from a higher level (with an odd column count, the
  // wrap would otherwise pair cells of one level); a cell without 4 such neighbours is kept.
  for (int cell = 0; cell < cells; ++cell) {
    CellNeighbours& n = cells_[cell];
    if (n.pattern < 0) continue;
    const int row = cell % rows_;
    const int col = cell / rows_;
    for (int m = 0; m < 4; ++m) {
      const int r = row + scale_of[cell] * kOffsets[n.pattern][m][0];
      const int c = ((col + scale_of[cell] * kOffsets[n.pattern][m][1]) % cols_ + cols_) % cols_;
      if (r < 0 || r >= rows_ || level[Cell(r, c)] <= level[cell]) {
        n.pattern = -1;
        break;
      }
      n.cells[m] = Cell(r, c);
    }
  }
}

template <int kPattern>
bool CoveredCones::CoveredBy(std::span<const MotionConstraint> constraints, int index,
                             const CellNeighbours& neighbours) const {
  const MotionConstraint& j = constraints[index];
  // At the poles the frame (east, north) is not defined.
  const double x = j.u_o.x(), y = j.u_o.y(), z = j.u_o.z();
  const double h2 = x * x + y * y;
  if (!(h2 > 1e-12)) return false;
  const double inv_h = 1.0 / std::sqrt(h2);
  const double h = h2 * inv_h;
  // The grown circle of j: q(phi) = A u_j + B (cos phi east + sin phi north), A = cos(g_j +
  // grow), B = sin(g_j + grow); q . u_k = A d + B (cos phi t_x + sin phi t_y), d = u_j . u_k.
  const double a = j.cos_gamma * kCosGrow - j.sin_gamma * kSinGrow;
  const double b = j.sin_gamma * kCosGrow + j.cos_gamma * kSinGrow;
  if (!(b > 1e-6)) return false;  // the grown cone would hold every direction
  const double inv_b = 1.0 / b;
  for (int n = 0; n < 4; ++n) {
    const int cell = neighbours.cells[n];
    if (stamp_[cell] != epoch_) return false;  // no cone of this call there
    const MotionConstraint& k = constraints[owner_[cell]];
    // Cone k shrunk: v . u_k > cos(g_k - shrink); u_j itself must lie inside.
    const double inner = k.cos_gamma * kCosShrink + k.sin_gamma * kSinShrink;
    const double d = j.u_o.dot(k.u_o);
    if (!(d > inner)) return false;
    // A wide k (not convex) holds a slice of j when the angle between the axes is at most pi -
    // (g_j + grow), the radius of the cap j leaves free: d >= cos of it = -A. (Along a slice's
    // radius the distance to k's free cap is then smallest at one of its ends, the circle or
    // u_j, both tested.)
    if (k.gamma_rad > kPi / 2 && !(d >= -a)) return false;
    const double t_x = (x * k.u_o.y() - y * k.u_o.x()) * inv_h;                      // . east
    const double t_y = h * k.u_o.z() - z * (x * k.u_o.x() + y * k.u_o.y()) * inv_h;  // . north
    // q(phi) inside k where cos phi t_x + sin phi t_y > tau.
    const double tau = (inner - a * d) * inv_b;
    if (tau < 0.0) {
      const double rho2 = t_x * t_x + t_y * t_y;
      if (tau * tau > rho2) return true;  // every point of the circle is inside (-rho > tau)
      if (tau * tau > rho2 * kCos2HalfArc) return false;  // too little of the circle outside
    }
    // Its two arcs: the ends toward it and 45 deg either side inside.
    const int toward = 2 * n + kPattern;
    for (const int e : {(toward + 7) & 7, toward, (toward + 1) & 7}) {
      if (!(kEndCos[e] * t_x + kEndSin[e] * t_y > tau)) return false;
    }
  }
  return true;
}

void CoveredCones::Filter(std::span<const MotionConstraint> constraints, std::span<const int> cells,
                          std::span<const int> members, std::vector<int>* kept) {
  kept->clear();
  if (++epoch_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    epoch_ = 1;
  }
  for (int index : members) {
    stamp_[cells[index]] = epoch_;
    owner_[cells[index]] = index;
  }
  for (int index : members) {
    const CellNeighbours& neighbours = cells_[cells[index]];
    const bool covered = neighbours.pattern == 0   ? CoveredBy<0>(constraints, index, neighbours)
                         : neighbours.pattern == 1 ? CoveredBy<1>(constraints, index, neighbours)
                                                   : false;
    if (!covered) kept->push_back(index);
  }
}

}  // namespace oabench::orm
