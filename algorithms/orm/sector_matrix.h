#pragma once

#include <Eigen/Core>
#include <numbers>
#include <span>
#include <utility>
#include <vector>

namespace oabench::orm {

// The thesis' M (spec section 1, thesis 3.1): the unit sphere split into m azimuth rows x n
// elevation columns of one sector size. Row i is centred on theta = pi - i*step (the azimuth
// index wraps: row m-1 neighbours row 0); column j is centred on psi = pi/2 - j*step (no wrap:
// columns 0 and n-1 are the polar caps, columns of their own). Each sector keeps the nearest
// finite point (robot frame) that falls in it and that point's range.
//
// Binning rounds to the nearest centre: a direction belongs to the sector whose centre is within
// half a step in azimuth and in elevation. The rule at a border is the sign of one expression per
// border, evaluated exactly as written in SectorOf(): with C the elevation of the border below
// column j and B the azimuth of the border after row i, a direction with z cos C - h sin C <= 0
// (h = |(x, y)|) lies below C, and one with y cos B - x sin B <= 0 lies at or before B: a
// direction exactly on a border goes to the next column (row), as rounding half up does. A point
// exactly on a pole (x = y = 0) has no azimuth; it goes to row SectorOf() gives for theta = 0.
//
// Contiguity follows the data's grid (spec section 1; README-selector.md, "Sector matrix"): a
// range sensor coarser than the sectors (6 deg rays into 3 deg sectors) fills only every second
// row and column, and sectors one apart would never both hold a point. So Build() measures the
// data's step, in whole sectors, from the rows and columns that hold a point, and a sector's
// neighbour one row (column) onward is the nearest row (column) holding data within that step,
// else the row (column) one step away: the neighbour on the data's own grid. The step is 1 on
// matched grids, and the neighbours are then exactly i +- 1, j +- 1.
class SectorMatrix {
 public:
  static constexpr double kDefaultSectorSizeRad = 3.0 * std::numbers::pi / 180.0;

  // rows = round(2 pi / size) and columns = round(pi / size) + 1, so a size that does not divide
  // 2 pi evenly gets the effective steps 2 pi / rows and pi / (columns - 1). Throws
  // std::invalid_argument unless 0 < size <= pi / 2.
  explicit SectorMatrix(double sector_size_rad = kDefaultSectorSizeRad);

  // One pass over the cloud; non-finite points and points at the origin are skipped and counted.
  // Buffers are reused: no allocation after the first call with a given sector size.
  void Build(std::span<const Eigen::Vector3d> points_R);

  int rows() const { return rows_; }        // m (120 at 3 deg)
  int columns() const { return columns_; }  // n (61 at 3 deg)
  double sector_size_rad() const { return sector_size_rad_; }
  double row_step_rad() const { return row_step_rad_; }        // 2 pi / rows
  double column_step_rad() const { return column_step_rad_; }  // pi / (columns - 1)

  int Index(int i, int j) const { return i * columns_ + j; }
  // Wraps a row index into [0, rows).
  int WrapRow(int i) const {
    if (i >= 0 && i < rows_) return i;  // the common case, without a division
    if (i < 0 && i >= -rows_) return i + rows_;
    if (i >= rows_ && i < 2 * rows_) return i - rows_;
    return ((i % rows_) + rows_) % rows_;
  }

  bool occupied(int i, int j) const { return slot_[Index(i, j)] >= 0; }
  double range(int i, int j) const { return range_[Index(i, j)]; }  // +inf when empty
  const Eigen::Vector3d& point(int i, int j) const { return points_[slot_[Index(i, j)]]; }

  // The occupied sectors' points in row-major order (at most rows*columns): what the direction
  // stage works on. occupied_sectors()[k] is the Index(i, j) of points()[k].
  std::span<const Eigen::Vector3d> points() const { return {points_.data(), occupied_count_}; }
  std::span<const int> occupied_sectors() const { return {occupied_.data(), occupied_count_}; }
  // Position of sector (i, j)'s point in points(), or -1 when the sector is empty; slots() is
  // the whole table indexed by Index(i, j).
  int slot(int i, int j) const { return slot_[Index(i, j)]; }
  std::span<const int> slots() const { return slot_; }

  int skipped_points() const { return skipped_; }  // non-finite or zero

  // Sector (row, column) of a direction (need not be unit; must be finite and non-zero).
  std::pair<int, int> SectorOf(const Eigen::Vector3d& direction_R) const;
  // Unit direction of sector (i, j)'s centre (computed; center_direction() is the table).
  Eigen::Vector3d CenterDirection(int i, int j) const;
  const Eigen::Vector3d& center_direction(int i, int j) const {
    return center_directions_[Index(WrapRow(i), j)];
  }
  const Eigen::Vector3d& center_direction_at(int index) const { return center_directions_[index]; }

  // The data's step of the last Build(), in whole sectors (1 before the first Build()): how far
  // apart neighbouring rays land, measured from the gaps between the rows, and between the
  // columns, that hold a point (sector_matrix.cc, DataStepOfAxis(), says how).
  int data_step() const { return data_step_; }
  // The neighbouring rows of row i on the data's grid (wrapped): the nearest row holding a point
  // within data_step() rows onward (next: toward larger i) or back, else the row data_step() away.
  int next_row(int i) const { return next_row_[WrapRow(i)]; }
  int previous_row(int i) const { return previous_row_[WrapRow(i)]; }
  // The same for column j (no wrap, j in [0, columns)); -1 past the first or the last column.
  int next_column(int j) const { return next_column_[j]; }
  int previous_column(int j) const { return previous_column_[j]; }
  // The same tables whole, indexed by j (for loops over many sectors).
  std::span<const int> next_columns() const { return next_column_; }
  std::span<const int> previous_columns() const { return previous_column_; }

  // Contiguity (spec section 1): (i2, j2) neighbours (i1, j1) when its row is i1, next_row(i1) or
  // previous_row(i1), its column j1, next_column(j1) or previous_column(j1), and it is not the
  // same sector. With data_step() = 1: rows differing by at most one (modulo rows), columns by at
  // most one (no wrap). Symmetric between occupied sectors.
  bool AreNeighbours(int i1, int j1, int i2, int j2) const;
  // Contiguous: neighbours and both occupied.
  bool AreContiguous(int i1, int j1, int i2, int j2) const {
    return AreNeighbours(i1, j1, i2, j2) && occupied(i1, j1) && occupied(i2, j2);
  }

 private:
  int BinIndex(const Eigen::Vector3d& direction_R) const;  // Index() of SectorOf()
  void BuildBins();
  // data_step_ and the neighbour tables from row_has_data_ and column_has_data_.
  void MeasureDataGrid();

  double sector_size_rad_;
  int rows_;
  int columns_;
  double row_step_rad_;
  double column_step_rad_;
  // cos/sin of the boundary elevations between columns and of the boundary azimuths between
  // rows: exact sign tests that correct a first guess of the sector (see BinIndex()).
  std::vector<double> column_boundary_cos_;
  std::vector<double> column_boundary_sin_;
  std::vector<double> row_boundary_cos_;
  std::vector<double> row_boundary_sin_;
  // One entry per bin of a pseudo-angle: the column from the pseudo-elevation z / (|z| + h) in
  // [-1, 1], the unwrapped row from the pseudo-azimuth in [-2, 2] (y / (|x| + |y|), continued
  // through x < 0). Both increase with the angle at a slope in [1/2, 1]; a bin spans at most a
  // quarter of a step, so it holds at most one border. A bin with one border (with a margin) gives
  // that border's exact test and the sector before it; a bin without gives the sector itself.
  struct Bin {
    double border_cos;  // the border's (cos, sin) for the exact test, when tested
    double border_sin;
    int before;  // the column (unwrapped row) before the border, or of the whole bin
    int tested;  // 1 when the bin holds a border, else 0
  };
  double column_bin_scale_ = 0.0;
  double row_bin_scale_ = 0.0;
  std::vector<Bin> column_bins_;
  std::vector<Bin> row_bins_;
  std::vector<Eigen::Vector3d> center_directions_;  // per sector
  std::vector<double> range_;                       // per sector, +inf when empty
  std::vector<int> slot_;                           // per sector, index into points_ or -1
  // Per sector during Build(): the smallest squared range so far and its input point.
  struct Nearest {
    double range2;
    int point;
  };
  std::vector<Nearest> nearest_;
  // Compacted, row-major: the first occupied_count_ entries (sized for every sector once).
  std::vector<Eigen::Vector3d> points_;
  std::vector<int> occupied_;
  size_t occupied_count_ = 0;
  int skipped_ = 0;
  // The data's grid (see data_step()): per row and per column whether it holds a point, and the
  // neighbour tables.
  std::vector<int> row_has_data_;  // 0 or 1
  std::vector<int> column_has_data_;
  int data_step_ = 1;
  int tables_step_ = 0;  // the step the tables below were made for (0: none yet)
  std::vector<int> next_row_;
  std::vector<int> previous_row_;
  std::vector<int> next_column_;
  std::vector<int> previous_column_;
};

}  // namespace oabench::orm
