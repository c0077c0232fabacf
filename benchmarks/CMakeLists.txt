# C++ benchmarks: they print their figures; run them by hand (not registered with ctest).
function(snakeplan_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE snakeplan::snakeplan)
endfunction()

snakeplan_add_benchmark(bench_evaluation bench_evaluation.cpp)
snakeplan_add_benchmark(bench_tracker bench_tracker.cpp)
snakeplan_add_benchmark(bench_threads bench_threads.cpp)
target_link_libraries(bench_threads PRIVATE OpenMP::OpenMP_CXX)  # the control's parallel loop
