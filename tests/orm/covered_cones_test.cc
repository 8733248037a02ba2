// CoveredCones (algorithms/orm/covered_cones.h) leaves out of the boundary search the cones that
// lie inside the union of their neighbours' cones. Its claim: every direction within g_j +
// kGrowRad of a left-out cone's axis lies at least kShrinkRad inside a kept cone, so the union
// of the kept cones is the union of all, with a margin above the boundary search's rounding.
// Checked here by sampling the left-out cones densely against every kept cone (brute force), on
// scans of rooms and walls and on scans with their points moved off the sector centres.

#include "algorithms/orm/covered_cones.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "algorithms/orm/direction_solver.h"
#include "algorithms/orm/motion_constraints.h"
#include "algorithms/orm/sector_matrix.h"
#include "tests/instrumented_build.h"
#include "tests/orm/synthetic_scan.h"

namespace oabench::orm {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSectorRad = 3.0 * kPi / 180.0;
constexpr double kRadiusM = 0.3;
constexpr double kSecurityM = 0.6;

struct Cones {
  std::vector<MotionConstraint> constraints;
  std::vector<int> cells;
  std::vector<int> members;
};

// The points' constraints (one set: the filter does not look at subspaces) and grid cells.
Cones MakeCones(const std::vector<Eigen::Vector3d>& points_R, const CoveredCones& filter) {
  Cones cones;
  const Eigen::Vector3d u_t = Eigen::Vector3d(1.0, 0.2, 0.1).normalized();
  const SubspacePlanes planes = SubspacePlanes::FromTarget(u_t);
  for (const Eigen::Vector3d& p : points_R) {
    MotionConstraint c;
    if (!ComputeConstraint(p, u_t, planes, kRadiusM, kSecurityM, &c)) continue;
    const double theta = std::atan2(c.u_o.y(), c.u_o.x());
    const double psi = std::asin(std::clamp(c.u_o.z(), -1.0, 1.0));
    cones.members.push_back(static_cast<int>(cones.constraints.size()));
    cones.cells.push_back(filter.CellOf(theta, psi));
    cones.constraints.push_back(c);
  }
  return cones;
}

// A unit vector perpendicular to u.
Eigen::Vector3d Perpendicular(const Eigen::Vector3d& u) {
  const Eigen::Vector3d a =
      std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return u.cross(a).normalized();
}

// Samples each left-out cone (its axis, 8 radii up to g + kGrowRad, 72 directions each) and
// requires every sample to lie kShrinkRad inside some kept cone (a 1% allowance for the
// samples' own rounding). Returns the number of cones left out.
int ExpectKeptConesCoverTheLeftOut(const Cones& cones, const std::vector<int>& kept,
                                   const char* scene) {
  std::vector<bool> is_kept(cones.constraints.size(), false);
  for (int index : kept) is_kept[index] = true;
  const double margin = 0.99 * CoveredCones::kShrinkRad;
  int left_out = 0;
  int failures = 0;
  for (int index : cones.members) {
    if (is_kept[index]) continue;
    ++left_out;
    const MotionConstraint& c = cones.constraints[index];
    // The kept cones that can reach the grown cone at all, the last one that held a sample
    // first.
    std::vector<int> near;
    for (int k : kept) {
      const MotionConstraint& ck = cones.constraints[k];
      const double reach = c.gamma_rad + CoveredCones::kGrowRad + ck.gamma_rad;
      if (reach >= kPi || c.u_o.dot(ck.u_o) >= std::cos(reach)) near.push_back(k);
    }
    const Eigen::Vector3d e1 = Perpendicular(c.u_o);
    const Eigen::Vector3d e2 = c.u_o.cross(e1);
    size_t last = 0;
    for (int r = 0; r <= 8 && failures < 5; ++r) {
      const double radius = (c.gamma_rad + CoveredCones::kGrowRad) * r / 8.0;
      for (int a = 0; a < (r == 0 ? 1 : 72); ++a) {
        const double phi = 2.0 * kPi * a / 72.0;
        const Eigen::Vector3d v =
            std::cos(radius) * c.u_o + std::sin(radius) * (std::cos(phi) * e1 + std::sin(phi) * e2);
        auto holds = [&](size_t m) {
          const MotionConstraint& ck = cones.constraints[near[m]];
          return v.dot(ck.u_o) >= std::cos(ck.gamma_rad - margin);
        };
        bool inside = !near.empty() && holds(last);
        for (size_t m = 0; m < near.size() && !inside; ++m) {
          if (holds(m)) {
            inside = true;
            last = m;
          }
        }
        if (!inside) {
          ADD_FAILURE() << scene << ": cone " << index << " (gamma " << c.gamma_rad
                        << ") left out, but the direction at " << radius << " rad, phi " << phi
                        << " lies in no kept cone";
          ++failures;
          break;
        }
      }
    }
  }
  return left_out;
}

std::vector<testing::Box> Room() {
  return {{{0, 0, -1.1}, {5, 5, 0.1}},        {{0, 0, 1.6}, {5, 5, 0.1}},
          {{3.1, 0, 0}, {0.1, 5, 2}},         {{0, 2.1, 0}, {5, 0.1, 2}},
          {{0, -2.1, 0}, {5, 0.1, 2}},        {{-3.1, 0, 0}, {0.1, 5, 2}},
          {{1.2, 0.8, 0.2}, {0.3, 0.3, 0.6}}, {{0.6, -0.5, -0.2}, {0.1, 0.2, 0.3}}};
}

TEST(CoveredCones, KeptConesCoverEveryLeftOutConeInARoomScan) {
  CoveredCones filter(kSectorRad);
  const Cones cones = MakeCones(testing::ScanBoxes(Room()), filter);
  std::vector<int> kept;
  filter.Filter(cones.constraints, cones.cells, cones.members, &kept);
  const int left_out = ExpectKeptConesCoverTheLeftOut(cones, kept, "room");
  // The room's walls fill every sector: most cones are covered by their neighbours (up to 15
  // in 16 of the grid's cells are tested). A filter that left nothing out would pass the check
  // above trivially.
  EXPECT_GT(left_out, 0.5 * static_cast<double>(cones.members.size()))
      << left_out << " of " << cones.members.size();
}

TEST(CoveredCones, KeptConesCoverEveryLeftOutConeOnOtherSectorGrids) {
  // Sector sizes the avoider accepts (0.5 to 30 deg): 7 deg gives an odd column count (51), where
  // the wrap pairs cells of one parity and only the level check keeps covers from one level.
  for (const double sector_deg : {5.0, 7.0, 20.0}) {
    const double sector_rad = sector_deg * kPi / 180.0;
    CoveredCones filter(sector_rad);
    const Cones cones = MakeCones(testing::ScanBoxes(Room(), sector_rad), filter);
    std::vector<int> kept;
    filter.Filter(cones.constraints, cones.cells, cones.members, &kept);
    const int left_out = ExpectKeptConesCoverTheLeftOut(cones, kept, "room, other grid");
    if (sector_deg < 10.0) {
      EXPECT_GT(left_out, 0) << sector_deg << " deg";
    }
  }
}

TEST(CoveredCones, KeptConesCoverEveryLeftOutConeWithPointsOffTheSectorCentres) {
  // Each point moved up to 1.4 deg off its ray (within its sector) and its range jittered, so
  // that neighbours lie at uneven distances and their half-angles differ.
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> jitter(-1.4 * kPi / 180.0, 1.4 * kPi / 180.0);
  std::uniform_real_distribution<double> range_factor(0.9, 1.1);
  CoveredCones filter(kSectorRad);
  int total_left_out = 0;
  const int scenes = std::max(2, oabench::testing::InputCountForThisBuild(6));
  for (int scene = 0; scene < scenes; ++scene) {
    std::vector<Eigen::Vector3d> points = testing::ScanBoxes(Room());
    for (Eigen::Vector3d& p : points) {
      const double d = p.norm() * range_factor(rng);
      const Eigen::Vector3d u = p.normalized();
      const Eigen::Vector3d e1 = Perpendicular(u);
      const Eigen::Vector3d e2 = u.cross(e1);
      const double a = jitter(rng);
      const double b = jitter(rng);
      p = d * (u + std::tan(a) * e1 + std::tan(b) * e2).normalized();
    }
    const Cones cones = MakeCones(points, filter);
    std::vector<int> kept;
    filter.Filter(cones.constraints, cones.cells, cones.members, &kept);
    total_left_out += ExpectKeptConesCoverTheLeftOut(cones, kept, "jittered room");
  }
  EXPECT_GT(total_left_out, 0);
}

TEST(CoveredCones, KeptConesCoverEveryLeftOutConeWhenNeighboursDifferWidely) {
  // A point on every sector ray at a random range: neighbouring cones differ in half-angle by
  // up to tens of degrees, so many tests are near misses (where a looser test would leave out
  // a cone whose rim sticks out of its neighbours).
  std::mt19937_64 rng(2024);
  // From 0.35 m (inside R + Ds = 0.9 m: anti-cones wider than 90 deg) to 6 m.
  std::uniform_real_distribution<double> log_range(std::log(0.35), std::log(6.0));
  CoveredCones filter(kSectorRad);
  const int rows = 120, columns = 61;
  int total_left_out = 0;
  int total = 0;
  const int scenes = std::max(2, oabench::testing::InputCountForThisBuild(4));
  for (int scene = 0; scene < scenes; ++scene) {
    std::vector<Eigen::Vector3d> points;
    // Smooth ranges in part of the scenes (mostly covered), rough in the others.
    const double roughness = scene % 2 == 0 ? 1.0 : 0.15;
    for (int i = 0; i < rows; ++i) {
      for (int j = 1; j + 1 < columns; ++j) {
        const double smooth =
            std::exp(std::log(1.2) + 0.9 * std::sin(0.1 * i) * std::cos(0.13 * j));
        const double range =
            std::exp((1.0 - roughness) * std::log(smooth) + roughness * log_range(rng));
        points.push_back(range * testing::GridRayDirection(i, j, rows, columns));
      }
    }
    const Cones cones = MakeCones(points, filter);
    std::vector<int> kept;
    filter.Filter(cones.constraints, cones.cells, cones.members, &kept);
    total_left_out += ExpectKeptConesCoverTheLeftOut(cones, kept, "random ranges");
    total += static_cast<int>(cones.members.size());
  }
  EXPECT_GT(total_left_out, total / 10);
}

TEST(CoveredCones, KeptConesCoverEveryLeftOutConeOfAWallAndKeepTheWallsRim) {
  // A wall 1 m ahead, 4 m square: inside it cones are covered by their neighbours, but a cone on
  // its rim has an empty cell beside it and is kept, as is the cone of a lone point.
  CoveredCones filter(kSectorRad);
  std::vector<Eigen::Vector3d> points = testing::ScanBoxes({testing::WallX(1.0, -2, 2, -2, 2)});
  points.push_back(Eigen::Vector3d(-2.0, 0.0, 0.0));  // alone behind the robot
  const Cones cones = MakeCones(points, filter);
  std::vector<int> kept;
  filter.Filter(cones.constraints, cones.cells, cones.members, &kept);
  EXPECT_GT(ExpectKeptConesCoverTheLeftOut(cones, kept, "wall"), 0);
  std::vector<bool> is_kept(cones.constraints.size(), false);
  for (int index : kept) is_kept[index] = true;
  EXPECT_TRUE(is_kept[cones.members.back()]) << "the lone point's cone";
  // The rim: in each column of sectors the wall's highest point (the cell above holds none).
  std::map<long, int> highest;  // azimuth sector -> cone
  for (int index : cones.members) {
    const MotionConstraint& c = cones.constraints[index];
    if (c.u_o.x() <= 0.0) continue;
    const long column = std::lround(std::atan2(c.u_o.y(), c.u_o.x()) / kSectorRad);
    auto [it, added] = highest.emplace(column, index);
    if (!added && c.u_o.z() > cones.constraints[it->second].u_o.z()) it->second = index;
  }
  int rim = 0;
  for (const auto& [column, index] : highest) {
    ++rim;
    EXPECT_TRUE(is_kept[index]) << "rim cone " << index << " (azimuth sector " << column << ")";
  }
  EXPECT_GT(rim, 0);
}

MotionConstraint Cone(const Eigen::Vector3d& u, double gamma_rad) {
  MotionConstraint c;
  c.u_o = u.normalized();
  c.gamma_rad = gamma_rad;
  c.cos_gamma = std::cos(gamma_rad);
  c.sin_gamma = std::sin(gamma_rad);
  return c;
}

// `must_leave_out`: whether neighbours at most 0.3 cells narrower must make the filter leave the
// cone out (not when the cap it leaves free is narrower than the axes' spacing: then a wide
// neighbour's slice is not proven).
void SweepNeighbours(double gamma_j_deg, bool must_leave_out = true) {
  // One cone (20 deg; anti-cones below) on the 3 deg grid and its 4 neighbours beside it, all of
  // one half-angle g from 20 deg - 1.3 cells to 20 deg + 0.3 cells. Truth by sampling the grown
  // cone against the shrunk neighbours: the filter may leave the cone out only when it is covered,
  // and must when the neighbours are at most 0.3 cells narrower (well covered). Near g = 20 deg -
  // 0.7 cells the rim midway between two neighbours is what decides: a test of each neighbour's own
  // direction alone would pass there wrongly.
  const int rows = 120, columns = 61;
  const int i = 41, j = 20;  // (row + column) odd: the 4 cells beside it are its covers
  const double gamma_j = gamma_j_deg * kPi / 180.0;
  CoveredCones filter(kSectorRad);
  int left_out_count = 0;
  for (int step = 0; step <= 32; ++step) {
    const double cells = -1.3 + 1.6 * step / 32.0;
    const double gamma_k = gamma_j + cells * kSectorRad;
    Cones cones;
    const int around[5][2] = {{i, j}, {i - 1, j}, {i, j - 1}, {i + 1, j}, {i, j + 1}};
    for (const auto& [ci, cj] : around) {
      const Eigen::Vector3d u = testing::GridRayDirection(ci, cj, rows, columns);
      cones.members.push_back(static_cast<int>(cones.constraints.size()));
      cones.constraints.push_back(Cone(u, ci == i && cj == j ? gamma_j : gamma_k));
      cones.cells.push_back(
          filter.CellOf(std::atan2(u.y(), u.x()), std::asin(std::clamp(u.z(), -1.0, 1.0))));
    }
    std::vector<int> kept;
    filter.Filter(cones.constraints, cones.cells, cones.members, &kept);
    const bool left_out = std::find(kept.begin(), kept.end(), 0) == kept.end();
    // Truth: every sample of the grown cone at least kShrinkRad inside a neighbour.
    const MotionConstraint& c = cones.constraints[0];
    const Eigen::Vector3d e1 = Perpendicular(c.u_o);
    const Eigen::Vector3d e2 = c.u_o.cross(e1);
    bool covered = true;
    for (int r = 0; r <= 16 && covered; ++r) {
      const double radius = (gamma_j + CoveredCones::kGrowRad) * r / 16.0;
      for (int a = 0; a < 720 && covered; ++a) {
        const double phi = 2.0 * kPi * a / 720.0;
        const Eigen::Vector3d v =
            std::cos(radius) * c.u_o + std::sin(radius) * (std::cos(phi) * e1 + std::sin(phi) * e2);
        bool inside = false;
        for (int k = 1; k < 5 && !inside; ++k) {
          const MotionConstraint& ck = cones.constraints[k];
          inside = v.dot(ck.u_o) >= std::cos(ck.gamma_rad - CoveredCones::kShrinkRad);
        }
        covered = inside;
      }
    }
    if (left_out) {
      ++left_out_count;
      EXPECT_TRUE(covered) << "left out, not covered, neighbours at " << cells << " cells, cone "
                           << gamma_j_deg << " deg";
    }
    if (must_leave_out && cells >= -0.3) {
      EXPECT_TRUE(left_out) << "kept, neighbours at " << cells << " cells, cone " << gamma_j_deg
                            << " deg";
    }
  }
  if (must_leave_out) {
    EXPECT_GT(left_out_count, 0);
  }
}

TEST(CoveredCones, LeavesOutAConeOnlyWhenItsFourNeighboursCoverIt) { SweepNeighbours(20.0); }

TEST(CoveredCones, LeavesOutAnAntiConeOnlyWhenItsFourNeighboursCoverIt) {
  // Wider than 90 deg (a point inside R + Ds), with neighbours from narrower than 90 deg to
  // wider: a wide neighbour is not convex, and holds a slice of the cone only while the axes are
  // closer than the cap the cone leaves free.
  SweepNeighbours(91.0);
  SweepNeighbours(120.0);
  SweepNeighbours(175.0);
  SweepNeighbours(178.5, false);
  SweepNeighbours(179.5, false);
}

// The angle between two unit vectors, robust near 0.
double AngleRad(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

TEST(CoveredCones, TheSolverDecidesAsWithEveryConeInRoomScans) {
  // The solver with and without the filter, on scans of rooms with a box, from seeded random
  // places and targets: the filter keeps the union, so SD, the case and which subspaces hold u_t
  // must agree; u_dom may differ where the refinement's 24 nearest circles differ (the filter
  // leaves covered ones out), and must lie within 1 deg of the other's in nearly all subspaces.
  DirectionSolver::Options without_options;
  without_options.drop_covered_cones = false;
  DirectionSolver with_filter;
  DirectionSolver without_filter(without_options);
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int subspaces = 0;
  int within_1_deg = 0;
  int identical = 0;
  const int scenes = oabench::testing::InputCountForThisBuild(100);
  for (int scene = 0; scene < scenes; ++scene) {
    // The robot somewhere in a 6 x 4 x 2.5 m room with one box; the scan in its frame.
    // Up to 0.35 m from the walls: inside R + Ds of them, anti-cones and dense circles.
    const Eigen::Vector3d robot(-2.65 + 5.3 * unit(rng), -1.65 + 3.3 * unit(rng),
                                -0.85 + 1.7 * unit(rng));
    const Eigen::Vector3d box(-2.0 + 4.0 * unit(rng), -1.2 + 2.4 * unit(rng), 0.0);
    std::vector<testing::Box> room = {{{0, 0, -1.35}, {3.2, 2.2, 0.1}},
                                      {{0, 0, 1.35}, {3.2, 2.2, 0.1}},
                                      {{3.1, 0, 0}, {0.1, 2.2, 1.4}},
                                      {{-3.1, 0, 0}, {0.1, 2.2, 1.4}},
                                      {{0, 2.1, 0}, {3.2, 0.1, 1.4}},
                                      {{0, -2.1, 0}, {3.2, 0.1, 1.4}},
                                      {box, {0.3, 0.3, 0.8}}};
    for (testing::Box& b : room) b.center_R -= robot;
    std::vector<Eigen::Vector3d> points = testing::ScanBoxes(room);
    const Eigen::Vector3d target_R =
        Eigen::Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, 0.3 * (unit(rng) - 0.5)).normalized() *
        (1.0 + 3.0 * unit(rng));
    DirectionSolution a, b;
    with_filter.Solve(points, target_R, kRadiusM, kSecurityM, &a);
    without_filter.Solve(points, target_R, kRadiusM, kSecurityM, &b);
    EXPECT_EQ(a.free_directions_exist, b.free_directions_exist) << "scene " << scene;
    EXPECT_EQ(a.case_number, b.case_number) << "scene " << scene;
    for (int g = 0; g < 4; ++g) {
      EXPECT_EQ(a.target_in_subspace_set[g], b.target_in_subspace_set[g]) << "scene " << scene;
      EXPECT_EQ(a.boundary_empty[g], b.boundary_empty[g]) << "scene " << scene;
      if (!a.has_points[g]) continue;
      ++subspaces;
      identical += a.u_dom[g] == b.u_dom[g];
      within_1_deg += AngleRad(a.u_dom[g], b.u_dom[g]) <= kPi / 180.0;
    }
  }
  std::printf(
      "filter on / off over %d scenes: u_dom identical in %d of %d subspaces, within 1 deg "
      "in %d\n",
      scenes, identical, subspaces, within_1_deg);
  EXPECT_GE(within_1_deg, 0.95 * subspaces);
}

TEST(CoveredCones, SectorIndicesAsCellsGiveTheSameSolutionAsCellsFromTheDirections) {
  // The avoider passes each point's sector index as its cell (SectorMatrix numbers sectors as
  // CoveredCones numbers cells); the solver then computes spherical coordinates for the kept
  // cones only. Same answers to the last bit as with cells computed from the directions.
  SectorMatrix sectors(kSectorRad);
  DirectionSolver given, computed;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int scene = 0; scene < std::max(2, oabench::testing::InputCountForThisBuild(20)); ++scene) {
    std::vector<testing::Box> room = Room();
    const Eigen::Vector3d shift(unit(rng) - 0.5, unit(rng) - 0.5, 0.3 * (unit(rng) - 0.5));
    for (testing::Box& b : room) b.center_R -= shift;
    sectors.Build(testing::ScanBoxes(room));
    const Eigen::Vector3d target_R(2.0, 4.0 * (unit(rng) - 0.5), unit(rng) - 0.5);
    DirectionSolution a, b;
    given.Solve(sectors.points(), target_R, kRadiusM, kSecurityM, &a, sectors.occupied_sectors());
    computed.Solve(sectors.points(), target_R, kRadiusM, kSecurityM, &b);
    EXPECT_EQ(a.case_number, b.case_number) << "scene " << scene;
    EXPECT_EQ(a.direction_R, b.direction_R) << "scene " << scene;
    for (int g = 0; g < 4; ++g) EXPECT_EQ(a.u_dom[g], b.u_dom[g]) << "scene " << scene;
  }
}

TEST(CoveredCones, TheSolverRejectsPointCellsThatDoNotFit) {
  DirectionSolver solver;
  DirectionSolution out;
  const std::vector<Eigen::Vector3d> points = {{1, 0, 0}, {0, 1, 0}};
  const std::vector<int> one = {0};
  EXPECT_THROW(solver.Solve(points, Eigen::Vector3d(2, 0, 0), kRadiusM, kSecurityM, &out, one),
               std::invalid_argument);
  const std::vector<int> outside = {0, 120 * 61};
  EXPECT_THROW(solver.Solve(points, Eigen::Vector3d(2, 0, 0), kRadiusM, kSecurityM, &out, outside),
               std::invalid_argument);
}

TEST(CoveredCones, RejectsACellSizeOutsideItsRange) {
  EXPECT_THROW(CoveredCones(0.0), std::invalid_argument);
  EXPECT_THROW(CoveredCones(kPi / 2), std::invalid_argument);
}

}  // namespace
}  // namespace oabench::orm
