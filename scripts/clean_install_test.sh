#!/usr/bin/env bash
# Clean-install test (issue 13): the package built into a fresh virtual environment with
# `pip install .` alone (no extras), then `snakeplan plan paper-5.1` end to end, figures included.
#   bash scripts/clean_install_test.sh [WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
work="${1:-$(mktemp -d)}"
python3 -m venv "$work/venv"
"$work/venv/bin/python" -m pip install -q --upgrade pip
"$work/venv/bin/python" -m pip install -q .
out="$work/out"
set +e
"$work/venv/bin/snakeplan" plan paper-5.1 --out "$out" --quiet --seed 1 2>"$work/stderr"
code=$?
set -e
cat "$work/stderr" >&2
if grep -q "Traceback\|warning: the report was not written" "$work/stderr"; then
  echo "clean install: FAILED (traceback or no report)" >&2; exit 1
fi
for file in plan.json trajectory.csv report.html motion.gif; do
  [[ -s "$out/$file" ]] || { echo "clean install: FAILED ($file missing)" >&2; exit 1; }
done
[[ $code -eq 0 || $code -eq 1 ]] || { echo "clean install: FAILED (exit $code)" >&2; exit 1; }
"$work/venv/bin/python" -m snakeplan verify "$out/plan.json" >/dev/null || [[ $? -eq 1 ]]
echo "clean install: passed ($(ls "$out" | wc -l) files in $out, plan exit $code)"
