#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/suite_results.h"

namespace oabench {

// A result set's wall-clock measurements, kept apart from its results in DIR/timings/: they
// differ between runs and machines, so a re-run that changes no result writes every other file
// again byte for byte, and .gitignore keeps the folder out of the repository.
//   timings/episodes.csv     a row per episode: the host and UTC time it finished on, the
//                            avoider's compute time per step (mean, p50, p99, max, us) and the
//                            episode's wall time
//   timings/traces/NAME.csv  time_s, compute_time_us per step of the kept trace traces/NAME.csv
//   timings/summary.csv      per summary row, medians over episodes of the step time mean and p99
//                            (experiments/summary.h)
std::string TimingsFolder(const std::string& result_dir);

// The columns of timings/episodes.csv (`episode, key`, as every results table starts).
const std::vector<std::string>& TimingColumns();
// A cell of a timings row as a number; empty for "" or text.
std::optional<double> TimingNumber(const CsvRow& row, std::string_view column);

// A row with the episode's identity, every other cell empty.
CsvRow NewTimingRow(const std::string& episode, const std::string& key);
void SetTiming(CsvRow* row, std::string_view column, const std::optional<double>& value);
// Sets the host, the time (now) and the episode's wall time.
void FinishTimingRow(CsvRow* row, double wall_time_s);

// Writes the file whole (atomically): a '#' line saying what it is, the header row, the rows.
void WriteTimingsFile(const std::string& path, const std::vector<CsvRow>& rows);
// The rows of a timings file, the last one dropped when truncated; none when there is no file.
std::vector<CsvRow> ReadTimingRows(const std::string& path);
// The rows of `timings` that belong to episodes of `episodes`, in the canonical order.
std::vector<CsvRow> TimingsOfEpisodes(std::vector<CsvRow> timings,
                                      const std::vector<CsvRow>& episodes);

}  // namespace oabench
