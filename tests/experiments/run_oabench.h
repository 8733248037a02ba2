#pragma once

// Runs the real `oabench` binary (OABENCH_BINARY, a compile definition) as a user would, for the
// command-line tests.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace oabench::testing {

struct CommandRun {
  int exit_code;
  std::string out;  // stdout and stderr together
};

// Runs a shell command, its stderr joined to its stdout.
inline CommandRun RunCommand(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string out;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof(buffer), pipe)) out.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline CommandRun RunOabench(const std::string& arguments) {
  return RunCommand(std::string(OABENCH_BINARY) + " " + arguments);
}

}  // namespace oabench::testing
