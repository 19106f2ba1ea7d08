# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by the CLI test scripts (tests/cli*.sh), with their arguments:
# $1 is the sqwell binary.  Sets S (the binary, wrapped in SQW_RUNNER such
# as valgrind when given) and SQW_BIN (the bare binary), a scratch folder
# $tmp removed at exit, and the counters: ok, bad, expect_fail; the caller
# ends with `summary`.
set -u
SQW_BIN=$1
if [ -n "${SQW_RUNNER:-}" ]; then
  wrapped=$(mktemp)
  printf '#!/bin/sh\nexec %s %s "$@"\n' "$SQW_RUNNER" "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")" >"$wrapped"
  chmod +x "$wrapped"
  S=$wrapped
else
  S=$1
fi
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp" ${wrapped:-}' EXIT

# expect_fail CODE PARAM ARGS...: sqwell ARGS exits CODE, writes nothing to
# stdout, and names PARAM on stderr
expect_fail() {
  code=$1 param=$2; shift 2
  "$S" "$@" >"$tmp/out" 2>"$tmp/err"; rc=$?
  if [ "$rc" -ne "$code" ]; then bad "sqwell $* exited $rc, want $code"; return; fi
  if [ -s "$tmp/out" ]; then bad "sqwell $* wrote to stdout"; return; fi
  if ! grep -q -- "$param" "$tmp/err"; then bad "sqwell $*: stderr does not name $param: $(cat "$tmp/err")"; return; fi
  ok
}

summary() {
  echo "$pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}
