#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the C test binary and the CLI tests; the last line sums them as
# "N passed, M failed".  Usage: tests/run.sh TESTBIN CLI
#
# Four streams run side by side, so that two cores stay busy to the end
# (under valgrind a run is otherwise an hour): the C suites (two at a
# time, SQW_TEST_JOBS), the CLI scripts, the md script, the sweep script.  Each
# block's line is shown when it ends; the counts are summed at the end.
set -u
testbin=$1 cli=$2
tmpd=$(mktemp -d)
trap 'rm -rf "$tmpd"' EXIT
total_p=0 total_f=0
count() { # $1: file with a "N passed, M failed" last line
  line=$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$1" | tail -n 1)
  if [ -z "$line" ]; then echo "run.sh: no summary line from $2" >&2; total_f=$((total_f + 1)); return; fi
  p=${line%% passed*}; f=${line#*passed, }; f=${f%% failed*}
  total_p=$((total_p + p)); total_f=$((total_f + f))
}
now() { date +%s.%N 2>/dev/null || date +%s; }
# every block under a time limit (SQW_BLOCK_TIMEOUT, default 900 s; x20
# under SQW_RUNNER): a hang is that block's failure, not the run's end
limit=${SQW_BLOCK_TIMEOUT:-900}
[ -n "${SQW_RUNNER:-}" ] && limit=$((limit * 20))
tmo=
command -v timeout >/dev/null 2>&1 && tmo="timeout -k 10 $limit"
# block LABEL CMD...: runs one test script into $tmpd/LABEL.out, then shows
# its summary line and its failures (with a little context) in one write
block() {
  label=$1; shift
  f="$tmpd/$(printf '%s' "$label" | tr -c 'A-Za-z0-9' '_').out"
  t0=$(now)
  $tmo "$@" >"$f" 2>&1
  rc=$?
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
    echo "FAIL $label: TIMEOUT after $limit s" >>"$f"
  fi
  echo "$*" >"$f.cmd"
  # the summary line, and the wall time the block took
  msg="$label: $(tail -n 1 "$f")  ($(awk -v a="$t0" -v b="$(now)" 'BEGIN{printf "%.1f s", b - a}'))
$(grep -E -A4 '^(FAIL|FAILED|ERROR|WARN)' "$f" || true)"
  printf '%s\n' "$msg" | sed '/^$/d'
}
# SQW_RUNNER (e.g. valgrind) wraps every binary that runs
run=${SQW_RUNNER:-}
# the C suites (each in its own process under a time limit: a crash or a
# hang is a failure of that suite and the others still run; test_main.c);
# their lines are shown when they are all done
cout="$tmpd/C.log"
SQW_TEST_JOBS=${SQW_TEST_JOBS:-2} $run "$testbin" >"$cout" 2>&1 &
cpid=$!
block "CLI md tests" sh tests/md/cli_md.sh "$cli" &
mpid=$!
block "CLI sweep tests" sh tests/cli_sweep.sh "$cli" &
spid=$!
block "CLI tests" sh tests/cli.sh "$cli"
block "CLI cluster tests" sh tests/clusters/cli_clusters.sh "$cli"
block "CLI map tests" sh tests/cli_map.sh "$cli"
# the downstream example against an installed copy (not under a runner)
if [ -z "$run" ]; then
  block "example tests" sh tests/example.sh
  # the examples of README.md and docs/ are what the binary prints
  for md in README.md $(grep -l '^```[a-z]* check' docs/*.md); do
    block "examples in $md" sh tests/readme.sh "$cli" "$md"
  done
  # and the README's C example compiles warning-free, runs and finds T_c
  block "README C example" sh tests/readme_c.sh
fi

# every citation of the spec resolves in docs/; one version everywhere
# (version.sh installs and moves a tree, so like the example not under a runner)
block "citation tests" sh scripts/cite-check.sh
if [ -z "$run" ]; then
  block "version tests" sh tests/version.sh "$cli"
fi

# the DSMC oracle of the atlas (tests/oracle/dsmc_usf.c) against closed forms
# (not under SQW_RUNNER: a reference outside the library, 6 s of CPU that
# valgrind makes 4 minutes; the ASan build checks its memory)
block "DSMC oracle tests" "$(dirname "$testbin")/oracle/dsmc_usf" check
block "DSMC oracle refusals" sh tests/oracle/cli_dsmc.sh "$(dirname "$testbin")/oracle/dsmc_usf"

# the modules of lib/ form a ladder (no dependency cycle)
block "layering tests" python3 scripts/layers.py lib

# the Python package (python/tests/run.sh, pytest; make check sets this)
if [ -n "${SQW_PYTHON_TESTS:-}" ] && [ -z "$run" ]; then
  block "python tests" sh python/tests/run.sh
fi

wait "$mpid"
wait "$spid"
wait "$cpid"
sed 's/^/C tests: /' "$cout"
count "$cout" "$testbin"
c_all=$total_p
c_line=$(grep -E '^independent checks: ' "$cout" | tail -n 1)
for f in "$tmpd"/*.out; do
  [ -e "$f" ] || continue
  count "$f" "$(cat "$f.cmd" 2>/dev/null)"
done

# the split: the C checks against independent oracles, the C checks of the
# library against itself, and the script blocks (CLI, Python, README:
# interfaces of the same library, so self-consistency too)
ind=$(echo "$c_line" | sed -n 's/^independent checks: \([0-9]*\) passed.*/\1/p')
echo "split: ${ind:-0} independent (C oracles); $((total_p - ${ind:-0})) self-consistency (C self $((c_all - ${ind:-0})), scripts $((total_p - c_all))) passed"
echo "$total_p passed, $total_f failed"
[ "$total_f" -eq 0 ]
