#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <numbers>
#include <span>
#include <utility>
#include <vector>

#include "algorithms/orm/case5_line.h"
#include "algorithms/orm/covered_cones.h"
#include "algorithms/orm/direction_combination.h"
#include "algorithms/orm/motion_constraints.h"
#include "algorithms/orm/subspaces.h"

namespace oabench::orm {

// The result of the direction stage (thesis 3.3.3, spec section 4).
struct DirectionSolution {
  Eigen::Vector3d direction_R = Eigen::Vector3d::UnitX();         // u_sol, unit
  int case_number = 1;                                            // 1..5
  bool free_directions_exist = true;                              // SD not empty
  Eigen::Vector3d target_direction_R = Eigen::Vector3d::UnitX();  // u_t, unit
  // Per subspace (index = Subspace): u_dom (unit; meaningful when has_points), whether the
  // subspace holds points, whether u_t lies in its set SnD^G, and whether its boundary was
  // empty so u_dom came from the no-boundary rule (the tube rule, see DirectionSolver).
  std::array<Eigen::Vector3d, 4> u_dom = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX(),
                                          Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX()};
  std::array<bool, 4> has_points = {false, false, false, false};
  std::array<bool, 4> target_in_subspace_set = {false, false, false, false};
  std::array<bool, 4> boundary_empty = {false, false, false, false};
  std::array<int, 4> point_count = {0, 0, 0, 0};
  // Cones the boundary search kept per subspace (the others lie inside their neighbours' union:
  // covered_cones.h); 0 where the subspace was not searched.
  std::array<int, 4> boundary_cone_count = {0, 0, 0, 0};
  int used_points = 0;     // points that gave a constraint
  int beyond_target_points = 0;  // left out: farther than the target plus R (Options)
  int close_points = 0;          // constraining points inside the security zone, d <= R + Ds
  // Case 5's line was turned away from the target's side (Case5Sign::kTargetUnlessBlocked).
  bool case5_reversed = false;
  int skipped_points = 0;  // non-finite points and points at the centre
};

// The direction stage of the ORM (thesis 3.3, spec sections 3 and 4): motion constraints per
// point, the four subspace sets, u_dom per subspace, and the five cases.
//
// How it computes (spec section 4b): the S2 cones of each subspace are rasterised on a
// latitude-longitude grid of directions into one bitset row per elevation row, one azimuth
// interval per cone and row, widest cones first; a cone's row is skipped when the columns the
// cone can reach there are all covered already (exact: it could add nothing). The union of the S1
// sets of a subspace G is Side(G) n (union of the D+ half-spaces), whose complement outside Side(G)
// is the convex cone K_G = {v : v.nD_i <= 0}; only the extreme nD_i (a convex hull in a gnomonic
// chart centred on -u_t) are kept, exactly. The boundary cells nearest the reference direction are
// found by a pruned outward walk, and each is refined analytically (the nearest cone-circle points,
// circle-circle and circle-plane intersections among the constraints that pass through the cell's
// neighbourhood); from the winner the boundary is followed circle by circle with each circle's
// exact optimum (ArcOptimum), so u_dom is not quantised to the grid, also where the objective is
// flat. Whether SD is empty is decided on the grid's cell centres. The boundary search (raster,
// refinement, ArcOptimum) leaves out the cones found inside the union of their neighbours'
// cones (covered_cones.h): about two in three in a closed room, with the union, its raster
// cells and ArcOptimum's answers unchanged; the refinement's nearest circles are then taken
// among the cones kept.
//
// No boundary (the tube ambiguity of spec section 4): when G's cones cover every direction
// outside G's S1 sets, the cones are shrunk by the smallest common angle that opens a boundary,
// and the normal rule then picks the opening itself. Equivalently u_dom^G = the direction outside
// G's S1 sets that minimises |depth_G(v)|, depth_G(v) = max_i (gamma_i - angle(v, u_o,i)) (ties:
// nearest the reference direction). The same formula also covers the rarer empty boundary
// whose cones leave every S1-free direction uncovered (then the cones grow instead).
//
// Solve() reuses its buffers: no allocation in steady state once the largest point count has
// been seen.
class DirectionSolver {
 public:
  struct Options {
    // Raster resolution. The refinement makes u_dom exact where the raster finds the right
    // boundary piece; the resolution bounds the smallest free region SD and the smallest
    // boundary gap the raster can see.
    double grid_resolution_rad = 2.0 * std::numbers::pi / 180.0;
    // Compute u_dom for every subspace that holds points (for the debug record), not only for
    // the subspaces the case uses.
    bool all_subspaces = true;
    // The raster's skip of rows a cone cannot add to (its reachable columns there are covered
    // already): exact, only faster; off gives the plain per-row raster (tests compare the two).
    bool coarse_raster = true;
    // Leave out of the boundary search the cones found inside the union of their neighbours'
    // cones (covered_cones.h): the union, the raster and ArcOptimum's answers are the same; the
    // refinement then picks its nearest circles among the kept cones, which can move u_dom where
    // more than 24 circles pass near a cell (tests/orm/covered_cones_test.cc compares on/off).
    bool drop_covered_cones = true;
    // The cell of the neighbour grid of that test: the sector size, so that each sector's point
    // lies in its sector's cell.
    double neighbour_cell_rad = 3.0 * std::numbers::pi / 180.0;
    // The defaults below are the thesis' literal rules; OrmAvoider chooses its own (its README).
    // Which sensed points constrain the motion (docs/orm3d-method.md section 4, "Which points
    // constrain the motion"): every point (false), or only the points no farther than the target
    // plus R (true, the rule of the public 2D ORM), so that walls behind the target constrain
    // nothing.
    bool only_points_nearer_than_target = false;
    // Which constraints decide whether SD is empty, and so whether each u_dom is the boundary
    // direction nearest the target or nearest the heading (eq. 3.19, "the robot navigates among
    // close obstacles"): every constraining point (false), or only the points inside the
    // security zone, d <= R + Ds (true); with no such point SD is not empty.
    bool free_directions_from_close_points = false;
    // The subspaces from the target and the world's vertical alone (true;
    // SubspacePlanes::FromTargetAndVertical) or with the thesis' plane A of the robot (false).
    bool level_subspaces = false;
    // Case 5's sign and centring (case5_line.h).
    Case5Sign case5_sign = Case5Sign::kTarget;
    double case5_centring = 0.0;
  };

  DirectionSolver();
  explicit DirectionSolver(const Options& options);

  // points_R: obstacle points in the robot frame (non-finite ones and ones at the centre are
  // skipped and counted). target_R: the target point (goal or sub goal), robot frame.
  // point_cells: empty, or per point its cell of the covered-cone test's grid (CoveredCones::
  // CellOf), e.g. SectorMatrix::occupied_sectors() when neighbour_cell_rad is the sector size;
  // then only the kept cones get their spherical coordinates. Throws std::invalid_argument when
  // it is neither empty nor one valid cell per point. up_R: the world's vertical in the robot
  // frame (unit), for Options::level_subspaces; a robot that never rolls has it near e_z.
  void Solve(std::span<const Eigen::Vector3d> points_R, const Eigen::Vector3d& target_R,
             double radius_m, double security_distance_m, DirectionSolution* out,
             std::span<const int> point_cells = {},
             const Eigen::Vector3d& up_R = Eigen::Vector3d::UnitZ());

  const Options& options() const { return options_; }
  // The subspace planes of the last Solve().
  const SubspacePlanes& planes() const { return planes_; }
  // Cones of the last Solve() that shape the subspace unions: every cone, less the contained
  // ones where they were dropped (only the no-boundary rule, whose depth scan costs per cone,
  // drops them; the raster skips their rows anyway).
  int shape_cone_count() const {
    int count = 0;
    for (int g = 0; g < 4; ++g) {
      count += static_cast<int>(pruned_[g] ? shape_members_[g].size() : members_[g].size());
    }
    return count;
  }
  // The constraints of the last Solve(), in the order of the points that gave one.
  std::span<const MotionConstraint> constraints() const {
    return {constraints_.data(), static_cast<size_t>(constraint_count_)};
  }

 private:
  struct ConeData {
    double theta, psi, sin_psi, cos_psi;  // spherical coordinates of u_o
    double cos_near_lo, cos_near_hi;      // cos(gamma + near), cos(gamma - near)
  };
  struct Candidate {
    Eigen::Vector3d v;
    double score;     // dot with the reference direction
    int circle = -1;  // a constraint whose cone circle carries v
    int other = -1;   // a second one (v at an intersection), or -1
  };
  // A point of one cone circle in ComputeArcOptimum: its direction w in the circle's plane,
  // (cos phi, sin phi) times a positive factor, and w's PseudoAngle (pseudo_angle.h).
  struct ArcPoint {
    double key;
    Eigen::Vector2d w;
  };
  struct Interval {
    ArcPoint start, end;  // start.key <= end.key
    int owner;            // the constraint (or -1: a plane) that bounds it
  };

  // Fills shape_members_[G] with G's cones less those found contained in another cone of G
  // (among neighbours in point order and G's widest cones): such a cone changes neither the
  // union, its boundary, nor the maximum depth, so dropping it is exact. Its S1 set is kept.
  // Once per Solve() and subspace.
  void PruneSubspace(int subspace);
  // Marks the cells of G's cone union in bits_[G]. Cones go widest first, and a row is skipped
  // when the columns the cone can reach there are covered already (Options::coarse_raster).
  void Rasterise(const std::vector<int>& members, std::vector<uint64_t>* bits);
  // The extreme normals of the cone {v : v . nD_i <= 0} over `members` (one subspace's points).
  void BuildHull(const std::vector<int>& members, const Eigen::Vector3d& u_t,
                 std::vector<Eigen::Vector3d>* hull);
  bool InSideOf(int subspace, const Eigen::Vector3d& v) const;
  // v outside every S1 of subspace G (closure with tolerance `tol`).
  bool InFree1(int subspace, const Eigen::Vector3d& v, double tol) const;
  // Moves v onto a boundary plane of G's S1-free region when that lands inside it.
  bool ProjectIntoFree1(int subspace, Eigen::Vector3d* v) const;
  bool Covered(int subspace, int row, int col) const {
    return (bits_[subspace][row * words_ + (col >> 6)] >> (col & 63)) & 1;
  }
  bool IsBoundaryCell(int subspace, int row, int col) const;
  // A cell centre outside every cone of the given coverage bitsets (null: none) and outside the
  // S1 sets given by each subspace's hull normals.
  bool FindFreeDirection(const std::array<const std::vector<uint64_t>*, 4>& coverage,
                         const std::array<std::vector<Eigen::Vector3d>, 4>& hulls) const;
  // Whether SD holds a direction, over the points Options::free_directions_from_close_points
  // says.
  bool FreeDirectionsExist(double security_zone_m, const Eigen::Vector3d& u_t);
  // Cases 1-5 from the u_dom, with case 5's sign and centring by the Options.
  void CombineDirections(const Eigen::Vector3d& u_t, double security_distance_m, double radius_m,
                         DirectionSolution* out) const;
  // u_dom of one subspace by the normal rule; false when G has no boundary.
  bool NearestBoundary(int subspace, const Eigen::Vector3d& reference, Eigen::Vector3d* u_dom);
  bool RefineCell(int subspace, const Eigen::Vector3d& v_c, const Eigen::Vector3d& reference,
                  Candidate* best);
  // Exact nearest point to the reference on one cone circle of G, over the parts of that circle
  // that lie in no other cone of G and in no S1 of G. Returns false when none is left. Within one
  // NearestBoundary call (one subspace, one reference) each circle's answer is computed once
  // (ComputeArcOptimum) and then recalled: the fall-backs of nearby cells and the boundary walk
  // ask for the same circles again.
  bool ArcOptimum(int subspace, int circle, const Eigen::Vector3d& reference, Candidate* out);
  bool ComputeArcOptimum(int subspace, int circle, const Eigen::Vector3d& reference,
                         Candidate* out);
  Eigen::Vector3d LeastDepth(int subspace, const Eigen::Vector3d& reference);
  double Depth(int subspace, const Eigen::Vector3d& v, std::span<const int> cones) const;
  Eigen::Vector3d CellDirection(int row, int col) const { return cell_dir_[row * cols_ + col]; }
  // The azimuth and elevation of constraint `index`'s axis, for the raster.
  void SetSphericalCoordinates(int index);

  Options options_;
  int rows_ = 0;
  int cols_ = 0;
  double row_step_ = 0.0;
  double col_step_ = 0.0;
  double near_rad_ = 0.0;
  double window_rad_ = 0.0;
  std::vector<double> row_sin_, row_cos_, row_inv_cos_, row_tan_;
  // Coverage: per subspace one bitset of words_ 64-bit words per grid row; valid_ has the bits
  // of real columns set.
  int words_ = 0;
  std::vector<uint64_t> valid_;
  std::array<std::vector<uint64_t>, 4> bits_;
  std::vector<uint64_t> mask_;  // scratch: the columns one cone can reach
  std::vector<int> order_;      // scratch: G's cones, widest first
  std::vector<Eigen::Vector3d> cell_dir_;

  SubspacePlanes planes_;
  std::vector<MotionConstraint> constraints_;
  std::vector<ConeData> cones_;
  int constraint_count_ = 0;
  std::array<std::vector<int>, 4> members_;        // every constraint, per subspace
  std::array<std::vector<int>, 4> shape_members_;  // G's cones less contained ones (PruneSubspace)
  // G's cones less those inside the union of their neighbours (CoveredCones): the cones of the
  // raster, the refinement and ArcOptimum.
  std::array<std::vector<int>, 4> boundary_members_;
  CoveredCones covered_cones_;
  std::vector<int> cone_cell_;  // per constraint: its cell of covered_cones_' grid
  std::array<bool, 4> rasterised_ = {false, false, false, false};
  std::array<bool, 4> pruned_ = {false, false, false, false};
  std::array<std::vector<Eigen::Vector3d>, 4> hull_normals_;
  // The points inside the security zone, per subspace and all together, their cones' union and
  // their S1 hulls (Options::free_directions_from_close_points).
  std::array<std::vector<int>, 4> close_members_;
  std::vector<int> close_all_;
  std::vector<uint64_t> close_bits_;
  std::array<std::vector<Eigen::Vector3d>, 4> close_hulls_;
  // Scratch.
  std::vector<Eigen::Vector2d> chart_;
  std::vector<int> chart_order_;
  std::vector<int> hull_index_;
  std::vector<int> near_cones_;
  std::vector<Eigen::Vector3d> near_planes_;
  std::vector<Eigen::Vector3d> refined_cells_;
  std::vector<Candidate> cell_candidates_;
  std::vector<int> active_;
  std::vector<double> prune_cos_;
  std::vector<std::pair<double, int>> generators_;
  std::vector<Interval> arc_covered_;
  struct ArcKey {
    double key;  // an interval's start.key
    int index;   // into arc_covered_
  };
  std::vector<ArcKey> arc_order_;          // arc_covered_ in the order of their start keys
  std::vector<ArcKey> arc_order_scratch_;  // StableSortByKey's working space
  std::vector<ArcPoint> arc_roots_;
  // ArcOptimum's answers per circle, valid in the NearestBoundary call whose arc_epoch_ they hold.
  struct ArcAnswer {
    uint32_t epoch = 0;
    bool found = false;
    Candidate candidate{};
  };
  std::vector<ArcAnswer> arc_answers_;
  uint32_t arc_epoch_ = 0;
};

}  // namespace oabench::orm
