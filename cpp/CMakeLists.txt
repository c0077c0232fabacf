add_library(snakeplan
  src/status.cpp
  src/manipulator.cpp
  src/bezier.cpp
  src/bezier_batch.cpp
  src/containment_avx2.cpp
  src/guide_path.cpp
  src/placement.cpp
  src/placement_motion.cpp
  src/placement_motion_avx2.cpp
  src/joint_commands.cpp
  src/kinematics.cpp
  src/motion.cpp
  src/joint_trajectory.cpp
  src/timing.cpp
  src/timed_tracker.cpp
  src/tank.cpp
  src/obstacles.cpp
  src/paper_obstacles.cpp
  src/distance.cpp
  src/collision_world.cpp
  src/triangle_ray_tree.cpp
  src/triangle_distance_tree.cpp
  src/mesh_distance_field.cpp
  src/triangle_tree.cpp
  src/evaluation.cpp
  src/evaluation_scan.cpp
  src/evaluation_clearance.cpp
  src/evaluation_split.cpp
  src/infeasibility_reason.cpp
  src/blockers.cpp
  src/pso_options.cpp
  src/pso.cpp
  src/work_team.cpp
  src/affine_map.cpp
  src/chain_target.cpp
  src/target_chain_map.cpp
  src/planner_seeds.cpp
  src/route_search.cpp
  src/last_rung.cpp
  src/via_points.cpp
  src/multi_start.cpp
  src/planner.cpp
  src/tracker.cpp
)
add_library(snakeplan::snakeplan ALIAS snakeplan)
set_target_properties(snakeplan PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(snakeplan PUBLIC cxx_std_17)
target_include_directories(snakeplan PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(snakeplan PUBLIC Eigen3::Eigen PRIVATE fcl OpenMP::OpenMP_CXX Threads::Threads)
target_compile_options(snakeplan PRIVATE -Wall -Wextra -Wpedantic)

# Install rules: headers, the library and a CMake package (find_package(snakeplan) ->
# snakeplan::snakeplan). Off in the Python wheel (pyproject.toml sets SNAKEPLAN_INSTALL=OFF).
if(SNAKEPLAN_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  set(SNAKEPLAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/snakeplan)
  install(TARGETS snakeplan EXPORT snakeplanTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY include/snakeplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
  install(EXPORT snakeplanTargets NAMESPACE snakeplan:: DESTINATION ${SNAKEPLAN_CMAKE_DIR})
  configure_package_config_file(cmake/snakeplanConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/snakeplanConfig.cmake INSTALL_DESTINATION ${SNAKEPLAN_CMAKE_DIR})
  # 0.x: only the same minor version is API compatible.
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/snakeplanConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/snakeplanConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/snakeplanConfigVersion.cmake
    DESTINATION ${SNAKEPLAN_CMAKE_DIR})
endif()
