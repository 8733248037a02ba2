#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "experiments/suite.h"
#include "experiments/suite_results.h"

namespace oabench {

// What `oabench run` and `oabench merge` do once DIR/episodes.csv is complete: summary.md, .csv
// and .tex, timings/summary.csv (when there are timings), claims.md and claims.csv (when the
// suite declares claims: experiments/claims_table.h), then the plots
// (experiments/plots/plot_suite.py) when `plots` is set and python3 is there. A plotting failure
// is a warning on `log`, never an error: the results are on disk. Prints the summary's headline
// columns on `out` (WriteSummaryTerminal).
void FinishResultSet(const std::string& dir, const std::vector<CsvRow>& rows, const Suite* suite,
                     const std::string& suite_name, std::size_t expected_episodes, bool plots,
                     std::ostream& out, std::ostream& log);

}  // namespace oabench
