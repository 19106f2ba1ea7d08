#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the library into a temporary prefix, builds examples/ against it
# through pkg-config only (shared and static), runs both and checks their
# output against the CLI.  Prints "N passed, M failed".
set -u
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
make --no-print-directory install PREFIX="$prefix" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; bad "make install"; }
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
cp examples/flow_curve.c examples/Makefile "$tmp/"
if make --no-print-directory -C "$tmp" flow_curve flow_curve_static >"$tmp/build.log" 2>&1; then ok; else cat "$tmp/build.log"; bad "example build"; fi
LD_LIBRARY_PATH="$prefix/lib" "$tmp/flow_curve" >"$tmp/shared.out" 2>&1 && ok || bad "shared example runs"
# the shared one really uses the installed library, by its soname
sov=$(make --no-print-directory -s print-version | sed -n 's/^SOMAJOR=//p')
LD_LIBRARY_PATH="$prefix/lib" ldd "$tmp/flow_curve" | grep -q "$prefix/lib/libsqwell.so.$sov " && ok ||
  bad "links the installed libsqwell.so.$sov"
"$tmp/flow_curve_static" >"$tmp/static.out" 2>&1 && ok || bad "static example runs"
ldd "$tmp/flow_curve_static" 2>&1 | grep -q "not a dynamic executable" && ok || bad "static example is static"
cmp -s "$tmp/shared.out" "$tmp/static.out" && ok || bad "shared and static outputs agree"
"$tmp/flow_curve_static" >/dev/full 2>/dev/null && bad "static example: a failed write exits 0" || ok
Tc_cli=$(build/sqwell --format csv critical | awk -F, 'NR==2{print $1}')
Tc_ex=$(sed -n 's/^# T_c = \([^ ]*\) .*/\1/p' "$tmp/shared.out")
[ -n "$Tc_ex" ] && [ "$Tc_ex" = "$Tc_cli" ] && ok || bad "example T_c $Tc_ex equals the CLI's $Tc_cli"
rows=$(grep -c '^[0-9]' "$tmp/shared.out")
[ "$rows" -eq 25 ] && ok || bad "25 flow-curve rows, got $rows"
grep -q ',upper,1$' "$tmp/shared.out" && grep -q ',lower,0$' "$tmp/shared.out" && ok || bad "both branches, with stability"
make --no-print-directory uninstall PREFIX="$prefix" >/dev/null 2>&1 && [ -z "$(find "$prefix" -type f)" ] && ok || bad "make uninstall removes every file"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
