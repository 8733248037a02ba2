#include "experiments/suite_claims.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <set>

#include "environments/yaml_fields.h"
#include "experiments/suite.h"
#include "experiments/suite_results.h"

namespace oabench {

namespace {

using Fields = YamlReader::Fields;

constexpr NumberRange kQuantileRange{0.0, false, 1.0, false};

struct StatisticName {
  ClaimStatistic statistic;
  std::string_view name;
  std::vector<std::string_view> keys;  // the figure's keys this statistic takes
};

const std::vector<StatisticName>& Statistics() {
  static const std::vector<StatisticName> statistics = {
      {ClaimStatistic::kRate, "rate", {"statistic", "outcome", "label"}},
      {ClaimStatistic::kMean, "mean", {"statistic", "metric", "over", "label"}},
      {ClaimStatistic::kMedian, "median", {"statistic", "metric", "over", "label"}},
      {ClaimStatistic::kQuantile, "quantile", {"statistic", "metric", "q", "over", "label"}},
      {ClaimStatistic::kShareAbove,
       "share_above",
       {"statistic", "metric", "threshold", "over", "label"}},
  };
  return statistics;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// `node`'s text, which must be one of `valid`.
std::string OneOf(const YamlReader& reader, const YAML::Node& node, const std::string& key,
                  const std::vector<std::string>& valid) {
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  if (std::find(valid.begin(), valid.end(), text) == valid.end()) {
    reader.Fail(node, key,
                "expected one of " + JoinNames(valid) + ", got " + YamlReader::Describe(node));
  }
  return text;
}

const YAML::Node& NonEmptySequence(const YamlReader& reader, const YAML::Node& node,
                                   const std::string& key) {
  if (!node.IsSequence() || node.size() == 0) {
    reader.Fail(node, key, "expected a non-empty sequence, got " + YamlReader::Describe(node));
  }
  return node;
}

ClaimStatistic ParseStatistic(const YamlReader& reader, const Fields& fields) {
  const YAML::Node& node = fields.Required("statistic");
  std::vector<std::string> names;
  for (const StatisticName& s : Statistics()) names.emplace_back(s.name);
  const std::string name = OneOf(reader, node, fields.Child("statistic"), names);
  for (const StatisticName& s : Statistics()) {
    if (s.name == name) return s.statistic;
  }
  return ClaimStatistic::kRate;  // not reached: OneOf failed
}

// A key the statistic does not take is a mistake (a threshold on a median means nothing).
void CheckKeysOf(const YamlReader& reader, const Fields& fields, ClaimStatistic statistic) {
  for (const StatisticName& s : Statistics()) {
    if (s.statistic != statistic) continue;
    for (const auto& [key, value] : fields.entries()) {
      if (std::find(s.keys.begin(), s.keys.end(), key) != s.keys.end()) continue;
      reader.Fail(value, fields.Child(key),
                  "expected only the keys " + YamlReader::Join(s.keys) + " for statistic '" +
                      std::string(s.name) + "', got '" + key + "'");
    }
  }
}

ClaimFigure ParseFigure(const YamlReader& reader, const YAML::Node& node, const std::string& key) {
  const Fields fields(reader, node, key,
                      {"statistic", "outcome", "metric", "q", "threshold", "over", "label"});
  ClaimFigure figure;
  figure.statistic = ParseStatistic(reader, fields);
  CheckKeysOf(reader, fields, figure.statistic);
  if (figure.statistic == ClaimStatistic::kRate) {
    figure.outcome = OneOf(reader, fields.Required("outcome"), fields.Child("outcome"),
                           {"success", "collision", "timeout", "error"});
  } else {
    figure.metric =
        OneOf(reader, fields.Required("metric"), fields.Child("metric"), ClaimMetricColumns());
  }
  if (figure.statistic == ClaimStatistic::kQuantile) {
    figure.quantile = reader.InRange(fields.Required("q"), fields.Child("q"), kQuantileRange);
  }
  if (figure.statistic == ClaimStatistic::kShareAbove) {
    figure.threshold = reader.Number(fields.Required("threshold"), fields.Child("threshold"));
  }
  if (const YAML::Node* n = fields.Find("over")) {
    const std::string over = OneOf(reader, *n, fields.Child("over"), {"solvable", "successes"});
    figure.over = over == "successes" ? ClaimEpisodes::kSuccesses : ClaimEpisodes::kSolvable;
  }
  if (const YAML::Node* n = fields.Find("label"))
    figure.label = reader.Text(*n, fields.Child("label"));
  return figure;
}

std::vector<std::string> ParseFamilies(const YamlReader& reader, const YAML::Node& node,
                                       const std::string& key,
                                       const std::vector<std::string>& families) {
  std::vector<std::string> chosen;
  NonEmptySequence(reader, node, key);
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string item_key = key + "[" + std::to_string(i) + "]";
    const std::string family = reader.Text(node[i], item_key);
    if (std::find(families.begin(), families.end(), family) == families.end()) {
      reader.Fail(node[i], item_key,
                  "expected the family of some scene of this suite (one of " + JoinNames(families) +
                      "), got '" + family + "'");
    }
    if (std::find(chosen.begin(), chosen.end(), family) != chosen.end()) {
      reader.Fail(node[i], item_key, "expected each family once, got '" + family + "' twice");
    }
    chosen.push_back(family);
  }
  return chosen;
}

SuiteClaim ParseClaim(const YamlReader& reader, const YAML::Node& node, const std::string& key,
                      const std::vector<std::string>& families) {
  const Fields fields(reader, node, key,
                      {"name", "statement", "source", "note", "families", "figures"});
  SuiteClaim claim;
  claim.name = ReadPlainId(reader, fields.Required("name"), fields.Child("name"));
  claim.statement = reader.Text(fields.Required("statement"), fields.Child("statement"));
  if (const YAML::Node* n = fields.Find("source"))
    claim.source = reader.Text(*n, fields.Child("source"));
  if (const YAML::Node* n = fields.Find("note")) claim.note = reader.Text(*n, fields.Child("note"));
  claim.families =
      ParseFamilies(reader, fields.Required("families"), fields.Child("families"), families);
  const std::string figures_key = fields.Child("figures");
  const YAML::Node& figures = NonEmptySequence(reader, fields.Required("figures"), figures_key);
  for (std::size_t i = 0; i < figures.size(); ++i) {
    claim.figures.push_back(
        ParseFigure(reader, figures[i], figures_key + "[" + std::to_string(i) + "]"));
  }
  return claim;
}

// A number as a label shows it: 90, 0.5, 1e+03.
std::string Short(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

std::string OverText(ClaimEpisodes over) {
  return over == ClaimEpisodes::kSuccesses ? "the successful episodes"
                                           : "the solvable episodes (failures included)";
}

}  // namespace

std::vector<SuiteClaim> ParseSuiteClaims(const YamlReader& reader, const YAML::Node& node,
                                         const std::string& key,
                                         const std::vector<std::string>& families) {
  NonEmptySequence(reader, node, key);
  std::vector<SuiteClaim> claims;
  std::set<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string item_key = key + "[" + std::to_string(i) + "]";
    SuiteClaim claim = ParseClaim(reader, node[i], item_key, families);
    if (!names.insert(claim.name).second) {
      reader.Fail(node[i], item_key + ".name",
                  "expected a unique name, got '" + claim.name + "' twice");
    }
    claims.push_back(std::move(claim));
  }
  return claims;
}

std::vector<std::string> ClaimMetricColumns() {
  // The metrics sit between the identity and outcome columns and `trace_file`
  // (suite_results.h): all numbers.
  const std::vector<std::string>& columns = EpisodeColumns();
  return {columns.begin() + static_cast<std::ptrdiff_t>(ColumnIndex("time_s")),
          columns.begin() + static_cast<std::ptrdiff_t>(ColumnIndex("trace_file"))};
}

std::string_view ToString(ClaimStatistic statistic) {
  for (const StatisticName& s : Statistics()) {
    if (s.statistic == statistic) return s.name;
  }
  return "?";
}

std::string_view ToString(ClaimEpisodes over) {
  return over == ClaimEpisodes::kSuccesses ? "successes" : "solvable";
}

std::optional<double> ClaimQuantile(const ClaimFigure& figure) {
  if (figure.statistic == ClaimStatistic::kMedian) return 0.5;
  if (figure.statistic == ClaimStatistic::kQuantile) return figure.quantile;
  return std::nullopt;
}

std::string ClaimFigureLabel(const ClaimFigure& figure) {
  if (!figure.label.empty()) return figure.label;
  std::string label;
  switch (figure.statistic) {
    case ClaimStatistic::kRate:
      return figure.outcome;
    case ClaimStatistic::kMean:
      label = "mean " + figure.metric;
      break;
    case ClaimStatistic::kMedian:
      label = "median " + figure.metric;
      break;
    case ClaimStatistic::kQuantile:
      label = "p" + Short(100.0 * figure.quantile) + " " + figure.metric;
      break;
    case ClaimStatistic::kShareAbove:
      label = figure.metric + " > " + Short(figure.threshold);
      break;
  }
  return figure.over == ClaimEpisodes::kSuccesses ? label + " (successes)" : label;
}

std::string ClaimFigureDefinition(const ClaimFigure& figure) {
  const std::string metric = "`" + figure.metric + "`";
  switch (figure.statistic) {
    case ClaimStatistic::kRate:
      return "share of the solvable episodes that end in " + figure.outcome +
             ", with its 95% Wilson interval";
    case ClaimStatistic::kMean:
      return "mean of " + metric + " over " + OverText(figure.over);
    case ClaimStatistic::kMedian:
      return "median of " + metric + " over " + OverText(figure.over);
    case ClaimStatistic::kQuantile:
      return Short(figure.quantile) + "-quantile of " + metric + " over " + OverText(figure.over);
    case ClaimStatistic::kShareAbove:
      return "share of " + OverText(figure.over) + " whose " + metric + " exceeds " +
             Short(figure.threshold) + ", with its 95% Wilson interval";
  }
  return "";
}

}  // namespace oabench
