// The ORM's Step() on the inputs it really gets in the closed generated scenes of issue 6's
// throughput target (forest, room, pillar maze; the same scenes as BM_OrmFullSensorThroughput,
// seed 0, full 3 deg sensor): one ORM episode per scene (30 s limit) is run first and every
// step's input kept; the benchmark then replays those inputs in order through one ORM avoider.
// There every one of the 7320 rays hits (floor, ceiling, walls), so this is where the suite's
// time goes, and what the open scan of orm_bench does not show. Figures: algorithms/orm/README.md,
// "What it costs now".
//   build/benchmarks/orm_closed_scene_bench
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "algorithms/orm/orm_avoider.h"
#include "benchmarks/closed_scenes.h"
#include "environments/scene_source.h"
#include "experiments/episode_runner.h"

namespace oabench {
namespace {

struct KeptInput {
  std::vector<Eigen::Vector3d> points_R;
  AvoiderInput input;  // its points_R is set when replayed
};

class InputKeeper final : public StepObserver {
 public:
  void OnStep(const AvoiderInput& input, const AvoiderOutput*, std::string_view) override {
    KeptInput& kept = inputs.emplace_back();
    kept.points_R.assign(input.points_R.begin(), input.points_R.end());
    kept.input = input;
  }
  std::vector<KeptInput> inputs;
};

const std::vector<KeptInput>& InputsOf(const std::string& source) {
  static std::map<std::string, std::unique_ptr<InputKeeper>> cache;
  std::unique_ptr<InputKeeper>& keeper = cache[source];
  if (!keeper) {
    keeper = std::make_unique<InputKeeper>();
    SimulatedWorld world(BuildScene(ParseSceneSource(source)));
    OrmAvoider avoider;
    EpisodeOptions options;
    options.time_limit_s = 30.0;
    options.observer = keeper.get();
    RunEpisode(world, avoider, options);
    for (KeptInput& kept : keeper->inputs) kept.input.points_R = kept.points_R;
  }
  return keeper->inputs;
}

void BM_OrmStepClosedScene(benchmark::State& state, std::string source) {
  const std::vector<KeptInput>& inputs = InputsOf(source);
  OrmAvoider avoider;
  avoider.Reset();
  AvoiderOutput output;
  size_t next = 0;
  double tunnel_checks = 0.0;
  double cones = 0.0, kept_cones = 0.0;
  for (auto _ : state) {
    avoider.Step(inputs[next].input, &output);
    benchmark::DoNotOptimize(output.direction_R.data());
    tunnel_checks += avoider.selection().tunnel_checks;
    for (int g = 0; g < 4; ++g) {
      cones += avoider.solution().point_count[g];
      kept_cones += avoider.solution().boundary_cone_count[g];
    }
    next = (next + 1) % inputs.size();
  }
  state.counters["steps_kept"] = static_cast<double>(inputs.size());
  state.counters["tunnel_checks"] =
      benchmark::Counter(tunnel_checks, benchmark::Counter::kAvgIterations);
  // The share of the cones the boundary search keeps (algorithms/orm/README.md, "Covered cones").
  state.counters["kept_cones"] = cones > 0.0 ? kept_cones / cones : 0.0;
}
// One benchmark per closed scene, seed 0: BM_OrmStepClosedScene/forest, /room, /pillar_maze.
[[maybe_unused]] const bool kRegistered = [] {
  for (const bench::ClosedScene& scene : bench::kClosedScenes) {
    benchmark::RegisterBenchmark((std::string("BM_OrmStepClosedScene/") + scene.generator).c_str(),
                                 BM_OrmStepClosedScene, bench::ClosedSceneSource(scene, 0))
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
}  // namespace oabench

BENCHMARK_MAIN();
