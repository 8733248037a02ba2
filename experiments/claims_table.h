#pragma once

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/suite_claims.h"
#include "experiments/suite_results.h"
#include "experiments/summary.h"

namespace oabench {

// One figure of one claim for one (avoider, variant).
struct ClaimFigureValue {
  std::size_t n = 0;  // the episodes it is over (for a metric: those where the metric is defined)
  std::optional<double> value;       // none when n = 0
  std::optional<Interval> interval;  // rates and shares: the 95% Wilson interval
};

// One row of the claims table: a claim measured on one avoider's (and variant's) episodes of the
// claim's families.
struct ClaimRow {
  std::size_t claim = 0;  // index into the claims
  std::string avoider;
  std::string variant;
  std::size_t solvable = 0;  // the claim's families' solvable episodes of this avoider and variant
  std::size_t unsolvable = 0;
  std::size_t successes = 0;
  std::vector<ClaimFigureValue> figures;  // one per figure of the claim
};

// Every claim x avoider x variant that has episodes, claims in their order, avoiders and
// variants in the order of the rows (episodes.csv's canonical order). Unsolvable episodes are
// left out of every figure; an empty or NaN metric cell leaves that episode out of the metric's
// figures.
std::vector<ClaimRow> ComputeClaims(const std::vector<SuiteClaim>& claims,
                                    const std::vector<CsvRow>& rows);

struct ClaimsInputs {
  const std::vector<SuiteClaim>* claims = nullptr;
  const std::vector<CsvRow>* rows = nullptr;
  std::string suite_name;
  std::size_t expected_episodes = 0;  // 0: unknown
};
// claims.md: a preamble with every claim's statement, source, families and figure definitions,
// then per claim a table with a row per avoider (and variant).
void WriteClaimsMarkdown(const ClaimsInputs& inputs, std::ostream& out);
// claims.csv: a row per claim x avoider x variant x figure, with its n, value and interval.
void WriteClaimsCsv(const ClaimsInputs& inputs, std::ostream& out);
// DIR/claims.md and DIR/claims.csv, each whole or not at all.
void WriteClaimsFiles(const std::string& dir, const ClaimsInputs& inputs);

}  // namespace oabench
