#include "algorithms/orm/sector_matrix.h"

#include <algorithm>
#include <array>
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
  row_has_data_.assign(rows_, 0);
  column_has_data_.assign(columns_, 0);
  next_row_.resize(rows_);
  previous_row_.resize(rows_);
  next_column_.resize(columns_);
  previous_column_.resize(columns_);
  MeasureDataGrid();  // no data yet: step 1, the neighbours i +- 1, j +- 1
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
  i1 = WrapRow(i1);
  i2 = WrapRow(i2);
  const bool same_row = i2 == i1;
  const bool same_column = j2 == j1;
  const bool row_beside = same_row || i2 == next_row_[i1] || i2 == previous_row_[i1];
  const bool column_beside =
      same_column || j2 == next_column_[j1] || j2 == previous_column_[j1];
  return row_beside && column_beside && !(same_row && same_column);
}

namespace {

// Gaps between rows (columns) that hold data longer than this many sectors are free space, never
// the data's grid: a 6 deg sensor into 0.5 deg sectors leaves gaps of 12.
constexpr int kMaxDataStep = 16;
// How many gaps between rows (columns) holding data an axis needs to say something about the
// data's grid. With fewer than kMinPureGaps (a single column: a 2D scanner's ring; a point or
// two) it does not vote. With fewer than kMinStepEvidence its vote is weak, and for a step only
// when all its gaps have one length (a small obstacle seen by a coarse sensor: 12 deg rays on a
// 2 m wall 2 m away leave 4 gaps of 4 sectors per axis), else for step 1. With more, it votes
// for its most frequent gap when that occurs kMinStepEvidence times and as half of all gaps at
// least (DataStepOfAxis()); a weak vote never decides alone. Scattered points (no scan) fall
// evenly a few rows apart along one axis now and then, and with four gaps of 2 in each axis often
// enough; eight gaps of one length, or even gaps on both axes, about once in 25,000 clouds
// (tests/orm/sector_matrix_test.cc, ScatteredCloudsKeepStepOne).
constexpr int kMinPureGaps = 3;
constexpr int kMinStepEvidence = 8;
// The fewest gaps one longer than the most frequent that make a step between whole sectors
// (LongGapsAreEven()).
constexpr int kMinLongGaps = 4;

// gaps[g], g = 1 .. kMaxDataStep: how often consecutive rows (columns) holding data are g apart;
// cyclic for the rows (the azimuth wraps).
using GapCounts = std::array<int, kMaxDataStep + 1>;

GapCounts CountGaps(std::span<const int> has_data, bool cyclic) {
  GapCounts gaps{};
  const int n = static_cast<int>(has_data.size());
  int first = -1;
  int last = -1;
  for (int k = 0; k < n; ++k) {
    if (!has_data[k]) continue;
    if (last >= 0 && k - last <= kMaxDataStep) ++gaps[k - last];
    if (first < 0) first = k;
    last = k;
  }
  const int wrap_gap = first + n - last;
  if (cyclic && first >= 0 && first != last && wrap_gap <= kMaxDataStep) ++gaps[wrap_gap];
  return gaps;
}

// Whether the gaps of m + 1 sectors among those of m come as a grid's: a grid of step d between
// m and m + 1 sectors lands its rays round(k d) sectors on, so its long gaps are evenly spread,
// and the runs of gaps of m between two long ones take at most two neighbouring lengths. A
// scattered cloud's runs take any lengths, and so do the few open slits of a matched grid seen
// without a floor. Runs cut by any other gap (free space) are not measured.
bool LongGapsAreEven(std::span<const int> has_data, int m) {
  int last = -1;
  int run = -1;  // gaps of m since the last gap of m + 1; -1 when no measured run is open
  int long_gaps = 0;
  int runs = 0;
  int shortest = kMaxDataStep * 1000;
  int longest = -1;
  for (int k = 0; k < static_cast<int>(has_data.size()); ++k) {
    if (!has_data[k]) continue;
    const int gap = last >= 0 ? k - last : 0;
    last = k;
    if (gap == 0) continue;
    if (gap == m) {
      if (run >= 0) ++run;
    } else if (gap == m + 1) {
      ++long_gaps;
      if (run >= 0) {
        shortest = std::min(shortest, run);
        longest = std::max(longest, run);
        ++runs;
      }
      run = 0;
    } else {
      run = -1;
    }
  }
  // shortest >= 1: the gaps of m are the more frequent, so a grid never puts two long ones side
  // by side.
  return long_gaps >= kMinLongGaps && runs >= kMinLongGaps - 1 && shortest >= 1 &&
         longest - shortest <= 1;
}

// One axis' vote for the data's step: step 0 when the axis has too few gaps to vote; weak when
// it has fewer than kMinStepEvidence (see there).
struct StepVote {
  int step = 0;
  bool strong = false;
};

// The data's step along one axis, at most max_step. Every ray of a regular grid lands in a row
// (column) of its own, so along an axis the gaps between the rows holding data are the grid's:
// with a step of d sectors, floor(d) and ceil(d) sectors, the more frequent at least half of
// them; longer ones are free space (no return at any elevation, or azimuth). Dropout and several
// surfaces do not show: a row holds data when any of its sectors does. So the most frequent gap
// m is the step, or m + 1 when the gaps of m + 1 are spread as a grid's (LongGapsAreEven(): 4 deg
// data into 3 deg sectors gives gaps 1, 2, 1, 1, 2, 1, ...). Gaps spread over many lengths with
// none dominant are no grid: step 1.
StepVote DataStepOfAxis(std::span<const int> has_data, bool cyclic, int max_step) {
  const GapCounts gaps = CountGaps(has_data, cyclic);
  int all = 0;
  for (int g = 1; g <= kMaxDataStep; ++g) all += gaps[g];
  if (all < kMinPureGaps) return {};
  int most_frequent = 1;
  for (int g = 2; g <= max_step; ++g) {
    if (gaps[g] > gaps[most_frequent]) most_frequent = g;
  }
  const int m = most_frequent;
  if (gaps[m] >= kMinStepEvidence && 2 * gaps[m] >= all) {
    return {m < max_step && LongGapsAreEven(has_data, m) ? m + 1 : m, true};
  }
  // Few gaps: a coarse grid only when they all have one length. Free space between two small
  // obstacles, or a step between whole sectors, then gives step 1: a few scattered points would
  // otherwise pass for a grid (14 in 5,000 clouds of 3 to 18 points when free space was allowed).
  return {gaps[m] == all ? m : 1, false};
}

}  // namespace

void SectorMatrix::MeasureDataGrid() {
  // At most (rows - 1) / 2 rows onward, so that the rows onward and back never meet (each pair of
  // neighbouring rows is then found once from each side), and at most columns - 1 columns.
  const int max_row_step = std::max(1, std::min(kMaxDataStep, (rows_ - 1) / 2));
  const int max_column_step = std::max(1, std::min(kMaxDataStep, columns_ - 1));
  const StepVote row = DataStepOfAxis(row_has_data_, true, max_row_step);
  const StepVote column = DataStepOfAxis(column_has_data_, false, max_column_step);
  // One step for both axes (a sensor's grid is square: oabench's has one resolution_deg), the
  // smaller vote: a structure periodic along one axis only (a fence of thin posts one sector
  // apart, seen without a floor) mimics a coarse grid on that axis alone, and a matched grid
  // must keep step 1. A single axis decides alone only with a strong vote.
  if (row.step > 0 && column.step > 0) {
    data_step_ = std::min(row.step, column.step);
  } else if (row.step > 0 || column.step > 0) {
    const StepVote& only = row.step > 0 ? row : column;
    data_step_ = only.strong ? only.step : 1;
  } else {
    data_step_ = 1;
  }
  // With step 1 the tables are i +- 1 and j +- 1 whatever the data: kept from the last Build().
  if (data_step_ == 1 && tables_step_ == 1) return;
  tables_step_ = data_step_;
  const int row_step = std::min(data_step_, max_row_step);
  const int column_step = std::min(data_step_, max_column_step);
  for (int i = 0; i < rows_; ++i) {
    next_row_[i] = WrapRow(i + row_step);
    previous_row_[i] = WrapRow(i - row_step);
    for (int a = row_step - 1; a >= 1; --a) {
      if (row_has_data_[WrapRow(i + a)]) next_row_[i] = WrapRow(i + a);
      if (row_has_data_[WrapRow(i - a)]) previous_row_[i] = WrapRow(i - a);
    }
  }
  for (int j = 0; j < columns_; ++j) {
    // One step on, or the last (first) column when the step reaches past it.
    next_column_[j] = j + 1 < columns_ ? std::min(j + column_step, columns_ - 1) : -1;
    previous_column_[j] = j > 0 ? std::max(j - column_step, 0) : -1;
    for (int b = column_step - 1; b >= 1; --b) {
      if (j + b < columns_ && column_has_data_[j + b]) next_column_[j] = j + b;
      if (j - b >= 0 && column_has_data_[j - b]) previous_column_[j] = j - b;
    }
  }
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
  // Compaction: empty sectors get their -1 and +inf from the fills, occupied ones their slot;
  // the rows and columns that hold data on the way, for the data's grid (a pass of their own over
  // the slots cost more).
  std::fill(slot_.begin(), slot_.end(), -1);
  std::fill(range_.begin(), range_.end(), kInf);
  std::fill(column_has_data_.begin(), column_has_data_.end(), 0);
  int used = 0;
  for (int i = 0, k = 0; i < rows_; ++i) {
    const int row_start = used;
    for (int j = 0; j < columns_; ++j, ++k) {
      const Nearest& nearest = nearest_[k];
      if (nearest.point < 0) continue;
      column_has_data_[j] = 1;
      slot_[k] = used;
      range_[k] = std::sqrt(nearest.range2);
      points_[used] = points_R[nearest.point];
      occupied_[used++] = k;
    }
    row_has_data_[i] = used > row_start ? 1 : 0;
  }
  occupied_count_ = static_cast<size_t>(used);
  MeasureDataGrid();
}

}  // namespace oabench::orm
