// The scene generators: deterministic per seed, valid (start and goal clear, inside the
// bounds), closed where the family needs it, and strict about their parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "algorithms/input_error.h"
#include "environments/collision_world.h"
#include "environments/fnv1a.h"
#include "environments/generators/generator_support.h"
#include "environments/reference_planner.h"
#include "environments/scene_source.h"

namespace oabench {
namespace {

// Everything a generator decides, as text, so two scenes compare with one EXPECT_EQ.
std::string Fingerprint(const Scene& scene, int digits = 17) {
  std::ostringstream out;
  out.precision(digits);
  out << scene.start_position_W.transpose() << "|" << scene.goal_position_W.transpose() << "|"
      << scene.bounds_W.min().transpose() << "|" << scene.bounds_W.max().transpose() << "\n";
  for (const Obstacle& o : scene.obstacles) {
    out << o.shape.index() << " " << o.X_WB.matrix().reshaped().transpose();
    if (const auto* box = std::get_if<BoxShape>(&o.shape)) out << " " << box->size_m.transpose();
    if (const auto* s = std::get_if<SphereShape>(&o.shape)) out << " " << s->radius_m;
    if (const auto* c = std::get_if<CylinderShape>(&o.shape)) {
      out << " " << c->radius_m << " " << c->height_m;
    }
    if (const auto* m = std::get_if<MeshShape>(&o.shape)) {
      for (const Eigen::Vector3d& v : m->vertices_B) out << " " << v.transpose();
    }
    out << "\n";
  }
  return out.str();
}

Scene Generate(std::string_view name, std::uint64_t seed, const ParameterAssignments& set = {}) {
  SceneSource source;
  source.kind = SceneSource::Kind::kGenerator;
  source.generator = std::string(name);
  source.seed = seed;
  source.parameters = set;
  return BuildScene(source);
}

TEST(SceneGenerators, AreListedAlphabeticallyWithParameters) {
  const auto generators = SceneGenerators();
  ASSERT_EQ(generators.size(), 6u);
  for (size_t i = 1; i < generators.size(); ++i) {
    EXPECT_LT(generators[i - 1].name, generators[i].name);
  }
  for (const SceneGeneratorEntry& entry : generators) {
    EXPECT_FALSE(entry.description.empty()) << entry.name;
    const auto infos = entry.parameters();
    EXPECT_FALSE(infos.empty()) << entry.name;
    for (const GeneratorParameterInfo& info : infos) {
      EXPECT_LE(info.min, info.default_value) << entry.name << "." << info.name;
      EXPECT_LE(info.default_value, info.max) << entry.name << "." << info.name;
      EXPECT_FALSE(info.help.empty()) << entry.name << "." << info.name;
    }
  }
}

TEST(SceneGenerators, SameSeedSameSceneOtherSeedDiffers) {
  for (const SceneGeneratorEntry& entry : SceneGenerators()) {
    const std::string a = Fingerprint(Generate(entry.name, 7));
    EXPECT_EQ(a, Fingerprint(Generate(entry.name, 7))) << entry.name;
    EXPECT_NE(a, Fingerprint(Generate(entry.name, 8))) << entry.name;
  }
}

// The same seed gives the same scene with every compiler: each generator's seed-7 scene is pinned
// by a hash of its fingerprint at 12 significant digits (so that a last-bit difference of a libm
// function cannot break it). A clang build once drew a forest's centre coordinates and a room's
// box sizes in another order than gcc (the order in which a constructor's arguments are evaluated
// is unspecified), so seed 7 was another forest; the instrumented build (clang) runs this test
// too. The pins were taken from the gcc Release build before that was mended.
TEST(SceneGenerators, SameSeedSameSceneWithEveryCompiler) {
  const std::map<std::string, std::uint64_t, std::less<>> pinned = {
      {"bent_tube", 0xaa66b2fdc52f08deull}, {"doorways", 0x33a6c0694c4dee84ull},
      {"forest", 0xcac7361cd647b747ull},    {"pillar_maze", 0x7117619a39596e7eull},
      {"room", 0xc3813525672c7686ull},      {"u_trap", 0x691df2a39621582cull},
  };
  for (const SceneGeneratorEntry& entry : SceneGenerators()) {
    const std::uint64_t hash = Fnv1a(Fingerprint(Generate(entry.name, 7), 12));
    const auto pin = pinned.find(entry.name);
    if (pin == pinned.end()) {
      ADD_FAILURE() << entry.name << " has no pinned scene";
      continue;
    }
    EXPECT_EQ(hash, pin->second) << entry.name;
  }
}

TEST(SceneGenerators, StartAndGoalAreInsideAndClearForManySeeds) {
  for (const SceneGeneratorEntry& entry : SceneGenerators()) {
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
      const Scene scene = Generate(entry.name, seed);
      SCOPED_TRACE(std::string(entry.name) + " seed " + std::to_string(seed));
      EXPECT_FALSE(scene.obstacles.empty());
      EXPECT_TRUE(scene.bounds_W.contains(scene.start_position_W));
      EXPECT_TRUE(scene.bounds_W.contains(scene.goal_position_W));
      const CollisionWorld world(scene);
      const double R = scene.robot_radius_m;
      EXPECT_GE(world.Clearance(scene.start_position_W, R), generators::kClearMargin_m - 1e-9);
      EXPECT_GE(world.Clearance(scene.goal_position_W, R), generators::kClearMargin_m - 1e-9);
      EXPECT_NEAR(scene.start_heading_W.norm(), 1.0, 1e-12);
      EXPECT_GT((scene.goal_position_W - scene.start_position_W).norm(), 2.0);
    }
  }
}

// The closed families put a slab beyond every face of the bounds, so the robot cannot leave
// the workspace to go around the obstacles.
TEST(SceneGenerators, ClosedFamiliesAreClosedOnEveryFace) {
  for (const char* name : {"doorways", "forest", "pillar_maze", "room"}) {
    const Scene scene = Generate(name, 1);
    const CollisionWorld world(scene);
    const Eigen::Vector3d mid = scene.bounds_W.center();
    for (int axis = 0; axis < 3; ++axis) {
      for (const double side : {-1.0, 1.0}) {
        Eigen::Vector3d probe = mid;
        probe[axis] =
            side < 0 ? scene.bounds_W.min()[axis] - 0.05 : scene.bounds_W.max()[axis] + 0.05;
        EXPECT_TRUE(world.SphereCollides(probe, 0.01))
            << name << " axis " << axis << " side " << side;
      }
    }
  }
}

// Thesis simulation 1: in the passage of radius 0.5 m the obstacles were "about 0.2 m" from the
// robot's bounds (R 0.3 m). The bent tube's default keeps that clearance at its start.
TEST(SceneGenerators, BentTubeReproducesThesisSimulation1Clearance) {
  const Scene scene = Generate("bent_tube", 3);
  const CollisionWorld world(scene);
  EXPECT_NEAR(world.Clearance(scene.start_position_W, 0.3), 0.2, 0.01);
}

// Generated scenes are meant to be solvable; the OMPL reference planner finds a path for the
// default parameters and a few seeds (a scene without one would be reported apart by suites).
TEST(SceneGenerators, DefaultScenesHaveAPathForSeveralSeeds) {
  ReferencePlannerSettings settings;
  settings.rrt_connect_attempts = 1;
  settings.time_budget_s = 10;
  for (const SceneGeneratorEntry& entry : SceneGenerators()) {
    for (std::uint64_t seed = 0; seed < 4; ++seed) {
      const Scene scene = Generate(entry.name, seed);
      const CollisionWorld world(scene);
      EXPECT_TRUE(PlanReferencePath(scene, world, settings).solved)
          << entry.name << " seed " << seed;
    }
  }
}

// Any parameter values inside the declared ranges either build a valid scene or are refused
// with an InputError (a rule between parameters); never a std::logic_error from the check of
// the generated scene. Values drawn at random, 20 sets per generator, including the extremes.
TEST(SceneGenerators, ParametersInRangeGiveAValidSceneOrAnInputError) {
  std::mt19937_64 rng(12345);
  for (const SceneGeneratorEntry& entry : SceneGenerators()) {
    const auto infos = entry.parameters();
    int built = 0;
    for (int trial = 0; trial < 20; ++trial) {
      ParameterAssignments set;
      for (const GeneratorParameterInfo& info : infos) {
        const int pick = static_cast<int>(rng() % 4);
        double v = pick == 0   ? info.min
                   : pick == 1 ? info.max
                               : info.min + (info.max - info.min) * UniformUnit(rng);
        if (pick == 3) v = info.default_value;
        if (info.integer) v = std::round(v);
        // Keep big families small enough for a test.
        if (info.integer && info.max > 10 && v > 10) v = 10;
        if (info.name == "length" || info.name == "width" || info.name == "density" ||
            info.name == "straight" || info.name == "height" || info.name == "spacing") {
          v = std::min(v, info.min + 0.3 * (info.max - info.min));
        }
        set.emplace_back(info.name, FormatNumber(v));
      }
      std::string text(entry.name);
      for (const auto& [key, value] : set) text += " " + key + "=" + value;
      try {
        Generate(entry.name, trial, set);
        ++built;
      } catch (const InputError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << text << " seed " << trial << ": " << e.what();
      }
    }
    EXPECT_GT(built, 0) << entry.name;
  }
}

// With every doorway that may be narrow made narrow, each wall keeps one the robot fits
// through: the corridor still has a path.
TEST(SceneGenerators, DoorwaysKeepOnePassableDoorPerWall) {
  ReferencePlannerSettings settings;
  settings.rrt_connect_attempts = 1;
  settings.time_budget_s = 10;
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    const Scene scene = Generate("doorways", seed, {{"narrow_fraction", "1"}, {"walls", "3"}});
    const CollisionWorld world(scene);
    EXPECT_TRUE(PlanReferencePath(scene, world, settings).solved) << seed;
  }
}

TEST(SceneGenerators, DensityChangesTheForest) {
  const Scene sparse = Generate("forest", 2, {{"density", "0.1"}});
  const Scene dense = Generate("forest", 2, {{"density", "1.0"}});
  EXPECT_LT(sparse.obstacles.size() + 20, dense.obstacles.size());
}

TEST(SceneGenerators, CupClosesTheUTrapOnFourSides) {
  const Scene u = Generate("u_trap", 4);
  const Scene cup = Generate("u_trap", 4, {{"cup", "1"}});
  EXPECT_EQ(u.obstacles.size(), 3u);
  EXPECT_EQ(cup.obstacles.size(), 5u);
}

TEST(SceneGenerators, OutOfRangeParametersNameTheKey) {
  for (const SceneGeneratorEntry& entry : SceneGenerators()) {
    for (const GeneratorParameterInfo& info : entry.parameters()) {
      const std::string too_big = FormatNumber(info.max + 1);
      try {
        Generate(entry.name, 0, {{info.name, too_big}});
        ADD_FAILURE() << entry.name << "." << info.name << "=" << too_big << " was accepted";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'" + info.name + "'"), std::string::npos) << e.what();
      }
    }
  }
}

TEST(SceneGenerators, RulesBetweenParametersNameTheKey) {
  try {
    Generate("forest", 0, {{"min_radius", "0.5"}, {"max_radius", "0.2"}});
    ADD_FAILURE() << "min_radius > max_radius accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'min_radius'"), std::string::npos) << e.what();
  }
  try {
    Generate("bent_tube", 0, {{"radius", "1"}, {"bend_radius", "1.5"}});
    ADD_FAILURE() << "bend_radius < 2 radius accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'bend_radius'"), std::string::npos) << e.what();
  }
}

TEST(SceneGenerators, NonIntegerCountIsAnError) {
  EXPECT_THROW(Generate("room", 0, {{"boxes", "2.5"}}), InputError);
  EXPECT_THROW(Generate("room", 0, {{"boxes", "many"}}), InputError);
}

}  // namespace
}  // namespace oabench
