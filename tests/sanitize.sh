#!/usr/bin/env bash
# Builds the C++ engine and its tests with AddressSanitizer + UndefinedBehaviorSanitizer
# (-DSNAKEPLAN_SANITIZE=ON) in a temporary directory and runs the whole ctest suite. Any report
# aborts the test that triggered it, so a clean run is "100% tests passed".
# Usage: tests/sanitize.sh [build-dir]     (JOBS=2 by default; the dir is kept if given)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="${JOBS:-2}"
if [[ $# -ge 1 ]]; then
  BUILD="$1"
else
  BUILD="$(mktemp -d "${TMPDIR:-/tmp}/snakeplan-sanitize.XXXXXX")"
  trap 'rm -rf "$BUILD"' EXIT
fi
GENERATOR=()
if command -v ninja >/dev/null; then GENERATOR=(-G Ninja); fi

# RelWithDebInfo: optimised like the release (the code under test) but with line numbers.
cmake -S "$ROOT" -B "$BUILD" "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSNAKEPLAN_SANITIZE=ON \
  -DSNAKEPLAN_BUILD_TESTS=ON -DSNAKEPLAN_BUILD_BENCHMARKS=OFF -DSNAKEPLAN_BUILD_PYTHON=OFF >/dev/null

# gtest_discover_tests runs every test binary at build time: the options below apply there too.
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cmake --build "$BUILD" -j "$JOBS"
ctest --test-dir "$BUILD" --output-on-failure -j "$JOBS" --timeout 900
