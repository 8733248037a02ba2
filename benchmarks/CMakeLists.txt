# Google Benchmark programs; every *_bench.cc here is one program. Figures go in the README,
# never into test assertions.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE oabench_experiments oabench_bullet fcl benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE OABENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# The machine's yardstick (MRPT's ND called directly) needs MRPT's headers; without MRPT it is
# not built.
find_package(mrpt-nav QUIET)
if(mrpt-nav_FOUND)
  target_link_libraries(mrpt_nd_reference_bench PRIVATE mrpt::nav)
else()
  set_target_properties(mrpt_nd_reference_bench PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
