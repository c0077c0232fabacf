#!/usr/bin/env bash
# Installs everything snakeplan needs on a fresh Debian machine and builds it into .venv.
#   bash scripts/setup.sh          # runtime: C++ deps + the Python package
#   bash scripts/setup.sh --test   # also the test and benchmark dependencies
set -euo pipefail
cd "$(dirname "$0")/.."

extras="report"
[[ "${1:-}" == "--test" ]] && extras="report,cluster,test"

debian_packages=(g++ cmake ninja-build pkg-config python3-dev python3-venv
                 libeigen3-dev libfcl-dev libgtest-dev libgmock-dev valgrind)
# --test: headless Chromium renders report.html in tests/python/test_report_browser.py
[[ "${1:-}" == "--test" ]] && debian_packages+=(chromium)
missing=()
for package in "${debian_packages[@]}"; do
  dpkg -s "$package" >/dev/null 2>&1 || missing+=("$package")
done
if ((${#missing[@]})); then
  sudo_cmd=""
  [[ "$(id -u)" -ne 0 ]] && sudo_cmd="sudo"
  echo "setup: installing Debian packages: ${missing[*]}"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
fi

if [[ ! -x .venv/bin/python ]]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q ".[${extras}]"
echo "setup: snakeplan $(.venv/bin/python -c 'import snakeplan; print(snakeplan.__version__)') installed in .venv"
