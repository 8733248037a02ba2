#include "experiments/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "algorithms/input_error.h"

namespace oabench {

void CheckWritableFilePath(const std::string& path, const std::string& what,
                           const std::string& thing) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::absolute(fs::path(path)).parent_path();
  std::error_code error;
  if (!fs::is_directory(folder, error)) {
    throw InputError(what + " '" + path + "': expected " + thing + " in an existing folder, but " +
                     folder.string() + " does not exist");
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    throw InputError(what + " '" + path + "': expected " + thing + " in a writable folder, but " +
                     folder.string() + " is not writable");
  }
  if (fs::is_directory(fs::path(path), error)) {
    throw InputError(what + " '" + path + "': is a folder, expected a file name");
  }
}

void CreateResultsFolder(const std::string& dir, const std::string& what) {
  namespace fs = std::filesystem;
  const std::string expected = what + " '" + dir + "': expected a folder to write the results in, ";
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error)) {
    throw InputError(expected + "but it is a file");
  }
  fs::create_directories(dir, error);
  if (!fs::is_directory(dir, error)) {
    throw InputError(expected + "but it cannot be created (" + error.message() + ")");
  }
  if (::access(dir.c_str(), W_OK) != 0) throw InputError(expected + "but it is not writable");
}

void MoveEarlierResultsAside(const std::string& dir, const std::string& command,
                             const std::string& what, const std::string& advice) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(fs::path(dir) / "episodes.csv", error)) return;
  fs::path folder = fs::path(dir).lexically_normal();
  if (folder.filename().empty()) folder = folder.parent_path();
  fs::path aside;
  for (int n = 1;; ++n) {
    aside = folder;
    aside += ".previous-" + std::to_string(n);
    if (!fs::exists(aside, error)) break;
  }
  fs::rename(folder, aside, error);
  if (error) {
    throw InputError(what + " '" + dir +
                     "': holds earlier results that could not be moved aside to " + aside.string() +
                     " (" + error.message() + "); " + advice);
  }
  std::cerr << command << ": earlier results in " << folder.string() << " moved to "
            << aside.string() << "\n";
}

void WriteFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& write_content) {
  // Unique per process and call, so two threads writing the same path never share a temporary.
  static std::atomic<unsigned long long> counter{0};
  const std::string temporary =
      path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write '" + temporary + "'");
    try {
      write_content(out);
    } catch (...) {
      out.close();
      std::remove(temporary.c_str());
      throw;
    }
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw InputError("failed while writing '" + temporary + "'");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw InputError("cannot rename '" + temporary + "' to '" + path + "'");
  }
}

void CopyFileAtomically(const std::string& from, const std::string& to) {
  std::ifstream in(from, std::ios::binary);
  if (!in) throw InputError("cannot read '" + from + "'");
  WriteFileAtomically(to, [&](std::ostream& out) {
    out << in.rdbuf();
    if (in.bad()) throw InputError("failed while reading '" + from + "'");
  });
}

namespace {

// The PID of a temporary's name, or -1 when the name is not one ("NAME.tmp.PID.N").
long TemporaryOwner(const std::string& file_name) {
  const std::size_t tmp = file_name.rfind(".tmp.");
  if (tmp == std::string::npos || tmp == 0) return -1;
  const std::string tail = file_name.substr(tmp + 5);  // "PID.N"
  const std::size_t dot = tail.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == tail.size()) return -1;
  for (std::size_t i = 0; i < tail.size(); ++i) {
    if (i != dot && (tail[i] < '0' || tail[i] > '9')) return -1;
  }
  return std::stol(tail.substr(0, dot));
}

}  // namespace

bool IsTemporaryFileName(const std::string& file_name) { return TemporaryOwner(file_name) > 0; }

int RemoveStaleTemporaries(const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(folder, error)) return 0;
  int removed = 0;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    const long pid = TemporaryOwner(entry.path().filename().string());
    if (pid <= 0) continue;
    // kill(pid, 0) fails with ESRCH only when no such process exists.
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    if (fs::remove(entry.path(), error)) ++removed;
  }
  return removed;
}

}  // namespace oabench
