#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the C test binary and the CLI tests; the last line sums them as
# "N passed, M failed".  Usage: tests/run.sh TESTBIN CLI
set -u
testbin=$1 cli=$2
out=$(mktemp)
trap 'rm -f "$out"' EXIT
total_p=0 total_f=0
count() { # $1: file with a "N passed, M failed" last line
  line=$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$1" | tail -n 1)
  if [ -z "$line" ]; then echo "run.sh: no summary line from $2" >&2; total_f=$((total_f + 1)); return; fi
  p=${line%% passed*}; f=${line#*passed, }; f=${f%% failed*}
  total_p=$((total_p + p)); total_f=$((total_f + f))
}
# SQW_RUNNER (e.g. valgrind) wraps every binary that runs
run=${SQW_RUNNER:-}
$run "$testbin" >"$out"; sed 's/^/C tests: /' "$out"
count "$out" "$testbin"
sh tests/cli.sh "$cli" >"$out"; sed 's/^/CLI tests: /' "$out" | tail -n 1
grep '^FAIL' "$out" || true
count "$out" tests/cli.sh
sh tests/cli_clusters.sh "$cli" >"$out"; sed 's/^/CLI cluster tests: /' "$out" | tail -n 1
grep '^FAIL' "$out" || true
count "$out" tests/cli_clusters.sh
sh tests/cli_map.sh "$cli" >"$out"; sed 's/^/CLI map tests: /' "$out" | tail -n 1
grep '^FAIL' "$out" || true
count "$out" tests/cli_map.sh
sh tests/cli_md.sh "$cli" >"$out"; sed 's/^/CLI md tests: /' "$out" | tail -n 1
grep '^FAIL' "$out" || true
count "$out" tests/cli_md.sh
# the downstream example against an installed copy (not under a runner)
if [ -z "$run" ]; then
  sh tests/example.sh >"$out" 2>&1; sed 's/^/example tests: /' "$out" | tail -n 1
  grep '^FAIL' "$out" || true
  count "$out" tests/example.sh
  # the examples of README.md and docs/ are what the binary prints
  for md in README.md $(grep -l '^```[a-z]* check' docs/*.md); do
    sh tests/readme.sh "$cli" "$md" >"$out" 2>&1; sed "s|^|examples in $md: |" "$out" | tail -n 1
    grep -A4 '^FAIL' "$out" || true
    count "$out" tests/readme.sh
  done
  # and the README's C example compiles warning-free, runs and finds T_c
  sh tests/readme_c.sh >"$out" 2>&1; sed 's/^/README C example: /' "$out" | tail -n 1
  grep '^FAIL' "$out" || true
  count "$out" tests/readme_c.sh
fi

# every citation of the spec resolves in docs/; one version everywhere
# (version.sh installs and moves a tree, so like the example not under a runner)
sh scripts/cite-check.sh >"$out" 2>&1; sed 's/^/citation tests: /' "$out" | tail -n 1
grep '^FAIL\|^WARN' "$out" || true
count "$out" scripts/cite-check.sh
if [ -z "$run" ]; then
  sh tests/version.sh "$cli" >"$out" 2>&1; sed 's/^/version tests: /' "$out" | tail -n 1
  grep '^FAIL' "$out" || true
  count "$out" tests/version.sh
fi

# the modules of lib/ form a ladder (no dependency cycle)
python3 scripts/layers.py lib >"$out" 2>&1; sed 's/^/layering tests: /' "$out" | tail -n 1
grep '^FAIL' "$out" || true
count "$out" scripts/layers.py

# the Python package (python/tests/run.sh, pytest; make check sets this)
if [ -n "${SQW_PYTHON_TESTS:-}" ] && [ -z "$run" ]; then
  sh python/tests/run.sh >"$out" 2>&1; sed 's/^/python tests: /' "$out" | tail -n 1
  grep -E '^(FAIL|FAILED|ERROR)' "$out" || true
  count "$out" python/tests/run.sh
fi

echo "$total_p passed, $total_f failed"
[ "$total_f" -eq 0 ]
