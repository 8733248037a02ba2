# One GoogleTest program per area; every *_test.cc in the area's folder belongs to it.
function(oabench_test_program name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE OABENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The headers nearly every test file parses, parsed once for all test programs (the first one
  # compiles them): the test files' compile time fell by a fifth in Release and by two fifths in
  # the sanitized build (2026-12-17). Each file still includes what it uses. Reuse needs the same
  # definitions: experiments_test's extra OABENCH_BINARY appears in no precompiled header, and
  # -Winvalid-pch would report a compiler refusing the header.
  if(NOT TARGET algorithms_test OR name STREQUAL "algorithms_test")
    target_precompile_headers(${name} PRIVATE
      <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <cmath> <filesystem> <random> <string> <vector>)
  else()
    target_precompile_headers(${name} REUSE_FROM algorithms_test)
  endif()
  target_compile_options(${name} PRIVATE -Winvalid-pch)
  # Reference plans that tests compute are cached inside the build, not in the home folder.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES ENVIRONMENT "OABENCH_PLAN_CACHE=${CMAKE_BINARY_DIR}/plan-cache")
endfunction()

oabench_test_program(algorithms_test algorithms oabench_algorithms)
oabench_test_program(orm_test orm oabench_algorithms)
oabench_test_program(environments_test environments oabench_environments oabench_bullet fcl)
oabench_test_program(metrics_test metrics oabench_metrics)
oabench_test_program(experiments_test experiments oabench_experiments)
# The fuzz targets' entry functions on every kept corpus input (tests/fuzz/README.md).
add_subdirectory(fuzz)
oabench_test_program(fuzz_test fuzz oabench_fuzz_entries)

# The command-line tests run the real binary.
if(TARGET experiments_test)
  add_dependencies(experiments_test oabench)
  target_compile_definitions(experiments_test PRIVATE OABENCH_BINARY="$<TARGET_FILE:oabench>")
endif()
