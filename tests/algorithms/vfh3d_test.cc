// Unit tests of 3DVFH+ (algorithms/vfh3d/): the polar grid, the enlargement, the hysteresis, the
// opening rules and the cost.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "algorithms/input_error.h"
#include "algorithms/registry.h"
#include "algorithms/vfh3d/vfh3d_avoider.h"
#include "environments/random_draws.h"

namespace oabench {
namespace {

using Vec = Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;

double Angle(const Vec& a, const Vec& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

TEST(PolarGrid, EveryCellCentreFallsInItsOwnCell) {
  const vfh3d::PolarGrid grid(5.0);
  EXPECT_EQ(grid.elevations(), 36);
  EXPECT_EQ(grid.azimuths(), 72);
  for (int k = 0; k < grid.size(); ++k) EXPECT_EQ(grid.CellOf(grid.direction(k)), k);
}

TEST(PolarGrid, ConeCoversExactlyTheCellsWithinItsAngle) {
  const vfh3d::PolarGrid grid(5.0);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_real_distribution<double> half_angle(0.01, 1.6);
  std::vector<double> histogram(grid.size());
  for (int trial = 0; trial < 200; ++trial) {
    Vec u = DrawLastFirst<3>([&](int) { return unit(rng); });
    if (trial < 4) u = Vec(0, 0.01 * trial, trial % 2 ? 1 : -1);  // near the poles
    u.normalize();
    const double gamma = half_angle(rng);
    std::fill(histogram.begin(), histogram.end(), 0.0);
    grid.AddCone(u, gamma, 1.0, histogram);
    for (int k = 0; k < grid.size(); ++k) {
      const double angle = Angle(grid.direction(k), u);
      if (std::abs(angle - gamma) < 1e-9) continue;  // on the rim: either way is right
      EXPECT_EQ(histogram[k], angle < gamma ? 1.0 : 0.0)
          << "trial " << trial << " cell " << k << " angle " << angle << " gamma " << gamma;
    }
  }
}

TEST(PolarGrid, ClearanceIsTheAngleToTheNearestBlockedCellWithinAFewPercent) {
  vfh3d::PolarGrid grid(5.0);
  std::vector<std::uint8_t> blocked(grid.size(), 0);
  std::vector<double> clearance(grid.size());
  grid.Clearance(blocked, clearance);
  EXPECT_TRUE(std::isinf(clearance[0])) << "nothing blocked: unbounded clearance";
  const int a = grid.CellOf({1, 0.2, 0.1});
  const int b = grid.CellOf({-0.3, -1, 0.7});
  blocked[a] = blocked[b] = 1;
  grid.Clearance(blocked, clearance);
  for (int k = 0; k < grid.size(); ++k) {
    const double exact = std::min(grid.Angle(k, a), grid.Angle(k, b));
    // A path along the grid is never shorter than the great circle, and at most ~8% longer.
    EXPECT_GE(clearance[k], exact - 1e-9);
    EXPECT_LE(clearance[k], exact * 1.09 + 1e-9) << "cell " << k;
  }
}

// Points of an axis-aligned rectangle x = x_m (a wall facing the robot), every `step_m`, with
// a rectangular hole |y| < hole_half_width_m, |z| < hole_half_height_m (no hole when 0).
std::vector<Vec> Wall(double x_m, double half_width_m, double half_height_m,
                      double hole_half_width_m = 0.0, double hole_half_height_m = 0.0,
                      double step_m = 0.05) {
  std::vector<Vec> points;
  for (double y = -half_width_m; y <= half_width_m + 1e-9; y += step_m) {
    for (double z = -half_height_m; z <= half_height_m + 1e-9; z += step_m) {
      if (std::abs(y) < hole_half_width_m && std::abs(z) < hole_half_height_m) continue;
      points.push_back({x_m, y, z});
    }
  }
  return points;
}

TEST(Vfh3dAvoider, FreeSpaceGoesStraightForTheGoal) {
  Vfh3dAvoider avoider;
  AvoiderInput input;
  input.goal_R = {2, -1, 0.5};
  AvoiderOutput output;
  avoider.Step(input, &output);
  EXPECT_TRUE(output.direction_R.isApprox(input.goal_R.normalized()));
  EXPECT_EQ(avoider.last_choice(), Vfh3dAvoider::Choice::kGoal);
  EXPECT_EQ(output.status, AvoiderStatus::kOk);
}

TEST(Vfh3dAvoider, KeepsTheEnlargedObstacleOutOfTheChosenDirection) {
  Vfh3dAvoider avoider;
  const std::vector<Vec> wall = Wall(1.5, 0.5, 0.5);
  AvoiderInput input;
  input.points_R = wall;
  input.goal_R = {5, 0, 0};
  AvoiderOutput output;
  avoider.Step(input, &output);
  EXPECT_NE(avoider.last_choice(), Vfh3dAvoider::Choice::kGoal);
  // R + Ds = 0.9 m: every point's cone asin(0.9 / d) stays outside the chosen direction.
  for (const Vec& p : wall) {
    EXPECT_GT(Angle(output.direction_R, p), std::asin(0.9 / p.norm()) - 2.5 * kDeg);
  }
}

TEST(Vfh3dAvoider, EnlargementClosesADoorwayThatTheBareRobotFitsThrough) {
  // A 1.2 m x 1.2 m doorway 2 m ahead in a large wall; the goal behind it. The robot (0.6 m
  // across) fits; with Ds = 0.6 m every point is enlarged by 0.9 m and the doorway closes.
  const std::vector<Vec> wall = Wall(2.0, 3.0, 3.0, 0.6, 0.6);
  AvoiderInput input;
  input.points_R = wall;
  input.goal_R = {6, 0, 0};
  AvoiderOutput output;

  Vfh3dAvoider with_ds;
  with_ds.Step(input, &output);
  const int goal_cell = with_ds.grid().CellOf(input.goal_R);
  EXPECT_EQ(with_ds.binary_histogram()[goal_cell], 1) << "doorway closed by R + Ds";
  EXPECT_GT(Angle(output.direction_R, Vec::UnitX()), 30 * kDeg) << "it does not head through";

  Vfh3dAvoider::Parameters bare;
  bare.security_distance = 0.0;
  Vfh3dAvoider without_ds(bare);
  without_ds.Step(input, &output);
  EXPECT_EQ(without_ds.binary_histogram()[goal_cell], 0) << "R alone leaves the doorway open";
  EXPECT_EQ(without_ds.last_choice(), Vfh3dAvoider::Choice::kNarrowCentre);
  EXPECT_LT(Angle(output.direction_R, Vec::UnitX()), 5 * kDeg) << "the narrow opening's centre";
}

TEST(Vfh3dAvoider, BinaryHistogramHasHysteresisAndResetForgetsIt) {
  // One point straight ahead; with a = 1 and d_max = 3 its magnitude is 1 - d / 3.
  Vfh3dAvoider avoider;
  std::vector<Vec> points(1);
  AvoiderInput input;
  input.goal_R = {0, 5, 0};
  AvoiderOutput output;
  const int cell = avoider.grid().CellOf(Vec::UnitX());
  auto step_at = [&](double d) {
    points[0] = {d, 0, 0};
    input.points_R = points;
    avoider.Step(input, &output);
    return avoider.binary_histogram()[cell];
  };
  EXPECT_EQ(step_at(1.5), 0) << "0.5 is between the thresholds: stays free";
  EXPECT_EQ(step_at(0.9), 1) << "0.7 > 0.6: blocked";
  EXPECT_EQ(step_at(1.5), 1) << "0.5: stays blocked (hysteresis)";
  EXPECT_EQ(step_at(2.0), 0) << "0.33 < 0.4: free again";
  EXPECT_EQ(step_at(0.9), 1);
  avoider.Reset();
  EXPECT_EQ(step_at(1.5), 0) << "Reset forgets the blocked state";
}

TEST(Vfh3dAvoider, CostPrefersTheOpeningNearerTheGoal) {
  // A wide wall ahead and the goal up and to the left, past its edge: of all the candidates on
  // the border of the free region, the cheapest leans up-left with the goal (mu1 dominates).
  std::vector<Vec> points = Wall(2.0, 3.0, 3.0);
  AvoiderInput input;
  input.points_R = points;
  input.goal_R = {1, 3, 3};
  Vfh3dAvoider avoider;
  AvoiderOutput output;
  avoider.Step(input, &output);
  EXPECT_GT(output.direction_R.y(), 0.3);
  EXPECT_GT(output.direction_R.z(), 0.3);
}

TEST(Vfh3dAvoider, SealedInReportsNoSafeDirection) {
  // A cloud all around at 0.5 m: inside R + Ds, so every cell is blocked.
  std::vector<Vec> points;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 500; ++k) {
    points.push_back(DrawLastFirst<3>([&](int) { return normal(rng); }).normalized() * 0.5);
  }
  AvoiderInput input;
  input.points_R = points;
  input.goal_R = {3, 0, 0};
  Vfh3dAvoider avoider;
  AvoiderOutput output;
  avoider.Step(input, &output);
  EXPECT_EQ(output.status, AvoiderStatus::kNoSafeDirection);
  EXPECT_NEAR(output.direction_R.norm(), 1.0, 1e-9);
}

TEST(Vfh3dAvoider, ChoiceIsTheSameInTheRobotFrameWhateverTheRobotsAttitude) {
  AvoiderInput input;
  const std::vector<Vec> wall = Wall(1.5, 0.5, 0.5);
  input.points_R = wall;
  input.goal_R = {5, 0.3, 0};
  Vfh3dAvoider level;
  AvoiderOutput a;
  level.Step(input, &a);
  // Yawed by 90 deg: the world-aligned grid turns under the robot, but the azimuth grid is
  // symmetric under a quarter turn (72 cells), so the robot-frame answer is unchanged.
  input.R_WR = Eigen::AngleAxisd(std::numbers::pi / 2, Vec::UnitZ()).toRotationMatrix();
  Vfh3dAvoider yawed;
  AvoiderOutput b;
  yawed.Step(input, &b);
  EXPECT_TRUE(a.direction_R.isApprox(b.direction_R, 1e-9))
      << a.direction_R.transpose() << " vs " << b.direction_R.transpose();
}

TEST(Vfh3dAvoider, RejectsBadParametersWithTheirNames) {
  auto message_of = [](const ParameterAssignments& assignments) -> std::string {
    try {
      CreateAvoider("vfh3d", assignments);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message_of({{"cell_size_deg", "7"}}).find("cell_size_deg"), std::string::npos);
  EXPECT_NE(message_of({{"mu_goal", "3"}}).find("mu_goal > mu_heading + mu_previous"),
            std::string::npos);
  EXPECT_NE(message_of({{"threshold_low", "0.7"}}).find("threshold_low"), std::string::npos);
  EXPECT_NE(message_of({{"security_distance", "-1"}}).find("security_distance"), std::string::npos);
  EXPECT_EQ(message_of({{"cell_size_deg", "3"}, {"security_distance", "0.3"}}), "");
}

}  // namespace
}  // namespace oabench
