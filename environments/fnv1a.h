#pragma once

// FNV-1a, 64 bits: a fixed, documented hash of text (std::hash is implementation-defined), for
// keys and fingerprints that must be the same on every machine and compiler.
#include <cstdint>
#include <string_view>

namespace oabench {

inline constexpr std::uint64_t kFnv1aOffsetBasis = 0xcbf29ce484222325ULL;

inline std::uint64_t Fnv1a(std::string_view text, std::uint64_t basis = kFnv1aOffsetBasis) {
  std::uint64_t hash = basis;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace oabench
