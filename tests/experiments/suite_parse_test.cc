// Suite files: what they expand to, and how their mistakes are reported.
#include <gtest/gtest.h>

#include <set>

#include "experiments/suite.h"
#include "tests/experiments/suite_test_support.h"
#include "tests/markdown_blocks.h"

namespace oabench {
namespace {

using testing::SmallSuiteText;
using testing::SuiteTempDir;
using testing::WriteSmallScenes;
using testing::WriteText;

Suite ParseIn(const std::filesystem::path& dir, const std::string& text) {
  WriteText(dir / "suite.yaml", text);
  return LoadSuite((dir / "suite.yaml").string());
}

std::string ErrorOf(const std::filesystem::path& dir, const std::string& text) {
  return testing::SuiteErrorOf(dir, text);
}

TEST(SuiteParse, ReadsEverySection) {
  const auto dir = SuiteTempDir();
  WriteSmallScenes(dir);
  const Suite suite = ParseIn(
      dir,
      "name: all_sections\nseed: 3\nrepetitions: 2\ntime_limit: 9\nmotion_law: holonomic\n"
      "output: out/here\ntraces: false\n"
      "scenes:\n  - open.yaml\n"
      "  - {file: post.yaml, published: {time_s: 20, mean_speed_mps: 0.159, source: fig}}\n"
      "  - {generator: forest, seeds: [2, 4], parameters: {}}\n"
      "  - {barn: [0, 12, 6]}\n"
      "avoiders:\n  - straight\n  - {id: orm_wide, type: orm, parameters: {security_distance: 1}}\n"
      "sensor_variants:\n  - {name: clean}\n  - {name: noisy, noise_stddev: 0.02, dropout: 0.1}\n");
  EXPECT_EQ(suite.name, "all_sections");
  EXPECT_EQ(suite.seed, 3u);
  EXPECT_EQ(suite.repetitions, 2);
  ASSERT_TRUE(suite.time_limit_s.has_value());
  EXPECT_DOUBLE_EQ(*suite.time_limit_s, 9.0);
  EXPECT_EQ(suite.motion_law, MotionLawKind::kIdealHolonomic);
  EXPECT_EQ(suite.output_dir, "out/here");
  EXPECT_FALSE(suite.keep_traces);
  // 2 files + forest seeds 2, 3, 4 + BARN worlds 0, 6, 12.
  ASSERT_EQ(suite.scenes.size(), 8u);
  EXPECT_EQ(suite.scenes[0].id, "open.yaml");
  EXPECT_EQ(suite.scenes[0].source.kind, SceneSource::Kind::kFile);
  EXPECT_EQ(suite.scenes[0].source.file, (dir / "open.yaml").lexically_normal().string());
  EXPECT_EQ(suite.scenes[1].published_time_s, 20.0);
  EXPECT_EQ(suite.scenes[2].source.kind, SceneSource::Kind::kGenerator);
  EXPECT_EQ(suite.scenes[2].source.seed, 2u);
  EXPECT_EQ(suite.scenes[4].source.seed, 4u);
  EXPECT_EQ(suite.scenes[2].family, "forest");
  EXPECT_EQ(suite.scenes[7].source.barn_world, 12);
  EXPECT_EQ(suite.scenes[7].family, "barn");
  ASSERT_EQ(suite.avoiders.size(), 2u);
  EXPECT_EQ(suite.avoiders[0].id, "straight");
  EXPECT_EQ(suite.avoiders[1].type, "orm");
  ASSERT_EQ(suite.avoiders[1].parameters.size(), 1u);
  EXPECT_EQ(suite.avoiders[1].parameters[0].first, "security_distance");
  ASSERT_EQ(suite.variants.size(), 2u);
  EXPECT_EQ(suite.variants[1].dropout_probability, 0.1);
  EXPECT_EQ(ExpandSuite(suite).size(), 8u * 2u * 2u * 2u);
}

TEST(SuiteParse, OneTypeTwiceNeedsTwoIds) {
  const auto dir = SuiteTempDir();
  WriteSmallScenes(dir);
  const std::string message =
      ErrorOf(dir, "name: s\nscenes: [open.yaml]\navoiders:\n  - {type: orm}\n  - {type: orm}\n");
  EXPECT_NE(message.find("suite.yaml:5:5: avoiders[1].id: expected a unique id"), std::string::npos)
      << message;
}

// "gen:..." and "barn:N" stand for scenes in a suite's list as on the command line
// (scenes/README.md), and a time_limit_min of 0 (its default) may be written out.
TEST(SuiteParse, SceneTextsStandForScenesAndTheMinimumTimeLimitMayBeZero) {
  const auto dir = SuiteTempDir();
  WriteSmallScenes(dir);
  const Suite suite = ParseIn(dir,
                              "name: texts\ntime_limit_factor: 3\ntime_limit_min: 0\n"
                              "scenes:\n  - open.yaml\n  - gen:forest:seed=4:density=0.2\n"
                              "  - barn:7\navoiders: [straight]\n");
  ASSERT_EQ(suite.scenes.size(), 3u);
  EXPECT_EQ(suite.scenes[1].id, "forest/seed=4,density=0.2");
  EXPECT_EQ(suite.scenes[1].family, "forest");
  EXPECT_EQ(suite.scenes[2].id, "barn/7");
  EXPECT_EQ(suite.time_limit_min_s, 0.0);
  // Each entry knows its place, for the errors of building it.
  EXPECT_NE(suite.scenes[1].place.find("suite.yaml:6:5: scenes[1]"), std::string::npos)
      << suite.scenes[1].place;
  // A mistake in such a text is reported at its place; the same scene twice is refused.
  EXPECT_NE(ErrorOf(dir, "name: t\nscenes: [gen:nope]\navoiders: [straight]\n")
                .find("suite.yaml:2:10: scenes[0]: "),
            std::string::npos);
  EXPECT_NE(ErrorOf(dir, "name: t\nscenes: [barn:7, {barn: 7}]\navoiders: [straight]\n")
                .find("expected each scene once"),
            std::string::npos);
  EXPECT_NE(ErrorOf(dir,
                    "name: t\ntime_limit_min: -1\nscenes: [open.yaml]\navoiders: "
                    "[straight]\n")
                .find("time_limit_min: expected a number in [0, 1000000]"),
            std::string::npos);
}

TEST(SuiteParse, ErrorsNameFileLineColumnAndKey) {
  const auto dir = SuiteTempDir();
  WriteSmallScenes(dir);
  const std::string base = "name: s\nscenes: [open.yaml]\navoiders: [straight]\n";
  struct Case {
    std::string text;
    std::string expected;
  };
  const Case cases[] = {
      {base + "colour: red\n", "suite.yaml:4:1: colour: expected one of the keys"},
      {base + "repetitions: 0\n", "suite.yaml:4:14: repetitions: expected a whole number in [1"},
      {base + "time_limit: -1\n", "suite.yaml:4:13: time_limit: expected a number in (0, 1000000]"},
      {base + "motion_law: teleport\n", "motion_law: expected 'thesis', 'heading' or 'holonomic'"},
      {base + "time_limit_factor: 0\n",
       "suite.yaml:4:20: time_limit_factor: expected a number in (0, 1000]"},
      {base + "time_limit: 5\ntime_limit_factor: 3\n",
       "suite.yaml:5:20: time_limit_factor: expected time_limit or it, not both"},
      {"name: s\nscenes:\n  - {file: open.yaml, time_limit: 5, time_limit_factor: 2}\n"
       "avoiders: [straight]\n",
       "scenes[0].time_limit_factor: expected time_limit or it, not both"},
      {"name: s\nscenes: [missing.yaml]\navoiders: [straight]\n",
       "suite.yaml:2:10: scenes[0]: expected a readable scene file"},
      {"name: s\nscenes: [open.yaml]\navoiders: [teleporter]\n",
       "suite.yaml:3:12: avoiders[0]: unknown avoider 'teleporter'"},
      {"name: s\nscenes: [open.yaml]\navoiders:\n  - {type: orm, parameters: {nope: 1}}\n",
       "suite.yaml:4:12: avoiders[0]: avoider 'orm': unknown parameter 'nope'"},
      {"name: s\nscenes:\n  - {generator: forest, seeds: [5, 2]}\navoiders: [straight]\n",
       "scenes[0].seeds[1]: expected a whole number in [5"},
      {"name: s\nscenes:\n  - {generator: no_such_generator}\navoiders: [straight]\n",
       "suite.yaml:3:17: scenes[0].generator: scene 'gen:no_such_generator:seed=0': unknown scene "
       "generator"},
      {"name: s\nscenes:\n  - {barn: 300}\navoiders: [straight]\n",
       "scenes[0].barn: expected a whole number in [0, 299]"},
      {"name: s\nscenes: [open.yaml, open.yaml]\navoiders: [straight]\n",
       "scenes[1]: expected each scene once"},
      {base + "sensor_variants:\n  - {name: a, dropout: 1}\n",
       "sensor_variants[0].dropout: expected a number in [0, 1)"},
      {"name: s\navoiders: [straight]\n", "suite.yaml:1:1: scenes: expected this required key"},
      {"name: [s\n", "suite.yaml:"},
      {"", "suite.yaml:1:1: (document): expected a map"},
  };
  for (const Case& c : cases) {
    const std::string message = ErrorOf(dir, c.text);
    EXPECT_NE(message.find(c.expected), std::string::npos) << "suite:\n"
                                                           << c.text << "\nmessage: " << message;
  }
}

// time_limit_factor: the limit fits each scene (k x reference time, floored), an entry's own
// setting comes before the suite's, and an unsolvable scene (no reference time) falls through.
// The example of experiments/suites/README.md is a suite that loads (it once named a scene file
// that does not exist, listed one BARN world twice, and set both time limits), and it expands to
// what its comments say.
TEST(SuiteParse, TheReadmeExampleLoadsAndExpandsAsItsCommentsSay) {
  const std::string readme = std::string(OABENCH_SOURCE_DIR) + "/experiments/suites/README.md";
  const std::string yaml = testing::FirstYamlBlock(readme);
  // Named as if it lay in the source folder, so that its scene paths resolve there.
  const Suite suite = ParseSuite(yaml, std::string(OABENCH_SOURCE_DIR) + "/example.yaml");
  EXPECT_EQ(suite.name, "example");
  ASSERT_TRUE(suite.time_limit_factor.has_value());
  EXPECT_EQ(*suite.time_limit_factor, 4.0);
  EXPECT_FALSE(suite.time_limit_s.has_value());
  // wall, sim1, forest seeds 0..49, room 3, a bent tube, BARN 0, 6, ..., 294, BARN 17 and 19.
  EXPECT_EQ(suite.scenes.size(), 1u + 1u + 50u + 1u + 1u + 50u + 1u + 1u);
  EXPECT_EQ(suite.avoiders.size(), 2u);
  ASSERT_EQ(suite.variants.size(), 3u);
  EXPECT_EQ(suite.variants[2].motion_law, MotionLawKind::kHeading);
  EXPECT_EQ(ExpandSuite(suite).size(), suite.scenes.size() * 2 * 3);
  ASSERT_EQ(suite.claims.size(), 1u);
  EXPECT_EQ(suite.claims[0].families, (std::vector<std::string>{"forest", "file:wall"}));
  EXPECT_EQ(suite.claims[0].figures.size(), 5u);
}

TEST(SuiteTimeLimit, FactorScalesTheReferenceTimeAndEntriesComeFirst) {
  const auto dir = SuiteTempDir();
  WriteSmallScenes(dir);
  const Suite suite = ParseIn(dir,
                              "name: s\ntime_limit_factor: 3\ntime_limit_min: 10\nscenes:\n"
                              "  - open.yaml\n  - {file: post.yaml, time_limit_factor: 5}\n"
                              "  - {generator: forest, seed: 1, time_limit: 7}\n"
                              "avoiders: [straight]\n");
  ASSERT_TRUE(suite.time_limit_factor.has_value());
  EXPECT_DOUBLE_EQ(*suite.time_limit_factor, 3.0);
  EXPECT_DOUBLE_EQ(suite.time_limit_min_s, 10.0);
  ASSERT_EQ(suite.scenes.size(), 3u);
  // The suite's factor: 3 x 6 s = 18 s; 3 x 2 s = 6 s is floored to 10 s.
  EXPECT_EQ(EpisodeTimeLimit(suite, suite.scenes[0], 6.0), std::optional<double>(18.0));
  EXPECT_EQ(EpisodeTimeLimit(suite, suite.scenes[0], 2.0), std::optional<double>(10.0));
  // No reference time: the scene file's own limit stays.
  EXPECT_EQ(EpisodeTimeLimit(suite, suite.scenes[0], std::nullopt), std::nullopt);
  // The entry's factor over the suite's; the entry's flat limit over both.
  EXPECT_EQ(EpisodeTimeLimit(suite, suite.scenes[1], 6.0), std::optional<double>(30.0));
  EXPECT_EQ(EpisodeTimeLimit(suite, suite.scenes[2], 6.0), std::optional<double>(7.0));
  // A flat suite limit is taken when an entry's factor has no reference time.
  Suite flat = suite;
  flat.time_limit_factor.reset();
  flat.time_limit_s = 4.0;
  EXPECT_EQ(EpisodeTimeLimit(flat, flat.scenes[1], std::nullopt), std::optional<double>(4.0));
  EXPECT_EQ(EpisodeTimeLimit(flat, flat.scenes[0], 6.0), std::optional<double>(4.0));
}

TEST(SuiteExpansion, IsDeterministicAndSeedsComeFromTheKey) {
  const auto dir = SuiteTempDir();
  WriteSmallScenes(dir);
  const Suite suite = ParseIn(dir, SmallSuiteText());
  const std::vector<SuiteEpisode> a = ExpandSuite(suite);
  const std::vector<SuiteEpisode> b = ExpandSuite(ParseIn(dir, SmallSuiteText()));
  ASSERT_EQ(a.size(), 16u);
  ASSERT_EQ(a.size(), b.size());
  std::set<std::string> keys;
  std::set<std::uint64_t> seeds;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].index, i);
    EXPECT_EQ(a[i].key, b[i].key);
    EXPECT_EQ(a[i].seed, b[i].seed);
    // The seed is a function of the suite seed and the key alone: not of the position, the
    // thread or the other episodes.
    EXPECT_EQ(a[i].seed, EpisodeSeed(suite.seed, a[i].key));
    keys.insert(a[i].key);
    seeds.insert(a[i].seed);
  }
  EXPECT_EQ(keys.size(), a.size());
  EXPECT_EQ(seeds.size(), a.size());
  // Canonical order: scene, variant, avoider, repetition.
  EXPECT_EQ(a[0].key, "open.yaml|pf|clean|0");
  EXPECT_EQ(a[1].key, "open.yaml|pf|clean|1");
  EXPECT_EQ(a[2].key, "open.yaml|pf_strong|clean|0");
  EXPECT_EQ(a[4].key, "open.yaml|pf|noisy|0");
  EXPECT_EQ(a[8].key, "post.yaml|pf|clean|0");
  EXPECT_NE(EpisodeSeed(1, "k"), EpisodeSeed(2, "k"));
  EXPECT_LT(EpisodeSeed(1, "k"), 1ULL << 53);
}

}  // namespace
}  // namespace oabench
