// The machine's yardstick: MRPT's own 2D Nearness Diagram (mrpt::nav::CHolonomicND from
// libmrpt-nav-dev, default options) called directly on a 181-sector polar scan, without our
// adapter. Issue 3 states its ORM target against this call ("about 11 us per call on a 181-sector
// scan here"), so the ratio of this figure to 11 us says how fast the machine at hand is compared
// with the one the targets were written on. The scan is seeded clutter: normalised distances in
// [0.2, 1] with a few near "obstacle" runs, the target ahead-left at (0.8, 0.3). Figures:
// README.md, "Speed" (beside every figure there).
//   build/benchmarks/mrpt_nd_reference_bench
#include <benchmark/benchmark.h>
#include <mrpt/nav/holonomic/CHolonomicND.h>

#include <cstdint>
#include <random>
#include <vector>

namespace oabench {
namespace {

std::vector<double> ClutteredPolarScan(int sectors, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<double> scan(sectors, 1.0);
  for (int run = 0; run < 6; ++run) {
    const int start = static_cast<int>(rng() % sectors);
    const int length = 3 + static_cast<int>(rng() % 12);
    const double distance = 0.2 + 0.6 * (rng() % 1000) / 1000.0;
    for (int i = 0; i < length; ++i) scan[(start + i) % sectors] = distance;
  }
  return scan;
}

void BM_MrptNdNavigate(benchmark::State& state) {
  const int sectors = static_cast<int>(state.range(0));
  mrpt::nav::CHolonomicND nd;
  mrpt::nav::CAbstractHolonomicReactiveMethod::NavInput input;
  input.obstacles = ClutteredPolarScan(sectors, 1);
  input.targets = {mrpt::math::TPoint2D(0.8, 0.3)};
  input.maxRobotSpeed = 1.0;
  input.maxObstacleDist = 1.0;
  mrpt::nav::CAbstractHolonomicReactiveMethod::NavOutput output;
  for (auto _ : state) {
    nd.navigate(input, output);
    benchmark::DoNotOptimize(output.desiredDirection);
  }
}
BENCHMARK(BM_MrptNdNavigate)->Arg(181)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace oabench

BENCHMARK_MAIN();
