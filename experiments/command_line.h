#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "algorithms/parameters.h"

namespace oabench {

// Reads a subcommand's arguments left to right. Errors are InputErrors that name the flag and
// end with "see --help", so the front end exits 2 with a message that says what to do.
class ArgumentReader {
 public:
  ArgumentReader(std::string_view command, std::vector<std::string> arguments);

  bool done() const { return next_ >= arguments_.size(); }
  // The next argument, consumed.
  std::string Take();
  // The value after `flag` (which was just taken); throws when missing or empty, and when the
  // flag was given before (a second --out would silently win).
  std::string TakeValue(std::string_view flag);
  double TakeDouble(std::string_view flag);
  // The KEY=VALUE after `flag` (--set, which repeats), appended to `into`; a key already there is
  // an error (the second value would silently win).
  void TakeAssignment(std::string_view flag, ParameterAssignments* into);
  std::uint64_t TakeUnsigned(std::string_view flag);
  // The same within [min, max]: text and range errors alike say "expected a whole number in
  // [min, max], got 'TEXT'".
  std::uint64_t TakeUnsigned(std::string_view flag, std::uint64_t min, std::uint64_t max);

  // Throws an InputError for this command: "oabench COMMAND: MESSAGE (see oabench COMMAND --help)".
  [[noreturn]] void Fail(const std::string& message) const;
  // "expected one of the options of `oabench CMD --help`, got 'FLAG'".
  [[noreturn]] void FailUnknownOption(const std::string& flag) const;
  // "expected WHAT, got none" (a required argument that was not given).
  [[noreturn]] void FailMissing(const std::string& what) const;

 private:
  std::string command_;
  std::vector<std::string> arguments_;
  size_t next_ = 0;
  // The value after `flag`, neither missing nor empty (TakeValue without the once-only rule).
  std::string TakeAnyValue(std::string_view flag);
  std::set<std::string, std::less<>> given_;  // the flags TakeValue() has read
};

}  // namespace oabench
