cmake_minimum_required(VERSION 3.22)
project(oabench VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

option(OABENCH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(OABENCH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The instrumented build (scripts/sanitize and scripts/fuzz share it, in build-instrumented/):
# AddressSanitizer and UndefinedBehaviorSanitizer on every target; UB aborts (no recovery) so
# that it fails the test that hit it instead of scrolling past.
option(OABENCH_SANITIZE "Build everything with AddressSanitizer + UBSan (scripts/sanitize)" OFF)
option(OABENCH_FUZZ
  "Also build the libFuzzer targets of tests/fuzz (implies OABENCH_SANITIZE; needs clang++)" OFF)
if(OABENCH_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR
    "OABENCH_FUZZ=ON needs clang (libFuzzer ships with it), but the C++ compiler is "
    "${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}). Configure a fresh build folder with "
    "-DCMAKE_CXX_COMPILER=clang++ (Debian: clang and libclang-rt-14-dev), or run scripts/fuzz.")
endif()
if(OABENCH_SANITIZE OR OABENCH_FUZZ)
  # -O1 keeps the sanitized suite fast enough to run whole; frame pointers give full stacks, and
  # line tables (-g1) give their file:line at a fraction of full debug information's build time.
  # float-cast-overflow (a double too large for the integer it is cast to, NaN included) is in
  # clang's `undefined` but not gcc's: named so that both compilers catch it.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow
    -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
  # Tests over many random inputs draw a tenth of them here (tests/instrumented_build.h).
  add_compile_definitions(OABENCH_INSTRUMENTED_BUILD)
endif()
if(OABENCH_FUZZ)
  # libFuzzer's feedback: edge counters in every library. Only counters, so that the sanitized
  # tests can run in this same build at nearly the speed of a sanitized build without them (all
  # of -fsanitize=fuzzer-no-link, comparison tracing included, made the ORM's statistical tests
  # several times slower); the fuzz entry functions add comparison tracing
  # (tests/fuzz/CMakeLists.txt). The sanitizer runtime defines the counters' hooks for the
  # programs that do not link libFuzzer.
  add_compile_options(-fsanitize-coverage=inline-8bit-counters,pc-table)
endif()

# Every dependency is a Debian package that scripts/setup installs; nothing is vendored or
# downloaded at build time.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
find_package(assimp REQUIRED)
# Debian ships a double-precision build of Bullet beside the single-precision one; ranges are
# compared to 1e-6 m, so the simulator uses the double build.
find_package(Bullet REQUIRED CONFIGS BulletConfig-float64.cmake)
add_library(oabench_bullet INTERFACE)
target_include_directories(oabench_bullet SYSTEM INTERFACE /usr/include/bullet)
target_compile_definitions(oabench_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
target_link_libraries(oabench_bullet INTERFACE BulletCollision-float64 LinearMath-float64)
add_library(oabench_ompl INTERFACE)
target_include_directories(oabench_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(oabench_ompl INTERFACE ${OMPL_LIBRARIES})

add_subdirectory(algorithms)
add_subdirectory(environments)
add_subdirectory(metrics)
add_subdirectory(experiments)

if(OABENCH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OABENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
