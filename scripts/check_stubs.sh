#!/usr/bin/env bash
# The type stub python/snakeplan/_core.pyi is generated from the built extension with
# pybind11-stubgen. This regenerates it into a temp dir and fails if the checked-in file differs.
#   bash scripts/check_stubs.sh           # check (CI)
#   bash scripts/check_stubs.sh --write   # regenerate the checked-in stub
# PYTHON (default .venv/bin/python) must import snakeplan._core (installed, or via PYTHONPATH).
set -euo pipefail
cd "$(dirname "$0")/.."
python="${PYTHON:-.venv/bin/python}"
stub=python/snakeplan/_core.pyi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$python" -m pybind11_stubgen snakeplan._core -o "$tmp" --numpy-array-use-type-var \
  --ignore-invalid-expressions '.*' >"$tmp/log" 2>&1 || { cat "$tmp/log" >&2; exit 1; }
# A module with submodules (_core._testing) comes out as a package; the public part is __init__.
generated="$tmp/snakeplan/_core.pyi"
if [[ ! -f "$generated" ]]; then  # the private _core._testing submodule is not stubbed
  generated="$tmp/_core.pyi"
  grep -v '^from \. import _testing$' "$tmp/snakeplan/_core/__init__.pyi" >"$generated"
fi
if [[ "${1:-}" == "--write" ]]; then
  cp "$generated" "$stub"
  echo "wrote $stub"
  exit 0
fi
if ! diff -u "$stub" "$generated"; then
  echo "check_stubs: $stub is out of date with the bindings; run: bash scripts/check_stubs.sh --write" >&2
  exit 1
fi
echo "check_stubs: $stub matches the bindings"
