#!/usr/bin/env bash
# Smoke test of the installable C++ package and of every example:
#  1. builds the engine (no tests, no Python) and installs it into a temporary prefix,
#  2. builds examples/ as a separate consumer project with find_package(snakeplan),
#  3. runs every C++ example and every Python example (the Python ones need the snakeplan
#     package importable, e.g. after `pip install .`),
#  4. checks that with SNAKEPLAN_INSTALL=OFF (the wheel's setting) nothing C++ is installed.
# Usage: tests/run_examples.sh   (JOBS=2 by default; KEEP=1 keeps the temp dir; BUILD_DIR=dir reuses a build)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="${JOBS:-2}"
PYTHON="${PYTHON:-python3}"
WORK="$(mktemp -d "${TMPDIR:-/tmp}/snakeplan-examples.XXXXXX")"
if [[ "${KEEP:-0}" != 1 ]]; then trap 'rm -rf "$WORK"' EXIT; fi
GENERATOR=()
if command -v ninja >/dev/null; then GENERATOR=(-G Ninja); fi

step() { printf '\n== %s\n' "$*"; }

# BUILD_DIR=<existing build of this tree> reuses it (brought up to date, then installed).
ENGINE_BUILD="${BUILD_DIR:-$WORK/build}"
step "build and install the engine ($ENGINE_BUILD) into $WORK/prefix"
if [[ -z "${BUILD_DIR:-}" ]]; then
  cmake -S "$ROOT" -B "$ENGINE_BUILD" "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DSNAKEPLAN_BUILD_TESTS=OFF -DSNAKEPLAN_BUILD_BENCHMARKS=OFF -DSNAKEPLAN_BUILD_PYTHON=OFF >/dev/null
fi
cmake --build "$ENGINE_BUILD" -j "$JOBS"
cmake --install "$ENGINE_BUILD" --prefix "$WORK/prefix" >/dev/null
test -f "$WORK/prefix/include/snakeplan/snakeplan.hpp"
test -f "$WORK/prefix/lib/cmake/snakeplan/snakeplanConfigVersion.cmake" ||
  test -f "$WORK/prefix/lib64/cmake/snakeplan/snakeplanConfigVersion.cmake"

step "build examples/ against the installed package"
cmake -S "$ROOT/examples" -B "$WORK/examples" "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$WORK/prefix" >/dev/null
cmake --build "$WORK/examples" -j "$JOBS"

failures=0
run() {  # run NAME COMMAND...: prints the output, counts a failure on non-zero exit or timeout
  local name="$1"; shift
  step "run $name"
  local start=$SECONDS
  if timeout 600 "$@"; then
    printf -- '-- %s ok (%ds)\n' "$name" $((SECONDS - start))
  else
    printf -- '-- %s FAILED (exit %d)\n' "$name" $?
    failures=$((failures + 1))
  fi
}

cd "$WORK"  # examples must not depend on the working directory or write into the tree
shopt -s nullglob
sources=("$ROOT"/examples/[0-9][0-9]_*.cpp "$ROOT"/examples/[0-9][0-9]_*.py)
(( ${#sources[@]} > 0 )) || { echo "no examples found"; exit 1; }
for source in "$ROOT"/examples/[0-9][0-9]_*.cpp; do
  name="$(basename "$source" .cpp)"
  [[ -f "$ROOT/examples/$name.py" ]] || { echo "examples/$name.cpp has no Python twin $name.py"; failures=$((failures + 1)); }
  run "$name (C++)" "$WORK/examples/$name"
done
for source in "$ROOT"/examples/[0-9][0-9]_*.py; do
  name="$(basename "$source" .py)"
  [[ -f "$ROOT/examples/$name.cpp" ]] || { echo "examples/$name.py has no C++ twin $name.cpp"; failures=$((failures + 1)); }
  run "$name (Python)" "$PYTHON" "$source"
done

step "SNAKEPLAN_INSTALL=OFF installs nothing (the wheel's setting)"
cmake -S "$ROOT" -B "$WORK/noinstall" "${GENERATOR[@]}" -DSNAKEPLAN_INSTALL=OFF \
  -DSNAKEPLAN_BUILD_TESTS=OFF -DSNAKEPLAN_BUILD_BENCHMARKS=OFF -DSNAKEPLAN_BUILD_PYTHON=OFF >/dev/null
cmake --install "$WORK/noinstall" --prefix "$WORK/noprefix" >/dev/null
if [[ -n "$(find "$WORK/noprefix" -type f 2>/dev/null)" ]]; then
  echo "install rules leak with SNAKEPLAN_INSTALL=OFF:"; find "$WORK/noprefix" -type f
  failures=$((failures + 1))
fi

if (( failures > 0 )); then
  printf '\nrun_examples: %d failure(s)\n' "$failures"
  exit 1
fi
printf '\nrun_examples: all %d examples passed\n' "${#sources[@]}"
