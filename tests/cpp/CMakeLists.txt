find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per topic; every binary links the engine and GoogleTest's main.
function(snakeplan_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE snakeplan::snakeplan GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

snakeplan_add_test(test_bezier test_bezier.cpp)
snakeplan_add_test(test_guide_path test_guide_path.cpp)
snakeplan_add_test(test_placement test_placement.cpp)
snakeplan_add_test(test_kinematics test_kinematics.cpp)
snakeplan_add_test(test_bad_input_core test_bad_input_core.cpp)
