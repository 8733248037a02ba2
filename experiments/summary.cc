#include "experiments/summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <tuple>

#include "experiments/atomic_file.h"
#include "experiments/suite_timings.h"

namespace oabench {

namespace {

std::optional<double> Mean(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

std::string Fixed(const std::optional<double>& value, int digits) {
  if (!value) return "-";
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, *value);
  return text;
}
// A summary.csv number: 6 significant digits, "" for none.
std::string CsvNumber(const std::optional<double>& v) {
  if (!v) return std::string();
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", *v);
  return text;
}
std::string Percent(double share) {
  char text[16];
  std::snprintf(text, sizeof(text), "%.0f%%", 100.0 * share);
  return text;
}
std::string Rate(std::size_t count, std::size_t of) {
  return of == 0 ? "-" : Percent(static_cast<double>(count) / static_cast<double>(of));
}
std::string Ratio(const GroupSummary& g) {
  if (!g.ratio_median) return "-";
  return Fixed(g.ratio_median, 2) + " [" + Fixed(g.ratio_q1, 2) + ", " + Fixed(g.ratio_q3, 2) + "]";
}
std::string Success(const GroupSummary& g) {
  if (g.solvable == 0) return "-";
  return Rate(g.successes, g.solvable) + " [" + Percent(g.success_interval.low) + ", " +
         Percent(g.success_interval.high) + "]";
}

bool ShowVariant(const std::vector<GroupSummary>& groups) {
  for (const GroupSummary& g : groups) {
    if (g.variant != groups.front().variant) return true;
  }
  return false;
}

// Per scene with published figures, per avoider and variant: their mean over repetitions.
struct PublishedLine {
  std::string scene;
  std::string source;
  std::optional<double> time_s, speed_mps;
  std::string avoider, variant;
  std::optional<double> our_time_s, our_speed_mps;
  std::string outcomes;
};
std::vector<PublishedLine> PublishedLines(const SummaryInputs& inputs) {
  std::vector<PublishedLine> lines;
  if (inputs.suite == nullptr) return lines;
  for (const SuiteScene& scene : inputs.suite->scenes) {
    if (!scene.published_time_s && !scene.published_mean_speed_mps) continue;
    std::map<std::pair<std::string, std::string>, std::vector<const CsvRow*>> groups;
    std::vector<std::pair<std::string, std::string>> order;
    for (const CsvRow& row : *inputs.rows) {
      if (Cell(row, "scene") != scene.id) continue;
      const std::pair key{Cell(row, "avoider"), Cell(row, "variant")};
      if (groups.find(key) == groups.end()) order.push_back(key);
      groups[key].push_back(&row);
    }
    for (const auto& key : order) {
      PublishedLine line{scene.id,
                         scene.published_source,
                         scene.published_time_s,
                         scene.published_mean_speed_mps,
                         key.first,
                         key.second,
                         {},
                         {},
                         {}};
      std::vector<double> times, speeds;
      std::map<std::string, int> outcomes;
      for (const CsvRow* row : groups[key]) {
        if (auto t = CellNumber(*row, "time_s")) times.push_back(*t);
        if (auto v = CellNumber(*row, "mean_speed_mps")) speeds.push_back(*v);
        ++outcomes[Cell(*row, "outcome")];
      }
      line.our_time_s = Mean(times);
      line.our_speed_mps = Mean(speeds);
      for (const auto& [outcome, count] : outcomes) {
        line.outcomes += (line.outcomes.empty() ? "" : " ") + outcome +
                         (count > 1 ? " x" + std::to_string(count) : "");
      }
      lines.push_back(std::move(line));
    }
  }
  return lines;
}

// Unsolvable scenes: no reference path, so neither success nor failure says much.
struct UnsolvableScene {
  std::string scene;
  int episodes = 0;
  int successes = 0;
};
std::vector<UnsolvableScene> UnsolvableScenes(const std::vector<CsvRow>& rows) {
  std::vector<UnsolvableScene> scenes;
  std::map<std::string, std::size_t> index;
  for (const CsvRow& row : rows) {
    if (Cell(row, "reference_status") != "unsolvable") continue;
    const std::string& scene = Cell(row, "scene");
    const auto [it, added] = index.emplace(scene, scenes.size());
    if (added) scenes.push_back({scene});
    ++scenes[it->second].episodes;
    scenes[it->second].successes += Cell(row, "outcome") == "success";
  }
  return scenes;
}

// `text` cut to `width` characters, the last one '~' when it was longer.
std::string Fit(const std::string& text, std::size_t width) {
  if (text.size() <= width) return text;
  return text.substr(0, width - 1) + "~";
}

// Rows of cells as lines, each column padded to its widest cell and aligned as `align` says
// ('l' left, 'r' right, one letter per column), columns two spaces apart, after `indent`.
std::vector<std::string> Columns(const std::vector<std::vector<std::string>>& table,
                                 const std::string& align, const std::string& indent) {
  std::vector<std::size_t> widths(align.size(), 0);
  for (const std::vector<std::string>& row : table) {
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  }
  std::vector<std::string> lines;
  for (const std::vector<std::string>& row : table) {
    std::string line = indent;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::string pad(widths[c] - row[c].size(), ' ');
      line += (c > 0 ? "  " : "") + (align[c] == 'l' ? row[c] + pad : pad + row[c]);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

std::string TexEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '_' || c == '%' || c == '&' || c == '#' || c == '$') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

Interval WilsonInterval(std::size_t successes, std::size_t trials, double z) {
  if (trials == 0) return {0.0, 1.0};
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denominator;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::optional<double> Quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(values.size() - 1, below + 1);
  const double fraction = position - static_cast<double>(below);
  return values[below] + fraction * (values[above] - values[below]);
}

std::vector<GroupSummary> SummarizeEpisodes(const std::vector<CsvRow>& rows,
                                            const std::vector<CsvRow>& timings) {
  using Key = std::tuple<std::string, std::string, std::string>;
  std::map<Key, std::vector<const CsvRow*>> groups;
  for (const CsvRow& row : rows) {
    groups[{Cell(row, "family"), Cell(row, "avoider"), Cell(row, "variant")}].push_back(&row);
  }
  std::map<std::string, const CsvRow*> timing_of_key;
  for (const CsvRow& row : timings) timing_of_key.emplace(row[1], &row);  // `episode, key, ...`
  std::vector<GroupSummary> summaries;
  for (const std::string& family : DistinctCells(rows, "family")) {
    for (const std::string& avoider : DistinctCells(rows, "avoider")) {
      for (const std::string& variant : DistinctCells(rows, "variant")) {
        const auto it = groups.find({family, avoider, variant});
        if (it == groups.end()) continue;
        GroupSummary g;
        g.family = family;
        g.avoider = avoider;
        g.variant = variant;
        std::vector<double> ratios, times, speeds, oscillation, deviation, toward, step_mean,
            step_p99;
        for (const CsvRow* row : it->second) {
          ++g.episodes;
          if (Cell(*row, "reference_status") == "unsolvable") {
            ++g.unsolvable;
            continue;
          }
          ++g.solvable;
          const std::string& outcome = Cell(*row, "outcome");
          g.successes += outcome == "success";
          g.collisions += outcome == "collision";
          g.timeouts += outcome == "timeout";
          g.errors += outcome == "error";
          const auto add = [&](std::vector<double>& to, std::string_view column) {
            if (auto value = CellNumber(*row, column)) to.push_back(*value);
          };
          if (outcome == "success") {
            add(ratios, "path_length_ratio");
            add(times, "time_to_goal_s");
            add(speeds, "mean_speed_mps");
          }
          add(oscillation, "oscillation");
          add(deviation, "goal_deviation_max_deg");
          add(toward, "toward_obstacle_fraction");
          const auto timing = timing_of_key.find(Cell(*row, "key"));
          if (timing != timing_of_key.end()) {
            ++g.timed;
            if (auto v = TimingNumber(*timing->second, "step_time_us_mean"))
              step_mean.push_back(*v);
            if (auto v = TimingNumber(*timing->second, "step_time_us_p99")) step_p99.push_back(*v);
          }
        }
        g.success_interval = WilsonInterval(g.successes, g.solvable);
        g.ratio_median = Quantile(ratios, 0.5);
        g.ratio_q1 = Quantile(ratios, 0.25);
        g.ratio_q3 = Quantile(ratios, 0.75);
        g.time_to_goal_median_s = Quantile(times, 0.5);
        g.mean_speed_median_mps = Quantile(speeds, 0.5);
        g.oscillation_median = Quantile(oscillation, 0.5);
        g.oscillation_mean = Mean(oscillation);
        g.goal_deviation_max_median_deg = Quantile(deviation, 0.5);
        g.toward_obstacle_mean = Mean(toward);
        g.step_time_mean_median_us = Quantile(step_mean, 0.5);
        g.step_time_p99_median_us = Quantile(step_p99, 0.5);
        summaries.push_back(std::move(g));
      }
    }
  }
  return summaries;
}

void WriteSummaryMarkdown(const SummaryInputs& inputs, std::ostream& out) {
  const std::vector<CsvRow>& rows = *inputs.rows;
  const std::vector<GroupSummary> groups = SummarizeEpisodes(rows);
  out << "# Suite " << inputs.suite_name << "\n\n" << rows.size() << " episodes";
  if (inputs.expected_episodes > 0 && inputs.expected_episodes != rows.size()) {
    out << " of " << inputs.expected_episodes
        << " (incomplete: a shard, an interrupted run, or a merge of some of the shards; "
           "`oabench merge` every shard, or complete an interrupted run or shard in its own "
           "folder with `oabench run --resume`)";
  }
  out << ". Rates over the solvable episodes (scenes with a reference path); success with its "
         "95% Wilson interval. Over the successes: path-length ratio (median [IQR]), time to goal "
         "and speed (medians of the episodes' time and mean speed). Over every solvable episode, "
         "failures included: oscillation, heading reversals per metre (median, mean; a robot "
         "that stalls has many per metre), max goal deviation (median over episodes of the "
         "largest angle between the chosen and the goal direction), toward obstacle (mean over "
         "episodes of the share of steps that head into an obstacle). The avoider's compute "
         "time per step, a wall-clock measurement, is in timings/summary.csv.\n\n";
  const bool variant = groups.empty() ? false : ShowVariant(groups);
  out << "| family | avoider |" << (variant ? " variant |" : "")
      << " episodes | success [95% CI] | collision | timeout | error | path ratio [IQR] | "
         "time to goal s | speed m/s | oscillation /m (median, mean) | max goal dev deg | "
         "toward obstacle |\n|---|---|"
      << (variant ? "---|" : "") << "---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const GroupSummary& g : groups) {
    out << "| " << g.family << " | " << g.avoider << " |" << (variant ? " " + g.variant + " |" : "")
        << " " << g.solvable
        << (g.unsolvable > 0 ? " (+" + std::to_string(g.unsolvable) + " unsolvable)" : "") << " | "
        << Success(g) << " | " << Rate(g.collisions, g.solvable) << " | "
        << Rate(g.timeouts, g.solvable) << " | " << Rate(g.errors, g.solvable) << " | " << Ratio(g)
        << " | " << Fixed(g.time_to_goal_median_s, 1) << " | " << Fixed(g.mean_speed_median_mps, 3)
        << " | " << Fixed(g.oscillation_median, 2) << ", " << Fixed(g.oscillation_mean, 2) << " | "
        << Fixed(g.goal_deviation_max_median_deg, 0) << " | "
        << (g.toward_obstacle_mean ? Percent(*g.toward_obstacle_mean) : "-") << " |\n";
  }

  const std::vector<UnsolvableScene> unsolvable = UnsolvableScenes(rows);
  out << "\n## Unsolvable scenes (no reference path; kept out of the rates)\n\n";
  if (unsolvable.empty()) {
    out << "None.\n";
  } else {
    out << "| scene | episodes | successes |\n|---|---|---|\n";
    for (const UnsolvableScene& scene : unsolvable) {
      out << "| " << scene.scene << " | " << scene.episodes << " | " << scene.successes << " |\n";
    }
  }

  const std::vector<PublishedLine> published = PublishedLines(inputs);
  if (!published.empty()) {
    out << "\n## Published figures beside ours\n\n"
           "Time and mean speed (mean over repetitions) of each episode of the scenes with "
           "published figures.\n\n| scene | source | avoider |"
        << (variant ? " variant |" : "")
        << " published time s | our time s | published speed m/s | our speed m/s | outcome |\n"
           "|---|---|---|"
        << (variant ? "---|" : "") << "---|---|---|---|---|\n";
    for (const PublishedLine& line : published) {
      out << "| " << line.scene << " | " << line.source << " | " << line.avoider << " |"
          << (variant ? " " + line.variant + " |" : "") << " " << Fixed(line.time_s, 0) << " | "
          << Fixed(line.our_time_s, 1) << " | " << Fixed(line.speed_mps, 3) << " | "
          << Fixed(line.our_speed_mps, 3) << " | " << line.outcomes << " |\n";
    }
  }
}

void WriteSummaryTerminal(const SummaryInputs& inputs, const std::string& full_table,
                          std::ostream& out) {
  constexpr std::size_t kName = 20;  // avoider ids and variant names are cut to this
  const std::vector<CsvRow>& rows = *inputs.rows;
  const std::vector<GroupSummary> groups = SummarizeEpisodes(rows);
  const bool variant = groups.empty() ? false : ShowVariant(groups);
  out << Fit("Suite " + inputs.suite_name + ": " + std::to_string(rows.size()) +
                 " episodes; every column in " + full_table,
             kTerminalWidth)
      << "\n";
  if (inputs.expected_episodes > 0 && inputs.expected_episodes != rows.size()) {
    out << "Incomplete: " << rows.size() << " of " << inputs.expected_episodes
        << " episodes (`oabench merge` every shard, or finish a run with `oabench run --resume`)\n";
  }
  out << "n: solvable episodes. success: rate [95% Wilson interval]. Over the successes, medians:"
         " time to goal s,\npath ratio [IQR]. oscillation: heading reversals per metre, "
         "median.\n\n";
  std::vector<std::vector<std::string>> table = {{"avoider", "variant", "n", "success [95% CI]",
                                                  "collision", "time s", "path ratio [IQR]",
                                                  "oscillation /m"}};
  for (const GroupSummary& g : groups) {
    table.push_back({Fit(g.avoider, kName), Fit(g.variant, kName), std::to_string(g.solvable),
                     Success(g), Rate(g.collisions, g.solvable), Fixed(g.time_to_goal_median_s, 1),
                     Ratio(g), Fixed(g.oscillation_median, 2)});
  }
  if (!variant) {
    for (std::vector<std::string>& row : table) row.erase(row.begin() + 1);
  }
  const std::vector<std::string> lines = Columns(table, variant ? "llrrrrrr" : "lrrrrrr", "  ");
  out << lines[0] << "\n";
  for (std::size_t i = 0; i < groups.size(); ++i) {
    if (i == 0 || groups[i].family != groups[i - 1].family) {
      out << Fit(groups[i].family, kTerminalWidth) << "\n";
    }
    out << lines[i + 1] << "\n";
  }

  const std::vector<UnsolvableScene> unsolvable = UnsolvableScenes(rows);
  if (!unsolvable.empty()) {
    out << "\nUnsolvable scenes (no reference path; kept out of the rates):\n";
    std::vector<std::vector<std::string>> scenes = {{"scene", "episodes", "successes"}};
    for (const UnsolvableScene& scene : unsolvable) {
      scenes.push_back(
          {Fit(scene.scene, 80), std::to_string(scene.episodes), std::to_string(scene.successes)});
    }
    for (const std::string& line : Columns(scenes, "lrr", "  ")) out << line << "\n";
  }

  const std::vector<PublishedLine> published = PublishedLines(inputs);
  if (published.empty()) return;
  out << "\nPublished figures beside ours (ours: the mean over repetitions):\n";
  std::vector<std::vector<std::string>> ours;
  for (const PublishedLine& line : published) {
    ours.push_back({Fit(line.avoider, kName), Fit(line.variant, kName),
                    Fixed(line.our_time_s, 1) + " s", Fixed(line.our_speed_mps, 3) + " m/s",
                    Fit(line.outcomes, 40)});
    if (!variant) ours.back().erase(ours.back().begin() + 1);
  }
  const std::vector<std::string> our_lines = Columns(ours, variant ? "llrrl" : "lrrl", "  ");
  for (std::size_t i = 0; i < published.size(); ++i) {
    const PublishedLine& line = published[i];
    if (i == 0 || line.scene != published[i - 1].scene) {
      out << Fit(line.scene + " (" + line.source + "): " + Fixed(line.time_s, 0) + " s, " +
                     Fixed(line.speed_mps, 3) + " m/s",
                 kTerminalWidth)
          << "\n";
    }
    out << our_lines[i] << "\n";
  }
}

void WriteSummaryCsv(const SummaryInputs& inputs, std::ostream& out) {
  out << FormatCsvLine({"family",
                        "avoider",
                        "variant",
                        "episodes",
                        "unsolvable",
                        "solvable",
                        "successes",
                        "success_rate",
                        "success_ci95_low",
                        "success_ci95_high",
                        "collision_rate",
                        "timeout_rate",
                        "error_rate",
                        "path_length_ratio_median",
                        "path_length_ratio_q1",
                        "path_length_ratio_q3",
                        "time_to_goal_s_median",
                        "mean_speed_mps_median",
                        "oscillation_median",
                        "oscillation_mean",
                        "goal_deviation_max_deg_median",
                        "toward_obstacle_fraction_mean"});
  const auto rate = [&](std::size_t count, std::size_t of) {
    return of == 0 ? std::string()
                   : CsvNumber(static_cast<double>(count) / static_cast<double>(of));
  };
  for (const GroupSummary& g : SummarizeEpisodes(*inputs.rows)) {
    out << FormatCsvLine({g.family,
                          g.avoider,
                          g.variant,
                          std::to_string(g.episodes),
                          std::to_string(g.unsolvable),
                          std::to_string(g.solvable),
                          std::to_string(g.successes),
                          rate(g.successes, g.solvable),
                          g.solvable ? CsvNumber(g.success_interval.low) : "",
                          g.solvable ? CsvNumber(g.success_interval.high) : "",
                          rate(g.collisions, g.solvable),
                          rate(g.timeouts, g.solvable),
                          rate(g.errors, g.solvable),
                          CsvNumber(g.ratio_median),
                          CsvNumber(g.ratio_q1),
                          CsvNumber(g.ratio_q3),
                          CsvNumber(g.time_to_goal_median_s),
                          CsvNumber(g.mean_speed_median_mps),
                          CsvNumber(g.oscillation_median),
                          CsvNumber(g.oscillation_mean),
                          CsvNumber(g.goal_deviation_max_median_deg),
                          CsvNumber(g.toward_obstacle_mean)});
  }
}

void WriteTimingSummaryCsv(const std::vector<CsvRow>& rows, const std::vector<CsvRow>& timings,
                           std::ostream& out) {
  out << FormatCsvLine({"family", "avoider", "variant", "timed_episodes",
                        "step_time_us_mean_median", "step_time_us_p99_median"});
  for (const GroupSummary& g : SummarizeEpisodes(rows, timings)) {
    out << FormatCsvLine({g.family, g.avoider, g.variant, std::to_string(g.timed),
                          CsvNumber(g.step_time_mean_median_us),
                          CsvNumber(g.step_time_p99_median_us)});
  }
}

void WriteSummaryTex(const SummaryInputs& inputs, std::ostream& out) {
  const std::vector<GroupSummary> groups = SummarizeEpisodes(*inputs.rows);
  out << "% oabench suite " << inputs.suite_name << ": rates over solvable episodes; success "
      << "with its 95% Wilson interval; path ratio median [IQR] over successes; osc./m median "
         "over every solvable episode. n: solvable episodes (unsolvable scenes are listed in "
         "summary.md).\n"
      << "\\begin{tabular}{lllrlrrlr}\n\\hline\n"
      << "family & avoider & variant & $n$ & success [95\\% CI] & coll. & t/o & path ratio & "
         "osc./m \\\\\n\\hline\n";
  const auto pct = [](const std::string& text) {
    std::string out;
    for (const char c : text) {
      if (c == '%') out += '\\';
      out += c;
    }
    return out;
  };
  for (const GroupSummary& g : groups) {
    out << TexEscape(g.family) << " & " << TexEscape(g.avoider) << " & " << TexEscape(g.variant)
        << " & " << g.solvable << " & " << pct(Success(g)) << " & "
        << pct(Rate(g.collisions, g.solvable)) << " & " << pct(Rate(g.timeouts, g.solvable))
        << " & " << Ratio(g) << " & " << Fixed(g.oscillation_median, 2) << " \\\\\n";
  }
  out << "\\hline\n\\end{tabular}\n";
}

void WriteSummaryFiles(const std::string& dir, const SummaryInputs& inputs) {
  WriteFileAtomically(dir + "/summary.md",
                      [&](std::ostream& out) { WriteSummaryMarkdown(inputs, out); });
  WriteFileAtomically(dir + "/summary.csv",
                      [&](std::ostream& out) { WriteSummaryCsv(inputs, out); });
  WriteFileAtomically(dir + "/summary.tex",
                      [&](std::ostream& out) { WriteSummaryTex(inputs, out); });
}

}  // namespace oabench
