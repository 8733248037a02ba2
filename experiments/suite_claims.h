#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace YAML {
class Node;
}

namespace oabench {

class YamlReader;

// A claim of a suite (its `claims:` list, experiments/suites/README.md): a property an avoider is
// said to have, measured by figures over the episodes of some scene families. `oabench run` and
// `merge` write DIR/claims.md and claims.csv from episodes.csv (experiments/claims_table.h).

enum class ClaimStatistic {
  kRate,       // share of the solvable episodes that end in `outcome`, with its Wilson interval
  kMean,       // of `metric` over the chosen episodes
  kMedian,     // the 0.5-quantile
  kQuantile,   // the `quantile`-quantile of `metric` (summary.h's Quantile: linear interpolation)
  kShareAbove  // share of the chosen episodes whose `metric` exceeds `threshold`, with its interval
};

// Which episodes of the families a metric figure is over. Unsolvable scenes are always left out.
enum class ClaimEpisodes {
  kSolvable,   // every solvable episode, failures included
  kSuccesses,  // the successful ones only
};

struct ClaimFigure {
  ClaimStatistic statistic = ClaimStatistic::kRate;
  std::string outcome;                            // kRate: success, collision, timeout or error
  std::string metric;                             // the others: a metric column of episodes.csv
  double quantile = 0.5;                          // kQuantile's q, in [0, 1] (kMedian: always 0.5)
  double threshold = 0.0;                         // kShareAbove, in the metric's unit
  ClaimEpisodes over = ClaimEpisodes::kSolvable;  // not for kRate
  std::string label;  // the column's name; "" -> made from the rest (ClaimFigureLabel)
};

struct SuiteClaim {
  std::string name;                   // a plain id, unique in the suite
  std::string statement;              // the property, in a sentence
  std::string source;                 // where it is claimed ("" when not given)
  std::string note;                   // why these figures measure it ("" when not given)
  std::vector<std::string> families;  // scene families of the suite, at least one
  std::vector<ClaimFigure> figures;   // at least one
};

std::string_view ToString(ClaimStatistic statistic);
std::string_view ToString(ClaimEpisodes over);

// Reads a suite's `claims:` list (`key` names it in messages). Every family must be one of
// `families`, the suite's. Errors are InputErrors "file:line:column: key: expected ..., got ...".
std::vector<SuiteClaim> ParseSuiteClaims(const YamlReader& reader, const YAML::Node& node,
                                         const std::string& key,
                                         const std::vector<std::string>& families);

// The metric columns of episodes.csv a figure may use: every number from `time_s` on.
std::vector<std::string> ClaimMetricColumns();

// The quantile a figure takes: q for kQuantile, 0.5 for kMedian, none for the others.
std::optional<double> ClaimQuantile(const ClaimFigure& figure);

// The figure's column name: its label, else e.g. "success", "median oscillation",
// "p90 oscillation", "oscillation > 1", "mean toward_obstacle_fraction (successes)".
std::string ClaimFigureLabel(const ClaimFigure& figure);
// What the figure is, in a sentence, for the claims table's preamble.
std::string ClaimFigureDefinition(const ClaimFigure& figure);

}  // namespace oabench
