#include "experiments/suite_results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "algorithms/input_error.h"
#include "experiments/atomic_file.h"

namespace oabench {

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
                                                   "d_obs",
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
                                                   "trace_file",
                                                   "error"};
  return columns;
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
  header.episodes = episodes;
  header.shard = std::move(shard);
  return header;
}

void WriteEpisodesHeader(const EpisodesHeader& header, std::ostream& out) {
  out << "# oabench episodes\n"
      << "# suite: " << header.suite << "\n"
      << "# suite_file: " << header.suite_file << "\n"
      << "# version: " << header.version << "\n"
      << "# episodes: " << header.episodes << "\n"
      << "# shard: " << header.shard << "\n"
      << "# suite_digest: " << header.suite_digest << "\n"
      << FormatCsvLine(EpisodeColumns());
}

CsvTable ReadCsvTable(const std::string& path, const std::vector<std::string>& columns) {
  const std::string name = std::filesystem::path(path).filename().string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": expected a readable " + name + ", got none");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  CsvTable table;
  bool header_row_seen = false;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      // No line break: the writer was killed mid-row. The row is incomplete; drop it.
      table.dropped_truncated = true;
      break;
    }
    const std::string_view line(text.data() + start, end - start);
    start = end + 1;
    if (line.empty()) continue;
    if (line[0] == '#') {
      const std::size_t colon = line.find(": ");
      if (colon == std::string_view::npos) continue;
      table.notes[std::string(line.substr(2, colon - 2))] = std::string(line.substr(colon + 2));
      continue;
    }
    std::optional<CsvRow> cells = ParseCsvLine(line);
    if (!header_row_seen) {
      if (!cells || *cells != columns) {
        throw InputError(path + ": expected the " + name +
                         " columns of this oabench version, got a different header row (use a "
                         "fresh --out folder)");
      }
      header_row_seen = true;
      continue;
    }
    if (!cells || cells->size() != columns.size()) {
      ++table.dropped_malformed;
      continue;
    }
    table.rows.push_back(std::move(*cells));
  }
  if (!header_row_seen && !table.rows.empty()) {
    throw InputError(path + ": expected a header row, got none");
  }
  return table;
}

EpisodesFile ReadEpisodesFile(const std::string& path) {
  CsvTable table = ReadCsvTable(path, EpisodeColumns());
  EpisodesFile file;
  const auto note = [&](const char* key) {
    const auto it = table.notes.find(key);
    return it == table.notes.end() ? std::string() : it->second;
  };
  file.header.suite = note("suite");
  file.header.suite_file = note("suite_file");
  file.header.version = note("version");
  file.header.episodes = std::strtoull(note("episodes").c_str(), nullptr, 10);
  file.header.shard = note("shard");
  file.header.suite_digest = note("suite_digest");
  file.rows = std::move(table.rows);
  file.dropped_truncated = table.dropped_truncated;
  file.dropped_malformed = table.dropped_malformed;
  return file;
}

std::vector<CsvRow> CanonicalRows(std::vector<CsvRow> rows) {
  const std::size_t episode = 0;  // every results table starts with `episode, key`
  const std::size_t key = 1;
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

std::vector<std::string> DistinctCells(const std::vector<CsvRow>& rows, std::string_view column) {
  std::vector<std::string> values;
  std::set<std::string> seen;
  for (const CsvRow& row : rows) {
    if (seen.insert(Cell(row, column)).second) values.push_back(Cell(row, column));
  }
  return values;
}

std::string NumberCell(double value) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}

std::string NumberCell(const std::optional<double>& value) {
  return value ? NumberCell(*value) : std::string();
}

std::optional<double> CellNumber(const CsvRow& row, std::string_view column) {
  return ParseNumberCell(Cell(row, column));
}

std::optional<double> ParseNumberCell(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') return std::nullopt;
  return value;
}

}  // namespace oabench
