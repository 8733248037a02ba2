// The rules this implementation adds where the thesis is silent or where its literal reading
// fails in closed loop (docs/orm3d-method.md sections 3 and 4; algorithms/orm/README.md, "Choices
// at every ambiguity"): which points constrain, which decide SD, level subspaces, case 5's sign
// and centring. Each test states what the rule promises on one decision, and most show what the
// thesis' literal reading does instead.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

#include "algorithms/orm/direction_solver.h"
#include "algorithms/orm/orm_avoider.h"
#include "algorithms/orm/sector_matrix.h"
#include "algorithms/orm/subgoal_selector.h"
#include "tests/orm/synthetic_scan.h"

namespace oabench::orm {
namespace {

using testing::Box;
using testing::GridRayDirection;
using testing::ScanBoxes;

constexpr double kRadius = 0.3;
constexpr double kDs = 0.6;

// The direction stage as the avoider configures it by default.
DirectionSolver::Options AvoiderDefaults() {
  return OrmAvoider(OrmAvoider::Parameters{}).solver_options();
}

DirectionSolution Solve(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& target,
                        const DirectionSolver::Options& options,
                        const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ()) {
  DirectionSolver solver(options);
  DirectionSolution s;
  solver.Solve(points, target, kRadius, kDs, &s, {}, up);
  return s;
}

// A closed room 8 x 6 x 3 m (walls 0.1 m thick) around a robot at its middle, 1.5 m above the floor.
std::vector<Box> Room() {
  return {Box{{0, 0, -1.55}, {4.1, 3.1, 0.05}}, Box{{0, 0, 1.55}, {4.1, 3.1, 0.05}},
          Box{{4.05, 0, 0}, {0.05, 3.1, 1.6}},  Box{{-4.05, 0, 0}, {0.05, 3.1, 1.6}},
          Box{{0, 3.05, 0}, {4.1, 0.05, 1.6}},  Box{{0, -3.05, 0}, {4.1, 0.05, 1.6}}};
}

// A 3 deg scan of a tube of radius 0.5 m along e_x (x in [-3, 4] m) from a robot displaced by
// offset_y from its axis.
std::vector<Eigen::Vector3d> ScanTube(double offset_y) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 120; ++i) {
    for (int j = 1; j < 60; ++j) {
      const Eigen::Vector3d d = GridRayDirection(i, j, 120, 61);
      const double a = d.y() * d.y() + d.z() * d.z();
      const double b = 2 * offset_y * d.y();
      const double c = offset_y * offset_y - 0.25;
      const double t = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
      const Eigen::Vector3d p = t * d;
      if (p.x() >= -3.0 && p.x() <= 4.0) points.push_back(p);
    }
  }
  return points;
}

// Docs section 4, "Which points constrain the motion": in a closed room every direction meets a
// wall, and with the goal in plain view the wall behind the goal still puts u_t in a cone. Only
// the points no farther than the target plus R constrain: then the goal in plain view is case 1,
// straight to it; the thesis' literal every-point rule makes it case 5.
TEST(OrmChoices, ClosedRoomWithTheGoalInPlainViewIsCase1) {
  const std::vector<Eigen::Vector3d> points = ScanBoxes(Room());
  const Eigen::Vector3d goal(2.5, 0.5, 0.2);
  const DirectionSolution ours = Solve(points, goal, AvoiderDefaults());
  EXPECT_EQ(ours.case_number, 1);
  EXPECT_TRUE(ours.direction_R.isApprox(goal.normalized(), 1e-12));
  EXPECT_GT(ours.beyond_target_points, 0);
  DirectionSolver::Options literal = AvoiderDefaults();
  literal.only_points_nearer_than_target = false;
  const DirectionSolution thesis = Solve(points, goal, literal);
  EXPECT_NE(thesis.case_number, 1) << "the far wall's cone holds u_t";
  EXPECT_EQ(thesis.beyond_target_points, 0);
}

// Eq. 3.19's "the robot navigates among close obstacles": SD decided by the points inside the
// security zone only. In the same room with a goal hidden behind a pillar (so that u_t is in
// some set), there is no point within R + Ds: SD is not empty and every u_dom is referenced to
// the target. Decided by every point, SD is empty (the walls, floor and ceiling cover it).
TEST(OrmChoices, FarWallsLeaveFreeDirectionsForTheTarget) {
  std::vector<Box> boxes = Room();
  boxes.push_back(Box{{2.0, 0, 0}, {0.15, 0.15, 1.6}});  // a pillar between robot and goal
  const std::vector<Eigen::Vector3d> points = ScanBoxes(boxes);
  const Eigen::Vector3d goal(3.5, 0, 0);
  DirectionSolver::Options options = AvoiderDefaults();
  options.only_points_nearer_than_target = false;  // the walls all count as constraints
  const DirectionSolution close_only = Solve(points, goal, options);
  EXPECT_NE(close_only.case_number, 1);
  EXPECT_EQ(close_only.close_points, 0);
  EXPECT_TRUE(close_only.free_directions_exist);
  options.free_directions_from_close_points = false;
  EXPECT_FALSE(Solve(points, goal, options).free_directions_exist);
}

// Docs section 3, "Level subspaces": the split from the target and the world's vertical does
// not turn with the robot. The same world, seen with two headings 60 deg apart, puts every
// point in the same subspace; the thesis' plane A (the robot's x-z plane) moves points across.
TEST(OrmChoices, LevelSubspacesDoNotTurnWithTheRobot) {
  const Eigen::Vector3d target_W = Eigen::Vector3d(1, 1, 0.2).normalized();
  int moved_level = 0;
  int moved_thesis = 0;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d p_W = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    Subspace level[2];
    Subspace thesis[2];
    for (int h = 0; h < 2; ++h) {
      // Heading 0 or 60 deg left; R_WR rotates about the vertical.
      const Eigen::Matrix3d R_WR = Eigen::AngleAxisd(h * std::numbers::pi / 3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Vector3d u_t = R_WR.transpose() * target_W;
      const Eigen::Vector3d p_R = R_WR.transpose() * p_W;
      level[h] = SubspacePlanes::FromTargetAndVertical(u_t, Eigen::Vector3d::UnitZ()).Classify(p_R);
      thesis[h] = SubspacePlanes::FromTarget(u_t).Classify(p_R);
    }
    moved_level += level[0] != level[1];
    moved_thesis += thesis[0] != thesis[1];
  }
  EXPECT_EQ(moved_level, 0);
  EXPECT_GT(moved_thesis, 100);
}

// Case 5's sign (docs section 4): the three situations. A centred robot in a tube and a
// robot at a doorway go forward; a sphere straight ahead inside Ds sends the robot away from it.
// The rule of the sum of the four u_dom (the 2D ORM's bisector) reverses in the centred tube,
// where the least-depth u_dom are radial and their sum's sign along the axis is noise.
TEST(OrmChoices, Case5GoesForwardInATube) {
  const std::vector<Eigen::Vector3d> points = ScanTube(0.0);
  const Eigen::Vector3d goal(6, 0, 0);
  const DirectionSolution ours = Solve(points, goal, AvoiderDefaults());
  ASSERT_EQ(ours.case_number, 5);
  EXPECT_GT(ours.direction_R.x(), 0.99);
  DirectionSolver::Options sum = AvoiderDefaults();
  sum.case5_sign = Case5Sign::kSubspaceSum;
  EXPECT_LT(Solve(points, goal, sum).direction_R.x(), 0.0) << "the sum rule reverses here";
}

TEST(OrmChoices, Case5GoesForwardThroughADoorway) {
  // A 1 m x 1 m doorway 0.6 m ahead, its centre on the line to the goal.
  const std::vector<Eigen::Vector3d> points =
      ScanBoxes(testing::WallWithDoorways(0.6, 3.0, 2.0, {{-0.5, 0.5, -0.5, 0.5}}));
  const DirectionSolution s = Solve(points, Eigen::Vector3d(4, 0, 0), AvoiderDefaults());
  ASSERT_EQ(s.case_number, 5);
  EXPECT_GT(s.direction_R.x(), 0.95);
}

TEST(OrmChoices, Case5BacksAwayFromASphereStraightAheadInsideDs) {
  // A sphere of radius 0.4 m centred 0.9 m ahead: 0.2 m from the robot's surface. Its points
  // as a 3 deg scanner sees them.
  std::vector<Eigen::Vector3d> points;
  const Eigen::Vector3d centre(0.9, 0, 0);
  for (int i = 0; i < 120; ++i) {
    for (int j = 1; j < 60; ++j) {
      const Eigen::Vector3d d = GridRayDirection(i, j, 120, 61);
      const double b = d.dot(centre);
      const double disc = b * b - (centre.squaredNorm() - 0.16);
      if (disc >= 0) points.push_back((b - std::sqrt(disc)) * d);
    }
  }
  const Eigen::Vector3d goal(4, 0, 0);  // straight behind the sphere
  const DirectionSolution ours = Solve(points, goal, AvoiderDefaults());
  ASSERT_EQ(ours.case_number, 5);
  EXPECT_TRUE(ours.case5_reversed);
  EXPECT_LT(ours.direction_R.dot(centre.normalized()), 0.0) << "away from the sphere";
  DirectionSolver::Options toward = AvoiderDefaults();
  toward.case5_sign = Case5Sign::kTarget;
  EXPECT_GT(Solve(points, goal, toward).direction_R.x(), 0.0)
      << "the target's side drives into the sphere";
}

// Case 5's centring (docs section 4): a robot 0.1 m left of a tube's axis. The line of eq. 3.30
// is nearly the axis; the centring term turns it back toward the axis (to the right, -y), more
// than the line alone does.
TEST(OrmChoices, Case5CentringSteersBackToATubesAxis) {
  const std::vector<Eigen::Vector3d> points = ScanTube(0.1);
  const Eigen::Vector3d goal(6, -0.1, 0);
  const DirectionSolution centred = Solve(points, goal, AvoiderDefaults());
  DirectionSolver::Options plain = AvoiderDefaults();
  plain.case5_centring = 0.0;
  const DirectionSolution line = Solve(points, goal, plain);
  ASSERT_EQ(centred.case_number, 5);
  ASSERT_EQ(line.case_number, 5);
  EXPECT_GT(centred.direction_R.x(), 0.0);
  EXPECT_LT(centred.direction_R.y(), line.direction_R.y() - 0.05);
  EXPECT_LT(centred.direction_R.y(), 0.0);
}

// Edge candidates at holes (README-selector.md): a wall 2 m ahead with one return dropped. The
// literal rule sees an edge against free space at the hole and places candidates a diameter
// beside it, on the wall's plane; skipping holes leaves only the wall's true edges, those of
// the complete scan.
TEST(OrmChoices, ADroppedReturnIsNoEdge) {
  std::vector<Eigen::Vector3d> points = ScanBoxes({testing::WallX(2.0, -3, 3, -3, 3)});
  auto edges = [](const std::vector<Eigen::Vector3d>& scan, bool skip_holes) {
    SectorMatrix sectors;
    sectors.Build(scan);
    SubgoalSelector selector;
    selector.set_skip_holes(skip_holes);
    selector.GenerateCandidates(sectors, Eigen::Vector3d(6, 0, 0), kRadius);
    int count = 0;
    for (TargetKind kind : selector.candidate_kinds()) count += kind == TargetKind::kEdgeCandidate;
    return count;
  };
  const int true_edges = edges(points, false);
  EXPECT_EQ(edges(points, true), true_edges);
  // Drop the return nearest straight ahead.
  size_t ahead = 0;
  for (size_t k = 0; k < points.size(); ++k) {
    if (points[k].normalized().x() > points[ahead].normalized().x()) ahead = k;
  }
  points.erase(points.begin() + static_cast<std::ptrdiff_t>(ahead));
  EXPECT_GT(edges(points, false), true_edges);
  EXPECT_EQ(edges(points, true), true_edges);
}

// The fit rule for edge candidates (README-selector.md): an edge candidate a diameter beside a
// box's edge that lands next to a second box is no target. Two boxes side by side 0.35 m apart:
// the edge of the first, seen against the gap, places a candidate 0.6 m across, inside the
// second box's reach.
TEST(OrmChoices, AnEdgeCandidateBesideASecondObstacleIsSkippedWhenEdgesMustFit) {
  const std::vector<Box> boxes = {Box{{2.0, 0.6, 0}, {0.2, 0.5, 0.5}},
                                  Box{{2.0, -0.25, 0}, {0.2, 0.2, 0.5}}};
  SectorMatrix sectors;
  sectors.Build(ScanBoxes(boxes));
  auto unfit = [&](bool fit_edges) {
    SubgoalSelector selector;
    selector.set_fit_edges(fit_edges);
    TargetSelection selection;
    selector.Select(sectors, Eigen::Vector3d(6, 0, 0), kRadius, &selection);
    return selection.unfit_candidates;
  };
  EXPECT_GT(unfit(true), unfit(false));
}

}  // namespace
}  // namespace oabench::orm
