find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

# The only code that knows Python. One bind_*.cpp per engine topic, joined in module.cpp.
pybind11_add_module(_core MODULE
  module.cpp
  bind_geometry.cpp
  bind_world.cpp
  bind_tracker.cpp
  bind_planner.cpp
  bind_motion.cpp
  bind_inspection.cpp
  bind_route.cpp
)
target_link_libraries(_core PRIVATE snakeplan::snakeplan)
target_compile_definitions(_core PRIVATE SNAKEPLAN_VERSION="${PROJECT_VERSION}")
install(TARGETS _core LIBRARY DESTINATION snakeplan)
