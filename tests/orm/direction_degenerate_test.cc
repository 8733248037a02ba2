// The direction stage on every degenerate geometry spec sections 3 and 4 name, and the
// formulas of thesis 3.3.1-3.3.2 on hand-checked values.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "algorithms/orm/direction_solver.h"
#include "algorithms/orm/motion_constraints.h"
#include "algorithms/orm/subspaces.h"
#include "environments/random_draws.h"

namespace oabench::orm {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kRadius = 0.3;
constexpr double kSecurity = 0.6;

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) / kDeg;
}

DirectionSolution Solve(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& target) {
  DirectionSolver solver;
  DirectionSolution s;
  solver.Solve(points, target, kRadius, kSecurity, &s);
  return s;
}

void ExpectUnitFinite(const Eigen::Vector3d& u) {
  EXPECT_TRUE(u.allFinite());
  EXPECT_NEAR(u.norm(), 1.0, 1e-12);
}

// A small blob of points around `center`.
std::vector<Eigen::Vector3d> Blob(const Eigen::Vector3d& center) {
  std::vector<Eigen::Vector3d> points;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) points.push_back(center + Eigen::Vector3d(0, 0.1 * i, 0.1 * j));
  }
  return points;
}

TEST(DirectionFormulas, SubspacesFollowEquation3_4) {
  const SubspacePlanes ahead = SubspacePlanes::FromTarget(Eigen::Vector3d::UnitX());
  EXPECT_EQ(ahead.Classify({1, 1, 1}), kTL);
  EXPECT_EQ(ahead.Classify({1, -1, 1}), kTR);
  EXPECT_EQ(ahead.Classify({1, 1, -1}), kDL);
  EXPECT_EQ(ahead.Classify({1, -1, -1}), kDR);
  // Target ahead-left: a point left of the robot but right of the target is Right (nB < 0).
  const SubspacePlanes left = SubspacePlanes::FromTarget(Eigen::Vector3d(1, 1, 0).normalized());
  EXPECT_FALSE(left.IsLeft({1, 0.1, 0}));
  EXPECT_TRUE(left.IsLeft({1, 2, 0}));
}

TEST(DirectionFormulas, GammaMatchesEquations3_10To3_12) {
  // d >= Ds + R: gamma = alpha = atan((R + Ds) / d); continuous at d = Ds + R (beta = 0 there).
  EXPECT_NEAR(ConeHalfAngle(2.0, kRadius, kSecurity), std::atan(0.9 / 2.0), 1e-15);
  EXPECT_NEAR(ConeHalfAngle(0.9, kRadius, kSecurity), kPi / 4, 1e-15);
  EXPECT_NEAR(ConeHalfAngle(0.9 - 1e-9, kRadius, kSecurity), kPi / 4, 1e-8);
  // The spec's tube: d = 0.5 m gives about 140 deg.
  EXPECT_NEAR(ConeHalfAngle(0.5, kRadius, kSecurity) / kDeg, 140.3, 0.1);
  // Closer than R: clamped just below pi, continuously.
  EXPECT_DOUBLE_EQ(ConeHalfAngle(0.3, kRadius, kSecurity), kPi - kMinFreeHalfAngleRad);
  EXPECT_DOUBLE_EQ(ConeHalfAngle(0.1, kRadius, kSecurity), kPi - kMinFreeHalfAngleRad);
  EXPECT_GT(ConeHalfAngle(0.31, kRadius, kSecurity), kPi - 0.1);
}

TEST(DirectionFormulas, S1FollowsEquation3_7) {
  const Eigen::Vector3d u_t = Eigen::Vector3d::UnitX();
  const SubspacePlanes planes = SubspacePlanes::FromTarget(u_t);
  MotionConstraint left;
  ASSERT_TRUE(ComputeConstraint({2, 0.5, 0.1}, u_t, planes, kRadius, kSecurity, &left));
  EXPECT_EQ(left.subspace, kTL);
  // nD is minus the part of u_t perpendicular to u_o: D+ is beyond the point, away from u_t.
  EXPECT_LT(left.n_D.dot(u_t), 0.0);
  EXPECT_NEAR(left.n_D.dot(left.u_o), 0.0, 1e-15);
  EXPECT_TRUE(left.InS1(planes, Eigen::Vector3d(0.5, 1, 0).normalized()));    // left, beyond
  EXPECT_FALSE(left.InS1(planes, Eigen::Vector3d(1, -0.3, 0).normalized()));  // right side
  EXPECT_FALSE(left.InS1(planes, u_t));
  MotionConstraint right;
  ASSERT_TRUE(ComputeConstraint({2, -0.5, 0.1}, u_t, planes, kRadius, kSecurity, &right));
  EXPECT_EQ(right.subspace, kTR);
  EXPECT_TRUE(right.InS1(planes, Eigen::Vector3d(0.5, -1, 0).normalized()));
  EXPECT_FALSE(right.InS1(planes, Eigen::Vector3d(1, 0.3, 0).normalized()));
}

TEST(DirectionDegenerate, GoalStraightAboveUsesTheHeadingLimitOfPlaneB) {
  const SubspacePlanes up = SubspacePlanes::FromTarget(Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(up.b_degenerate);
  EXPECT_TRUE(up.n_B.isApprox(Eigen::Vector3d::UnitY()));
  const SubspacePlanes down = SubspacePlanes::FromTarget(-Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(down.n_B.isApprox(Eigen::Vector3d::UnitY()));
  // Continuity: the same answer as for a goal tilted a micro-radian toward the heading.
  const std::vector<Eigen::Vector3d> points = Blob({0.3, 0.2, 1.5});
  const DirectionSolution exact = Solve(points, {0, 0, 5});
  const DirectionSolution tilted = Solve(points, {5e-6, 0, 5});
  ExpectUnitFinite(exact.direction_R);
  EXPECT_EQ(exact.case_number, tilted.case_number);
  EXPECT_EQ(exact.case_number, 2);
  EXPECT_LT(AngleDeg(exact.direction_R, tilted.direction_R), 0.01);
}

TEST(DirectionDegenerate, GoalStraightBesideUsesTheHeadingLimitOfPlaneC) {
  for (double side : {1.0, -1.0}) {
    const SubspacePlanes planes = SubspacePlanes::FromTarget(side * Eigen::Vector3d::UnitY());
    EXPECT_TRUE(planes.c_degenerate);
    EXPECT_TRUE(planes.n_C.isApprox(Eigen::Vector3d::UnitZ()));
    const std::vector<Eigen::Vector3d> points = Blob({0.2, side * 1.5, 0.1});
    const DirectionSolution exact = Solve(points, {0, side * 5, 0});
    const DirectionSolution tilted = Solve(points, {5e-6, side * 5, 0});
    ExpectUnitFinite(exact.direction_R);
    EXPECT_EQ(exact.case_number, tilted.case_number);
    EXPECT_LT(AngleDeg(exact.direction_R, tilted.direction_R), 0.01);
  }
}

TEST(DirectionDegenerate, ObstacleExactlyTowardTheTargetHasNoS1) {
  const Eigen::Vector3d u_t = Eigen::Vector3d::UnitX();
  const SubspacePlanes planes = SubspacePlanes::FromTarget(u_t);
  MotionConstraint c;
  ASSERT_TRUE(ComputeConstraint({2, 0, 0}, u_t, planes, kRadius, kSecurity, &c));
  EXPECT_TRUE(c.n_D.isZero());
  EXPECT_FALSE(c.InS1(planes, -u_t));  // D+ is empty
  const DirectionSolution s = Solve({{2, 0, 0}}, {5, 0, 0});
  EXPECT_EQ(s.case_number, 2);
  EXPECT_TRUE(s.free_directions_exist);
  ExpectUnitFinite(s.direction_R);
  // Every direction of the cone's circle is equally near u_t: the answer is on the circle.
  EXPECT_NEAR(AngleDeg(s.direction_R, u_t) * kDeg, c.gamma_rad, 1e-9);
}

TEST(DirectionDegenerate, OppositeVectorsHaveADocumentedMean) {
  const Eigen::Vector3d a = Eigen::Vector3d(0, 1, 0);
  // The perpendicular to a nearest the target direction.
  const Eigen::Vector3d m = MeanDirection(a, -a, Eigen::Vector3d(1, 0.5, 0.2).normalized());
  EXPECT_NEAR(m.dot(a), 0.0, 1e-12);
  EXPECT_TRUE(m.isApprox(Eigen::Vector3d(1, 0, 0.2).normalized()));
  // Target parallel to a: fall back to e_x.
  EXPECT_TRUE(MeanDirection(a, -a, a).isApprox(Eigen::Vector3d::UnitX()));
  // And to e_z when a is e_x itself.
  EXPECT_TRUE(
      MeanDirection(Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX())
          .isApprox(Eigen::Vector3d::UnitZ()));
  // Case 3 with opposite u_dom.
  std::array<Eigen::Vector3d, 4> u_dom = {a, a, -a, a};
  int case_number = 0;
  const Eigen::Vector3d u =
      CombineSubspaceDirections({true, false, true, false}, u_dom, Eigen::Vector3d::UnitX(),
                                Eigen::Vector3d::UnitX(), &case_number);
  EXPECT_EQ(case_number, 3);
  EXPECT_TRUE(u.isApprox(Eigen::Vector3d::UnitX()));
}

TEST(DirectionDegenerate, Case5WithVanishingCrossProducts) {
  const Eigen::Vector3d u_t = Eigen::Vector3d::UnitX();
  auto unit = [](double x, double y, double z) { return Eigen::Vector3d(x, y, z).normalized(); };
  int case_number = 0;
  const std::array<bool, 4> all = {true, true, true, true};
  // E and F the same plane: all four u_dom in the x-y plane, symmetric about e_x.
  {
    std::array<Eigen::Vector3d, 4> u_dom;
    u_dom[kTL] = unit(std::cos(0.5), std::sin(0.5), 0);
    u_dom[kDR] = unit(std::cos(0.5), -std::sin(0.5), 0);
    u_dom[kTR] = unit(std::cos(0.3), -std::sin(0.3), 0);
    u_dom[kDL] = unit(std::cos(0.3), std::sin(0.3), 0);
    const Eigen::Vector3d u = CombineSubspaceDirections(all, u_dom, u_t, u_t, &case_number);
    EXPECT_EQ(case_number, 5);
    EXPECT_TRUE(u.isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  }
  // u_TL parallel to u_DR: plane E undefined; the direction in F nearest u_TL-DR.
  {
    std::array<Eigen::Vector3d, 4> u_dom;
    u_dom[kTL] = u_dom[kDR] = unit(1, 0.2, 0.3);
    u_dom[kTR] = unit(1, -0.4, 0.4);
    u_dom[kDL] = unit(1, 0.4, -0.4);
    const Eigen::Vector3d u = CombineSubspaceDirections(all, u_dom, u_t, u_t, &case_number);
    ExpectUnitFinite(u);
    const Eigen::Vector3d n_f =
        u_dom[kTR].cross(u_dom[kDL]).cross((u_dom[kTR] + u_dom[kDL]).normalized()).normalized();
    EXPECT_NEAR(u.dot(n_f), 0.0, 1e-12);
    EXPECT_GT(u.dot(u_dom[kTL]), 0.9);
  }
  // Both undefined: the mean of the two means.
  {
    std::array<Eigen::Vector3d, 4> u_dom;
    u_dom[kTL] = u_dom[kDR] = unit(1, 0.2, 0);
    u_dom[kTR] = u_dom[kDL] = unit(1, -0.2, 0);
    const Eigen::Vector3d u = CombineSubspaceDirections(all, u_dom, u_t, u_t, &case_number);
    EXPECT_TRUE(u.isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  }
  // All opposite pairs (the tube's shape): means fall back to the target side.
  {
    std::array<Eigen::Vector3d, 4> u_dom;
    u_dom[kTL] = unit(0, -1, -1);
    u_dom[kDR] = unit(0, 1, 1);
    u_dom[kTR] = unit(0, 1, -1);
    u_dom[kDL] = unit(0, -1, 1);
    const Eigen::Vector3d u = CombineSubspaceDirections(all, u_dom, u_t, u_t, &case_number);
    EXPECT_TRUE(u.isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  }
}

TEST(DirectionDegenerate, Case5LinePointsTowardTheGivenSide) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  auto random_unit = [&] {
    return DrawLastFirst<3>([&](int) { return normal(rng); }).normalized();
  };
  for (int trial = 0; trial < 10000; ++trial) {
    std::array<Eigen::Vector3d, 4> u_dom = {random_unit(), random_unit(), random_unit(),
                                            random_unit()};
    const Eigen::Vector3d u_t = random_unit();
    int case_number = 0;
    const Eigen::Vector3d u =
        CombineSubspaceDirections({true, true, true, true}, u_dom, u_t, u_t, &case_number);
    ExpectUnitFinite(u);
    const Eigen::Vector3d m_e = (u_dom[kTL] + u_dom[kDR]).normalized();
    const Eigen::Vector3d m_f = (u_dom[kTR] + u_dom[kDL]).normalized();
    const Eigen::Vector3d n_e = u_dom[kTL].cross(u_dom[kDR]).cross(m_e);
    const Eigen::Vector3d n_f = u_dom[kTR].cross(u_dom[kDL]).cross(m_f);
    // The generic branch: u = +-(nE x nF), signed toward u_t.
    if (n_e.cross(n_f).norm() > 1e-6) {
      EXPECT_GT(std::abs(u.dot(n_e.cross(n_f).normalized())), 1.0 - 1e-9);
      EXPECT_GE(u.dot(u_t), 0.0);
    }
  }
}

TEST(DirectionDegenerate, NoPointsGivesCase1) {
  const DirectionSolution s = Solve({}, {3, 1, 1});
  EXPECT_EQ(s.case_number, 1);
  EXPECT_TRUE(s.free_directions_exist);
  EXPECT_TRUE(s.direction_R.isApprox(Eigen::Vector3d(3, 1, 1).normalized()));
  // A target at the centre has no direction: the heading.
  const DirectionSolution centre = Solve({}, {0, 0, 0});
  EXPECT_TRUE(centre.direction_R.isApprox(Eigen::Vector3d::UnitX()));
}

TEST(DirectionDegenerate, PointCloserThanTheRadiusMakesTheRobotBackAway) {
  const Eigen::Vector3d p(0.2, 0.05, 0.0);
  const DirectionSolution s = Solve({p}, {5, 0, 0});
  ExpectUnitFinite(s.direction_R);
  EXPECT_EQ(s.case_number, 2);
  // The only boundary of the anti-cone is the tiny circle around -u_o.
  EXPECT_GT(AngleDeg(s.direction_R, p), 179.0);
  // Several points inside the robot, all around: still a finite unit direction.
  std::vector<Eigen::Vector3d> inside;
  for (int i = 0; i < 20; ++i) {
    inside.push_back(0.1 * Eigen::Vector3d(std::cos(i), std::sin(i), std::cos(3.0 * i)));
  }
  ExpectUnitFinite(Solve(inside, {5, 0, 0}).direction_R);
}

TEST(DirectionDegenerate, NonFinitePointsAreSkippedAndCounted) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Eigen::Vector3d> clean = Blob({2, -0.2, 0.1});
  std::vector<Eigen::Vector3d> dirty = clean;
  dirty.insert(dirty.begin(), Eigen::Vector3d(nan, 0, 0));
  dirty.push_back(Eigen::Vector3d(inf, 1, 0));
  dirty.push_back(Eigen::Vector3d(1, -inf, nan));
  dirty.push_back(Eigen::Vector3d::Zero());
  const DirectionSolution a = Solve(clean, {5, 0, 0});
  const DirectionSolution b = Solve(dirty, {5, 0, 0});
  EXPECT_EQ(b.skipped_points, 4);
  EXPECT_EQ(b.used_points, static_cast<int>(clean.size()));
  EXPECT_EQ(a.case_number, b.case_number);
  EXPECT_TRUE(a.direction_R.isApprox(b.direction_R, 1e-12));
  // Only bad points: case 1.
  const DirectionSolution only_bad = Solve({Eigen::Vector3d(nan, nan, nan)}, {5, 0, 0});
  EXPECT_EQ(only_bad.case_number, 1);
}

TEST(DirectionDegenerate, NonsenseSizesStillGiveAFiniteUnitDirection) {
  // Solve() can be called alone (benchmarks, tests): a zero security distance or radius must
  // not turn into NaN.
  DirectionSolver solver;
  DirectionSolution s;
  const std::vector<Eigen::Vector3d> points = {{0.3, 0, 0}, {1, 0.2, 0}, {0.2, -0.1, 0.1}};
  solver.Solve(points, {5, 0, 0}, 0.3, 0.0, &s);
  ExpectUnitFinite(s.direction_R);
  solver.Solve(points, {5, 0, 0}, 0.0, 0.0, &s);
  ExpectUnitFinite(s.direction_R);
  solver.Solve(points, {1e300, 1e300, 0}, 0.3, 0.6, &s);  // huge but finite target
  EXPECT_TRUE(s.target_direction_R.isApprox(Eigen::Vector3d(1, 1, 0).normalized()));
}

TEST(DirectionDegenerate, SolverReusedAcrossCallsGivesTheSameAnswer) {
  // Buffers are reused: a second call on other data, then the first data again, must not
  // leak state.
  DirectionSolver solver;
  DirectionSolution first, second, again;
  const std::vector<Eigen::Vector3d> a = Blob({2, -0.2, 0.1});
  const std::vector<Eigen::Vector3d> b = Blob({1, 0.4, -0.3});
  solver.Solve(a, {5, 0, 0}, kRadius, kSecurity, &first);
  solver.Solve(b, {4, 1, 0}, kRadius, kSecurity, &second);
  solver.Solve(a, {5, 0, 0}, kRadius, kSecurity, &again);
  EXPECT_EQ(first.case_number, again.case_number);
  EXPECT_TRUE(first.direction_R.isApprox(again.direction_R, 1e-15));
}

}  // namespace
}  // namespace oabench::orm
