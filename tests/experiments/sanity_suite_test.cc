// The sanity suite (experiments/suites/sanity.yaml) as a test: empty rooms, one wall, one
// pillar, a wide doorway, a straight corridor and sparse forests, which every avoider must pass.
// Every (scene, avoider) pair reaches the goal, except the few where the method's published
// failure mode holds (kExceptions, each with its reference and the trace that shows it); those
// must still not collide, and must still fail: an exception that starts to succeed is stale and
// is to be removed here and in the suite file. `straight`, the control, ignores obstacles: it is
// held only to failing where an obstacle stands on its line, which shows the scene tests
// something. The whole suite (78 episodes) takes about 10 s with two workers.
#ifdef OABENCH_HAVE_MRPT

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "experiments/suite.h"
#include "experiments/suite_results.h"
#include "experiments/suite_runner.h"
#include "tests/experiments/suite_test_support.h"

namespace oabench {
namespace {

struct Exception {
  const char* scene;
  const char* avoider;
  const char* why;
};

// Keep in step with the comments of experiments/suites/sanity.yaml.
constexpr Exception kExceptions[] = {
    {"scenes/sanity/wall.yaml", "potential_field",
     "Khatib's field: the local minimum in front of a wall across the goal direction (Koren and "
     "Borenstein 1991); the attraction and the FIRAS repulsion balance at 0.5 m from the wall"},
    {"scenes/sanity/wall.yaml", "mrpt_vff",
     "VFF: the same local minimum (Koren and Borenstein 1991); under the holonomic law too"},
};

const Exception* FindException(const std::string& scene, const std::string& avoider) {
  for (const Exception& e : kExceptions) {
    if (scene == e.scene && avoider == e.avoider) return &e;
  }
  return nullptr;
}

// Scenes where an obstacle stands on the straight line from start to goal.
const std::set<std::string> kLineBlocked = {"scenes/sanity/wall.yaml", "scenes/sanity/pillar.yaml"};

TEST(SanitySuite, EveryAvoiderReachesEveryGoalButItsPublishedFailures) {
  const Suite suite =
      LoadSuite(std::string(OABENCH_SOURCE_DIR) + "/experiments/suites/sanity.yaml");
  SuiteRunOptions options;
  options.out_dir = testing::SuiteTempDir().string();
  options.jobs = 2;
  options.progress = false;
  RunSuite(suite, options);
  const EpisodesFile file = ReadEpisodesFile(options.out_dir + "/episodes.csv");
  ASSERT_EQ(file.rows.size(), ExpandSuite(suite).size());

  for (const CsvRow& row : file.rows) {
    const std::string& scene = Cell(row, "scene");
    const std::string& avoider = Cell(row, "avoider");
    const std::string& outcome = Cell(row, "outcome");
    ASSERT_EQ(Cell(row, "reference_status"), "solved") << scene;
    if (avoider == "straight") {
      if (kLineBlocked.contains(scene)) {
        EXPECT_NE(outcome, "success") << scene;
      }
      continue;
    }
    EXPECT_NE(outcome, "collision") << scene << " " << avoider;
    EXPECT_NE(outcome, "error") << scene << " " << avoider << ": " << Cell(row, "error");
    if (const Exception* exception = FindException(scene, avoider)) {
      EXPECT_NE(outcome, "success") << scene << " " << avoider << " succeeds now: remove its "
                                    << "exception (" << exception->why << ")";
    } else {
      EXPECT_EQ(outcome, "success") << scene << " " << avoider << ": ends "
                                    << Cell(row, "final_goal_distance_m") << " m from the goal";
    }
  }
}

}  // namespace
}  // namespace oabench

#endif  // OABENCH_HAVE_MRPT
