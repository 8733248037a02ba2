#include "experiments/claims_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "experiments/atomic_file.h"

namespace oabench {

namespace {

bool IsRateLike(const ClaimFigure& figure) {
  return figure.statistic == ClaimStatistic::kRate ||
         figure.statistic == ClaimStatistic::kShareAbove;
}

ClaimFigureValue Share(std::size_t count, std::size_t n) {
  ClaimFigureValue result;
  result.n = n;
  if (n == 0) return result;
  result.value = static_cast<double>(count) / static_cast<double>(n);
  result.interval = WilsonInterval(count, n);
  return result;
}

// The figure's metric over the chosen episodes of `solvable`, those where it is defined.
std::vector<double> MetricValues(const ClaimFigure& figure,
                                 const std::vector<const CsvRow*>& solvable) {
  std::vector<double> values;
  for (const CsvRow* row : solvable) {
    if (figure.over == ClaimEpisodes::kSuccesses && Cell(*row, "outcome") != "success") continue;
    const std::optional<double> value = CellNumber(*row, figure.metric);
    if (value && !std::isnan(*value)) values.push_back(*value);
  }
  return values;
}

ClaimFigureValue Measure(const ClaimFigure& figure, const std::vector<const CsvRow*>& solvable) {
  if (figure.statistic == ClaimStatistic::kRate) {
    const std::size_t count =
        std::count_if(solvable.begin(), solvable.end(),
                      [&](const CsvRow* row) { return Cell(*row, "outcome") == figure.outcome; });
    return Share(count, solvable.size());
  }
  const std::vector<double> values = MetricValues(figure, solvable);
  if (figure.statistic == ClaimStatistic::kShareAbove) {
    const std::size_t count =
        std::count_if(values.begin(), values.end(), [&](double v) { return v > figure.threshold; });
    return Share(count, values.size());
  }
  ClaimFigureValue result;
  result.n = values.size();
  if (values.empty()) return result;
  if (figure.statistic == ClaimStatistic::kMean) {
    result.value =
        std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  } else {
    result.value = Quantile(values, *ClaimQuantile(figure));
  }
  return result;
}

// A rate as "62% [53%, 70%]"; any other value with 3 significant digits; "-" for none.
std::string FormatValue(const ClaimFigure& figure, const ClaimFigureValue& value) {
  if (!value.value) return "-";
  char text[64];
  if (IsRateLike(figure)) {
    std::snprintf(text, sizeof(text), "%.0f%% [%.0f%%, %.0f%%]", 100.0 * *value.value,
                  100.0 * value.interval->low, 100.0 * value.interval->high);
  } else {
    std::snprintf(text, sizeof(text), "%.3g", *value.value);
  }
  return text;
}

std::string CsvNumber(const std::optional<double>& value) {
  if (!value) return "";
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", *value);
  return text;
}

std::string JoinFamilies(const SuiteClaim& claim, const char* separator, const char* quote) {
  std::string text;
  for (const std::string& family : claim.families) {
    text += (text.empty() ? "" : separator) + std::string(quote) + family + quote;
  }
  return text;
}

bool SeveralVariants(const std::vector<ClaimRow>& rows) {
  for (const ClaimRow& row : rows) {
    if (row.variant != rows.front().variant) return true;
  }
  return false;
}

// The claim's heading, definitions and table; `rows` are the claim's own.
void WriteClaimSection(const SuiteClaim& claim, std::size_t number,
                       const std::vector<ClaimRow>& rows, bool variants, std::ostream& out) {
  out << "\n## " << number << ". `" << claim.name << "`: " << claim.statement << "\n\n";
  if (!claim.source.empty()) out << "Claimed in: " << claim.source << ".  \n";
  out << "Families: " << JoinFamilies(claim, ", ", "`") << ".  \nFigures:\n\n";
  for (const ClaimFigure& figure : claim.figures) {
    out << "- **" << ClaimFigureLabel(figure) << "**: " << ClaimFigureDefinition(figure) << ".\n";
  }
  if (!claim.note.empty()) out << "\n" << claim.note << "\n";
  out << "\n| avoider |" << (variants ? " variant |" : "") << " solvable | successes |";
  for (const ClaimFigure& figure : claim.figures) {
    out << " " << ClaimFigureLabel(figure) << (IsRateLike(figure) ? " [95% CI]" : "") << " |";
  }
  out << "\n|---|" << (variants ? "---|" : "") << "---|---|";
  for (std::size_t i = 0; i < claim.figures.size(); ++i) out << "---|";
  out << "\n";
  for (const ClaimRow& row : rows) {
    out << "| " << row.avoider << " |" << (variants ? " " + row.variant + " |" : "") << " "
        << row.solvable
        << (row.unsolvable > 0 ? " (+" + std::to_string(row.unsolvable) + " unsolvable)" : "")
        << " | " << row.successes << " |";
    for (std::size_t i = 0; i < claim.figures.size(); ++i) {
      out << " " << FormatValue(claim.figures[i], row.figures[i]) << " |";
    }
    out << "\n";
  }
}

}  // namespace

std::vector<ClaimRow> ComputeClaims(const std::vector<SuiteClaim>& claims,
                                    const std::vector<CsvRow>& rows) {
  std::vector<ClaimRow> table;
  const std::vector<std::string> avoiders = DistinctCells(rows, "avoider");
  const std::vector<std::string> variants = DistinctCells(rows, "variant");
  for (std::size_t c = 0; c < claims.size(); ++c) {
    const SuiteClaim& claim = claims[c];
    for (const std::string& avoider : avoiders) {
      for (const std::string& variant : variants) {
        ClaimRow row;
        row.claim = c;
        row.avoider = avoider;
        row.variant = variant;
        std::vector<const CsvRow*> solvable;
        for (const CsvRow& episode : rows) {
          const std::string& family = Cell(episode, "family");
          if (Cell(episode, "avoider") != avoider || Cell(episode, "variant") != variant ||
              std::find(claim.families.begin(), claim.families.end(), family) ==
                  claim.families.end()) {
            continue;
          }
          if (Cell(episode, "reference_status") == "unsolvable") {
            ++row.unsolvable;
            continue;
          }
          solvable.push_back(&episode);
          row.successes += Cell(episode, "outcome") == "success";
        }
        row.solvable = solvable.size();
        if (row.solvable + row.unsolvable == 0) continue;
        for (const ClaimFigure& figure : claim.figures) {
          row.figures.push_back(Measure(figure, solvable));
        }
        table.push_back(std::move(row));
      }
    }
  }
  return table;
}

void WriteClaimsMarkdown(const ClaimsInputs& inputs, std::ostream& out) {
  const std::vector<SuiteClaim>& claims = *inputs.claims;
  const std::vector<ClaimRow> rows = ComputeClaims(claims, *inputs.rows);
  out << "# Claims of suite " << inputs.suite_name << "\n\n"
      << "Each claim is measured per avoider" << (SeveralVariants(rows) ? " and variant" : "")
      << " over the episodes of its scene families in episodes.csv (" << inputs.rows->size()
      << " episodes";
  if (inputs.expected_episodes > 0 && inputs.expected_episodes != inputs.rows->size()) {
    out << " of " << inputs.expected_episodes << ": incomplete";
  }
  out << "), by the figures listed under it; metrics/README.md defines every metric. Episodes "
         "of unsolvable scenes (no reference path) are left out of every figure, and an episode "
         "whose metric is empty (not defined) is left out of that metric's figures; claims.csv "
         "gives the number of episodes each figure is over. Quantiles interpolate linearly "
         "between order statistics; rates and shares carry their 95% Wilson score interval.\n";
  const bool variants = rows.empty() ? false : SeveralVariants(rows);
  for (std::size_t c = 0; c < claims.size(); ++c) {
    std::vector<ClaimRow> own;
    for (const ClaimRow& row : rows) {
      if (row.claim == c) own.push_back(row);
    }
    WriteClaimSection(claims[c], c + 1, own, variants, out);
  }
}

void WriteClaimsCsv(const ClaimsInputs& inputs, std::ostream& out) {
  const std::vector<SuiteClaim>& claims = *inputs.claims;
  out << FormatCsvLine({"claim", "families", "avoider", "variant", "figure", "statistic", "outcome",
                        "metric", "over", "q", "threshold", "n", "value", "ci95_low", "ci95_high"});
  for (const ClaimRow& row : ComputeClaims(claims, *inputs.rows)) {
    const SuiteClaim& claim = claims[row.claim];
    for (std::size_t i = 0; i < claim.figures.size(); ++i) {
      const ClaimFigure& figure = claim.figures[i];
      const ClaimFigureValue& value = row.figures[i];
      out << FormatCsvLine(
          {claim.name, JoinFamilies(claim, ";", ""), row.avoider, row.variant,
           ClaimFigureLabel(figure), std::string(ToString(figure.statistic)), figure.outcome,
           figure.metric,
           figure.statistic == ClaimStatistic::kRate ? "" : std::string(ToString(figure.over)),
           CsvNumber(ClaimQuantile(figure)),
           figure.statistic == ClaimStatistic::kShareAbove ? CsvNumber(figure.threshold) : "",
           std::to_string(value.n), CsvNumber(value.value),
           value.interval ? CsvNumber(value.interval->low) : "",
           value.interval ? CsvNumber(value.interval->high) : ""});
    }
  }
}

void WriteClaimsFiles(const std::string& dir, const ClaimsInputs& inputs) {
  WriteFileAtomically(dir + "/claims.md",
                      [&](std::ostream& out) { WriteClaimsMarkdown(inputs, out); });
  WriteFileAtomically(dir + "/claims.csv", [&](std::ostream& out) { WriteClaimsCsv(inputs, out); });
}

}  // namespace oabench
