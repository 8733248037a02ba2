#pragma once

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/suite.h"
#include "experiments/suite_results.h"

namespace oabench {

// A binomial proportion's 95% Wilson score interval (z = 1.959964). n = 0 gives [0, 1].
struct Interval {
  double low = 0.0;
  double high = 1.0;
};
Interval WilsonInterval(std::size_t successes, std::size_t trials, double z = 1.959963984540054);

// The q-quantile (0..1) by linear interpolation between order statistics (the "type 7" rule of
// R and numpy); empty for no values.
std::optional<double> Quantile(std::vector<double> values, double q);

// The summary of one (scene family, avoider id, variant) group. Rates are over the
// solvable episodes: an episode whose scene has no reference path is counted apart.
struct GroupSummary {
  std::string family;
  std::string avoider;
  std::string variant;
  std::size_t episodes = 0;
  std::size_t unsolvable = 0;
  std::size_t solvable = 0;
  std::size_t successes = 0;
  std::size_t collisions = 0;
  std::size_t timeouts = 0;
  std::size_t errors = 0;
  Interval success_interval;
  std::optional<double> ratio_median, ratio_q1, ratio_q3;      // path-length ratio, successes
  std::optional<double> time_to_goal_median_s;                 // successes
  std::optional<double> mean_speed_median_mps;                 // successes
  std::optional<double> oscillation_median, oscillation_mean;  // reversals per metre
  std::optional<double> goal_deviation_max_median_deg;
  std::optional<double> toward_obstacle_mean;
  // From the episodes' rows in timings/episodes.csv (experiments/suite_timings.h), when given.
  std::size_t timed = 0;  // solvable episodes with a timings row
  std::optional<double> step_time_mean_median_us, step_time_p99_median_us;
};

std::vector<GroupSummary> SummarizeEpisodes(const std::vector<CsvRow>& rows,
                                            const std::vector<CsvRow>& timings = {});

// The three outputs. `suite` (may be null) adds the published figures of its scenes beside
// ours; `expected_episodes` (0: unknown) notes a result set that is not complete.
struct SummaryInputs {
  const std::vector<CsvRow>* rows = nullptr;
  const Suite* suite = nullptr;
  std::string suite_name;
  std::size_t expected_episodes = 0;
};
void WriteSummaryMarkdown(const SummaryInputs& inputs, std::ostream& out);
void WriteSummaryCsv(const SummaryInputs& inputs, std::ostream& out);
void WriteSummaryTex(const SummaryInputs& inputs, std::ostream& out);

// What `oabench run` and `merge` print at the end: the headline columns (success with its
// interval, collisions, time to goal, path ratio, oscillation) and the published figures, in
// lines of at most kTerminalWidth characters (names are cut to fit); `full_table` names the
// summary.md that has every column.
inline constexpr std::size_t kTerminalWidth = 120;
void WriteSummaryTerminal(const SummaryInputs& inputs, const std::string& full_table,
                          std::ostream& out);

// timings/summary.csv: per group, the medians over its solvable episodes of their step compute
// time's mean and p99, from `timings` (rows of timings/episodes.csv).
void WriteTimingSummaryCsv(const std::vector<CsvRow>& rows, const std::vector<CsvRow>& timings,
                           std::ostream& out);

// Writes DIR/summary.md, summary.csv and summary.tex (each whole or not at all).
void WriteSummaryFiles(const std::string& dir, const SummaryInputs& inputs);

}  // namespace oabench
