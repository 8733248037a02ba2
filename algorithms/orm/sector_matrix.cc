#include "algorithms/orm/sector_matrix.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace oabench::orm {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

SectorMatrix::SectorMatrix(double sector_size_rad) : sector_size_rad_(sector_size_rad) {
  if (!(sector_size_rad > 0.0 && sector_size_rad <= kPi / 2)) {
    throw std::invalid_argument("SectorMatrix: sector_size_rad must be in (0, pi/2], got " +
                                std::to_string(sector_size_rad));
  }
  rows_ = static_cast<int>(std::lround(2.0 * kPi / sector_size_rad));
  columns_ = static_cast<int>(std::lround(kPi / sector_size_rad)) + 1;
  row_step_rad_ = 2.0 * kPi / rows_;
  column_step_rad_ = kPi / (columns_ - 1);
  // Boundary C_b between column b and b + 1 lies at psi = pi/2 - (b + 1/2) step, b = -1 .. n-1
  // (stored at b + 1).
  column_boundary_cos_.resize(columns_ + 1);
  column_boundary_sin_.resize(columns_ + 1);
  for (int b = -1; b < columns_; ++b) {
    const double psi = kPi / 2 - (b + 0.5) * column_step_rad_;
    column_boundary_cos_[b + 1] = std::cos(psi);
    column_boundary_sin_[b + 1] = std::sin(psi);
  }
  // Boundary B_b between row b and b + 1 lies at theta = pi - (b + 1/2) step, b = -1 .. m.
  row_boundary_cos_.resize(rows_ + 2);
  row_boundary_sin_.resize(rows_ + 2);
  for (int b = -1; b <= rows_; ++b) {
    const double theta = kPi - (b + 0.5) * row_step_rad_;
    row_boundary_cos_[b + 1] = std::cos(theta);
    row_boundary_sin_[b + 1] = std::sin(theta);
  }
  BuildBins();
  const int sectors = rows_ * columns_;
  range_.assign(sectors, kInf);
  slot_.assign(sectors, -1);
  nearest_.assign(sectors, Nearest{kInf, -1});
  center_directions_.resize(sectors);
  for (int i = 0; i < rows_; ++i) {
    for (int j = 0; j < columns_; ++j) center_directions_[Index(i, j)] = CenterDirection(i, j);
  }
  points_.resize(sectors);
  occupied_.resize(sectors);
}

namespace {

// The pseudo-angles of BinIndex() and their inverses (for building the tables only).
double ElevationOfPseudo(double q) { return std::atan2(q, 1.0 - std::abs(q)); }
double AzimuthOfPseudo(double p) {
  if (p >= -1.0 && p <= 1.0) return std::atan2(p, 1.0 - std::abs(p));
  // y / (|x| + |y|) for x < 0, with p's sign also at p = +-2 (theta = +-pi).
  const double a = std::copysign(std::copysign(2.0, p) - p, p);
  return std::atan2(a, -(1.0 - std::abs(a)));
}

}  // namespace

void SectorMatrix::BuildBins() {
  // A pseudo-angle bin of width w spans at most 2 w in angle (slope >= 1/2): 16 / step bins over
  // the 2 of the pseudo-elevation (32 / step over the 4 of the pseudo-azimuth) span at most a
  // quarter of a step each, so a bin holds at most one border. A border counts for a bin when it
  // lies within the bin widened by kMargin (pseudo units) on each side: a point whose computed
  // pseudo-angle falls in a bin without a border is then at least about 1e-9 rad from every
  // border, where the sign of the exact test cannot be in doubt, so the bin's sector is the
  // test's answer.
  constexpr double kMargin = 1e-9;
  // Columns: border b (b = 0 .. columns - 2) at psi = pi/2 - (b + 1/2) step, between columns b
  // and b + 1; the tables hold cos and sin at index b + 1.
  const int column_bins = static_cast<int>(std::ceil(16.0 / column_step_rad_));
  column_bin_scale_ = column_bins / 2.0;
  column_bins_.assign(column_bins + 1, Bin{0.0, 0.0, 0, 0});  // + 1: q = 1 lands on the last
  for (int n = 0; n <= column_bins; ++n) {
    const double lo = ElevationOfPseudo(std::max(-1.0, n / column_bin_scale_ - 1.0 - kMargin));
    const double hi = ElevationOfPseudo(std::min(1.0, (n + 1) / column_bin_scale_ - 1.0 + kMargin));
    Bin& bin = column_bins_[n];
    const double centre = 0.5 * (lo + hi);
    bin.before = std::clamp(static_cast<int>(std::lround((kPi / 2 - centre) / column_step_rad_)), 0,
                            columns_ - 1);
    for (int b = 0; b + 1 < columns_; ++b) {
      const double psi = kPi / 2 - (b + 0.5) * column_step_rad_;
      if (psi < lo || psi > hi) continue;
      if (bin.tested) throw std::logic_error("SectorMatrix: two column borders in one bin");
      bin = Bin{column_boundary_cos_[b + 1], column_boundary_sin_[b + 1], b, 1};
    }
  }
  // Rows: border b (b = 0 .. rows - 1) at theta = pi - (b + 1/2) step, between unwrapped rows b
  // and b + 1 (row `rows` is row 0 again).
  const int row_bins = static_cast<int>(std::ceil(32.0 / row_step_rad_));
  row_bin_scale_ = row_bins / 4.0;
  row_bins_.assign(row_bins + 1, Bin{0.0, 0.0, 0, 0});
  for (int n = 0; n <= row_bins; ++n) {
    const double lo = AzimuthOfPseudo(std::max(-2.0, n / row_bin_scale_ - 2.0 - kMargin));
    const double hi = AzimuthOfPseudo(std::min(2.0, (n + 1) / row_bin_scale_ - 2.0 + kMargin));
    Bin& bin = row_bins_[n];
    const double centre = 0.5 * (lo + hi);
    bin.before =
        std::clamp(static_cast<int>(std::lround((kPi - centre) / row_step_rad_)), 0, rows_);
    for (int b = 0; b < rows_; ++b) {
      const double theta = kPi - (b + 0.5) * row_step_rad_;
      if (theta < lo || theta > hi) continue;
      if (bin.tested) throw std::logic_error("SectorMatrix: two row borders in one bin");
      bin = Bin{row_boundary_cos_[b + 1], row_boundary_sin_[b + 1], b, 1};
    }
  }
}

// Inlined into Build()'s per-point loop (only this file uses it). No libm call and no
// data-dependent branch per point: one table look-up per angle and at most one exact sign test,
// added as 0 / 1 (whether a point is near a border is unpredictable, a mispredicted branch
// costly).
[[gnu::always_inline]] inline int SectorMatrix::BinIndex(const Eigen::Vector3d& d) const {
  const double x = d.x();
  const double y = d.y();
  const double z = d.z();
  const double horizontal = std::sqrt(x * x + y * y);
  // Elevation column j is centred on psi = pi/2 - j step; its lower border C_j lies at
  // pi/2 - (j + 1/2) step. sin(psi - C) = (z cos C - h sin C) / r decides exactly on which side
  // of a border the direction lies; on it (<= 0) the direction goes to the next column, as
  // rounding half up does.
  const double q = z / (std::abs(z) + horizontal);  // in [-1, 1], increasing with psi
  const Bin& column = column_bins_[static_cast<int>((q + 1.0) * column_bin_scale_)];
  const int j = column.before +
                (column.tested &
                 static_cast<int>(z * column.border_cos - horizontal * column.border_sin <= 0.0));
  // No azimuth on the polar axis: theta = 0 by convention.
  if (horizontal == 0.0) [[unlikely]] {
    return Index(WrapRow(static_cast<int>(std::lround(kPi / row_step_rad_))), j);
  }
  // Azimuth row i (unwrapped in [0, rows]) is centred on theta = pi - i step; its border B_i
  // toward the next row lies at pi - (i + 1/2) step; sin(theta - B) = (y cos B - x sin B) / h,
  // and on the border (<= 0) the direction goes to the next row. The pseudo-azimuth runs from -2
  // (theta = -pi) to 2 (theta = pi), taking y's sign at x < 0, so y = -0 gives -pi as atan2 does.
  const double a = y / (std::abs(x) + std::abs(y));
  const double p = x >= 0.0 ? a : std::copysign(2.0, y) - a;
  const Bin& row = row_bins_[static_cast<int>((p + 2.0) * row_bin_scale_)];
  const int i =
      row.before + (row.tested & static_cast<int>(y * row.border_cos - x * row.border_sin <= 0.0));
  return Index(i == rows_ ? 0 : i, j);
}

std::pair<int, int> SectorMatrix::SectorOf(const Eigen::Vector3d& d) const {
  // BinIndex() needs |z| + h > 0, which squares underflowing to 0 would break; scaling by a
  // power of two is exact and changes no sign test.
  const int k = BinIndex(d.squaredNorm() > 1e-200
                             ? d
                             : Eigen::Vector3d(std::ldexp(d.x(), 600), std::ldexp(d.y(), 600),
                                               std::ldexp(d.z(), 600)));
  return {k / columns_, k % columns_};
}

Eigen::Vector3d SectorMatrix::CenterDirection(int i, int j) const {
  const double theta = kPi - WrapRow(i) * row_step_rad_;
  const double psi = kPi / 2 - j * column_step_rad_;
  return {std::cos(psi) * std::cos(theta), std::cos(psi) * std::sin(theta), std::sin(psi)};
}

bool SectorMatrix::AreNeighbours(int i1, int j1, int i2, int j2) const {
  if (j1 < 0 || j2 < 0 || j1 >= columns_ || j2 >= columns_) return false;
  const int dj = j1 - j2;
  if (dj < -1 || dj > 1) return false;
  int di = WrapRow(i1 - i2);
  if (di > rows_ / 2) di -= rows_;
  if (di < -1 || di > 1) return false;
  return di != 0 || dj != 0;
}

void SectorMatrix::Build(std::span<const Eigen::Vector3d> points_R) {
  // Squared ranges during the pass (no sqrt per point), true ranges after it.
  std::fill(nearest_.begin(), nearest_.end(), Nearest{kInf, -1});
  skipped_ = 0;
  const int count = static_cast<int>(points_R.size());
  for (int n = 0; n < count; ++n) {
    const Eigen::Vector3d& p = points_R[n];
    const double r2 = p.squaredNorm();
    // NaN and Inf components make r2 NaN or Inf; the origin has no direction.
    if (!(r2 > 0.0) || !(r2 < kInf)) {
      ++skipped_;
      continue;
    }
    Nearest& nearest = nearest_[BinIndex(p)];
    // Unconditional stores of selected values: in a dense cloud whether a point is its sector's
    // nearest so far is unpredictable, and a mispredicted branch costs more than the stores.
    const bool nearer = r2 < nearest.range2;
    nearest.range2 = nearer ? r2 : nearest.range2;
    nearest.point = nearer ? n : nearest.point;
  }
  // Compaction: empty sectors get their -1 and +inf from the fills, occupied ones their slot.
  std::fill(slot_.begin(), slot_.end(), -1);
  std::fill(range_.begin(), range_.end(), kInf);
  const int sectors = rows_ * columns_;
  int used = 0;
  for (int k = 0; k < sectors; ++k) {
    const Nearest& nearest = nearest_[k];
    if (nearest.point < 0) continue;
    slot_[k] = used;
    range_[k] = std::sqrt(nearest.range2);
    points_[used] = points_R[nearest.point];
    occupied_[used++] = k;
  }
  occupied_count_ = static_cast<size_t>(used);
}

}  // namespace oabench::orm
