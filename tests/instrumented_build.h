// How many random inputs a test over many seeded random inputs draws in this build.
//
// The sanitized and fuzzing builds (scripts/sanitize, scripts/fuzz; CMake options
// OABENCH_SANITIZE and OABENCH_FUZZ) run the code 5 to 20 times slower than Release. There these
// tests look for memory errors and undefined behaviour on the first tenth of the same seeded
// input sequence; what each test claims (a rate, an agreement, bit-identical results) is
// asserted over the full count in the Release build's ctest (scripts/test).

#ifndef OABENCH_TESTS_INSTRUMENTED_BUILD_H_
#define OABENCH_TESTS_INSTRUMENTED_BUILD_H_

namespace oabench::testing {

#ifdef OABENCH_INSTRUMENTED_BUILD
inline constexpr bool kInstrumentedBuild = true;
#else
inline constexpr bool kInstrumentedBuild = false;
#endif

// `release_count` in Release, a tenth of it in an instrumented build.
constexpr int InputCountForThisBuild(int release_count) {
  return kInstrumentedBuild ? release_count / 10 : release_count;
}

}  // namespace oabench::testing

#endif  // OABENCH_TESTS_INSTRUMENTED_BUILD_H_
