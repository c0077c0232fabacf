cmake_minimum_required(VERSION 3.21...3.31)
project(snakeplan VERSION 0.1.0 DESCRIPTION "Path planning for super-redundant snake-arm manipulators" LANGUAGES CXX)

option(SNAKEPLAN_BUILD_TESTS "Build the C++ tests (registered with ctest)" ${PROJECT_IS_TOP_LEVEL})
option(SNAKEPLAN_BUILD_PYTHON "Build the pybind11 module snakeplan._core" OFF)
option(SNAKEPLAN_BUILD_BENCHMARKS "Build the C++ benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(SNAKEPLAN_INSTALL "Generate install rules for the C++ package" ${PROJECT_IS_TOP_LEVEL})
option(SNAKEPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(SNAKEPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)

add_subdirectory(cpp)

if(SNAKEPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()

if(SNAKEPLAN_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()

if(SNAKEPLAN_BUILD_PYTHON)
  add_subdirectory(cpp/bindings)
endif()
