// The thesis' motion law (Vikenmark 2006, section 3.4; spec section 5).
#include "algorithms/motion_law.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>

namespace oabench {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFar_m = std::numeric_limits<double>::infinity();
constexpr double kRadius_m = 0.3;

Eigen::Vector3d Direction(double azimuth_rad, double elevation_rad) {
  return {std::cos(elevation_rad) * std::cos(azimuth_rad),
          std::cos(elevation_rad) * std::sin(azimuth_rad), std::sin(elevation_rad)};
}

MotionLawParameters ThesisLaw() { return {MotionLawKind::kThesis, 0.3, 0.7, 0.6}; }

TEST(MotionLaw, Thesis_Section3_4_SpeedAndTurnRateAtSampleAngles) {
  for (const double theta_deg : {0.0, 10.0, 30.0, 45.0, 60.0, 89.0}) {
    const double theta = theta_deg * kPi / 180.0;
    const MotionCommand c =
        ComputeMotionCommand(Direction(theta, 0.0), kFar_m, kRadius_m, ThesisLaw(), kFar_m);
    EXPECT_NEAR(c.speed_mps, 0.3 * (kPi / 2 - theta) / (kPi / 2), 1e-12) << theta_deg;
    EXPECT_NEAR(c.turn_rate_radps, 0.7 * theta / (kPi / 2), 1e-12) << theta_deg;
    EXPECT_NEAR(c.heading_error_rad, theta, 1e-12);
  }
}

TEST(MotionLaw, Thesis_Section3_4_NoBackwardMotionBeyondNinetyDegrees) {
  for (const double theta_deg : {90.0, 100.0, 135.0, 179.0, 180.0}) {
    const double theta = theta_deg * kPi / 180.0;
    const MotionCommand c =
        ComputeMotionCommand(Direction(theta, 0.0), kFar_m, kRadius_m, ThesisLaw(), kFar_m);
    EXPECT_EQ(c.speed_mps, 0.0) << theta_deg;
    EXPECT_NEAR(c.turn_rate_radps, 0.7, 1e-12) << "turns on the spot at w_max";
  }
}

TEST(MotionLaw, TurnAxisTurnsTheHeadingTowardTheDirection) {
  const Eigen::Vector3d up_left = Direction(0.5, 0.4);
  const MotionCommand c = ComputeMotionCommand(up_left, kFar_m, kRadius_m, ThesisLaw(), kFar_m);
  // Rotating e_x a little about the axis must bring it closer to the direction.
  const Eigen::Vector3d turned = Eigen::AngleAxisd(0.01, c.turn_axis_R) * Eigen::Vector3d::UnitX();
  EXPECT_GT(turned.dot(up_left), Eigen::Vector3d::UnitX().dot(up_left));
  EXPECT_NEAR(c.turn_axis_R.norm(), 1.0, 1e-12);
  // Elevation alone turns about -e_y (nose up), azimuth alone about e_z.
  EXPECT_TRUE(ComputeMotionCommand(Direction(0.0, 0.3), kFar_m, kRadius_m, ThesisLaw(), kFar_m)
                  .turn_axis_R.isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(ComputeMotionCommand(Direction(0.3, 0.0), kFar_m, kRadius_m, ThesisLaw(), kFar_m)
                  .turn_axis_R.isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(MotionLaw, Thesis_Section3_4_SpeedScaledInsideTheSecurityDistance) {
  const Eigen::Vector3d ahead = Eigen::Vector3d::UnitX();
  EXPECT_NEAR(ComputeMotionCommand(ahead, 0.3, kRadius_m, ThesisLaw(), kFar_m).speed_mps, 0.15, 1e-12);
  EXPECT_NEAR(ComputeMotionCommand(ahead, 0.6, kRadius_m, ThesisLaw(), kFar_m).speed_mps, 0.3, 1e-12);
  EXPECT_NEAR(ComputeMotionCommand(ahead, 2.0, kRadius_m, ThesisLaw(), kFar_m).speed_mps, 0.3, 1e-12);
  EXPECT_EQ(ComputeMotionCommand(ahead, -0.1, kRadius_m, ThesisLaw(), kFar_m).speed_mps, 0.0)
      << "a penetrating clearance stops translation, never reverses it";
}

TEST(MotionLaw, AvoiderSpeedCanOnlyLowerTheSpeed) {
  const Eigen::Vector3d ahead = Eigen::Vector3d::UnitX();
  EXPECT_NEAR(ComputeMotionCommand(ahead, kFar_m, kRadius_m, ThesisLaw(), 0.1).speed_mps, 0.1, 1e-12);
  EXPECT_NEAR(ComputeMotionCommand(ahead, kFar_m, kRadius_m, ThesisLaw(), 5.0).speed_mps, 0.3, 1e-12);
}

TEST(MotionLaw, IdealHolonomicMovesAlongAnyDirectionWithoutTurning) {
  MotionLawParameters law = ThesisLaw();
  law.kind = MotionLawKind::kIdealHolonomic;
  const MotionCommand c = ComputeMotionCommand(Direction(2.5, -0.3), 0.3, kRadius_m, law, kFar_m);
  EXPECT_NEAR(c.speed_mps, 0.15, 1e-12);
  EXPECT_EQ(c.turn_rate_radps, 0.0);
}

// The thesis does not say where d_obs (eq. 3.31) is measured from; both readings are offered.
TEST(MotionLaw, ObstacleDistanceFromTheCentreAddsTheRadius) {
  MotionLawParameters law = ThesisLaw();
  law.d_obs_from = ObstacleDistanceFrom::kCentre;
  const Eigen::Vector3d ahead = Eigen::Vector3d::UnitX();
  // A tube of radius 0.5 m around a robot of 0.3 m: clearance 0.2 m, centre distance 0.5 m.
  EXPECT_NEAR(ComputeMotionCommand(ahead, 0.2, kRadius_m, law, kFar_m).speed_mps, 0.25, 1e-12);
  EXPECT_NEAR(ComputeMotionCommand(ahead, 0.2, kRadius_m, ThesisLaw(), kFar_m).speed_mps, 0.1,
              1e-12);
  EXPECT_EQ(ParseObstacleDistanceFrom("centre"), ObstacleDistanceFrom::kCentre);
  EXPECT_EQ(ParseObstacleDistanceFrom("surface"), ObstacleDistanceFrom::kSurface);
  EXPECT_ANY_THROW(ParseObstacleDistanceFrom("center"));
}

TEST(MotionLaw, ParsesItsNames) {
  EXPECT_EQ(ParseMotionLawKind("thesis"), MotionLawKind::kThesis);
  EXPECT_EQ(ParseMotionLawKind("heading"), MotionLawKind::kHeading);
  EXPECT_EQ(ParseMotionLawKind("holonomic"), MotionLawKind::kIdealHolonomic);
  EXPECT_ANY_THROW(ParseMotionLawKind("diff"));
}

}  // namespace
}  // namespace oabench
