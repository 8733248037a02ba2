#pragma once

// A pseudo-angle of a direction of the plane: a number that orders directions as their angles
// do, at one division instead of an arctangent. The tunnel check sorts a cluster's projected
// points by it; ArcOptimum sorts and compares hundreds of arc ends per cone circle in cluttered
// scenes by it (with atan2 and acos for each, those two libm calls were a tenth of a closed-scene
// ORM step: perf, forest).

#include <Eigen/Core>
#include <cmath>

namespace oabench::orm {

// key(w) for w = (x, y) != 0 at angle phi = atan2(y, x) in [-pi, pi]: y / (|x| + |y|) for
// x >= 0 (in [-1, 1]), and +-2 - that for x < 0, with y's sign (so, as atan2, -2 at phi = -pi,
// y = -0, and 2 at phi = pi, y = +0). It increases strictly with phi, is odd in it and does not
// depend on |w|; so |key| increases with |phi|, and key(w) = 0 exactly when phi = 0.
inline double PseudoAngle(const Eigen::Vector2d& w) {
  const double q = w.y() / (std::abs(w.x()) + std::abs(w.y()));
  return w.x() >= 0.0 ? q : std::copysign(2.0, w.y()) - q;
}

// A direction (of norm between 1 / sqrt(2) and 1) whose pseudo-angle is key, for key in [-2, 2]
// (-2 gives the direction of 2: phi = pi, y = +0).
inline Eigen::Vector2d FromPseudoAngle(double key) {
  if (key >= -1.0 && key <= 1.0) return {1.0 - std::abs(key), key};
  const double y = key > 1.0 ? 2.0 - key : -2.0 - key;  // |y| < 1, the sign of key's half
  return {std::abs(y) - 1.0, y};
}

// The ends of the arc of half-width h around direction c, for cos h = t in [-1, 1]: c turned by
// -h (into *lo) and by +h (into *hi), both of c's length; an arc's ends found without its angles.
inline void ArcEnds(const Eigen::Vector2d& c, double t, Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
  const double sin_h = std::sqrt((1.0 - t) * (1.0 + t));
  *lo = {c.x() * t + c.y() * sin_h, c.y() * t - c.x() * sin_h};
  *hi = {c.x() * t - c.y() * sin_h, c.y() * t + c.x() * sin_h};
}

}  // namespace oabench::orm
