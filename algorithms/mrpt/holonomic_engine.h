#pragma once

// The seam between the MRPT adapters and MRPT itself, in plain data. MRPT's holonomic methods
// run in a module loaded on first use (liboabench_mrpt_engine.so, built from
// mrpt_engine_module.cc), not in every program: linking MRPT pulls in about 150 libraries
// (OpenCV, GDAL, ...) whose loading made every oabench process and every test start take about
// 0.2 s; most of them never run an MRPT avoider.

#include <memory>
#include <span>

namespace oabench::mrpt_adapter {

// CHolonomicND::TOptions, one for one.
struct NdOptions {
  double factor_weights[4] = {0, 0, 0, 0};
  double wide_gap_size_percent = 0;
  double max_sector_dist_for_d2_percent = 0;
  double risk_evaluation_sectors_percent = 0;
  double risk_evaluation_distance = 0;
  double too_close_obstacle = 0;
  double target_slow_approaching_distance = 0;
};

// CHolonomicVFF::TOptions, one for one.
struct VffOptions {
  double target_slow_approaching_distance = 0;
  double target_attractive_force = 0;
};

// One `navigate()` call's answer, and what ND's log record says about it.
struct EngineAnswer {
  double direction_rad = 0;  // NavOutput::desiredDirection
  double speed = 0;          // NavOutput::desiredSpeed
  bool has_nd_log = false;   // the fields below are set
  int situation = 0;         // CLogFileRecord_ND::situation
  int selected_sector = -1;
  int gaps = 0;
  bool no_way_found = false;  // situation == SITUATION_NO_WAY_FOUND
};

// One MRPT method object (it keeps ND's hysteresis between calls).
class HolonomicEngine {
 public:
  virtual ~HolonomicEngine() = default;
  // `obstacles`: the normalised polar scan; the target in scan units, at most 1 from the centre;
  // unit speed and obstacle range.
  virtual void Navigate(std::span<const double> obstacles, double target_x, double target_y,
                        EngineAnswer* answer) = 0;
};

// What the module exports (oabench_mrpt_engine_module() returns it). kVersion changes whenever
// this header does, so that a stale module is refused, not misread.
struct EngineModule {
  static constexpr int kVersion = 1;
  int version = kVersion;
  HolonomicEngine* (*make_nd)(const NdOptions& options) = nullptr;
  HolonomicEngine* (*make_vff)(const VffOptions& options) = nullptr;
  NdOptions (*nd_defaults)() = nullptr;  // those of a directly constructed CHolonomicND
  VffOptions (*vff_defaults)() = nullptr;
};

// The module, loaded once (thread-safe) from the path the build compiled in, or from
// $OABENCH_MRPT_ENGINE when set. When it cannot be loaded: an InputError naming the variable and
// the file (from the variable), else std::runtime_error naming the file.
const EngineModule& LoadEngineModule();

inline std::unique_ptr<HolonomicEngine> MakeNdEngine(const NdOptions& options) {
  return std::unique_ptr<HolonomicEngine>(LoadEngineModule().make_nd(options));
}
inline std::unique_ptr<HolonomicEngine> MakeVffEngine(const VffOptions& options) {
  return std::unique_ptr<HolonomicEngine>(LoadEngineModule().make_vff(options));
}

}  // namespace oabench::mrpt_adapter
