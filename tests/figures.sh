#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks the figures of `make figures` (scripts/figures.sh): each a PNG 800
# pixels wide and 600 or 800 high (read from its IHDR chunk) and of more than
# 20 kB, and each data file holds what its figure draws: the named columns,
# numeric and finite, enough rows, and every series (both branches, the
# folds, the MD states, each lambda ...), so that a figure that lost its
# content (a column read from the wrong place, an empty series) fails here.
# The last line is "N passed, M failed".  Usage: tests/figures.sh build/figures
set -u
dir=$1
D=$dir/data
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

# has FILE MIN_ROWS NAME...: a CSV with these columns by name and at least
# MIN_ROWS rows, the columns numeric and finite (a NAME ending in ":b" is a
# boolean true|false, ":s" any non-empty word)
has() {
  file=$D/$1 min=$2
  shift 2
  [ -s "$file" ] || { bad "$file missing or empty"; return; }
  r=$(awk -F, -v want="$*" -v min="$min" '
    NR == 1 {n = split(want, w, " ")
      for (i = 1; i <= n; i++) {t[i] = "n"; if (w[i] ~ /:[bs]$/) {t[i] = substr(w[i], length(w[i])); w[i] = substr(w[i], 1, length(w[i]) - 2)}
        c[i] = 0; for (j = 1; j <= NF; j++) if ($j == w[i]) c[i] = j
        if (!c[i]) {print "no column " w[i]; bad = 1; exit}}
      next}
    {rows++; for (i = 1; i <= n; i++) {v = $(c[i])
      if (t[i] == "n" && (v !~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/)) {print "row " NR ": " w[i] " = \"" v "\" not a finite number"; bad = 1; exit}
      if (t[i] == "b" && v != "true" && v != "false") {print "row " NR ": " w[i] " = \"" v "\" not true|false"; bad = 1; exit}
      if (t[i] == "s" && v == "") {print "row " NR ": " w[i] " empty"; bad = 1; exit}}}
    END {if (!bad && rows < min) print rows + 0 " rows, want at least " min}' "$file")
  [ -z "$r" ] && ok || bad "$file: $r"
}
# count FILE AWK_CONDITION MIN WHAT: at least MIN rows satisfy the condition
# (column names as col["name"])
count() {
  file=$D/$1
  # $c_NAME -> $J by the header, longest names first ($c_T_err before $c_T)
  cond=$(head -n 1 "$file" 2>/dev/null | tr ',' '\n' | awk '{print length($0), NR, $0}' | sort -rn |
    awk -v c="$2" '{k = "$c_" $3; while ((i = index(c, k)) > 0) c = substr(c, 1, i - 1) "$" $2 substr(c, i + length(k))}
      END {print c}')
  case $cond in *'$c_'*) bad "$file: no column for $cond"; return ;; esac
  n=$(awk -F, "NR > 1 && ($cond) {k++} END {print k + 0}" "$file" 2>/dev/null)
  [ "${n:-0}" -ge "$3" ] && ok || bad "$file: ${n:-0} rows with $4, want at least $3"
}

# temperature, viscosity, temperature_difference (and the insets)
has critical.csv 1 T_c gammadot_c eta_c C1 C2 T_lb
has flow.csv 300 T gammadot eta dT stable:b
count flow.csv '$c_stable == "true"' 30 "stable (upper branch)"
count flow.csv '$c_stable == "false"' 30 "unstable (lower branch)"
has flow_zoom.csv 100 T gammadot eta stable:b
count flow_zoom.csv '$c_stable == "true"' 30 "stable (upper branch)"
count flow_zoom.csv '$c_stable == "false"' 30 "unstable (lower branch)"
has bagnold.csv 40 gammadot T eta dT
if [ -e "$D/md.csv" ] || [ "$(basename "$dir")" = figures ]; then
  has md.csv 5 gammadot T_md T_err eta_md eta_err dT_md dT_err T_theory eta_theory dT_theory
  count md.csv '$c_T_err > 0 && $c_eta_err > 0 && $c_dT_err > 0' 5 "error bars > 0"
fi
# rates: nu and zeta cross at T_lb (both sides sampled), nu changes sign
has rates.csv 100 T nu zeta dnu_dT dzeta_dT
count rates.csv '$c_nu < $c_zeta' 5 "nu < zeta (below T_lb)"
count rates.csv '$c_nu > $c_zeta' 5 "nu > zeta (above T_lb)"
count rates.csv '$c_T >= 1000' 5 "T >= 1000 (the inset's hard-sphere limit)"
# eigenvalues: three of each matrix at every T, both signs of s_1 (T_c inside)
for m in fixed paper; do has "eig_$m.csv" 100 T re1 re2 re3 s_linear; done
count eig_fixed.csv '$c_re1 > 0' 10 "Re s_1 > 0 (below T_c)"
count eig_fixed.csv '$c_re1 < 0' 10 "Re s_1 < 0 (above T_c)"
# critical condition: F from the rates (above), its root T_c (critical.csv)
# stability diagram: every lambda drawn
has diagram.csv 40 lambda e T_c gammadot_c
for l in 1.2 1.5 2 3; do count diagram.csv "\$c_lambda == $l" 10 "lambda = $l"; done
# transients: six runs
for r in 1.5_0.05 1.5_1 1.5_20 1.05_1 0.9_1 0.5_1; do has "evolve_$r.csv" 10 t T; done
# multi_fold: the pieces, three fold markers (minimum, maximum, minimum), two jumps up
has multi_flow.csv 300 T gammadot stable:b
count multi_flow.csv '$c_stable == "true"' 50 "stable pieces"
count multi_flow.csv '$c_stable == "false"' 50 "unstable pieces"
has multi_folds.csv 3 kind:s T gammadot
count multi_folds.csv '$c_kind == "minimum" || $c_kind == "maximum"' 3 "a fold kind (minimum|maximum)"
has multi_jumps.csv 2 gammadot T_fold T_hot
count multi_jumps.csv '$c_T_hot > 2 * $c_T_fold' 2 "a jump up to the hot piece"

echo "figure tests: $p passed, $f failed"
echo "$p passed, $f failed"
[ "$f" -eq 0 ]
