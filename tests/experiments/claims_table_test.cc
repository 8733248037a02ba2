// The claims table: every statistic against a hand computation on a small hand-made episodes
// set, and the files it is written to.
#include "experiments/claims_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace oabench {
namespace {

CsvRow Episode(const std::string& family, const std::string& avoider, const std::string& outcome,
               const std::string& oscillation, const std::string& deviation_deg) {
  CsvRow row(EpisodeColumns().size());
  row[ColumnIndex("family")] = family;
  row[ColumnIndex("avoider")] = avoider;
  row[ColumnIndex("variant")] = "clean";
  row[ColumnIndex("outcome")] = outcome;
  row[ColumnIndex("reference_status")] = "solved";
  row[ColumnIndex("oscillation")] = oscillation;
  row[ColumnIndex("goal_deviation_max_deg")] = deviation_deg;
  return row;
}

// orm on u_trap: 5 solvable episodes (3 successes, a timeout, a collision), one unsolvable, and
// one whose oscillation is not defined; straight: 2 collisions; a forest row that no claim
// names.
std::vector<CsvRow> HandMadeEpisodes() {
  std::vector<CsvRow> rows = {
      Episode("u_trap", "orm", "success", "0.5", "95"),
      Episode("u_trap", "orm", "success", "2.0", "30"),
      Episode("u_trap", "orm", "timeout", "0.1", "170"),
      Episode("u_trap", "orm", "success", "4.0", "120"),
      Episode("u_trap", "orm", "collision", "1.0", "60"),
      Episode("u_trap", "orm", "success", "", "10"),
      Episode("u_trap", "straight", "collision", "0", "0"),
      Episode("u_trap", "straight", "collision", "0", "0"),
      Episode("forest", "orm", "success", "9", "179"),
  };
  rows[5][ColumnIndex("reference_status")] = "unsolvable";  // left out of every figure
  rows[3][ColumnIndex("oscillation")] = "";                 // success without a defined metric
  rows[3][ColumnIndex("goal_deviation_max_deg")] = "120";
  return rows;
}

ClaimFigure Figure(ClaimStatistic statistic, const std::string& metric_or_outcome) {
  ClaimFigure figure;
  figure.statistic = statistic;
  if (statistic == ClaimStatistic::kRate) {
    figure.outcome = metric_or_outcome;
  } else {
    figure.metric = metric_or_outcome;
  }
  return figure;
}

std::vector<SuiteClaim> HandMadeClaims() {
  SuiteClaim claim;
  claim.name = "u_claim";
  claim.statement = "A statement.";
  claim.families = {"u_trap"};
  claim.figures.push_back(Figure(ClaimStatistic::kRate, "success"));          // 0
  claim.figures.push_back(Figure(ClaimStatistic::kRate, "timeout"));          // 1
  claim.figures.push_back(Figure(ClaimStatistic::kMedian, "oscillation"));    // 2
  claim.figures.push_back(Figure(ClaimStatistic::kQuantile, "oscillation"));  // 3
  claim.figures.back().quantile = 0.9;
  claim.figures.push_back(Figure(ClaimStatistic::kShareAbove, "oscillation"));  // 4
  claim.figures.back().threshold = 1.0;
  claim.figures.push_back(Figure(ClaimStatistic::kMean, "goal_deviation_max_deg"));  // 5
  claim.figures.back().over = ClaimEpisodes::kSuccesses;
  claim.figures.push_back(Figure(ClaimStatistic::kShareAbove, "goal_deviation_max_deg"));  // 6
  claim.figures.back().threshold = 90.0;
  claim.figures.back().over = ClaimEpisodes::kSuccesses;
  return {claim};
}

TEST(ClaimsTable, EveryStatisticMatchesAHandComputation) {
  const std::vector<CsvRow> rows = HandMadeEpisodes();
  const std::vector<ClaimRow> table = ComputeClaims(HandMadeClaims(), rows);
  ASSERT_EQ(table.size(), 2u);  // orm and straight on u_trap; the forest row is no claim's
  const ClaimRow& orm = table[0];
  EXPECT_EQ(orm.avoider, "orm");
  EXPECT_EQ(orm.variant, "clean");
  EXPECT_EQ(orm.solvable, 5u);
  EXPECT_EQ(orm.unsolvable, 1u);
  EXPECT_EQ(orm.successes, 3u);
  ASSERT_EQ(orm.figures.size(), 7u);
  // Success 3 of 5; its Wilson interval, z = 1.96: centre (0.6 + z^2/10) / (1 + z^2/5) =
  // 0.55655, half width z sqrt(0.24/5 + z^2/100) / (1 + z^2/5) = 0.32583.
  EXPECT_EQ(orm.figures[0].n, 5u);
  EXPECT_DOUBLE_EQ(*orm.figures[0].value, 0.6);
  EXPECT_NEAR(orm.figures[0].interval->low, 0.2307, 1e-4);
  EXPECT_NEAR(orm.figures[0].interval->high, 0.8824, 1e-4);
  EXPECT_DOUBLE_EQ(*orm.figures[1].value, 0.2);  // one timeout in 5
  // Oscillation over the solvable episodes where it is defined: 0.5, 2.0, 0.1, 1.0 (the fourth
  // success has none). Sorted 0.1, 0.5, 1.0, 2.0: median (0.5 + 1.0) / 2; the 0.9-quantile at
  // position 0.9 x 3 = 2.7, 1.0 + 0.7 x (2.0 - 1.0); above 1.0 (strictly): 2.0 alone, 1 of 4.
  EXPECT_EQ(orm.figures[2].n, 4u);
  EXPECT_DOUBLE_EQ(*orm.figures[2].value, 0.75);
  EXPECT_FALSE(orm.figures[2].interval.has_value());
  EXPECT_DOUBLE_EQ(*orm.figures[3].value, 1.7);
  EXPECT_EQ(orm.figures[4].n, 4u);
  EXPECT_DOUBLE_EQ(*orm.figures[4].value, 0.25);
  EXPECT_NEAR(orm.figures[4].interval->low, WilsonInterval(1, 4).low, 1e-12);
  // Goal deviation over the 3 successes: 95, 30, 120: mean 81.667; above 90: 2 of 3.
  EXPECT_EQ(orm.figures[5].n, 3u);
  EXPECT_NEAR(*orm.figures[5].value, 245.0 / 3.0, 1e-12);
  EXPECT_EQ(orm.figures[6].n, 3u);
  EXPECT_NEAR(*orm.figures[6].value, 2.0 / 3.0, 1e-12);
  // straight: no success in 2 (Wilson upper bound z^2 / (2 + z^2) = 0.6576); nothing to average
  // over its successes.
  const ClaimRow& straight = table[1];
  EXPECT_EQ(straight.avoider, "straight");
  EXPECT_DOUBLE_EQ(*straight.figures[0].value, 0.0);
  EXPECT_NEAR(straight.figures[0].interval->high, 0.6576, 1e-4);
  EXPECT_DOUBLE_EQ(*straight.figures[2].value, 0.0);
  EXPECT_EQ(straight.figures[5].n, 0u);
  EXPECT_FALSE(straight.figures[5].value.has_value());
  EXPECT_FALSE(straight.figures[6].value.has_value());
}

TEST(ClaimsTable, AClaimOverTwoFamiliesPoolsTheirEpisodes) {
  std::vector<SuiteClaim> claims = HandMadeClaims();
  claims[0].families = {"u_trap", "forest"};
  const std::vector<ClaimRow> table = ComputeClaims(claims, HandMadeEpisodes());
  ASSERT_EQ(table.size(), 2u);
  EXPECT_EQ(table[0].solvable, 6u);  // orm: 5 on u_trap and 1 in the forest
  EXPECT_DOUBLE_EQ(*table[0].figures[0].value, 4.0 / 6.0);
}

TEST(ClaimsTable, MarkdownAndCsvShowTheFiguresWithTheirDefinitions) {
  std::vector<SuiteClaim> claims = HandMadeClaims();
  claims[0].source = "thesis chapter 5";
  claims[0].note = "Why these figures.";
  const std::vector<CsvRow> rows = HandMadeEpisodes();
  ClaimsInputs inputs{&claims, &rows, "hand", 0};
  std::ostringstream md;
  WriteClaimsMarkdown(inputs, md);
  const std::string text = md.str();
  EXPECT_NE(text.find("## 1. `u_claim`: A statement."), std::string::npos) << text;
  EXPECT_NE(text.find("Claimed in: thesis chapter 5."), std::string::npos) << text;
  EXPECT_NE(text.find("Why these figures."), std::string::npos) << text;
  EXPECT_NE(text.find("- **p90 oscillation**: 0.9-quantile of `oscillation` over the solvable "
                      "episodes (failures included)."),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("- **goal_deviation_max_deg > 90 (successes)**: share of the successful "
                      "episodes whose `goal_deviation_max_deg` exceeds 90, with its 95% Wilson "
                      "interval."),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("| avoider | solvable | successes | success [95% CI] | timeout [95% CI] | "
                      "median oscillation | p90 oscillation | oscillation > 1 [95% CI] |"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("| orm | 5 (+1 unsolvable) | 3 | 60% [23%, 88%] | 20% ["), std::string::npos)
      << text;
  EXPECT_NE(text.find("| 0.75 | 1.7 | 25% ["), std::string::npos) << text;
  EXPECT_NE(text.find("| straight | 2 | 0 | 0% [0%, 66%] |"), std::string::npos) << text;
  EXPECT_EQ(text.find(" variant |"), std::string::npos) << "one variant: no column\n" << text;
  std::ostringstream csv;
  WriteClaimsCsv(inputs, csv);
  EXPECT_NE(csv.str().find("claim,families,avoider,variant,figure,statistic,outcome,metric,over,"
                           "q,threshold,n,value,ci95_low,ci95_high\n"),
            std::string::npos);
  EXPECT_NE(csv.str().find("u_claim,u_trap,orm,clean,success,rate,success,,,,,5,0.6,0.230724,"
                           "0.882379\n"),
            std::string::npos)
      << csv.str();
  EXPECT_NE(csv.str().find("u_claim,u_trap,orm,clean,p90 oscillation,quantile,,oscillation,"
                           "solvable,0.9,,4,1.7,,\n"),
            std::string::npos)
      << csv.str();
  EXPECT_NE(csv.str().find("u_claim,u_trap,straight,clean,mean goal_deviation_max_deg "
                           "(successes),mean,,goal_deviation_max_deg,successes,,,0,,,\n"),
            std::string::npos)
      << csv.str();
  // 2 rows (orm, straight) x 7 figures, and the header.
  const std::string csv_text = csv.str();
  EXPECT_EQ(std::count(csv_text.begin(), csv_text.end(), '\n'), 15);
}

TEST(ClaimsTable, SeveralVariantsGetARowEachAndAColumn) {
  std::vector<CsvRow> rows = HandMadeEpisodes();
  rows[1][ColumnIndex("variant")] = "clean_heading";
  const std::vector<SuiteClaim> claims = HandMadeClaims();
  const std::vector<ClaimRow> table = ComputeClaims(claims, rows);
  ASSERT_EQ(table.size(), 3u);  // orm clean, orm clean_heading, straight clean
  EXPECT_EQ(table[1].variant, "clean_heading");
  EXPECT_EQ(table[1].solvable, 1u);
  EXPECT_EQ(table[0].solvable, 4u);
  ClaimsInputs inputs{&claims, &rows, "hand", 0};
  std::ostringstream md;
  WriteClaimsMarkdown(inputs, md);
  EXPECT_NE(md.str().find("| orm | clean_heading | 1 | 1 | 100% ["), std::string::npos) << md.str();
}

}  // namespace
}  // namespace oabench
