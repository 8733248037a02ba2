// The ORM's safety in closed loop over many seeded generated scenes: with its security distance
// and the motion law's slow-down it never touches an obstacle (docs/orm3d-method.md section 6;
// the thesis, ch. 5: it "drives the robot among close obstacles" safely). Six families, nine
// seeds each (54 scenes), the sizes of experiments/suites/compare.yaml, the thesis' 3 deg sensor
// and a 40 s limit so that the whole runs in well under a minute: the property is "no
// collision", whatever the outcome. Seeds 1000-1008 are not those of the committed suites.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "algorithms/orm/orm_avoider.h"
#include "environments/scene_source.h"
#include "environments/simulated_world.h"
#include "experiments/episode_runner.h"

namespace oabench {
namespace {

struct Family {
  const char* name;
  const char* parameters;  // the generator's own, as in compare.yaml
};

class OrmSeededScenes : public ::testing::TestWithParam<Family> {};

TEST_P(OrmSeededScenes, NeverTouchesAnObstacle) {
  const Family& family = GetParam();
  for (int seed = 1000; seed < 1009; ++seed) {
    const std::string text = std::string("gen:") + family.name + ":seed=" + std::to_string(seed) +
                             (family.parameters[0] != '\0' ? std::string(":") + family.parameters
                                                           : std::string());
    const Scene scene = BuildScene(ParseSceneSource(text));
    SimulatedWorld world(scene);
    OrmAvoider orm(OrmAvoider::Parameters{});
    EpisodeOptions options;
    options.time_limit_s = 40;
    const EpisodeTrace trace = RunEpisode(world, orm, options);
    EXPECT_NE(trace.outcome, EpisodeOutcome::kCollision)
        << text << ": collision at t = " << trace.end_time_s << " s, "
        << trace.end_position_W.transpose();
    EXPECT_NE(trace.outcome, EpisodeOutcome::kError) << text << ": " << trace.error;
    EXPECT_GT(trace.min_clearance_m, 0.0) << text;
  }
}

INSTANTIATE_TEST_SUITE_P(
    CompareFamilies, OrmSeededScenes,
    ::testing::Values(Family{"forest", "length=7,width=5,height=3"},
                      Family{"room", "length=7,width=5,boxes=10"},
                      Family{"doorways", "walls=1,spacing=2.5"},
                      Family{"pillar_maze", "rows=3,columns=3,cell=1.8"},
                      Family{"u_trap", "width=3,depth=2,base_distance=4,goal_behind=1.5"},
                      Family{"bent_tube", "bends=1,straight=1.5"}),
    [](const ::testing::TestParamInfo<Family>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace oabench
