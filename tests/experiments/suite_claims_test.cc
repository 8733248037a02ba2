// A suite's `claims:`: what it reads, how its mistakes are reported, and that `oabench run`
// writes the claims table from the episodes it ran.
#include <gtest/gtest.h>

#include "experiments/suite.h"
#include "experiments/suite_results.h"
#include "tests/experiments/run_oabench.h"
#include "tests/experiments/suite_test_support.h"

namespace oabench {
namespace {

using testing::ReadText;
using testing::SuiteTempDir;
using testing::WriteSmallScenes;
using testing::WriteText;

// The small scenes' suite with `claims` appended (families file:open and file:post).
std::string ClaimsSuiteText(const std::string& claims) {
  return "name: claimed\ntime_limit: 8\ntraces: false\nscenes: [open.yaml, post.yaml]\n"
         "avoiders: [straight, potential_field]\nclaims:\n" +
         claims;
}

const char* kTwoClaims =
    "  - name: reaches\n"
    "    statement: It reaches the goal.\n"
    "    source: nowhere\n"
    "    families: [file:open, file:post]\n"
    "    figures:\n"
    "      - {statistic: rate, outcome: success}\n"
    "      - {statistic: quantile, q: 0.25, metric: path_length_m, over: successes}\n"
    "  - name: calm\n"
    "    statement: It does not swing.\n"
    "    families: [file:post]\n"
    "    figures:\n"
    "      - {statistic: share_above, metric: oscillation, threshold: 1.5, label: swings}\n";

std::string ErrorOf(const std::filesystem::path& dir, const std::string& claims) {
  return testing::SuiteErrorOf(dir, ClaimsSuiteText(claims));
}

TEST(SuiteClaims, ReadsEveryKey) {
  const auto dir = SuiteTempDir();
  WriteSmallScenes(dir);
  WriteText(dir / "suite.yaml", ClaimsSuiteText(kTwoClaims));
  const Suite suite = LoadSuite((dir / "suite.yaml").string());
  ASSERT_EQ(suite.claims.size(), 2u);
  const SuiteClaim& reaches = suite.claims[0];
  EXPECT_EQ(reaches.name, "reaches");
  EXPECT_EQ(reaches.statement, "It reaches the goal.");
  EXPECT_EQ(reaches.source, "nowhere");
  EXPECT_EQ(reaches.families, (std::vector<std::string>{"file:open", "file:post"}));
  ASSERT_EQ(reaches.figures.size(), 2u);
  EXPECT_EQ(reaches.figures[0].statistic, ClaimStatistic::kRate);
  EXPECT_EQ(reaches.figures[0].outcome, "success");
  EXPECT_EQ(reaches.figures[1].statistic, ClaimStatistic::kQuantile);
  EXPECT_DOUBLE_EQ(reaches.figures[1].quantile, 0.25);
  EXPECT_EQ(reaches.figures[1].metric, "path_length_m");
  EXPECT_EQ(reaches.figures[1].over, ClaimEpisodes::kSuccesses);
  EXPECT_EQ(ClaimFigureLabel(reaches.figures[1]), "p25 path_length_m (successes)");
  const ClaimFigure& swings = suite.claims[1].figures[0];
  EXPECT_EQ(swings.statistic, ClaimStatistic::kShareAbove);
  EXPECT_DOUBLE_EQ(swings.threshold, 1.5);
  EXPECT_EQ(swings.over, ClaimEpisodes::kSolvable);
  EXPECT_EQ(ClaimFigureLabel(swings), "swings");
  // Claims decide no episode: the digest is the suite's without them.
  WriteText(dir / "plain.yaml",
            "name: claimed\ntime_limit: 8\ntraces: false\nscenes: [open.yaml, post.yaml]\n"
            "avoiders: [straight, potential_field]\n");
  EXPECT_EQ(SuiteDigest(suite), SuiteDigest(LoadSuite((dir / "plain.yaml").string())));
}

TEST(SuiteClaims, ErrorsNameThePlaceAndWhatWasExpected) {
  const auto dir = SuiteTempDir();
  WriteSmallScenes(dir);
  const std::string claim = "  - name: c\n    statement: s\n    families: [file:post]\n";
  const struct {
    std::string claims;
    std::string message;
  } cases[] = {
      {"  - name: c\n    statement: s\n    families: [forest]\n    figures: "
       "[{statistic: rate, outcome: success}]\n",
       ":9:16: claims[0].families[0]: expected the family of some scene of this suite (one of "
       "file:open, file:post), got 'forest'"},
      {claim + "    figures: [{statistic: mode, metric: oscillation}]\n",
       ":10:27: claims[0].figures[0].statistic: expected one of rate, mean, median, quantile, "
       "share_above, got 'mode'"},
      {claim + "    figures: [{statistic: median, metric: colour}]\n",
       ":10:43: claims[0].figures[0].metric: expected one of time_s, steps,"},
      {claim + "    figures: [{statistic: rate, outcome: success, over: successes}]\n",
       ":10:57: claims[0].figures[0].over: expected only the keys statistic, outcome, label for "
       "statistic 'rate', got 'over'"},
      {claim + "    figures: [{statistic: quantile, metric: oscillation}]\n",
       ":10:15: claims[0].figures[0].q: expected this required key, got a map without it"},
      {claim + "    figures: [{statistic: quantile, q: 1.5, metric: oscillation}]\n",
       ":10:40: claims[0].figures[0].q: expected a number in [0, 1], got '1.5'"},
      {claim + "    figures: [{statistic: share_above, metric: oscillation, threshold: x}]\n",
       ":10:72: claims[0].figures[0].threshold: expected a number, got 'x'"},
      {claim + "    figures: []\n",
       ":10:14: claims[0].figures: expected a non-empty sequence, got a sequence of 0 elements"},
      {claim + "    figures: [{statistic: rate, outcome: success}]\n" + claim +
           "    figures: [{statistic: rate, outcome: success}]\n",
       ":11:5: claims[1].name: expected a unique name, got 'c' twice"},
      {"  - {name: c, families: [file:post], figures: [{statistic: rate, outcome: success}]}\n",
       ":7:5: claims[0].statement: expected this required key, got a map without it"},
      {"  - {name: a b, statement: s, families: [file:post], figures: [{statistic: rate, "
       "outcome: success}]}\n",
       ":7:12: claims[0].name: expected letters, digits, '_', '-' or '.' (not only dots), got "
       "'a b'"},
  };
  for (const auto& c : cases) {
    const std::string message = ErrorOf(dir, c.claims);
    EXPECT_NE(message.find((dir / "suite.yaml").string() + c.message), std::string::npos)
        << "got: " << message << "\nexpected: " << c.message;
  }
}

// `oabench run` on a suite with claims writes claims.md and claims.csv, whose figures are those
// of the episodes it ran.
TEST(SuiteClaims, RunWritesTheClaimsTable) {
  const auto dir = SuiteTempDir();
  WriteSmallScenes(dir);
  WriteText(dir / "suite.yaml", ClaimsSuiteText(kTwoClaims));
  const testing::CommandRun run =
      testing::RunOabench("run " + (dir / "suite.yaml").string() + " --out " +
                          (dir / "out").string() + " --no-plots --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("Claims (2, each figure defined there): " + (dir / "out").string() +
                         "/claims.md"),
            std::string::npos)
      << run.out;
  const std::string md = ReadText(dir / "out" / "claims.md");
  EXPECT_NE(md.find("## 2. `calm`: It does not swing."), std::string::npos) << md;
  // The success rate of each avoider over both files, counted from episodes.csv itself.
  const EpisodesFile episodes = ReadEpisodesFile((dir / "out" / "episodes.csv").string());
  ASSERT_EQ(episodes.rows.size(), 4u);
  const std::string csv = ReadText(dir / "out" / "claims.csv");
  int all_successes = 0;
  for (const char* avoider : {"straight", "potential_field"}) {
    int successes = 0;
    for (const CsvRow& row : episodes.rows) {
      successes += Cell(row, "avoider") == avoider && Cell(row, "outcome") == "success";
    }
    all_successes += successes;
    const std::string line = std::string("reaches,file:open;file:post,") + avoider +
                             ",default,success,rate,success,,,,,2," +
                             (successes == 0   ? "0"
                              : successes == 1 ? "0.5"
                                               : "1") +
                             ",";
    EXPECT_NE(csv.find(line), std::string::npos) << line << "\n" << csv;
  }
  EXPECT_GT(all_successes, 0) << "a table of failures only would check little";
  // 2 avoiders x (2 + 1) figures, and the header.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7) << csv;
}

}  // namespace
}  // namespace oabench
