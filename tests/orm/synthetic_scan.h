#pragma once

// Synthetic range scans for ORM tests and benchmarks: analytic axis-aligned boxes in the robot
// frame, seen by a range sensor with one ray through the centre of each sector of the ORM's
// sector grid (spec section 1), as the thesis' 3 deg laser would see them, or on a grid of another
// step (a coarser sensor than the sectors). Header-only: Eigen and environments/random_draws.h.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "environments/random_draws.h"

namespace oabench::orm::testing {

struct Box {
  Eigen::Vector3d center_R;
  Eigen::Vector3d half_extents_m;
};

// Entry distance of the ray o + t d (t >= 0) into the box, or +inf when it misses. A ray that
// starts inside a box hits at t = 0 is not useful for a robot, so such boxes are ignored (+inf).
inline double RayBoxDistance(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                             const Box& box) {
  double t_near = 0.0;
  double t_far = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d lo = box.center_R - box.half_extents_m;
  const Eigen::Vector3d hi = box.center_R + box.half_extents_m;
  bool inside = true;
  for (int a = 0; a < 3; ++a) {
    if (origin[a] < lo[a] || origin[a] > hi[a]) inside = false;
    if (direction[a] == 0.0) {
      if (origin[a] < lo[a] || origin[a] > hi[a]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double t0 = (lo[a] - origin[a]) / direction[a];
    double t1 = (hi[a] - origin[a]) / direction[a];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return std::numeric_limits<double>::infinity();
  }
  if (inside) return std::numeric_limits<double>::infinity();
  return t_near;
}

// Unit direction of the ray through sector (i, j)'s centre on a grid of `sector_size_rad`
// (rows = round(2 pi / size) with theta = pi - i * step; columns = round(pi / size) + 1 with
// psi = pi/2 - j * step), the same convention as SectorMatrix.
inline Eigen::Vector3d GridRayDirection(int i, int j, int rows, int columns) {
  const double theta = std::numbers::pi - i * (2.0 * std::numbers::pi / rows);
  const double psi = std::numbers::pi / 2 - j * (std::numbers::pi / (columns - 1));
  return {std::cos(psi) * std::cos(theta), std::cos(psi) * std::sin(theta), std::sin(psi)};
}

// One point per ray that hits a box within max_range_m: the nearest hit, robot frame (sensor at
// the origin). Rays that miss return nothing, as a real scanner reports no return.
inline std::vector<Eigen::Vector3d> ScanBoxes(const std::vector<Box>& boxes,
                                              double sector_size_rad = 3.0 * std::numbers::pi /
                                                                       180.0,
                                              double max_range_m = 30.0) {
  const int rows = static_cast<int>(std::lround(2.0 * std::numbers::pi / sector_size_rad));
  const int columns = static_cast<int>(std::lround(std::numbers::pi / sector_size_rad)) + 1;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < columns; ++j) {
      // At the poles every row has the same centre ray; cast it once.
      if ((j == 0 || j == columns - 1) && i != rows / 2) continue;
      const Eigen::Vector3d d = GridRayDirection(i, j, rows, columns);
      double best = std::numeric_limits<double>::infinity();
      for (const Box& box : boxes)
        best = std::min(best, RayBoxDistance(Eigen::Vector3d::Zero(), d, box));
      if (best <= max_range_m) points.push_back(best * d);
    }
  }
  return points;
}

// A wall of thickness `thickness_m` perpendicular to e_x at distance x_m (front face), spanning
// y in [y_min, y_max] and z in [z_min, z_max]: a convenience for the thesis' wall scenes.
inline Box WallX(double x_m, double y_min, double y_max, double z_min, double z_max,
                 double thickness_m = 0.1) {
  return Box{Eigen::Vector3d(x_m + thickness_m / 2, (y_min + y_max) / 2, (z_min + z_max) / 2),
             Eigen::Vector3d(thickness_m / 2, (y_max - y_min) / 2, (z_max - z_min) / 2)};
}

// A wall of thickness 0.1 m at x (front face), y in [-half_y, half_y], z in [-half_z, half_z],
// with rectangular doorways (y0, y1, z0, z1) cut out. The pieces are boxes.
inline std::vector<Box> WallWithDoorways(double x, double half_y, double half_z,
                                         const std::vector<std::array<double, 4>>& doors) {
  // Columns between doorways run the full height; above and below each doorway a lintel/sill.
  std::vector<Box> boxes;
  double y = -half_y;
  std::vector<std::array<double, 4>> sorted = doors;
  std::sort(sorted.begin(), sorted.end());
  for (const auto& d : sorted) {
    boxes.push_back(WallX(x, y, d[0], -half_z, half_z));
    boxes.push_back(WallX(x, d[0], d[1], d[3], half_z));
    boxes.push_back(WallX(x, d[0], d[1], -half_z, d[2]));
    y = d[1];
  }
  boxes.push_back(WallX(x, y, half_y, -half_z, half_z));
  return boxes;
}

// What a real scanner adds to a scan: each return lost with probability `dropout`, and Gaussian
// noise of `noise_stddev_m` on each range (the direction stays the ray's: a scanner's angles are
// its grid). Seeded, with the simulator's fixed-algorithm draws, so a test repeats exactly.
inline std::vector<Eigen::Vector3d> Degrade(const std::vector<Eigen::Vector3d>& points,
                                            double dropout, double noise_stddev_m,
                                            unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::Vector3d> kept;
  for (const Eigen::Vector3d& p : points) {
    if (Bernoulli(rng, dropout)) continue;
    const double range = p.norm();
    const double noisy = std::max(0.05, range + Gaussian(rng, noise_stddev_m));
    kept.push_back(p * (noisy / range));
  }
  return kept;
}

// The returns inside a field of view centred on the heading e_x: |azimuth| <= half the azimuth
// field, |elevation| <= half the elevation field (degrees).
inline std::vector<Eigen::Vector3d> KeepFieldOfView(const std::vector<Eigen::Vector3d>& points,
                                                    double azimuth_fov_deg,
                                                    double elevation_fov_deg) {
  const double rad_per_deg = std::numbers::pi / 180.0;
  std::vector<Eigen::Vector3d> kept;
  for (const Eigen::Vector3d& p : points) {
    const double azimuth = std::atan2(p.y(), p.x());
    const double elevation = std::atan2(p.z(), std::hypot(p.x(), p.y()));
    if (std::abs(azimuth) <= 0.5 * azimuth_fov_deg * rad_per_deg + 1e-9 &&
        std::abs(elevation) <= 0.5 * elevation_fov_deg * rad_per_deg + 1e-9) {
      kept.push_back(p);
    }
  }
  return kept;
}

}  // namespace oabench::orm::testing
