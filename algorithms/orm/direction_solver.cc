#include "algorithms/orm/direction_solver.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "algorithms/orm/direction_fast_math.h"
#include "algorithms/orm/pseudo_angle.h"
#include "algorithms/orm/sphere_geometry.h"
#include "algorithms/orm/stable_sort_by_key.h"

namespace oabench::orm {

namespace {

using sphere::Cross2;
using sphere::FastAcos;
using sphere::IntersectCircles;
using sphere::kPi;
using sphere::NearestCirclePoint;
using sphere::PerpendicularToward;
using sphere::ProjectOntoPlane;
using sphere::SafeAcos;
// Tolerance of the refinement's membership tests: a candidate on a cone circle or on a plane is
// computed to about 1e-15; 1e-10 rad keeps it on "its" boundary without admitting real
// interior points.
constexpr double kOnBoundaryTol = 1e-10;
// Margin of the raster's row skip, in azimuth: above the error of FastAcos (< 7e-5 rad), so the
// column range a cone can reach holds every cell the fine raster marks for it.
constexpr double kCoarseMarginRad = 2e-4;
// Rows of up to this many 64-bit words are tested with the reach mask held in registers.
constexpr int kRegisterWords = 3;
constexpr double kFastAcosErrorRad = 1e-4;  // above FastAcos's 7e-5 rad

}  // namespace

DirectionSolver::DirectionSolver() : DirectionSolver(Options{}) {}

DirectionSolver::DirectionSolver(const Options& options)
    : options_(options), covered_cones_(options.neighbour_cell_rad) {
  const double res = std::clamp(options_.grid_resolution_rad, 0.1 * kPi / 180.0, 10 * kPi / 180.0);
  rows_ = std::max(2, static_cast<int>(std::lround(kPi / res)));
  cols_ = 2 * rows_;
  row_step_ = kPi / rows_;
  col_step_ = 2.0 * kPi / cols_;
  near_rad_ = 2.0 * row_step_;
  window_rad_ = 2.0 * row_step_;
  row_sin_.resize(rows_);
  row_cos_.resize(rows_);
  row_inv_cos_.resize(rows_);
  row_tan_.resize(rows_);
  cell_dir_.resize(static_cast<size_t>(rows_) * cols_);
  for (int j = 0; j < rows_; ++j) {
    const double psi = kPi / 2 - (j + 0.5) * row_step_;
    row_sin_[j] = std::sin(psi);
    row_cos_[j] = std::cos(psi);
    row_inv_cos_[j] = 1.0 / row_cos_[j];  // row centres never lie on a pole
    row_tan_[j] = row_sin_[j] * row_inv_cos_[j];
    for (int k = 0; k < cols_; ++k) {
      const double theta = -kPi + (k + 0.5) * col_step_;
      cell_dir_[j * cols_ + k] = Eigen::Vector3d(row_cos_[j] * std::cos(theta),
                                                 row_cos_[j] * std::sin(theta), row_sin_[j]);
    }
  }
  // One bitset row per grid row and subspace; valid_ masks the bits of real columns.
  words_ = (cols_ + 63) / 64;
  valid_.assign(words_, 0);
  for (int k = 0; k < cols_; ++k) valid_[k >> 6] |= uint64_t{1} << (k & 63);
  mask_.assign(std::max(words_, kRegisterWords), 0);
  for (int g = 0; g < 4; ++g) {
    bits_[g].assign(static_cast<size_t>(rows_) * words_ + kRegisterWords, 0);
  }
  close_bits_.assign(static_cast<size_t>(rows_) * words_ + kRegisterWords, 0);
}

bool DirectionSolver::FreeDirectionsExist(double security_zone_m, const Eigen::Vector3d& u_t) {
  if (!options_.free_directions_from_close_points) {
    return FindFreeDirection({rasterised_[0] ? &bits_[0] : nullptr,
                              rasterised_[1] ? &bits_[1] : nullptr,
                              rasterised_[2] ? &bits_[2] : nullptr,
                              rasterised_[3] ? &bits_[3] : nullptr},
                             hull_normals_);
  }
  close_all_.clear();
  for (int g = 0; g < 4; ++g) {
    close_members_[g].clear();
    for (int index : members_[g]) {
      if (constraints_[index].distance_m <= security_zone_m) close_members_[g].push_back(index);
    }
    close_all_.insert(close_all_.end(), close_members_[g].begin(), close_members_[g].end());
  }
  if (close_all_.empty()) return true;
  // All of them, covered or not: a cone inside its neighbours' union may be the only close one,
  // and with the cells given only the boundary search's cones have their coordinates.
  for (int index : close_all_) SetSphericalCoordinates(index);
  Rasterise(close_all_, &close_bits_);
  for (int g = 0; g < 4; ++g) BuildHull(close_members_[g], u_t, &close_hulls_[g]);
  return FindFreeDirection({&close_bits_, nullptr, nullptr, nullptr}, close_hulls_);
}

void DirectionSolver::CombineDirections(const Eigen::Vector3d& u_t, double security_distance_m,
                                        double radius_m, DirectionSolution* out) const {
  const std::array<bool, 4>& in_set = out->target_in_subspace_set;
  const Eigen::Vector3d sum_side = SubspaceDirectionSum(in_set, out->u_dom, u_t);
  const bool sum_first = options_.case5_sign == Case5Sign::kSubspaceSum;
  out->direction_R =
      CombineSubspaceDirections(in_set, out->u_dom, u_t, sum_first ? sum_side : u_t,
                                &out->case_number);
  out->case5_reversed = false;
  if (out->case_number != 5) return;
  if (options_.case5_sign == Case5Sign::kTargetUnlessBlocked &&
      SweepTouchesAPoint(constraints(), out->direction_R, security_distance_m, radius_m)) {
    out->direction_R =
        CombineSubspaceDirections(in_set, out->u_dom, u_t, sum_side, &out->case_number);
    out->case5_reversed = true;
  }
  out->direction_R = CentredLine(out->direction_R, out->u_dom, options_.case5_centring);
}

void DirectionSolver::PruneSubspace(int g) {
  // Cone i lies inside cone j when angle(u_i, u_j) + gamma_i <= gamma_j, i.e. u_i . u_j >=
  // cos(gamma_j - gamma_i). Candidates for j: i's neighbours in G's point order (the sector
  // matrix gives the points in sensor order, so these are the adjacent sectors) and G's
  // kWidest widest cones (anti-cones of near points contain most of their neighbours). A cone
  // not found contained is kept, which is always exact; ties (identical cones) go to the lower
  // index so that one of them stays.
  constexpr int kWidest = 4;
  constexpr int kNeighbours = 2;
  if (pruned_[g]) return;
  pruned_[g] = true;
  {
    const std::vector<int>& members = members_[g];
    std::vector<int>& shape = shape_members_[g];
    shape.clear();
    const int n = static_cast<int>(members.size());
    std::array<int, kWidest> widest;
    widest.fill(-1);
    for (int index : members) {
      int candidate = index;
      for (int& slot : widest) {
        if (slot < 0 || constraints_[candidate].gamma_rad > constraints_[slot].gamma_rad) {
          std::swap(slot, candidate);
          if (candidate < 0) break;
        }
      }
    }
    auto contains = [&](int j, int i) {
      if (j < 0 || j == i) return false;
      const MotionConstraint& cj = constraints_[j];
      const MotionConstraint& ci = constraints_[i];
      const double slack = cj.gamma_rad - ci.gamma_rad;
      if (slack < 0.0 || (slack == 0.0 && j > i)) return false;
      return ci.u_o.dot(cj.u_o) >= cj.cos_gamma * ci.cos_gamma + cj.sin_gamma * ci.sin_gamma;
    };
    for (int m = 0; m < n; ++m) {
      const int i = members[m];
      bool contained = false;
      for (int d = 1; d <= kNeighbours && !contained; ++d) {
        contained =
            (m >= d && contains(members[m - d], i)) || (m + d < n && contains(members[m + d], i));
      }
      for (int w = 0; w < kWidest && !contained; ++w) contained = contains(widest[w], i);
      if (!contained) shape.push_back(i);
    }
  }
}

namespace {

// Sets the bits lo..hi (0 <= lo <= hi < 64 * words) of a row bitset.
[[gnu::always_inline]] inline void SetBits(uint64_t* row, int lo, int hi) {
  const int wl = lo >> 6;
  const int wh = hi >> 6;
  const uint64_t ml = ~uint64_t{0} << (lo & 63);
  const uint64_t mh = ~uint64_t{0} >> (63 - (hi & 63));
  if (wl == wh) {
    row[wl] |= ml & mh;
    return;
  }
  row[wl] |= ml;
  // Grids of up to 192 columns have at most one whole word between wl and wh; written apart, it
  // is a store, where the loop alone became a call to memset.
  if (wl + 1 < wh) {
    row[wl + 1] = ~uint64_t{0};
    for (int w = wl + 2; w < wh; ++w) row[w] = ~uint64_t{0};
  }
  row[wh] |= mh;
}

// Sets columns k_lo..k_hi of a row bitset of `cols` columns, the range taken around the azimuth
// wrap (k_lo in [-cols, 2 cols), k_hi >= k_lo); a range of cols or more sets the whole row
// (`valid`, `words` words).
[[gnu::always_inline]] inline void SetWrappedColumns(uint64_t* row, int k_lo, int k_hi, int cols,
                                                     const uint64_t* valid, int words) {
  if (k_hi - k_lo + 1 >= cols) {
    for (int w = 0; w < words; ++w) row[w] = valid[w];
    return;
  }
  if (k_lo < 0) {
    k_lo += cols;
    k_hi += cols;
  } else if (k_lo >= cols) {
    k_lo -= cols;
    k_hi -= cols;
  }
  if (k_hi < cols) {
    SetBits(row, k_lo, k_hi);
  } else {
    SetBits(row, k_lo, cols - 1);
    SetBits(row, 0, k_hi - cols);
  }
}

}  // namespace

void DirectionSolver::Rasterise(const std::vector<int>& members, std::vector<uint64_t>* bitset) {
  uint64_t* const bits = bitset->data();
  std::fill(bitset->begin(), bitset->end(), uint64_t{0});
  const int words = words_;
  const int cols = cols_;
  const bool skip = options_.coarse_raster;
  // Widest cones first: they cover most of the union, so the rows of the narrower cones that
  // follow are often covered already and skipped (counting sort on gamma, descending).
  constexpr int kBins = 64;
  std::array<int, kBins + 1> bin_start{};
  auto bin_of = [](double gamma) {
    return std::clamp(kBins - 1 - static_cast<int>(gamma * (kBins / kPi)), 0, kBins - 1);
  };
  for (int index : members) ++bin_start[bin_of(constraints_[index].gamma_rad) + 1];
  for (int b = 0; b < kBins; ++b) bin_start[b + 1] += bin_start[b];
  order_.resize(members.size());
  for (int index : members) order_[bin_start[bin_of(constraints_[index].gamma_rad)]++] = index;

  // Rows 0..north_full - 1 and rows_ - south_full..rows_ - 1 are covered whole already: the
  // rows a cone covers whole are caps around a pole it contains, so these two counters make
  // marking them cost only the rows not yet full.
  int north_full = 0;
  int south_full = 0;
  auto fill_rows = [&](int j0, int j1) {
    for (int j = j0; j <= j1; ++j) {
      for (int w = 0; w < words; ++w) bits[j * words + w] = valid_[w];
    }
  };
  auto set_full_rows = [&](int j0, int j1) {  // rows j0..j1 inclusive
    j0 = std::max(j0, 0);
    j1 = std::min(j1, rows_ - 1);
    if (j0 > j1) return;
    if (j0 <= north_full) {
      fill_rows(north_full, j1);
      north_full = std::max(north_full, j1 + 1);
    } else if (j1 >= rows_ - 1 - south_full) {
      fill_rows(j0, rows_ - 1 - south_full);
      south_full = std::max(south_full, rows_ - j0);
    } else {
      fill_rows(j0, j1);
    }
  };
  const double inv_col_step = 1.0 / col_step_;
  const double inv_row_step = 1.0 / row_step_;
  auto row_of = [&](double psi) { return (kPi / 2 - psi) * inv_row_step - 0.5; };
  // floor and ceil of row coordinates, which lie in (-2 rows_, 2 rows_) (psi within about
  // [-3 pi / 2, 3 pi / 2]), by truncation of a positive number.
  const double row_offset = static_cast<double>(4 * rows_);
  const int irow_offset = 4 * rows_;
  auto floor_row = [&](double x) { return static_cast<int>(x + row_offset) - irow_offset; };
  auto ceil_row = [&](double x) { return irow_offset - static_cast<int>(row_offset - x); };
  // Integer floor of x > -cols_ by truncation of a positive number (no libm call, no branch).
  const double offset = static_cast<double>(2 * cols_);
  const int ioffset = 2 * cols_;
  uint64_t* const mask = mask_.data();
  for (int index : order_) {
    const MotionConstraint& c = constraints_[index];
    const ConeData& cone = cones_[index];
    const double psi_o = cone.psi;
    // A row is touched when |psi - psi_o| <= gamma and covered whole when the row's farthest
    // direction from u_o, at angle pi - |psi + psi_o|, is inside: |psi + psi_o| >= pi - gamma.
    const double open = kPi - c.gamma_rad;
    const int j_top = ceil_row(row_of(std::min(kPi / 2, psi_o + c.gamma_rad)));
    const int j_bottom = floor_row(row_of(std::max(-kPi / 2, psi_o - c.gamma_rad)));
    // Rows with psi >= open - psi_o (north) or psi <= -open - psi_o (south) are full; there are
    // none unless the cone holds a pole (|psi_o| + gamma >= pi / 2; most cones do not).
    int j_full_north = -1;
    int j_full_south = rows_;
    if (std::abs(psi_o) + c.gamma_rad >= kPi / 2 - 1e-9) {
      j_full_north = floor_row(row_of(open - psi_o));
      j_full_south = ceil_row(row_of(-open - psi_o));
      set_full_rows(j_top, std::min(j_full_north, j_bottom));
      set_full_rows(std::max(j_full_south, j_top), j_bottom);
    }
    const int j_lo = std::max({0, j_top, j_full_north + 1, north_full});
    const int j_hi = std::min({rows_ - 1, j_bottom, j_full_south - 1, rows_ - 1 - south_full});
    if (j_lo > j_hi) continue;
    if (!(cone.cos_psi > 1e-12)) {
      // Axis at a pole: every row is a circle at angle |psi - psi_o| from it, all in or all out.
      for (int j = j_lo; j <= j_hi; ++j) {
        if (row_sin_[j] * cone.sin_psi >= c.cos_gamma) set_full_rows(j, j);
      }
      continue;
    }
    // On row j the cone is |dtheta| <= acos(ratio_j), ratio_j = (cos gamma - sin psi_j sin
    // psi_o) / (cos psi_j cos psi_o) = a / cos psi_j - b tan psi_j.
    const double inv_cos_psi_o = 1.0 / cone.cos_psi;
    const double a = c.cos_gamma * inv_cos_psi_o;
    const double b = cone.sin_psi * inv_cos_psi_o;
    // Column coordinate of the axis: column k is centred at (k + 0.5) col_step - pi.
    const double t_axis = (cone.theta + kPi) * inv_col_step - 0.5;
    // The columns every row of this cone can reach: |dtheta| <= asin(sin gamma / cos psi_o)
    // when the cone holds no pole, widened by more than FastAcos's error; a row whose part of
    // that column range is covered already gains nothing from this cone and is skipped (exact:
    // the covered cells are the same as without the skip).
    bool use_mask = skip;
    // Grids of up to kRegisterWords words per row (192 columns: 2 deg and coarser) test a row
    // with the mask in registers; the rows are padded so that reading them whole is safe.
    const bool in_registers = words <= kRegisterWords;
    if (use_mask) {
      const double s = c.sin_gamma * inv_cos_psi_o;
      if (c.gamma_rad < kPi / 2 && s < 1.0) {
        // asin(s) = pi / 2 - acos(s), with FastAcos's error added to the margin.
        const double half =
            (kPi / 2 - FastAcos(s) + kFastAcosErrorRad + kCoarseMarginRad) * inv_col_step;
        int k_lo = ioffset - static_cast<int>(offset - (t_axis - half));
        int k_hi = static_cast<int>(t_axis + half + offset) - ioffset;
        // A fixed-length clear where the row fits the registers (std::fill of a run-time length
        // is a call to memset, once per cone).
        if (in_registers) {
          mask[0] = mask[1] = mask[2] = 0;
        } else {
          std::fill(mask, mask + words, uint64_t{0});
        }
        // A cone narrower than a column that holds no column centre (k_hi < k_lo) covers no
        // cell: the empty mask makes every row "covered already" (found by the orm_step fuzz
        // target).
        if (k_hi >= k_lo) SetWrappedColumns(mask, k_lo, k_hi, cols, valid_.data(), words);
      } else {
        for (int w = 0; w < words; ++w) mask[w] = valid_[w];
      }
    }
    const uint64_t m0 = mask[0];
    const uint64_t m1 = words > 1 ? mask[1] : 0;
    const uint64_t m2 = words > 2 ? mask[2] : 0;
    // Always inlined: three call sites below, and as a call it cost more than the branches the
    // three loops save (callgrind, forest episode: 150 M instructions more).
    auto cover_row = [&](int j) __attribute__((always_inline)) {
      const double ratio = a * row_inv_cos_[j] - b * row_tan_[j];
      if (ratio >= 1.0) return;
      // The half-width in columns (ratios below -1 give pi).
      const double w = FastAcos(ratio) * inv_col_step;
      // k_lo = ceil(t_axis - w), k_hi = floor(t_axis + w); both arguments exceed -cols_.
      const int k_lo = ioffset - static_cast<int>(offset - (t_axis - w));
      const int k_hi = static_cast<int>(t_axis + w + offset) - ioffset;
      if (k_hi >= k_lo) SetWrappedColumns(bits + j * words, k_lo, k_hi, cols, valid_.data(), words);
    };
    // One loop per mode, so that the common one (the row skip, mask in registers) tests a row
    // with three ANDs and nothing else.
    if (use_mask && in_registers) {
      for (int j = j_lo; j <= j_hi; ++j) {
        const uint64_t* row = bits + j * words;
        if (((m0 & ~row[0]) | (m1 & ~row[1]) | (m2 & ~row[2])) != 0) cover_row(j);
      }
    } else if (use_mask) {
      for (int j = j_lo; j <= j_hi; ++j) {
        const uint64_t* row = bits + j * words;
        uint64_t missing = 0;
        for (int w = 0; w < words; ++w) missing |= mask[w] & ~row[w];
        if (missing != 0) cover_row(j);
      }
    } else {
      for (int j = j_lo; j <= j_hi; ++j) cover_row(j);
    }
  }
}

void DirectionSolver::BuildHull(const std::vector<int>& members, const Eigen::Vector3d& u_t,
                                std::vector<Eigen::Vector3d>* hull_out) {
  std::vector<Eigen::Vector3d>& hull = *hull_out;
  hull.clear();
  chart_.clear();
  hull_index_.clear();
  // Gnomonic chart centred on -u_t: every nD has nD . u_t = -sin(angle(u_t, u_o)) < 0, so all
  // lie in the open hemisphere around -u_t, where great circles map to lines and the extreme
  // rays of cone(nD_i) are the vertices of the convex hull of the charted points.
  const Eigen::Vector3d b1 = PerpendicularToward(u_t, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d b2 = u_t.cross(b1);
  chart_.resize(members.size());
  hull_index_.resize(members.size());
  int count = 0;
  for (int index : members) {
    const Eigen::Vector3d& n = constraints_[index].n_D;
    const double depth = -n.dot(u_t);
    if (!(depth > 0.0)) continue;  // degenerate nD = 0: D+ is empty
    const double inv_depth = 1.0 / depth;
    chart_[count] = Eigen::Vector2d(n.dot(b1) * inv_depth, n.dot(b2) * inv_depth);
    hull_index_[count] = index;
    ++count;
  }
  chart_.resize(count);
  hull_index_.resize(count);
  if (count <= 2) {
    for (int index : hull_index_) hull.push_back(constraints_[index].n_D);
    return;
  }
  // Akl-Toussaint filter: a point strictly inside the polygon of the extreme points in eight
  // directions is no hull vertex, so it is dropped before the sort (exact; on a wall's points it
  // leaves a few percent).
  // Extremes of x, x + y, y, y - x, -x, -x - y, -y, x - y (counter-clockwise directions).
  std::array<int, 8> extreme;
  std::array<double, 8> best;
  extreme.fill(0);
  best.fill(-std::numeric_limits<double>::infinity());
  for (int i = 0; i < count; ++i) {
    const double x = chart_[i].x();
    const double y = chart_[i].y();
    const double keys[8] = {x, x + y, y, y - x, -x, -x - y, -y, x - y};
    for (int e = 0; e < 8; ++e) {
      if (keys[e] > best[e]) {
        best[e] = keys[e];
        extreme[e] = i;
      }
    }
  }
  // extreme[] runs counter-clockwise; repeated vertices are merged. With fewer than three
  // distinct vertices the polygon has no interior and nothing is dropped.
  std::array<int, 8> polygon;
  int corners = 0;
  for (int e = 0; e < 8; ++e) {
    if (corners == 0 || chart_[extreme[e]] != chart_[polygon[corners - 1]]) {
      polygon[corners++] = extreme[e];
    }
  }
  while (corners > 1 && chart_[polygon[corners - 1]] == chart_[polygon[0]]) --corners;
  // Each edge P -> Q as a line: X is strictly left of it when ex X.y - ey X.x > c (the cross
  // product (Q - P) x (X - P) > 0, rearranged; a point on an edge is no hull vertex either).
  std::array<double, 8> edge_x, edge_y, edge_c;
  for (int e = 0; e < corners; ++e) {
    const Eigen::Vector2d& p = chart_[polygon[e]];
    const Eigen::Vector2d& q = chart_[polygon[(e + 1) % corners]];
    edge_x[e] = q.x() - p.x();
    edge_y[e] = q.y() - p.y();
    edge_c[e] = edge_x[e] * p.y() - edge_y[e] * p.x();
  }
  chart_order_.resize(count);
  int outside = 0;
  for (int i = 0; i < count; ++i) {
    const double x = chart_[i].x();
    const double y = chart_[i].y();
    bool inside = corners >= 3;
    for (int e = 0; e < corners && inside; ++e) {
      inside = edge_x[e] * y - edge_y[e] * x > edge_c[e];
    }
    if (!inside) chart_order_[outside++] = i;
  }
  chart_order_.resize(outside);
  std::sort(chart_order_.begin(), chart_order_.end(), [&](int a, int b) {
    return chart_[a].x() < chart_[b].x() ||
           (chart_[a].x() == chart_[b].x() && chart_[a].y() < chart_[b].y());
  });
  // Andrew's monotone chain; the hull indices are kept in near_cones_ as scratch.
  std::vector<int>& h = near_cones_;
  const int kept = static_cast<int>(chart_order_.size());
  h.assign(2 * kept, 0);
  int k = 0;
  for (int i = 0; i < kept; ++i) {
    const int p = chart_order_[i];
    while (k >= 2 && Cross2(chart_[h[k - 2]], chart_[h[k - 1]], chart_[p]) <= 0) --k;
    h[k++] = p;
  }
  for (int i = kept - 2, lower = k + 1; i >= 0; --i) {
    const int p = chart_order_[i];
    while (k >= lower && Cross2(chart_[h[k - 2]], chart_[h[k - 1]], chart_[p]) <= 0) --k;
    h[k++] = p;
  }
  for (int i = 0; i < k - 1; ++i) hull.push_back(constraints_[hull_index_[h[i]]].n_D);
  if (hull.empty()) hull.push_back(constraints_[hull_index_[0]].n_D);
}

bool DirectionSolver::InSideOf(int g, const Eigen::Vector3d& v) const {
  return planes_.IsLeft(v) == IsLeftSubspace(static_cast<Subspace>(g));
}

bool DirectionSolver::InFree1(int g, const Eigen::Vector3d& v, double tol) const {
  const double a = v.dot(planes_.n_A);
  const double b = v.dot(planes_.n_B);
  const bool outside_side =
      IsLeftSubspace(static_cast<Subspace>(g)) ? (a <= tol || b <= tol) : (a >= -tol && b >= -tol);
  if (outside_side && tol > 0.0) return true;
  if (tol == 0.0 && !InSideOf(g, v)) return true;
  for (const Eigen::Vector3d& n : hull_normals_[g]) {
    if (v.dot(n) > tol) return false;
  }
  return true;
}

bool DirectionSolver::ProjectIntoFree1(int g, Eigen::Vector3d* v) const {
  auto try_plane = [&](const Eigen::Vector3d& n) {
    Eigen::Vector3d p;
    if (!ProjectOntoPlane(*v, n, &p) || !InFree1(g, p, kOnBoundaryTol)) return false;
    *v = p;
    return true;
  };
  for (const Eigen::Vector3d& n : hull_normals_[g]) {
    if (v->dot(n) > 0.0 && try_plane(n)) return true;
  }
  return try_plane(planes_.n_A) || try_plane(planes_.n_B);
}

bool DirectionSolver::IsBoundaryCell(int g, int row, int col) const {
  if (!Covered(g, row, col)) return false;
  // Neighbours around the azimuth wrap, and across a pole (the cell half a turn away), by a
  // compare and not the % of a run-time divisor (an integer division each).
  const int right = col + 1 == cols_ ? 0 : col + 1;
  const int left = col == 0 ? cols_ - 1 : col - 1;
  const int across = col < cols_ / 2 ? col + cols_ / 2 : col - cols_ / 2;
  const bool open = !Covered(g, row, right) || !Covered(g, row, left) ||
                    (row > 0 ? !Covered(g, row - 1, col) : !Covered(g, 0, across)) ||
                    (row < rows_ - 1 ? !Covered(g, row + 1, col) : !Covered(g, rows_ - 1, across));
  return open && InFree1(g, CellDirection(row, col), 0.0);
}

bool DirectionSolver::FindFreeDirection(
    const std::array<const std::vector<uint64_t>*, 4>& coverage,
    const std::array<std::vector<Eigen::Vector3d>, 4>& hulls) const {
  // Word by word: the cells no subspace's cones cover, then each of those against the S1 sets.
  for (int j = 0; j < rows_; ++j) {
    for (int w = 0; w < words_; ++w) {
      const int at = j * words_ + w;
      uint64_t open = valid_[w];
      for (const std::vector<uint64_t>* bits : coverage) {
        if (bits != nullptr) open &= ~(*bits)[at];
      }
      while (open != 0) {
        const int k = w * 64 + std::countr_zero(open);
        open &= open - 1;
        const Eigen::Vector3d& v = CellDirection(j, k);
        const bool left = planes_.IsLeft(v);
        bool in_s1 = false;
        for (int g = 0; g < 4 && !in_s1; ++g) {
          if (IsLeftSubspace(static_cast<Subspace>(g)) != left) continue;
          for (const Eigen::Vector3d& n : hulls[g]) {
            if (v.dot(n) > 0.0) {
              in_s1 = true;
              break;
            }
          }
        }
        if (!in_s1) return true;
      }
    }
  }
  return false;
}

bool DirectionSolver::RefineCell(int g, const Eigen::Vector3d& v_c, const Eigen::Vector3d& r,
                                 Candidate* best) {
  // Constraints whose circle passes within near_rad_ of the cell. A cone whose circle is
  // farther cannot contain the cell (the cell has an uncovered neighbour closer than near_rad_),
  // so it contains no point of the window either: checking the near cones is exact there.
  near_cones_.clear();
  for (int index : boundary_members_[g]) {
    const double c = v_c.dot(constraints_[index].u_o);
    if (c >= cones_[index].cos_near_lo && c <= cones_[index].cos_near_hi) {
      near_cones_.push_back(index);
    }
  }
  near_planes_.clear();
  const double sin_near = std::sin(near_rad_);
  auto add_plane = [&](const Eigen::Vector3d& n) {
    if (std::abs(v_c.dot(n)) <= sin_near) near_planes_.push_back(n);
  };
  add_plane(planes_.n_A);
  if (!planes_.n_B.isApprox(planes_.n_A)) add_plane(planes_.n_B);
  for (const Eigen::Vector3d& n : hull_normals_[g]) add_plane(n);

  // Candidates come from the kMaxGenerators circles nearest the cell (all of them in all but
  // very dense neighbourhoods); each is verified against every near cone, so no candidate inside
  // a cone is ever accepted.
  constexpr int kMaxGenerators = 24;
  generators_.clear();
  for (int index : near_cones_) {
    const MotionConstraint& c = constraints_[index];
    generators_.push_back({std::abs(FastAcos(v_c.dot(c.u_o)) - c.gamma_rad), index});
  }
  if (static_cast<int>(generators_.size()) > kMaxGenerators) {
    std::nth_element(generators_.begin(), generators_.begin() + kMaxGenerators, generators_.end());
    generators_.resize(kMaxGenerators);
  }
  const double cos_window = std::cos(window_rad_);
  bool found = false;
  int last_blocker = 0;
  auto consider = [&](const Eigen::Vector3d& v, int circle, int other) {
    if (!(v.dot(v_c) >= cos_window)) return;
    const double score = v.dot(r);
    if (found && score <= best->score) return;
    // Strictly inside a cone: angle < gamma - tol, i.e. v . u > cos(gamma - tol).
    auto inside = [&](int index) {
      const MotionConstraint& c = constraints_[index];
      return v.dot(c.u_o) > c.cos_gamma + kOnBoundaryTol * c.sin_gamma;
    };
    const int n = static_cast<int>(near_cones_.size());
    if (n > 0 && inside(near_cones_[last_blocker])) return;
    for (int m = 0; m < n; ++m) {
      if (inside(near_cones_[m])) {
        last_blocker = m;
        return;
      }
    }
    if (!InFree1(g, v, kOnBoundaryTol)) return;
    best->v = v;
    best->score = score;
    best->circle = circle;
    best->other = other;
    found = true;
  };
  Eigen::Vector3d p0, p1;
  const int n_gen = static_cast<int>(generators_.size());
  for (int a = 0; a < n_gen; ++a) {
    const MotionConstraint& ca = constraints_[generators_[a].second];
    const int ia = generators_[a].second;
    consider(NearestCirclePoint(ca.u_o, ca.gamma_rad, r, Eigen::Vector3d::UnitX()), ia, -1);
    consider(NearestCirclePoint(ca.u_o, ca.gamma_rad, v_c, Eigen::Vector3d::UnitX()), ia, -1);
    for (int b = a + 1; b < n_gen; ++b) {
      const MotionConstraint& cb = constraints_[generators_[b].second];
      if (IntersectCircles(ca.u_o, ca.cos_gamma, cb.u_o, cb.cos_gamma, &p0, &p1) == 2) {
        consider(p0, ia, generators_[b].second);
        consider(p1, ia, generators_[b].second);
      }
    }
    for (const Eigen::Vector3d& n : near_planes_) {
      if (IntersectCircles(ca.u_o, ca.cos_gamma, n, 0.0, &p0, &p1) == 2) {
        consider(p0, ia, -1);
        consider(p1, ia, -1);
      }
    }
  }
  if (!found) {
    // Many nearly coincident circles (a dense cluster of points): every candidate of the
    // nearest circles can lie inside another cone. Then take, per generator circle, its exact
    // optimum over its free arcs: points of the boundary, so never a wrong answer, only a
    // costlier one (and only here).
    Candidate on_arc{};
    for (int a = 0; a < n_gen; ++a) {
      if (ArcOptimum(g, generators_[a].second, r, &on_arc) &&
          (!found || on_arc.score > best->score)) {
        *best = on_arc;
        found = true;
      }
    }
  }
  return found;
}

bool DirectionSolver::ArcOptimum(int g, int circle, const Eigen::Vector3d& r, Candidate* out) {
  ArcAnswer& answer = arc_answers_[circle];
  if (answer.epoch != arc_epoch_) {
    answer.epoch = arc_epoch_;
    answer.found = ComputeArcOptimum(g, circle, r, &answer.candidate);
  }
  if (answer.found) *out = answer.candidate;
  return answer.found;
}

bool DirectionSolver::ComputeArcOptimum(int g, int circle, const Eigen::Vector3d& r,
                                        Candidate* out) {
  const MotionConstraint& ci = constraints_[circle];
  const Eigen::Vector3d& u = ci.u_o;
  // v(phi) = cos(gamma) u + sin(gamma) (cos(phi) e1 + sin(phi) e2), phi = 0 nearest to r, so
  // the best point of a set of arcs is the one with the smallest |phi|. A point is held as
  // w = (cos phi, sin phi) times a positive factor, and phi is compared by w's pseudo-angle,
  // which orders points as phi does (also in |phi|): no arc cosine or arctangent per arc.
  const Eigen::Vector3d e1 = PerpendicularToward(u, r);
  const Eigen::Vector3d e2 = u.cross(e1);
  const double cg = ci.cos_gamma;
  const double sg = ci.sin_gamma;
  auto at = [&](const Eigen::Vector2d& w) {
    const Eigen::Vector2d unit = w.normalized();
    return Eigen::Vector3d(cg * u + sg * (unit.x() * e1 + unit.y() * e2)).normalized();
  };
  // The ends of the arc of half-width h around direction c, cos h = t in (-1, 1).
  auto arc_ends = [](const Eigen::Vector2d& c, double t, ArcPoint* lo, ArcPoint* hi) {
    ArcEnds(c, t, &lo->w, &hi->w);
    lo->key = PseudoAngle(lo->w);
    hi->key = PseudoAngle(hi->w);
  };
  const ArcPoint minus_pi{-2.0, {-1.0, 0.0}};
  const ArcPoint plus_pi{2.0, {-1.0, 0.0}};
  arc_covered_.clear();
  for (int j : boundary_members_[g]) {
    if (j == circle) continue;
    const MotionConstraint& cj = constraints_[j];
    // Cone j misses the circle when angle(u, u_j) > gamma + gamma_j: one dot product (the
    // 1e-9 leaves the borderline to the exact test below, which agrees there).
    const double d = u.dot(cj.u_o);
    if (ci.gamma_rad + cj.gamma_rad < kPi && d < cg * cj.cos_gamma - sg * cj.sin_gamma - 1e-9) {
      continue;
    }
    // Cone j nested inside cone i (angle(u, u_j) < gamma - gamma_j) leaves the circle outside
    // it: in the forest, half of the cones tested here. The dot product above tells, with margins
    // that leave every borderline case to the exact test below (which skips these cones too):
    // 1e-5 in the cosine puts the angle at least 1e-5 rad inside, and with gamma_j >= 0.01 and
    // gamma <= pi - 0.01 the circle then clears cone j by at least 5e-8 in cosine, far above
    // that test's relative margin of 1e-9. So the same cones are skipped and the same arcs kept.
    if (ci.gamma_rad <= kPi - 0.01 && cj.gamma_rad >= 0.01 && cj.gamma_rad < ci.gamma_rad &&
        d > cg * cj.cos_gamma + sg * cj.sin_gamma + 1e-5) {
      continue;
    }
    const double a = e1.dot(cj.u_o);
    const double b = e2.dot(cj.u_o);
    const double base = cg * d;
    // A cone that misses the circle (t >= 1 below; the tests above leave few) is told apart
    // squared, with a relative margin far above the rounding of rho and t: neither the square
    // root nor the division, and the same cones are skipped.
    const double miss = cj.cos_gamma - base;
    if (miss > 0.0 && miss * miss > (a * a + b * b) * (sg * sg) * (1.0 + 1e-9)) continue;
    const double rho = std::sqrt(a * a + b * b) * sg;
    // Strictly inside cone j where base + rho cos(phi - phi_j) > cos(gamma_j).
    if (!(rho > 1e-15)) {
      if (base > cj.cos_gamma + 1e-15) return false;  // the whole circle is inside cone j
      continue;
    }
    const double t = miss / rho;
    if (t >= 1.0) continue;
    if (t <= -1.0) return false;  // the whole circle is inside cone j
    ArcPoint start, end;
    arc_ends({a, b}, t, &start, &end);
    if (start.key <= end.key) {
      arc_covered_.push_back({start, end, j});
    } else {  // the arc passes phi = pi
      arc_covered_.push_back({start, plus_pi, j});
      arc_covered_.push_back({minus_pi, end, j});
    }
  }
  // Sorted as (start key, index) pairs, a third of an Interval's size: the radix passes move
  // less. Stable, so the order is the one of sorting the intervals themselves.
  arc_order_.resize(arc_covered_.size());
  for (size_t m = 0; m < arc_covered_.size(); ++m) {
    arc_order_[m] = {arc_covered_[m].start.key, static_cast<int>(m)};
  }
  StableSortByKey(&arc_order_, &arc_order_scratch_, [](const ArcKey& x) { return x.key; });
  bool found = false;
  double best_abs = 3.0;  // above every |key|
  // Planes that cut the circle into S1 and S1-free pieces: where v(phi) . n = 0.
  auto plane_roots = [&](const Eigen::Vector3d& n, double lo, double hi) {
    const Eigen::Vector2d c(e1.dot(n) * sg, e2.dot(n) * sg);
    const double rho = c.norm();
    if (!(rho > 1e-15)) return;
    const double t = -cg * u.dot(n) / rho;
    if (t <= -1.0 || t >= 1.0) return;
    ArcPoint roots[2];
    arc_ends(c, t, &roots[0], &roots[1]);
    for (const ArcPoint& root : roots) {
      if (root.key > lo && root.key < hi) arc_roots_.push_back(root);
    }
  };
  auto free_arc = [&](const ArcPoint& lo, const ArcPoint& hi, int lo_owner, int hi_owner) {
    if (hi.key < lo.key) return;
    arc_roots_.clear();
    arc_roots_.push_back(lo);
    plane_roots(planes_.n_A, lo.key, hi.key);
    plane_roots(planes_.n_B, lo.key, hi.key);
    for (const Eigen::Vector3d& n : hull_normals_[g]) plane_roots(n, lo.key, hi.key);
    arc_roots_.push_back(hi);
    std::sort(arc_roots_.begin() + 1, arc_roots_.end() - 1,
              [](const ArcPoint& x, const ArcPoint& y) { return x.key < y.key; });
    for (size_t k = 0; k + 1 < arc_roots_.size(); ++k) {
      const ArcPoint& p = arc_roots_[k];
      const ArcPoint& q = arc_roots_[k + 1];
      if (!InFree1(g, at(FromPseudoAngle(0.5 * (p.key + q.key))), 0.0)) continue;
      Eigen::Vector2d w;
      double abs_key;
      int owner;
      if (p.key <= 0.0 && q.key >= 0.0) {
        w = Eigen::Vector2d::UnitX();
        abs_key = 0.0;
        owner = -1;
      } else if (std::abs(p.key) < std::abs(q.key)) {
        w = p.w;
        abs_key = std::abs(p.key);
        owner = k == 0 ? lo_owner : -1;
      } else {
        w = q.w;
        abs_key = std::abs(q.key);
        owner = k + 2 == arc_roots_.size() ? hi_owner : -1;
      }
      if (abs_key < best_abs) {
        best_abs = abs_key;
        out->v = at(w);
        out->score = out->v.dot(r);
        out->circle = circle;
        out->other = owner;
        found = true;
      }
    }
  };
  // Walk the covered intervals; the gaps between them are the circle's part of the boundary.
  ArcPoint cursor = minus_pi;
  int cursor_owner = -1;
  for (const ArcKey& sorted : arc_order_) {
    const Interval& interval = arc_covered_[sorted.index];
    if (interval.start.key > cursor.key) {
      free_arc(cursor, interval.start, cursor_owner, interval.owner);
    }
    if (interval.end.key > cursor.key) {
      cursor = interval.end;
      cursor_owner = interval.owner;
    }
  }
  if (cursor.key < plus_pi.key) free_arc(cursor, plus_pi, cursor_owner, -1);
  return found;
}

bool DirectionSolver::NearestBoundary(int g, const Eigen::Vector3d& r, Eigen::Vector3d* u_dom) {
  // A new epoch forgets ArcOptimum's answers of other subspaces and references (at the 2^32nd
  // call the stamps restart from zero).
  if (++arc_epoch_ == 0) {
    for (ArcAnswer& answer : arc_answers_) answer.epoch = 0;
    arc_epoch_ = 1;
  }
  const double psi_r = std::asin(std::clamp(r.z(), -1.0, 1.0));
  const double theta_r = std::atan2(r.y(), r.x());
  const int k_r =
      std::clamp(static_cast<int>(std::floor((theta_r + kPi) / col_step_)), 0, cols_ - 1);
  const int j_r =
      std::clamp(static_cast<int>(std::floor((kPi / 2 - psi_r) / row_step_)), 0, rows_ - 1);
  const double margin = 1.5 * row_step_;
  double best_angle = std::numeric_limits<double>::infinity();
  double threshold = -2.0;  // cos(best_angle + margin)
  cell_candidates_.clear();
  auto note = [&](const Eigen::Vector3d& v, double score) {
    cell_candidates_.push_back({v, score});
    const double angle = SafeAcos(score);
    if (angle < best_angle) {
      best_angle = angle;
      threshold = best_angle + margin >= kPi ? -2.0 : std::cos(best_angle + margin);
    }
  };
  auto scan_row = [&](int j) {
    // Walk outward from the column nearest theta_r; the dot with r falls with |dtheta|.
    for (int dir = -1; dir <= 1; dir += 2) {
      // Column k_r - step (dir < 0) or k_r + 1 + step (dir > 0), wrapped: one step of a column
      // each time, so a compare wraps it (no % per cell).
      int k = dir > 0 ? (k_r + 1 == cols_ ? 0 : k_r + 1) : k_r;
      for (int step = 0; step <= cols_ / 2; ++step) {
        if (step > 0) k = dir > 0 ? (k + 1 == cols_ ? 0 : k + 1) : (k == 0 ? cols_ - 1 : k - 1);
        const Eigen::Vector3d& v = CellDirection(j, k);
        const double score = v.dot(r);
        if (score < threshold) break;
        if (IsBoundaryCell(g, j, k)) {
          note(v, score);
          break;
        }
      }
    }
  };
  int up = j_r;
  int down = j_r + 1;
  while (up >= 0 || down < rows_) {
    const double psi_up = up >= 0 ? kPi / 2 - (up + 0.5) * row_step_ : 0.0;
    const double psi_down = down < rows_ ? kPi / 2 - (down + 0.5) * row_step_ : 0.0;
    const double bound_up = up >= 0 ? std::cos(psi_up - psi_r) : -3.0;
    const double bound_down = down < rows_ ? std::cos(psi_down - psi_r) : -3.0;
    // The best dot a cell of a row can have is cos(psi_row - psi_r); a small slack covers the
    // cell-centre offset of the walk's first cells.
    if (std::max(bound_up, bound_down) < threshold) break;
    if (bound_up >= bound_down) {
      scan_row(up--);
    } else {
      scan_row(down++);
    }
  }
  if (cell_candidates_.empty()) return false;
  std::sort(cell_candidates_.begin(), cell_candidates_.end(),
            [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  refined_cells_.clear();
  Candidate best{Eigen::Vector3d::UnitX(), -3.0};
  bool found = false;
  const double cos_separation = std::cos(window_rad_);
  for (const Candidate& cell : cell_candidates_) {
    if (cell.score < threshold || refined_cells_.size() >= 8) break;
    bool done = false;
    for (const Eigen::Vector3d& v : refined_cells_) done = done || v.dot(cell.v) > cos_separation;
    if (done) continue;
    refined_cells_.push_back(cell.v);
    Candidate refined{};
    if (RefineCell(g, cell.v, r, &refined) && (!found || refined.score > best.score)) {
      best = refined;
      found = true;
    }
  }
  // The objective can be nearly flat along the boundary (u_t near a cone's axis): follow the
  // boundary from the best candidate, circle by circle, with the exact per-circle optimum,
  // hopping to the cone that ends the arc. Dense clusters of points give many short arcs of
  // nearly coincident circles: 24 hops reach the optimum there (6 did not: tested in
  // direction_continuity_test.cc); a hop is taken only while it improves.
  constexpr int kMaxHops = 24;
  if (found) {
    int next[2] = {best.circle, best.other};
    for (int hop = 0; hop < kMaxHops && (next[0] >= 0 || next[1] >= 0); ++hop) {
      int following[2] = {-1, -1};
      for (int t = 0; t < 2; ++t) {
        if (next[t] < 0) continue;
        Candidate on_arc{};
        if (ArcOptimum(g, next[t], r, &on_arc) && on_arc.score > best.score + 1e-15) {
          best = on_arc;
          following[t] = on_arc.other;
        }
      }
      next[0] = following[0];
      next[1] = following[1];
    }
  }
  // The raster saw a boundary the refinement could not confirm (a sliver below the grid's
  // resolution): keep the best boundary cell itself.
  *u_dom = found ? best.v : cell_candidates_.front().v;
  return true;
}

double DirectionSolver::Depth(int g, const Eigen::Vector3d& v, std::span<const int> cones) const {
  (void)g;
  double depth = -kPi;
  for (int index : cones) {
    const MotionConstraint& c = constraints_[index];
    depth = std::max(depth, c.gamma_rad - SafeAcos(v.dot(c.u_o)));
  }
  return depth;
}

Eigen::Vector3d DirectionSolver::LeastDepth(int g, const Eigen::Vector3d& r) {
  PruneSubspace(g);
  const std::vector<int>& members = shape_members_[g];
  const int n = static_cast<int>(members.size());
  double best_abs = std::numeric_limits<double>::infinity();
  double best_score = -3.0;
  Eigen::Vector3d best_v = r;
  // A cell is pruned as soon as one cone is deeper than best_abs there:
  // gamma_i - angle(v, u_i) > t  <=>  v . u_i > cos(gamma_i - t), a dot product per cone.
  prune_cos_.resize(n);
  auto set_threshold = [&](double t) {
    const double cos_t = std::cos(t);
    const double sin_t = std::sin(t);
    for (int m = 0; m < n; ++m) {
      const MotionConstraint& c = constraints_[members[m]];
      // cos(gamma - t) by the difference formula: no trigonometry per cone.
      prune_cos_[m] =
          !std::isfinite(t) || c.gamma_rad <= t ? 3.0 : c.cos_gamma * cos_t + c.sin_gamma * sin_t;
    }
  };
  // Seed the threshold with a few likely directions (away from the subspace's points, the
  // reference, the axes), so that the scan prunes from its first cells on.
  Eigen::Vector3d away = Eigen::Vector3d::Zero();
  for (int index : members) away -= constraints_[index].u_o;
  const Eigen::Vector3d seeds[8] = {away.norm() > 1e-9 ? Eigen::Vector3d(away.normalized()) : r,
                                    r,
                                    Eigen::Vector3d::UnitX(),
                                    -Eigen::Vector3d::UnitX(),
                                    Eigen::Vector3d::UnitY(),
                                    -Eigen::Vector3d::UnitY(),
                                    Eigen::Vector3d::UnitZ(),
                                    -Eigen::Vector3d::UnitZ()};
  for (const Eigen::Vector3d& seed : seeds) {
    if (!InFree1(g, seed, 0.0)) continue;
    // FastAcos errs by < 7e-5 rad: the seed's bound is loosened by that much so that no cell
    // the exact depth would keep is pruned.
    double depth = -kPi;
    for (int index : members) {
      const MotionConstraint& c = constraints_[index];
      depth = std::max(depth, c.gamma_rad - FastAcos(seed.dot(c.u_o)));
    }
    if (std::abs(depth) + 1e-4 < best_abs) {
      best_abs = std::abs(depth) + 1e-4;
      best_v = seed;
      best_score = -3.0;  // any grid cell as good replaces the seed
    }
  }
  set_threshold(best_abs);
  int hint = 0;
  for (int j = 0; j < rows_; ++j) {
    for (int k = 0; k < cols_; ++k) {
      const Eigen::Vector3d& v = CellDirection(j, k);
      if (!InFree1(g, v, 0.0)) continue;
      if (v.dot(constraints_[members[hint]].u_o) > prune_cos_[hint]) continue;
      // Cyclically from the last pruning cone: the points come in sensor order, so cones next
      // to it in the list have nearby axes and usually prune the neighbouring cells too.
      bool pruned = false;
      for (int step = 1; step < n; ++step) {
        int m = hint + step;
        if (m >= n) m -= n;
        if (v.dot(constraints_[members[m]].u_o) > prune_cos_[m]) {
          hint = m;
          pruned = true;
          break;
        }
      }
      if (pruned) continue;
      double depth = -kPi;
      for (int m = 0; m < n; ++m) {
        const MotionConstraint& c = constraints_[members[m]];
        depth = std::max(depth, c.gamma_rad - FastAcos(v.dot(c.u_o)));
      }
      const double abs_depth = std::abs(depth);
      const double score = v.dot(r);
      if (abs_depth < best_abs - 1e-12 || (abs_depth <= best_abs + 1e-12 && score > best_score)) {
        const bool improved = abs_depth < best_abs;
        best_abs = std::min(best_abs, abs_depth);
        best_score = score;
        best_v = v;
        // Ties must survive the pruning: prune only what is strictly deeper than the best.
        if (improved) set_threshold(best_abs + 1e-12);
      }
    }
  }
  // Refine by a pattern search on the sphere. depth is 1-Lipschitz in v, so over a search that
  // moves at most `travel` a cone whose depth is below max - 2 travel never becomes the max.
  // The scan's best cell is within a cell diagonal of the minimum, so 2 cells of travel do.
  // Coarse steps use FastAcos; the last steps recompute a much smaller active set (their
  // remaining travel is tiny) and use the exact acos.
  Eigen::Vector3d v = best_v;
  double step = 0.5 * row_step_;
  double travel = 5.0 * row_step_;
  constexpr int kDirections = 16;
  for (int phase = 0; phase < 2; ++phase) {
    const bool exact = phase == 1;
    const double step_floor = exact ? 1e-6 : 0.01 * row_step_;
    active_.clear();
    const double start_depth = Depth(g, v, members);
    for (int index : members) {
      const MotionConstraint& c = constraints_[index];
      if (c.gamma_rad - SafeAcos(v.dot(c.u_o)) >= start_depth - 2.0 * travel - 1e-4) {
        active_.push_back(index);
      }
    }
    auto value_at = [&](const Eigen::Vector3d& w) {
      double depth = -kPi;
      for (int index : active_) {
        const MotionConstraint& c = constraints_[index];
        depth = std::max(depth,
                         c.gamma_rad - (exact ? SafeAcos(w.dot(c.u_o)) : FastAcos(w.dot(c.u_o))));
      }
      return std::abs(depth);
    };
    double value = value_at(v);
    double moved = 0.0;
    // A ridge of the max (two cones equally deep) makes the search zig-zag: the iteration cap
    // bounds the cost; by then the step is far below the grid's resolution.
    for (int iteration = 0; iteration < 150 && step > step_floor; ++iteration) {
      const Eigen::Vector3d t1 = PerpendicularToward(v, Eigen::Vector3d::UnitZ());
      const Eigen::Vector3d t2 = v.cross(t1);
      Eigen::Vector3d best_trial = v;
      double best_value = value;
      for (int i = 0; i < kDirections; ++i) {
        const double phi = 2.0 * kPi * i / kDirections;
        Eigen::Vector3d trial = (v + step * (std::cos(phi) * t1 + std::sin(phi) * t2)).normalized();
        // A step into G's S1 sets is projected back onto the plane it crossed, so the search
        // can slide along the boundary of the S1-free region (where the minimum often is).
        if (!InFree1(g, trial, kOnBoundaryTol) &&
            !(ProjectIntoFree1(g, &trial) && (trial - v).norm() <= 2.0 * step)) {
          continue;
        }
        const double trial_value = value_at(trial);
        if (trial_value < best_value - 1e-15) {
          best_value = trial_value;
          best_trial = trial;
        }
      }
      if (best_value < value && moved + 2.0 * step <= travel) {
        v = best_trial;
        value = best_value;
        moved += 2.0 * step;
      } else {
        step *= 0.5;
      }
    }
    // What is left to travel in the exact phase: at most a few of the remaining steps.
    travel = 4.0 * step;
  }
  return v;
}

void DirectionSolver::SetSphericalCoordinates(int index) {
  const Eigen::Vector3d& u = constraints_[index].u_o;
  ConeData& cone = cones_[index];
  cone.theta = fast_math::Atan2(u.y(), u.x());
  cone.sin_psi = u.z();
  cone.cos_psi = std::sqrt(std::max(0.0, 1.0 - u.z() * u.z()));
  cone.psi = fast_math::Atan2(u.z(), std::sqrt(u.x() * u.x() + u.y() * u.y()));
}

void DirectionSolver::Solve(std::span<const Eigen::Vector3d> points_R,
                            const Eigen::Vector3d& target_R, double radius_m,
                            double security_distance_m, DirectionSolution* out,
                            std::span<const int> point_cells, const Eigen::Vector3d& up_R) {
  const bool cells_given = !point_cells.empty();
  if (cells_given) {
    if (point_cells.size() != points_R.size()) {
      throw std::invalid_argument("DirectionSolver::Solve: " + std::to_string(point_cells.size()) +
                                  " point cells for " + std::to_string(points_R.size()) +
                                  " points");
    }
    for (int cell : point_cells) {
      if (cell < 0 || cell >= covered_cones_.cell_count()) {
        throw std::invalid_argument("DirectionSolver::Solve: point cell " + std::to_string(cell) +
                                    " outside [0, " + std::to_string(covered_cones_.cell_count()) +
                                    ")");
      }
    }
  }
  const Eigen::Vector3d u_t = TargetDirection(target_R);
  planes_ = options_.level_subspaces ? SubspacePlanes::FromTargetAndVertical(u_t, up_R)
                                      : SubspacePlanes::FromTarget(u_t);
  if (constraints_.size() < points_R.size()) {
    constraints_.resize(points_R.size());
    cones_.resize(points_R.size());
    cone_cell_.resize(points_R.size());
    arc_answers_.resize(points_R.size());
  }
  for (auto& m : members_) m.clear();
  out->target_direction_R = u_t;
  out->skipped_points = 0;
  const double near = near_rad_;
  const double cos_near = std::cos(near);
  const double sin_near = std::sin(near);
  // Points beyond the security zone (d > R + Ds, most of them) take an inlined copy of
  // ComputeConstraint's far branch with a polynomial atan (within 2e-11 rad of libm's); the
  // others, and anything unusual, go through ComputeConstraint itself.
  const double k = radius_m + security_distance_m;
  const double far_d2 = k > 0.0 ? k * k : std::numeric_limits<double>::infinity();
  const double range_m = target_R.allFinite() ? target_R.norm() + radius_m
                                              : std::numeric_limits<double>::infinity();
  const double range_d2 = options_.only_points_nearer_than_target
                              ? range_m * range_m
                              : std::numeric_limits<double>::infinity();
  out->beyond_target_points = 0;
  int close = 0;
  int n = 0;
  for (size_t point = 0; point < points_R.size(); ++point) {
    const Eigen::Vector3d& p = points_R[point];
    MotionConstraint& c = constraints_[n];
    const double d2 = p.squaredNorm();
    if (d2 > range_d2 && d2 < std::numeric_limits<double>::infinity()) {
      ++out->beyond_target_points;
      continue;
    }
    bool done = false;
    if (d2 > far_d2 && d2 < std::numeric_limits<double>::infinity()) {
      const double d = std::sqrt(d2);
      const double gamma = fast_math::AtanUnit(k / d);  // k / d < 1
      if (gamma > 1e-12) {
        c.u_o = p / d;
        c.distance_m = d;
        c.gamma_rad = gamma;
        const double inv = 1.0 / std::sqrt(d * d + k * k);
        c.cos_gamma = d * inv;
        c.sin_gamma = k * inv;
        const Eigen::Vector3d n_D = u_t.dot(c.u_o) * c.u_o - u_t;
        const double n_norm = n_D.norm();
        c.n_D = n_norm > 1e-12 ? Eigen::Vector3d(n_D / n_norm) : Eigen::Vector3d::Zero();
        c.subspace = planes_.Classify(c.u_o);
        c.left = IsLeftSubspace(c.subspace);
        done = true;
      }
    }
    if (!done && !ComputeConstraint(p, u_t, planes_, radius_m, security_distance_m, &c)) {
      ++out->skipped_points;
      continue;
    }
    close += c.distance_m <= k;
    ConeData& cone = cones_[n];
    if (cells_given) {
      cone_cell_[n] = point_cells[point];
    } else {
      SetSphericalCoordinates(n);
      cone_cell_[n] = covered_cones_.CellOf(cone.theta, cone.psi);
    }
    // cos(gamma +- near) by the sum formulas: no trigonometry per point.
    cone.cos_near_lo =
        c.gamma_rad + near >= kPi ? -2.0 : c.cos_gamma * cos_near - c.sin_gamma * sin_near;
    cone.cos_near_hi =
        c.gamma_rad - near <= 0.0 ? 2.0 : c.cos_gamma * cos_near + c.sin_gamma * sin_near;
    members_[c.subspace].push_back(n);
    ++n;
  }
  constraint_count_ = n;
  out->used_points = n;
  out->close_points = close;
  int in_count = 0;
  for (int g = 0; g < 4; ++g) {
    out->point_count[g] = static_cast<int>(members_[g].size());
    out->boundary_cone_count[g] = 0;
    out->has_points[g] = !members_[g].empty();
    out->boundary_empty[g] = false;
    out->u_dom[g] = u_t;
    bool in_set = false;
    for (int index : members_[g]) {
      if (constraints_[index].InS2(u_t)) {
        in_set = true;
        break;
      }
    }
    out->target_in_subspace_set[g] = in_set;
    in_count += in_set;
  }
  if (in_count == 0 && !options_.all_subspaces) {
    out->case_number = 1;
    out->case5_reversed = false;
    out->free_directions_exist = true;
    out->direction_R = u_t;
    return;
  }
  for (int g = 0; g < 4; ++g) {
    rasterised_[g] = false;
    pruned_[g] = false;
    hull_normals_[g].clear();
    if (members_[g].empty()) continue;
    if (options_.drop_covered_cones) {
      covered_cones_.Filter(constraints(), cone_cell_, members_[g], &boundary_members_[g]);
    } else {
      boundary_members_[g] = members_[g];
    }
    out->boundary_cone_count[g] = static_cast<int>(boundary_members_[g].size());
    // With the cells given, only the cones the raster takes need their coordinates.
    if (cells_given) {
      for (int index : boundary_members_[g]) SetSphericalCoordinates(index);
    }
    Rasterise(boundary_members_[g], &bits_[g]);
    rasterised_[g] = true;
    BuildHull(members_[g], u_t, &hull_normals_[g]);
  }
  out->free_directions_exist = in_count == 0 || FreeDirectionsExist(k, u_t);
  const Eigen::Vector3d reference =
      out->free_directions_exist ? u_t : Eigen::Vector3d(Eigen::Vector3d::UnitX());
  for (int g = 0; g < 4; ++g) {
    if (members_[g].empty()) continue;
    if (!options_.all_subspaces && !out->target_in_subspace_set[g]) continue;
    if (!NearestBoundary(g, reference, &out->u_dom[g])) {
      out->boundary_empty[g] = true;
      out->u_dom[g] = LeastDepth(g, reference);
    }
  }
  CombineDirections(u_t, security_distance_m, radius_m, out);
  if (!out->direction_R.allFinite() || !(out->direction_R.norm() > 0.5)) {
    out->direction_R = u_t;  // never reached by construction; keeps the no-NaN promise
  }
  out->direction_R.normalize();
}

}  // namespace oabench::orm
