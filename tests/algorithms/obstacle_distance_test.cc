// The motion law's d_obs from a scan (algorithms/obstacle_distance.h): the nearest point of an
// exact scan, and under range noise the least cell median, which keeps near the true distance
// where the nearest noisy sample falls several deviations short of it.
#include "algorithms/obstacle_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace oabench {
namespace {

constexpr double kStep_rad = 3.0 * std::numbers::pi / 180.0;

// A full-sphere 3 deg scan in the sensor's grid order (environments/range_sensor.h): ray (i, j)
// at azimuth pi - i step and elevation pi/2 - j step, at the range `range_of(i, j)`.
std::vector<Eigen::Vector3d> Scan(const std::function<double(int, int)>& range_of) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 120; ++i) {
    for (int j = 0; j <= 60; ++j) {
      const double theta = std::numbers::pi - i * kStep_rad;
      const double psi = std::numbers::pi / 2 - j * kStep_rad;
      const Eigen::Vector3d u(std::cos(psi) * std::cos(theta), std::cos(psi) * std::sin(theta),
                              std::sin(psi));
      points.push_back(range_of(i, j) * u);
    }
  }
  return points;
}

TEST(ObstacleDistance, OneRayCellsGiveTheNearestFinitePoint) {
  ObstacleDistanceEstimator nearest(kStep_rad, 1);
  std::vector<Eigen::Vector3d> points = Scan([](int i, int j) { return 2.0 + 0.01 * (i + j); });
  points[100] = Eigen::Vector3d(0.0, 1.25, 0.0);
  points[5] = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_DOUBLE_EQ(nearest.DistanceFromCentre(points), 1.25);
  EXPECT_EQ(nearest.DistanceFromCentre({}), std::numeric_limits<double>::infinity());
}

// A tube's wall all around the robot, 0.45 m from its centre, seen with 3 cm range noise and 5%
// dropout: the nearest of the ~7000 samples is more than 3 deviations short (about 0.34 m); the
// least cell median stays within 2 deviations of 0.45 m.
TEST(ObstacleDistance, NoisyCellMediansKeepNearTheTrueDistanceWhereTheNearestSampleDoesNot) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.03);
  std::uniform_real_distribution<double> draw(0.0, 1.0);
  std::vector<Eigen::Vector3d> points = Scan([&](int, int) { return 0.45 + noise(rng); });
  std::erase_if(points, [&](const Eigen::Vector3d&) { return draw(rng) < 0.05; });
  ObstacleDistanceEstimator nearest(kStep_rad, 1);
  ObstacleDistanceEstimator cells(kStep_rad, 3);
  EXPECT_LT(nearest.DistanceFromCentre(points), 0.45 - 3 * 0.03);
  EXPECT_NEAR(cells.DistanceFromCentre(points), 0.45, 2 * 0.03);
}

// Without noise a cell's median is a surface's range when the surface fills most of the cell: a
// post two ray columns wide (of a cell's three) counts, one column wide it does not (the
// documented limit: 3 deg at 0.8 m is 4 cm).
TEST(ObstacleDistance, APostCountsWhenItFillsMostOfACell) {
  ObstacleDistanceEstimator cells(kStep_rad, 3);
  const auto post = [](int columns) {
    return Scan([columns](int i, int) { return i < columns ? 0.8 : 3.0; });
  };
  EXPECT_DOUBLE_EQ(cells.DistanceFromCentre(post(2)), 0.8);
  EXPECT_DOUBLE_EQ(cells.DistanceFromCentre(post(1)), 3.0);
}

// The cells follow the sensor's grid: two ray columns 0.9 m away, the first and the last of one
// cell (columns 21 and 23), fill two thirds of it and count; turned by a whole cell (3 rays) they
// still do, turned by one ray they fall into two cells and do not. Repeating a scan reuses the
// buffers with the same result.
TEST(ObstacleDistance, CellsFollowTheSensorsGrid) {
  ObstacleDistanceEstimator cells(kStep_rad, 3);
  const auto ranges = [](int shift) {
    return Scan([shift](int i, int) {
      const int column = (i + 120 - shift) % 120;
      return column == 21 || column == 23 ? 0.9 : 2.0;
    });
  };
  EXPECT_DOUBLE_EQ(cells.DistanceFromCentre(ranges(0)), 0.9);
  EXPECT_DOUBLE_EQ(cells.DistanceFromCentre(ranges(3)), 0.9);
  EXPECT_DOUBLE_EQ(cells.DistanceFromCentre(ranges(1)), 2.0);
  EXPECT_DOUBLE_EQ(cells.DistanceFromCentre(ranges(0)), 0.9);
  EXPECT_THROW(ObstacleDistanceEstimator(0.0, 3), std::invalid_argument);
  EXPECT_THROW(ObstacleDistanceEstimator(kStep_rad, 0), std::invalid_argument);
}

}  // namespace
}  // namespace oabench
