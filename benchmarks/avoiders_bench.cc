// Step() of every registered avoider on the inputs of orm_bench (benchmarks/bench_inputs.h), so
// one run prints them side by side: the full 3 deg scan of the seeded cluttered scene (floor,
// ceiling, a wall, 40 boxes) and raw clouds of 1k, 10k and 100k points on the same boxes. MRPT gets
// the same 3D points and cut their horizontal slice inside Step(), so they run on the matching
// horizontal scan (counter slice_points). allocs_per_iter counts heap allocations per Step() in
// steady state. Figures: README.md, "Speed".
//   build/benchmarks/avoiders_bench
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "algorithms/registry.h"
#include "benchmarks/bench_inputs.h"

namespace oabench {
namespace {

using bench::Input;
using bench::kGoal;

void BM_AvoiderStep(benchmark::State& state, std::string_view avoider_name) {
  const std::vector<Eigen::Vector3d>& points = Input(static_cast<int>(state.range(0)));
  std::unique_ptr<Avoider> avoider = CreateAvoider(avoider_name);
  avoider->Reset();
  AvoiderInput input;
  input.points_R = points;
  input.goal_R = kGoal;
  AvoiderOutput output;
  avoider->Step(input, &output);  // warm-up: buffers reach their steady-state size
  const long long before = g_allocations.load();
  long long iterations = 0;
  for (auto _ : state) {
    avoider->Step(input, &output);
    benchmark::DoNotOptimize(output.direction_R.data());
    ++iterations;
  }
  state.counters["allocs_per_iter"] =
      static_cast<double>(g_allocations.load() - before) / std::max<long long>(1, iterations);
  state.counters["points"] = static_cast<double>(points.size());
  for (const DebugField& field : output.debug) {
    if (std::string_view(field.name) == "slice_points")
      state.counters["slice_points"] = field.value;
  }
  state.SetLabel("status=" + std::string(ToString(output.status)));
}

int RegisterAll() {
  for (const AvoiderEntry& entry : AvoiderRegistry()) {
    const std::string name = "BM_AvoiderStep/" + std::string(entry.name);
    benchmark::RegisterBenchmark((name + "/scan").c_str(), BM_AvoiderStep, entry.name)
        ->Arg(0)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(name.c_str(), BM_AvoiderStep, entry.name)
        ->Arg(1000)
        ->Arg(10000)
        ->Arg(100000)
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
