// ORM stage benchmarks (Google Benchmark). Every stage apart and the whole `orm` avoider's
// Step(), each on the full 3 deg scan of the cluttered synthetic scene (`BM_X/scan/0`, or
// `BM_X/0` for BM_TunnelChecksOfOneSelection, BM_Select and BM_DirectionSolve), on 1k, 10k and
// 100k raw points of that scene (`BM_X/1000` ...; ->Complexity(oN) over the raw point count: the
// stages after the sector matrix see its occupied sectors only, so they flatten out) and, where
// it is the worst case, on the tight box (`BM_X/tight_box/-1`, or `BM_X/-1` for those three).
// Figures: algorithms/orm/README.md, "What it costs now"; the front's in README-selector.md.
//   build/benchmarks/orm_bench --benchmark_filter=BM_AvoiderStep
//   BM_SectorMatrixBuild           sector matrix (spec section 1)
//   BM_CandidateGeneration         sub goal candidates, full ordered and merged list (step 1)
//   BM_TunnelPrepare               the tunnel checker's spatial hash of one step
//   BM_TunnelChecksOfOneSelection  the Appendix A checks one selection runs (goal, then the tried
//                                  candidates), without the hash and the candidates
//   BM_Select                      the whole selection (hash, goal check, candidates, checks)
//   BM_BuildAndSelect              the front of the ORM: sector matrix + selection
//   BM_DirectionSolve              the direction stage: constraints, subspaces and combination
//   BM_AvoiderStep                 the whole Step()
// A global operator new counter reports the heap allocations per iteration in steady state
// (allocs_per_iter; it should be 0 everywhere).

#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "algorithms/avoider.h"
#include "algorithms/orm/direction_solver.h"
#include "algorithms/orm/orm_avoider.h"
#include "algorithms/orm/sector_matrix.h"
#include "algorithms/orm/subgoal_selector.h"
#include "algorithms/orm/tunnel_check.h"
#include "benchmarks/bench_inputs.h"

namespace oabench::orm {
namespace {

using bench::Input;
using bench::kGoal;
using bench::kR;

// Runs body in the timed loop and reports the allocations of the timed iterations.
template <typename Body>
void Timed(benchmark::State& state, Body body) {
  body();  // warm-up: buffers reach their steady-state size
  const long long before = g_allocations.load();
  long long iterations = 0;
  for (auto _ : state) {
    body();
    ++iterations;
  }
  state.counters["allocs_per_iter"] =
      static_cast<double>(g_allocations.load() - before) / std::max<long long>(1, iterations);
}

// Registers 1k, 10k and 100k raw points with a complexity fit over the point count, and the scan
// (argument 0) under its own name, outside the fit.
void RawAndScan(benchmark::internal::Benchmark* b) {
  b->Arg(1000)->Arg(10000)->Arg(100000)->Complexity(benchmark::oN);
}

// Argument 0 is the full 3 deg scan of the cluttered scene, -1 the tight box, others raw cloud
// sizes.
void BM_SectorMatrixBuild(benchmark::State& state) {
  const auto& points = Input(static_cast<int>(state.range(0)));
  SectorMatrix sectors;
  Timed(state, [&] {
    sectors.Build(points);
    benchmark::DoNotOptimize(sectors.points().data());
  });
  state.counters["sector_points"] = static_cast<double>(sectors.points().size());
  state.SetComplexityN(static_cast<int64_t>(points.size()));
}
BENCHMARK(BM_SectorMatrixBuild)->Arg(1000)->Arg(10000)->Arg(100000)->Complexity(benchmark::oN);
BENCHMARK(BM_SectorMatrixBuild)->Name("BM_SectorMatrixBuild/scan")->Arg(0);

void BM_CandidateGeneration(benchmark::State& state) {
  const auto& points = Input(static_cast<int>(state.range(0)));
  SectorMatrix sectors;
  sectors.Build(points);
  SubgoalSelector selector;
  Timed(state, [&] { selector.GenerateCandidates(sectors, kGoal, kR); });
  state.counters["candidates"] = static_cast<double>(selector.candidates().size());
  state.counters["raw_candidates"] = selector.raw_candidate_count();
  state.SetComplexityN(static_cast<int64_t>(points.size()));
}
BENCHMARK(BM_CandidateGeneration)->Apply(RawAndScan);
BENCHMARK(BM_CandidateGeneration)->Name("BM_CandidateGeneration/scan")->Arg(0);

void BM_TunnelPrepare(benchmark::State& state) {
  const auto& points = Input(static_cast<int>(state.range(0)));
  SectorMatrix sectors;
  sectors.Build(points);
  TunnelChecker checker;
  Timed(state, [&] { checker.Prepare(sectors.points(), kR); });
  state.SetComplexityN(static_cast<int64_t>(points.size()));
}
BENCHMARK(BM_TunnelPrepare)->Apply(RawAndScan);
BENCHMARK(BM_TunnelPrepare)->Name("BM_TunnelPrepare/scan")->Arg(0);

// The tunnel checks of one selection (goal then candidates up to the first POSITIVE), without
// the hash build and the candidate generation.
void BM_TunnelChecksOfOneSelection(benchmark::State& state) {
  const auto& points = Input(static_cast<int>(state.range(0)));
  SectorMatrix sectors;
  sectors.Build(points);
  SubgoalSelector selector;
  TargetSelection selection;
  selector.Select(sectors, kGoal, kR, &selection);
  TunnelChecker checker;
  checker.Prepare(sectors.points(), kR);
  const int tried = selector.tried_count();
  Timed(state, [&] {
    bool any = checker.IsReachable(kGoal);
    for (int k = 0; k < tried; ++k) any |= checker.IsReachable(selector.candidates()[k]);
    benchmark::DoNotOptimize(any);
  });
  state.counters["tunnel_checks"] = selection.tunnel_checks;
  state.counters["candidates"] = selection.candidates;
  state.SetComplexityN(static_cast<int64_t>(points.size()));
}
BENCHMARK(BM_TunnelChecksOfOneSelection)->Apply(RawAndScan);
BENCHMARK(BM_TunnelChecksOfOneSelection)->Arg(0)->Arg(-1);

void BM_Select(benchmark::State& state) {
  const auto& points = Input(static_cast<int>(state.range(0)));
  SectorMatrix sectors;
  sectors.Build(points);
  SubgoalSelector selector;
  TargetSelection selection;
  Timed(state, [&] { selector.Select(sectors, kGoal, kR, &selection); });
  state.counters["tunnel_checks"] = selection.tunnel_checks;
  state.counters["kind"] = static_cast<double>(selection.kind);
  state.SetComplexityN(static_cast<int64_t>(points.size()));
}
BENCHMARK(BM_Select)->Apply(RawAndScan);
BENCHMARK(BM_Select)->Arg(0)->Arg(-1);

// Sector matrix build and selection from raw points.
void BM_BuildAndSelect(benchmark::State& state) {
  const auto& points = Input(static_cast<int>(state.range(0)));
  SectorMatrix sectors;
  SubgoalSelector selector;
  TargetSelection selection;
  Timed(state, [&] {
    sectors.Build(points);
    selector.Select(sectors, kGoal, kR, &selection);
  });
  state.SetComplexityN(static_cast<int64_t>(points.size()));
}
BENCHMARK(BM_BuildAndSelect)->Apply(RawAndScan);
BENCHMARK(BM_BuildAndSelect)->Name("BM_BuildAndSelect/scan")->Arg(0);
BENCHMARK(BM_BuildAndSelect)->Name("BM_BuildAndSelect/tight_box")->Arg(-1);

// The direction stage alone (constraints, subspaces, combination) on the sector points of the
// scan (0), the tight box (-1) and the raw clouds. The target is the goal here (no selection),
// so the figures stay comparable with the earlier ones algorithms/orm/PERFORMANCE-HISTORY.md cites.
void BM_DirectionSolve(benchmark::State& state) {
  const auto& points = Input(static_cast<int>(state.range(0)));
  SectorMatrix sectors;
  sectors.Build(points);
  DirectionSolver solver;
  DirectionSolution solution;
  Timed(state, [&] {
    solver.Solve(sectors.points(), kGoal, kR, 0.6, &solution);
    benchmark::DoNotOptimize(solution.direction_R.data());
  });
  state.counters["case"] = solution.case_number;
  state.counters["points"] = solution.used_points;
  state.counters["shape_cones"] = solver.shape_cone_count();
  state.SetComplexityN(static_cast<int64_t>(points.size()));
}
BENCHMARK(BM_DirectionSolve)->Apply(RawAndScan);
BENCHMARK(BM_DirectionSolve)->Arg(0)->Arg(-1);

// The whole `orm` avoider (ORM-B's direction stage included).
void BM_AvoiderStep(benchmark::State& state) {
  const auto& points = Input(static_cast<int>(state.range(0)));
  OrmAvoider avoider;
  avoider.Reset();
  AvoiderInput input;
  input.points_R = points;
  input.goal_R = kGoal;
  AvoiderOutput output;
  Timed(state, [&] {
    avoider.Step(input, &output);
    benchmark::DoNotOptimize(output.direction_R.data());
  });
  state.counters["case"] = avoider.solution().case_number;
  // One more than BM_Select's: from the second step on, the sub goal kept from the previous
  // step is checked too (keep_subgoal).
  state.counters["tunnel_checks"] = avoider.selection().tunnel_checks;
  // Cones the boundary search kept, of all (algorithms/orm/README.md, "Covered cones").
  int cones = 0, kept_cones = 0;
  for (int g = 0; g < 4; ++g) {
    cones += avoider.solution().point_count[g];
    kept_cones += avoider.solution().boundary_cone_count[g];
  }
  state.counters["kept_cones"] = cones > 0 ? static_cast<double>(kept_cones) / cones : 0.0;
  state.SetComplexityN(static_cast<int64_t>(points.size()));
}
BENCHMARK(BM_AvoiderStep)->Apply(RawAndScan);
BENCHMARK(BM_AvoiderStep)->Name("BM_AvoiderStep/scan")->Arg(0);
BENCHMARK(BM_AvoiderStep)->Name("BM_AvoiderStep/tight_box")->Arg(-1);

}  // namespace
}  // namespace oabench::orm

BENCHMARK_MAIN();
