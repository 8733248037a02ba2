#include <iostream>
#include <optional>

#include "algorithms/input_error.h"
#include "experiments/command_line.h"
#include "experiments/commands.h"
#include "experiments/suite.h"
#include "experiments/suite_outputs.h"
#include "experiments/suite_results.h"
#include "experiments/suite_runner.h"

namespace oabench {

namespace {

constexpr const char* kRunHelp =
    R"(usage: oabench run SUITE [--out DIR] [--jobs N] [--shard I/N] [--resume] [--no-plots]
                   [--quiet]

Runs an experiment suite (YAML; see experiments/suites/README.md): every scene x variant x
avoider x repetition, each episode seeded from the suite seed and its key, so results are the
same for any --jobs. Each finished episode is appended to DIR/episodes.csv at once; at the end
the file is in the canonical episode order, and DIR/summary.md, summary.csv, summary.tex, the
paired tests of each avoider against orm or the suite's first avoider (paired.md, paired.csv:
McNemar on success, Wilcoxon on path ratio and time), DIR/plots/ and, when the suite declares
claims, DIR/claims.md and claims.csv are written, and the summary's headline columns printed.
Wall-clock times (compute time per step, wall time, host) go to DIR/timings/, apart from the
results. Exit 0 when the suite ran (episodes that end
in `error` included); exit 2 for bad input.

options:
  --out DIR      output folder (default: the suite's `output`, else results/<suite name>/)
  --jobs N       worker threads (default: one per core)
  --shard I/N    run only every N-th episode starting at I (0 <= I < N); join the shards'
                 folders with `oabench merge`
  --resume       keep the rows already in DIR/episodes.csv and run only the missing episodes
                 (a truncated last line, from a killed run, is dropped and run again); without
                 it, a DIR holding earlier results is moved aside to DIR.previous-N first
  --no-plots     no plots (the paired tests, paired.md, still run)
  --quiet        no progress on stderr
)";

void ParseShard(const ArgumentReader& reader, const std::string& text, SuiteRunOptions* options) {
  const std::size_t slash = text.find('/');
  const auto whole = [](const std::string& s, int* value) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) {
      return false;
    }
    *value = std::stoi(s);
    return true;
  };
  int index = 0, count = 0;
  if (slash == std::string::npos || !whole(text.substr(0, slash), &index) ||
      !whole(text.substr(slash + 1), &count) || count < 1 || index >= count) {
    reader.Fail("--shard: expected I/N with whole numbers 0 <= I < N, got '" + text + "'");
  }
  options->shard_index = index;
  options->shard_count = count;
}

}  // namespace

int RunRunCommand(std::vector<std::string> arguments) {
  ArgumentReader reader("run", std::move(arguments));
  std::optional<std::string> suite_path;
  std::string out_dir;
  SuiteRunOptions options;
  bool plots = true;
  while (!reader.done()) {
    const std::string flag = reader.Take();
    if (flag == "--help" || flag == "-h") {
      std::cout << kRunHelp;
      return 0;
    } else if (flag == "--out") {
      out_dir = reader.TakeValue(flag);
    } else if (flag == "--jobs") {
      options.jobs = static_cast<int>(reader.TakeUnsigned(flag, 1, 1024));
    } else if (flag == "--shard") {
      ParseShard(reader, reader.TakeValue(flag), &options);
    } else if (flag == "--resume") {
      options.resume = true;
    } else if (flag == "--no-plots") {
      plots = false;
    } else if (flag == "--quiet") {
      options.progress = false;
    } else if (!flag.empty() && flag[0] == '-') {
      reader.FailUnknownOption(flag);
    } else if (suite_path) {
      reader.Fail("one suite file expected, got a second: '" + flag + "'");
    } else {
      suite_path = flag;
    }
  }
  if (!suite_path) reader.FailMissing("a suite file");
  const Suite suite = LoadSuite(*suite_path);
  options.out_dir = SuiteOutputDir(suite, out_dir);
  const SuiteRunResult result = RunSuite(suite, options);
  std::cerr << "ran " << result.ran << " episodes (" << result.already_done << " already done, "
            << result.errors << " errors) in " << result.wall_time_s << " s wall, "
            << result.simulated_time_s << " s simulated; results in " << options.out_dir << "/\n";
  const EpisodesFile file = ReadEpisodesFile(options.out_dir + "/episodes.csv");
  FinishResultSet(options.out_dir, file.rows, &suite, suite.name, file.header.episodes, plots,
                  std::cout, std::cerr);
  return 0;
}

}  // namespace oabench
