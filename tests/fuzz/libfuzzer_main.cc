// The libFuzzer driver of one target; CMake compiles it once per target with
// OABENCH_FUZZ_ENTRY set to that target's entry function (fuzz_entries.h).
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string error = oabench::fuzz::OABENCH_FUZZ_ENTRY(oabench::fuzz::Bytes(data, size));
  if (!error.empty()) {
    // Aborting makes libFuzzer keep the input as a crash (scripts/fuzz files it as a regression).
    std::fprintf(stderr, "oabench fuzz contract broken: %s\n", error.c_str());
    std::abort();
  }
  return 0;
}
