#include "algorithms/parameters.h"

#include <gtest/gtest.h>

#include "algorithms/input_error.h"
#include "algorithms/registry.h"

namespace oabench {
namespace {

struct ExampleParameters {
  double gain = 1.5;
  double cells = 4;
  ParameterTable Describe() {
    ParameterTable table;
    table.Real("gain", &gain, 0.0, 10.0, "a gain");
    table.Integer("cells", &cells, 1, 100, "a count");
    return table;
  }
};

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ParameterTable, SetsAValueInRange) {
  ExampleParameters p;
  p.Describe().Set("gain", "2.25");
  EXPECT_DOUBLE_EQ(p.gain, 2.25);
  p.Describe().Set("cells", "7");
  EXPECT_DOUBLE_EQ(p.cells, 7);
}

TEST(ParameterTable, UnknownKeyNamesItAndTheValidOnes) {
  ExampleParameters p;
  const std::string message = ErrorOf([&] { p.Describe().Set("gian", "1"); });
  EXPECT_NE(message.find("unknown parameter 'gian'"), std::string::npos) << message;
  EXPECT_NE(message.find("gain, cells"), std::string::npos) << message;
}

TEST(ParameterTable, OutOfRangeNamesKeyAndRange) {
  ExampleParameters p;
  const std::string message = ErrorOf([&] { p.Describe().Set("gain", "11"); });
  EXPECT_EQ(message, "parameter 'gain': expected a number in [0, 10], got 11");
  EXPECT_DOUBLE_EQ(p.gain, 1.5) << "a rejected value must not be stored";
}

TEST(ParameterTable, RejectsTextNanAndFractionsForIntegers) {
  ExampleParameters p;
  EXPECT_NE(ErrorOf([&] { p.Describe().Set("gain", "fast"); }).find("got 'fast'"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { p.Describe().Set("gain", "nan"); }).find("expected a number"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { p.Describe().Set("gain", "1.0x"); }).find("got '1.0x'"),
            std::string::npos);
  EXPECT_EQ(ErrorOf([&] { p.Describe().Set("cells", "2.5"); }),
            "parameter 'cells': expected a whole number in [1, 100], got 2.5");
}

TEST(ParameterTable, CheckRangesNamesTheOwner) {
  ExampleParameters p;
  p.gain = -1;
  EXPECT_EQ(ErrorOf([&] { CheckParameterRanges(p, "example"); }),
            "example: parameter 'gain': expected a number in [0, 10], got -1");
}

TEST(ParseAssignment, SplitsAtTheFirstEquals) {
  EXPECT_EQ(ParseAssignment("a=b=c"), (std::pair<std::string, std::string>{"a", "b=c"}));
  EXPECT_NE(ErrorOf([] { ParseAssignment("novalue"); }).find("expected KEY=VALUE"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseAssignment("=3"); }).find("expected KEY=VALUE"), std::string::npos);
}

TEST(Registry, UnknownAvoiderListsTheRegisteredOnes) {
  const std::string message = ErrorOf([] { CreateAvoider("nope"); });
  EXPECT_NE(message.find("unknown avoider 'nope'"), std::string::npos) << message;
  EXPECT_NE(message.find("straight"), std::string::npos) << message;
}

TEST(Registry, IsAlphabeticalAndNamesMatchTheAvoiders) {
  const auto entries = AvoiderRegistry();
  ASSERT_FALSE(entries.empty());
  for (size_t k = 1; k < entries.size(); ++k) EXPECT_LT(entries[k - 1].name, entries[k].name);
  for (const AvoiderEntry& entry : entries) {
    EXPECT_EQ(CreateAvoider(entry.name)->name(), entry.name);
  }
}

TEST(Registry, UnknownParameterOfAnAvoiderIsRejected) {
  const std::string message = ErrorOf([] { CreateAvoider("straight", {{"speed", "1"}}); });
  EXPECT_NE(message.find("unknown parameter 'speed'"), std::string::npos) << message;
  // Named, since on a command line the --set flags may stand far from --avoider.
  EXPECT_EQ(message.rfind("avoider 'straight': ", 0), 0u) << message;
}

}  // namespace
}  // namespace oabench
