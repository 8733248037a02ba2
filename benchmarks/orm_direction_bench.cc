// The ORM direction stage alone (DirectionSolver::Solve), on the sector points of the benchmark
// scenes (benchmarks/bench_inputs.h) with the target the avoider itself selects there, so that
// the figures are those of the stage inside OrmAvoider::Step(). Argument 0: the cluttered 3 deg
// scan; -1: the tight box. allocs_per_iter counts heap allocations in steady state (0 expected).
// Figures: algorithms/orm/README.md, "What it costs now".
//   build/benchmarks/orm_direction_bench

#include <benchmark/benchmark.h>

#include <algorithm>

#include "algorithms/avoider.h"
#include "algorithms/orm/direction_solver.h"
#include "algorithms/orm/orm_avoider.h"
#include "algorithms/orm/sector_matrix.h"
#include "benchmarks/bench_inputs.h"

namespace oabench::orm {
namespace {

void BM_DirectionStage(benchmark::State& state) {
  const auto& points = bench::Input(static_cast<int>(state.range(0)));
  // The avoider's own target on this input (sub goal or goal).
  OrmAvoider avoider;
  avoider.Reset();
  AvoiderInput input;
  input.points_R = points;
  input.goal_R = bench::kGoal;
  AvoiderOutput output;
  avoider.Step(input, &output);
  const Eigen::Vector3d target_R = avoider.selection().target_R;
  SectorMatrix sectors;
  sectors.Build(points);
  DirectionSolver solver;
  DirectionSolution solution;
  solver.Solve(sectors.points(), target_R, bench::kR, 0.6, &solution);  // warm-up
  const long long before = g_allocations.load();
  long long iterations = 0;
  for (auto _ : state) {
    solver.Solve(sectors.points(), target_R, bench::kR, 0.6, &solution);
    benchmark::DoNotOptimize(solution.direction_R.data());
    ++iterations;
  }
  state.counters["allocs_per_iter"] =
      static_cast<double>(g_allocations.load() - before) / std::max<long long>(1, iterations);
  state.counters["case"] = solution.case_number;
  state.counters["points"] = solution.used_points;
  state.counters["free"] = solution.free_directions_exist;
}
BENCHMARK(BM_DirectionStage)->Name("BM_DirectionStage/scan")->Arg(0);
BENCHMARK(BM_DirectionStage)->Name("BM_DirectionStage/tight_box")->Arg(-1);

}  // namespace
}  // namespace oabench::orm

BENCHMARK_MAIN();
