#include "algorithms/obstacle_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace oabench {

ObstacleDistanceEstimator::ObstacleDistanceEstimator(double sensor_step_rad, int cell_rays)
    : step_rad_(sensor_step_rad), cell_rays_(cell_rays) {
  if (!(sensor_step_rad > 0.0) || cell_rays < 1) {
    throw std::invalid_argument("ObstacleDistanceEstimator: expected a step > 0 and cells >= 1");
  }
  azimuth_rays_ = std::max(1, static_cast<int>(std::lround(2.0 * std::numbers::pi / step_rad_)));
  const int elevation_rays = static_cast<int>(std::lround(std::numbers::pi / step_rad_)) + 1;
  azimuth_cells_ = (azimuth_rays_ + cell_rays_ - 1) / cell_rays_;
  elevation_cells_ = (elevation_rays + cell_rays_ - 1) / cell_rays_;
  cell_start_.assign(static_cast<size_t>(azimuth_cells_) * elevation_cells_ + 1, 0);
}

double ObstacleDistanceEstimator::DistanceFromCentre(std::span<const Eigen::Vector3d> points_R) {
  double nearest_m = std::numeric_limits<double>::infinity();
  if (cell_rays_ == 1) {
    for (const Eigen::Vector3d& p : points_R) {
      const double d = p.norm();
      if (std::isfinite(d)) nearest_m = std::min(nearest_m, d);
    }
    return nearest_m;
  }
  // The ray of each point from its direction (noise moves a point along its ray only), then its
  // cell; a counting sort groups the ranges by cell.
  cell_of_point_.resize(points_R.size());
  range_of_point_m_.resize(points_R.size());
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (size_t k = 0; k < points_R.size(); ++k) {
    const Eigen::Vector3d& p = points_R[k];
    const double d = p.norm();
    range_of_point_m_[k] = d;
    if (!std::isfinite(d) || d <= 0.0) {
      cell_of_point_[k] = -1;
      continue;
    }
    const double azimuth = std::atan2(p.y(), p.x());
    const double elevation = std::asin(std::clamp(p.z() / d, -1.0, 1.0));
    int i = static_cast<int>(std::lround((std::numbers::pi - azimuth) / step_rad_));
    i = ((i % azimuth_rays_) + azimuth_rays_) % azimuth_rays_;
    const int j = static_cast<int>(std::lround((std::numbers::pi / 2 - elevation) / step_rad_));
    const int cell =
        (i / cell_rays_) * elevation_cells_ + std::clamp(j / cell_rays_, 0, elevation_cells_ - 1);
    cell_of_point_[k] = cell;
    ++cell_start_[cell + 1];
  }
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  ranges_m_.resize(static_cast<size_t>(cell_start_.back()));
  // Scatter with the starts as cursors, then walk the cells again to restore the starts.
  for (size_t k = 0; k < points_R.size(); ++k) {
    if (cell_of_point_[k] >= 0) ranges_m_[cell_start_[cell_of_point_[k]]++] = range_of_point_m_[k];
  }
  for (size_t c = cell_start_.size() - 1; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;
  for (size_t c = 0; c + 1 < cell_start_.size(); ++c) {
    const auto begin = ranges_m_.begin() + cell_start_[c];
    const auto end = ranges_m_.begin() + cell_start_[c + 1];
    if (begin == end) continue;
    const auto middle = begin + (end - begin - 1) / 2;  // the lower median: the nearer one
    std::nth_element(begin, middle, end);
    nearest_m = std::min(nearest_m, *middle);
  }
  return nearest_m;
}

}  // namespace oabench
