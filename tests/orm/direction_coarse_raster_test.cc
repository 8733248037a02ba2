// The raster's row skip (Options::coarse_raster: a cone's row is skipped when every column the
// cone can reach there is covered already, DirectionSolver) claims to be exact: it only skips
// work whose result is already known. Checked here against the plain per-row raster: every
// u_dom, the case, SD and the final direction must be bit-identical.

#include <gtest/gtest.h>

#include <numbers>
#include <random>
#include <vector>

#include "algorithms/orm/direction_solver.h"
#include "tests/instrumented_build.h"
#include "tests/orm/random_scenes.h"
#include "tests/orm/synthetic_scan.h"

namespace oabench::orm {
namespace {

void ExpectSame(const DirectionSolution& a, const DirectionSolution& b, int scene) {
  EXPECT_EQ(a.case_number, b.case_number) << "scene " << scene;
  EXPECT_EQ(a.free_directions_exist, b.free_directions_exist) << "scene " << scene;
  EXPECT_EQ(a.direction_R, b.direction_R) << "scene " << scene;
  for (int g = 0; g < 4; ++g) {
    EXPECT_EQ(a.u_dom[g], b.u_dom[g]) << "scene " << scene << " subspace " << g;
    EXPECT_EQ(a.boundary_empty[g], b.boundary_empty[g]) << "scene " << scene;
  }
}

TEST(DirectionCoarseRaster, GivesTheSameDirectionsAsThePlainRaster) {
  int compared_dense = 0;
  for (double resolution_deg : {2.0, 3.0, 1.0}) {
    DirectionSolver::Options coarse_options;
    coarse_options.grid_resolution_rad = resolution_deg * std::numbers::pi / 180.0;
    DirectionSolver::Options plain_options = coarse_options;
    plain_options.coarse_raster = false;
    DirectionSolver coarse(coarse_options);
    DirectionSolver plain(plain_options);
    DirectionSolution a;
    DirectionSolution b;
    // A dense room scan (large, overlapping cones: where the skip skips the most).
    const std::vector<testing::Box> room = {
        {{0, 0, -1.1}, {5, 5, 0.1}},       {{0, 0, 1.6}, {5, 5, 0.1}},  {{3.1, 0, 0}, {0.1, 5, 2}},
        {{0, 2.1, 0}, {5, 0.1, 2}},        {{0, -2.1, 0}, {5, 0.1, 2}}, {{-3.1, 0, 0}, {0.1, 5, 2}},
        {{1.2, 0.8, 0.2}, {0.3, 0.3, 0.6}}};
    const std::vector<Eigen::Vector3d> dense = testing::ScanBoxes(room);
    coarse.Solve(dense, Eigen::Vector3d(2, -1, 0.3), 0.3, 0.6, &a);
    plain.Solve(dense, Eigen::Vector3d(2, -1, 0.3), 0.3, 0.6, &b);
    ExpectSame(a, b, -1);
    ++compared_dense;
    // Random clusters, a third of them dense, some closer than R + Ds (anti-cones); the
    // sanitized build compares the first 30 (tests/instrumented_build.h).
    std::mt19937_64 rng(4242);
    for (int scene = 0; scene < oabench::testing::InputCountForThisBuild(300); ++scene) {
      const bool dense_scene = scene % 3 == 0;
      const testing::RandomScene s = testing::MakeRandomScene(
          rng, dense_scene ? 12 : 4, dense_scene ? 60 : 8, scene % 5 == 0 ? 0.2 : 0.35);
      coarse.Solve(s.points_R, s.target_R, 0.3, 0.6, &a);
      plain.Solve(s.points_R, s.target_R, 0.3, 0.6, &b);
      ExpectSame(a, b, scene);
    }
  }
  EXPECT_EQ(compared_dense, 3);
}

}  // namespace
}  // namespace oabench::orm
