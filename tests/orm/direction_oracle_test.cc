// Differential test: the fast DirectionSolver against the brute-force oracle of spec section 4
// on thousands of seeded random point sets (std::mt19937_64).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>

#include "algorithms/orm/direction_solver.h"
#include "tests/instrumented_build.h"
#include "tests/orm/brute_force_oracle.h"
#include "tests/orm/random_scenes.h"

namespace oabench::orm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRadius = 0.3;
constexpr double kSecurity = 0.6;

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) / kDeg;
}

// The sanitized build checks the first 200 scenes of the same sequence against the same rates
// (tests/instrumented_build.h).
TEST(DirectionOracle, FastSolverAgreesWithBruteForceOnRandomScenes) {
  constexpr int kScenes = oabench::testing::InputCountForThisBuild(2000);
  // Oracle grid 1 deg: its u_dom is a cell centre within about one cell of the exact boundary.
  testing::BruteForceOracle oracle(1.0 * kDeg);
  DirectionSolver::Options options;
  if (const char* res = std::getenv("ORM_ORACLE_SOLVER_RES_DEG")) {
    options.grid_resolution_rad = std::atof(res) * kDeg;  // for measuring other resolutions
  }
  DirectionSolver solver(options);
  std::mt19937_64 rng(20261214);
  int same_case = 0, same_direction = 0, same_free = 0, tube = 0;
  int case_hist[6] = {0, 0, 0, 0, 0, 0};
  int udom_total = 0, udom_same = 0, objective_total = 0, objective_same = 0, valid = 0;
  int udom_near_optimal = 0, well_posed = 0, agree_well_posed = 0;
  int conditioned = 0, agree_conditioned = 0;
  int empty_total = 0, empty_same = 0, empty_flag_same = 0;
  constexpr double kToleranceDeg = 2.0;
  constexpr double kObjectiveToleranceDeg = 1.0;
  for (int s = 0; s < kScenes; ++s) {
    const testing::RandomScene scene = testing::MakeRandomScene(rng);
    DirectionSolution fast;
    solver.Solve(scene.points_R, scene.target_R, kRadius, kSecurity, &fast);
    const testing::OracleResult slow =
        oracle.Solve(scene.points_R, scene.target_R, kRadius, kSecurity);
    ASSERT_TRUE(fast.direction_R.allFinite());
    ASSERT_NEAR(fast.direction_R.norm(), 1.0, 1e-9);
    ++case_hist[slow.case_number];
    same_case += fast.case_number == slow.case_number;
    same_free += fast.free_directions_exist == slow.free_directions_exist;
    const double angle = AngleDeg(fast.direction_R, slow.direction_R);
    const bool agree = fast.case_number == slow.case_number && angle <= kToleranceDeg;
    same_direction += agree;
    bool all_near_optimal = true;
    bool well_conditioned = true;
    const Eigen::Vector3d r = slow.free_directions_exist
                                  ? fast.target_direction_R
                                  : Eigen::Vector3d(Eigen::Vector3d::UnitX());
    for (int g = 0; g < 4; ++g) {
      if (!slow.has_points[g]) continue;
      tube += slow.boundary_empty[g];
      ++udom_total;
      udom_same += AngleDeg(fast.u_dom[g], slow.u_dom[g]) <= kToleranceDeg;
      const bool near_optimal =
          slow.NearOptimal(g, fast.u_dom[g], kObjectiveToleranceDeg * kDeg, kToleranceDeg * kDeg);
      udom_near_optimal += near_optimal;
      all_near_optimal = all_near_optimal && (near_optimal || !slow.target_in_subspace_set[g]);
      if (slow.target_in_subspace_set[g] &&
          slow.NearOptimalSpread(g, slow.u_dom[g], 0.5 * kDeg) > kToleranceDeg * kDeg) {
        well_conditioned = false;
      }
      if (slow.boundary_empty[g] && fast.boundary_empty[g]) {
        // The no-boundary rule minimises |depth| over the S1-free directions: the fast value
        // must not be worse than the oracle's grid optimum (beyond 0.1 deg) and not better
        // by more than the grid's resolution.
        double depth = -10.0;
        for (const MotionConstraint& c : solver.constraints()) {
          if (c.subspace == g)
            depth = std::max(depth, c.gamma_rad - AngleDeg(fast.u_dom[g], c.u_o) * kDeg);
        }
        const double delta_deg = (std::abs(depth) - slow.best_objective[g]) / kDeg;
        ++empty_total;
        empty_same += delta_deg <= 0.1 && delta_deg >= -1.0;
        if (std::getenv("ORM_ORACLE_EMPTY") && !(delta_deg <= 0.1 && delta_deg >= -1.0)) {
          std::printf("scene %d g%d: fast |depth| %.3f deg, oracle %.3f deg, points %d\n", s, g,
                      std::abs(depth) / kDeg, slow.best_objective[g] / kDeg, fast.point_count[g]);
        }
      }
      empty_flag_same += slow.boundary_empty[g] == fast.boundary_empty[g];
      if (slow.boundary_empty[g] || fast.boundary_empty[g]) continue;
      // u_dom is an argmin: where the boundary is nearly equidistant from r (u_t close to a
      // cone's axis) the place is ill-conditioned but the value is not. Check the value and
      // that the fast answer lies on G's boundary outside G's S1 sets.
      ++objective_total;
      objective_same += std::abs(AngleDeg(fast.u_dom[g], r) - AngleDeg(slow.u_dom[g], r)) <=
                        kObjectiveToleranceDeg;
      bool on_circle = false, inside = false, in_s1 = false;
      const SubspacePlanes planes = SubspacePlanes::FromTarget(fast.target_direction_R);
      for (const MotionConstraint& c : solver.constraints()) {
        if (c.subspace != g) continue;
        const double a = AngleDeg(fast.u_dom[g], c.u_o) * kDeg;
        on_circle = on_circle || std::abs(a - c.gamma_rad) < 1e-6;
        inside = inside || a < c.gamma_rad - 1e-6;
        // S1 with a small tolerance toward "outside" (the closure).
        in_s1 =
            in_s1 || (planes.IsLeft(fast.u_dom[g]) == c.left && fast.u_dom[g].dot(c.n_D) > 1e-6 &&
                      (c.left ? (fast.u_dom[g].dot(planes.n_A) > 1e-6 &&
                                 fast.u_dom[g].dot(planes.n_B) > 1e-6)
                              : (fast.u_dom[g].dot(planes.n_A) < -1e-6 ||
                                 fast.u_dom[g].dot(planes.n_B) < -1e-6)));
      }
      valid += on_circle && !inside && !in_s1;
    }
    well_posed += all_near_optimal;
    agree_well_posed += all_near_optimal && agree;
    conditioned += well_conditioned;
    agree_conditioned += well_conditioned && agree;
    if (!agree && std::getenv("ORM_ORACLE_VERBOSE")) {
      std::printf("scene %d: case %d/%d free %d/%d angle %.2f deg\n", s, fast.case_number,
                  slow.case_number, fast.free_directions_exist, slow.free_directions_exist, angle);
      for (int g = 0; g < 4; ++g) {
        if (!slow.has_points[g]) continue;
        std::printf(
            "   g%d n=%d in=%d empty %d/%d udom diff %.2f  fast (%.3f %.3f %.3f) oracle (%.3f %.3f "
            "%.3f)\n",
            g, fast.point_count[g], int(slow.target_in_subspace_set[g]),
            int(fast.boundary_empty[g]), int(slow.boundary_empty[g]),
            AngleDeg(fast.u_dom[g], slow.u_dom[g]), fast.u_dom[g].x(), fast.u_dom[g].y(),
            fast.u_dom[g].z(), slow.u_dom[g].x(), slow.u_dom[g].y(), slow.u_dom[g].z());
      }
    }
  }
  const double case_rate = double(same_case) / kScenes;
  const double direction_rate = double(same_direction) / kScenes;
  std::printf(
      "oracle agreement over %d scenes: case %.4f, case+direction (<= %.1f deg) %.4f, SD-empty "
      "%.4f, u_dom direction %.4f of %d; u_dom angle-to-reference (<= %.1f deg) %.4f of %d, on "
      "the boundary %.4f; oracle cases 1..5: %d %d %d %d %d; empty boundaries %d\n",
      kScenes, case_rate, kToleranceDeg, direction_rate, double(same_free) / kScenes,
      double(udom_same) / udom_total, udom_total, kObjectiveToleranceDeg,
      double(objective_same) / objective_total, objective_total, double(valid) / objective_total,
      case_hist[1], case_hist[2], case_hist[3], case_hist[4], case_hist[5], tube);
  std::printf(
      "u_dom within %.1f deg of an oracle direction within %.1f deg of the oracle's optimum: "
      "%.4f; scenes whose used u_dom all are: %d, of which case+direction agree %.4f\n",
      kToleranceDeg, kObjectiveToleranceDeg, double(udom_near_optimal) / udom_total, well_posed,
      double(agree_well_posed) / well_posed);
  std::printf(
      "well-conditioned scenes (oracle directions within 0.5 deg of its optimum all within %.1f "
      "deg of its u_dom, for every used subspace): %d, of "
      "which case+direction agree %.4f\n",
      kToleranceDeg, conditioned, double(agree_conditioned) / conditioned);
  std::printf(
      "no-boundary rule: same verdict %.4f of %d subspaces; where both apply it, |depth| within "
      "[-1, +0.1] deg of the oracle's %.4f of %d\n",
      double(empty_flag_same) / udom_total, udom_total, double(empty_same) / empty_total,
      empty_total);
  EXPECT_EQ(same_case, kScenes);  // the case is decided exactly by both
  EXPECT_GE(double(objective_same) / objective_total, 0.99);
  EXPECT_GE(double(valid) / objective_total, 0.995);
  EXPECT_GE(double(udom_near_optimal) / udom_total, 0.99);
  EXPECT_GE(double(agree_conditioned) / conditioned, 0.98);
  EXPECT_GE(double(same_free) / kScenes, 0.99);
  EXPECT_GE(double(empty_flag_same) / udom_total, 0.99);
  EXPECT_GE(double(empty_same) / empty_total, 0.98);
}

}  // namespace
}  // namespace oabench::orm
