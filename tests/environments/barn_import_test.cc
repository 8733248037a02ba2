// BARN worlds imported as 3D scenes. World 0 of the data set holds 209 cylinder models
// (counted in its <world> element; the <state> block repeats them).
#include "environments/barn_import.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "algorithms/input_error.h"
#include "environments/collision_world.h"
#include "environments/scene_source.h"

namespace oabench {
namespace {

int CylinderCount(const Scene& scene) {
  int n = 0;
  for (const Obstacle& o : scene.obstacles) n += std::holds_alternative<CylinderShape>(o.shape);
  return n;
}

TEST(BarnImport, World0HasItsCylindersAndClearStartAndGoal) {
  const Scene scene = BuildScene(ParseSceneSource("barn:0"));
  EXPECT_EQ(scene.name, "barn/0");
  EXPECT_EQ(CylinderCount(scene), 209);
  EXPECT_EQ(scene.obstacles.size(), 209u + 6u);  // + floor, ceiling, four walls
  for (const Obstacle& o : scene.obstacles) {
    if (const auto* c = std::get_if<CylinderShape>(&o.shape)) {
      EXPECT_DOUBLE_EQ(c->radius_m, 0.075);
      EXPECT_GT(c->height_m, kBarnCeiling_m);  // reaches into floor and ceiling
    }
  }
  EXPECT_EQ(scene.start_position_W, Eigen::Vector3d(-2.25, 3.0, kBarnFlightHeight_m));
  EXPECT_EQ(scene.goal_position_W, Eigen::Vector3d(-2.25, 13.0, kBarnFlightHeight_m));
  EXPECT_DOUBLE_EQ(scene.goal_tolerance_m, 1.0);
  EXPECT_NEAR(scene.start_heading_W.y(), 1.0, 1e-5);
  const CollisionWorld world(scene);
  EXPECT_GT(world.Clearance(scene.start_position_W, 0.3), 0.0);
  EXPECT_GT(world.Clearance(scene.goal_position_W, 0.3), 0.0);
  // A post of the field's solid first row (y = 0.075) is there.
  EXPECT_TRUE(world.SphereCollides({-2.25, 0.075, 1.0}, 0.01));
}

TEST(BarnImport, EveryWorldImportsWithClearStartAndGoal) {
  for (int w = 0; w < 300; ++w) {
    const Scene scene = ImportBarnWorld(w, BarnFolder());
    const int n = CylinderCount(scene);
    EXPECT_GE(n, 181) << w;  // the data set's range, data/barn/README.md
    EXPECT_LE(n, 365) << w;
    const CollisionWorld world(scene);
    EXPECT_GT(world.Clearance(scene.start_position_W, 0.3), 0.0) << w;
    EXPECT_GT(world.Clearance(scene.goal_position_W, 0.3), 0.0) << w;
  }
}

// Sets an environment variable for one scope and restores what was there before.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnvironment() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(BarnImport, MissingFolderIsAnInputErrorNamingIt) {
  const std::string missing =
      (std::filesystem::temp_directory_path() / ("oabench_no_barn_" + std::to_string(::getpid())))
          .string();
  ASSERT_FALSE(std::filesystem::exists(missing));
  try {
    ImportBarnWorld(0, missing);
    FAIL() << "imported a world from a folder that does not exist";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  ScopedEnvironment barn_dir("OABENCH_BARN_DIR", missing);
  try {
    BarnFolder();
    FAIL() << "OABENCH_BARN_DIR names a folder that does not exist";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("OABENCH_BARN_DIR=" + missing), std::string::npos)
        << e.what();
  }
}

// Without OABENCH_BARN_DIR the worlds come from the repository's own data/barn.
TEST(BarnImport, DefaultFolderIsTheRepositorysData) {
  if (std::getenv("OABENCH_BARN_DIR") != nullptr) {
    GTEST_SKIP() << "OABENCH_BARN_DIR is set, so the default folder is not the one in use";
  }
  const std::filesystem::path expected =
      std::filesystem::path(OABENCH_SOURCE_DIR) / "data" / "barn";
  EXPECT_EQ(std::filesystem::path(BarnFolder()), expected.lexically_normal());
}

}  // namespace
}  // namespace oabench
