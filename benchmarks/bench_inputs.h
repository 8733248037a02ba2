#pragma once

// The inputs every avoider benchmark runs on, in one place so that orm_bench and avoiders_bench
// measure the same thing: a cluttered synthetic scene (floor, ceiling, a wall across the goal
// direction and 40 seeded boxes), its full 3 deg scan, a tight box (the selector's worst case),
// and 1k/10k/100k raw points on the scene's surfaces. Also a global operator new counter for
// allocations per iteration. Include it from exactly one file per benchmark program: it defines
// the replacement operator new.

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "environments/random_draws.h"
#include "tests/orm/synthetic_scan.h"

inline std::atomic<long long> g_allocations{0};

// The replacement pair forwards to malloc/free; GCC's -Wmismatched-new-delete cannot see that
// both halves are replaced together.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace oabench::bench {

using orm::testing::Box;

inline constexpr double kR = 0.3;

// Floor and ceiling (the thesis' simulation 4 setting), a wall across the goal direction (so the
// goal's tunnel is blocked and the selector has to try candidates) and 40 seeded random boxes
// around the robot, none within 1.2 m of it.
inline std::vector<Box> ClutteredScene() {
  std::vector<Box> boxes = {Box{{0, 0, -1.05}, {15, 15, 0.05}}, Box{{0, 0, 2.05}, {15, 15, 0.05}},
                            Box{{3.05, 0.5, 0.0}, {0.05, 1.5, 1.0}}};
  std::mt19937_64 rng(2006);
  std::uniform_real_distribution<double> pos(-8.0, 8.0);
  std::uniform_real_distribution<double> size(0.1, 0.8);
  while (boxes.size() < 43) {
    const Eigen::Vector3d c =
        DrawLastFirst<3>([&](int i) { return i == 2 ? 0.5 * pos(rng) / 8.0 : pos(rng); });
    const Eigen::Vector3d h =
        DrawLastFirst<3>([&](int i) { return i == 2 ? size(rng) * 1.5 : size(rng); });
    if ((c.head<2>().cwiseAbs() - h.head<2>()).maxCoeff() < 1.2) continue;
    boxes.push_back(Box{c, h});
  }
  return boxes;
}

inline const Eigen::Vector3d kGoal(7.0, 1.0, 0.0);

// The worst case for the selector: a closed box 0.5 m around the robot with a slot too narrow
// for it. Every sector is occupied and near, so every tunnel's L' holds most of the 7320 points,
// and no candidate is reachable: all of them are tried.
inline std::vector<Box> TightBox() {
  std::vector<Box> boxes = {orm::testing::WallX(0.5, -0.6, -0.15, -0.6, 0.6),
                            orm::testing::WallX(0.5, 0.15, 0.6, -0.6, 0.6),
                            orm::testing::WallX(0.5, -0.15, 0.15, 0.4, 0.6),
                            orm::testing::WallX(0.5, -0.15, 0.15, -0.6, -0.4),
                            Box{{-0.55, 0, 0}, {0.05, 0.6, 0.6}},
                            Box{{0, 0.55, 0}, {0.6, 0.05, 0.6}},
                            Box{{0, -0.55, 0}, {0.6, 0.05, 0.6}},
                            Box{{0, 0, 0.55}, {0.6, 0.6, 0.05}},
                            Box{{0, 0, -0.55}, {0.6, 0.6, 0.05}}};
  return boxes;
}

inline const std::vector<Eigen::Vector3d>& Scan() {
  static const std::vector<Eigen::Vector3d> points = orm::testing::ScanBoxes(ClutteredScene());
  return points;
}

// n raw points: uniform on the scene's box surfaces visible or not (a dense, unbinned cloud).
inline std::vector<Eigen::Vector3d> RawCloud(int n) {
  const std::vector<Box> boxes = ClutteredScene();
  std::mt19937_64 rng(42 + n);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(boxes.size()) - 1);
  std::uniform_int_distribution<int> face(0, 5);
  std::vector<Eigen::Vector3d> points;
  points.reserve(n);
  while (static_cast<int>(points.size()) < n) {
    const Box& b = boxes[pick(rng)];
    Eigen::Vector3d local = DrawLastFirst<3>([&](int) { return unit(rng); });
    const int f = face(rng);
    local[f / 2] = f % 2 ? 1.0 : -1.0;
    const Eigen::Vector3d p = b.center_R + local.cwiseProduct(b.half_extents_m);
    if (p.norm() < 30.0) points.push_back(p);
  }
  return points;
}

inline const std::vector<Eigen::Vector3d>& Raw(int n) {
  static std::vector<std::vector<Eigen::Vector3d>> clouds(3);
  const int slot = n <= 1000 ? 0 : n <= 10000 ? 1 : 2;
  if (clouds[slot].size() != static_cast<size_t>(n)) clouds[slot] = RawCloud(n);
  return clouds[slot];
}

inline const std::vector<Eigen::Vector3d>& TightScan() {
  static const std::vector<Eigen::Vector3d> points = orm::testing::ScanBoxes(TightBox());
  return points;
}

// 0: the cluttered scan; -1: the tight box's scan; n > 0: n raw points of the cluttered scene.
inline const std::vector<Eigen::Vector3d>& Input(int n) {
  return n == 0 ? Scan() : n < 0 ? TightScan() : Raw(n);
}

}  // namespace oabench::bench
