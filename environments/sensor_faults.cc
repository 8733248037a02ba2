#include "environments/sensor_faults.h"

#include <cmath>
#include <limits>
#include <string>

#include "algorithms/input_error.h"
#include "algorithms/parameters.h"
#include "environments/random_draws.h"

namespace oabench {

SensorFaultCounts& SensorFaultCounts::operator+=(const SensorFaultCounts& other) {
  nan_points += other.nan_points;
  inf_points += other.inf_points;
  spikes += other.spikes;
  empty_scans += other.empty_scans;
  return *this;
}

namespace {

void CheckProbability(const char* key, double value) {
  if (!(value >= 0.0 && value <= 1.0)) {
    throw InputError(std::string("sensor.faults.") + key + ": expected a number in [0, 1], got " +
                     FormatNumber(value));
  }
}

}  // namespace

void ValidateSensorFaultSpec(const SensorFaultSpec& spec) {
  CheckProbability("nan", spec.nan_probability);
  CheckProbability("inf", spec.inf_probability);
  CheckProbability("spike", spec.spike_probability);
  CheckProbability("empty_scan", spec.empty_scan_probability);
  if (!(std::isfinite(spec.spike_min_range_m) && spec.spike_min_range_m >= 0.0 &&
        std::isfinite(spec.spike_max_range_m) &&
        spec.spike_max_range_m >= spec.spike_min_range_m)) {
    throw InputError("sensor.faults.spike_range: expected [min, max] with 0 <= min <= max, got [" +
                     FormatNumber(spec.spike_min_range_m) + ", " +
                     FormatNumber(spec.spike_max_range_m) + "]");
  }
}

SensorFaultCounts InjectSensorFaults(const SensorFaultSpec& spec,
                                     std::span<const Eigen::Vector3d> rays_R, std::mt19937_64& rng,
                                     std::vector<Eigen::Vector3d>* points_R) {
  SensorFaultCounts counts;
  if (!spec.any()) return counts;
  if (spec.empty_scan_probability > 0.0 && Bernoulli(rng, spec.empty_scan_probability)) {
    points_R->clear();
    counts.empty_scans = 1;
    return counts;
  }
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (spec.nan_probability > 0.0 || spec.inf_probability > 0.0) {
    for (Eigen::Vector3d& p : *points_R) {
      if (spec.nan_probability > 0.0 && Bernoulli(rng, spec.nan_probability)) {
        p = Eigen::Vector3d::Constant(kNaN);
        ++counts.nan_points;
      } else if (spec.inf_probability > 0.0 && Bernoulli(rng, spec.inf_probability)) {
        // Along the point's own ray: +Inf in its largest component keeps the direction readable.
        Eigen::Index axis = 0;
        p.cwiseAbs().maxCoeff(&axis);
        p[axis] = std::copysign(kInf, p[axis]);
        ++counts.inf_points;
      }
    }
  }
  if (spec.spike_probability > 0.0) {
    for (const Eigen::Vector3d& ray : rays_R) {
      if (!Bernoulli(rng, spec.spike_probability)) continue;
      points_R->push_back(Uniform(rng, spec.spike_min_range_m, spec.spike_max_range_m) * ray);
      ++counts.spikes;
    }
  }
  return counts;
}

}  // namespace oabench
