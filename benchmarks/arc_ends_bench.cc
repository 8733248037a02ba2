// The ends of arcs on a circle, as ArcOptimum needs them for every cone that cuts the circle
// (algorithms/orm/PERFORMANCE-HISTORY.md, "Arc ends without trigonometry"): the centre direction c
// = (a, b) and cos h = t of each arc in, a sortable key of both ends out.
// - BM_ArcEndsByAngles: the angles, atan2(b, a) -+ acos(t), as ArcOptimum computed them before.
// - BM_ArcEndsByPseudoAngles: the end directions (ArcEnds) and their PseudoAngle, as it does now.
// 4096 seeded arcs per iteration; items_per_second counts arcs.
//   build/benchmarks/arc_ends_bench

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "algorithms/orm/pseudo_angle.h"

namespace oabench::orm {
namespace {

struct Arc {
  Eigen::Vector2d centre;
  double cos_half;
};

const std::vector<Arc>& Arcs() {
  static const std::vector<Arc> arcs = [] {
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<Arc> out(4096);
    for (Arc& arc : out) {
      arc.centre = Eigen::Vector2d(unit(rng), unit(rng));
      arc.cos_half = unit(rng);
    }
    return out;
  }();
  return arcs;
}

void BM_ArcEndsByAngles(benchmark::State& state) {
  const std::vector<Arc>& arcs = Arcs();
  std::vector<double> keys(2 * arcs.size());
  for (auto _ : state) {
    for (size_t i = 0; i < arcs.size(); ++i) {
      const double centre = std::atan2(arcs[i].centre.y(), arcs[i].centre.x());
      const double half = std::acos(arcs[i].cos_half);
      keys[2 * i] = centre - half;
      keys[2 * i + 1] = centre + half;
    }
    benchmark::DoNotOptimize(keys.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(arcs.size()));
}
BENCHMARK(BM_ArcEndsByAngles);

void BM_ArcEndsByPseudoAngles(benchmark::State& state) {
  const std::vector<Arc>& arcs = Arcs();
  std::vector<double> keys(2 * arcs.size());
  for (auto _ : state) {
    for (size_t i = 0; i < arcs.size(); ++i) {
      Eigen::Vector2d lo, hi;
      ArcEnds(arcs[i].centre, arcs[i].cos_half, &lo, &hi);
      keys[2 * i] = PseudoAngle(lo);
      keys[2 * i + 1] = PseudoAngle(hi);
    }
    benchmark::DoNotOptimize(keys.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(arcs.size()));
}
BENCHMARK(BM_ArcEndsByPseudoAngles);

}  // namespace
}  // namespace oabench::orm

BENCHMARK_MAIN();
