#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks that make paper wrote every figure and data file, well formed:
# PNG signature and a plausible size, numeric rows, no NaN in the measured
# columns, and the series each figure draws (every e of the flow curves,
# both branches of the theory, every seed's M2, both wall rules).  Last
# line "N passed, M failed"; exit 1 if any failed.
# Usage: check.sh OUT_DIR "CK_TIMES" "STRESS_RATES"
set -u
OUT=$1 D=$1/data
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
png() {
  f=$OUT/$1.png
  if [ -f "$f" ] && [ "$(od -An -tx1 -N4 "$f" | tr -d ' ')" = 89504e47 ] && [ "$(wc -c <"$f")" -gt 8000 ]; then ok; else bad "$f missing, not a PNG or too small"; fi
}
# dat FILE MIN_ROWS COLS: at least MIN_ROWS data rows, columns COLS numeric and finite
dat() {
  f=$D/$1
  [ -f "$f" ] || { bad "$f missing"; return; }
  r=$(awk -v cols="$3" -v min="$2" 'BEGIN{n=split(cols, c, ",")}
    /^#/ || NF == 0 {next} {rows++; for (i=1;i<=n;i++) {v=$(c[i]); if (v !~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/) badv++}}
    END{r = (rows >= min && !badv) ? "ok" : "rows=" rows+0 " bad=" badv+0; print r}' "$f")
  if [ "$r" = ok ]; then ok; else bad "$f: $r"; fi
}
# varies FILE COL: the column is not a constant (a series read from the wrong
# CSV column, e.g. the summary's M2 instead of the series', would be one)
varies() {
  f=$D/$1
  awk -v c="$2" '/^#/ || NF == 0 {next} {v=$c+0; if (n++ == 0 || v < lo) lo=v; if (n == 1 || v > hi) hi=v}
    END{exit !(n > 1 && hi - lo > 1e-6 * (hi > -lo ? hi : -lo))}' "$f" && ok || bad "$f: column $2 is constant"
}
for p in flow_T flow_eta flow_dT m2 m2_fit ck snapshots effective pk_ratio walls_eta walls_profiles; do png "$p"; done
# values finite; an error bar is finite or nan where md found no plateau
# (a run too short to say: every QUICK run)
dat flow_md.dat 4 1,2,3,5,7,9,10
# rows FILE AWK_CONDITION MIN WHAT: at least MIN data rows satisfy it
rows() {
  n=$(awk "/^#/ || NF == 0 {next} ($2) {k++} END {print k + 0}" "$D/$1" 2>/dev/null)
  [ "${n:-0}" -ge "$3" ] && ok || bad "$D/$1: ${n:-0} rows with $4, want at least $3"
}
for e in 0.99 0.9 0.7; do
  dat "theory_flow_e$e.dat" 100 2,3,4,5
  rows "theory_flow_e$e.dat" '$1 == "upper"' 50 "the upper branch"
  rows "theory_flow_e$e.dat" '$1 == "lower"' 20 "the lower branch"
  dat "bagnold_e$e.dat" 40 1,2,3,4
  rows flow_md.dat "\$1 == $e" 1 "MD at e = $e"
done
rows flow_md.dat '($4 > 0 || $4 == "nan") && ($6 > 0 || $6 == "nan") && ($8 > 0 || $8 == "nan")' 4 "error bars > 0 or nan"
[ -n "${QUICK:-}" ] || rows flow_md.dat '$4 > 0 && $6 > 0' 2 "converged error bars of T and eta"
for w in bounce-back printed; do rows walls.dat "\$1 == \"$w\"" 2 "the $w rule"; done
dat m2_fit.dat 4 1,2,4,5,6,7,8
for f in "$D"/m2_N*_s*.dat; do dat "$(basename "$f")" 50 1,2; varies "$(basename "$f")" 2; done
dat ck_fit.dat 2 1,2,3,4,5
for t in $2; do dat "snap_t$t.dat" 100 1,2,3,4; done
for f in "$D"/eff_g*.dat; do dat "$(basename "$f")" 5 1,2,3,4,5,6,7,8; done
dat eff_collapse.dat 2 2,3
for g in $3; do dat "stress_g$g.dat" 5 1,2,5,8; done
dat pk_summary.dat 2 3,4,5,6,7,8,10
dat walls.dat 4 2,3,4,6
dat profile_bounce-back.dat 8 1,2,3
dat profile_printed.dat 8 1,2,3
[ -s "$OUT/summary.txt" ] && ok || bad "$OUT/summary.txt empty"
echo "paper check: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
