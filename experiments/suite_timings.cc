#include "experiments/suite_timings.h"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "experiments/atomic_file.h"

namespace oabench {

namespace {

std::string HostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0) return "unknown";
  return name;
}

std::string UtcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::size_t TimingColumnIndex(std::string_view column) {
  const std::vector<std::string>& columns = TimingColumns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == column) return i;
  }
  throw std::out_of_range("no timing column " + std::string(column));
}

}  // namespace

std::string TimingsFolder(const std::string& result_dir) { return result_dir + "/timings"; }

const std::vector<std::string>& TimingColumns() {
  static const std::vector<std::string> columns = {"episode",
                                                   "key",
                                                   "host",
                                                   "finished_utc",
                                                   "step_time_us_mean",
                                                   "step_time_us_p50",
                                                   "step_time_us_p99",
                                                   "step_time_us_max",
                                                   "wall_time_s"};
  return columns;
}

std::optional<double> TimingNumber(const CsvRow& row, std::string_view column) {
  return ParseNumberCell(row.at(TimingColumnIndex(column)));
}

CsvRow NewTimingRow(const std::string& episode, const std::string& key) {
  CsvRow row(TimingColumns().size());
  row[TimingColumnIndex("episode")] = episode;
  row[TimingColumnIndex("key")] = key;
  return row;
}

void SetTiming(CsvRow* row, std::string_view column, const std::optional<double>& value) {
  row->at(TimingColumnIndex(column)) = NumberCell(value);
}

void FinishTimingRow(CsvRow* row, double wall_time_s) {
  static const std::string host = HostName();
  row->at(TimingColumnIndex("host")) = host;
  row->at(TimingColumnIndex("finished_utc")) = UtcNow();
  SetTiming(row, "wall_time_s", wall_time_s);
}

void WriteTimingsFile(const std::string& path, const std::vector<CsvRow>& rows) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "# oabench timings: wall clock, different on every run and machine; not results\n"
        << FormatCsvLine(TimingColumns());
    for (const CsvRow& row : rows) out << FormatCsvLine(row);
  });
}

std::vector<CsvRow> ReadTimingRows(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return {};
  return ReadCsvTable(path, TimingColumns()).rows;
}

std::vector<CsvRow> TimingsOfEpisodes(std::vector<CsvRow> timings,
                                      const std::vector<CsvRow>& episodes) {
  std::set<std::pair<std::string, std::string>> wanted;
  for (const CsvRow& row : episodes) wanted.emplace(Cell(row, "episode"), Cell(row, "key"));
  std::vector<CsvRow> kept;
  for (CsvRow& row : timings) {
    if (wanted.count({row[0], row[1]}) != 0) kept.push_back(std::move(row));
  }
  return CanonicalRows(std::move(kept));
}

}  // namespace oabench
