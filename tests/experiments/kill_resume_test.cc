// Crash safety of `oabench run` and `oabench merge` (issue 7): the real binary is SIGKILLed at
// seeded random moments (std::mt19937_64) and resumed. Nothing finished may be lost, nothing may
// be there twice, no file may be left half written, and the final results must equal an
// uninterrupted run's.
//
// What is compared: episodes.csv, summary.csv and summary.md, byte for byte (the wall-clock
// times, which differ between any two runs, are in timings/, not there). summary.tex is checked
// to be complete. timings/episodes.csv must hold a row for every episode of episodes.csv.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "experiments/suite_results.h"
#include "tests/experiments/spawned_process.h"
#include "tests/experiments/suite_test_support.h"

namespace oabench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using testing::ReadText;
using testing::SpawnOabench;
using testing::SpawnOptions;
using testing::SuiteTempDir;
using testing::TimingRows;
using testing::WaitForChild;
using testing::WriteSmallScenes;
using testing::WriteText;

// 6 scenes (two small files, four small forests) x 2 sensor variants (a 4 deg grid, clean and
// noisy) x 3 avoiders x 2 repetitions = 72 episodes of up to 20 s simulated: a few seconds of
// work for two threads, long enough to be killed in the middle many times.
constexpr std::size_t kEpisodes = 72;
std::string KillSuiteText() {
  return "name: kill\nseed: 20261214\nrepetitions: 2\ntime_limit: 20\n"
         "scenes:\n  - open.yaml\n  - post.yaml\n"
         "  - {generator: forest, seeds: [0, 3], parameters: {length: 5, width: 3, height: 2, "
         "density: 0.4}}\n"
         "avoiders:\n  - straight\n  - {id: pf, type: potential_field}\n"
         "  - {id: pf_strong, type: potential_field, parameters: {repulsive_gain: 0.01}}\n"
         "sensor_variants:\n  - {name: coarse, resolution_deg: 4, range: 4}\n"
         "  - {name: noisy, resolution_deg: 4, range: 4, noise_stddev: 0.05, dropout: 0.1}\n";
}

struct Child {
  bool killed = false;  // by our SIGKILL (false: it exited before the moment came)
  int exit_code = -1;
  double alive_s = 0.0;
};

// Runs oabench with `arguments`; SIGKILLs it `kill_after_s` after the start unless it has
// exited by then (a negative delay: never).
Child RunAndKill(const std::vector<std::string>& arguments, const SpawnOptions& options,
                 double kill_after_s) {
  const auto start = Clock::now();
  const pid_t pid = SpawnOabench(arguments, options);
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  Child child;
  int status = 0;
  if (kill_after_s >= 0.0) {
    while (true) {
      const pid_t done = ::waitpid(pid, &status, WNOHANG);
      if (done == pid) {
        child.exit_code = testing::ExitCode(status);
        child.alive_s = elapsed();
        return child;
      }
      if (elapsed() >= kill_after_s) break;
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    ::kill(pid, SIGKILL);
  }
  status = WaitForChild(pid);
  child.alive_s = elapsed();
  child.killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  child.exit_code = testing::ExitCode(status);
  return child;
}

// A trace file is whole: its header and one row per step.
bool TraceIsWhole(const fs::path& path, const std::string& steps) {
  const std::string text = ReadText(path);
  if (text.empty() || text.back() != '\n') return false;
  std::size_t lines = 0;
  for (const char c : text) lines += c == '\n';
  return std::to_string(lines - 1) == steps;
}

struct State {
  std::set<std::string> keys;
  bool summary_present = false;
};

// What a killed run may leave: episodes.csv readable, every row whole (at most a truncated last
// line), each key once and expected, every earlier key still there, its trace whole; a
// summary only if complete and then equal to the reference's.
State CheckKilledState(const fs::path& dir, const std::set<std::string>& expected,
                       const State& before, const std::string& reference_csv,
                       const std::string& reference_md) {
  State state;
  const fs::path csv = dir / "episodes.csv";
  if (!fs::exists(csv)) {
    EXPECT_TRUE(before.keys.empty()) << "episodes.csv disappeared";
    return state;
  }
  EpisodesFile file;
  try {
    file = ReadEpisodesFile(csv.string());
  } catch (const std::exception& e) {
    ADD_FAILURE() << "unreadable episodes.csv after a kill: " << e.what();
    return state;
  }
  EXPECT_EQ(file.dropped_malformed, 0u) << "a torn row inside episodes.csv";
  EXPECT_EQ(file.header.episodes, kEpisodes);
  for (const CsvRow& row : file.rows) {
    const std::string& key = Cell(row, "key");
    EXPECT_TRUE(expected.count(key) == 1) << "unexpected key " << key;
    EXPECT_TRUE(state.keys.insert(key).second) << "key twice in episodes.csv: " << key;
    const std::string& trace = Cell(row, "trace_file");
    EXPECT_FALSE(trace.empty()) << key;
    if (!trace.empty()) {
      EXPECT_TRUE(TraceIsWhole(dir / trace, Cell(row, "steps"))) << "trace of " << key;
    }
  }
  for (const std::string& key : before.keys) {
    EXPECT_TRUE(state.keys.count(key) == 1) << "lost after a kill: " << key;
  }
  // A row's timings are written before it: whatever the kill, each row has them (a timings row
  // whose episode row was not written yet is dropped by the next resume).
  std::set<std::string> timed;
  for (const CsvRow& row : TimingRows(dir)) timed.insert(row[1]);
  for (const std::string& key : state.keys) {
    EXPECT_EQ(timed.count(key), 1u) << "no timings for " << key;
  }
  if (fs::exists(dir / "summary.md") || fs::exists(dir / "summary.csv")) {
    state.summary_present = true;
    EXPECT_EQ(ReadText(dir / "summary.md"), reference_md);
    EXPECT_EQ(ReadText(dir / "summary.csv"), reference_csv);
  }
  return state;
}

// Files of a killed atomic write: `NAME.tmp.PID.N` beside NAME.
std::size_t Temporaries(const fs::path& dir) {
  std::size_t count = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    count += entry.path().filename().string().find(".tmp.") != std::string::npos;
  }
  return count;
}

SpawnOptions Options(const fs::path& dir) {
  SpawnOptions options;
  options.cwd = dir.string();
  options.stdout_path = (dir / "last.stdout").string();
  options.stderr_path = (dir / "last.stderr").string();
  // Plans come from one cache inside the test folder, planned by the uninterrupted run, so that
  // every run of the suite uses the same reference paths.
  options.environment = {{"OABENCH_PLAN_CACHE", (dir / "plan-cache").string()}};
  return options;
}

std::vector<std::string> RunArguments(const std::string& out, bool resume) {
  std::vector<std::string> arguments = {"run",    "suite.yaml", "--out",     out,
                                        "--jobs", "2",          "--no-plots"};
  if (resume) arguments.push_back("--resume");
  return arguments;
}

TEST(KillResume, TwentySigkillsLoseAndDuplicateNothingAndTheSummaryIsTheUninterruptedOne) {
  const fs::path dir = SuiteTempDir();
  WriteSmallScenes(dir);
  WriteText(dir / "suite.yaml", KillSuiteText());
  const SpawnOptions options = Options(dir);

  // The uninterrupted run, twice: the first plans (and caches) the reference paths, the second
  // measures how long a run takes with them cached, as every killed run will have them.
  ASSERT_EQ(RunAndKill(RunArguments("planning", false), options, -1).exit_code, 0)
      << ReadText(dir / "last.stderr");
  const Child reference = RunAndKill(RunArguments("reference", false), options, -1);
  ASSERT_EQ(reference.exit_code, 0) << ReadText(dir / "last.stderr");
  const std::string reference_csv = ReadText(dir / "reference" / "episodes.csv");
  const std::string reference_summary_csv = ReadText(dir / "reference" / "summary.csv");
  const std::string reference_summary_md = ReadText(dir / "reference" / "summary.md");
  std::set<std::string> expected;
  for (const CsvRow& row : ReadEpisodesFile((dir / "reference/episodes.csv").string()).rows) {
    expected.insert(Cell(row, "key"));
  }
  ASSERT_EQ(expected.size(), kEpisodes);
  // The two uninterrupted runs agree: what the killed one is held to is a fixed target.
  ASSERT_EQ(ReadText(dir / "planning" / "episodes.csv"), reference_csv);

  // A resume with nothing left to run: start-up, the rewrite of episodes.csv, the summary.
  const Child noop = RunAndKill(RunArguments("reference", true), options, -1);
  ASSERT_EQ(noop.exit_code, 0) << ReadText(dir / "last.stderr");
  ASSERT_EQ(ReadText(dir / "reference" / "episodes.csv"), reference_csv);
  const double work_s = std::max(0.05, reference.alive_s - noop.alive_s);

  // Kill k of the 20 comes at a uniform moment in [0, start-up + 2 x the episodes' share of
  // the work left / kills left]: the work left is spread over the kills left, so the kills
  // fall in the start-up (and the rewrite of the kept rows) and between rows all along the
  // suite rather than bunching at its start or finding it already done.
  // OABENCH_KILL_TEST_SEED picks other moments, to hunt for rare failures in a loop.
  const char* seed_text = std::getenv("OABENCH_KILL_TEST_SEED");
  std::mt19937_64 random(seed_text != nullptr ? std::strtoull(seed_text, nullptr, 10) : 20261214);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr int kKills = 20;
  State state;
  int kills = 0, attempts = 0, before_any_row = 0, between_rows = 0, after_all_rows = 0;
  while (kills < kKills && attempts < 10 * kKills) {
    ++attempts;
    const double left = 1.0 - static_cast<double>(state.keys.size()) / kEpisodes;
    const double window_s = noop.alive_s + 2.0 * work_s * left / (kKills - kills);
    const double at_s = unit(random) * window_s;
    const Child child = RunAndKill(RunArguments("killed", attempts > 1), options, at_s);
    if (!child.killed) {
      EXPECT_EQ(child.exit_code, 0) << ReadText(dir / "last.stderr");
    }
    const std::size_t rows_before = state.keys.size();
    state = CheckKilledState(dir / "killed", expected, state, reference_summary_csv,
                             reference_summary_md);
    if (!child.killed) continue;
    ++kills;
    if (state.keys.size() == kEpisodes && rows_before == kEpisodes) {
      ++after_all_rows;
    } else if (state.keys.size() == rows_before) {
      ++before_any_row;
    } else {
      ++between_rows;
    }
  }
  EXPECT_EQ(kills, kKills);
  EXPECT_GT(between_rows, 0) << "no kill fell while episodes were being appended";

  // One last resume, to completion.
  const Child last = RunAndKill(RunArguments("killed", true), options, -1);
  ASSERT_EQ(last.exit_code, 0) << ReadText(dir / "last.stderr");
  state = CheckKilledState(dir / "killed", expected, state, reference_summary_csv,
                           reference_summary_md);
  EXPECT_EQ(state.keys, expected) << "lost episodes";
  EXPECT_EQ(TimingRows(dir / "killed").size(), kEpisodes) << "a timings row lost or twice";
  EXPECT_EQ(ReadText(dir / "killed" / "episodes.csv"), reference_csv);
  EXPECT_TRUE(state.summary_present);
  const std::string tex = ReadText(dir / "killed" / "summary.tex");
  EXPECT_NE(tex.find("\\end{tabular}"), std::string::npos) << "summary.tex incomplete";

  // Kills of a resume of the complete set land in its rewrite of episodes.csv and the summary:
  // each leaves the old file or the new one, both equal to the reference.
  std::uniform_real_distribution<double> late(0.0, 1.2 * noop.alive_s);
  int late_kills = 0;
  for (int i = 0; i < 8; ++i) {
    const Child child = RunAndKill(RunArguments("killed", true), options, late(random));
    late_kills += child.killed;
    state = CheckKilledState(dir / "killed", expected, state, reference_summary_csv,
                             reference_summary_md);
    EXPECT_EQ(ReadText(dir / "killed" / "episodes.csv"), reference_csv);
  }
  std::cout << "kill test: " << kills << " kills in " << attempts << " runs (" << before_any_row
            << " before a new row, " << between_rows << " between rows, " << after_all_rows
            << " after the last row), " << late_kills
            << " kills of a complete resume; uninterrupted run " << reference.alive_s
            << " s, a resume with nothing to run " << noop.alive_s
            << " s; temporaries left by killed atomic writes: " << Temporaries(dir / "killed")
            << "\n";
  if (!HasFailure()) fs::remove_all(dir);  // kept for a look when something failed
}

// A folder's files by relative path, with their content.
std::map<std::string, std::string> Files(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) {
      files[fs::relative(entry.path(), root).string()] = ReadText(entry.path());
    }
  }
  return files;
}

// `oabench merge` into a folder that holds an older merged set moves that set aside whole
// (DIR.previous-1), then writes the new one; killed at any moment it loses nothing of the old set
// and leaves each new file whole or absent, never part of one.
TEST(KillResume, AKilledMergeLosesNothingAndLeavesEveryFileWhole) {
  const fs::path dir = SuiteTempDir();
  WriteSmallScenes(dir);
  WriteText(dir / "suite.yaml", KillSuiteText());
  const SpawnOptions options = Options(dir);
  ASSERT_EQ(RunAndKill(RunArguments("full", false), options, -1).exit_code, 0)
      << ReadText(dir / "last.stderr");

  // The old set: a merge of the first half of the rows (an interrupted run, as it were).
  const EpisodesFile full = ReadEpisodesFile((dir / "full/episodes.csv").string());
  std::vector<CsvRow> half(full.rows.begin(), full.rows.begin() + kEpisodes / 2);
  fs::create_directories(dir / "half" / "traces");
  WriteEpisodesFile((dir / "half/episodes.csv").string(), full.header, half);
  for (const CsvRow& row : half) {
    fs::copy_file(dir / "full" / Cell(row, "trace_file"), dir / "half" / Cell(row, "trace_file"));
  }
  const std::vector<std::string> merge_old = {"merge", "half", "--out", "old", "--no-plots"};
  ASSERT_EQ(RunAndKill(merge_old, options, -1).exit_code, 0) << ReadText(dir / "last.stderr");
  // The new set, merged unkilled, and how long a merge takes.
  fs::copy(dir / "old", dir / "new", fs::copy_options::recursive);
  const std::vector<std::string> merge_new = {"merge", "full", "--out", "new", "--no-plots"};
  const Child unkilled = RunAndKill(merge_new, options, -1);
  ASSERT_EQ(unkilled.exit_code, 0) << ReadText(dir / "last.stderr");
  std::map<std::string, std::string> old_files = Files(dir / "old");
  std::map<std::string, std::string> new_files = Files(dir / "new");
  ASSERT_NE(old_files["episodes.csv"], new_files["episodes.csv"]);
  ASSERT_NE(old_files["summary.md"], new_files["summary.md"]);
  const std::string old_csv = ReadText(dir / "old" / "episodes.csv");
  const std::string new_csv = ReadText(dir / "new" / "episodes.csv");

  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> moment(0.0, 1.1 * unkilled.alive_s);
  const std::vector<std::string> merge = {"merge", "full", "--out", "target", "--no-plots"};
  int kills = 0, torn = 0;
  for (int i = 0; i < 20; ++i) {
    fs::remove_all(dir / "target");
    fs::remove_all(dir / "target.previous-1");
    fs::copy(dir / "old", dir / "target", fs::copy_options::recursive);
    const Child child = RunAndKill(merge, options, moment(random));
    kills += child.killed;
    if (!child.killed) {
      EXPECT_EQ(child.exit_code, 0) << ReadText(dir / "last.stderr");
    }
    // The old set: still in place (killed before the move) or moved aside whole.
    const bool moved = fs::exists(dir / "target.previous-1");
    if (moved) {
      EXPECT_EQ(Files(dir / "target.previous-1"), old_files) << "the old set is not whole";
    }
    // Nothing is written before the move; after it episodes.csv is the new one or not there yet.
    if (!moved || fs::exists(dir / "target" / "episodes.csv")) {
      EXPECT_EQ(ReadText(dir / "target" / "episodes.csv"), moved ? new_csv : old_csv)
          << "episodes.csv neither old nor new";
    }
    if (!fs::exists(dir / "target")) continue;
    for (const auto& [name, text] : Files(dir / "target")) {
      if (name.find(".tmp.") != std::string::npos) continue;  // a killed atomic write's temporary
      if (name == "episodes.csv") continue;                   // compared above
      // Before the move every file is the old one; after it each is the new one, copied whole.
      const bool whole =
          moved ? text == new_files[name] : old_files.count(name) == 1 && text == old_files[name];
      torn += name.rfind("traces/", 0) == 0 && !whole;
      EXPECT_TRUE(whole) << name << " is neither the old file nor a whole new one (" << text.size()
                         << " bytes)";
    }
  }
  EXPECT_GT(kills, 0);
  std::cout << "merge kill test: " << kills << " of 20 merges killed (unkilled merge "
            << unkilled.alive_s << " s); torn traces: " << torn << "\n";
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace oabench
