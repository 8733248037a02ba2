#pragma once

#include <algorithm>
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "algorithms/orm/motion_constraints.h"

namespace oabench::orm {

// Finds the S2 cones of one subspace that lie inside the union of their neighbours' cones, so
// that the boundary search (raster, refinement, ArcOptimum) can leave them out: such a cone adds
// no direction to the union and no piece to its boundary.
//
// Why it pays: a 3 deg sector matrix puts a point in every sector of a wall, and neighbouring
// sectors give cones 3 deg apart with nearly the same half-angle, so most cones are covered by
// the four around them (two in three in the closed rooms of issue 6's scenes). The boundary search
// costs per cone and per call (the raster per cone and row, ArcOptimum and RefineCell per cone and
// circle or cell).
//
// The test (exact, with margins). Cone j (axis u_j, half-angle g_j) grown by kGrowRad is covered
// by neighbours k shrunk by kShrinkRad when the arcs of its circle that lie inside them cover the
// circle and each neighbour holds u_j: each neighbour then holds the whole slice of cone j over
// its arc (the union of the great-circle segments from the arc's points to u_j). A neighbour
// narrower than 90 deg is convex, so it holds each segment whose ends it holds; a wider one has
// a convex free cap around -u_k, and a segment runs away from -u_j, so from that cap too once
// the axes are at most pi - (g_j + kGrowRad) apart (the radius of the cap j leaves free), which
// is tested. The circle is cut into 8 arcs of 45 deg in the frame (east, north) at u_j, two per
// neighbour (those beside its direction); an arc is held by a neighbour that holds both of its
// ends, provided the part of the circle outside that neighbour (one connected arc, around the
// point farthest from it) is at least 45 deg long, so that it cannot lie between the two ends.
// Every point of the grown cone then lies at least kShrinkRad inside a neighbour, far above the
// raster's and ArcOptimum's rounding (FastAcos's 7e-5 rad the largest): the union, its raster
// cells and its boundary are the same without the covered cones.
//
// Which cones may cover which (so that no cone is left out on the strength of another left out
// whose own covers are gone): levels of the neighbour grid's cells. Level 1: (row + column) odd,
// tested against the 4 cells beside it; level 2: row and column odd, against the 4 cells
// diagonal to it; levels 3 and 4: the same among the cells with row and column even, at twice
// the distance; the cells with row and column divisible by 4 are always kept. A cone's covers
// lie at higher levels, so each cone left out is covered by cones that are kept or that are
// left out only for covers of a higher level still, and the union of the kept cones is the
// union of all (a point of a grown cone lies inside a shrunk cover, so inside the grown cover
// too: the margins do not add up along the chain). Up to 15 in 16 cones can go out; the test
// looks at 4 neighbours per cone, each a few dot products.
//
// Neighbours come from a grid of cells of `cell_rad` (the sector size: then a sector's point
// lies in its sector's cell, and the cells beside it hold the neighbouring sectors' points),
// one cover per cell: of two cones in one cell only the later can cover others (both are
// tested), which only costs cones that might have gone out.
class CoveredCones {
 public:
  explicit CoveredCones(double cell_rad);

  // The grid cell of a unit direction with azimuth theta in [-pi, pi] and elevation psi in
  // [-pi / 2, pi / 2] (radians), rounded to the nearest cell centre (the sector matrix's sector
  // centres, theta = pi - i step, psi = pi / 2 - j step) by truncation of non-negative numbers.
  // Cells are numbered as SectorMatrix numbers its sectors, Index(i, j) = i * columns + j (i the
  // azimuth, j the elevation), so on a grid of the sector size a sector's index is its cell.
  int CellOf(double theta_rad, double psi_rad) const {
    constexpr double kPi = std::numbers::pi;
    const int row =
        std::min(static_cast<int>((kPi / 2 - psi_rad) * inv_cell_rad_ + 0.5), rows_ - 1);
    int col = static_cast<int>((kPi - theta_rad) * inv_cell_rad_ + 0.5);
    col = col >= cols_ ? col - cols_ : col;
    return Cell(std::max(row, 0), std::clamp(col, 0, cols_ - 1));
  }
  int cell_count() const { return rows_ * cols_; }

  // Fills `kept` with the members (indices into `constraints`, one subspace) that are not found
  // covered, in `members` order. cells[i] = CellOf(u_o of constraint i).
  void Filter(std::span<const MotionConstraint> constraints, std::span<const int> cells,
              std::span<const int> members, std::vector<int>* kept);

  // Growth and shrink margins of the test (radians).
  static constexpr double kGrowRad = 2e-4;
  static constexpr double kShrinkRad = 2e-4;

 private:
  // Row: elevation (0 at psi = pi / 2); column: azimuth (0 at theta = pi).
  int Cell(int row, int col) const { return col * rows_ + row; }

  // Which neighbours may cover a cell's cone: pattern 0 the 4 cells beside, 1 the 4 diagonal
  // (at the level's distance), -1 none (the cone is kept).
  struct CellNeighbours {
    int pattern = -1;
    int cells[4] = {0, 0, 0, 0};  // counter-clockwise from east (0) or north-east (1)
  };
  static constexpr int kLevels = 4;

  // Whether the cones of the cell's 4 neighbours cover cone `index`, each its two arcs.
  template <int kPattern>
  bool CoveredBy(std::span<const MotionConstraint> constraints, int index,
                 const CellNeighbours& neighbours) const;

  double inv_cell_rad_;
  int rows_ = 0;
  int cols_ = 0;
  // Per cell, its cone in the current Filter() call (owner_), valid when stamp_ matches.
  std::vector<int> owner_;
  std::vector<uint32_t> stamp_;
  uint32_t epoch_ = 0;
  std::vector<CellNeighbours> cells_;  // per cell
};

}  // namespace oabench::orm
