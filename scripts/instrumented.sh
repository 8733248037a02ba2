# Sourced by scripts/sanitize and scripts/fuzz: the one instrumented build both use.
# build-instrumented/: clang, Debug (asserts on), -O1, AddressSanitizer + UndefinedBehaviorSanitizer
# on every target, libFuzzer's edge counters in every library (CMake options OABENCH_SANITIZE and
# OABENCH_FUZZ; see CMakeLists.txt). scripts/fuzz builds the libraries and the fuzz programs in it,
# scripts/sanitize the test programs on the same libraries, so no library is compiled twice.
# Benchmarks are not tests: they stay out of this build.

instrumented_dir=build-instrumented

# Leak reports stay on; scripts/sanitize.supp silences only known leaks in Debian's libraries.
# Exported for the build too: gtest_discover_tests runs every test program at build time.
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitize.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

# Configures build-instrumented/ once; fails with a message when clang is missing.
configure_instrumented() {
  if ! command -v clang++ >/dev/null; then
    echo "$1: clang++ not found; the instrumented build needs clang (scripts/setup installs" \
      "clang and libclang-rt-14-dev)" >&2
    return 1
  fi
  if [ ! -f "$instrumented_dir/CMakeCache.txt" ]; then
    cmake -S . -B "$instrumented_dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
      -DOABENCH_SANITIZE=ON -DOABENCH_FUZZ=ON -DOABENCH_BUILD_BENCHMARKS=OFF >/dev/null
  fi
}

# Builds the given targets (none: all) quietly into $instrumented_dir/build-<what>.log; on failure
# prints the log's end. $1 names the calling script for messages.
build_instrumented() {
  local caller="$1" what="$2"
  shift 2
  local log="$instrumented_dir/build-$what.log" start
  start=$(date +%s)
  if ! cmake --build "$instrumented_dir" -j"${OABENCH_JOBS:-$(nproc)}" "$@" >"$log" 2>&1; then
    tail -n 80 "$log" >&2
    echo "$caller: the instrumented build ($what) failed; full log in $log" >&2
    return 1
  fi
  echo "$caller: built $what in $instrumented_dir in $(($(date +%s) - start)) s" >&2
}
