#include "algorithms/orm/case5_line.h"

#include <algorithm>

namespace oabench::orm {

bool SweepTouchesAPoint(std::span<const MotionConstraint> constraints,
                        const Eigen::Vector3d& direction, double length_m, double radius_m) {
  const double radius2 = radius_m * radius_m;
  for (const MotionConstraint& c : constraints) {
    // A point farther than length + R cannot be within R of the segment.
    if (c.distance_m > length_m + radius_m) continue;
    const Eigen::Vector3d p = c.distance_m * c.u_o;
    const double along_m = std::clamp(p.dot(direction), 0.0, length_m);
    if ((p - along_m * direction).squaredNorm() < radius2) return true;
  }
  return false;
}

Eigen::Vector3d CentredLine(const Eigen::Vector3d& line, const std::array<Eigen::Vector3d, 4>& u_dom,
                            double weight) {
  if (weight == 0.0) return line;
  const Eigen::Vector3d sum = u_dom[0] + u_dom[1] + u_dom[2] + u_dom[3];
  const Eigen::Vector3d across = sum - sum.dot(line) * line;
  const Eigen::Vector3d centred = line + weight * across;
  const double n = centred.norm();
  return n > 1e-9 ? Eigen::Vector3d(centred / n) : line;
}

}  // namespace oabench::orm
