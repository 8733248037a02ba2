// DirectionSolver::Solve keeps its buffers across calls: once it has seen the largest point
// count, further calls do not allocate (spec section 4b). Counted with a replaced global
// operator new that only counts while a flag is set (the rest of the test program is unaffected).

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "algorithms/orm/direction_solver.h"
#include "tests/orm/random_scenes.h"
#include "tests/orm/synthetic_scan.h"

namespace {
bool g_counting = false;
long g_allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// The nothrow form too (std::stable_sort's temporary buffer takes it): replacing only some forms
// would pair another library's new with this delete, which AddressSanitizer reports.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (g_counting) ++g_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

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
  g_counting = true;
  std::vector<int>* probe = new std::vector<int>(10);
  g_counting = false;
  delete probe;
  EXPECT_GE(g_allocations, 2);
  g_allocations = 0;
  g_counting = true;
  int empty_boundaries = 0;
  for (const testing::RandomScene& scene : scenes) {
    solver.Solve(scene.points_R, scene.target_R, 0.3, 0.6, &solution);
    for (bool empty : solution.boundary_empty) empty_boundaries += empty;
  }
  solver.Solve(dense, Eigen::Vector3d(2, -1, 0), 0.3, 0.6, &solution);
  g_counting = false;
  EXPECT_EQ(g_allocations, 0);
  EXPECT_GT(empty_boundaries, 0);  // the no-boundary path ran too
}

}  // namespace
}  // namespace oabench::orm
