#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# One version: include/sqwell.h holds it, and the Makefile, the CLI, the
# shared library's name and soname, sqwell.pc and the man page all agree
# with it.  Then the installed tree is moved and a downstream build finds
# it through `pkg-config --define-prefix` alone.  Prints "N passed, M failed".
# Usage: tests/version.sh [CLI]   (default build/sqwell)
set -u
cli=${1:-build/sqwell}
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
same() { # $1 what, $2 value found
  if [ "$2" = "$v" ]; then ok; else bad "$1 says '$2', the header $v"; fi
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# the header: three numbers, and the string and number made of them
part() { sed -n "s/^#define SQW_VERSION_$1[[:blank:]]\{1,\}\([0-9]\{1,\}\).*/\1/p" include/sqwell.h; }
M=$(part MAJOR) m=$(part MINOR) p=$(part PATCH)
v=$M.$m.$p
case $v in [0-9]*.[0-9]*.[0-9]*) ok ;; *) bad "no SQW_VERSION_MAJOR/MINOR/PATCH in include/sqwell.h ('$v')" ;; esac
# (as the compiler sees them: the string may be a literal or built from the
# numbers by the preprocessor, as zstd's is)
pp=$(printf '#include <sqwell.h>\nSQW_VERSION_STRING @ SQW_VERSION_NUMBER\n' | ${CC:-cc} -E -P -Iinclude - | tail -n 1)
same "SQW_VERSION_STRING" "$(echo "${pp%@*}" | tr -d '" ')"
[ "$(( ${pp#*@} ))" = "$((M * 10000 + m * 100 + p))" ] && ok || bad "SQW_VERSION_NUMBER is ${pp#*@} for $v"

# the Makefile derives it, and nothing else types it
same "make print-version" "$(make --no-print-directory -s print-version | sed -n 's/^VERSION=//p')"
somajor=$(make --no-print-directory -s print-version | sed -n 's/^SOMAJOR=//p')
# the soname's version: MAJOR, or 0.MINOR before 1.0 (0.x minors may break the ABI)
if [ "$M" = 0 ]; then sov=0.$m; else sov=$M; fi
[ "$somajor" = "$sov" ] && ok || bad "SOMAJOR $somajor, expected $sov for $v"
if grep -nE '[0-9]+\.[0-9]+\.[0-9]+' Makefile pkgconfig/sqwell.pc.in >"$tmp/typed" ||
   grep -nE '^\.TH .*[0-9]+\.[0-9]+\.[0-9]+"' sqwell.1 >>"$tmp/typed"; then
  bad "a version typed outside the header: $(cat "$tmp/typed")"; else ok; fi

# the CLI (the library it links) and sqw_version_number()
same "$cli version" "$("$cli" version | grep -oE '[0-9]+\.[0-9]+\.[0-9]+' | head -n 1)"
num=$("$cli" version | grep -oE '(^|[^.0-9])[0-9]+$' | grep -oE '[0-9]+' | head -n 1)
[ "$num" = "$((M * 10000 + m * 100 + p))" ] && ok || bad "version_number $num for $v"

# the installed tree: library file and soname, sqwell.pc, man page, docs
prefix=$tmp/prefix
if make --no-print-directory install PREFIX="$prefix" >"$tmp/install.log" 2>&1; then ok; else
  cat "$tmp/install.log"; bad "make install"; fi
[ -f "$prefix/lib/libsqwell.so.$v" ] && ok || bad "no $prefix/lib/libsqwell.so.$v"
so=$(readelf -d "$prefix/lib/libsqwell.so.$v" 2>/dev/null | sed -n 's/.*Library soname: \[\(.*\)\].*/\1/p')
[ "$so" = "libsqwell.so.$sov" ] && ok || bad "soname '$so', expected libsqwell.so.$sov"
same "sqwell.pc" "$(PKG_CONFIG_PATH=$prefix/lib/pkgconfig pkg-config --modversion sqwell 2>&1)"
same "the man page" "$(sed -n 's/^\.TH .*"libsqwell \([^"]*\)".*/\1/p' "$prefix/share/man/man1/sqwell.1")"
[ -f "$prefix/share/doc/libsqwell/physics.md" ] && [ -f "$prefix/share/doc/libsqwell/LICENSE" ] && ok ||
  bad "docs/physics.md and LICENSE not installed in share/doc/libsqwell"
grep -q '^libdir=${prefix}/lib$' "$prefix/lib/pkgconfig/sqwell.pc" &&
  grep -q '^includedir=${prefix}/include$' "$prefix/lib/pkgconfig/sqwell.pc" && ok ||
  bad "sqwell.pc: libdir and includedir are not relative to prefix"

# moved: --define-prefix points at the new place, a downstream build works
moved=$tmp/moved
mv "$prefix" "$moved"
pc="pkg-config --define-prefix"
flags=$(PKG_CONFIG_PATH=$moved/lib/pkgconfig $pc --cflags --libs sqwell)
case $flags in *"-I$moved/include"*"-L$moved/lib"*) ok ;; *) bad "--define-prefix gives '$flags'" ;; esac
cp examples/flow_curve.c examples/Makefile "$tmp/"
if PKG_CONFIG_PATH=$moved/lib/pkgconfig make --no-print-directory -C "$tmp" PKG_CONFIG="$pc" flow_curve \
     >"$tmp/build.log" 2>&1; then ok; else cat "$tmp/build.log"; bad "example build in the moved tree"; fi
LD_LIBRARY_PATH=$moved/lib "$tmp/flow_curve" >"$tmp/out" 2>&1 && grep -q '^# T_c = ' "$tmp/out" && ok ||
  bad "example in the moved tree runs: $(head -n 3 "$tmp/out")"
make --no-print-directory uninstall PREFIX="$moved" >/dev/null 2>&1 && [ -z "$(find "$moved" -type f)" ] && ok ||
  bad "make uninstall in the moved tree leaves $(find "$moved" -type f | head -n 3)"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
