// DirectionSolver::Solve keeps its buffers across calls: once it has seen the largest point
// count, further calls do not allocate (spec section 4b). Counted with the test programs'
// allocation counter (tests/allocation_counter.h).

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "algorithms/orm/direction_solver.h"
#include "tests/allocation_counter.h"
#include "tests/orm/random_scenes.h"
#include "tests/orm/synthetic_scan.h"

namespace oabench::orm {
namespace {

TEST(DirectionAllocation, SolveDoesNotAllocateInSteadyState) {
  // A dense scan (walls around) first, so every buffer reaches its largest size, then random
  // smaller scenes, the tube-like no-boundary path included.
  const std::vector<testing::Box> room = {{{0, 0, -1.1}, {5, 5, 0.1}}, {{0, 0, 1.6}, {5, 5, 0.1}},
                                          {{3.1, 0, 0}, {0.1, 5, 2}},  {{0, 2.1, 0}, {5, 0.1, 2}},
                                          {{0, -2.1, 0}, {5, 0.1, 2}}, {{-3.1, 0, 0}, {0.1, 5, 2}}};
  const std::vector<Eigen::Vector3d> dense = testing::ScanBoxes(room);
  std::mt19937_64 rng(99);
  std::vector<testing::RandomScene> scenes;
  for (int i = 0; i < 50; ++i) scenes.push_back(testing::MakeRandomScene(rng, 4, 8, 0.32));
  DirectionSolver solver;
  DirectionSolution solution;
  solver.Solve(dense, Eigen::Vector3d(2, -1, 0), 0.3, 0.6, &solution);
  for (const testing::RandomScene& scene : scenes) {
    solver.Solve(scene.points_R, scene.target_R, 0.3, 0.6, &solution);  // warm-up
  }
  // The instrument itself works: a vector allocates while counting.
  std::vector<int>* probe = nullptr;
  EXPECT_GE(oabench::testing::AllocationsOf([&] { probe = new std::vector<int>(10); }), 2);
  delete probe;
  int empty_boundaries = 0;
  const long allocations = oabench::testing::AllocationsOf([&] {
    for (const testing::RandomScene& scene : scenes) {
      solver.Solve(scene.points_R, scene.target_R, 0.3, 0.6, &solution);
      for (bool empty : solution.boundary_empty) empty_boundaries += empty;
    }
    solver.Solve(dense, Eigen::Vector3d(2, -1, 0), 0.3, 0.6, &solution);
  });
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(empty_boundaries, 0);  // the no-boundary path ran too
}

}  // namespace
}  // namespace oabench::orm
