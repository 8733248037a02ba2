// One closed-loop control step (scan, avoider, motion law, integration with FCL checks) per
// registered avoider, on a seeded cluttered scene. Figures: README.md, "Speed".
//   build/benchmarks/episode_step_bench
#include <benchmark/benchmark.h>

#include <random>

#include "algorithms/registry.h"
#include "environments/random_draws.h"
#include "experiments/episode_runner.h"

namespace oabench {
namespace {

// 200 seeded random primitives in a 20 m cube around the start, none within 2 m of the start
// or the goal, so that episodes run for a while.
Scene ClutteredScene() {
  Scene scene;
  scene.name = "bench-clutter";
  scene.start_position_W = {-8, 0, 0};
  scene.goal_position_W = {8, 0, 0};
  scene.start_heading_W = {1, 0, 0};
  scene.bounds_W =
      Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-10), Eigen::Vector3d::Constant(10));
  scene.time_limit_s = 1e9;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> coordinate(-10, 10);
  std::uniform_real_distribution<double> size(0.2, 1.0);
  std::uniform_int_distribution<int> kind(0, 2);
  while (scene.obstacles.size() < 200) {
    const Eigen::Vector3d center = DrawLastFirst<3>([&](int) { return coordinate(rng); });
    if ((center - scene.start_position_W).norm() < 2.5 ||
        (center - scene.goal_position_W).norm() < 2.5)
      continue;
    // Filled in place: moving a local Obstacle trips a false -Wmaybe-uninitialized in GCC 12.
    Obstacle& obstacle = scene.obstacles.emplace_back();
    obstacle.X_WB.translation() = center;
    const int shape = kind(rng);
    if (shape == 0) {
      obstacle.shape.emplace<BoxShape>(DrawLastFirst<3>([&](int) { return size(rng); }));
    } else if (shape == 1) {
      obstacle.shape.emplace<SphereShape>(size(rng) / 2);
    } else {
      const double height_m = 2 * size(rng);  // drawn first, as gcc did
      obstacle.shape.emplace<CylinderShape>(size(rng) / 2, height_m);
    }
  }
  return scene;
}

void BM_ClosedLoopStep(benchmark::State& state, std::string_view avoider_name) {
  SimulatedWorld world(ClutteredScene());
  std::unique_ptr<Avoider> avoider = CreateAvoider(avoider_name);
  auto simulation = std::make_unique<EpisodeSimulation>(world, *avoider, EpisodeOptions{});
  std::int64_t restarts = 0;
  for (auto _ : state) {
    if (simulation->done()) {
      state.PauseTiming();
      simulation = std::make_unique<EpisodeSimulation>(world, *avoider, EpisodeOptions{});
      ++restarts;
      state.ResumeTiming();
    }
    simulation->Step();
  }
  state.counters["restarts"] = static_cast<double>(restarts);
}

int RegisterAll() {
  for (const AvoiderEntry& entry : AvoiderRegistry()) {
    benchmark::RegisterBenchmark(("BM_ClosedLoopStep/" + std::string(entry.name)).c_str(),
                                 BM_ClosedLoopStep, entry.name)
        ->Unit(benchmark::kMicrosecond);
  }
  return 0;
}

}  // namespace
}  // namespace oabench

int main(int argc, char** argv) {
  oabench::RegisterAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
