#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

namespace oabench {

// The distance from the robot's centre to the closest obstacle, as the robot can know it from
// its own scan: the motion law's d_obs (algorithms/motion_law.h).
//
// With an exact sensor it is the nearest sensed point. With range noise the nearest of thousands
// of samples is not the nearest obstacle: where many rays see nearly one range (the wall of a
// tube around the robot), their minimum lies about 3 noise deviations short of it, and the
// law's slow-down then makes the robot crawl. So with a noisy sensor the rays are grouped into
// cells of `cell_rays` x `cell_rays` rays of the sensor's grid (azimuth pi - i step, elevation
// pi/2 - j step: environments/range_sensor.h) and the estimate is the least of the cells'
// median ranges. A cell's median is a surface's range when the surface fills most of the cell:
// a tall surface three ray columns wide always fills two columns of one cell, so with 3 x 3 rays
// of 3 deg a post 0.1 m wide always counts within 0.64 m of the centre (where it spans 9 deg),
// and farther only where it falls well on the grid; the avoiders still see every point. The
// price: under noise, beside obstacles a few centimetres thin the estimate can read far more
// clearance than there is, so the law slows down less there (experiments/suites/
// thin_obstacles.yaml measures it: up to 0.78 m too much beside 3 cm pillars and trunks).
// Non-finite points are skipped; infinity when there is no finite point. The buffers are kept
// across calls: no allocation in steady state.
class ObstacleDistanceEstimator {
 public:
  // `cell_rays` = 1: the nearest point (no grouping). Throws std::invalid_argument unless
  // step_rad > 0 and cell_rays >= 1.
  ObstacleDistanceEstimator(double sensor_step_rad, int cell_rays);

  double DistanceFromCentre(std::span<const Eigen::Vector3d> points_R);

  int cell_rays() const { return cell_rays_; }

 private:
  double step_rad_;
  int cell_rays_;
  int azimuth_rays_;
  int azimuth_cells_;
  int elevation_cells_;
  std::vector<int> cell_of_point_;
  std::vector<double> range_of_point_m_;
  std::vector<int> cell_start_;  // counting sort of the points' ranges by cell
  std::vector<double> ranges_m_;
};

}  // namespace oabench
