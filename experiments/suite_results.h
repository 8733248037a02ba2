#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace oabench {

// DIR/episodes.csv: '#' comment lines (what ran), one header row, then one row per episode,
// each written whole and flushed as soon as its episode ends. Only what an episode's definition
// decides goes here, so that a re-run writes the same bytes; wall-clock times go to
// DIR/timings/ (experiments/suite_timings.h).

// Every column, in order: the episode's identity (index, key, scene, avoider, parameters,
// variant, repetition, seed), its outcome, every metric of metrics/README.md but the compute
// times, the trace file and the error message. Every results table starts with `episode, key`.
const std::vector<std::string>& EpisodeColumns();
// Index of `column` in EpisodeColumns(); throws std::out_of_range for an unknown one.
std::size_t ColumnIndex(std::string_view column);

using CsvRow = std::vector<std::string>;

// One CSV line with its '\n'. Cells holding ',' or '"' are quoted; line breaks become spaces
// (a row is always one line, so a truncated row is always a truncated last line).
std::string FormatCsvLine(const CsvRow& cells);
// Splits one line (without its '\n'); empty when the quoting is broken.
std::optional<CsvRow> ParseCsvLine(std::string_view line);

struct EpisodesHeader {
  std::string suite;
  std::string suite_file;
  std::string version;
  std::size_t episodes = 0;  // in the whole (unsharded) suite
  std::string shard;         // "I/N", "all", or "merged"
  // SuiteDigest() of the suite that ran; "" in files written before it was recorded.
  std::string suite_digest;
};
// The comment lines and the header row.
void WriteEpisodesHeader(const EpisodesHeader& header, std::ostream& out);
EpisodesHeader MakeEpisodesHeader(std::string suite, std::string suite_file, std::size_t episodes,
                                  std::string shard);

// A results table as written here: "# key: value" lines, one header row, then the rows.
struct CsvTable {
  std::map<std::string, std::string> notes;  // the "# key: value" lines
  std::vector<CsvRow> rows;                  // complete rows, in file order
  bool dropped_truncated = false;  // the last line had no '\n' (killed mid-write) and was dropped
  std::size_t dropped_malformed = 0;
};
// Throws InputError (naming the file) when it cannot be read or its header row is not `columns`
// (a file from another version of the columns).
CsvTable ReadCsvTable(const std::string& path, const std::vector<std::string>& columns);

struct EpisodesFile {
  EpisodesHeader header;
  std::vector<CsvRow> rows;        // complete rows, in file order
  bool dropped_truncated = false;  // the last line had no '\n' (killed mid-write) and was dropped
  std::size_t dropped_malformed = 0;
};
// Reads an episodes.csv. Throws InputError (naming the file) when it cannot be read or its
// header row is not EpisodeColumns() (a file from another version of the columns).
EpisodesFile ReadEpisodesFile(const std::string& path);

// Rows of a results table sorted by their `episode` index (the canonical order), one per key: a
// key seen twice keeps its first row.
std::vector<CsvRow> CanonicalRows(std::vector<CsvRow> rows);

// Writes header + rows whole (atomically).
void WriteEpisodesFile(const std::string& path, const EpisodesHeader& header,
                       const std::vector<CsvRow>& rows);

// A number as a cell: 9 significant digits, "nan", "inf" or "-inf"; "" for an empty one.
std::string NumberCell(double value);
std::string NumberCell(const std::optional<double>& value);
// A cell as a number; empty for "" or text.
std::optional<double> ParseNumberCell(const std::string& text);
std::optional<double> CellNumber(const CsvRow& row, std::string_view column);
const std::string& Cell(const CsvRow& row, std::string_view column);
// The distinct values of a column in order of first appearance (in canonical rows, the order
// the suite names its scenes, avoiders and variants).
std::vector<std::string> DistinctCells(const std::vector<CsvRow>& rows, std::string_view column);

}  // namespace oabench
