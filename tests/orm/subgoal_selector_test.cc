#include "algorithms/orm/subgoal_selector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "algorithms/orm/sector_matrix.h"
#include "algorithms/orm/tunnel_check.h"
#include "tests/orm/synthetic_scan.h"

namespace oabench::orm {
namespace {

using testing::Box;
using testing::ScanBoxes;
using testing::WallWithDoorways;
using testing::WallX;

constexpr double kR = 0.3;  // thesis robot radius

bool Inside(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

struct Scene {
  std::vector<Eigen::Vector3d> points;
  SectorMatrix sectors;
  SubgoalSelector selector;
  TargetSelection selection;
  void Run(const std::vector<Box>& boxes, const Eigen::Vector3d& goal) {
    points = ScanBoxes(boxes);
    sectors.Build(points);
    selector.Select(sectors, goal, kR, &selection);
  }
};

TEST(SubgoalSelectorTest, FreeGoalIsChosenFirstWithOneTunnelCheck) {
  Scene s;
  s.Run({WallX(3.0, 2.0, 4.0, -1.0, 1.0)}, Eigen::Vector3d(5, -1, 0));
  EXPECT_EQ(s.selection.kind, TargetKind::kGoal);
  EXPECT_EQ(s.selection.target_R, Eigen::Vector3d(5, -1, 0));
  EXPECT_EQ(s.selection.tunnel_checks, 1);
  EXPECT_EQ(s.selection.candidate_rank, -1);
  // Step 1 is skipped when the goal is reachable: no candidate could win.
  EXPECT_EQ(s.selection.candidates, 0);
  EXPECT_TRUE(s.selector.candidates().empty());
}

// Thesis fig. 3.4 / 3.6: a wall with two doorways and a second wall behind it. The left doorway
// is narrower than the robot (0.45 m < 2R), the right one wide (1.0 m). The goal is behind the
// narrow one, so its tunnel and the candidates in the narrow doorway are tried first and are
// NEGATIVE (fig. 3.6 (c), (d)); the first POSITIVE one is in the wide doorway (fig. 3.6 (e)).
TEST(SubgoalSelectorTest, Thesis_Fig3_4_WallWithTwoDoorwaysChoosesTheDoorwayTheRobotFits) {
  std::vector<Box> boxes =
      WallWithDoorways(2.0, 6.0, 3.0, {{0.775, 1.225, -1.0, 1.0}, {-1.5, -0.5, -1.0, 1.0}});
  boxes.push_back(WallX(3.5, -8.0, 8.0, -4.0, 4.0));
  Scene s;
  const Eigen::Vector3d goal(3.0, 1.0, 0.0);
  s.Run(boxes, goal);
  ASSERT_NE(s.selection.kind, TargetKind::kGoal);
  ASSERT_NE(s.selection.kind, TargetKind::kNoneReachable);
  const Eigen::Vector3d& t = s.selection.target_R;
  // The winner is in the wide doorway (between the walls or in the opening, its y band).
  EXPECT_TRUE(Inside(t, {1.8, -1.5, -1.0}, {3.5, -0.5, 1.0})) << t.transpose();
  // Candidates in the narrow doorway exist and were tried before it, all NEGATIVE.
  int narrow_tried = 0;
  for (int k = 0; k < s.selection.candidate_rank; ++k) {
    if (Inside(s.selector.candidates()[k], {1.8, 0.7, -1.0}, {3.5, 1.3, 1.0})) {
      ++narrow_tried;
      EXPECT_FALSE(s.selector.candidate_reachable(k));
    }
  }
  EXPECT_GT(narrow_tried, 0);
  // The direct tunnel checks of fig. 3.6: through the narrow doorway NEGATIVE, the wide POSITIVE.
  TunnelChecker checker;
  checker.Prepare(s.sectors.points(), kR);
  EXPECT_FALSE(checker.IsReachable(Eigen::Vector3d(2.8, 1.0, 0.0)));
  EXPECT_TRUE(checker.IsReachable(Eigen::Vector3d(2.8, -1.0, 0.0)));
}

// Thesis fig. 3.7: a U-shaped obstacle opening toward the robot, the goal behind it. The goal's
// tunnel is blocked by the bottom of the U (fig. 3.7 (c)); the selected sub goal lies outside
// the U (fig. 3.7 (d)), so the robot does not enter the trap.
const std::vector<Box> kFig3_7U = {
    Box{{3.05, 0.0, 0.0}, {0.05, 1.6, 3.0}},    // bottom of the U, across the goal direction
    Box{{2.25, 1.55, 0.0}, {0.75, 0.05, 3.0}},  // left arm
    Box{{2.25, -1.55, 0.0}, {0.75, 0.05, 3.0}}  // right arm
};

TEST(SubgoalSelectorTest, Thesis_Fig3_7_UShapeGoalBlockedSubgoalOutsideTheU) {
  const std::vector<Box>& u = kFig3_7U;
  Scene s;
  const Eigen::Vector3d goal(6.0, -0.5, 0.0);
  s.Run(u, goal);
  ASSERT_NE(s.selection.kind, TargetKind::kGoal);
  ASSERT_NE(s.selection.kind, TargetKind::kNoneReachable);
  const Eigen::Vector3d& t = s.selection.target_R;
  // Not inside the U's hollow (x in the arms' span, between the arms, below the rim).
  EXPECT_FALSE(Inside(t, {1.5, -1.5, -3.0}, {3.0, 1.5, 3.0})) << t.transpose();
  // The tunnel to the goal is blocked, as in fig. 3.7 (c).
  TunnelChecker checker;
  checker.Prepare(s.sectors.points(), kR);
  EXPECT_FALSE(checker.IsReachable(goal));
  EXPECT_TRUE(checker.IsReachable(t));
  // Every candidate inside the hollow that was tried is NEGATIVE or was never reached.
  for (int k = 0; k < s.selector.tried_count(); ++k) {
    if (Inside(s.selector.candidates()[k], {1.6, -1.4, -2.9}, {2.9, 1.4, 2.9})) {
      EXPECT_FALSE(s.selector.candidate_reachable(k)) << s.selector.candidates()[k].transpose();
    }
  }
}

// The same U with the avoider's edge rules (edge candidates must fit, holes give no edge). The
// literal winner above lies 1 cm from the U's bottom wall, just over its rim: a place the robot
// does not fit (a sensed point 0.25 m < R away). The fit rule skips it for one at the U's open
// top, where the robot fits and its body reaches above the rim, not one deep in the hollow.
TEST(SubgoalSelectorTest, Thesis_Fig3_7_UShapeSubgoalAtTheOpenTopWhereTheRobotFits) {
  Scene literal;
  literal.Run(kFig3_7U, Eigen::Vector3d(6.0, -0.5, 0.0));
  Scene s;
  s.selector.set_fit_edges(true);
  s.selector.set_skip_holes(true);
  s.Run(kFig3_7U, Eigen::Vector3d(6.0, -0.5, 0.0));
  ASSERT_EQ(s.selection.kind, TargetKind::kEdgeCandidate);
  TunnelChecker checker;
  checker.Prepare(s.points, kR);
  EXPECT_TRUE(checker.HasPointWithin(literal.selection.target_R, kR));
  const Eigen::Vector3d& t = s.selection.target_R;
  EXPECT_FALSE(checker.HasPointWithin(t, kR)) << t.transpose();
  EXPECT_TRUE(checker.IsReachable(t));
  constexpr double kRimHeight_m = 3.0;
  EXPECT_GT(t.z() + kR, kRimHeight_m) << t.transpose();
}

// Edge candidates (spec section 2, thesis fig. 3.5 (e)-(f), p3): beside each edge of a wall seen
// against free space there is an edge candidate, and it is reachable; the point straight behind
// the edge point (the literal "direction of m_ij") is not.
TEST(SubgoalSelectorTest, Thesis_Fig3_5_EdgeCandidatesBesideAWallAreReachable) {
  const std::vector<Box> wall = {WallX(2.0, -1.0, 1.0, -1.0, 1.0)};
  const auto points = ScanBoxes(wall);
  SectorMatrix sectors;
  sectors.Build(points);
  SubgoalSelector selector;
  selector.GenerateCandidates(sectors, Eigen::Vector3d(6, 0, 0), kR);
  TunnelChecker checker;
  checker.Prepare(sectors.points(), kR);
  // One reachable edge candidate beyond each of the four edges.
  const std::array<Eigen::Vector3d, 4> beyond_lo = {
      Eigen::Vector3d(1.5, 1.05, -1), {1.5, -2, -1}, {1.5, -1, 1.05}, {1.5, -1, -2}};
  const std::array<Eigen::Vector3d, 4> beyond_hi = {
      Eigen::Vector3d(2.5, 2, 1), {2.5, -1.05, 1}, {2.5, 1, 2}, {2.5, 1, -1.05}};
  for (int e = 0; e < 4; ++e) {
    int found = 0;
    int reachable = 0;
    for (size_t k = 0; k < selector.candidates().size(); ++k) {
      if (selector.candidate_kinds()[k] != TargetKind::kEdgeCandidate) continue;
      if (!Inside(selector.candidates()[k], beyond_lo[e], beyond_hi[e])) continue;
      ++found;
      if (checker.IsReachable(selector.candidates()[k])) ++reachable;
    }
    EXPECT_GT(found, 0) << "edge " << e;
    EXPECT_GT(reachable, 0) << "edge " << e;
  }
  // The left edge's middle sector (the ray at 24 deg hits y = 0.89; the one at 27 deg misses):
  // its point straight behind, one diameter farther, is blocked.
  const auto [i, j] = sectors.SectorOf(Eigen::Vector3d(2.0, 0.89, 0.0));
  ASSERT_FALSE(sectors.occupied(i - 1, j));
  ASSERT_TRUE(sectors.occupied(i, j));
  const Eigen::Vector3d p = sectors.point(i, j);
  EXPECT_FALSE(checker.IsReachable(p * (1 + 2 * kR / p.norm())));
}

TEST(SubgoalSelectorTest, EdgeCandidatesAroundTheRimOfAUShapeAreReachable) {
  const std::vector<Box> u = {Box{{3.05, 0.0, 0.0}, {0.05, 1.6, 1.0}},
                              Box{{2.25, 1.55, 0.0}, {0.75, 0.05, 1.0}},
                              Box{{2.25, -1.55, 0.0}, {0.75, 0.05, 1.0}}};
  const auto points = ScanBoxes(u);
  SectorMatrix sectors;
  sectors.Build(points);
  SubgoalSelector selector;
  selector.GenerateCandidates(sectors, Eigen::Vector3d(6, 0, 0), kR);
  TunnelChecker checker;
  checker.Prepare(sectors.points(), kR);
  // Above the bottom's top edge, below its bottom edge, and outside each arm's front edge.
  const std::array<Eigen::Vector3d, 4> lo = {
      Eigen::Vector3d(2.0, -1.5, 1.05), {2.0, -1.5, -2}, {1.0, 1.65, -1}, {1.0, -3, -1}};
  const std::array<Eigen::Vector3d, 4> hi = {
      Eigen::Vector3d(3.5, 1.5, 2), {3.5, 1.5, -1.05}, {2.0, 3, 1}, {2.0, -1.65, 1}};
  for (int e = 0; e < 4; ++e) {
    int reachable = 0;
    int found = 0;
    for (size_t k = 0; k < selector.candidates().size(); ++k) {
      if (selector.candidate_kinds()[k] != TargetKind::kEdgeCandidate) continue;
      if (!Inside(selector.candidates()[k], lo[e], hi[e])) continue;
      ++found;
      if (checker.IsReachable(selector.candidates()[k])) ++reachable;
    }
    EXPECT_GT(found, 0) << "rim part " << e;
    EXPECT_GT(reachable, 0) << "rim part " << e;
  }
}

TEST(SubgoalSelectorTest, GapCandidateIsTheMidpointOfContiguousSectorsFartherApartThan2R) {
  // A near wall with a free slot... seen against a far wall: the depth jump at the near wall's
  // edge is a gap candidate halfway between the two walls' points.
  const std::vector<Box> boxes = {WallX(1.0, -3.0, 0.0, -3.0, 3.0), WallX(4.0, -8.0, 8.0, -8, 8)};
  const auto points = ScanBoxes(boxes);
  SectorMatrix sectors;
  sectors.Build(points);
  SubgoalSelector selector;
  selector.GenerateCandidates(sectors, Eigen::Vector3d(5, 0, 0), kR);
  int between = 0;
  for (size_t k = 0; k < selector.candidates().size(); ++k) {
    if (selector.candidate_kinds()[k] != TargetKind::kGapCandidate) continue;
    const Eigen::Vector3d& c = selector.candidates()[k];
    // Every gap candidate is a midpoint of two wall points: from x = 1 (two far-apart points of
    // the near wall at grazing angles) to x = 4.1.
    EXPECT_GE(c.x(), 1.0 - 1e-9);
    EXPECT_LE(c.x(), 4.1 + 1e-9);
    // The depth jump at the near wall's edge y = 0: midpoints between the walls.
    if (c.x() > 1.5 && c.x() < 3.5 && std::abs(c.y()) < 1.0 && std::abs(c.z()) < 1.0) ++between;
  }
  EXPECT_GT(between, 0);
  // Merged: no two candidates closer than R.
  const auto c = selector.candidates();
  for (size_t a = 0; a < c.size(); ++a) {
    for (size_t b = a + 1; b < c.size(); ++b) ASSERT_GE((c[a] - c[b]).norm(), kR);
  }
  // Sorted by distance to the goal.
  for (size_t a = 1; a < c.size(); ++a) {
    ASSERT_LE((c[a - 1] - Eigen::Vector3d(5, 0, 0)).norm(),
              (c[a] - Eigen::Vector3d(5, 0, 0)).norm() + 1e-6);
  }
}

TEST(SubgoalSelectorTest, NoReachableTargetIsReportedAndFallsBackToTheGoal) {
  // A closed box 0.5 m from the robot on every side with a slot 0.3 m wide in the front wall:
  // there are candidates at the slot, but the robot fits through nothing and there is no room
  // for a sub goal inside.
  std::vector<Box> room = WallWithDoorways(0.5, 0.6, 0.6, {{-0.15, 0.15, -0.4, 0.4}});
  room.push_back(Box{{-0.55, 0, 0}, {0.05, 0.6, 0.6}});
  room.push_back(Box{{0, 0.55, 0}, {0.6, 0.05, 0.6}});
  room.push_back(Box{{0, -0.55, 0}, {0.6, 0.05, 0.6}});
  room.push_back(Box{{0, 0, 0.55}, {0.6, 0.6, 0.05}});
  room.push_back(Box{{0, 0, -0.55}, {0.6, 0.6, 0.05}});
  Scene s;
  const Eigen::Vector3d goal(5, 0, 0);
  s.Run(room, goal);
  EXPECT_EQ(s.selection.kind, TargetKind::kNoneReachable);
  EXPECT_EQ(s.selection.target_R, goal);
  EXPECT_GT(s.selection.candidates, 0);
  // Every merged candidate was tried: the goal's check plus one per candidate where the robot
  // fits (the others cost no tunnel check: the fit rule).
  EXPECT_GT(s.selector.tried_count(), 0);
  EXPECT_EQ(s.selector.tried_count(), static_cast<int>(s.selector.candidates().size()));
  EXPECT_EQ(s.selection.tunnel_checks, s.selector.tried_count() + 1 - s.selection.unfit_candidates);
  EXPECT_LE(s.selector.tried_count(), s.selection.candidates);
  for (int k = 0; k < s.selector.tried_count(); ++k)
    EXPECT_FALSE(s.selector.candidate_reachable(k));
  EXPECT_EQ(s.selection.candidate_rank, -1);
}

TEST(SubgoalSelectorTest, LazyMergeInSelectTriesTheSameOrderAsTheFullMerge) {
  std::vector<Box> room = WallWithDoorways(0.5, 0.6, 0.6, {{-0.15, 0.15, -0.4, 0.4}});
  room.push_back(Box{{-0.55, 0, 0}, {0.05, 0.6, 0.6}});
  room.push_back(Box{{0, 0.55, 0}, {0.6, 0.05, 0.6}});
  room.push_back(Box{{0, -0.55, 0}, {0.6, 0.05, 0.6}});
  Scene s;
  s.Run(room, Eigen::Vector3d(5, 0, 0));
  const std::vector<Eigen::Vector3d> tried(s.selector.candidates().begin(),
                                           s.selector.candidates().end());
  SubgoalSelector full;
  full.GenerateCandidates(s.sectors, Eigen::Vector3d(5, 0, 0), kR);
  ASSERT_GE(full.candidates().size(), tried.size());
  ASSERT_FALSE(tried.empty());
  for (size_t k = 0; k < tried.size(); ++k) EXPECT_EQ(full.candidates()[k], tried[k]);
  EXPECT_EQ(full.raw_candidate_count(), s.selection.candidates);
}

TEST(SubgoalSelectorTest, RepeatedSelectIsDeterministic) {
  const std::vector<Box> u = {Box{{3.05, 0.0, 0.0}, {0.05, 1.6, 3.0}},
                              Box{{2.25, 1.55, 0.0}, {0.75, 0.05, 3.0}},
                              Box{{2.25, -1.55, 0.0}, {0.75, 0.05, 3.0}}};
  Scene a;
  a.Run(u, Eigen::Vector3d(6, -0.5, 0));
  const TargetSelection first = a.selection;
  a.selector.Select(a.sectors, Eigen::Vector3d(6, -0.5, 0), kR, &a.selection);
  EXPECT_EQ(a.selection.target_R, first.target_R);
  EXPECT_EQ(a.selection.kind, first.kind);
  EXPECT_EQ(a.selection.candidates, first.candidates);
  EXPECT_EQ(a.selection.tunnel_checks, first.tunnel_checks);
}

// Target persistence (README-selector.md): a wall whose top and bottom edges are equally far
// from the goal. The thesis' rule picks one of them; given the other as the previous target, the
// selector keeps it (equally far, within any margin); given a previous target farther than the
// new winner by more than the margin, it takes the new winner.
TEST(SubgoalSelectorTest, PersistenceKeepsAReachablePreviousTargetWithinTheMargin) {
  const std::vector<Box> wall = {WallX(2.0, -3.0, 3.0, -0.6, 0.6)};
  const Eigen::Vector3d goal(5, 0, 0);
  Scene s;
  s.Run(wall, goal);
  ASSERT_EQ(s.selection.kind, TargetKind::kEdgeCandidate);
  const Eigen::Vector3d winner = s.selection.target_R;
  ASSERT_GT(std::abs(winner.z()), 0.6) << "an edge above or below the wall";
  EXPECT_FALSE(s.selection.kept_previous);

  PreviousTarget previous;
  previous.target_R = Eigen::Vector3d(winner.x(), winner.y(), -winner.z());  // the other edge
  previous.margin_m = 0.05;
  ASSERT_LE((previous.target_R - goal).norm(), (winner - goal).norm() + 0.05);
  s.selector.Select(s.sectors, goal, kR, &s.selection, &previous);
  EXPECT_TRUE(s.selection.kept_previous);
  EXPECT_EQ(s.selection.target_R, previous.target_R);
  EXPECT_EQ(s.selection.candidate_rank, -1);

  // Farther from the goal than the winner by more than the margin: re-selected.
  previous.target_R = Eigen::Vector3d(winner.x() - 1.0, winner.y(), -winner.z());
  ASSERT_GT((previous.target_R - goal).norm(), (winner - goal).norm() + previous.margin_m);
  s.selector.Select(s.sectors, goal, kR, &s.selection, &previous);
  EXPECT_FALSE(s.selection.kept_previous);
  EXPECT_EQ(s.selection.target_R, winner);
}

TEST(SubgoalSelectorTest, PersistenceDropsABlockedPreviousTargetAndNeverOverridesAFreeGoal) {
  const std::vector<Box> wall = {WallX(2.0, -3.0, 3.0, -0.6, 0.6)};
  const Eigen::Vector3d goal(5, 0, 0);
  Scene s;
  s.Run(wall, goal);
  const Eigen::Vector3d winner = s.selection.target_R;
  // Straight behind the wall: nearer the goal than any candidate, but its tunnel is NEGATIVE.
  PreviousTarget previous;
  previous.target_R = Eigen::Vector3d(3.0, 0.0, 0.0);
  s.selector.Select(s.sectors, goal, kR, &s.selection, &previous);
  EXPECT_FALSE(s.selection.kept_previous);
  EXPECT_EQ(s.selection.target_R, winner);
  // A free goal comes first, whatever the previous target.
  Scene open;
  open.Run({WallX(2.0, 2.0, 3.0, -0.6, 0.6)}, goal);
  ASSERT_EQ(open.selection.kind, TargetKind::kGoal);
  previous.target_R = Eigen::Vector3d(1.0, 1.0, 0.0);
  open.selector.Select(open.sectors, goal, kR, &open.selection, &previous);
  EXPECT_EQ(open.selection.kind, TargetKind::kGoal);
  EXPECT_FALSE(open.selection.kept_previous);
}

bool AnyPointCloserThan(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& p,
                        double distance_m) {
  for (const auto& q : points) {
    if ((q - p).norm() < distance_m) return true;
  }
  return false;
}

// "A sub goal only where the robot fits" (thesis ch. 1): scenes/examples/u_trap.yaml seen from
// its start (robot frame: the robot 1.5 m above the floor), a U closed by a floor and a ceiling.
// Gap candidates form where contiguous sectors meet the floor and the U's walls at grazing
// angles, in the U's corners and on the floor itself, closer than R to a sensed point: the
// robot's centre can never be there, although no cluster surrounds their tunnel's axis. With
// the fit rule (default) no reachable gap candidate has a sensed point within R (brute force)
// and some tried ones were skipped; without it the literal rule picks one the robot does not fit
// at.
TEST(SubgoalSelectorTest, FitRuleSkipsGapCandidatesCloserThanRToASensedPoint) {
  const std::vector<Box> u = {
      Box{{5.0, 0.0, 0.5}, {0.1, 2.0, 2.0}}, Box{{3.75, 1.9, 0.5}, {1.25, 0.1, 2.0}},
      Box{{3.75, -1.9, 0.5}, {1.25, 0.1, 2.0}}, Box{{5.0, 0.0, -1.55}, {7.0, 6.0, 0.05}},
      Box{{5.0, 0.0, 2.55}, {7.0, 6.0, 0.05}}};
  const Eigen::Vector3d goal(8, 0, 0);
  Scene fit;
  fit.Run(u, goal);
  ASSERT_TRUE(fit.selector.require_fit());
  ASSERT_NE(fit.selection.kind, TargetKind::kGoal);
  if (fit.selection.kind == TargetKind::kGapCandidate) {
    EXPECT_FALSE(AnyPointCloserThan(fit.points, fit.selection.target_R, kR));
  }
  for (int k = 0; k < fit.selector.tried_count(); ++k) {
    if (fit.selector.candidate_reachable(k) &&
        fit.selector.candidate_kinds()[k] == TargetKind::kGapCandidate) {
      EXPECT_FALSE(AnyPointCloserThan(fit.points, fit.selector.candidates()[k], kR)) << k;
    }
  }
  EXPECT_GT(fit.selection.unfit_candidates, 0);

  Scene literal;
  literal.selector.set_require_fit(false);
  literal.Run(u, goal);
  EXPECT_EQ(literal.selection.unfit_candidates, 0);
  ASSERT_EQ(literal.selection.kind, TargetKind::kGapCandidate);
  EXPECT_TRUE(AnyPointCloserThan(literal.points, literal.selection.target_R, kR))
      << literal.selection.target_R.transpose();
}

}  // namespace
}  // namespace oabench::orm
