// scenes/thesis/: the thesis' situations (Vikenmark 2006, figures 3.4, 3.7, 3.18 and the
// simulations of section 4.2) load with the thesis' parameters and have a path.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "environments/collision_world.h"
#include "environments/reference_planner.h"
#include "environments/scene_loader.h"

namespace oabench {
namespace {

const std::string kThesisDir = std::string(OABENCH_SOURCE_DIR) + "/scenes/thesis";

TEST(ThesisScenes, EveryFileLoadsWithTheThesisParametersAndIsSolvable) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kThesisDir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    const Scene scene = LoadScene(entry.path().string());
    EXPECT_EQ(scene.name, entry.path().stem().string());
    // Section 4.1: R 0.3 m, Ds 0.6 m, 0.3 m/s, 0.7 rad/s, 250 ms; section 3.1: 3 deg sensor.
    EXPECT_DOUBLE_EQ(scene.robot_radius_m, 0.3);
    EXPECT_DOUBLE_EQ(scene.motion.security_distance_m, 0.6);
    EXPECT_DOUBLE_EQ(scene.motion.max_speed_mps, 0.3);
    EXPECT_DOUBLE_EQ(scene.motion.max_turn_rate_radps, 0.7);
    EXPECT_DOUBLE_EQ(scene.control_period_s, 0.25);
    EXPECT_DOUBLE_EQ(scene.sensor.resolution_deg, 3.0);
    const CollisionWorld world(scene);
    EXPECT_GT(world.Clearance(scene.start_position_W, scene.robot_radius_m), 0.05);
    EXPECT_GT(world.Clearance(scene.goal_position_W, scene.robot_radius_m), 0.05);
    ReferencePlannerSettings settings;
    settings.rrt_connect_attempts = 3;
    settings.time_budget_s = 10;
    EXPECT_TRUE(PlanReferencePath(scene, world, settings).solved);
  }
  EXPECT_EQ(count, 7);
}

// Figure 3.4: the left doorway is too narrow for the robot, the right one is not. The robot's
// sphere centred in each doorway touches the wall only in the left one.
TEST(ThesisScenes, Fig3_4LeftDoorwayIsTooNarrowRightOneFits) {
  const Scene scene = LoadScene(kThesisDir + "/fig3_4_two_doorways.yaml");
  const CollisionWorld world(scene);
  EXPECT_TRUE(world.SphereCollides({3, 0.85, 1.5}, 0.3));
  EXPECT_FALSE(world.SphereCollides({3, -1.3, 1.5}, 0.3));
}

// Simulation 1: in the passage of radius 0.5 m the obstacles are about 0.2 m from the robot.
TEST(ThesisScenes, Sim1PassageLeavesAbout0_2mAllAround) {
  const Scene scene = LoadScene(kThesisDir + "/sim1_narrow_passage.yaml");
  const CollisionWorld world(scene);
  for (const double x : {1.25, 1.5, 1.75}) {
    EXPECT_NEAR(world.Clearance({x, 0, 1.5}, 0.3), 0.2, 0.01) << x;
  }
}

}  // namespace
}  // namespace oabench
