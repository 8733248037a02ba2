// Suite throughput, run by the suite runner with 1 and 2 worker threads (wall-clock time):
// - BM_SuiteThroughput: a small mixed suite (3 generated scenes x 3 avoiders x 2 repetitions,
//   20 s limit, 6 deg sensor): episodes per minute and simulated seconds per wall second.
// - BM_OrmFullSensorThroughput: ORM episodes only, with the full 3 deg sensor (120 x 61 = 7320
//   rays), on 12 generated scenes (forest, room, pillar maze: 4 seeds each, 30 s limit), so that
//   one long episode at the end does not dominate the jobs=2 figure. Its sim_s_per_wall_s is
//   "times real time"; divided by the jobs it is per core.
// Reference plans come from the plan cache (filled by an untimed warm-up run), so --jobs 1 and 2
// measure the same work. Figures: experiments/suites/README.md, "Throughput".
//   build/benchmarks/suite_throughput_bench
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "benchmarks/closed_scenes.h"
#include "experiments/suite.h"
#include "experiments/suite_runner.h"

namespace oabench {
namespace {

void AddScenes(const std::vector<std::string>& sources, Suite* suite) {
  for (const std::string& text : sources) {
    SuiteScene scene;
    scene.source = ParseSceneSource(text);
    scene.id = scene.source.Id();
    scene.family = scene.source.Family();
    suite->scenes.push_back(scene);
  }
}

Suite MixedSuite() {
  Suite suite;
  suite.name = "throughput";
  suite.seed = 1;
  suite.repetitions = 2;
  suite.time_limit_s = 20.0;
  suite.keep_traces = false;
  AddScenes(
      {"gen:forest:seed=0:length=6,width=4,height=3", "gen:room:seed=0:length=6,width=5,boxes=8",
       "gen:u_trap:seed=0:width=3,depth=2,base_distance=4"},
      &suite);
  for (const char* type : {"orm", "potential_field", "straight"}) {
    suite.avoiders.push_back(SuiteAvoider{type, type, {}});
  }
  SuiteVariant variant;
  variant.name = "coarse";
  variant.resolution_deg = 6.0;
  suite.variants.push_back(variant);
  return suite;
}

Suite OrmFullSensorSuite() {
  Suite suite;
  suite.name = "orm_full_sensor";
  suite.seed = 1;
  suite.time_limit_s = 30.0;
  suite.keep_traces = false;
  std::vector<std::string> sources;
  for (int seed = 0; seed < 4; ++seed) {
    for (const bench::ClosedScene& scene : bench::kClosedScenes) {
      sources.push_back(bench::ClosedSceneSource(scene, seed));
    }
  }
  AddScenes(sources, &suite);
  suite.avoiders.push_back(SuiteAvoider{"orm", "orm", {}});
  SuiteVariant variant;
  variant.name = "full";
  variant.resolution_deg = 3.0;  // the thesis' grid, the scenes' default
  suite.variants.push_back(variant);
  return suite;
}

void RunThroughput(benchmark::State& state, const Suite& suite) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("oabench_suite_bench_" + std::to_string(::getpid()));
  std::ostringstream quiet;
  // Untimed warm-up: the reference plans then come from the cache for every measured run.
  {
    std::filesystem::remove_all(dir);
    SuiteRunOptions warm_up;
    warm_up.out_dir = dir.string();
    warm_up.jobs = 2;
    warm_up.progress = false;
    warm_up.log = &quiet;
    RunSuite(suite, warm_up);
  }
  double episodes = 0.0, simulated_s = 0.0, wall_s = 0.0;
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    SuiteRunOptions options;
    options.out_dir = dir.string();
    options.jobs = static_cast<int>(state.range(0));
    options.progress = false;
    options.log = &quiet;
    const SuiteRunResult result = RunSuite(suite, options);
    episodes += static_cast<double>(result.ran);
    simulated_s += result.simulated_time_s;
    wall_s += result.wall_time_s;
  }
  std::filesystem::remove_all(dir);
  state.counters["episodes_per_min"] = episodes / wall_s * 60.0;
  state.counters["sim_s_per_wall_s"] = simulated_s / wall_s;
  state.counters["sim_s_per_wall_s_per_job"] = simulated_s / wall_s / state.range(0);
  state.counters["episodes"] = episodes / static_cast<double>(state.iterations());
}

void BM_SuiteThroughput(benchmark::State& state) { RunThroughput(state, MixedSuite()); }
BENCHMARK(BM_SuiteThroughput)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

void BM_OrmFullSensorThroughput(benchmark::State& state) {
  RunThroughput(state, OrmFullSensorSuite());
}
BENCHMARK(BM_OrmFullSensorThroughput)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace oabench

BENCHMARK_MAIN();
