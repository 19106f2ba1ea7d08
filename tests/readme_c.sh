#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The C example of README.md (its first ```c block) compiles with
# -Wall -Wextra -Werror against the tree's header and static library, runs,
# and prints the paper's critical point and two states at gammadot = 0.03.
# Prints "N passed, M failed".  Usage: tests/readme_c.sh [build dir]
set -u
B=${1:-build}
p=0 f=0
ok() { p=$((p + 1)); }
bad() { f=$((f + 1)); echo "FAIL: $*"; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
awk '/^```c$/ && !done { on = 1; next } /^```/ && on { on = 0; done = 1 } on' README.md >"$tmp/ex.c"
[ -s "$tmp/ex.c" ] && ok || bad "no C example in README.md"
libs=$(pkg-config --libs gsl 2>/dev/null || echo "-lgsl -lgslcblas")
if cc -std=c11 -Wall -Wextra -Werror -Iinclude "$tmp/ex.c" "$B/libsqwell.a" $libs -lm -o "$tmp/ex" 2>"$tmp/cc.log"; then ok
else bad "the README's C example does not compile: $(head -n 3 "$tmp/cc.log")"; fi
"$tmp/ex" >"$tmp/out" 2>&1 && ok || bad "the README's C example fails: $(cat "$tmp/out")"
grep -q '^T_c = 0\.9101047161  gammadot_c = 0\.0228246446$' "$tmp/out" && ok || bad "T_c line: $(head -n 1 "$tmp/out")"
[ "$(grep -c '^piece [01]: T = ' "$tmp/out")" -eq 2 ] && ok || bad "two states: $(cat "$tmp/out")"
echo "$p passed, $f failed"
[ "$f" -eq 0 ]
