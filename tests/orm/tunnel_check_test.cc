#include "algorithms/orm/tunnel_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <vector>

#include "environments/random_draws.h"

namespace oabench::orm {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 0.3;  // thesis robot radius

// A dense square wall perpendicular to e_x at x, centred on (y0, z0), side 2 * half, spacing s,
// leaving out the points inside the open rectangle `hole` (y range, z range) when given.
std::vector<Eigen::Vector3d> Wall(double x, double half, double s, double hole_y0 = 0,
                                  double hole_y1 = 0, double hole_z0 = 0, double hole_z1 = 0) {
  std::vector<Eigen::Vector3d> points;
  for (double y = -half; y <= half + 1e-9; y += s) {
    for (double z = -half; z <= half + 1e-9; z += s) {
      if (y > hole_y0 && y < hole_y1 && z > hole_z0 && z < hole_z1) continue;
      points.emplace_back(x, y, z);
    }
  }
  return points;
}

// Rings of `count` points of radius rho around the e_x axis, every `dx` from x0 to x1.
std::vector<Eigen::Vector3d> Tube(double rho, int count, double x0, double x1, double dx) {
  std::vector<Eigen::Vector3d> points;
  for (double x = x0; x <= x1 + 1e-9; x += dx) {
    for (int k = 0; k < count; ++k) {
      const double a = 2 * kPi * k / count;
      points.emplace_back(x, rho * std::cos(a), rho * std::sin(a));
    }
  }
  return points;
}

TEST(TunnelCheckTest, EmptySceneAndFarPointsArePositive) {
  TunnelChecker checker;
  checker.Prepare({}, kR);
  EXPECT_TRUE(checker.IsReachable(Eigen::Vector3d(5, 0, 0)));
  // A wall 2R + 1 cm beside the tunnel's axis is outside L'.
  std::vector<Eigen::Vector3d> side;
  for (double x = 0; x <= 5; x += 0.05) {
    for (double z = -1; z <= 1; z += 0.05) side.emplace_back(x, 2 * kR + 0.01, z);
  }
  checker.Prepare(side, kR);
  EXPECT_TRUE(checker.IsReachable(Eigen::Vector3d(5, 0, 0)));
  EXPECT_EQ(checker.last_near_points(), 0);
}

TEST(TunnelCheckTest, WallAcrossTheTunnelIsNegative) {
  const auto wall = Wall(2.0, 2.0, 0.05);
  TunnelChecker checker;
  checker.Prepare(wall, kR);
  EXPECT_FALSE(checker.IsReachable(Eigen::Vector3d(4, 0, 0)));
  EXPECT_EQ(checker.last_clusters(), 1);
  EXPECT_GE(checker.last_blocking_cluster(), 0);
  // Oblique tunnels through the wall are blocked too.
  EXPECT_FALSE(checker.IsReachable(Eigen::Vector3d(4, 1, -0.5)));
  // The wall is beyond the end of a shorter tunnel: its points' projections miss the segment.
  EXPECT_TRUE(checker.IsReachable(Eigen::Vector3d(1.9, 0, 0)));
  // A tunnel that passes beside the wall's edge.
  EXPECT_TRUE(checker.IsReachable(Eigen::Vector3d(2.0, 2.0 + 2 * kR + 0.05, 0)));
}

TEST(TunnelCheckTest, Thesis_Fig3_6_DoorwayNarrowerThanTheRobotIsNegativeWiderIsPositive) {
  // Thesis fig. 3.6 (d)-(e): the tunnel through the narrow passage is blocked by C-obstacles,
  // the one through the passage where the robot fits is open. Square doorways of side w.
  TunnelChecker checker;
  const auto narrow = Wall(2.0, 2.0, 0.05, -0.25, 0.25, -0.25, 0.25);  // 0.5 m < 2R
  checker.Prepare(narrow, kR);
  EXPECT_FALSE(checker.IsReachable(Eigen::Vector3d(4, 0, 0)));
  const auto wide = Wall(2.0, 2.0, 0.05, -0.4, 0.4, -0.4, 0.4);  // 0.8 m > 2R
  checker.Prepare(wide, kR);
  EXPECT_TRUE(checker.IsReachable(Eigen::Vector3d(4, 0, 0)));
  EXPECT_GT(checker.last_near_points(), 0);
  // Off-centre through the wide doorway: the axis 0.15 m from its centre still leaves room
  // (0.25 m to the nearer edge would not be enough for the axis itself, but T allows R sideways).
  EXPECT_TRUE(checker.IsReachable(Eigen::Vector3d(4, 0.1, 0)));
}

TEST(TunnelCheckTest, RingWiderThanTheRobotIsPositiveNarrowerIsNegative) {
  TunnelChecker checker;
  // rho = 1.5 R: the C-obstacles (balls of radius R) leave the axis free by R / 2.
  const auto wide = Tube(1.5 * kR, 72, 2.0, 2.0, 1.0);
  checker.Prepare(wide, kR);
  EXPECT_TRUE(checker.IsReachable(Eigen::Vector3d(4, 0, 0)));
  EXPECT_EQ(checker.last_near_points(), 72);
  EXPECT_EQ(checker.last_clusters(), 1);
  // rho = 0.8 R: every C-obstacle covers the axis point, and together they cover all of T.
  const auto narrow = Tube(0.8 * kR, 72, 2.0, 2.0, 1.0);
  checker.Prepare(narrow, kR);
  EXPECT_FALSE(checker.IsReachable(Eigen::Vector3d(4, 0, 0)));
  // A sparse ring of three points at 1.1 R (thesis fig. 6.2 (c)) leaves a hole; at 0.9 R not.
  const auto sparse_wide = Tube(1.1 * kR, 3, 2.0, 2.0, 1.0);
  checker.Prepare(sparse_wide, kR);
  EXPECT_TRUE(checker.IsReachable(Eigen::Vector3d(4, 0, 0)));
  const auto sparse_narrow = Tube(0.9 * kR, 3, 2.0, 2.0, 1.0);
  checker.Prepare(sparse_narrow, kR);
  EXPECT_FALSE(checker.IsReachable(Eigen::Vector3d(4, 0, 0)));
}

TEST(TunnelCheckTest, Thesis_Sim1_TubeOfRadiusHalfAMetreIsOpenWithTheDefaultHoleRuleOnly) {
  // Thesis simulation 1 drives R = 0.3 m through a tube of radius 0.5 m. With the default hole
  // rule the tube is open; read literally ("both intersection points inside T"), step 9 would
  // block every dense ring between R and 2R and so the thesis' own tube: one reason the literal
  // reading is not the default.
  const auto tube = Tube(0.5, 60, 0.0, 6.0, 0.05);
  TunnelChecker checker;
  checker.Prepare(tube, kR);
  EXPECT_TRUE(checker.IsReachable(Eigen::Vector3d(5, 0, 0)));
  checker.set_hole_rule(HoleRule::kThesisLiteral);
  EXPECT_FALSE(checker.IsReachable(Eigen::Vector3d(5, 0, 0)));
}

TEST(TunnelCheckTest, ClustersFartherApartThan2RLetTheRobotThrough) {
  // Two half walls whose facing edges are g apart: g > 2R are two clusters and the robot passes
  // between them; g < 2R is one cluster that covers T.
  auto scene = [](double g) {
    std::vector<Eigen::Vector3d> points;
    for (double y = g / 2; y <= 2.0; y += 0.05) {
      for (double z = -2; z <= 2 + 1e-9; z += 0.05) {
        points.emplace_back(2.0, y, z);
        points.emplace_back(2.0, -y, z);
      }
    }
    return points;
  };
  TunnelChecker checker;
  const auto open = scene(0.7);
  checker.Prepare(open, kR);
  EXPECT_TRUE(checker.IsReachable(Eigen::Vector3d(4, 0, 0)));
  EXPECT_EQ(checker.last_clusters(), 2);
  const auto closed = scene(0.5);
  checker.Prepare(closed, kR);
  EXPECT_FALSE(checker.IsReachable(Eigen::Vector3d(4, 0, 0)));
  EXPECT_EQ(checker.last_clusters(), 1);
}

// Brute-force references for L' and for the clusters.
TEST(TunnelCheckTest, NearSetAndClustersMatchBruteForceOnRandomClouds) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(-4.0, 4.0);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Eigen::Vector3d> cloud(1500);
    for (auto& p : cloud) p = DrawLastFirst<3>([&](int) { return coord(rng); });
    const Eigen::Vector3d pb = DrawLastFirst<3>([&](int) { return coord(rng); });
    TunnelChecker checker;
    checker.Prepare(cloud, kR);
    checker.IsReachable(pb);
    std::vector<int> expected;
    for (int k = 0; k < static_cast<int>(cloud.size()); ++k) {
      const double t = cloud[k].dot(pb) / pb.squaredNorm();
      if (t >= 0 && t <= 1 && (cloud[k] - t * pb).norm() < 2 * kR) expected.push_back(k);
    }
    std::vector<int> got(checker.last_near_indices().begin(), checker.last_near_indices().end());
    const std::vector<int> cluster(checker.last_cluster_of().begin(),
                                   checker.last_cluster_of().end());
    // Cluster ids by brute force O(n^2) flood fill over got's order.
    const int n = static_cast<int>(got.size());
    std::vector<int> label(n, -1);
    int labels = 0;
    for (int a = 0; a < n; ++a) {
      if (label[a] >= 0) continue;
      std::vector<int> stack = {a};
      label[a] = labels;
      while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
        for (int v = 0; v < n; ++v) {
          if (label[v] < 0 && (cloud[got[u]] - cloud[got[v]]).norm() < 2 * kR) {
            label[v] = labels;
            stack.push_back(v);
          }
        }
      }
      ++labels;
    }
    if (n > 0) {
      EXPECT_EQ(checker.last_clusters(), labels);
    }
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n; ++b) {
        ASSERT_EQ(label[a] == label[b], cluster[a] == cluster[b]) << trial;
      }
    }
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, expected) << trial;
  }
}

// Exact question behind steps 3-4 (spec section 2): does the union of the discs of radius R
// around the projected points cover T (radius R around xc)? Densely sampled: per grid row every
// disc covers one interval, so a row costs O(discs) with a difference array.
bool DenselyCovered(const std::vector<Eigen::Vector2d>& discs, double r, int grid) {
  std::vector<int> diff(grid + 1);
  const double cell = 2 * r / grid;
  const double shrink = r * (1 - 1e-3);  // T's open interior, away from its boundary circle
  for (int row = 0; row < grid; ++row) {
    const double y = -r + (row + 0.5) * cell;
    std::fill(diff.begin(), diff.end(), 0);
    for (const auto& c : discs) {
      const double dy = y - c.y();
      if (std::abs(dy) > r) continue;
      const double w = std::sqrt(r * r - dy * dy);
      // Columns whose sample x = -r + (col + 0.5) cell lies in [c.x - w, c.x + w].
      const int lo = std::max(0, static_cast<int>(std::ceil((c.x() - w + r) / cell - 0.5)));
      const int hi = std::min(grid - 1, static_cast<int>(std::floor((c.x() + w + r) / cell - 0.5)));
      if (lo > hi) continue;
      ++diff[lo];
      --diff[hi + 1];
    }
    int covered = 0;
    for (int col = 0; col < grid; ++col) {
      covered += diff[col];
      const double x = -r + (col + 0.5) * cell;
      if (covered == 0 && x * x + y * y < shrink * shrink) return false;
    }
  }
  return true;
}

struct Disagreement {
  int trials = 0;
  int by_kind[3] = {0, 0, 0};  // disagreements among uniform, ring, blob clusters
  int blocked_exact = 0;
  int thesis_open_exact_covered = 0;  // the test lets the robot into a covered tunnel
  int thesis_blocked_exact_free = 0;  // the test blocks a tunnel that has room
  double rate() const {
    return static_cast<double>(thesis_open_exact_covered + thesis_blocked_exact_free) / trials;
  }
};

Disagreement MeasureDisagreement(HoleRule rule, int trials, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Disagreement d;
  ClusterScratch scratch;
  for (int t = 0; t < trials; ++t) {
    std::vector<Eigen::Vector2d> points;
    const int kind = t % 3;
    if (kind == 0) {  // uniform in L''s cross-section, the disc of radius 2R
      const int k = 3 + static_cast<int>(unit(rng) * 18);
      while (static_cast<int>(points.size()) < k) {
        const Eigen::Vector2d p =
            DrawLastFirst<2>([&](int) { return 2 * kR * (2 * unit(rng) - 1); });
        if (p.norm() < 2 * kR) points.push_back(p);
      }
    } else if (kind == 1) {  // noisy rings, sparse to dense, narrower to wider than the robot
      const int k = 3 + static_cast<int>(unit(rng) * 40);
      const double rho = kR * (0.3 + 1.6 * unit(rng));
      const double phase = 2 * kPi * unit(rng);
      for (int i = 0; i < k; ++i) {
        const double a = phase + 2 * kPi * (i + 0.3 * (unit(rng) - 0.5)) / k;
        const double r = std::clamp(rho + 0.15 * kR * gauss(rng), 0.0, 1.99 * kR);
        points.emplace_back(r * std::cos(a), r * std::sin(a));
      }
    } else {  // blobs beside or over the axis
      const int k = 3 + static_cast<int>(unit(rng) * 30);
      const double off = 1.5 * kR * unit(rng);
      const double a0 = 2 * kPi * unit(rng);
      const Eigen::Vector2d c(off * std::cos(a0), off * std::sin(a0));
      while (static_cast<int>(points.size()) < k) {
        const Eigen::Vector2d p = c + 0.6 * kR * DrawLastFirst<2>([&](int) { return gauss(rng); });
        if (p.norm() < 2 * kR) points.push_back(p);
      }
    }
    const bool thesis = TunnelChecker::ClusterBlocks(points, kR, rule, &scratch);
    const bool exact = DenselyCovered(points, kR, 256);
    ++d.trials;
    if (exact) ++d.blocked_exact;
    if (!thesis && exact) ++d.thesis_open_exact_covered;
    if (thesis && !exact) ++d.thesis_blocked_exact_free;
    if (thesis != exact) ++d.by_kind[kind];
  }
  return d;
}

TEST(TunnelCheckTest, ThesisClusterTestAgainstDenselySampledDiscCoverage) {
  // The thesis' steps 7-9 approximate "do the discs cover T". On 3000 seeded random clusters (a
  // third each: uniform in the 2R disc, noisy rings, blobs) we measure how often each reading of
  // step 9 disagrees with a 256 x 256 sampled coverage check. Measured on this seed (see
  // README-selector.md): default 8.3 % (6 of them open where T is covered, 243 blocked where
  // there is room), with border points 3.4 %, literal 29 %. The consecutive-pairs test cannot
  // see holes whose corners are made by non-consecutive discs, so the default errs on the safe
  // side; the bounds sit a little above the measured rates so that a regression shows.
  const Disagreement standard = MeasureDisagreement(HoleRule::kUncoveredIntersection, 3000, 2006);
  const Disagreement border = MeasureDisagreement(HoleRule::kWithBorderPoints, 3000, 2006);
  const Disagreement literal = MeasureDisagreement(HoleRule::kThesisLiteral, 3000, 2006);
  for (const auto& [name, d] :
       {std::pair{"uncovered_intersection", standard}, std::pair{"with_border_points", border},
        std::pair{"thesis_literal", literal}}) {
    std::cout << "[tunnel disagreement] rule=" << name << " trials=" << d.trials
              << " exact_blocked=" << d.blocked_exact
              << " open_but_covered=" << d.thesis_open_exact_covered
              << " blocked_but_free=" << d.thesis_blocked_exact_free << " rate=" << d.rate()
              << " (uniform " << d.by_kind[0] << ", rings " << d.by_kind[1] << ", blobs "
              << d.by_kind[2] << ")\n";
  }
  EXPECT_GT(standard.blocked_exact, 300);  // the sample has both answers in numbers
  EXPECT_LT(standard.blocked_exact, 2700);
  EXPECT_LT(standard.rate(), 0.10);
  EXPECT_LT(border.rate(), 0.05);
  // Letting the robot into a covered tunnel is the dangerous error: rare for both.
  EXPECT_LT(standard.thesis_open_exact_covered, 15);
  EXPECT_LT(border.thesis_open_exact_covered, 15);
  EXPECT_LT(standard.rate(), literal.rate());
}

// The "does the robot fit here" query of the fit rule, against brute force on a random cloud
// (seeded), at distances R and 2R and from query points near and far from the points.
TEST(TunnelCheckTest, HasPointWithinMatchesBruteForce) {
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  std::vector<Eigen::Vector3d> points(500);
  for (auto& p : points) p = DrawLastFirst<3>([&](int) { return coordinate(rng); });
  TunnelChecker checker;
  checker.Prepare(points, 0.3);
  int hits = 0;
  for (int q = 0; q < 2000; ++q) {
    const Eigen::Vector3d p = DrawLastFirst<3>([&](int) { return coordinate(rng); });
    for (double distance : {0.3, 0.6}) {
      bool expected = false;
      for (const auto& x : points) expected |= (x - p).norm() < distance;
      ASSERT_EQ(checker.HasPointWithin(p, distance), expected) << p.transpose() << " " << distance;
      hits += expected;
    }
  }
  EXPECT_GT(hits, 100);
  EXPECT_LT(hits, 3900);
}

}  // namespace
}  // namespace oabench::orm
