#include "experiments/suite_results.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "algorithms/input_error.h"
#include "experiments/atomic_file.h"

namespace oabench {

namespace {

const std::vector<std::string> kTimingColumns = {
    "step_time_us_mean", "step_time_us_p50", "step_time_us_p99", "step_time_us_max", "wall_time_s"};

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

}  // namespace

const std::vector<std::string>& EpisodeColumns() {
  static const std::vector<std::string> columns = {"episode",
                                                   "key",
                                                   "scene",
                                                   "family",
                                                   "scene_name",
                                                   "avoider",
                                                   "avoider_type",
                                                   "parameters",
                                                   "variant",
                                                   "repetition",
                                                   "seed",
                                                   "motion_law",
                                                   "outcome",
                                                   "time_limit_s",
                                                   "reference_status",
                                                   "time_s",
                                                   "steps",
                                                   "path_length_m",
                                                   "mean_speed_mps",
                                                   "min_clearance_m",
                                                   "final_goal_distance_m",
                                                   "reference_length_m",
                                                   "path_length_ratio",
                                                   "oscillation",
                                                   "goal_deviation_max_deg",
                                                   "toward_obstacle_fraction",
                                                   "time_to_goal_s",
                                                   "barn_score",
                                                   "inside_security_distance_fraction",
                                                   "azimuth_reversals",
                                                   "elevation_reversals",
                                                   "direction_change_deg_per_step",
                                                   "direction_change_deg_per_m",
                                                   "high_frequency_turn_fraction",
                                                   "goal_deviation_mean_deg",
                                                   "goal_deviation_beyond_45_fraction",
                                                   "goal_deviation_beyond_90_fraction",
                                                   "progress_after_detour_m",
                                                   "step_time_us_mean",
                                                   "step_time_us_p50",
                                                   "step_time_us_p99",
                                                   "step_time_us_max",
                                                   "wall_time_s",
                                                   "trace_file",
                                                   "error"};
  return columns;
}

bool IsTimingColumn(std::string_view column) {
  return std::find(kTimingColumns.begin(), kTimingColumns.end(), column) != kTimingColumns.end();
}

std::size_t ColumnIndex(std::string_view column) {
  static const std::map<std::string, std::size_t, std::less<>> index = [] {
    std::map<std::string, std::size_t, std::less<>> m;
    for (std::size_t i = 0; i < EpisodeColumns().size(); ++i) m[EpisodeColumns()[i]] = i;
    return m;
  }();
  const auto it = index.find(column);
  if (it == index.end()) throw std::out_of_range("no episode column " + std::string(column));
  return it->second;
}

std::string FormatCsvLine(const CsvRow& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) line += ',';
    std::string cell = cells[i];
    std::replace(cell.begin(), cell.end(), '\n', ' ');
    std::replace(cell.begin(), cell.end(), '\r', ' ');
    if (cell.find_first_of(",\"") == std::string::npos) {
      line += cell;
      continue;
    }
    line += '"';
    for (const char c : cell) {
      if (c == '"') line += '"';
      line += c;
    }
    line += '"';
  }
  line += '\n';
  return line;
}

std::optional<CsvRow> ParseCsvLine(std::string_view line) {
  CsvRow cells(1);
  std::size_t i = 0;
  bool at_start = true;
  while (i < line.size()) {
    const char c = line[i];
    if (at_start && c == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            cells.back() += '"';
            i += 2;
            continue;
          }
          ++i;
          closed = true;
          break;
        }
        cells.back() += line[i++];
      }
      if (!closed) return std::nullopt;
      if (i < line.size() && line[i] != ',') return std::nullopt;
      at_start = false;
      continue;
    }
    if (c == ',') {
      cells.emplace_back();
      at_start = true;
    } else {
      cells.back() += c;
      at_start = false;
    }
    ++i;
  }
  return cells;
}

EpisodesHeader MakeEpisodesHeader(std::string suite, std::string suite_file, std::size_t episodes,
                                  std::string shard) {
  EpisodesHeader header;
  header.suite = std::move(suite);
  header.suite_file = std::move(suite_file);
  header.version = OABENCH_VERSION;
  header.host = HostName();
  header.date = UtcNow();
  header.episodes = episodes;
  header.shard = std::move(shard);
  return header;
}

void WriteEpisodesHeader(const EpisodesHeader& header, std::ostream& out) {
  out << "# oabench episodes\n"
      << "# suite: " << header.suite << "\n"
      << "# suite_file: " << header.suite_file << "\n"
      << "# version: " << header.version << "\n"
      << "# host: " << header.host << "\n"
      << "# date: " << header.date << "\n"
      << "# episodes: " << header.episodes << "\n"
      << "# shard: " << header.shard << "\n"
      << "# suite_digest: " << header.suite_digest << "\n"
      << "# timing_columns: ";
  for (std::size_t i = 0; i < kTimingColumns.size(); ++i) {
    out << (i > 0 ? "," : "") << kTimingColumns[i];
  }
  out << "\n" << FormatCsvLine(EpisodeColumns());
}

EpisodesFile ReadEpisodesFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": expected a readable episodes.csv, got none");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  EpisodesFile file;
  bool header_row_seen = false;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      // No line break: the writer was killed mid-row. The row is incomplete; drop it.
      file.dropped_truncated = true;
      break;
    }
    const std::string_view line(text.data() + start, end - start);
    start = end + 1;
    if (line.empty()) continue;
    if (line[0] == '#') {
      const std::size_t colon = line.find(": ");
      if (colon == std::string_view::npos) continue;
      const std::string key(line.substr(2, colon - 2));
      const std::string value(line.substr(colon + 2));
      if (key == "suite") file.header.suite = value;
      if (key == "suite_file") file.header.suite_file = value;
      if (key == "version") file.header.version = value;
      if (key == "host") file.header.host = value;
      if (key == "date") file.header.date = value;
      if (key == "episodes") file.header.episodes = std::strtoull(value.c_str(), nullptr, 10);
      if (key == "shard") file.header.shard = value;
      if (key == "suite_digest") file.header.suite_digest = value;
      continue;
    }
    std::optional<CsvRow> cells = ParseCsvLine(line);
    if (!header_row_seen) {
      if (!cells || *cells != EpisodeColumns()) {
        throw InputError(path +
                         ": expected the episodes.csv columns of this oabench version, got a "
                         "different header row (use a fresh --out folder)");
      }
      header_row_seen = true;
      continue;
    }
    if (!cells || cells->size() != EpisodeColumns().size()) {
      ++file.dropped_malformed;
      continue;
    }
    file.rows.push_back(std::move(*cells));
  }
  if (!header_row_seen && !file.rows.empty()) {
    throw InputError(path + ": expected a header row, got none");
  }
  return file;
}

std::vector<CsvRow> CanonicalRows(std::vector<CsvRow> rows) {
  const std::size_t episode = ColumnIndex("episode");
  const std::size_t key = ColumnIndex("key");
  std::stable_sort(rows.begin(), rows.end(), [&](const CsvRow& a, const CsvRow& b) {
    return std::strtoull(a[episode].c_str(), nullptr, 10) <
           std::strtoull(b[episode].c_str(), nullptr, 10);
  });
  std::set<std::string> seen;
  std::vector<CsvRow> unique;
  for (CsvRow& row : rows) {
    if (seen.insert(row[key]).second) unique.push_back(std::move(row));
  }
  return unique;
}

void WriteEpisodesFile(const std::string& path, const EpisodesHeader& header,
                       const std::vector<CsvRow>& rows) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    WriteEpisodesHeader(header, out);
    for (const CsvRow& row : rows) out << FormatCsvLine(row);
  });
}

const std::string& Cell(const CsvRow& row, std::string_view column) {
  return row.at(ColumnIndex(column));
}

std::optional<double> CellNumber(const CsvRow& row, std::string_view column) {
  const std::string& text = Cell(row, column);
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') return std::nullopt;
  return value;
}

}  // namespace oabench
