#pragma once

#include <cstdint>

namespace oabench::orm {

// std::floor to an integer, inline (the libm call costs more than the arithmetic), for the cell
// coordinates of the ORM's hash grids (tunnel check, sub goal merging). Values beyond +-1e15
// (and NaN) are clamped first: casting them to int64 is undefined (found by the orm_step fuzz
// target, once in each grid). Cells that far out only hold points no tunnel or merge reaches.
inline int64_t FloorToInt(double v) {
  if (!(v > -1e15 && v < 1e15)) v = v > 0.0 ? 1e15 : -1e15;
  const auto t = static_cast<int64_t>(v);
  return t - static_cast<int64_t>(v < static_cast<double>(t));
}

}  // namespace oabench::orm
