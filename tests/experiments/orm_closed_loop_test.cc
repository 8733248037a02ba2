// Closed-loop episodes of the `orm` avoider: sense (Bullet rays) -> ORM -> motion law ->
// integrate -> collision check (FCL), in the situations the thesis (ch. 1, 4, 5) and issue 3 name.
// Each test reproduces one claim and says which. Scenes and time limits are kept short so that
// each test runs in a few seconds of wall time.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "algorithms/orm/orm_avoider.h"
#include "closed_loop_scenes.h"
#include "environments/scene_loader.h"
#include "environments/simulated_world.h"
#include "experiments/episode_runner.h"
#include "metrics/episode_metrics.h"

namespace oabench {
namespace {

struct Episode {
  EpisodeTrace trace;
  EpisodeMetrics metrics;
};

Episode RunOrm(const Scene& scene, const OrmAvoider::Parameters& parameters = {}) {
  SimulatedWorld world(scene);
  OrmAvoider orm(parameters);
  Episode episode;
  episode.trace = RunEpisode(world, orm, {});
  episode.metrics = ComputeEpisodeMetrics(episode.trace);
  return episode;
}

void ExpectReachedWithoutCollision(const Episode& episode, const Scene& scene) {
  EXPECT_EQ(episode.trace.outcome, EpisodeOutcome::kSuccess)
      << ToString(episode.trace.outcome) << " after " << episode.trace.end_time_s << " s at "
      << episode.trace.end_position_W.transpose();
  EXPECT_GT(episode.trace.min_clearance_m, 0.0) << "the robot touched an obstacle";
  EXPECT_LE((episode.trace.end_position_W - scene.goal_position_W).norm(),
            scene.goal_tolerance_m + 1e-9);
}

// Thesis ch. 1 and simulation 3 (fig. 3.7): no trap in a U-shaped obstacle with the goal behind
// its base; the straight line leads into the U, a local minimum for potential-field methods.
// With the memoryless literal rule this scene was a timeout (a left-right flip inside the U).
TEST(OrmClosedLoop, Thesis_NoTrapInUShape) {
  Scene scene = testing::UTrap();
  scene.time_limit_s = 100;
  const Episode episode = RunOrm(scene);
  ExpectReachedWithoutCollision(episode, scene);
  // It went round the U (beside an arm, over it or under it: this U has no floor), never
  // through its base.
  bool went_round = false;
  for (const auto& row : episode.trace.rows) {
    const Eigen::Vector3d& p = row.position_W;
    went_round |= std::abs(p.y()) > 2.1 || p.z() > 3.0 || p.z() < 0.0;
  }
  EXPECT_TRUE(went_round);
}

// The same claim in scenes/examples/u_trap.yaml, where a floor and a ceiling close the U, so the
// only way is round an arm. Gap candidates form on the floor and in the U's corners; without the
// fit rule and persistence this episode was a 120 s timeout inside the U.
TEST(OrmClosedLoop, Thesis_NoTrapInUShapeClosedByAFloorAndACeiling) {
  const Scene scene = LoadScene(std::string(OABENCH_SOURCE_DIR) + "/scenes/examples/u_trap.yaml");
  const Episode episode = RunOrm(scene);
  ExpectReachedWithoutCollision(episode, scene);
  bool went_round = false;
  for (const auto& row : episode.trace.rows) went_round |= std::abs(row.position_W.y()) > 2.0;
  EXPECT_TRUE(went_round);
}

// Issue 3 / thesis ch. 1 (narrow passages, sub goals only where the robot fits): a square
// doorway 1.5 times the robot's diameter (0.9 m for R = 0.3 m) in a wall that has no other way
// through. Its centre is on the straight line, so the goal's own tunnel is POSITIVE.
TEST(OrmClosedLoop, Thesis_PassesASquareDoorwayOneAndAHalfDiametersWide) {
  Scene scene = testing::Doorway(0.9, 0.9);
  scene.time_limit_s = 60;
  const Episode episode = RunOrm(scene);
  ExpectReachedWithoutCollision(episode, scene);
  // Through the door, not around the wall (which reaches beyond the bounds).
  EXPECT_FALSE(episode.trace.left_bounds);
}

// Thesis simulation 1: a tube-like passage of radius 0.5 m with R = 0.3 m (0.2 m clearance),
// where the anti-cones of the points beside the robot cover the sphere (spec section 4, tube
// ambiguity). Shortened to 4 m. Thesis: 20 s for its tube at a mean speed of 0.159 m/s.
TEST(OrmClosedLoop, Thesis_Sim1_TravelsATubeOfRadiusHalfAMetre) {
  Scene scene = testing::Tube(0.5, 4.0);
  scene.time_limit_s = 60;
  const Episode episode = RunOrm(scene);
  ExpectReachedWithoutCollision(episode, scene);
  // Along the axis: never more than the 0.2 m clearance off it (it did not collide), and
  // steadily: it stays in the tube, so its path is close to the 3 m it has to travel.
  EXPECT_LT(episode.trace.path_length_m, 3.0 * 1.1);
}

// Thesis ch. 1 (high goal insensitivity, a fully 3D method): a goal straight above the robot
// (90 deg off its level heading, the degenerate target of the subspace planes), reached through
// a square shaft 2 m above the start in a ceiling that has no other way through. The shaft is
// 1.8 m wide (3 diameters): measured 17.25 s, 3.84 m of path for 3.7 m. Narrower shafts are not
// reliable yet (1.2 m and 1.5 m: success or timeout depending on the persistence setting,
// README-selector.md): under the slab SD is empty and u_dom is referenced to the level heading.
TEST(OrmClosedLoop, Thesis_ReachesAGoalStraightAboveThroughAShaft) {
  Scene scene = testing::Shaft(1.8);
  scene.time_limit_s = 60;
  const Episode episode = RunOrm(scene);
  ExpectReachedWithoutCollision(episode, scene);
  // Straight up the shaft, not a search under the ceiling.
  EXPECT_LT(episode.trace.path_length_m, 3.7 * 1.25);
}

// Thesis ch. 1 (stable, oscillation-free motion) on scenes/examples/wall.yaml: a wall across the
// straight line whose top and bottom edges are equally far from the goal. With the thesis'
// memoryless re-selection the selected edge alternated almost every step (21.9 reversals per
// metre, 82.25 s); with target persistence 0.33 per metre, 37.5 s (README-selector.md; margins
// 0.5-2 R gave 0.33-1.08). The bound, 3 per metre, is about three times the worst of these and
// 7 times below the flip-flop.
TEST(OrmClosedLoop, Thesis_WallSceneMotionIsNotOscillating) {
  const Scene scene = LoadScene(std::string(OABENCH_SOURCE_DIR) + "/scenes/examples/wall.yaml");
  const Episode episode = RunOrm(scene);
  ExpectReachedWithoutCollision(episode, scene);
  ASSERT_TRUE(episode.metrics.oscillation_headline().has_value());
  EXPECT_LT(*episode.metrics.oscillation_headline(), 3.0);
}

// The same scene with the thesis' literal memoryless rule (keep_subgoal = 0) does oscillate:
// the check above can fail, and persistence is what removes the chatter.
TEST(OrmClosedLoop, WallSceneOscillatesWithoutTargetPersistence) {
  const Scene scene = LoadScene(std::string(OABENCH_SOURCE_DIR) + "/scenes/examples/wall.yaml");
  OrmAvoider::Parameters literal;
  literal.keep_subgoal = 0.0;
  const Episode episode = RunOrm(scene, literal);
  ASSERT_TRUE(episode.metrics.oscillation_headline().has_value());
  // Measured 4.7: above the bound of the test above, which persistence keeps.
  EXPECT_GT(*episode.metrics.oscillation_headline(), 3.0);
}

// Sensor grid vs sector grid (README-selector.md, "Sector matrix"): scenes/examples/wall.yaml
// seen by a 6 deg sensor. Contiguity follows the data's grid, so 3 deg sectors drive the robot
// exactly as 6 deg sectors do, step for step. When contiguity was i +- 1, j +- 1 whatever the data,
// the 3 deg sectors saw no two contiguous sectors (no gap candidate, an edge beside every point)
// and the robot collided after 55 s; on 6 deg sectors it reaches the goal in 37.5 s.
TEST(OrmClosedLoop, CoarseSensorOnFinerSectorsDrivesAsOnSectorsOfItsOwnSize) {
  // A path, not std::string + "...": GCC 12 warns falsely (-Warray-bounds) about the latter here.
  Scene scene = LoadScene(
      (std::filesystem::path(OABENCH_SOURCE_DIR) / "scenes" / "examples" / "wall.yaml").string());
  scene.sensor.resolution_deg = 6;
  OrmAvoider::Parameters fine;
  fine.sector_size_deg = 3;
  OrmAvoider::Parameters matched;
  matched.sector_size_deg = 6;
  const Episode on_fine = RunOrm(scene, fine);
  const Episode on_matched = RunOrm(scene, matched);
  ExpectReachedWithoutCollision(on_matched, scene);
  EXPECT_EQ(on_fine.trace.outcome, on_matched.trace.outcome);
  ASSERT_EQ(on_fine.trace.debug_names, on_matched.trace.debug_names);
  ASSERT_EQ(on_fine.trace.rows.size(), on_matched.trace.rows.size());
  for (size_t k = 0; k < on_fine.trace.rows.size(); ++k) {
    const TraceRow& a = on_fine.trace.rows[k];
    const TraceRow& b = on_matched.trace.rows[k];
    ASSERT_EQ(a.position_W, b.position_W) << "step " << k;
    ASSERT_EQ(a.direction_W, b.direction_W) << "step " << k;
    ASSERT_EQ(a.debug, b.debug) << "step " << k;  // target, candidates, case, u_dom, ...
  }
}

}  // namespace
}  // namespace oabench
