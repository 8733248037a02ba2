#pragma once

// Seeded random point sets for the direction stage's differential and property tests: a target
// somewhere on the sphere and a few clusters of points (walls, poles, blobs), often placed toward
// the target so that every case of thesis 3.3.3 occurs.

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "environments/random_draws.h"

namespace oabench::orm::testing {

struct RandomScene {
  std::vector<Eigen::Vector3d> points_R;
  Eigen::Vector3d target_R;
};

inline Eigen::Vector3d RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Vector3d v = DrawLastFirst<3>([&](int) { return normal(rng); });
  const double n = v.norm();
  return n > 1e-12 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::UnitX();
}

// max_clusters clusters of up to max_cluster_points points; distances from min_distance_m.
inline RandomScene MakeRandomScene(std::mt19937_64& rng, int max_clusters = 4,
                                   int max_cluster_points = 8, double min_distance_m = 0.35) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RandomScene scene;
  Eigen::Vector3d u_t = RandomUnit(rng);
  if (unit(rng) < 0.5) u_t = (u_t + 2.0 * Eigen::Vector3d::UnitX()).normalized();
  scene.target_R = u_t * (1.0 + 9.0 * unit(rng));
  const int clusters = 1 + static_cast<int>(unit(rng) * max_clusters);
  for (int c = 0; c < clusters; ++c) {
    Eigen::Vector3d dir = RandomUnit(rng);
    // Half of the clusters sit around the target direction, where they matter most.
    // One draw per statement (environments/random_draws.h, DrawLastFirst, says why), in the
    // order the gcc builds used: an overloaded operator's right operand first.
    if (unit(rng) < 0.5) {
      const Eigen::Vector3d offset = RandomUnit(rng);
      dir = (u_t + 0.8 * unit(rng) * offset).normalized();
    }
    const double u1 = unit(rng);
    const double distance = min_distance_m + 3.5 * u1 * unit(rng);
    const Eigen::Vector3d center = dir * distance;
    const double spread = 0.05 + 0.6 * unit(rng);
    const int n = 1 + static_cast<int>(unit(rng) * max_cluster_points);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d offset = RandomUnit(rng);
      Eigen::Vector3d p = center + spread * unit(rng) * offset;
      if (p.norm() < min_distance_m) p = p.normalized() * min_distance_m;
      scene.points_R.push_back(p);
    }
  }
  return scene;
}

}  // namespace oabench::orm::testing
