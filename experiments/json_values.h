#pragma once

// Small pieces of JSON for the nested documents the plot scripts read (json_writer.h writes
// flat objects only).

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

namespace oabench {

// A number with `digits` significant digits (17: the double itself), or null when not finite.
inline std::string JsonNumber(double value, int digits = 17) {
  if (!std::isfinite(value)) return "null";
  char text[40];
  std::snprintf(text, sizeof(text), "%.*g", digits, value);
  return text;
}

inline void WriteJsonVector(std::ostream& out, const Eigen::Vector3d& v, int digits = 17) {
  out << "[" << JsonNumber(v.x(), digits) << ", " << JsonNumber(v.y(), digits) << ", "
      << JsonNumber(v.z(), digits) << "]";
}

// Rows of the matrix, as [[r00, r01, r02], ...].
inline void WriteJsonMatrix(std::ostream& out, const Eigen::Matrix3d& m, int digits = 17) {
  out << "[";
  for (int r = 0; r < 3; ++r) {
    if (r) out << ", ";
    WriteJsonVector(out, m.row(r).transpose(), digits);
  }
  out << "]";
}

}  // namespace oabench
