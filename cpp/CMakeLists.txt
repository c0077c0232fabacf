add_library(snakeplan
  src/status.cpp
  src/manipulator.cpp
  src/bezier.cpp
  src/guide_path.cpp
  src/placement.cpp
  src/joint_commands.cpp
  src/kinematics.cpp
  src/motion.cpp
)
add_library(snakeplan::snakeplan ALIAS snakeplan)
set_target_properties(snakeplan PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(snakeplan PUBLIC cxx_std_17)
target_include_directories(snakeplan PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(snakeplan PUBLIC Eigen3::Eigen fcl PRIVATE OpenMP::OpenMP_CXX)
target_compile_options(snakeplan PRIVATE -Wall -Wextra -Wpedantic)
