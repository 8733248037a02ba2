#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "algorithms/input_error.h"
#include "experiments/atomic_file.h"
#include "experiments/command_line.h"
#include "experiments/commands.h"
#include "experiments/suite.h"
#include "experiments/suite_outputs.h"
#include "experiments/suite_results.h"
#include "experiments/suite_timings.h"

namespace oabench {

namespace {

constexpr const char* kMergeHelp = R"(usage: oabench merge DIR... --out DIR

Merges the output folders of `oabench run --shard I/N` (or of interrupted runs) into one result
set, identical to an unsharded run: DIR/episodes.csv with one header and the rows in the
canonical episode order (a key present twice is kept once), the traces, the wall-clock times of
DIR/timings/ (those the inputs have), summary.md, summary.csv, summary.tex (the headline columns
printed), the paired tests (paired.md, paired.csv), claims.md and claims.csv when the suite
declares claims, and the plots. Every input
must hold the same suite. Exit 2 for bad input.

options:
  --out DIR      the merged folder (created if missing); one of the inputs merges in place,
                 and any other folder holding results is moved aside to DIR.previous-N first
  --no-plots     no plots (the paired tests, paired.md, still run)
)";

}  // namespace

int RunMergeCommand(std::vector<std::string> arguments) {
  namespace fs = std::filesystem;
  ArgumentReader reader("merge", std::move(arguments));
  std::vector<std::string> inputs;
  std::optional<std::string> out_dir;
  bool plots = true;
  while (!reader.done()) {
    const std::string flag = reader.Take();
    if (flag == "--help" || flag == "-h") {
      std::cout << kMergeHelp;
      return 0;
    } else if (flag == "--out") {
      out_dir = reader.TakeValue(flag);
    } else if (flag == "--no-plots") {
      plots = false;
    } else if (!flag.empty() && flag[0] == '-') {
      reader.FailUnknownOption(flag);
    } else {
      inputs.push_back(flag);
    }
  }
  if (inputs.empty()) reader.FailMissing("the result folders to merge");
  if (!out_dir) reader.FailMissing("--out DIR");

  // Everything is read and checked before anything is written.
  std::vector<CsvRow> rows;
  std::vector<CsvRow> timings;  // the inputs' wall-clock times, where they have them
  EpisodesHeader first;
  std::string digest, digest_input;  // the first input that recorded a suite digest
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    EpisodesFile file = ReadEpisodesFile(inputs[i] + "/episodes.csv");
    if (file.dropped_truncated || file.dropped_malformed > 0) {
      std::cerr << "warning: " << inputs[i]
                << "/episodes.csv: dropped an incomplete row (run it again with --resume)\n";
    }
    if (i == 0) {
      first = file.header;
    } else if (file.header.suite != first.suite || file.header.episodes != first.episodes) {
      throw InputError(inputs[i] + "/episodes.csv: holds suite '" + file.header.suite + "' (" +
                       std::to_string(file.header.episodes) + " episodes), expected '" +
                       first.suite + "' (" + std::to_string(first.episodes) + " episodes) like " +
                       inputs[0]);
    }
    // Shards of one suite edited in between (a seed, a parameter, a scene file) share keys but
    // not episodes.
    const std::string& own = file.header.suite_digest;
    if (!own.empty() && digest.empty()) {
      digest = own;
      digest_input = inputs[i];
    } else if (!own.empty() && own != digest) {
      throw InputError(inputs[i] + "/episodes.csv: expected rows of the suite definition that " +
                       digest_input + " holds (suite_digest " + digest + "), got suite_digest " +
                       own +
                       ": the suite's seed, scenes, avoiders, parameters, sensor variants or time "
                       "limits changed between the runs");
    }
    for (CsvRow& row : file.rows) rows.push_back(std::move(row));
    for (CsvRow& row : ReadTimingRows(TimingsFolder(inputs[i]) + "/episodes.csv")) {
      timings.push_back(std::move(row));
    }
  }
  rows = CanonicalRows(std::move(rows));
  timings = TimingsOfEpisodes(std::move(timings), rows);

  std::error_code error;
  // Into one of the inputs: merged in place (its rows are among the merged ones). Any other
  // folder holding results is moved aside whole first, as `oabench run` does.
  bool in_place = false;
  for (const std::string& input : inputs) in_place |= fs::equivalent(input, *out_dir, error);
  if (!in_place) {
    MoveEarlierResultsAside(*out_dir, "oabench merge", "--out", "choose another --out");
  }
  CreateResultsFolder(*out_dir, "--out");
  // Traces, their step times and the scenes' geometry (for the plots), each file copied whole or
  // not at all; the temporaries of a killed run or merge are neither copied nor left behind.
  for (const char* sub : {"traces", "scenes", "timings/traces"}) {
    const fs::path target = fs::path(*out_dir) / sub;
    RemoveStaleTemporaries(target.string());
    for (const std::string& input : inputs) {
      const fs::path source = fs::path(input) / sub;
      if (!fs::is_directory(source, error)) continue;
      if (fs::equivalent(fs::path(input), fs::path(*out_dir), error)) continue;
      fs::create_directories(target, error);
      for (const auto& entry : fs::directory_iterator(source)) {
        const std::string name = entry.path().filename().string();
        if (!entry.is_regular_file() || IsTemporaryFileName(name)) continue;
        CopyFileAtomically(entry.path().string(), (target / name).string());
      }
    }
  }
  RemoveStaleTemporaries(*out_dir);
  RemoveStaleTemporaries(TimingsFolder(*out_dir));
  EpisodesHeader header =
      MakeEpisodesHeader(first.suite, first.suite_file, first.episodes,
                         rows.size() == first.episodes ? "all" : "merged (incomplete)");
  header.suite_digest = digest;
  CreateResultsFolder(TimingsFolder(*out_dir), "--out");
  WriteTimingsFile(TimingsFolder(*out_dir) + "/episodes.csv", timings);
  WriteEpisodesFile(*out_dir + "/episodes.csv", header, rows);
  if (rows.size() != first.episodes) {
    std::cerr << "warning: " << rows.size() << " of " << first.episodes
              << " episodes; the merged set is incomplete\n";
  }
  // The suite, when its file is still there, adds its published figures to the summary.
  std::unique_ptr<Suite> suite;
  try {
    if (!first.suite_file.empty()) suite = std::make_unique<Suite>(LoadSuite(first.suite_file));
  } catch (const InputError&) {
    suite.reset();
  }
  FinishResultSet(*out_dir, rows, suite.get(), first.suite, first.episodes, plots, std::cout,
                  std::cerr);
  return 0;
}

}  // namespace oabench
