#include "experiments/episode_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "algorithms/straight/straight_avoider.h"
#include "closed_loop_scenes.h"

namespace oabench {
namespace {

using testing::Box;

// Start at (0, 0, 1.5) heading +x, goal 5 m ahead, in an open 14 x 12 x 4 m box of space.
Scene OpenScene() {
  Scene scene;
  scene.name = "open";
  scene.start_position_W = {0, 0, 1.5};
  scene.start_heading_W = {1, 0, 0};
  scene.goal_position_W = {5, 0, 1.5};
  scene.goal_tolerance_m = 0.3;
  scene.bounds_W = Eigen::AlignedBox3d(Eigen::Vector3d(-2, -6, 0), Eigen::Vector3d(12, 6, 4));
  scene.time_limit_s = 60;
  return scene;
}

TEST(Episode, StraightReachesTheGoalInFreeSpace) {
  SimulatedWorld world(OpenScene());
  StraightAvoider straight({});
  const EpisodeTrace trace = RunEpisode(world, straight, {});
  EXPECT_EQ(trace.outcome, EpisodeOutcome::kSuccess);
  // 5 m less the 0.3 m tolerance, along a straight line at v_max = 0.3 m/s.
  EXPECT_NEAR(trace.path_length_m, 4.7, 0.08);
  EXPECT_NEAR(trace.end_time_s, 4.7 / 0.3, 0.3);
  EXPECT_TRUE(std::isinf(trace.min_clearance_m));
  EXPECT_LE((trace.end_position_W - world.scene().goal_position_W).norm(), 0.3);
}

TEST(Episode, StraightCollidesWithAWall) {
  Scene scene = OpenScene();
  scene.obstacles.push_back(Box({2.5, 0, 1.5}, {0.2, 4, 3}));
  SimulatedWorld world(scene);
  StraightAvoider straight({});
  EpisodeOptions options;
  options.slow_down = false;
  const EpisodeTrace trace = RunEpisode(world, straight, options);
  EXPECT_EQ(trace.outcome, EpisodeOutcome::kCollision);
  // The robot's surface meets the wall's face at x = 2.4 when its centre is at 2.1.
  EXPECT_NEAR(trace.end_position_W.x(), 2.1, 0.08);
  EXPECT_LE(trace.min_clearance_m, 0.0);
}

// The thesis' law (section 3.4) scales v by clearance / Ds: head-on, the robot approaches the
// wall geometrically (by 1 - v_max T / Ds = 0.875 per step) and never touches it.
TEST(Episode, Thesis_Section3_4_SlowDownStopsStraightShortOfAWall) {
  Scene scene = OpenScene();
  scene.obstacles.push_back(Box({2.5, 0, 1.5}, {0.2, 4, 3}));
  scene.time_limit_s = 30;
  SimulatedWorld world(scene);
  StraightAvoider straight({});
  const EpisodeTrace trace = RunEpisode(world, straight, {});
  EXPECT_EQ(trace.outcome, EpisodeOutcome::kTimeout);
  EXPECT_GT(trace.min_clearance_m, 0.0);
  EXPECT_LT(trace.min_clearance_m, 0.01);
  EXPECT_LT(trace.end_position_W.x(), 2.1);
}

TEST(Episode, TimesOutWhenTheGoalIsSealedOff) {
  Scene scene = OpenScene();
  // A closed shell of six boxes around the goal.
  const Eigen::Vector3d g = scene.goal_position_W;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double side : {-1.0, 1.0}) {
      Eigen::Vector3d center = g;
      center[axis] += side * 0.8;
      Eigen::Vector3d size(1.7, 1.7, 1.7);
      size[axis] = 0.1;
      scene.obstacles.push_back(Box(center, size));
    }
  }
  scene.time_limit_s = 20;
  SimulatedWorld world(scene);
  // A careful avoider that never moves: it asks for zero speed.
  class Stay final : public Avoider {
   public:
    std::string_view name() const override { return "stay"; }

   protected:
    void DoReset() override {}
    void DoStep(const AvoiderInput&, AvoiderOutput* output) override { output->speed_mps = 0.0; }
  } stay;
  const EpisodeTrace trace = RunEpisode(world, stay, {});
  EXPECT_EQ(trace.outcome, EpisodeOutcome::kTimeout);
  EXPECT_NEAR(trace.end_time_s, 20.0, 1e-6);
  EXPECT_EQ(trace.rows.size(), 80u) << "20 s at T = 0.25 s";
}

TEST(Episode, ThrowingAvoiderEndsInErrorWithItsMessage) {
  SimulatedWorld world(OpenScene());
  class Throws final : public Avoider {
   public:
    std::string_view name() const override { return "throws"; }

   protected:
    void DoReset() override { steps_ = 0; }
    void DoStep(const AvoiderInput&, AvoiderOutput*) override {
      if (++steps_ == 3) throw std::runtime_error("sensor model exploded");
    }
    int steps_ = 0;
  } throws;
  const EpisodeTrace trace = RunEpisode(world, throws, {});
  EXPECT_EQ(trace.outcome, EpisodeOutcome::kError);
  EXPECT_NE(trace.error.find("sensor model exploded"), std::string::npos) << trace.error;
  EXPECT_NE(trace.error.find("throws"), std::string::npos) << trace.error;
  EXPECT_EQ(trace.rows.size(), 2u);
}

TEST(Episode, NonFiniteDirectionEndsInError) {
  SimulatedWorld world(OpenScene());
  class ReturnsNaN final : public Avoider {
   public:
    std::string_view name() const override { return "nan"; }

   protected:
    void DoReset() override {}
    void DoStep(const AvoiderInput&, AvoiderOutput* output) override {
      output->direction_R.x() = std::numeric_limits<double>::quiet_NaN();
    }
  } nan;
  const EpisodeTrace trace = RunEpisode(world, nan, {});
  EXPECT_EQ(trace.outcome, EpisodeOutcome::kError);
  EXPECT_NE(trace.error.find("not a finite unit vector"), std::string::npos) << trace.error;
}

TEST(Episode, SameSeedGivesTheSameNoisyEpisode) {
  Scene scene = OpenScene();
  scene.obstacles.push_back(Box({2.5, 2, 1.5}, {1, 1, 3}));
  scene.sensor.noise_stddev_m = 0.05;
  scene.sensor.dropout_probability = 0.1;
  SimulatedWorld world(scene);
  StraightAvoider straight({});
  EpisodeOptions options;
  options.seed = 42;
  const EpisodeTrace a = RunEpisode(world, straight, options);
  const EpisodeTrace b = RunEpisode(world, straight, options);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (size_t k = 0; k < a.rows.size(); ++k) {
    EXPECT_EQ(a.rows[k].position_W, b.rows[k].position_W);
    EXPECT_EQ(a.rows[k].sensed_clearance_m, b.rows[k].sensed_clearance_m);
  }
  options.seed = 43;
  const EpisodeTrace c = RunEpisode(world, straight, options);
  bool any_different = false;
  for (size_t k = 0; k < std::min(a.rows.size(), c.rows.size()); ++k) {
    any_different |= a.rows[k].sensed_clearance_m != c.rows[k].sensed_clearance_m;
  }
  EXPECT_TRUE(any_different) << "another seed draws other noise";
}

// Thesis 3.4 and 4.1: the robot is holonomic; it translates along the chosen direction while its
// front turns toward it. To a goal 90 deg to its left it therefore moves on the straight line,
// where a robot that translates along its front swings out in an arc.
TEST(Episode, Thesis_Section3_4_TheThesisRobotMovesOnTheStraightLineToAGoalBeside) {
  Scene scene = OpenScene();
  scene.goal_position_W = {0, 1.5, 1.5};  // straight to the left of the start heading
  SimulatedWorld world(scene);
  StraightAvoider straight({});
  EpisodeOptions options;
  options.motion_law = MotionLawKind::kThesis;
  const EpisodeTrace thesis = RunEpisode(world, straight, options);
  ASSERT_EQ(thesis.outcome, EpisodeOutcome::kSuccess);
  // Within one integration sub-step (R / 4) of the distance to the goal ball.
  EXPECT_NEAR(thesis.path_length_m, 1.5 - scene.goal_tolerance_m, 0.08) << "a straight chord";
  for (const TraceRow& row : thesis.rows) EXPECT_NEAR(row.position_W.x(), 0.0, 1e-9);
  options.motion_law = MotionLawKind::kHeading;
  const EpisodeTrace heading = RunEpisode(world, straight, options);
  ASSERT_EQ(heading.outcome, EpisodeOutcome::kSuccess);
  EXPECT_GT(heading.path_length_m, thesis.path_length_m + 0.05) << "an arc along the front";
}

TEST(Episode, IdealHolonomicGoesStraightToAGoalBehind) {
  Scene scene = OpenScene();
  scene.goal_position_W = {-1.5, 0, 1.5};  // behind the start heading
  SimulatedWorld world(scene);
  StraightAvoider straight({});
  EpisodeOptions options;
  options.motion_law = MotionLawKind::kIdealHolonomic;
  const EpisodeTrace holonomic = RunEpisode(world, straight, options);
  EXPECT_EQ(holonomic.outcome, EpisodeOutcome::kSuccess);
  EXPECT_NEAR(holonomic.path_length_m, 1.2, 0.08) << "no turning on the spot";
  options.motion_law = MotionLawKind::kHeading;
  const EpisodeTrace heading = RunEpisode(world, straight, options);
  EXPECT_EQ(heading.outcome, EpisodeOutcome::kSuccess);
  EXPECT_GT(heading.end_time_s, holonomic.end_time_s) << "the heading law turns first";
}

}  // namespace
}  // namespace oabench
