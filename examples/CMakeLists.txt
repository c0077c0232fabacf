# The C++ examples, built as a separate project against an installed snakeplan:
#   cmake --install <build> --prefix <prefix>
#   cmake -S examples -B <dir> -DCMAKE_PREFIX_PATH=<prefix> && cmake --build <dir>
cmake_minimum_required(VERSION 3.21...3.31)
project(snakeplan_examples LANGUAGES CXX)

find_package(snakeplan 0.1 REQUIRED)

foreach(example 01_place_arm 02_plan_paper_case 03_tracker_loop 04_timed_loop)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE snakeplan::snakeplan)
endforeach()
