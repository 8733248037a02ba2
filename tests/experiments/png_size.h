#pragma once

#include <cstring>
#include <filesystem>
#include <fstream>
#include <utility>

namespace oabench::testing {

// Width and height from a PNG's IHDR chunk (bytes 16..23, big-endian), or {0, 0}.
inline std::pair<int, int> PngSize(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char header[24] = {};
  in.read(reinterpret_cast<char*>(header), sizeof(header));
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!in || std::memcmp(header, kSignature, 8) != 0 || std::memcmp(header + 12, "IHDR", 4)) {
    return {0, 0};
  }
  auto word = [&](int at) {
    return (header[at] << 24) | (header[at + 1] << 16) | (header[at + 2] << 8) | header[at + 3];
  };
  return {word(16), word(20)};
}

}  // namespace oabench::testing
