# Pure computation on plain data: links Eigen only (never Bullet, FCL or OMPL), so its tests
# need no simulator.
file(GLOB OABENCH_ORM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/orm/*.cc)
add_library(oabench_algorithms
  avoider.cc
  motion_law.cc
  obstacle_distance.cc
  parameters.cc
  registry.cc
  potential_field/potential_field_avoider.cc
  straight/straight_avoider.cc
  vfh3d/direction_selection.cc
  vfh3d/polar_grid.cc
  vfh3d/primary_histogram.cc
  vfh3d/sector_points.cc
  vfh3d/vfh3d_avoider.cc
  ${OABENCH_ORM_SOURCES}
)
target_include_directories(oabench_algorithms PUBLIC ${PROJECT_SOURCE_DIR})
# vfh3d's per-row loop takes a square root of a clamped, non-negative value: without errno the
# compiler may vectorise it (with errno every sqrt keeps a branch to the libm call).
set_source_files_properties(vfh3d/primary_histogram.cc PROPERTIES COMPILE_OPTIONS -fno-math-errno)
target_link_libraries(oabench_algorithms PUBLIC Eigen3::Eigen)

# MRPT's holonomic methods (ND, VFF) as published peers, behind the Avoider interface. MRPT
# itself runs in a module loaded on first use (mrpt/holonomic_engine.h says why); the adapters
# are plain code here, and the rest of the tree sees OABENCH_HAVE_MRPT only.
option(OABENCH_WITH_MRPT "Build the mrpt_nd and mrpt_vff avoiders (needs libmrpt-nav-dev)" ON)
if(OABENCH_WITH_MRPT)
  find_package(mrpt-nav QUIET)
  if(mrpt-nav_FOUND)
    add_library(oabench_mrpt_engine MODULE mrpt/mrpt_engine_module.cc)
    target_include_directories(oabench_mrpt_engine PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(oabench_mrpt_engine PRIVATE mrpt::nav)
    target_sources(oabench_algorithms PRIVATE
      mrpt/adapter_parameters.cc
      mrpt/engine_loader.cc
      mrpt/holonomic_bridge.cc
      mrpt/horizontal_scan.cc
      mrpt/mrpt_nd_avoider.cc
      mrpt/mrpt_vff_avoider.cc
      mrpt/vertical_clearance.cc
      mrpt/vertical_component.cc
    )
    set_source_files_properties(mrpt/engine_loader.cc PROPERTIES
      COMPILE_DEFINITIONS "OABENCH_MRPT_ENGINE_PATH=\"$<TARGET_FILE:oabench_mrpt_engine>\"")
    target_link_libraries(oabench_algorithms PRIVATE ${CMAKE_DL_LIBS})
    # Every program that can make an MRPT avoider needs the module built.
    add_dependencies(oabench_algorithms oabench_mrpt_engine)
    target_compile_definitions(oabench_algorithms PUBLIC OABENCH_HAVE_MRPT=1)
  else()
    message(STATUS "oabench: mrpt-nav not found; mrpt_nd and mrpt_vff are not built")
  endif()
endif()
