#pragma once

// Why a path the user named cannot be read as a file, for messages that say the real cause (a
// file that exists but is unreadable is not "not found").
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace oabench {

// "" when `path` is a readable file; else "it does not exist", "it is a folder" or "it cannot be
// read (<the system's reason>)".
inline std::string FileProblem(const std::filesystem::path& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) return "it does not exist";
  if (std::filesystem::is_directory(status)) return "it is a folder";
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return std::string("it cannot be read (") +
           (errno != 0 ? std::strerror(errno) : "unknown reason") + ")";
  }
  return "";
}

}  // namespace oabench
