// The `orm` avoider: registry entry, parameters, the stages wired in order, the debug record,
// and a property test over 100,000 seeded random inputs (degenerate ones included).

#include "algorithms/orm/orm_avoider.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "algorithms/input_error.h"
#include "algorithms/registry.h"
#include "tests/instrumented_build.h"
#include "tests/orm/random_scenes.h"
#include "tests/orm/synthetic_scan.h"

namespace oabench {
namespace {

double DebugValue(const AvoiderOutput& output, const std::string& name) {
  for (const DebugField& field : output.debug) {
    if (name == field.name) return field.value;
  }
  ADD_FAILURE() << "no debug field " << name;
  return std::numeric_limits<double>::quiet_NaN();
}

TEST(OrmAvoider, IsRegisteredWithItsParameters) {
  std::unique_ptr<Avoider> avoider = CreateAvoider("orm", {{"security_distance", "0.5"}});
  EXPECT_EQ(avoider->name(), "orm");
  EXPECT_THROW(CreateAvoider("orm", {{"security_distance", "0"}}), InputError);
  EXPECT_THROW(CreateAvoider("orm", {{"sector_size_deg", "45"}}), InputError);
  EXPECT_THROW(CreateAvoider("orm", {{"no_such_key", "1"}}), InputError);
  std::set<std::string> names;
  for (const ParameterSpec& spec : DefaultParameterSpecs<OrmAvoider>()) names.insert(spec.name);
  EXPECT_EQ(names, (std::set<std::string>{
                       "sector_size_deg", "security_distance", "keep_subgoal",
                       "subgoal_margin_radii", "subgoal_fit", "subgoal_fit_edges",
                       "edge_skips_holes", "all_points_constrain",
                       "free_directions_from_close_points", "level_subspaces",
                       "case5_toward_target", "case5_blocked_turns", "case5_centring"}));
}

TEST(OrmAvoider, FreeSpaceHeadsForTheGoalAndFillsTheDebugRecord) {
  OrmAvoider avoider;
  avoider.Reset();
  AvoiderInput input;
  input.goal_R = Eigen::Vector3d(4, 1, 0.5);
  AvoiderOutput output;
  avoider.Step(input, &output);
  EXPECT_TRUE(output.direction_R.isApprox(input.goal_R.normalized()));
  EXPECT_EQ(output.status, AvoiderStatus::kOk);
  EXPECT_EQ(DebugValue(output, "case"), 1.0);
  EXPECT_EQ(DebugValue(output, "free_directions"), 1.0);
  EXPECT_EQ(DebugValue(output, "target_x"), 4.0);
  for (const char* name :
       {"target_kind", "target_y", "target_z", "candidates", "tunnel_checks", "u_dom_TL_x",
        "u_dom_TR_y", "u_dom_DL_z", "u_dom_DR_x", "skipped_points", "empty_boundaries"}) {
    EXPECT_TRUE(std::isfinite(DebugValue(output, name))) << name;
  }
}

TEST(OrmAvoider, WallAheadIsAvoidedAndTheDirectionMatchesTheSolverOnTheSectorPoints) {
  // A wall 1.5 m ahead across the whole view, with the goal behind it.
  std::vector<Eigen::Vector3d> points;
  for (double y = -3; y <= 3; y += 0.05) {
    for (double z = -0.2; z <= 0.2; z += 0.05) points.emplace_back(1.5, y, z);
  }
  OrmAvoider avoider;
  AvoiderInput input;
  input.points_R = points;
  input.goal_R = Eigen::Vector3d(5, 0, 0);
  AvoiderOutput output;
  avoider.Step(input, &output);
  // The stages are wired in order: the direction is the solver's on the selected target.
  orm::DirectionSolver solver;
  orm::DirectionSolution direct;
  solver.Solve(avoider.sectors().points(), avoider.selection().target_R, input.robot.radius_m, 0.6,
               &direct);
  EXPECT_TRUE(output.direction_R.isApprox(direct.direction_R, 1e-12));
  EXPECT_EQ(DebugValue(output, "case"), double(direct.case_number));
  // The wall is thin in z: the target is not straight through it, and the robot is not sent
  // into the wall (angle from the wall's normal direction).
  EXPECT_GT(std::acos(output.direction_R.x()), 10.0 * std::numbers::pi / 180.0);
}

// Target persistence is the avoider's only memory: the previous sub goal, in the world frame.
// A wall whose top and bottom edges are equally far from the goal; the second step, after the
// robot moved 5 cm up and forward, keeps the first step's edge. Reset() forgets it: the
// same second step then equals a fresh avoider's.
TEST(OrmAvoider, KeepsThePreviousSubGoalInTheWorldFrameAndResetForgetsIt) {
  const Eigen::Vector3d goal_W(5, 0, 0);
  const orm::testing::Box wall_W = orm::testing::WallX(2.0, -3.0, 3.0, -0.6, 0.6);
  auto input_at = [&](const Eigen::Vector3d& position_W, std::vector<Eigen::Vector3d>* points) {
    // R_WR = identity: the robot frame is the world frame moved to the robot's position.
    orm::testing::Box wall_R = wall_W;
    wall_R.center_R -= position_W;
    *points = orm::testing::ScanBoxes({wall_R});
    AvoiderInput input;
    input.points_R = *points;
    input.position_W = position_W;
    input.goal_R = goal_W - position_W;
    return input;
  };
  std::vector<Eigen::Vector3d> points_a, points_b;
  const AvoiderInput a = input_at(Eigen::Vector3d(0, 0, 0), &points_a);
  const AvoiderInput b = input_at(Eigen::Vector3d(0.05, 0, 0.05), &points_b);
  OrmAvoider used;
  AvoiderOutput first, kept;
  used.Step(a, &first);
  ASSERT_EQ(used.selection().kind, orm::TargetKind::kEdgeCandidate);
  const Eigen::Vector3d target_W = a.position_W + used.selection().target_R;
  used.Step(b, &kept);
  EXPECT_EQ(DebugValue(kept, "kept_previous"), 1.0);
  EXPECT_TRUE((b.position_W + used.selection().target_R).isApprox(target_W, 1e-12));

  used.Reset();
  AvoiderOutput after_reset, fresh_output;
  used.Step(b, &after_reset);
  OrmAvoider fresh;
  fresh.Step(b, &fresh_output);
  EXPECT_EQ(DebugValue(after_reset, "kept_previous"), 0.0);
  EXPECT_EQ(after_reset.direction_R, fresh_output.direction_R);
  EXPECT_EQ(used.selection().target_R, fresh.selection().target_R);

  // With keep_subgoal = 0 the avoider is memoryless (the thesis' literal re-selection).
  OrmAvoider::Parameters literal;
  literal.keep_subgoal = 0.0;
  OrmAvoider memoryless(literal);
  AvoiderOutput ignored, second;
  memoryless.Step(a, &ignored);
  memoryless.Step(b, &second);
  EXPECT_EQ(DebugValue(second, "kept_previous"), 0.0);
  EXPECT_EQ(second.direction_R, fresh_output.direction_R);
}

TEST(OrmAvoider, EnclosedRobotReportsNoReachableTarget) {
  // A closed sphere of points 1 m around the robot: nothing is reachable.
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 120; ++i) {
    for (int j = 0; j <= 60; ++j) {
      const double theta = i * std::numbers::pi / 60;
      const double psi = std::numbers::pi / 2 - j * std::numbers::pi / 60;
      points.emplace_back(std::cos(psi) * std::cos(theta), std::cos(psi) * std::sin(theta),
                          std::sin(psi));
    }
  }
  OrmAvoider avoider;
  AvoiderInput input;
  input.points_R = points;
  input.goal_R = Eigen::Vector3d(5, 0, 0);
  AvoiderOutput output;
  avoider.Step(input, &output);
  EXPECT_EQ(output.status, AvoiderStatus::kNoReachableTarget);
  EXPECT_EQ(DebugValue(output, "target_kind"),
            double(static_cast<int>(orm::TargetKind::kNoneReachable)));
  EXPECT_TRUE(output.direction_R.allFinite());
}

// Property: for 100,000 seeded random inputs, degenerate ones included (no points, NaN and Inf
// points, points inside the robot, goals straight above, beside, at the centre or exactly
// toward a point), Step() never throws and returns a finite unit direction (Avoider::Step
// checks the contract and throws std::logic_error otherwise). The sanitized build runs the
// first 10,000 of the same sequence (tests/instrumented_build.h).
TEST(OrmAvoider, PropertyFiniteUnitDirectionOnHundredThousandRandomInputs) {
  constexpr int kInputs = testing::InputCountForThisBuild(100000);
  std::mt19937_64 rng(314159);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  OrmAvoider avoider;
  AvoiderOutput output;
  std::vector<Eigen::Vector3d> points;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  int cases[6] = {0, 0, 0, 0, 0, 0};
  for (int k = 0; k < kInputs; ++k) {
    points.clear();
    const double kind = unit(rng);
    AvoiderInput input;
    if (kind < 0.05) {
      // no points at all
    } else {
      const orm::testing::RandomScene scene =
          orm::testing::MakeRandomScene(rng, 3, 6, kind < 0.2 ? 0.01 : 0.35);
      points = scene.points_R;
      input.goal_R = scene.target_R;
    }
    const double dirt = unit(rng);
    if (dirt < 0.1) points.emplace_back(nan, 1, 0);
    if (dirt < 0.05) points.emplace_back(0, -inf, inf);
    if (dirt > 0.97) points.emplace_back(0, 0, 0);
    if (dirt > 0.95 && dirt <= 0.97) points.emplace_back(1e12, -3e11, 2e10);
    const double goal = unit(rng);
    if (goal < 0.03)
      input.goal_R = Eigen::Vector3d(0, 0, 4);
    else if (goal < 0.06)
      input.goal_R = Eigen::Vector3d(0, -3, 0);
    else if (goal < 0.08)
      input.goal_R = Eigen::Vector3d::Zero();
    else if (goal < 0.11 && !points.empty() && points.front().allFinite()) {
      input.goal_R = 3.0 * points.front();  // exactly behind a point
    }
    input.points_R = points;
    ASSERT_NO_THROW(avoider.Step(input, &output)) << "input " << k;
    ASSERT_TRUE(output.direction_R.allFinite()) << "input " << k;
    ASSERT_NEAR(output.direction_R.norm(), 1.0, 1e-9) << "input " << k;
    ++cases[static_cast<int>(DebugValue(output, "case"))];
  }
  // The inputs reach every case, each in more than 0.1% of them.
  for (int c = 1; c <= 5; ++c) EXPECT_GT(cases[c], kInputs / 1000) << "case " << c;
}

}  // namespace
}  // namespace oabench
