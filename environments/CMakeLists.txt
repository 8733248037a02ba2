# The simulator: scenes, Bullet (sensing), FCL (collision and clearance), OMPL (reference paths).
find_package(ZLIB REQUIRED)
add_library(oabench_environments
  barn_import.cc
  bullet_world.cc
  collision_world.cc
  generators/bent_tube_generator.cc
  generators/doorways_generator.cc
  generators/forest_generator.cc
  generators/generator_support.cc
  generators/pillar_maze_generator.cc
  generators/room_generator.cc
  generators/u_trap_generator.cc
  mesh_loader.cc
  plan_cache.cc
  range_sensor.cc
  reference_planner.cc
  robot_motion.cc
  rotation_from_to.cc
  scene.cc
  scene_loader.cc
  sensor_faults.cc
  scene_source.cc
)
target_link_libraries(oabench_environments
  PUBLIC oabench_algorithms
  PRIVATE oabench_bullet oabench_ompl fcl yaml-cpp assimp::assimp ZLIB::ZLIB)
# The BARN data is read from the repository's data/barn unless OABENCH_BARN_DIR says otherwise.
set_source_files_properties(barn_import.cc PROPERTIES
  COMPILE_DEFINITIONS "OABENCH_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
