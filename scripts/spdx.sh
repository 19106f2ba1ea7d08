#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Puts one SPDX licence line at the top of each source file, in that file's
# comment syntax; a file that already has one is left alone, so running it
# twice changes nothing.  The line goes after a "#!" line (and after a
# Python coding line, which must stay on line 1 or 2).
# Usage: scripts/spdx.sh [--check] [FILE...]
#   default FILEs: every tracked source file (git ls-files), not the corpus
#   --check: change nothing, list the files without the line, fail if any
set -eu
id="SPDX-License-Identifier: GPL-3.0-or-later"
check=0
if [ "${1:-}" = --check ]; then check=1; shift; fi

# the comment syntax of $1: c, hash, py, roff, or nothing (not a source file)
style() {
  case $1 in
    fuzz/corpus/*) ;;
    *.c | *.h) echo c ;;
    *.py) echo py ;;
    *.sh | *.pc.in | *.mk | Makefile | */Makefile) echo hash ;;
    *.[1-8]) echo roff ;;
    *) if [ "$(head -c 2 "$1")" = "#!" ]; then echo hash; fi ;;
  esac
}

# writes $1 with the line added, by style $2, to stdout
add() {
  case $2 in
    c) printf '/* %s */\n' "$id"; cat "$1" ;;
    roff) printf '.\\" %s\n' "$id"; cat "$1" ;;
    hash | py)
      awk -v line="# $id" -v py="$2" '
        NR == 1 && /^#!/ { print; next }
        !done && py == "py" && NR <= 2 && /^#.*coding[:=]/ { print; next }
        !done { print line; done = 1 }
        { print }
        END { if (!done) print line }' "$1" ;;
  esac
}

if [ $# -eq 0 ]; then
  cd "$(dirname "$0")/.."
  set -- $(git ls-files)
fi
missing=0 changed=0
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
for f in "$@"; do
  [ -f "$f" ] || continue
  s=$(style "$f")
  [ -n "$s" ] || continue
  if head -n 5 "$f" | grep -q 'SPDX-License-Identifier:'; then continue; fi
  if [ "$check" -eq 1 ]; then echo "no SPDX line: $f"; missing=$((missing + 1)); continue; fi
  add "$f" "$s" >"$tmp"
  cat "$tmp" >"$f" # keeps the file's mode (scripts stay executable)
  changed=$((changed + 1))
done
if [ "$check" -eq 1 ]; then
  echo "spdx: $missing file(s) without an SPDX line"
  [ "$missing" -eq 0 ]
else
  echo "spdx: added the line to $changed file(s)"
fi
