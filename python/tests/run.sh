#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the Python package's pytest suite and ends with the project's
# "N passed, M failed" line (tests/run.sh adds it to its total).
# Usage: python/tests/run.sh [PYTHON]   (default: Debian's /usr/bin/python3,
# whose python3-cffi, python3-numpy and python3-pytest scripts/deps.sh
# installs; else python3 on PATH).  Run from anywhere.
set -u
here=$(cd "$(dirname "$0")" && pwd)
py=${1:-}
if [ -z "$py" ]; then
  if [ -x /usr/bin/python3 ]; then py=/usr/bin/python3; else py=python3; fi
fi
if ! "$py" -c "import cffi, numpy, pytest" 2>/dev/null; then
  echo "FAIL: $py cannot import cffi, numpy and pytest (make deps EXTRA_DEPS=python)"
  echo "0 passed, 1 failed"
  exit 1
fi
out=$(mktemp)
trap 'rm -f "$out"' EXIT
# no .pytest_cache nor __pycache__ left in the tree
PYTHONDONTWRITEBYTECODE=1 "$py" -m pytest -q -p no:cacheprovider "$here" >"$out" 2>&1
rc=$?
last=$(grep -E '^=*[ ]*[0-9]+ (passed|failed|error)' "$out" | tail -n 1)
num() { echo "$last" | grep -oE "[0-9]+ $1" | grep -oE '^[0-9]+' || echo 0; }
p=$(num passed) f=$(num failed) e=$(num error)
f=$((f + e))
if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
  # 5: pytest collected no test; anything else: it did not run to the end
  tail -n 30 "$out"
  echo "FAIL: pytest exited with $rc$([ "$rc" -eq 5 ] && echo ' (no tests collected)')"
  f=1
elif [ "$f" -ne 0 ]; then
  grep -E '^(FAILED|ERROR) ' "$out"
  tail -n 60 "$out" | grep -vE '^(FAILED|ERROR) '
fi
echo "pytest: $last"
echo "$p passed, $f failed"
[ "$f" -eq 0 ]
