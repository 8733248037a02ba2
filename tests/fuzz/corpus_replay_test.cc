// Every kept fuzz input (tests/fuzz/corpus/<target>/, its regressions/ included) through the
// same entry functions the libFuzzer programs run, in an ordinary build: a crash input found
// once keeps failing here until the bug is fixed, without clang or libFuzzer.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <ostream>
#include <vector>

#include "algorithms/orm/orm_avoider.h"
#include "tests/fuzz/fuzz_entries.h"

namespace oabench::fuzz {
namespace {

std::vector<std::filesystem::path> CorpusFiles(std::string_view target) {
  const std::filesystem::path dir =
      std::filesystem::path(OABENCH_SOURCE_DIR) / "tests/fuzz/corpus" / target;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().filename() != "README.md") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::uint8_t> ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class CorpusReplay : public ::testing::TestWithParam<FuzzTarget> {};

}  // namespace

// GoogleTest prints the parameter by its name rather than as raw bytes.
void PrintTo(const FuzzTarget& target, std::ostream* out) { *out << target.name; }

namespace {

TEST_P(CorpusReplay, EveryKeptInputKeepsTheContract) {
  const std::vector<std::filesystem::path> files = CorpusFiles(GetParam().name);
  // A seed corpus of a few valid and near-valid inputs per target is kept in the repository.
  EXPECT_GE(files.size(), 3u) << "corpus of " << GetParam().name;
  for (const std::filesystem::path& file : files) {
    const std::vector<std::uint8_t> bytes = ReadBytes(file);
    // Named before the run: a sanitizer report ends the program before any EXPECT could.
    std::cerr << "replaying " << file.string() << std::endl;
    EXPECT_EQ(GetParam().entry(bytes), "") << file.string();
  }
}

INSTANTIATE_TEST_SUITE_P(EveryFuzzTarget, CorpusReplay, ::testing::ValuesIn(kFuzzTargets),
                         [](const auto& info) { return std::string(info.param.name); });

// The message check the parser targets rely on accepts the documented form and nothing less.
TEST(CheckInputErrorMessage, AcceptsFileLineColumnKeyWhatOnly) {
  EXPECT_EQ(CheckInputErrorMessage("a.yaml:3:14: goal.position: expected 3 numbers", "a.yaml"), "");
  EXPECT_EQ(CheckInputErrorMessage("a.yaml:0:0: (file): expected a file", "a.yaml"), "");
  EXPECT_NE(CheckInputErrorMessage("", "a.yaml"), "");
  EXPECT_NE(CheckInputErrorMessage("b.yaml:3:14: key: what", "a.yaml"), "");
  EXPECT_NE(CheckInputErrorMessage("a.yaml:3: key: what", "a.yaml"), "");
  EXPECT_NE(CheckInputErrorMessage("a.yaml:x:1: key: what", "a.yaml"), "");
  EXPECT_NE(CheckInputErrorMessage("a.yaml:3:14: expected 3 numbers", "a.yaml"), "");
  EXPECT_NE(CheckInputErrorMessage("a.yaml:3:14: key: ", "a.yaml"), "");
}

// The ORM target's decoder reaches the contract checks: a plain input steps without complaint,
// and a non-finite goal is rejected by Step() as documented (not reported as a broken contract).
TEST(OrmStepEntry, PlainInputAndNonFiniteGoalKeepTheContract) {
  // flags 0: one step, in-range parameters and limits; then zeros (a goal at the centre).
  const std::vector<std::uint8_t> zeros(64, 0);
  EXPECT_EQ(OrmStepEntry(zeros), "");
  std::vector<std::uint8_t> nan_goal(64, 0);
  // After the flags: 2 bytes per parameter, 2 per robot limit, then the goal's first
  // coordinate, whose kind byte 170 is NaN.
  const std::size_t parameters = OrmAvoider::Parameters().Describe().specs().size();
  nan_goal[1 + 2 * parameters + 2 * 3] = 170;
  EXPECT_EQ(OrmStepEntry(nan_goal), "");
}

}  // namespace
}  // namespace oabench::fuzz
