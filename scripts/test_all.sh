#!/usr/bin/env bash
# Runs every test: installs what they need, then
#   1. the C++ suite under ctest (plain CMake, no Python involved),
#   2. the large seeded random-invariant run (1,000,000 placements, 10,000 evaluations),
#   3. the C++ suite again under AddressSanitizer + UndefinedBehaviorSanitizer,
#   4. valgrind memcheck over the ctest suite (the heaviest randomised tests excluded for time;
#      run tests/memcheck.sh without arguments for all of them),
#   5. the installed C++ package with every example (C++ and Python) as a smoke test,
#   6. the Python suite with pytest,
#   7. a clean install (fresh venv, `pip install .` alone) planning paper-5.1 with figures.
# The Python import graph (layers, no cycles, no import of the package face) is checked first.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
stage() { printf '\n==== %s (%s)\n' "$*" "$(date -u +%H:%M:%S)"; }

stage "setup"
bash scripts/setup.sh --test

stage "Python: generated _core.pyi is up to date"
PYTHON="$root/.venv/bin/python" bash scripts/check_stubs.sh

stage "Python: import layers and cycles (import-linter), no import of the package face"
.venv/bin/lint-imports
.venv/bin/python scripts/check_package_face.py

stage "C++: build and ctest"
cmake -S . -B build/ctest -G Ninja -DCMAKE_BUILD_TYPE=Release -DSNAKEPLAN_BUILD_PYTHON=OFF >/dev/null
cmake --build build/ctest -j2
ctest --test-dir build/ctest --output-on-failure -j2

stage "C++: random invariants, large run"
build/ctest/tests/cpp/random_invariants --placements 1000000 --evaluations 10000 --plans 10 --seed 1

stage "C++: AddressSanitizer + UndefinedBehaviorSanitizer"
bash tests/sanitize.sh "$root/build/sanitize"

stage "C++: valgrind memcheck"
bash tests/memcheck.sh "$root/build/memcheck" \
  -E "ClearanceParity|MillionTicks|PrunedClearance|Planner\.|random_invariants|random_motion|SameSeed|MeshDistanceField\.Evaluations|MeshClearance\.EvaluationsWithDistanceField"

stage "C++: installed package and examples"
BUILD_DIR="$root/build/ctest" PYTHON="$root/.venv/bin/python" bash tests/run_examples.sh

stage "Python: pytest"
.venv/bin/python -m pytest tests/python -q -p no:cacheprovider

stage "Python: clean install (pip install . alone)"
bash scripts/clean_install_test.sh "$root/build/clean_install"
