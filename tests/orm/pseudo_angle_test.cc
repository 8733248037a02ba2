#include "algorithms/orm/pseudo_angle.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>

namespace oabench::orm {
namespace {

Eigen::Vector2d Direction(double phi, double scale) {
  return scale * Eigen::Vector2d(std::cos(phi), std::sin(phi));
}

// ArcOptimum compares points of a circle by pseudo-angle instead of angle: the answer is the
// same only if the two orders agree, also for |phi|, whatever the length of w.
TEST(PseudoAngleTest, OrdersDirectionsAsTheirAnglesDoAlsoInMagnitude) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> log_scale(-20.0, 20.0);
  int compared = 0;
  for (int i = 0; i < 100000; ++i) {
    // Every fourth pair lies within 1e-6 rad, where the two orders could part by rounding.
    const double phi_a = angle(rng);
    const double phi_b = i % 4 == 0 ? phi_a + 1e-6 * (angle(rng) / std::numbers::pi) : angle(rng);
    if (!(phi_b > -std::numbers::pi && phi_b <= std::numbers::pi)) continue;
    const Eigen::Vector2d a = Direction(phi_a, std::exp(log_scale(rng)));
    const Eigen::Vector2d b = Direction(phi_b, std::exp(log_scale(rng)));
    // The angles the vectors hold (cos and sin round), not the drawn ones.
    const double true_a = std::atan2(a.y(), a.x());
    const double true_b = std::atan2(b.y(), b.x());
    if (std::abs(true_a - true_b) < 1e-13) continue;
    ++compared;
    ASSERT_EQ(PseudoAngle(a) < PseudoAngle(b), true_a < true_b) << phi_a << " " << phi_b;
    if (std::abs(std::abs(true_a) - std::abs(true_b)) < 1e-13) continue;
    ASSERT_EQ(std::abs(PseudoAngle(a)) < std::abs(PseudoAngle(b)),
              std::abs(true_a) < std::abs(true_b))
        << phi_a << " " << phi_b;
  }
  EXPECT_GT(compared, 90000);
}

TEST(PseudoAngleTest, MarksZeroThePoleAndTheAxes) {
  EXPECT_EQ(PseudoAngle({3.0, 0.0}), 0.0);
  EXPECT_EQ(PseudoAngle({0.0, 2.0}), 1.0);
  EXPECT_EQ(PseudoAngle({0.0, -2.0}), -1.0);
  EXPECT_EQ(PseudoAngle({-5.0, 0.0}), 2.0);    // phi = pi
  EXPECT_EQ(PseudoAngle({-5.0, -0.0}), -2.0);  // phi = -pi, as atan2 has it
  EXPECT_LT(PseudoAngle({-1.0, -1e-300}), -1.999);
}

TEST(PseudoAngleTest, FromPseudoAngleInvertsIt) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> key(-2.0, 2.0);
  for (int i = 0; i < 100000; ++i) {
    const double k = key(rng);
    const Eigen::Vector2d w = FromPseudoAngle(k);
    ASSERT_NEAR(PseudoAngle(w), k, 1e-15) << k;
    ASSERT_GE(w.norm(), std::sqrt(0.5) - 1e-15);
    ASSERT_LE(w.norm(), 1.0 + 1e-15);
  }
  EXPECT_EQ(PseudoAngle(FromPseudoAngle(-2.0)), 2.0);
}

// ArcOptimum takes an arc's ends from ArcEnds instead of atan2(c) -+ acos(t): they must be the
// same points, of c's length.
TEST(PseudoAngleTest, ArcEndsAreTheCentreTurnedByTheHalfWidthBothWays) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> cosine(-1.0, 1.0);
  std::uniform_real_distribution<double> log_scale(-20.0, 20.0);
  for (int i = 0; i < 10000; ++i) {
    const double phi = angle(rng);
    const double t = cosine(rng);
    const double length = std::exp(log_scale(rng));
    Eigen::Vector2d lo, hi;
    ArcEnds(Direction(phi, length), t, &lo, &hi);
    const double h = std::acos(t);
    const Eigen::Vector2d want_lo = Direction(phi - h, length);
    const Eigen::Vector2d want_hi = Direction(phi + h, length);
    ASSERT_LE((lo - want_lo).norm(), 1e-12 * length) << phi << " " << t;
    ASSERT_LE((hi - want_hi).norm(), 1e-12 * length) << phi << " " << t;
  }
}

}  // namespace
}  // namespace oabench::orm
