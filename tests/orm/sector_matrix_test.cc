#include "algorithms/orm/sector_matrix.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "environments/random_draws.h"
#include "tests/orm/random_scenes.h"
#include "tests/orm/synthetic_scan.h"

namespace oabench::orm {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

Eigen::Vector3d Spherical(double theta, double psi, double r) {
  return r * Eigen::Vector3d(std::cos(psi) * std::cos(theta), std::cos(psi) * std::sin(theta),
                             std::sin(psi));
}

TEST(SectorMatrixTest, ThreeDegreesGivesThe120By61MatrixOfTheThesis) {
  const SectorMatrix m;
  EXPECT_EQ(m.rows(), 120);
  EXPECT_EQ(m.columns(), 61);
  EXPECT_DOUBLE_EQ(m.sector_size_rad(), 3 * kDeg);
  const SectorMatrix five(5 * kDeg);
  EXPECT_EQ(five.rows(), 72);
  EXPECT_EQ(five.columns(), 37);
}

TEST(SectorMatrixTest, RejectsNonPositiveOrHugeSectorSizes) {
  EXPECT_THROW(SectorMatrix{0.0}, std::invalid_argument);
  EXPECT_THROW(SectorMatrix{-1.0}, std::invalid_argument);
  EXPECT_THROW(SectorMatrix{std::numeric_limits<double>::quiet_NaN()}, std::invalid_argument);
  EXPECT_THROW(SectorMatrix{2.0}, std::invalid_argument);
}

TEST(SectorMatrixTest, RowsRunFromPiDownwardAndColumnsFromTheUpperPole) {
  const SectorMatrix m;
  // Straight ahead: theta = 0 is row 60, psi = 0 is column 30.
  EXPECT_EQ(m.SectorOf(Eigen::Vector3d(1, 0, 0)), std::make_pair(60, 30));
  // Left (theta = pi/2) is row 30; right (theta = -pi/2) is row 90.
  EXPECT_EQ(m.SectorOf(Eigen::Vector3d(0, 1, 0)).first, 30);
  EXPECT_EQ(m.SectorOf(Eigen::Vector3d(0, -1, 0)).first, 90);
  // Half a step off a centre still rounds to that centre; a little more goes to the next one.
  EXPECT_EQ(m.SectorOf(Spherical(kPi - 5 * 3 * kDeg - 1.4 * kDeg, 0.0, 1.0)).first, 5);
  EXPECT_EQ(m.SectorOf(Spherical(kPi - 5 * 3 * kDeg - 1.6 * kDeg, 0.0, 1.0)).first, 6);
  EXPECT_EQ(m.SectorOf(Spherical(0.3, kPi / 2 - 10 * 3 * kDeg + 1.4 * kDeg, 1.0)).second, 10);
  EXPECT_EQ(m.SectorOf(Spherical(0.3, kPi / 2 - 10 * 3 * kDeg - 1.6 * kDeg, 1.0)).second, 11);
  // Every sector centre bins to its own sector (the polar columns share one centre ray).
  for (int i = 0; i < m.rows(); ++i) {
    for (int j = 1; j + 1 < m.columns(); ++j) {
      ASSERT_EQ(m.SectorOf(m.CenterDirection(i, j)), std::make_pair(i, j)) << i << " " << j;
      ASSERT_NEAR((m.center_direction(i, j) - m.CenterDirection(i, j)).norm(), 0.0, 1e-15);
    }
  }
}

TEST(SectorMatrixTest, AzimuthWrapsAroundBehindTheRobot) {
  const SectorMatrix m;
  // Just left of straight back (theta = pi - 1 deg) and just right of it (theta = -pi + 1 deg)
  // are both in row 0, the sector centred on theta = pi.
  EXPECT_EQ(m.SectorOf(Spherical(kPi - 1 * kDeg, 0.0, 1.0)).first, 0);
  EXPECT_EQ(m.SectorOf(Spherical(-kPi + 1 * kDeg, 0.0, 1.0)).first, 0);
  EXPECT_EQ(m.SectorOf(Spherical(-kPi + 2 * kDeg, 0.0, 1.0)).first, 119);
  EXPECT_EQ(m.WrapRow(-1), 119);
  EXPECT_EQ(m.WrapRow(120), 0);
  // Rows 0 and 119 are neighbours; elevation does not wrap.
  EXPECT_TRUE(m.AreNeighbours(0, 30, 119, 31));
  EXPECT_TRUE(m.AreNeighbours(119, 30, 0, 29));
  EXPECT_FALSE(m.AreNeighbours(0, 30, 118, 30));
  EXPECT_FALSE(m.AreNeighbours(5, 0, 5, 60));
  EXPECT_TRUE(m.AreNeighbours(5, 0, 5, 1));
  EXPECT_FALSE(m.AreNeighbours(5, 10, 5, 10));  // a sector is not its own neighbour
  EXPECT_FALSE(m.AreNeighbours(5, 10, 5, 12));
  EXPECT_FALSE(m.AreNeighbours(5, -1, 5, 0));  // no column outside the matrix
}

TEST(SectorMatrixTest, ContiguityNeedsBothSectorsOccupiedAcrossTheWrap) {
  SectorMatrix m;
  const std::vector<Eigen::Vector3d> points = {Spherical(kPi - 0.5 * kDeg, 0.0, 2.0),
                                               Spherical(-kPi + 2.5 * kDeg, 0.0, 2.5),
                                               Spherical(0.0, 0.0, 1.0)};
  m.Build(points);
  ASSERT_TRUE(m.occupied(0, 30));
  ASSERT_TRUE(m.occupied(119, 30));
  EXPECT_TRUE(m.AreContiguous(0, 30, 119, 30));
  EXPECT_FALSE(m.AreContiguous(0, 30, 1, 30));   // row 1 is empty
  EXPECT_FALSE(m.AreContiguous(60, 30, 0, 30));  // not neighbours
}

TEST(SectorMatrixTest, KeepsTheNearestPointOfEachSector) {
  SectorMatrix m;
  const std::vector<Eigen::Vector3d> points = {
      Spherical(0.01, 0.01, 3.0), Spherical(-0.01, 0.0, 1.5), Spherical(0.0, -0.01, 2.0),
      Spherical(kPi / 2, 0.0, 4.0)};
  m.Build(points);
  const auto [i, j] = m.SectorOf(Eigen::Vector3d(1, 0, 0));
  ASSERT_TRUE(m.occupied(i, j));
  EXPECT_NEAR(m.range(i, j), 1.5, 1e-12);
  EXPECT_EQ(m.point(i, j), points[1]);
  EXPECT_NEAR(m.range(30, 30), 4.0, 1e-12);
  EXPECT_EQ(m.points().size(), 2u);
  EXPECT_TRUE(std::isinf(m.range(0, 0)));
  EXPECT_FALSE(m.occupied(0, 0));
  // Row-major: (30, 30) comes before (60, 30).
  ASSERT_EQ(m.occupied_sectors().size(), 2u);
  EXPECT_EQ(m.occupied_sectors()[0], m.Index(30, 30));
  EXPECT_EQ(m.occupied_sectors()[1], m.Index(i, j));
  EXPECT_EQ(m.slot(i, j), 1);
  EXPECT_EQ(m.points()[m.slot(30, 30)], points[3]);
}

TEST(SectorMatrixTest, PolesAreColumnsOfTheirOwn) {
  SectorMatrix m;
  const std::vector<Eigen::Vector3d> points = {
      Eigen::Vector3d(0, 0, 5), Eigen::Vector3d(0, 0, -2), Spherical(1.0, 89 * kDeg, 1.0),
      Spherical(1.0, 88 * kDeg, 1.0), Spherical(-2.0, -89 * kDeg, 3.0)};
  m.Build(points);
  EXPECT_EQ(m.SectorOf(points[0]), std::make_pair(60, 0));  // no azimuth: theta = 0
  EXPECT_EQ(m.SectorOf(points[1]), std::make_pair(60, 60));
  EXPECT_EQ(m.SectorOf(points[2]).second, 0);
  EXPECT_EQ(m.SectorOf(points[3]).second, 1);
  EXPECT_EQ(m.SectorOf(points[4]).second, 60);
  EXPECT_NEAR(m.range(60, 0), 5.0, 1e-12);
  EXPECT_NEAR(m.range(60, 60), 2.0, 1e-12);
  EXPECT_EQ(m.skipped_points(), 0);
}

TEST(SectorMatrixTest, SkipsAndCountsNonFinitePointsAndTheOrigin) {
  SectorMatrix m;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Eigen::Vector3d> points = {
      Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d(1, inf, 0), Eigen::Vector3d(-inf, 0, 1),
      Eigen::Vector3d::Zero(),    Eigen::Vector3d(1, 0, 0),   Eigen::Vector3d(0, nan, nan)};
  m.Build(points);
  EXPECT_EQ(m.skipped_points(), 5);
  ASSERT_EQ(m.points().size(), 1u);
  EXPECT_EQ(m.points()[0], Eigen::Vector3d(1, 0, 0));
}

TEST(SectorMatrixTest, RebuildForgetsThePreviousCloud) {
  SectorMatrix m;
  const std::vector<Eigen::Vector3d> first = {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)};
  const std::vector<Eigen::Vector3d> second = {Eigen::Vector3d(0, 0, 2)};
  m.Build(first);
  EXPECT_EQ(m.points().size(), 2u);
  m.Build(second);
  ASSERT_EQ(m.points().size(), 1u);
  EXPECT_FALSE(m.occupied(60, 30));
  EXPECT_NEAR(m.range(60, 0), 2.0, 1e-12);
  m.Build({});
  EXPECT_TRUE(m.points().empty());
  EXPECT_EQ(m.skipped_points(), 0);
}

TEST(SectorMatrixTest, AgreesWithPlainSphericalBinningOnARandomCloud) {
  // Reference: the thesis' definition written out directly with atan2/asin and a nearest search.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss(0.0, 3.0);
  std::vector<Eigen::Vector3d> cloud(20000);
  for (auto& p : cloud) p = DrawLastFirst<3>([&](int) { return gauss(rng); });
  SectorMatrix m;
  m.Build(cloud);
  std::vector<double> nearest(m.rows() * m.columns(), std::numeric_limits<double>::infinity());
  const double step = 3 * kDeg;
  for (const auto& p : cloud) {
    const double r = p.norm();
    const double theta = std::atan2(p.y(), p.x());
    const double psi = std::asin(p.z() / r);
    const int i = ((static_cast<int>(std::lround((kPi - theta) / step)) % 120) + 120) % 120;
    const int j = static_cast<int>(std::lround((kPi / 2 - psi) / step));
    nearest[i * 61 + j] = std::min(nearest[i * 61 + j], r);
  }
  int mismatches = 0;
  for (int i = 0; i < 120; ++i) {
    for (int j = 0; j < 61; ++j) {
      if (std::abs(nearest[i * 61 + j] - m.range(i, j)) > 1e-9 &&
          !(std::isinf(nearest[i * 61 + j]) && std::isinf(m.range(i, j)))) {
        ++mismatches;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
}

// The border rule (sector_matrix.h): with C_b the elevation between columns b and b + 1 and
// B_b the azimuth between rows b and b + 1, a direction lies in the column j with
// z cos C - h sin C <= 0 for the borders above it and > 0 for those below (that is, j counts the
// borders with <= 0), and in the row i (unwrapped, `rows` is row 0) with
// y cos B - x sin B <= 0 for B_{i-1} and > 0 for B_i (the azimuth test is a sign of
// sin(theta - B), so it is only meaningful for the borders next to the direction, found here
// from atan2). Reference: those tests on every candidate border; the matrix evaluates one per
// angle after a table guess. Directions on every border and 1e-16 .. 1e-9 rad beside it, at
// sector sizes that do and do not divide the circle, and random ones.
TEST(SectorMatrixTest, BinsByTheDocumentedSignRuleExactlyAtSectorBorders) {
  for (const double size_deg : {3.0, 1.0, 7.3, 0.5, 30.0}) {
    const SectorMatrix m(size_deg * kDeg);
    const double row_step = m.row_step_rad();
    const double column_step = m.column_step_rad();
    // The elevation borders' cosines and sines, computed once (the reference's rule is the same
    // sign test at every border; computing them per query made this test take minutes).
    std::vector<double> border_cos, border_sin;
    for (int b = 0; b + 1 < m.columns(); ++b) {
      const double psi = kPi / 2 - (b + 0.5) * column_step;
      border_cos.push_back(std::cos(psi));
      border_sin.push_back(std::sin(psi));
    }
    auto reference = [&](const Eigen::Vector3d& d) {
      const double h = std::sqrt(d.x() * d.x() + d.y() * d.y());
      // j = the number of borders b with z cos(psi_b) - h sin(psi_b) <= 0. psi_b falls with b,
      // so the test holds for the first borders only, except that rounding may flip borders
      // right at the direction: find the change by bisection, then count exactly over the
      // borders near it (those further away are more than a sector from the direction, where
      // the sign is far beyond rounding).
      const int borders = static_cast<int>(border_cos.size());
      auto at_or_above = [&](int b) { return d.z() * border_cos[b] - h * border_sin[b] <= 0.0; };
      int lo = 0;
      int hi = borders;  // at_or_above holds below lo and fails from hi on (up to rounding)
      while (lo < hi) {
        const int mid = (lo + hi) / 2;
        if (at_or_above(mid))
          lo = mid + 1;
        else
          hi = mid;
      }
      const int window_lo = std::max(0, lo - 3);
      const int window_hi = std::min(borders, lo + 3);
      int j = window_lo;
      for (int b = window_lo; b < window_hi; ++b) j += at_or_above(b);
      if (h == 0.0) {
        return std::make_pair(m.WrapRow(static_cast<int>(std::lround(kPi / row_step))), j);
      }
      auto at_or_before = [&](int b) {  // theta <= B_b, for a border next to the direction
        const double theta = kPi - (b + 0.5) * row_step;
        return d.y() * std::cos(theta) - d.x() * std::sin(theta) <= 0.0;
      };
      const double unwrapped = (kPi - std::atan2(d.y(), d.x())) / row_step;
      int found = -1;
      int solutions = 0;
      for (int i = std::max(0, static_cast<int>(unwrapped) - 2);
           i <= std::min(m.rows(), static_cast<int>(unwrapped) + 2); ++i) {
        if (std::abs(i - unwrapped) > 1.5) continue;
        if ((i == 0 || at_or_before(i - 1)) && (i == m.rows() || !at_or_before(i))) {
          found = i;
          ++solutions;
        }
      }
      EXPECT_EQ(solutions, 1);
      return std::make_pair(found == m.rows() ? 0 : found, j);
    };
    int checked = 0;
    int on_border_mismatches = 0;
    for (int i = 0; i <= m.rows(); ++i) {
      for (int j = 0; j + 1 < m.columns(); ++j) {
        const double theta = kPi - (i + 0.5) * row_step;
        const double psi = kPi / 2 - (j + 0.5) * column_step;
        for (const double dt : {0.0, 1e-16, -1e-16, 1e-12, -1e-9, 0.25 * row_step}) {
          for (const double dp : {0.0, 2e-16, -1e-15, 1e-12, -0.3 * column_step}) {
            const Eigen::Vector3d d = Spherical(theta + dt, psi + dp, 2.5);
            on_border_mismatches += m.SectorOf(d) != reference(d);
            ++checked;
          }
        }
      }
    }
    std::mt19937_64 rng(31);
    std::normal_distribution<double> gauss(0.0, 1.0);
    int random_mismatches = 0;
    for (int n = 0; n < 20000; ++n) {
      const Eigen::Vector3d d = DrawLastFirst<3>([&](int) { return gauss(rng); });
      random_mismatches += m.SectorOf(d) != reference(d);
    }
    EXPECT_GT(checked, 1000);
    EXPECT_EQ(on_border_mismatches, 0) << size_deg;
    EXPECT_EQ(random_mismatches, 0) << size_deg;
  }
}

// Build() bins with the same rule as SectorOf(): each sector keeps the nearest of its points.
TEST(SectorMatrixTest, BuildKeepsTheNearestPointOfEverySectorOfSectorOf) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss(0.0, 2.0);
  std::vector<Eigen::Vector3d> cloud(30000);
  for (auto& p : cloud) p = DrawLastFirst<3>([&](int) { return gauss(rng); });
  SectorMatrix m(2.0 * kDeg);
  m.Build(cloud);
  std::vector<int> nearest(m.rows() * m.columns(), -1);
  for (int n = 0; n < static_cast<int>(cloud.size()); ++n) {
    const auto [i, j] = m.SectorOf(cloud[n]);
    int& k = nearest[m.Index(i, j)];
    if (k < 0 || cloud[n].squaredNorm() < cloud[k].squaredNorm()) k = n;
  }
  for (int i = 0; i < m.rows(); ++i) {
    for (int j = 0; j < m.columns(); ++j) {
      const int k = nearest[m.Index(i, j)];
      ASSERT_EQ(m.occupied(i, j), k >= 0) << i << " " << j;
      if (k >= 0) {
        EXPECT_EQ(m.point(i, j), cloud[k]);
      }
    }
  }
}

// A closed room around the robot (floor, ceiling, four walls) with a few boxes inside: every
// ray hits something, as in the suite's scenes.
std::vector<testing::Box> RoomWithBoxes() {
  using testing::Box;
  return {Box{{0, 0, -1.55}, {6, 6, 0.05}}, Box{{0, 0, 2.05}, {6, 6, 0.05}},
          Box{{5.05, 0, 0}, {0.05, 6, 2}},  Box{{-5.05, 0, 0}, {0.05, 6, 2}},
          Box{{0, 5.05, 0}, {6, 0.05, 2}},  Box{{0, -5.05, 0}, {6, 0.05, 2}},
          Box{{2, 1, 0}, {0.3, 0.4, 1}},    Box{{-1, -2.5, -0.5}, {0.5, 0.2, 0.8}}};
}

// The data's step (sector_matrix.h, data_step()): how many sectors apart a sensor's neighbouring
// rays land. A sensor of s deg into 3 deg sectors: s / 3 sectors, rounded up when the rays land
// 1 and 2 (or 2 and 3) sectors apart in turn.
TEST(SectorMatrixTest, DataStepIsHowManySectorsApartTheSensorsRaysLand) {
  struct Case {
    double sensor_deg;
    double sector_deg;
    int step;
  };
  for (const Case& c : {Case{3, 3, 1}, Case{6, 3, 2}, Case{9, 3, 3}, Case{12, 3, 4},
                        Case{4, 3, 2}, Case{5, 3, 2}, Case{7, 3, 3}, Case{6, 2, 3},
                        Case{6, 1.5, 4}, Case{2, 2, 1}, Case{12, 6, 2}, Case{6, 6, 1}}) {
    SectorMatrix m(c.sector_deg * kDeg);
    m.Build(testing::ScanBoxes(RoomWithBoxes(), c.sensor_deg * kDeg));
    EXPECT_EQ(m.data_step(), c.step) << c.sensor_deg << " deg rays into " << c.sector_deg
                                     << " deg sectors";
  }
}

// What a real scan adds does not move the step: dropout (a row or column holds data when any of
// its sectors does), range noise (directions stay on the grid), a partial field of view (its
// borders are free space, not gaps of the grid). The same holds on a matched grid: step 1.
TEST(SectorMatrixTest, DataStepIgnoresDropoutNoiseAndAPartialFieldOfView) {
  for (const double sensor_deg : {3.0, 6.0}) {
    const std::vector<Eigen::Vector3d> scan =
        testing::ScanBoxes(RoomWithBoxes(), sensor_deg * kDeg);
    for (const double dropout : {0.05, 0.3, 0.6}) {
      SectorMatrix m;
      m.Build(testing::Degrade(scan, dropout, 0.03, 11));
      EXPECT_EQ(m.data_step(), sensor_deg / 3) << sensor_deg << " deg, dropout " << dropout;
    }
    // The last: a 2D scanner's ring, one column (that axis has no gaps and does not vote).
    for (const auto& [azimuth_fov, elevation_fov] :
         {std::pair{120.0, 60.0}, std::pair{360.0, 30.0}, std::pair{60.0, 180.0},
          std::pair{360.0, 0.0}}) {
      SectorMatrix m;
      m.Build(testing::KeepFieldOfView(scan, azimuth_fov, elevation_fov));
      EXPECT_EQ(m.data_step(), sensor_deg / 3)
          << sensor_deg << " deg, field of view " << azimuth_fov << " x " << elevation_fov;
    }
  }
}

// Matched data whose rows (or columns) are not all filled must keep step 1: a fence of thin posts
// with one free row between posts, without a floor, leaves every second row empty at every
// elevation, which alone looks like 6 deg data; its columns (each post is seen from top to
// bottom) show the 3 deg grid. Too little data to tell (a few points) is step 1 too.
TEST(SectorMatrixTest, MatchedDataWithEmptyRowsOrFewPointsKeepsStepOne) {
  std::vector<testing::Box> fence;
  for (int k = -10; k <= 10; ++k) {
    // Posts 4 cm wide every 6 deg of azimuth, 3 m away: each fills one 3 deg row.
    const double theta = 6.0 * k * kDeg;
    fence.push_back({{3.0 * std::cos(theta), 3.0 * std::sin(theta), 0.0}, {0.02, 0.02, 1.5}});
  }
  SectorMatrix m;
  m.Build(testing::ScanBoxes(fence));
  int filled_rows = 0;
  for (int i = 0; i < m.rows(); ++i) {
    bool filled = false;
    for (int j = 0; j < m.columns(); ++j) filled |= m.occupied(i, j);
    filled_rows += filled;
  }
  // Along the rows alone this is 6 deg data (21 rows two apart); the columns say 3 deg.
  ASSERT_EQ(filled_rows, 21) << "one row per post";
  EXPECT_EQ(m.data_step(), 1);

  m.Build(std::vector<Eigen::Vector3d>{Spherical(0.0, 0.0, 2.0), Spherical(6 * kDeg, 0.0, 2.0),
                                       Spherical(0.0, 6 * kDeg, 2.0)});
  EXPECT_EQ(m.data_step(), 1);
  m.Build({});
  EXPECT_EQ(m.data_step(), 1);
}

// A scattered cloud (not a scan: no grid at all) keeps the neighbours of the sectors: its gaps
// between filled rows are spread over many lengths, which no coarse grid gives. A few dozen
// points can pass for a grid by chance (measured: 1 of 25,000 clouds of 3 to 40 clusters; with a
// share of longer gaps instead of their even spread as the test of a step between whole sectors,
// 44 of 500), so the bound is a rate.
TEST(SectorMatrixTest, ScatteredCloudsKeepStepOne) {
  std::mt19937_64 rng(23);
  SectorMatrix m;
  int clouds = 0;
  int coarse = 0;
  for (const auto& [clusters, points] : {std::pair{3, 6}, std::pair{6, 40}, std::pair{10, 100}}) {
    for (int k = 0; k < 1000; ++k) {
      const testing::RandomScene scene = testing::MakeRandomScene(rng, clusters, points);
      m.Build(scene.points_R);
      coarse += m.data_step() != 1;
      ++clouds;
    }
  }
  EXPECT_LE(coarse, clouds / 1000) << coarse << " of " << clouds;
}

// On 6 deg data in 3 deg sectors the neighbours are the sectors two away, across the azimuth
// wrap too; a row (column) without data within the step gives the one a step away, and there is
// no column past a pole.
TEST(SectorMatrixTest, NeighboursFollowTheDataGridAcrossTheWrapAndAtThePoles) {
  SectorMatrix m;
  m.Build(testing::ScanBoxes(RoomWithBoxes(), 6 * kDeg));
  ASSERT_EQ(m.data_step(), 2);
  EXPECT_EQ(m.next_row(118), 0);
  EXPECT_EQ(m.previous_row(0), 118);
  EXPECT_EQ(m.next_row(30), 32);
  EXPECT_EQ(m.previous_row(31), 30);  // an empty row's neighbours: the rows with data beside it
  EXPECT_EQ(m.next_row(31), 32);
  EXPECT_EQ(m.next_column(58), 60);
  EXPECT_EQ(m.next_column(60), -1);
  EXPECT_EQ(m.previous_column(0), -1);
  EXPECT_EQ(m.previous_column(2), 0);
  ASSERT_TRUE(m.occupied(0, 30) && m.occupied(118, 30) && m.occupied(2, 32));
  EXPECT_TRUE(m.AreContiguous(0, 30, 118, 30));
  EXPECT_TRUE(m.AreContiguous(118, 30, 0, 30));
  EXPECT_TRUE(m.AreContiguous(0, 30, 2, 32));
  EXPECT_FALSE(m.AreNeighbours(0, 30, 1, 30));  // between the rays: on no ray of the grid
  EXPECT_FALSE(m.AreNeighbours(0, 30, 4, 30));
  EXPECT_FALSE(m.AreContiguous(0, 30, 0, 31));  // column 31 holds no data

  // The same scan seen through a 120 deg azimuth field: the field's first row has no row with
  // data before it within the step, so its neighbour there is the row a step away (empty: an
  // edge against free space).
  m.Build(testing::KeepFieldOfView(testing::ScanBoxes(RoomWithBoxes(), 6 * kDeg), 120, 180));
  ASSERT_EQ(m.data_step(), 2);
  const int first = m.SectorOf(Spherical(60 * kDeg, 0.0, 1.0)).first;
  EXPECT_EQ(first, 40);
  EXPECT_EQ(m.previous_row(first), 38);
  EXPECT_FALSE(m.occupied(38, 30));
  EXPECT_EQ(m.next_row(first), 42);
}

}  // namespace
}  // namespace oabench::orm
