#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <span>

namespace oabench::fuzz {

// Reads numbers off the front of a fuzzer's bytes. Past the end every read gives zeros, so any
// input decodes to something and the fuzzer need not learn a length field.
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  bool empty() const { return at_ >= bytes_.size(); }
  std::size_t remaining() const { return empty() ? 0 : bytes_.size() - at_; }

  std::uint8_t Byte() { return empty() ? 0 : bytes_[at_++]; }
  std::uint16_t U16() {
    const std::uint16_t high = Byte();
    return static_cast<std::uint16_t>(high << 8 | Byte());
  }
  // Any double, NaN and Inf included: the 8 next bytes as they are.
  double Raw() {
    std::uint8_t raw[8] = {};
    for (std::uint8_t& b : raw) b = Byte();
    double value = 0.0;
    std::memcpy(&value, raw, sizeof value);
    return value;
  }
  // A number in [low, high], for fields the fuzzer should keep valid.
  double InRange(double low, double high) { return low + (high - low) * (U16() / 65535.0); }

  // A coordinate, mostly ordinary but often one of the values dirty sensors and careless callers
  // produce: NaN, +-Inf, +-0, huge, tiny, denormal, or any double at all.
  double Coordinate() {
    const std::uint8_t kind = Byte();
    if (kind < 150) return (U16() - 32768.0) / 32768.0 * 10.0;  // within 10 m
    if (kind < 170) return (U16() - 32768.0) / 32768.0 * 0.5;   // near or inside the robot
    switch (kind) {
      case 170:
        return std::numeric_limits<double>::quiet_NaN();
      case 171:
        return std::numeric_limits<double>::infinity();
      case 172:
        return -std::numeric_limits<double>::infinity();
      case 173:
        return 0.0;
      case 174:
        return -0.0;
      case 175:
        return 1e300;
      case 176:
        return -1e300;
      case 177:
        return std::numeric_limits<double>::max();
      case 178:
        return std::numeric_limits<double>::lowest();
      case 179:
        return std::numeric_limits<double>::denorm_min();
      case 180:
        return 1e-300;
      case 181:
        return 1e6;
      case 182:
        return -std::numeric_limits<double>::quiet_NaN();
      default:
        return Raw();
    }
  }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

}  // namespace oabench::fuzz
