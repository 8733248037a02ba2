// The approximations the direction stage uses in place of libm (direction_fast_math.h,
// sphere_geometry.h). Their error bounds are not only documentation: the raster's row skip adds
// FastAcos's bound to its margin (direction_solver.cc, kFastAcosErrorRad), and the covered-cone
// test and the raster take the polynomial arctangents' spherical coordinates as exact to far below
// their 2e-4 rad margins. A bound that does not hold would break that exactness silently.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>

#include "algorithms/orm/direction_fast_math.h"
#include "algorithms/orm/sphere_geometry.h"

namespace oabench::orm {
namespace {

constexpr double kPi = std::numbers::pi;
// The bounds the headers state.
constexpr double kAtanBoundRad = 2e-11;
constexpr double kFastAcosBoundRad = 7e-5;

TEST(FastMathTest, AtanUnitIsWithinItsBoundOnTheWholeUnitInterval) {
  double worst = 0.0;
  // A dense sweep, and both sides of the switch between the two series at tan(pi / 8).
  for (int i = 0; i <= 1000000; ++i) {
    const double a = i / 1e6;
    worst = std::max(worst, std::abs(fast_math::AtanUnit(a) - std::atan(a)));
  }
  const double switch_at = std::tan(kPi / 8);
  for (double a : {std::nextafter(switch_at, 0.0), switch_at, std::nextafter(switch_at, 1.0)}) {
    worst = std::max(worst, std::abs(fast_math::AtanUnit(a) - std::atan(a)));
  }
  EXPECT_LT(worst, kAtanBoundRad);
  EXPECT_EQ(fast_math::AtanUnit(0.0), 0.0);
  EXPECT_NEAR(fast_math::AtanUnit(1.0), kPi / 4, 1e-15);
}

TEST(FastMathTest, Atan2IsWithinItsBoundInEveryQuadrantAndScale) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> log_scale(-30.0, 30.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double r = std::exp(log_scale(rng));
    const double theta = angle(rng);
    const double y = r * std::sin(theta);
    const double x = r * std::cos(theta);
    worst = std::max(worst, std::abs(fast_math::Atan2(y, x) - std::atan2(y, x)));
  }
  EXPECT_LT(worst, kAtanBoundRad);
}

TEST(FastMathTest, Atan2OnTheAxesAndAtTheOrigin) {
  EXPECT_EQ(fast_math::Atan2(0.0, 1.0), 0.0);
  EXPECT_NEAR(fast_math::Atan2(1.0, 0.0), kPi / 2, 1e-15);
  EXPECT_NEAR(fast_math::Atan2(-1.0, 0.0), -kPi / 2, 1e-15);
  EXPECT_NEAR(fast_math::Atan2(0.0, -1.0), kPi, 1e-15);
  EXPECT_NEAR(fast_math::Atan2(1.0, 1.0), kPi / 4, 1e-15);
  EXPECT_NEAR(fast_math::Atan2(-1.0, -1.0), -3 * kPi / 4, 1e-15);
  // Unlike libm, -0 on the negative x axis gives +pi: the same azimuth for every user (the
  // raster and CoveredCones::CellOf wrap the column), so the sign is not worth a branch.
  EXPECT_NEAR(fast_math::Atan2(-0.0, -1.0), kPi, 1e-15);
  EXPECT_EQ(fast_math::Atan2(0.0, 0.0), 0.0);
  // Always within [-pi, pi].
  for (double y : {1e-300, -1e-300, 1e300, -1e300}) {
    for (double x : {1e-300, -1e-300, 1e300, -1e300}) {
      const double t = fast_math::Atan2(y, x);
      EXPECT_GE(t, -kPi);
      EXPECT_LE(t, kPi);
      EXPECT_NEAR(t, std::atan2(y, x), kAtanBoundRad) << y << " " << x;
    }
  }
}

TEST(FastMathTest, FastAcosIsWithinItsBoundAndClampsOutsideTheUnitInterval) {
  double worst = 0.0;
  for (int i = -2000000; i <= 2000000; ++i) {
    const double x = i / 2e6;
    worst = std::max(worst, std::abs(sphere::FastAcos(x) - std::acos(x)));
  }
  EXPECT_LT(worst, kFastAcosBoundRad);
  // Arguments just outside [-1, 1] (rounding of a dot product of unit vectors) are clamped.
  EXPECT_NEAR(sphere::FastAcos(1.0 + 1e-12), 0.0, 1e-6);
  EXPECT_NEAR(sphere::FastAcos(-1.0 - 1e-12), kPi, 1e-6);
  EXPECT_EQ(sphere::SafeAcos(1.0 + 1e-12), 0.0);
  EXPECT_EQ(sphere::SafeAcos(-1.0 - 1e-12), kPi);
}

TEST(FastMathTest, IntersectCirclesGivesPointsOnBothCircles) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> cosine(-1.0, 1.0);
  int intersecting = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d a = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const Eigen::Vector3d b = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const double ca = cosine(rng);
    const double cb = cosine(rng);
    Eigen::Vector3d p0, p1;
    const int count = sphere::IntersectCircles(a, ca, b, cb, &p0, &p1);
    ASSERT_TRUE(count == 0 || count == 2);
    if (count == 0) continue;
    ++intersecting;
    for (const Eigen::Vector3d& p : {p0, p1}) {
      EXPECT_NEAR(p.norm(), 1.0, 1e-12);
      // Near-tangent circles lose digits in the crossing direction (sqrt of a small number).
      EXPECT_NEAR(p.dot(a), ca, 1e-6);
      EXPECT_NEAR(p.dot(b), cb, 1e-6);
    }
  }
  // Enough pairs intersect for the test to mean something.
  EXPECT_GT(intersecting, 2000);
  // Coaxial circles have no isolated intersections.
  Eigen::Vector3d p0, p1;
  EXPECT_EQ(sphere::IntersectCircles(Eigen::Vector3d::UnitZ(), 0.5, Eigen::Vector3d::UnitZ(), 0.5,
                                     &p0, &p1),
            0);
}

TEST(FastMathTest, ProjectionsAreUnitAndPerpendicular) {
  const Eigen::Vector3d a = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  const Eigen::Vector3d p = sphere::PerpendicularToward(a, Eigen::Vector3d(0.3, -1.0, 2.0));
  EXPECT_NEAR(p.norm(), 1.0, 1e-15);
  EXPECT_NEAR(p.dot(a), 0.0, 1e-15);
  // Toward parallel to a: the fallback axes still give a perpendicular.
  const Eigen::Vector3d q =
      sphere::PerpendicularToward(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX());
  EXPECT_NEAR(q.dot(Eigen::Vector3d::UnitX()), 0.0, 1e-15);
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  Eigen::Vector3d out;
  ASSERT_TRUE(
      sphere::ProjectOntoPlane(Eigen::Vector3d(1.0, 1.0, 1.0), Eigen::Vector3d::UnitZ(), &out));
  EXPECT_NEAR((out - Eigen::Vector3d(1.0, 1.0, 0.0).normalized()).norm(), 0.0, 1e-15);
  EXPECT_FALSE(sphere::ProjectOntoPlane(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(), &out));
}

}  // namespace
}  // namespace oabench::orm
