#pragma once

// Branch-light arctangents for the direction stage's per-point work (spherical coordinates of
// every cone axis): libm's atan2 and asin cost about 100 instructions each, and the stage needs
// them for every cone the raster takes. These are accurate to about 1e-11 rad, far below the
// raster's own tolerance (FastAcos errs by 7e-5 rad, and the raster's row skip keeps a margin of
// 2e-4 rad).

#include <cmath>
#include <numbers>

namespace oabench::orm::fast_math {

// atan(t) for |t| <= tan(pi / 8) by its Taylor series to t^23 (error below 2e-11).
inline double AtanSmall(double t) {
  const double t2 = t * t;
  double p = -1.0 / 23;
  p = p * t2 + 1.0 / 21;
  p = p * t2 - 1.0 / 19;
  p = p * t2 + 1.0 / 17;
  p = p * t2 - 1.0 / 15;
  p = p * t2 + 1.0 / 13;
  p = p * t2 - 1.0 / 11;
  p = p * t2 + 1.0 / 9;
  p = p * t2 - 1.0 / 7;
  p = p * t2 + 1.0 / 5;
  p = p * t2 - 1.0 / 3;
  p = p * t2 + 1.0;
  return p * t;
}

// atan(a) for 0 <= a <= 1.
inline double AtanUnit(double a) {
  constexpr double kTanPi8 = 0.41421356237309503;
  if (a <= kTanPi8) return AtanSmall(a);
  // atan(a) = pi/4 + atan((a - 1) / (a + 1)), and |(a - 1) / (a + 1)| <= tan(pi / 8) here.
  return std::numbers::pi / 4 + AtanSmall((a - 1.0) / (a + 1.0));
}

// atan2(y, x) in [-pi, pi] for finite y, x, not both zero (then 0).
inline double Atan2(double y, double x) {
  constexpr double kPi = std::numbers::pi;
  const double ax = std::abs(x);
  const double ay = std::abs(y);
  const double hi = ax > ay ? ax : ay;
  const double lo = ax > ay ? ay : ax;
  if (!(hi > 0.0)) return 0.0;
  double r = AtanUnit(lo / hi);
  if (ay > ax) r = kPi / 2 - r;
  if (x < 0.0) r = kPi - r;
  return y < 0.0 ? -r : r;
}

}  // namespace oabench::orm::fast_math
