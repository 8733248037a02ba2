// `oabench plan`: the OMPL reference path of a scene.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "algorithms/input_error.h"
#include "environments/collision_world.h"
#include "environments/plan_cache.h"
#include "environments/reference_planner.h"
#include "environments/scene_source.h"
#include "experiments/command_line.h"
#include "experiments/commands.h"
#include "experiments/json_writer.h"

namespace oabench {

namespace {

constexpr const char* kPlanHelp = R"(usage: oabench plan SCENE [options]

Plans the reference path of scene SCENE (a scene file, gen:NAME[:seed=N][:KEY=VALUE,...] or
barn:N; see scenes/README.md) with OMPL: a collision-free path for the robot's
sphere from the start to the goal's centre inside the scene's bounds, as short as the planner
finds (the straight line when it is free). Prints whether it was solved, its length and its
waypoints. A scene with no path is unsolvable: suite tables report it apart. Plans are cached on
disk, keyed by a hash of the scene's geometry and the planner settings. Exit 0 whether solved
or not; exit 2 for bad input.

options:
  --planner NAME   RRTConnect (default: the shortest of --attempts simplified solutions),
                   RRTstar, InformedRRTstar, BITstar, PRMstar (optimizing: run until the cost
                   converges or --time runs out, then simplified)
  --time S         wall-clock budget in seconds (default 5)
  --seed N         OMPL's seed (default 0); the same seed repeats the plan unless --time cut it
  --attempts N     RRTConnect's number of solutions to keep the shortest of (default 1000)
  --cache DIR      the plan cache folder (default: $OABENCH_PLAN_CACHE, else
                   $XDG_CACHE_HOME/oabench/plans, else ~/.cache/oabench/plans)
  --no-cache       plan afresh and store nothing
  --json           print one JSON object: scene, planner, seed, time_budget_s, solved,
                   length_m (null when unsolved), path_planner, planning_time_s,
                   budget_exhausted (the budget, not the planner, ended it), cached,
                   cache_key, waypoints ([[x, y, z], ...], start first)
)";

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.10g", value);
  return text;
}

void WritePlanJson(const Scene& scene, const ReferencePlannerSettings& settings,
                   const ReferencePath& path, bool cached, const std::string& key,
                   std::ostream& out) {
  out << "{\n  \"scene\": " << JsonQuote(scene.name)
      << ",\n  \"scene_file\": " << JsonQuote(scene.file)
      << ",\n  \"planner\": " << JsonQuote(ToString(settings.planner))
      << ",\n  \"seed\": " << settings.seed
      << ",\n  \"time_budget_s\": " << Number(settings.time_budget_s)
      << ",\n  \"solved\": " << (path.solved ? "true" : "false")
      << ",\n  \"length_m\": " << (path.solved ? Number(path.length_m) : "null")
      << ",\n  \"path_planner\": " << JsonQuote(path.planner)
      << ",\n  \"planning_time_s\": " << Number(path.planning_time_s)
      << ",\n  \"budget_exhausted\": " << (path.budget_exhausted ? "true" : "false")
      << ",\n  \"cached\": " << (cached ? "true" : "false")
      << ",\n  \"cache_key\": " << JsonQuote(key) << ",\n  \"waypoints\": [";
  for (size_t k = 0; k < path.waypoints_W.size(); ++k) {
    const Eigen::Vector3d& p = path.waypoints_W[k];
    out << (k == 0 ? "\n    [" : ",\n    [") << Number(p.x()) << ", " << Number(p.y()) << ", "
        << Number(p.z()) << "]";
  }
  out << (path.waypoints_W.empty() ? "]" : "\n  ]") << "\n}\n";
}

void WritePlanText(const Scene& scene, const ReferencePlannerSettings& settings,
                   const ReferencePath& path, bool cached, std::ostream& out) {
  out << "scene: " << scene.name << "\nplanner: " << ToString(settings.planner) << " (seed "
      << settings.seed << ", budget " << Number(settings.time_budget_s) << " s)"
      << "\nsolved: " << (path.solved ? "yes" : "no (unsolvable)")
      << (path.budget_exhausted ? "\nbudget_exhausted: yes (another machine may plan otherwise)"
                                : "")
      << "\n";
  if (path.solved) {
    out << "length_m: " << Number(path.length_m) << " (" << path.planner << ", "
        << (cached ? "cached" : "planned in " + Number(path.planning_time_s) + " s") << ")\n"
        << "waypoints: " << path.waypoints_W.size() << "\n";
    for (const Eigen::Vector3d& p : path.waypoints_W) {
      out << "  " << Number(p.x()) << " " << Number(p.y()) << " " << Number(p.z()) << "\n";
    }
  }
}

}  // namespace

int RunPlanCommand(std::vector<std::string> arguments) {
  ArgumentReader reader("plan", std::move(arguments));
  std::optional<std::string> scene_path;
  std::optional<std::string> cache_folder;
  ReferencePlannerSettings settings;
  bool json = false;
  bool use_cache = true;
  while (!reader.done()) {
    const std::string flag = reader.Take();
    if (flag == "--help" || flag == "-h") {
      std::cout << kPlanHelp;
      return 0;
    } else if (flag == "--planner") {
      const std::string name = reader.TakeValue(flag);
      try {
        settings.planner = ParseReferencePlannerKind(name);
      } catch (const InputError& e) {
        reader.Fail(std::string("--") + e.what());
      }
    } else if (flag == "--time") {
      settings.time_budget_s = reader.TakeDouble(flag);
      if (settings.time_budget_s <= 0.0) reader.Fail("--time: expected a number > 0");
    } else if (flag == "--seed") {
      settings.seed = reader.TakeUnsigned(flag);
    } else if (flag == "--attempts") {
      settings.rrt_connect_attempts = static_cast<int>(reader.TakeUnsigned(flag, 1, 100000));
    } else if (flag == "--cache") {
      cache_folder = reader.TakeValue(flag);
      // The cache would skip a folder it cannot use without a word; a user who named one asked
      // for it.
      std::error_code error;
      if (std::filesystem::exists(*cache_folder, error) &&
          !std::filesystem::is_directory(*cache_folder, error)) {
        reader.Fail("--cache '" + *cache_folder + "': expected a folder, got a file");
      }
    } else if (flag == "--no-cache") {
      use_cache = false;
    } else if (flag == "--json") {
      json = true;
    } else if (!flag.empty() && flag[0] == '-') {
      reader.FailUnknownOption(flag);
    } else if (scene_path) {
      reader.Fail("one scene file expected, got a second: '" + flag + "'");
    } else {
      scene_path = flag;
    }
  }
  if (!scene_path) reader.FailMissing("a scene (a file, gen:NAME or barn:N)");
  settings.Validate();
  const Scene scene = BuildScene(ParseSceneSource(*scene_path));
  const CollisionWorld world(scene);
  const PlanCache cache = !use_cache     ? PlanCache("")
                          : cache_folder ? PlanCache(*cache_folder)
                                         : PlanCache::Default();
  bool cached = false;
  const ReferencePath path = CachedReferencePath(scene, world, settings, cache, &cached);
  if (json) {
    WritePlanJson(scene, settings, path, cached, PlanCacheKey(scene, settings), std::cout);
  } else {
    WritePlanText(scene, settings, path, cached, std::cout);
  }
  return 0;
}

}  // namespace oabench
