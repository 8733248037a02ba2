#include "algorithms/vfh3d/polar_grid.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

namespace oabench::vfh3d {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

PolarGrid::PolarGrid(double cell_size_deg)
    : elevations_(static_cast<int>(std::lround(180.0 / cell_size_deg))),
      azimuths_(2 * elevations_),
      step_rad_(kPi / elevations_) {
  directions_.resize(size());
  sin_elevation_.resize(elevations_);
  cos_elevation_.resize(elevations_);
  for (int e = 0; e < elevations_; ++e) {
    const double elevation = -kPi / 2 + (e + 0.5) * step_rad_;
    sin_elevation_[e] = std::sin(elevation);
    cos_elevation_[e] = std::cos(elevation);
    for (int a = 0; a < azimuths_; ++a) {
      const double azimuth = -kPi + (a + 0.5) * step_rad_;
      directions_[Index(e, a)] = {cos_elevation_[e] * std::cos(azimuth),
                                  cos_elevation_[e] * std::sin(azimuth), sin_elevation_[e]};
    }
  }
  edge_angle_rad_.assign(static_cast<size_t>(elevations_) * 9, 0.0);
  for (int e = 0; e < elevations_; ++e) {
    for (int de = -1; de <= 1; ++de) {
      if (e + de < 0 || e + de >= elevations_) continue;
      for (int da = -1; da <= 1; ++da) {
        const int from = Index(e, 0);
        const int to = Index(e + de, (da + azimuths_) % azimuths_);
        edge_angle_rad_[e * 9 + (de + 1) * 3 + da + 1] = Angle(from, to);
      }
    }
  }
  pole_angle_rad_ = Angle(Index(0, 0), Index(0, azimuths_ / 2));
  heap_.reserve(static_cast<size_t>(size()) * 10);
}

int PolarGrid::CellOf(const Eigen::Vector3d& direction) const {
  const double elevation = std::atan2(direction.z(), direction.head<2>().norm());
  const double azimuth = std::atan2(direction.y(), direction.x());
  const int e = std::clamp(static_cast<int>(std::floor((elevation + kPi / 2) / step_rad_)), 0,
                           elevations_ - 1);
  const int a =
      std::clamp(static_cast<int>(std::floor((azimuth + kPi) / step_rad_)), 0, azimuths_ - 1);
  return Index(e, a);
}

double PolarGrid::Angle(int a, int b) const {
  return std::acos(std::clamp(directions_[a].dot(directions_[b]), -1.0, 1.0));
}

void PolarGrid::AddCone(const Eigen::Vector3d& u, double half_angle_rad, double magnitude,
                        std::span<double> histogram) const {
  const double elevation_p = std::atan2(u.z(), u.head<2>().norm());
  const double azimuth_p = std::atan2(u.y(), u.x());
  const double sin_p = std::sin(elevation_p);
  const double cos_p = std::cos(elevation_p);
  const double cos_half = std::cos(half_angle_rad);
  // Rows whose centre elevation lies within the cone's elevation span.
  const int e_lo = std::max(
      0, static_cast<int>(std::ceil((elevation_p - half_angle_rad + kPi / 2) / step_rad_ - 0.5)));
  const int e_hi = std::min(
      elevations_ - 1,
      static_cast<int>(std::floor((elevation_p + half_angle_rad + kPi / 2) / step_rad_ - 0.5)));
  for (int e = e_lo; e <= e_hi; ++e) {
    // Centres of row e at azimuth offset dphi satisfy, on the cone,
    // cos(angle) = sin_e sin_p + cos_e cos_p cos(dphi) >= cos_half.
    const double denominator = cos_elevation_[e] * cos_p;
    double reach_rad;  // largest |dphi| inside the cone
    if (denominator < 1e-12) {
      if (sin_elevation_[e] * sin_p < cos_half) continue;
      reach_rad = kPi;
    } else {
      const double c = (cos_half - sin_elevation_[e] * sin_p) / denominator;
      if (c > 1.0) continue;
      reach_rad = c <= -1.0 ? kPi : std::acos(c);
    }
    // Cells a with |centre(a) - azimuth_p| <= reach, centre(a) = -pi + (a + 1/2) step.
    const int a_lo = static_cast<int>(std::ceil((azimuth_p - reach_rad + kPi) / step_rad_ - 0.5));
    int a_hi = static_cast<int>(std::floor((azimuth_p + reach_rad + kPi) / step_rad_ - 0.5));
    if (a_hi - a_lo + 1 >= azimuths_) a_hi = a_lo + azimuths_ - 1;
    double* row = histogram.data() + static_cast<size_t>(e) * azimuths_;
    for (int a = a_lo; a <= a_hi; ++a) row[((a % azimuths_) + azimuths_) % azimuths_] += magnitude;
  }
}

void PolarGrid::Clearance(std::span<const std::uint8_t> blocked, std::span<double> clearance_rad) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  heap_.clear();
  for (int k = 0; k < size(); ++k) {
    clearance_rad[k] = blocked[k] ? 0.0 : kInf;
    if (blocked[k]) heap_.push_back({0.0, k});
  }
  // Min-heap on distance (std::greater on the pair).
  const auto later = std::greater<std::pair<double, int>>();
  std::make_heap(heap_.begin(), heap_.end(), later);
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    // Plain variables, not a structured binding: clang 14 cannot capture those in the lambda.
    const double distance = heap_.back().first;
    const int cell = heap_.back().second;
    heap_.pop_back();
    if (distance > clearance_rad[cell]) continue;
    ForEachNeighbour(cell, [&](int next, double angle_rad) {
      const double candidate = distance + angle_rad;
      if (candidate < clearance_rad[next]) {
        clearance_rad[next] = candidate;
        heap_.push_back({candidate, next});
        std::push_heap(heap_.begin(), heap_.end(), later);
      }
    });
  }
}

}  // namespace oabench::vfh3d
