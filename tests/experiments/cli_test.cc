// The `oabench` command as a user runs it: exit codes, JSON fields, errors, nothing half-written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "algorithms/registry.h"
#include "experiments/json_values.h"
#include "run_oabench.h"

namespace {

using oabench::testing::CommandRun;
using oabench::testing::RunOabench;

std::string Source(const std::string& relative) {
  return std::string(OABENCH_SOURCE_DIR) + "/" + relative;
}

// A fresh, empty folder per test.
std::filesystem::path TempDir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("oabench_cli_test_" + std::to_string(::getpid()) + "_" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Cli, HelpOnEveryCommand) {
  for (const std::string command :
       {"--help", "list --help", "episode --help", "plan --help", "run --help", "merge --help"}) {
    const CommandRun run = RunOabench(command);
    EXPECT_EQ(run.exit_code, 0) << command;
    EXPECT_NE(run.out.find("usage: oabench"), std::string::npos) << command;
  }
}

TEST(Cli, ListShowsTheRegisteredAvoiders) {
  const CommandRun run = RunOabench("list --parameters");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("straight"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("scene generators:"), std::string::npos) << run.out;
}

TEST(Cli, EpisodeJsonHasTheContractFields) {
  const CommandRun run = RunOabench("episode " + Source("scenes/examples/wall.yaml") +
                                    " --avoider straight --no-slow-down --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  for (const char* field :
       {"\"outcome\": \"collision\"", "\"avoider\": \"straight\"", "\"scene\":", "\"seed\": 0",
        "\"time_s\":", "\"steps\":", "\"path_length_m\":", "\"mean_speed_mps\":",
        "\"min_clearance_m\":", "\"reference_length_m\":", "\"path_length_ratio\": null",
        "\"oscillation\":", "\"goal_deviation_max_deg\":", "\"toward_obstacle_fraction\":",
        "\"step_time_us_mean\":", "\"step_time_us_p99\":"}) {
    EXPECT_NE(run.out.find(field), std::string::npos) << field << "\n" << run.out;
  }
  EXPECT_EQ(run.out.find("\"error\""), std::string::npos) << "error only for outcome error";
}

// MRPT's module (algorithms/mrpt/holonomic_engine.h) where $OABENCH_MRPT_ENGINE says, missing:
// an MRPT avoider is a bad-input error naming the variable and the file, and the other avoiders
// do not need the module.
TEST(Cli, AMissingMrptModuleIsAClearErrorForTheMrptAvoidersOnly) {
#ifndef OABENCH_HAVE_MRPT
  GTEST_SKIP() << "built without MRPT (OABENCH_WITH_MRPT=OFF or no libmrpt-nav-dev)";
#endif
  const std::string missing = "/nonexistent/liboabench_mrpt_engine.so";
  ASSERT_EQ(setenv("OABENCH_MRPT_ENGINE", missing.c_str(), 1), 0);
  const std::string episode = "episode " + Source("scenes/examples/wall.yaml") + " --time-limit 1";
  for (const std::string avoider : {"mrpt_nd", "mrpt_vff"}) {
    const CommandRun run = RunOabench(episode + " --avoider " + avoider);
    EXPECT_EQ(run.exit_code, 2) << run.out;
    EXPECT_NE(run.out.find("error: avoider '" + avoider + "': OABENCH_MRPT_ENGINE=" + missing +
                           ": the MRPT avoiders (mrpt_nd, mrpt_vff) run in " + missing +
                           ", it could not be loaded"),
              std::string::npos)
        << run.out;
  }
  EXPECT_EQ(RunOabench(episode + " --avoider orm").exit_code, 0);
  unsetenv("OABENCH_MRPT_ENGINE");
}

// Beyond the contract: every parameter the avoider ran with, the --set ones and the defaults.
TEST(Cli, EpisodeJsonNamesTheAvoidersParameters) {
  const CommandRun run =
      RunOabench("episode " + Source("scenes/examples/wall.yaml") +
                 " --avoider potential_field --set repulsive_gain=0.5 --time-limit 1 --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("\"parameter.repulsive_gain\": 0.5,"), std::string::npos) << run.out;
  for (const oabench::AvoiderEntry& entry : oabench::AvoiderRegistry()) {
    if (entry.name != "potential_field") continue;
    for (const oabench::ParameterSpec& spec : entry.defaults()) {
      if (spec.name == "repulsive_gain") continue;
      EXPECT_NE(
          run.out.find("\"parameter." + spec.name + "\": " + oabench::JsonNumber(*spec.value, 10)),
          std::string::npos)
          << spec.name << "\n"
          << run.out;
    }
  }
}

TEST(Cli, EpisodeStopsAtTheTimeLimitAndPrintsLargeSeeds) {
  const CommandRun run = RunOabench("episode " + Source("scenes/examples/wall.yaml") +
                                    " --avoider straight --time-limit 1.1 --seed "
                                    "18446744073709551615 --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("\"time_s\": 1.1,"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\"seed\": 18446744073709551615,"), std::string::npos) << run.out;
}

TEST(Cli, TraceHasARowPerStep) {
  const auto trace = TempDir() / "trace.csv";
  const CommandRun run = RunOabench("episode " + Source("scenes/examples/free.yaml") +
                                    " --avoider straight --json --trace " + trace.string());
  ASSERT_EQ(run.exit_code, 0) << run.out;
  std::ifstream in(trace);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("time_s,x_m,y_m,z_m,heading_x", 0), 0u) << header;
  EXPECT_NE(header.find("compute_time_us"), std::string::npos);
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  const auto steps_at = run.out.find("\"steps\": ");
  ASSERT_NE(steps_at, std::string::npos);
  EXPECT_EQ(rows, std::stoi(run.out.substr(steps_at + 9)));
}

TEST(Cli, BadInputExitsTwoAndWritesNothing) {
  const auto dir = TempDir();
  const auto trace = dir / "never.csv";
  const std::string wall = Source("scenes/examples/wall.yaml");
  const struct {
    std::string arguments;
    std::string message;
  } cases[] = {
      {"episode " + wall, "expected --avoider NAME, got none"},
      {"episode --avoider straight", "expected a scene (a file, gen:NAME or barn:N), got none"},
      {"episode " + wall + " --avoider warp", "unknown avoider 'warp'"},
      {"episode " + wall + " --avoider straight --set speed=2", "unknown parameter 'speed'"},
      {"episode " + wall + " --avoider straight --seed -1", "--seed"},
      {"episode " + wall + " --avoider straight --motion-law diff",
       "--motion-law: expected 'thesis', 'heading' or 'holonomic', got 'diff'"},
      {"episode /nonexistent.yaml --avoider straight", "/nonexistent.yaml"},
      {"episode " + wall + " --avoider straight --bogus", "got '--bogus'"},
      {"episode " + wall + " --avoider straight --trace /nonexistent/dir/t.csv", "does not exist"},
      // An empty value is no value (it was an internal error for --trace).
      {"episode " + wall + " --avoider straight --trace ''",
       "--trace: expected a value after it, got an empty one"},
      {"frobnicate",
       "expected a command (list, episode, plan, run, merge, step, replay), got 'frobnicate'"},
  };
  for (const auto& c : cases) {
    const bool has_trace = c.arguments.find("--trace") != std::string::npos;
    const CommandRun run =
        RunOabench(c.arguments + (has_trace ? "" : " --trace " + trace.string()));
    EXPECT_EQ(run.exit_code, 2) << c.arguments << "\n" << run.out;
    EXPECT_NE(run.out.find(c.message), std::string::npos) << c.arguments << "\n" << run.out;
    EXPECT_FALSE(std::filesystem::exists(trace)) << c.arguments;
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ADD_FAILURE() << "left behind: " << entry.path();
  }
}

}  // namespace

namespace {

TEST(Cli, PlanPrintsSolvedLengthAndWaypoints) {
  const CommandRun run = RunOabench("plan " + Source("scenes/examples/wall.yaml") + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  for (const char* field : {"\"solved\": true", "\"length_m\":", "\"waypoints\": ["}) {
    EXPECT_NE(run.out.find(field), std::string::npos) << field << "\n" << run.out;
  }
}

TEST(Cli, PlanRejectsBadInput) {
  const std::string wall = Source("scenes/examples/wall.yaml");
  for (const auto& [arguments, message] : std::vector<std::pair<std::string, std::string>>{
           {"plan " + wall + " --planner Foo", "unknown planner 'Foo'"},
           {"plan " + wall + " --time -1", "--time"},
           {"plan", "scene"},
           {"plan gen:nosuch", "nosuch"},
           {"plan " + wall + " --cache " + wall,
            "--cache '" + wall + "': expected a folder, got a file"},
       }) {
    const CommandRun run = RunOabench(arguments);
    EXPECT_EQ(run.exit_code, 2) << arguments << "\n" << run.out;
    EXPECT_NE(run.out.find(message), std::string::npos) << arguments << "\n" << run.out;
  }
  EXPECT_EQ(RunOabench("plan --help").exit_code, 0);
}

}  // namespace
