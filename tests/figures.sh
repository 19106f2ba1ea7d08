#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks the figures of `make figures`: each a PNG 800 pixels wide and 600
# or 800 high (read from its IHDR chunk) and of more than 20 kB (an empty
# plot is smaller), and each data file behind them non-empty.  The last line is
# "N passed, M failed".  Usage: tests/figures.sh build/figures
set -u
dir=$1
p=0 f=0
ok() { p=$((p + 1)); }
bad() { f=$((f + 1)); echo "FAIL: $*"; }
for name in temperature viscosity temperature_difference rates eigenvalues critical_condition \
            multi_fold stability_diagram transients; do
  png=$dir/$name.png
  sig=$(head -c 8 "$png" 2>/dev/null | od -An -tx1 | tr -d ' \n')
  wh=$(od -An -tu1 -j16 -N8 "$png" 2>/dev/null |
       awk '{print ($1*16777216 + $2*65536 + $3*256 + $4) "x" ($5*16777216 + $6*65536 + $7*256 + $8)}')
  size=$(wc -c <"$png" 2>/dev/null || echo 0)
  case $wh in 800x600 | 800x800) dims=ok ;; *) dims=bad ;; esac
  if [ "$sig" = "89504e470d0a1a0a" ] && [ "$dims" = ok ] && [ "$size" -gt 20000 ]; then ok
  else bad "figure $png: signature $sig, size $wh, $size bytes"; fi
done
for data in "$dir"/data/*.csv; do
  [ -s "$data" ] && ok || bad "empty data file $data"
done
echo "figure tests: $p passed, $f failed"
echo "$p passed, $f failed"
[ "$f" -eq 0 ]
