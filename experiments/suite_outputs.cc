#include "experiments/suite_outputs.h"

#include <cstdlib>
#include <filesystem>

#include "experiments/atomic_file.h"
#include "experiments/claims_table.h"
#include "experiments/python_plot.h"
#include "experiments/suite_timings.h"
#include "experiments/summary.h"

namespace oabench {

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
  if (!plots) return;
  const std::string script = PlotScriptsFolder() + "/plot_suite.py";
  std::error_code error;
  if (!std::filesystem::is_regular_file(script, error)) {
    log << "warning: no plots: " << script << " not found\n";
    return;
  }
  if (FindPythonWithMatplotlib().empty()) {
    log << "warning: no plots: no python3 with matplotlib (Debian: python3-matplotlib)\n";
    return;
  }
  const std::string command = PlotScriptCommand("plot_suite.py", {dir}) + " >&2";
  const int status = std::system(command.c_str());
  if (status != 0) {
    log << "warning: plotting failed (" << command << " exit status " << status
        << "); the results in " << dir << " are complete\n";
  } else {
    log << "plots in " << dir << "/plots/\n";
  }
}

}  // namespace oabench
