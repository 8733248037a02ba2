#include "experiments/command_line.h"

#include <charconv>
#include <cmath>
#include <optional>

#include "algorithms/input_error.h"

namespace oabench {

namespace {

// `text` as a whole number >= 0 (digits only, within 64 bits), or none.
std::optional<std::uint64_t> WholeNumber(const std::string& text) {
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

ArgumentReader::ArgumentReader(std::string_view command, std::vector<std::string> arguments)
    : command_(command), arguments_(std::move(arguments)) {}

void ArgumentReader::Fail(const std::string& message) const {
  throw InputError("oabench " + command_ + ": " + message + " (see oabench " + command_ +
                   " --help)");
}

void ArgumentReader::FailUnknownOption(const std::string& flag) const {
  Fail("expected one of the options `oabench " + command_ + " --help` lists, got '" + flag + "'");
}

void ArgumentReader::FailMissing(const std::string& what) const {
  Fail("expected " + what + ", got none");
}

std::string ArgumentReader::Take() { return arguments_.at(next_++); }

std::string ArgumentReader::TakeAnyValue(std::string_view flag) {
  if (done()) Fail(std::string(flag) + ": expected a value after it, got the end of the line");
  // No flag takes an empty value: `--out ""` would quietly mean the default folder, `--trace ""`
  // no file at all.
  std::string value = Take();
  if (value.empty()) Fail(std::string(flag) + ": expected a value after it, got an empty one");
  return value;
}

std::string ArgumentReader::TakeValue(std::string_view flag) {
  std::string value = TakeAnyValue(flag);
  if (!given_.emplace(flag).second) {
    Fail(std::string(flag) + ": expected it at most once, got it twice");
  }
  return value;
}

void ArgumentReader::TakeAssignment(std::string_view flag, ParameterAssignments* into) {
  auto assignment = ParseAssignment(TakeAnyValue(flag));
  for (const auto& [key, unused] : *into) {
    if (key == assignment.first) {
      Fail(std::string(flag) + " " + key + ": expected each key once, got it twice");
    }
  }
  into->push_back(std::move(assignment));
}

double ArgumentReader::TakeDouble(std::string_view flag) {
  const std::string text = TakeValue(flag);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value)) {
    Fail(std::string(flag) + ": expected a number, got '" + text + "'");
  }
  return value;
}

std::uint64_t ArgumentReader::TakeUnsigned(std::string_view flag) {
  const std::string text = TakeValue(flag);
  const std::optional<std::uint64_t> value = WholeNumber(text);
  if (!value) Fail(std::string(flag) + ": expected a whole number >= 0, got '" + text + "'");
  return *value;
}

std::uint64_t ArgumentReader::TakeUnsigned(std::string_view flag, std::uint64_t min,
                                           std::uint64_t max) {
  const std::string text = TakeValue(flag);
  const std::optional<std::uint64_t> value = WholeNumber(text);
  if (!value || *value < min || *value > max) {
    Fail(std::string(flag) + ": expected a whole number in [" + std::to_string(min) + ", " +
         std::to_string(max) + "], got '" + text + "'");
  }
  return *value;
}

}  // namespace oabench
