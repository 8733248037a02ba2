#include "experiments/suite_outputs.h"

#include <cstdlib>
#include <string>
#include <vector>

#include "experiments/atomic_file.h"
#include "experiments/claims_table.h"
#include "experiments/python_plot.h"
#include "experiments/suite_timings.h"
#include "experiments/summary.h"

namespace oabench {

namespace {

// Runs experiments/plots/SCRIPT on the result folder; a failure is a warning: the results the
// C++ side wrote are complete without it.
bool RunAnalysisScript(const std::string& script, const std::vector<std::string>& arguments,
                       std::ostream& log) {
  const std::string command = PlotScriptCommand(script, arguments) + " >&2";
  const int status = std::system(command.c_str());
  if (status == 0) return true;
  log << "warning: " << script << " failed (" << command << " exit status " << status
      << "); the results in " << arguments.front() << " are complete without it\n";
  return false;
}

// The paired tests (experiments/plots/paired_tests.py: paired.md and .csv, and with `plots` their
// outcome plot), then the plots (plot_suite.py).
void RunAnalysisScripts(const std::string& dir, bool plots, std::ostream& out, std::ostream& log) {
  if (FindAnalysisPython().empty()) {
    log << "warning: no paired tests and no plots: no " << kAnalysisPythonNeeds << "\n";
    return;
  }
  std::vector<std::string> paired_arguments = {dir};
  if (plots) paired_arguments.push_back("--plot");
  if (RunAnalysisScript("paired_tests.py", paired_arguments, log)) {
    out << "Paired tests: " << dir << "/paired.md\n";
    out.flush();
  }
  if (plots && RunAnalysisScript("plot_suite.py", {dir}, log)) {
    log << "plots in " << dir << "/plots/\n";
  }
}

}  // namespace

void FinishResultSet(const std::string& dir, const std::vector<CsvRow>& rows, const Suite* suite,
                     const std::string& suite_name, std::size_t expected_episodes, bool plots,
                     std::ostream& out, std::ostream& log) {
  SummaryInputs inputs;
  inputs.rows = &rows;
  inputs.suite = suite;
  inputs.suite_name = suite_name;
  inputs.expected_episodes = expected_episodes;
  WriteSummaryFiles(dir, inputs);
  const bool claims = suite != nullptr && !suite->claims.empty();
  if (claims) {
    WriteClaimsFiles(dir, ClaimsInputs{&suite->claims, &rows, suite_name, expected_episodes});
  }
  const std::vector<CsvRow> timings =
      TimingsOfEpisodes(ReadTimingRows(TimingsFolder(dir) + "/episodes.csv"), rows);
  if (!timings.empty()) {
    WriteFileAtomically(TimingsFolder(dir) + "/summary.csv",
                        [&](std::ostream& csv) { WriteTimingSummaryCsv(rows, timings, csv); });
  }
  WriteSummaryTerminal(inputs, dir + "/summary.md", out);
  if (claims) {
    out << "\nClaims (" << suite->claims.size() << ", each figure defined there): " << dir
        << "/claims.md\n";
  }
  out.flush();
  RunAnalysisScripts(dir, plots, out, log);
}

}  // namespace oabench
