#!/bin/sh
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
# the downstream example against an installed copy (not under a runner)
if [ -z "$run" ]; then
  sh tests/example.sh >"$out" 2>&1; sed 's/^/example tests: /' "$out" | tail -n 1
  grep '^FAIL' "$out" || true
  count "$out" tests/example.sh
  # the README's examples are what the binary prints
  sh tests/readme.sh "$cli" >"$out" 2>&1; sed 's/^/README tests: /' "$out" | tail -n 1
  grep -A4 '^FAIL' "$out" || true
  count "$out" tests/readme.sh
fi

# the figures of `make figures`, when given: each a valid, non-empty PNG
if [ -n "${SQW_FIGURES:-}" ]; then
  fp=0 ff=0
  for f in temperature viscosity temperature_difference rates eigenvalues critical_condition \
           stability_diagram transients; do
    png=$SQW_FIGURES/$f.png
    sig=$(head -c 8 "$png" 2>/dev/null | od -An -tx1 | tr -d ' \n')
    size=$(wc -c <"$png" 2>/dev/null || echo 0)
    if [ "$sig" = "89504e470d0a1a0a" ] && [ "$size" -gt 20000 ]; then fp=$((fp + 1)); else
      ff=$((ff + 1)); echo "FAIL: figure $png missing, not a PNG or too small ($size bytes)"; fi
  done
  echo "figure tests: $fp passed, $ff failed"
  total_p=$((total_p + fp)); total_f=$((total_f + ff))
fi
echo "$total_p passed, $total_f failed"
[ "$total_f" -eq 0 ]
