# Wires scenes, avoiders and metrics together; the `oabench` command.
add_library(oabench_experiments
  atomic_file.cc
  claims_table.cc
  command_line.cc
  decision_data.cc
  episode_command.cc
  episode_recording.cc
  episode_report.cc
  episode_runner.cc
  json_writer.cc
  list_command.cc
  merge_command.cc
  plan_command.cc
  python_plot.cc
  recording_replay.cc
  replay_command.cc
  run_command.cc
  scene_geometry_json.cc
  step_command.cc
  suite.cc
  suite_claims.cc
  suite_outputs.cc
  suite_results.cc
  suite_runner.cc
  suite_timings.cc
  summary.cc
  trace_writer.cc
)
target_link_libraries(oabench_experiments PUBLIC oabench_environments oabench_metrics)
target_compile_definitions(oabench_experiments PUBLIC OABENCH_VERSION="${PROJECT_VERSION}")
# Suites: yaml-cpp for the suite files (environments/yaml_fields.h), threads for the runner, and
# the plot script `oabench run` calls at the end.
find_package(Threads REQUIRED)
target_link_libraries(oabench_experiments PRIVATE yaml-cpp Threads::Threads)
target_compile_definitions(oabench_experiments PRIVATE
  OABENCH_PLOTS_DIR="${PROJECT_SOURCE_DIR}/experiments/plots")
# Recordings (`oabench episode --record`, experiments/RECORDING.md) are zlib streams.
find_package(ZLIB REQUIRED)
target_link_libraries(oabench_experiments PRIVATE ZLIB::ZLIB)

add_executable(oabench oabench_main.cc)
target_link_libraries(oabench PRIVATE oabench_experiments)
# build/oabench, where the ./oabench wrapper looks for it.
set_target_properties(oabench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
