#pragma once

// Starts the real `oabench` binary as a child process (posix_spawn), for tests that must run it
// in another folder, several at once, or kill it: popen (run_oabench.h) can do none of these.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

extern char** environ;

namespace oabench::testing {

struct SpawnOptions {
  std::string cwd;          // "" = this process's folder
  std::string stdout_path;  // "" = /dev/null; the file is created or truncated
  std::string stderr_path;
  // Variables set (or replaced) in the child's environment, which is otherwise this process's.
  std::vector<std::pair<std::string, std::string>> environment;
};

// Starts OABENCH_BINARY with `arguments`; returns the child's pid. Throws std::runtime_error
// when the spawn itself fails.
inline pid_t SpawnOabench(const std::vector<std::string>& arguments, const SpawnOptions& options) {
  std::vector<std::string> argv_text = {OABENCH_BINARY};
  argv_text.insert(argv_text.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);

  std::vector<std::string> env_text;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    bool replaced = false;
    for (const auto& [name, value] : options.environment) {
      replaced = replaced || entry.rfind(name + "=", 0) == 0;
    }
    if (!replaced) env_text.push_back(entry);
  }
  for (const auto& [name, value] : options.environment) env_text.push_back(name + "=" + value);
  std::vector<char*> envp;
  for (std::string& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  const std::string out = options.stdout_path.empty() ? "/dev/null" : options.stdout_path;
  const std::string err = options.stderr_path.empty() ? "/dev/null" : options.stderr_path;
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (!options.cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, options.cwd.c_str());
  pid_t pid = 0;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    throw std::runtime_error(std::string("posix_spawn ") + OABENCH_BINARY + ": " +
                             std::strerror(error));
  }
  return pid;
}

// Waits for the child; returns its raw wait status (WIFEXITED, WTERMSIG, ...).
inline int WaitForChild(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waitpid failed");
  }
  return status;
}

// The exit code of a child that exited, or -1 (killed by a signal).
inline int ExitCode(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

}  // namespace oabench::testing
