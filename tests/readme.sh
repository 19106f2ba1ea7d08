#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The examples in README.md are what the binary prints.  Checked blocks are
# marked in their fence's info string:
#   ```console check            "$ sqwell ARGS" (or "$ build/sqwell ARGS") lines, each followed by its
#                               output; "..." in an output line stands for
#                               any text
#   ```text check-excerpt ARGS  consecutive lines of the output of
#                               "sqwell ARGS" (no ARGS: the main job)
# Usage: tests/readme.sh build/sqwell [README.md].  Prints "N passed, M failed".
set -u
S=$1 readme=${2:-README.md}
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Splits the checked blocks into files: $tmp/N.kind (console|excerpt),
# $tmp/N.args (excerpt), $tmp/N.body.
awk -v dir="$tmp" '
  /^```/ && !inblk {
    if ($2 == "check" || $2 == "check-excerpt") {
      inblk = 1; n++; body = dir "/" n ".body"; printf "" > body
      print ($2 == "check" ? "console" : "excerpt") > (dir "/" n ".kind")
      args = ""; for (i = 3; i <= NF; i++) args = args (i > 3 ? " " : "") $i
      print args > (dir "/" n ".args")
    }
    next
  }
  /^```/ && inblk { inblk = 0; close(body); next }
  inblk { print > body }
' "$readme"

# match EXPECTED GOT: GOT (a file) is EXPECTED (a file) line by line, "..."
# matching any text within a line
match() {
  awk 'NR == FNR { want[++n] = $0; next }
    { got[++m] = $0 }
    END {
      if (n != m) { print "  " m " lines, want " n; exit 1 }
      for (i = 1; i <= n; i++) {
        w = want[i]; re = ""
        while ((k = index(w, "...")) > 0) { re = re quote(substr(w, 1, k - 1)) ".*"; w = substr(w, k + 3) }
        re = "^" re quote(w) "$"
        if (got[i] !~ re) { print "  line " i ":\n  want " want[i] "\n  got  " got[i]; exit 1 }
      }
    }
    function quote(s) { gsub(/[][\\^$.|?*+(){}]/, "\\\\&", s); return s }' "$1" "$2"
}

nblocks=0
for kind in "$tmp"/*.kind; do
  [ -e "$kind" ] || break
  nblocks=$((nblocks + 1))
  b=${kind%.kind}
  if [ "$(cat "$kind")" = excerpt ]; then
    # shellcheck disable=SC2046
    "$S" $(cat "$b.args") >"$b.out" 2>&1
    # the excerpt must stand in the output as consecutive lines
    if awk 'NR == FNR { want[++n] = $0; next } { got[++m] = $0 }
      END { for (s = 0; s + n <= m; s++) { for (i = 1; i <= n && got[s + i] == want[i]; i++); if (i > n) exit 0 } exit 1 }' \
      "$b.body" "$b.out"; then ok; else bad "README block $(basename "$b"): not in the output of sqwell $(cat "$b.args"):"; cat "$b.out"; fi
    continue
  fi
  # console: cut at the "$ " lines
  awk -v b="$b" '/^\$ / { n++; sub(/^\$ (build\/)?sqwell ?/, ""); print > (b "." n ".cmd"); printf "" > (b "." n ".want"); next }
    n { print > (b "." n ".want") }' "$b.body"
  for cmd in "$b".*.cmd; do
    [ -e "$cmd" ] || { bad "README block $(basename "$b"): no \"\$ sqwell\" line"; break; }
    case $(cat "$cmd") in *[\'\"\\\$\`\;\&\|\<\>]*) bad "README command with shell syntax: $(cat "$cmd")"; continue ;; esac
    # shellcheck disable=SC2046
    "$S" $(cat "$cmd") >"${cmd%.cmd}.got" 2>&1
    if match "${cmd%.cmd}.want" "${cmd%.cmd}.got" >"${cmd%.cmd}.why"; then ok; else
      bad "README: sqwell $(cat "$cmd") prints otherwise:"; cat "${cmd%.cmd}.why"; fi
  done
done
[ "$nblocks" -gt 0 ] && ok || bad "no checked block in $readme"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
