#!/usr/bin/env bash
# Runs every test: installs what they need, then the C++ suite under ctest (no Python
# involved), then the Python suite with pytest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --test

echo "== C++: build and ctest"
cmake -S . -B build/ctest -G Ninja -DCMAKE_BUILD_TYPE=Release -DSNAKEPLAN_BUILD_PYTHON=OFF >/dev/null
cmake --build build/ctest -j2
ctest --test-dir build/ctest --output-on-failure -j2

echo "== Python: pytest"
.venv/bin/python -m pytest tests/python -q -p no:cacheprovider
