// The paired tests of a result set (experiments/plots/paired_tests.py, scipy): which episodes
// pair up, and McNemar's and Wilcoxon's p-values against values worked out by hand.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/python_plot.h"
#include "tests/experiments/png_size.h"
#include "tests/experiments/run_oabench.h"
#include "tests/experiments/suite_test_support.h"

namespace oabench {
namespace {

using testing::ReadText;
using testing::RunCommand;
using testing::SuiteTempDir;

// One line of the synthetic episodes.csv: only the columns the script reads.
struct Episode {
  std::string variant, scene, family, repetition, avoider, outcome;
  double path_ratio = 1.0, time_s = 10.0;
  std::string reference_status = "solved";
};

void WriteEpisodes(const std::filesystem::path& dir, const std::vector<Episode>& episodes) {
  std::ofstream out(dir / "episodes.csv");
  out << "# oabench episodes\n# suite: synthetic\n"
         "variant,scene,family,repetition,avoider,outcome,reference_status,path_length_ratio,"
         "time_to_goal_s\n";
  for (const Episode& e : episodes) {
    const bool success = e.outcome == "success";
    out << e.variant << ',' << e.scene << ',' << e.family << ',' << e.repetition << ',' << e.avoider
        << ',' << e.outcome << ',' << e.reference_status << ','
        << (success ? std::to_string(e.path_ratio) : "") << ','
        << (success ? std::to_string(e.time_s) : "") << '\n';
  }
}

// Family `a`: orm solves a0..a9; `other` solves a0..a6 with path-ratio differences 0, .1, ...,
// .6 and time differences +1, -2, +3, -4, +5, -6, +7 s, and times out in a7..a9. Family `b`:
// orm collides in b0..b7, `other` solves them. Rows that must not pair: an unsolvable scene,
// a repetition and a variant only one avoider ran. `other` comes first, so the default
// reference is orm because it is orm, not because it is first.
std::vector<Episode> SyntheticEpisodes() {
  std::vector<Episode> episodes;
  const double time_differences_s[] = {1, -2, 3, -4, 5, -6, 7};
  for (int i = 0; i < 10; ++i) {
    const std::string scene = "a" + std::to_string(i);
    Episode other{"clean", scene, "a", "0", "other", i < 7 ? "success" : "timeout"};
    if (i < 7) {
      other.path_ratio = 1.0 + 0.1 * i;
      other.time_s = 10.0 + time_differences_s[i];
    }
    episodes.push_back(other);
    episodes.push_back({"clean", scene, "a", "0", "orm", "success"});
  }
  for (int i = 0; i < 8; ++i) {
    const std::string scene = "b" + std::to_string(i);
    episodes.push_back({"clean", scene, "b", "0", "other", "success"});
    episodes.push_back({"clean", scene, "b", "0", "orm", "collision"});
  }
  Episode unsolvable{"clean", "u0", "a", "0", "other", "success"};
  unsolvable.reference_status = "unsolvable";
  episodes.push_back(unsolvable);
  unsolvable.avoider = "orm";
  episodes.push_back(unsolvable);
  episodes.push_back({"clean", "a0", "a", "1", "other", "timeout"});
  episodes.push_back({"noisy", "a0", "a", "0", "orm", "success"});
  return episodes;
}

using PairedRow = std::map<std::string, std::string>;

// paired.csv as {"variant/family/avoider": {column: cell}} (its cells hold no commas).
std::map<std::string, PairedRow> ReadPairedCsv(const std::filesystem::path& path) {
  std::istringstream text(ReadText(path));
  std::string line;
  std::vector<std::string> columns;
  std::map<std::string, PairedRow> rows;
  while (std::getline(text, line)) {
    std::vector<std::string> cells;
    std::istringstream split(line + ",");
    for (std::string cell; std::getline(split, cell, ',');) cells.push_back(cell);
    if (columns.empty()) {
      columns = cells;
      continue;
    }
    PairedRow row;
    for (std::size_t i = 0; i < columns.size() && i < cells.size(); ++i) row[columns[i]] = cells[i];
    rows[row["variant"] + "/" + row["family"] + "/" + row["avoider"]] = row;
  }
  return rows;
}

testing::CommandRun RunPairedTests(const std::filesystem::path& dir,
                                   std::vector<std::string> flags = {}) {
  flags.insert(flags.begin(), dir.string());
  return RunCommand(PlotScriptCommand("paired_tests.py", flags));
}

double Number(const PairedRow& row, const std::string& column) { return std::stod(row.at(column)); }

TEST(PairedTests, PairOnlyEpisodesOfOneSceneVariantAndRepetitionThatBothRan) {
  const auto dir = SuiteTempDir();
  WriteEpisodes(dir, SyntheticEpisodes());
  const auto run = RunPairedTests(dir);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const auto rows = ReadPairedCsv(dir / "paired.csv");
  // clean/a, clean/b and clean/all; the noisy row has no partner, so no row.
  ASSERT_EQ(rows.size(), 3u) << ReadText(dir / "paired.csv");
  const PairedRow& a = rows.at("clean/a/other");
  EXPECT_EQ(a.at("reference"), "orm");
  EXPECT_EQ(a.at("pairs"), "10");
  EXPECT_EQ(a.at("both_success"), "7");
  EXPECT_EQ(a.at("reference_only"), "3");
  EXPECT_EQ(a.at("avoider_only"), "0");
  EXPECT_EQ(rows.at("clean/b/other").at("avoider_only"), "8");
  EXPECT_EQ(rows.at("clean/b/other").at("neither"), "0");
  EXPECT_EQ(rows.at("clean/all/other").at("pairs"), "18");
  EXPECT_EQ(rows.at("clean/b/other").at("path_pairs"), "0");
  EXPECT_EQ(rows.at("clean/b/other").at("path_wilcoxon_p"), "");
}

// McNemar's exact test is the two-sided binomial test of the discordant pairs: 3 against 0
// gives 2 / 2^3, 8 against 0 gives 2 / 2^8, and 3 against 8 gives 2 (1 + 11 + 55 + 165) / 2^11.
TEST(PairedTests, McNemarIsTheExactBinomialTestOfTheDiscordantPairs) {
  const auto dir = SuiteTempDir();
  WriteEpisodes(dir, SyntheticEpisodes());
  ASSERT_EQ(RunPairedTests(dir).exit_code, 0);
  const auto rows = ReadPairedCsv(dir / "paired.csv");
  EXPECT_DOUBLE_EQ(Number(rows.at("clean/a/other"), "mcnemar_p"), 0.25);
  EXPECT_DOUBLE_EQ(Number(rows.at("clean/b/other"), "mcnemar_p"), 0.0078125);
  EXPECT_DOUBLE_EQ(Number(rows.at("clean/all/other"), "mcnemar_p"), 0.2265625);
}

// The signed-rank test drops the zero difference and ranks the other six path-ratio
// differences, all positive: the exact two-sided p is 2 / 2^6. For the times, the negative
// ranks sum to 12, and 52 of the 2^7 sign patterns give a sum of 12 or less: p = 2 * 52 / 128.
TEST(PairedTests, WilcoxonIsTheExactSignedRankTestOverThePairsBothSolved) {
  const auto dir = SuiteTempDir();
  WriteEpisodes(dir, SyntheticEpisodes());
  ASSERT_EQ(RunPairedTests(dir).exit_code, 0);
  const PairedRow a = ReadPairedCsv(dir / "paired.csv").at("clean/a/other");
  EXPECT_EQ(a.at("path_pairs"), "7");
  EXPECT_NEAR(Number(a, "path_wilcoxon_p"), 0.03125, 1e-12);
  EXPECT_NEAR(Number(a, "path_ratio_median_difference"), 0.3, 1e-6);
  EXPECT_EQ(a.at("time_pairs"), "7");
  EXPECT_NEAR(Number(a, "time_wilcoxon_p"), 0.8125, 1e-12);
  EXPECT_NEAR(Number(a, "time_median_difference_s"), 1.0, 1e-6);
}

// Holm over the file's seven tests: the smallest p (b's McNemar) times 7; a's path p times 6
// (the larger of its 6 x and the tied all-row's 5 x); a's McNemar inherits the all-row's
// 4 x 0.2265625 because the adjusted values never decrease.
TEST(PairedTests, HolmAdjustsOverEveryTestOfTheFile) {
  const auto dir = SuiteTempDir();
  WriteEpisodes(dir, SyntheticEpisodes());
  ASSERT_EQ(RunPairedTests(dir).exit_code, 0);
  const auto rows = ReadPairedCsv(dir / "paired.csv");
  EXPECT_NEAR(Number(rows.at("clean/b/other"), "mcnemar_p_holm"), 7 * 0.0078125, 1e-12);
  EXPECT_NEAR(Number(rows.at("clean/all/other"), "path_wilcoxon_p_holm"), 6 * 0.03125, 1e-12);
  EXPECT_NEAR(Number(rows.at("clean/a/other"), "path_wilcoxon_p_holm"), 6 * 0.03125, 1e-12);
  EXPECT_NEAR(Number(rows.at("clean/a/other"), "mcnemar_p_holm"), 4 * 0.2265625, 1e-12);
  EXPECT_NEAR(Number(rows.at("clean/a/other"), "time_wilcoxon_p_holm"), 1.0, 1e-12);
  EXPECT_NE(ReadText(dir / "paired.md").find("over the 7 tests of this file"), std::string::npos);
}

TEST(PairedTests, AnotherReferenceSwapsTheDiscordantCountsAndAnUnknownOneIsBadInput) {
  const auto dir = SuiteTempDir();
  WriteEpisodes(dir, SyntheticEpisodes());
  ASSERT_EQ(RunPairedTests(dir, {"--reference", "other"}).exit_code, 0);
  const PairedRow b = ReadPairedCsv(dir / "paired.csv").at("clean/b/orm");
  EXPECT_EQ(b.at("reference"), "other");
  EXPECT_EQ(b.at("reference_only"), "8");
  EXPECT_EQ(b.at("avoider_only"), "0");

  const std::string before = ReadText(dir / "paired.csv");
  const auto unknown = RunPairedTests(dir, {"--reference", "nosuch"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.out.find("--reference nosuch: the result set's avoiders are other, orm"),
            std::string::npos)
      << unknown.out;
  EXPECT_EQ(ReadText(dir / "paired.csv"), before) << "a refused run leaves the files alone";
}

// The outcome plot: one panel per variant (clean, noisy), 1 + 2 x (0.9 + 0.3 per avoider) inches
// high at 100 dpi, and 9 inches wide: 3 plus 0.08 per column of the widest (18 paired scenes)
// would be 4.44, too narrow for the panels' titles and the legend.
TEST(PairedTests, PlotShowsOnePanelPerVariant) {
  const auto dir = SuiteTempDir();
  WriteEpisodes(dir, SyntheticEpisodes());
  const auto run = RunPairedTests(dir, {"--plot"});
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const auto [width, height] = testing::PngSize(dir / "plots" / "paired_outcomes.png");
  EXPECT_EQ(width, 900);
  EXPECT_EQ(height, 400);
}

}  // namespace
}  // namespace oabench
