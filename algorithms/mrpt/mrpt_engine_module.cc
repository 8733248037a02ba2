// The module liboabench_mrpt_engine.so: MRPT's holonomic methods behind holonomic_engine.h. The
// only file that includes MRPT headers outside benchmarks/; it uses nothing else of oabench.

#include <mrpt/nav/holonomic/CHolonomicND.h>
#include <mrpt/nav/holonomic/CHolonomicVFF.h>

#include <stdexcept>
#include <string>

#include "algorithms/mrpt/holonomic_engine.h"

namespace oabench::mrpt_adapter {
namespace {

using Method = mrpt::nav::CAbstractHolonomicReactiveMethod;

// Each NdOptions field with its CHolonomicND::TOptions field: the one list both directions use
// (`t.factorWeights` must hold 4 values).
template <class O, class T, class F>
void ForEachNdOption(O& o, T& t, F&& pair) {
  for (int i = 0; i < 4; ++i) pair(o.factor_weights[i], t.factorWeights[i]);
  pair(o.wide_gap_size_percent, t.WIDE_GAP_SIZE_PERCENT);
  pair(o.max_sector_dist_for_d2_percent, t.MAX_SECTOR_DIST_FOR_D2_PERCENT);
  pair(o.risk_evaluation_sectors_percent, t.RISK_EVALUATION_SECTORS_PERCENT);
  pair(o.risk_evaluation_distance, t.RISK_EVALUATION_DISTANCE);
  pair(o.too_close_obstacle, t.TOO_CLOSE_OBSTACLE);
  pair(o.target_slow_approaching_distance, t.TARGET_SLOW_APPROACHING_DISTANCE);
}

// Runs `method.navigate()` with unit speed and obstacle range; the buffers are kept between
// calls.
class Navigation {
 public:
  void Run(Method& method, std::span<const double> obstacles, double target_x, double target_y,
           EngineAnswer* answer) {
    input_.obstacles.assign(obstacles.begin(), obstacles.end());
    input_.targets.resize(1);
    input_.targets[0] = mrpt::math::TPoint2D(target_x, target_y);
    input_.maxRobotSpeed = 1.0;
    input_.maxObstacleDist = 1.0;
    input_.clearance = nullptr;
    method.navigate(input_, output_);
    *answer = EngineAnswer{};
    answer->direction_rad = output_.desiredDirection;
    answer->speed = output_.desiredSpeed;
  }
  const Method::NavOutput& output() const { return output_; }

 private:
  Method::NavInput input_;
  Method::NavOutput output_;
};

class NdEngine final : public HolonomicEngine {
 public:
  explicit NdEngine(const NdOptions& o) {
    // Constructed directly: that gives MRPT's default options (initialize() on an empty config
    // throws), which are then overwritten field by field.
    nd_.options.factorWeights.assign(4, 0.0);
    ForEachNdOption(o, nd_.options, [](const double& ours, double& library) { library = ours; });
  }
  void Navigate(std::span<const double> obstacles, double target_x, double target_y,
                EngineAnswer* answer) override {
    navigation_.Run(nd_, obstacles, target_x, target_y, answer);
    if (const auto* log = dynamic_cast<const mrpt::nav::CLogFileRecord_ND*>(
            navigation_.output().logRecord.get())) {
      answer->has_nd_log = true;
      answer->situation = static_cast<int>(log->situation);
      answer->selected_sector = log->selectedSector;
      answer->gaps = static_cast<int>(log->gaps_ini.size());
      answer->no_way_found = log->situation == mrpt::nav::CHolonomicND::SITUATION_NO_WAY_FOUND;
    }
  }

 private:
  mrpt::nav::CHolonomicND nd_;
  Navigation navigation_;
};

class VffEngine final : public HolonomicEngine {
 public:
  explicit VffEngine(const VffOptions& o) {
    vff_.options.TARGET_SLOW_APPROACHING_DISTANCE = o.target_slow_approaching_distance;
    vff_.options.TARGET_ATTRACTIVE_FORCE = o.target_attractive_force;
  }
  void Navigate(std::span<const double> obstacles, double target_x, double target_y,
                EngineAnswer* answer) override {
    navigation_.Run(vff_, obstacles, target_x, target_y, answer);
  }

 private:
  mrpt::nav::CHolonomicVFF vff_;
  Navigation navigation_;
};

NdOptions NdDefaults() {
  const mrpt::nav::CHolonomicND nd;
  const auto& o = nd.options;
  if (o.factorWeights.size() != 4) {
    throw std::logic_error("mrpt_nd: CHolonomicND has " + std::to_string(o.factorWeights.size()) +
                           " factor weights, the adapter expects 4");
  }
  NdOptions d;
  ForEachNdOption(d, o, [](double& ours, const double& library) { ours = library; });
  return d;
}

VffOptions VffDefaults() {
  const mrpt::nav::CHolonomicVFF vff;
  return {vff.options.TARGET_SLOW_APPROACHING_DISTANCE, vff.options.TARGET_ATTRACTIVE_FORCE};
}

HolonomicEngine* MakeNd(const NdOptions& options) { return new NdEngine(options); }
HolonomicEngine* MakeVff(const VffOptions& options) { return new VffEngine(options); }

const EngineModule kModule{EngineModule::kVersion, &MakeNd, &MakeVff, &NdDefaults, &VffDefaults};

}  // namespace
}  // namespace oabench::mrpt_adapter

extern "C" __attribute__((visibility("default"))) const oabench::mrpt_adapter::EngineModule*
oabench_mrpt_engine_module() {
  return &oabench::mrpt_adapter::kModule;
}
