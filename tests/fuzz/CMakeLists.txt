# Fuzzing (issue 7). The entry functions are an ordinary library: the corpus replay test
# (fuzz_test, in every build) and the libFuzzer programs (OABENCH_FUZZ builds only, scripts/fuzz)
# run the same code.
add_library(oabench_fuzz_entries STATIC orm_step_entry.cc parser_entries.cc)
target_link_libraries(oabench_fuzz_entries PUBLIC oabench_experiments)
target_compile_definitions(oabench_fuzz_entries PRIVATE OABENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(OABENCH_FUZZ)
  # Comparison tracing where the input is decoded, on top of every library's edge counters.
  target_compile_options(oabench_fuzz_entries PRIVATE -fsanitize=fuzzer-no-link)
  set(OABENCH_FUZZ_TARGETS)
  foreach(target orm_step:OrmStepEntry scene_parser:SceneParserEntry
                 suite_parser:SuiteParserEntry)
    string(REPLACE ":" ";" pair ${target})
    list(GET pair 0 name)
    list(GET pair 1 entry)
    add_executable(${name}_fuzz libfuzzer_main.cc)
    target_compile_definitions(${name}_fuzz PRIVATE OABENCH_FUZZ_ENTRY=${entry})
    target_link_libraries(${name}_fuzz PRIVATE oabench_fuzz_entries)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    set_target_properties(${name}_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    list(APPEND OABENCH_FUZZ_TARGETS ${name}_fuzz)
  endforeach()
  # `cmake --build build-instrumented --target fuzz` builds the three programs and what they
  # link only.
  add_custom_target(fuzz DEPENDS ${OABENCH_FUZZ_TARGETS})
endif()
