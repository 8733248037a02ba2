// The suite runner: results independent of --jobs, nothing lost or duplicated on --resume,
// shards that merge into the unsharded run, and an avoider that throws recorded, not fatal.
#include "experiments/suite_runner.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "algorithms/input_error.h"
#include "algorithms/registry.h"
#include "experiments/suite.h"
#include "experiments/suite_results.h"
#include "experiments/suite_timings.h"
#include "experiments/summary.h"
#include "tests/experiments/png_size.h"
#include "tests/experiments/run_oabench.h"
#include "tests/experiments/spawned_process.h"
#include "tests/experiments/suite_test_support.h"

namespace oabench {
namespace {

using testing::ReadText;
using testing::SmallSuiteText;
using testing::SuiteTempDir;
using testing::TimingRows;
using testing::WriteSmallScenes;
using testing::WriteText;

Suite SmallSuite(const std::filesystem::path& dir, const std::string& extra_avoider = "") {
  WriteSmallScenes(dir);
  WriteText(dir / "suite.yaml", SmallSuiteText(extra_avoider));
  return LoadSuite((dir / "suite.yaml").string());
}

SuiteRunResult RunSmall(const Suite& suite, const std::filesystem::path& out, int jobs,
                        bool resume = false, int shard_index = 0, int shard_count = 1) {
  SuiteRunOptions options;
  options.out_dir = out.string();
  options.jobs = jobs;
  options.resume = resume;
  options.shard_index = shard_index;
  options.shard_count = shard_count;
  options.progress = false;
  return RunSuite(suite, options);
}

// The data lines of a CSV (after the '#' lines and the header row), each with its '\n'.
std::vector<std::string> DataLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  bool header = true;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size() - 1;
    const std::string line = text.substr(start, end - start + 1);
    start = end + 1;
    if (line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    lines.push_back(line);
  }
  return lines;
}

// The comment lines and header row of a CSV.
std::string HeadOf(const std::string& text) {
  const std::size_t header_row = text.find("\nepisode,");
  return text.substr(0, text.find('\n', header_row + 1) + 1);
}

TEST(SuiteRunner, SameEpisodesCsvForOneAndTwoJobs) {
  const auto dir = SuiteTempDir();
  const Suite suite = SmallSuite(dir);
  const SuiteRunResult one = RunSmall(suite, dir / "jobs1", 1);
  const SuiteRunResult two = RunSmall(suite, dir / "jobs2", 2);
  EXPECT_EQ(one.ran, 16u);
  EXPECT_EQ(two.ran, 16u);
  EXPECT_EQ(one.errors, 0u);
  // Byte for byte: the file holds no wall-clock value (those are in timings/).
  EXPECT_EQ(ReadText(dir / "jobs1" / "episodes.csv"), ReadText(dir / "jobs2" / "episodes.csv"));
  // The rows hold real, varied results: the noisy variant changes the episodes.
  const EpisodesFile file = ReadEpisodesFile((dir / "jobs1" / "episodes.csv").string());
  ASSERT_EQ(file.rows.size(), 16u);
  EXPECT_EQ(file.header.suite, "small");
  EXPECT_EQ(file.header.episodes, 16u);
  for (std::size_t i = 0; i < file.rows.size(); ++i) {
    EXPECT_EQ(Cell(file.rows[i], "episode"), std::to_string(i));
    EXPECT_NE(Cell(file.rows[i], "outcome"), "");
    EXPECT_NE(Cell(file.rows[i], "path_length_m"), "");
  }
  EXPECT_NE(Cell(file.rows[0], "path_length_m"), Cell(file.rows[4], "path_length_m"))
      << "clean and noisy runs of one scene and avoider should differ";
  // The wall-clock times: a row per episode, in the same order, with real measurements.
  const std::vector<CsvRow> timings = TimingRows(dir / "jobs1");
  ASSERT_EQ(timings.size(), file.rows.size());
  for (std::size_t i = 0; i < timings.size(); ++i) {
    EXPECT_EQ(timings[i][0], Cell(file.rows[i], "episode"));
    EXPECT_EQ(timings[i][1], Cell(file.rows[i], "key"));
    EXPECT_GT(TimingNumber(timings[i], "step_time_us_mean").value_or(0), 0.0);
    EXPECT_GT(TimingNumber(timings[i], "wall_time_s").value_or(0), 0.0);
  }
}

TEST(SuiteRunner, ResumeRunsOnlyTheMissingRows) {
  const auto dir = SuiteTempDir();
  const Suite suite = SmallSuite(dir);
  RunSmall(suite, dir / "full", 2);
  const std::string full = ReadText(dir / "full" / "episodes.csv");
  const std::vector<std::string> lines = DataLines(full);
  ASSERT_EQ(lines.size(), 16u);
  // Rows 3 and 10 lost, and the order shuffled, as a killed parallel run leaves them.
  std::string partial = HeadOf(full);
  for (std::size_t i = lines.size(); i-- > 0;) {
    if (i != 3 && i != 10) partial += lines[i];
  }
  std::filesystem::create_directories(dir / "partial");
  WriteText(dir / "partial" / "episodes.csv", partial);
  const SuiteRunResult resumed = RunSmall(suite, dir / "partial", 2, /*resume=*/true);
  EXPECT_EQ(resumed.already_done, 14u);
  EXPECT_EQ(resumed.ran, 2u);
  EXPECT_EQ(ReadText(dir / "partial" / "episodes.csv"), ReadText(dir / "full" / "episodes.csv"));
  // The folder had no timings (timings/ is not committed): the two episodes run have theirs.
  const std::vector<CsvRow> timings = TimingRows(dir / "partial");
  ASSERT_EQ(timings.size(), 2u);
  EXPECT_EQ(timings[0][0], "3");
  EXPECT_EQ(timings[1][0], "10");
  // Resuming a complete set runs nothing and duplicates nothing.
  const SuiteRunResult again = RunSmall(suite, dir / "partial", 2, /*resume=*/true);
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(DataLines(ReadText(dir / "partial" / "episodes.csv")).size(), 16u);
}

// Rows of an edited suite have the same keys but are other episodes: --resume refuses to join
// them, and the shard of a resumed run must be the one it had; the rows stay as they were.
TEST(SuiteRunner, ResumeRefusesAnEditedSuiteAndAnotherShard) {
  const auto dir = SuiteTempDir();
  const Suite suite = SmallSuite(dir);
  RunSmall(suite, dir / "out", 2, false, 0, 2);
  const std::string before = ReadText(dir / "out" / "episodes.csv");
  EXPECT_NE(before.find("# suite_digest: " + SuiteDigest(suite) + "\n"), std::string::npos);
  Suite reseeded = suite;
  reseeded.seed = 8;
  Suite retuned = suite;
  retuned.avoiders[1].parameters = {{"repulsive_gain", "0.02"}};
  Suite revaried = suite;
  revaried.variants[1].noise_stddev_m = 0.06;
  for (const Suite* edited : {&reseeded, &retuned, &revaried}) {
    EXPECT_NE(SuiteDigest(*edited), SuiteDigest(suite));
    try {
      RunSmall(*edited, dir / "out", 2, /*resume=*/true, 0, 2);
      ADD_FAILURE() << "resumed rows of another suite definition";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("suite_digest"), std::string::npos) << e.what();
    }
  }
  try {
    RunSmall(suite, dir / "out", 2, /*resume=*/true, 1, 2);
    ADD_FAILURE() << "resumed shard 0/2 as shard 1/2";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected the shard of the run being resumed (0/2)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(ReadText(dir / "out" / "episodes.csv"), before);
  // A row whose outcome is no outcome (edited by hand) is refused, not counted.
  {
    std::vector<std::string> lines = DataLines(before);
    ASSERT_FALSE(lines.empty());
    std::optional<CsvRow> row = ParseCsvLine(lines[0].substr(0, lines[0].size() - 1));
    ASSERT_TRUE(row.has_value());
    (*row)[ColumnIndex("outcome")] = "bogus";
    lines[0] = FormatCsvLine(*row);
    std::string edited = HeadOf(before);
    for (const std::string& line : lines) edited += line;
    WriteText(dir / "out" / "episodes.csv", edited);
    try {
      RunSmall(suite, dir / "out", 2, /*resume=*/true, 0, 2);
      ADD_FAILURE() << "resumed a row with outcome 'bogus'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("with outcome 'bogus'"), std::string::npos) << e.what();
    }
    WriteText(dir / "out" / "episodes.csv", before);
  }
  // The same suite, loaded again from its file, resumes.
  EXPECT_EQ(SuiteDigest(LoadSuite((dir / "suite.yaml").string())), SuiteDigest(suite));
  EXPECT_EQ(RunSmall(suite, dir / "out", 2, /*resume=*/true, 0, 2).ran, 0u);
  // An edited scene file changes the digest too (it is read when the digest is taken).
  const std::string unedited = SuiteDigest(suite);
  WriteText(dir / "open.yaml", ReadText(dir / "open.yaml") + "# edited\n");
  EXPECT_NE(SuiteDigest(suite), unedited);
}

TEST(SuiteRunner, TruncatedLastLineIsDroppedAndRunAgain) {
  const auto dir = SuiteTempDir();
  const Suite suite = SmallSuite(dir);
  RunSmall(suite, dir / "full", 1);
  const std::string full = ReadText(dir / "full" / "episodes.csv");
  const std::vector<std::string> lines = DataLines(full);
  std::string killed = HeadOf(full);
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) killed += lines[i];
  killed += lines.back().substr(0, lines.back().size() / 2);  // killed mid-write: no '\n'
  std::filesystem::create_directories(dir / "killed");
  WriteText(dir / "killed" / "episodes.csv", killed);
  const EpisodesFile read = ReadEpisodesFile((dir / "killed" / "episodes.csv").string());
  EXPECT_TRUE(read.dropped_truncated);
  EXPECT_EQ(read.rows.size(), 15u);
  const SuiteRunResult resumed = RunSmall(suite, dir / "killed", 1, /*resume=*/true);
  EXPECT_EQ(resumed.ran, 1u);
  EXPECT_EQ(ReadText(dir / "killed" / "episodes.csv"), ReadText(dir / "full" / "episodes.csv"));
}

// Nothing a user ran is lost: a second run without --resume moves the first result set aside
// (DIR.previous-1, then -2) instead of overwriting it.
TEST(SuiteRunner, ExistingResultsAreMovedAsideNotOverwritten) {
  const auto dir = SuiteTempDir();
  const Suite suite = SmallSuite(dir);
  RunSmall(suite, dir / "out", 2);
  const std::string first = ReadText(dir / "out" / "episodes.csv");
  RunSmall(suite, dir / "out", 2);
  RunSmall(suite, dir / "out", 2);
  EXPECT_EQ(ReadText(dir / "out.previous-1" / "episodes.csv"), first);
  EXPECT_TRUE(std::filesystem::exists(dir / "out.previous-2" / "episodes.csv"));
  EXPECT_EQ(DataLines(ReadText(dir / "out" / "episodes.csv")).size(), 16u);
}

// Repetitions differ only by the sensor's seed: with a noiseless variant they are one episode run
// again, cell for cell, and the run says so (once, for that variant only).
TEST(SuiteRunner, RepetitionsOfANoiselessVariantAreIdenticalAndTheRunWarns) {
  const auto dir = SuiteTempDir();
  const Suite suite = SmallSuite(dir);
  std::ostringstream log;
  SuiteRunOptions options;
  options.out_dir = (dir / "out").string();
  options.progress = false;
  options.log = &log;
  RunSuite(suite, options);
  EXPECT_NE(log.str().find("warning: sensor variant 'clean' has no noise, dropout or faults on 2 "
                           "scene(s): its 2 repetitions"),
            std::string::npos)
      << log.str();
  EXPECT_EQ(log.str().find("variant 'noisy'"), std::string::npos) << log.str();
  // The premise: repetition 0 and 1 of a clean episode agree in every cell but seed and key;
  // the noisy ones do not all agree.
  const EpisodesFile file = ReadEpisodesFile((dir / "out" / "episodes.csv").string());
  const std::vector<std::string>& columns = EpisodeColumns();
  auto same_but_seed = [&](const CsvRow& a, const CsvRow& b) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string& name = columns[c];
      if (name == "seed" || name == "key" || name == "repetition" || name == "episode" ||
          name == "trace_file") {
        continue;
      }
      if (a[c] != b[c]) return false;
    }
    return true;
  };
  int clean_pairs = 0, noisy_differ = 0;
  for (std::size_t i = 0; i + 1 < file.rows.size(); i += 2) {
    const bool clean = Cell(file.rows[i], "variant") == "clean";
    if (clean) {
      EXPECT_TRUE(same_but_seed(file.rows[i], file.rows[i + 1])) << Cell(file.rows[i], "key");
      ++clean_pairs;
    } else {
      noisy_differ += !same_but_seed(file.rows[i], file.rows[i + 1]);
    }
  }
  EXPECT_EQ(clean_pairs, 4);
  EXPECT_GT(noisy_differ, 0);
}

using BinaryRun = testing::CommandRun;
constexpr auto RunBinary = testing::RunOabench;

TEST(SuiteRunner, ShardsMergeIntoTheUnshardedRun) {
  const auto dir = SuiteTempDir();
  const Suite suite = SmallSuite(dir);
  RunSmall(suite, dir / "full", 2);
  const SuiteRunResult first = RunSmall(suite, dir / "shard0", 1, false, 0, 2);
  const SuiteRunResult second = RunSmall(suite, dir / "shard1", 1, false, 1, 2);
  EXPECT_EQ(first.ran, 8u);
  EXPECT_EQ(second.ran, 8u);
  const BinaryRun merge =
      RunBinary("merge " + (dir / "shard1").string() + " " + (dir / "shard0").string() + " --out " +
                (dir / "merged").string() + " --no-plots");
  ASSERT_EQ(merge.exit_code, 0) << merge.out;
  EXPECT_NE(merge.out.find("Suite small: 16 episodes"), std::string::npos) << merge.out;
  EXPECT_EQ(ReadText(dir / "merged" / "episodes.csv"), ReadText(dir / "full" / "episodes.csv"));
  // The shards' wall-clock times are merged too, a row per episode in the canonical order.
  const std::vector<CsvRow> timings = TimingRows(dir / "merged");
  ASSERT_EQ(timings.size(), 16u);
  for (std::size_t i = 0; i < timings.size(); ++i) EXPECT_EQ(timings[i][0], std::to_string(i));
  // Exactly one header.
  const std::string merged = ReadText(dir / "merged" / "episodes.csv");
  EXPECT_EQ(merged.find("\nepisode,"), merged.rfind("\nepisode,"));
  EXPECT_TRUE(std::filesystem::exists(dir / "merged" / "summary.md"));
}

// Nothing a user ran is lost by a merge either: a --out folder holding other results (here a
// whole run) is moved aside first; one of the inputs as --out merges in place.
TEST(SuiteRunner, MergeMovesOtherResultsAsideAndMergesIntoAnInputInPlace) {
  const auto dir = SuiteTempDir();
  const Suite suite = SmallSuite(dir);
  RunSmall(suite, dir / "full", 2);
  RunSmall(suite, dir / "shard0", 1, false, 0, 2);
  RunSmall(suite, dir / "shard1", 1, false, 1, 2);
  const std::string earlier = ReadText(dir / "full" / "episodes.csv");
  const BinaryRun into_other = RunBinary("merge " + (dir / "shard0").string() + " --out " +
                                         (dir / "full").string() + " --no-plots");
  ASSERT_EQ(into_other.exit_code, 0) << into_other.out;
  EXPECT_NE(into_other.out.find("oabench merge: earlier results in"), std::string::npos)
      << into_other.out;
  EXPECT_EQ(ReadText(dir / "full.previous-1" / "episodes.csv"), earlier);
  EXPECT_EQ(DataLines(ReadText(dir / "full" / "episodes.csv")).size(), 8u);

  const BinaryRun in_place =
      RunBinary("merge " + (dir / "shard0").string() + " " + (dir / "shard1").string() + " --out " +
                (dir / "shard0").string() + " --no-plots");
  ASSERT_EQ(in_place.exit_code, 0) << in_place.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "shard0.previous-1"));
  EXPECT_EQ(ReadText(dir / "shard0" / "episodes.csv"),
            ReadText(dir / "full.previous-1" / "episodes.csv"));
  EXPECT_EQ(TimingRows(dir / "shard0").size(), 16u);
}

// The plots of a run: success rates get one 4-inch panel per sensor variant (here clean and
// noisy: 6 x 8.5 inches at 100 dpi), trajectories one picture per scene.
TEST(SuiteRunner, PlotsShowEverySensorVariantsSuccessRates) {
  const auto dir = SuiteTempDir();
  SmallSuite(dir);
  const BinaryRun run = RunBinary("run " + (dir / "suite.yaml").string() + " --out " +
                                  (dir / "out").string() + " --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_EQ(testing::PngSize(dir / "out" / "plots" / "success_rates.png"), std::make_pair(600, 850))
      << run.out;
  EXPECT_NE(testing::PngSize(dir / "out" / "plots" / "paired_outcomes.png").first, 0) << run.out;
}

// Paired tests come with every run, plots or not: here of pf_strong against pf (no orm in the
// suite, so its first avoider), per variant for each scene's family and for all of them.
TEST(SuiteRunner, RunsPairTheAvoidersEvenWithoutPlots) {
  const auto dir = SuiteTempDir();
  SmallSuite(dir);
  const BinaryRun run = RunBinary("run " + (dir / "suite.yaml").string() + " --out " +
                                  (dir / "out").string() + " --quiet --no-plots");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find((dir / "out" / "paired.md").string()), std::string::npos) << run.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "plots"));
  const std::string paired = ReadText(dir / "out" / "paired.csv");
  EXPECT_EQ(std::count(paired.begin(), paired.end(), '\n'), 7) << paired;  // header, 2 x 3
  for (const std::string row :
       {"\nclean,file:open,pf_strong,pf,2,", "\nnoisy,all,pf_strong,pf,4,"}) {
    EXPECT_NE(paired.find(row), std::string::npos) << row << " in\n" << paired;
  }
}

TEST(SuiteRunner, MergeRefusesShardsOfDifferentSuiteDefinitions) {
  const auto dir = SuiteTempDir();
  const Suite suite = SmallSuite(dir);
  Suite reseeded = suite;
  reseeded.seed = 8;
  RunSmall(suite, dir / "shard0", 1, false, 0, 2);
  RunSmall(reseeded, dir / "shard1", 1, false, 1, 2);
  const BinaryRun merge =
      RunBinary("merge " + (dir / "shard0").string() + " " + (dir / "shard1").string() + " --out " +
                (dir / "merged").string() + " --no-plots");
  EXPECT_EQ(merge.exit_code, 2) << merge.out;
  EXPECT_NE(merge.out.find("shard1/episodes.csv: expected rows of the suite definition that"),
            std::string::npos)
      << merge.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "merged"));
}

// An avoider whose Step() throws on its third step: a real failure, as a broken plug-in would.
class ThrowingAvoider : public Avoider {
 public:
  std::string_view name() const override { return "throwing"; }

 protected:
  void DoReset() override { steps_ = 0; }
  void DoStep(const AvoiderInput& input, AvoiderOutput* output) override {
    if (++steps_ == 3) throw std::runtime_error("deliberate failure at step 3");
    output->direction_R = input.goal_R.normalized();
  }

 private:
  int steps_ = 0;
};

TEST(SuiteRunner, AThrowingAvoiderGivesAnErrorRowAndTheSuiteGoesOn) {
  const auto dir = SuiteTempDir();
  const Suite suite = SmallSuite(dir, "  - {id: thrower, type: straight}\n");
  SuiteRunOptions options;
  options.out_dir = (dir / "out").string();
  options.jobs = 2;
  options.progress = false;
  const SuiteRunResult result = RunSuite(suite, options, [](const SuiteAvoider& entry) {
    if (entry.id == "thrower") return std::unique_ptr<Avoider>(new ThrowingAvoider());
    return CreateAvoider(entry.type, entry.parameters);
  });
  EXPECT_EQ(result.ran, 24u);
  EXPECT_EQ(result.errors, 8u);
  const EpisodesFile file = ReadEpisodesFile(options.out_dir + "/episodes.csv");
  ASSERT_EQ(file.rows.size(), 24u);
  for (const CsvRow& row : file.rows) {
    if (Cell(row, "avoider") == "thrower") {
      EXPECT_EQ(Cell(row, "outcome"), "error");
      EXPECT_NE(Cell(row, "error").find("deliberate failure at step 3"), std::string::npos);
    } else {
      EXPECT_NE(Cell(row, "outcome"), "error") << Cell(row, "error");
    }
  }
}

// An avoider that asks for zero speed: the robot stays at the start until the time limit.
class StandStillAvoider : public Avoider {
 public:
  std::string_view name() const override { return "stand_still"; }

 protected:
  void DoReset() override {}
  void DoStep(const AvoiderInput& input, AvoiderOutput* output) override {
    output->direction_R = input.goal_R.normalized();
    output->speed_mps = 0.0;
  }
};

// time_limit_factor: a robot that never moves times out at k x the reference time of its scene
// (the reference path around a wall, over the robot's max speed), the limit written in the
// time_limit_s column; another entry's flat limit is kept as it is.
TEST(SuiteRunner, TimeLimitFactorStopsAStalledRobotAtKTimesTheReferenceTime) {
  const auto dir = SuiteTempDir();
  WriteSmallScenes(dir);
  WriteText(dir / "wall.yaml",
            "name: wall\nsensor: { resolution_deg: 12, range: 4 }\n"
            "start: { position: [0, 0, 1] }\ngoal: { position: [2.5, 0, 1] }\n"
            "bounds: { min: [-1, -2, 0], max: [3.5, 2, 2] }\ntime_limit: 100\n"
            "obstacles:\n  - box: { center: [1.2, 0, 1], size: [0.1, 1.6, 2] }\n");
  WriteText(dir / "suite.yaml",
            "name: factor\ntime_limit_factor: 2\ntraces: false\n"
            "scenes:\n  - wall.yaml\n  - {file: open.yaml, time_limit: 3}\n"
            "avoiders: [straight]\n");
  const Suite suite = LoadSuite((dir / "suite.yaml").string());
  SuiteRunOptions options;
  options.out_dir = (dir / "out").string();
  options.jobs = 1;
  options.progress = false;
  RunSuite(suite, options,
           [](const SuiteAvoider&) { return std::unique_ptr<Avoider>(new StandStillAvoider()); });
  const EpisodesFile file = ReadEpisodesFile(options.out_dir + "/episodes.csv");
  ASSERT_EQ(file.rows.size(), 2u);
  const CsvRow& wall = file.rows[0];
  ASSERT_EQ(Cell(wall, "reference_status"), "solved");
  EXPECT_EQ(Cell(wall, "outcome"), "timeout");
  const double reference_m = std::stod(Cell(wall, "reference_length_m"));
  EXPECT_GT(reference_m, 2.5);  // around the wall, longer than the straight line
  const double limit_s = std::stod(Cell(wall, "time_limit_s"));
  EXPECT_NEAR(limit_s, 2.0 * reference_m / 0.3, 1e-6);
  // The episode ends at the first control period at or past the limit (T = 0.25 s), well
  // before the scene file's own 100 s.
  const double time_s = std::stod(Cell(wall, "time_s"));
  EXPECT_GE(time_s, limit_s - 1e-6);
  EXPECT_LT(time_s, limit_s + 0.25);
  const CsvRow& open = file.rows[1];
  EXPECT_EQ(Cell(open, "time_limit_s"), "3");
  EXPECT_EQ(Cell(open, "outcome"), "timeout");
  EXPECT_DOUBLE_EQ(std::stod(Cell(open, "time_s")), 3.0);
}

TEST(SuiteCli, RunWritesEveryOutputAndRejectsBadInput) {
  const auto dir = SuiteTempDir();
  WriteSmallScenes(dir);
  WriteText(dir / "suite.yaml", SmallSuiteText());
  const BinaryRun help = RunBinary("run --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("usage: oabench run SUITE"), std::string::npos);
  EXPECT_EQ(RunBinary("merge --help").exit_code, 0);
  testing::SpawnOptions streams;
  streams.stdout_path = (dir / "stdout.txt").string();
  streams.stderr_path = (dir / "stderr.txt").string();
  const pid_t pid = testing::SpawnOabench({"run", (dir / "suite.yaml").string(), "--out",
                                           (dir / "out").string(), "--jobs", "2", "--no-plots"},
                                          streams);
  ASSERT_EQ(testing::ExitCode(testing::WaitForChild(pid)), 0) << ReadText(dir / "stderr.txt");
  // On stdout, the headline columns: a line per avoider and sensor under each family's name,
  // every line within 120 columns.
  const std::string printed = ReadText(dir / "stdout.txt");
  EXPECT_NE(printed.find("\nfile:open\n  pf "), std::string::npos) << printed;
  EXPECT_NE(printed.find("success [95% CI]"), std::string::npos) << printed;
  std::istringstream lines(printed);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_LE(line.size(), kTerminalWidth) << line;
  }
  for (const char* file : {"episodes.csv", "summary.md", "summary.csv", "summary.tex",
                           "timings/episodes.csv", "timings/summary.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / file)) << file;
  }
  // Again without --resume: the earlier results are moved aside whole, untouched, and a fresh
  // run writes the same episodes.csv, byte for byte.
  const std::string before = ReadText(dir / "out" / "episodes.csv");
  const BinaryRun again = RunBinary("run " + (dir / "suite.yaml").string() + " --out " +
                                    (dir / "out").string() + " --no-plots");
  EXPECT_EQ(again.exit_code, 0) << again.out;
  EXPECT_NE(again.out.find("moved to"), std::string::npos) << again.out;
  EXPECT_EQ(ReadText(dir / "out.previous-1" / "episodes.csv"), before);
  EXPECT_EQ(ReadText(dir / "out" / "episodes.csv"), before);
  EXPECT_EQ(RunBinary("run " + (dir / "suite.yaml").string() + " --shard 2/2").exit_code, 2);
  WriteText(dir / "bad.yaml", "name: bad\nscenes: [open.yaml]\navoiders: [nobody]\n");
  const BinaryRun bad = RunBinary("run " + (dir / "bad.yaml").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.out.find("bad.yaml:3:12: avoiders[0]"), std::string::npos) << bad.out;
}

}  // namespace
}  // namespace oabench
