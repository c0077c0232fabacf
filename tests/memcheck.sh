#!/usr/bin/env bash
# Runs the whole ctest suite under valgrind memcheck (ctest -T memcheck). Every memory error or
# definite leak makes valgrind exit 1, which fails the test, so a clean run is "100% tests
# passed" (and "Memory checking results:" lists no defects). Slow: about 50x native.
# Usage: tests/memcheck.sh [build-dir] [extra ctest args, e.g. -R Tracker]
#        (JOBS=2 by default; the build dir is kept if given)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="${JOBS:-2}"
if [[ $# -ge 1 && "$1" != -* ]]; then
  BUILD="$1"
  shift
else
  BUILD="$(mktemp -d "${TMPDIR:-/tmp}/snakeplan-memcheck.XXXXXX")"
  trap 'rm -rf "$BUILD"' EXIT
fi
GENERATOR=()
if command -v ninja >/dev/null; then GENERATOR=(-G Ninja); fi

cmake -S "$ROOT" -B "$BUILD" "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSNAKEPLAN_SANITIZE=OFF \
  -DSNAKEPLAN_BUILD_TESTS=ON -DSNAKEPLAN_BUILD_BENCHMARKS=OFF -DSNAKEPLAN_BUILD_PYTHON=OFF >/dev/null
cmake --build "$BUILD" -j "$JOBS"

# The project does not include(CTest), so the memcheck settings are given here (ctest warns
# that DartConfiguration.tcl is missing; that is harmless). Leaks: only definite ones are
# errors - libgomp keeps its thread pool alive until exit ("possibly lost"/"still reachable").
OPTIONS="--error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite --show-leak-kinds=definite"
OPTIONS+=" --track-origins=yes --num-callers=30 --gen-suppressions=all"
# Tests that replace operator new themselves (allocation_counter.cpp) keep their own: valgrind
# then sees the malloc underneath instead of redirecting the executable's operator new.
OPTIONS+=" --soname-synonyms=somalloc=nouserintercepts"
OPTIONS+=" --suppressions=$ROOT/tests/valgrind.supp"
ctest --test-dir "$BUILD" -T memcheck -j "$JOBS" --timeout 3000 --output-on-failure \
  --overwrite MemoryCheckCommand="$(command -v valgrind)" \
  --overwrite MemoryCheckCommandOptions="$OPTIONS" "$@"
