#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "experiments/suite.h"
#include "experiments/suite_results.h"

namespace oabench {

// What `oabench run` and `oabench merge` do once DIR/episodes.csv is complete: summary.md, .csv
// and .tex, timings/summary.csv (when there are timings), claims.md and claims.csv (when the
// suite declares claims: experiments/claims_table.h), the paired tests against one avoider
// (experiments/plots/paired_tests.py: paired.md and paired.csv), then, when `plots` is set, the
// plots (plot_suite.py, and paired_tests.py's outcome plot). The Python steps need
// FindAnalysisPython(); their failure is a warning on `log`, never an error: what the C++ side
// wrote is on disk. Prints the summary's headline columns on `out` (WriteSummaryTerminal).
void FinishResultSet(const std::string& dir, const std::vector<CsvRow>& rows, const Suite* suite,
                     const std::string& suite_name, std::size_t expected_episodes, bool plots,
                     std::ostream& out, std::ostream& log);

}  // namespace oabench
