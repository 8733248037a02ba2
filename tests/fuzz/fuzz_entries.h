#pragma once

// The entry functions of the fuzz targets. Each takes arbitrary bytes, runs one public API on
// them and checks its documented contract; it returns "" when the contract held and otherwise
// says what broke. libfuzzer_main.cc aborts on a non-empty answer (so libFuzzer keeps the input);
// corpus_replay_test.cc runs every kept input through the same functions in ordinary ctest.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace oabench::fuzz {

using Bytes = std::span<const std::uint8_t>;

// OrmAvoider: parameters, robot limits, a goal and 1-4 steps of points decoded from the bytes
// (orm_step_entry.cc documents the encoding).
std::string OrmStepEntry(Bytes bytes);
// ParseScene on the bytes as YAML text; mesh paths resolve in tests/data.
std::string SceneParserEntry(Bytes bytes);
// ParseSuite on the bytes as YAML text; scene paths resolve against the repository root.
std::string SuiteParserEntry(Bytes bytes);

struct FuzzTarget {
  std::string_view name;  // also the corpus folder: tests/fuzz/corpus/<name>/
  std::string (*entry)(Bytes);
};
inline constexpr FuzzTarget kFuzzTargets[] = {
    {"orm_step", &OrmStepEntry},
    {"scene_parser", &SceneParserEntry},
    {"suite_parser", &SuiteParserEntry},
};

// For the parser entries: "" when `message` is a proper InputError message for a file named
// `file` ("file:line:column: key: what", non-empty parts), else what is wrong with it.
std::string CheckInputErrorMessage(std::string_view message, std::string_view file);

}  // namespace oabench::fuzz
