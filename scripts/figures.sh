#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The kinetic-theory figures (docs/figures.md): PNG, gnuplot pngcairo, 800 px
# wide.  Every number plotted comes from the sqwell CLI, read by column name
# (scripts/csvcol.sh) into the data files of OUT/data/, each with a header
# that the figure reads by name too; tests/figures.sh checks that each data
# file holds the rows and series its figure draws.
# Usage: scripts/figures.sh build/sqwell [--e E] [--lambda L] [--phi PHI] [--out DIR]
# (default: the paper's e = 0.99, lambda = 1.5, phi = 0.01 into build/figures;
# other parameters into build/figures/e<E>_lambda<L>_phi<PHI> unless --out)
set -eu
S=$1
shift
E=0.99 LAM=1.5 PHI=0.01 OUT=
while [ $# -gt 0 ]; do
  case $1 in
  --e | --lambda | --phi | --out)
    [ $# -ge 2 ] || { echo "figures.sh: $1 needs a value" >&2; exit 2; }
    case $1 in --e) E=$2 ;; --lambda) LAM=$2 ;; --phi) PHI=$2 ;; *) OUT=$2 ;; esac
    shift 2 ;;
  *) echo "usage: scripts/figures.sh SQWELL [--e E] [--lambda L] [--phi PHI] [--out DIR]" >&2; exit 2 ;;
  esac
done
. "$(dirname "$0")/csvcol.sh"
PAPER=$(awk -v e="$E" -v l="$LAM" -v p="$PHI" 'BEGIN{print (e == 0.99 && l == 1.5 && p == 0.01) ? 1 : 0}')
[ -n "$OUT" ] || { [ "$PAPER" = 1 ] && OUT=build/figures || OUT=build/figures/e${E}_lambda${LAM}_phi$PHI; }
D=$OUT/data
mkdir -p "$D"
M="--e $E --lambda $LAM --phi $PHI"
# the parameters are checked by the CLI itself (exit 2 with its message)
"$S" $M critical >/dev/null
csv() { "$S" --format csv "$@"; }

# ---- data ---------------------------------------------------------------
csv $M critical >"$D/critical.csv"
Tc=$(val "$D/critical.csv" T_c)
gc=$(val "$D/critical.csv" gammadot_c)
etac=$(val "$D/critical.csv" eta_c)
C1=$(val "$D/critical.csv" C1)
C2=$(val "$D/critical.csv" C2)
Tlb=$(val "$D/critical.csv" T_lb)
Tnu0=$(cols "$D/critical.csv" T_nu0 | sed -n 2p)
[ -n "$Tnu0" ] || Tnu0=NaN
Tlo=$(awk -v t="$Tlb" 'BEGIN{printf "%.17g", t * 1.0005}')
# the shear-rate range of the figures: from just below gammadot_c to 25 gammadot_c
glo=$(awk -v g="$gc" 'BEGIN{print 0.66 * g}')
ghi=$(awk -v g="$gc" 'BEGIN{print 25 * g}')

# FIGURES_REUSE=1: redraw from the data files of the last call
if [ -z "${FIGURES_REUSE:-}" ]; then
# flow curve, both branches (exists,T,gammadot,eta,dT,stable), rows with a state
csv $M flow --Tmin "$Tlo" --Tmax 3000 --points 600 | cols - exists T gammadot eta dT stable |
  awk -F, 'NR == 1 || $1 == "true"' >"$D/flow.csv"
# near the critical point, for the insets
csv $M flow --Tmin "$(awk -v t="$Tc" 'BEGIN{print 0.7*t}')" --Tmax "$(awk -v t="$Tc" 'BEGIN{print 1.4*t}')" --points 200 |
  cols - exists T gammadot eta dT stable | awk -F, 'NR == 1 || $1 == "true"' >"$D/flow_zoom.csv"
# Bagnold references (gammadot,T,eta,dT) over that range
{
  echo "gammadot,T,eta,dT"
  for g in $(awk -v a="$glo" -v b="$ghi" 'BEGIN{for (i = 0; i <= 60; i++) printf "%.10g\n", a * (b/a)^(i/60)}'); do
    # (hard spheres: bagnold reads e and phi, and refuses --lambda as unused)
    csv --e "$E" --phi "$PHI" bagnold --gammadot "$g" | cols - gammadot T eta dT | sed -n 2p
  done
} >"$D/bagnold.csv"
# rates over T (T,nu,zeta,dnu_dT,dzeta_dT)
{
  echo "T,nu,zeta,dnu_dT,dzeta_dT"
  for T in $(awk 'BEGIN{for (i = 0; i <= 150; i++) printf "%.17g\n", 0.002 * 10^(i * 7.0 / 150)}'); do
    csv $M rates --T "$T" | cols - T nu zeta dnu_dT dzeta_dT | sed -n 2p
  done
} >"$D/rates.csv"
# eigenvalues of both matrices along the flow curve (T,re1,re2,re3,s_linear)
eig() { # T MATRIX
  csv $M stability --T "$1" --matrix "$2" --s-linear yes | cols - s_linear re |
    awk -F, -v T="$1" 'NR > 1 {r[NR-1] = $2; s = $1} END{print T "," r[1] "," r[2] "," r[3] "," s}'
}
echo "T,re1,re2,re3,s_linear" >"$D/eig_fixed.csv"
echo "T,re1,re2,re3,s_linear" >"$D/eig_paper.csv"
for T in $(awk -v lo="$Tlo" 'BEGIN{for (i = 0; i <= 120; i++) printf "%.17g\n", lo * (300/lo)^(i/120)}'); do
  eig "$T" fixed-shear >>"$D/eig_fixed.csv"
  eig "$T" paper >>"$D/eig_paper.csv"
done
# stability diagram: critical point against e for several lambda (lambda,e,T_c,gammadot_c),
# one process and one table build per lambda (sqwell map); points without one are left out
elist=$(awk 'BEGIN{for (i = 0; i <= 24; i++) printf "%s%.10g", (i ? "," : ""), 1 - 10^(-0.5 - i * 3.0 / 24)}')
csv --phi "$PHI" map --e-list "$elist" --lambda-list 1.2,1.5,2,3 | cols - lambda e status T_c gammadot_c |
  awk -F, 'NR == 1 || $3 == "ok"' >"$D/diagram.csv"
# transients above and below gammadot_c (t,T per run)
for spec in "1.5 0.05" "1.5 1" "1.5 20" "1.05 1" "0.9 1" "0.5 1"; do
  set -- $spec
  g=$(awk -v f="$1" -v g="$gc" 'BEGIN{printf "%.17g", f * g}')
  T0=$(awk -v t="$2" -v lb="$Tlb" 'BEGIN{print (t > 1.1 * lb) ? t : 1.1 * lb}')
  csv $M evolve --gammadot "$g" --T0 "$T0" --time 1e7 --points 400 | cols - t T >"$D/evolve_$1_$2.csv"
done

# a flow curve that folds three times (e = 0.9999, lambda = 1.2, always):
# the pieces, the folds (kind,T,gammadot) and where a slow ramp jumps: from
# a fold of the cold stable piece to the hot piece
MF="--e 0.9999 --lambda 1.2 --phi 0.01"
csv $MF critical | cols - kind T gammadot >"$D/multi_folds.csv"
mlb=$(csv $MF critical | cols - T_lb | sed -n 2p)
csv $MF flow --Tmin "$(awk -v t="$mlb" 'BEGIN{printf "%.17g", t * 1.02}')" --Tmax 1 --points 900 |
  cols - exists T gammadot stable | awk -F, 'NR == 1 || $1 == "true"' >"$D/multi_flow.csv"
echo "gammadot,T_fold,T_hot" >"$D/multi_jumps.csv"
for k in 3 4; do # rows 3 and 4: the second and third fold (header first)
  g=$(sed -n "${k}p" "$D/multi_folds.csv" | cut -d, -f3)
  Tf=$(sed -n "${k}p" "$D/multi_folds.csv" | cut -d, -f2)
  Thot=$(csv $MF shear --gammadot "$g" | cols - T | sed -n 2p)
  echo "$g,$Tf,$Thot" >>"$D/multi_jumps.csv"
done

# steady MD states beside the theory (scripts/md_theory.sh; the paper's
# parameters only), the header of the stored file is its last comment line
MDSRC=data/md_theory_vs_md.csv
if [ "$PAPER" = 1 ]; then
  awk '/^#/ {h = $0; next} !done {sub(/^# */, "", h); print h; done = 1} {print}' "$MDSRC" |
    cols - gammadot T_md T_err eta_md eta_err dT_md dT_err T_theory eta_theory dT_theory >"$D/md.csv"
fi

fi

# ---- figures ------------------------------------------------------------
# One style: enhanced text, 13 pt, the key below the plot (never over the
# data), decades labelled 10^k, the parameters in the title; where the data
# come from is in docs/figures.md, not in the key.
PAR=$(awk -v e="$E" -v l="$LAM" -v p="$PHI" 'BEGIN{printf "e = %s, {/Symbol l} = %s, {/Symbol f} = %s", e, l, p}')
STYLE='set terminal pngcairo enhanced size 800,600 font "Sans,13"
set datafile separator ","; set datafile columnheaders
set key outside below center horizontal spacing 1.1 samplen 3
set border lw 1.2; set xtics out nomirror; set ytics out nomirror; set grid lc rgb "#e8e8e8"
shade = "fc rgb \"#e4e4e4\" fs solid 1 noborder behind"
up(c) = strcol("stable") eq "true" ? column(c) : NaN
lo(c) = strcol("stable") eq "false" ? column(c) : NaN'
# gp: the style and a gnuplot script from stdin, run from a file (gnuplot
# 5.4 does not read a { } block from a pipe)
gp() {
  _g=$(mktemp "${TMPDIR:-/tmp}/figures.XXXXXX")
  { echo "$STYLE"; cat; } >"$_g"
  gnuplot -e "Tc=$Tc; gc=$gc; etac=$etac; C1=$C1; C2=$C2; Tlb=$Tlb; Tnu0=$Tnu0; \
    PHI=$PHI; E=$E; glo=$glo; ghi=$ghi; PAPER=$PAPER; D='$D'; OUT='$OUT'; PAR='$PAR'" "$_g" || { rm -f "$_g"; return 1; }
  rm -f "$_g"
}

# temperature, viscosity, temperature difference: the flow curve's branches,
# Bagnold, the MD states (paper's parameters), an inset on the critical point
# (T and eta); below, the MD states' relative deviation from the theory with
# their error bars (on the log axes above the bars are smaller than the points)
steady_fig() { # FILE QUANTITY TITLE YLABEL BAGNOLD_KEY YRANGE INSET(0|1)
  gp <<EOF
set output OUT.'/$1'
set terminal pngcairo enhanced size 800,800 font "Sans,13"
q = "$2"; inset = $7; low = PAPER || inset
xl = "shear rate {/Symbol g}* = {/Symbol g}(md^2/{/Symbol e})^{1/2}"
set multiplot
set lmargin at screen 0.13; set rmargin at screen 0.95
set origin 0, (low ? 0.36 : 0); set size 1, (low ? 0.64 : 1)
set logscale xy; set format y "10^{%L}"; set format x "%g"
set xtics (0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10); set mxtics 10; set ytics 10; set mytics 10
set xlabel xl
set ylabel "$4"
set title "$3 (".PAR.")"
set object 1 rect from graph 0, graph 0 to first gc, graph 1 @shade
set label 1 "no uniform\nsteady state" at graph 0.02, graph 0.93 tc rgb "#555555" font ",11"
md = PAPER ? "D.'/md.csv' u 'gammadot':(column(q.'_md')):(column(q.'_err')) w yerrorbars pt 7 ps 1.1 lw 1.5 lc rgb 'black' t 'MD, N = 1372'," : ""
law = sqrt(C2**2 * etac**2 / (C1 * gc))
sqk = "{/Symbol h}_c {/Symbol \261} A({/Symbol g}* - {/Symbol g}_c)^{1/2}"
sq = q eq "eta" ? "[gc:gc*1.05] etac + law*sqrt(x - gc) w l dt 3 lw 2.5 lc rgb '#27ae60' t sqk, [gc:gc*1.05] etac - law*sqrt(x - gc) w l dt 3 lw 2.5 lc rgb '#27ae60' notitle," : ""
crit = inset ? "'+' u (gc):(q eq 'T' ? Tc : etac) every ::0::0 w p pt 6 ps 1.6 lw 2 lc rgb '#555555' t 'critical point'," : ""
set yrange $6
plot [glo:ghi] D.'/flow.csv' u (up("gammadot")):(up(q)) w l lw 2.5 lc rgb "#1f5fbf" t "upper branch (stable)", \
     D.'/flow.csv' u (lo("gammadot")):(lo(q)) w l lw 2 dt (8,4) lc rgb "#c0392b" t "lower branch (unstable)", \
     D.'/bagnold.csv' u "gammadot":q w l dt 2 lw 1.5 lc rgb "black" t "$5", \
     @md @crit @sq NaN notitle
unset object 1; unset label 1; unset title; unset key
set tmargin 1.5
if (PAPER) {
  set origin 0, 0; set size (inset ? 0.56 : 1), 0.36
  set lmargin at screen 0.13; set rmargin at screen (inset ? 0.53 : 0.95)
  set logscale x; unset logscale y; set format x "%g"; set format y "%g"
  set xtics (0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10); set mxtics 10; set ytics autofreq; set mytics 2
  set xlabel xl; set ylabel "MD/theory - 1 (%)"
  set title "MD against theory (upper branch)" font ",12"
  # three to five labelled ticks whatever the spread
  stats D.'/md.csv' u (100*(column(q."_md")/column(q."_theory") - 1)) nooutput
  lo = STATS_min; hi = STATS_max
  stats D.'/md.csv' u (100*column(q."_err")/column(q."_theory")) nooutput
  r = hi - lo + 2 * STATS_max; st = 10**floor(log10(r)); st = r/st > 5 ? 2*st : r/st < 2 ? st/2 : st
  set ytics st; set autoscale y; set offsets 0, 0, 1, 1
  plot [glo:ghi] D.'/md.csv' u "gammadot":(100*(column(q."_md")/column(q."_theory") - 1)):(100*column(q."_err")/column(q."_theory")) w yerrorbars pt 7 ps 1.1 lw 1.5 lc rgb "black", \
       0 w l lc rgb "#1f5fbf" lw 1.5
  set offsets 0, 0, 0, 0
}
if (inset) {
  set origin (PAPER ? 0.56 : 0), 0; set size (PAPER ? 0.44 : 1), 0.36
  set lmargin at screen (PAPER ? 0.66 : 0.13); set rmargin at screen 0.95
  unset logscale
  set xlabel "{/Symbol g}*"; set ylabel (q eq "T" ? "T*" : "{/Symbol h}*")
  set title "near the critical point" font ",12"
  set object 2 rect from graph 0, graph 0 to first gc, graph 1 @shade
  st = 2 * 10**floor(log10(gc*0.016/2.5))
  set xtics st format "%g"; set format y "%g"; set ytics autofreq; set mxtics 2; set mytics 2
  set autoscale y
  plot [gc*0.996:gc*1.012] D.'/flow_zoom.csv' u (up("gammadot")):(up(q)) w l lw 2.5 lc rgb "#1f5fbf", \
       D.'/flow_zoom.csv' u (lo("gammadot")):(lo(q)) w l lw 2 dt (8,4) lc rgb "#c0392b", \
       '+' u (gc):(q eq "T" ? Tc : etac) every ::0::0 w p pt 7 ps 1 lc rgb "black", @sq NaN
}
unset multiplot
EOF
}
steady_fig temperature.png T "Temperature against shear rate" "temperature T* = T/{/Symbol e}" \
  "Bagnold T_B" "[*:*]" 1
steady_fig viscosity.png eta "Viscosity against shear rate" "viscosity {/Symbol h}* = {/Symbol h}d^2/(m{/Symbol e})^{1/2}" \
  "Bagnold {/Symbol h}_B" "[1e-3:*]" 1
steady_fig temperature_difference.png dT "Temperature difference against shear rate" \
  "temperature difference {/Symbol D}T* = {/Symbol D}P*" "Bagnold {/Symbol D}T_B" "[*:*]" 0

# rates: nu and zeta on one axis, their crossing T_lb and nu's zero T_nu0
# marked; inset: zeta/T^(1/2) at high T against its hard-sphere limit
# (5/6)(1 - e) (16/5) n* pi^(1/2), n* = 6 phi / pi (docs/physics.md)
gp <<'EOF'
set output OUT.'/rates.png'
set multiplot
set logscale x; set format x "10^{%L}"; set mxtics 10
set xlabel "temperature T* = T/{/Symbol e}"
set ylabel "rate {/Symbol \264} (md^2/{/Symbol e})^{1/2}"
set title "Collision frequency {/Symbol n} and cooling rate {/Symbol z} (".PAR.")"
set arrow 1 from Tlb, graph 0 to Tlb, graph 0.42 nohead dt 3 lc rgb "#555555"
set label 1 "T_{lb}: {/Symbol n} = {/Symbol z}" at Tlb*1.15, graph 0.06 font ",11"
if (Tnu0 == Tnu0) { set arrow 2 from Tnu0, graph 0 to Tnu0, graph 0.42 nohead dt 2 lc rgb "#888888"; \
  set label 2 "T_{{/Symbol n}0}: {/Symbol n} = 0" right at Tnu0/1.15, graph 0.06 font ",11" }
plot [0.002:3] D.'/rates.csv' u "T":"nu" w l lw 2.5 lc rgb "#1f5fbf" t "collision frequency {/Symbol n}*", \
     D.'/rates.csv' u "T":"zeta" w l dt 2 lw 2.5 lc rgb "#c0392b" t "cooling rate {/Symbol z}*", \
     0 w l lc rgb "#aaaaaa" notitle
unset title; unset arrow 1; unset arrow 2; unset label 1; unset label 2; unset key; unset grid
set origin 0.14, 0.45; set size 0.42, 0.38
set xlabel "T*" offset 0,0.8 font ",11"; set ylabel "{/Symbol z}*/T*^{1/2}" offset 1.5,0 font ",11"
set xtics font ",10" in mirror; set ytics font ",10" in mirror
set label 3 "hard-sphere limit" at graph 0.35, graph 0.3 font ",10"
set label 4 "(5/6)(1-e)(16/5)n*{/Symbol p}^{1/2}" at graph 0.35, graph 0.18 font ",10"
nstar = 6*PHI/pi
plot [1:10000] D.'/rates.csv' u "T":(column("zeta")/sqrt(column("T"))) w l lw 2.5 lc rgb "#c0392b", \
     5*(1 - E)/6*16/5*nstar*sqrt(pi) w l dt 2 lc rgb "black"
unset multiplot
EOF

gp <<'EOF'
set output OUT.'/eigenvalues.png'
set terminal pngcairo enhanced size 800,800 font "Sans,13"
set multiplot layout 2,1
set logscale x; set format x "10^{%L}"; set mxtics 10
set xlabel "temperature T*"
set lmargin 12; set rmargin 4
set ylabel "Re s_1 ({/Symbol e}/md^2)^{1/2}"
set title "Leading eigenvalue along the steady curve (".PAR.")"
set arrow 1 from Tc, graph 0 to Tc, graph 1 nohead dt 3 lc rgb "#555555"
set label 1 "T_c" at Tc*1.15, graph 0.06 font ",11"
set yrange [-0.006:0.006]; set format y "%g"
plot D.'/eig_fixed.csv' u "T":"re1" w l lw 2.5 lc rgb "#1f5fbf" t "fixed-shear Jacobian, s_1", \
     D.'/eig_fixed.csv' u "T":"s_linear" every 3 w p pt 6 ps 1 lc rgb "#1f5fbf" t "s_{linear} = -A_3/A_2", \
     D.'/eig_paper.csv' u "T":"re1" w l lw 2.5 dt 2 lc rgb "#c0392b" t "paper's M: zero mode", 0 w l lc rgb "#aaaaaa" notitle
set title "The other two eigenvalues (a complex pair where they coincide)"
set ylabel "Re s_{2,3} ({/Symbol e}/md^2)^{1/2}"
set yrange [-2.2:0.1]
plot D.'/eig_fixed.csv' u "T":"re2" w l lw 2.5 lc rgb "#1f5fbf" t "fixed shear, s_2", \
     D.'/eig_fixed.csv' u "T":"re3" every 4 w p pt 2 ps 1 lc rgb "#1f5fbf" t "fixed shear, s_3", \
     D.'/eig_paper.csv' u "T":"re2" w l lw 2.5 dt 2 lc rgb "#c0392b" t "M, s_2", \
     D.'/eig_paper.csv' u "T":"re3" every 4 w p pt 6 ps 1 lc rgb "#c0392b" t "M, s_3"
unset multiplot
EOF

# F(T) spans 1e-6 ... 1e-1 of both signs: an axis linear within +-1e-6 and
# logarithmic beyond (asinh), labelled at the decades
gp <<'EOF'
set output OUT.'/critical_condition.png'
F0 = 1e-6
s(f) = asinh(f/F0/2)
set logscale x; set format x "10^{%L}"; set mxtics 10
set xlabel "temperature T*"
set ylabel "F(T*) = ({/Symbol n}-2{/Symbol z}){/Symbol z}{/Symbol n}' + {/Symbol n}^2{/Symbol z}'   (linear within {/Symbol \261}10^{-6})"
set title "Critical condition F(T) (".PAR.")"
set ytics ("0" 0)
do for [k = -5:-1] { set ytics add (sprintf("10^{%d}", k) s(10**k)); set ytics add (sprintf("-10^{%d}", k) s(-10**k)) }
set object 1 rect from graph 0, graph 0 to first Tlb, graph 1 @shade
set label 1 "T < T_{lb}:\nno steady state" at graph 0.01, graph 0.9 tc rgb "#555555" font ",11"
set label 2 sprintf("T_c = %.6f", Tc) at Tc*1.3, s(0) - 1.2 font ",11"
F(n, z, dn, dz) = (n - 2*z)*z*dn + n*n*dz
plot [0.002:20000] D.'/rates.csv' u "T":(s(F(column("nu"), column("zeta"), column("dnu_dT"), column("dzeta_dT")))) w l lw 2.5 lc rgb "#1f5fbf" t "F(T*)", \
     0 w l lc rgb "#aaaaaa" notitle, '+' u (Tc):(0) every ::0::0 w p pt 7 ps 1.5 lc rgb "#c0392b" t "its root T_c"
EOF

gp <<'EOF'
set output OUT.'/stability_diagram.png'
set terminal pngcairo enhanced size 800,800 font "Sans,13"
set multiplot layout 2,1
set logscale xy; set format x "10^{%L}"; set format y "10^{%L}"; set mxtics 10
set xlabel "inelasticity 1 - e"; set xrange [2e-4:0.5]
set ylabel "critical shear rate {/Symbol g}_c*"
set key outside right top vertical
set title sprintf("No uniform shear below {/Symbol g}_c ({/Symbol f} = %g)", PHI)
plot for [l in "1.2 1.5 2 3"] D.'/diagram.csv' u (column("lambda") == l+0 ? 1 - column("e") : NaN):"gammadot_c" w lp pt 7 ps 0.6 lw 2 t sprintf("{/Symbol l} = %s", l)
unset title
set ylabel "critical temperature T_c*"
unset logscale y; set format y "%g"
plot for [l in "1.2 1.5 2 3"] D.'/diagram.csv' u (column("lambda") == l+0 ? 1 - column("e") : NaN):"T_c" w lp pt 7 ps 0.6 lw 2 t sprintf("{/Symbol l} = %s", l)
unset multiplot
EOF

gp <<'EOF'
set output OUT.'/transients.png'
set logscale xy; set format x "10^{%L}"; set format y "10^{%L}"; set mxtics 10; set mytics 10
set xlabel "time t* = t ({/Symbol e}/md^2)^{1/2}"
set ylabel "temperature T*"
set rmargin 4
set title "Transients at fixed shear rate (".PAR.")"
set arrow 1 from graph 0, first Tlb to graph 1, first Tlb nohead dt 3 lc rgb "#555555"
set label 1 "T_{lb}" at graph 0.92, first Tlb*1.4 font ",11"
plot [1:*] D.'/evolve_1.5_0.05.csv' u "t":"T" w l lw 2.5 lc rgb "#08306b" t "{/Symbol g} = 1.5 {/Symbol g}_c, T_0 = 0.05", \
     D.'/evolve_1.5_1.csv' u "t":"T" w l lw 2.5 dt 2 lc rgb "#2171b5" t "{/Symbol g} = 1.5 {/Symbol g}_c, T_0 = 1", \
     D.'/evolve_1.5_20.csv' u "t":"T" w l lw 2.5 lc rgb "#6baed6" t "{/Symbol g} = 1.5 {/Symbol g}_c, T_0 = 20", \
     D.'/evolve_1.05_1.csv' u "t":"T" w l lw 2.5 lc rgb "#27ae60" t "{/Symbol g} = 1.05 {/Symbol g}_c, T_0 = 1", \
     D.'/evolve_0.9_1.csv' u "t":"T" w l lw 2.5 lc rgb "#e67e22" t "{/Symbol g} = 0.9 {/Symbol g}_c: runs cold", \
     D.'/evolve_0.5_1.csv' u "t":"T" w l lw 2.5 dt 4 lc rgb "#c0392b" t "{/Symbol g} = 0.5 {/Symbol g}_c: runs cold"
EOF

gp <<'EOF'
set output OUT.'/multi_fold.png'
set logscale y; set format y "10^{%L}"; set mytics 10
set xlabel "shear rate 10^3 {/Symbol g}*"
set ylabel "temperature T*"
set title "A flow curve that folds three times (e = 0.9999, {/Symbol l} = 1.2, {/Symbol f} = 0.01)"
set style arrow 1 head filled size screen 0.015,20 lw 1.5 lc rgb "#555555"
stats D.'/multi_folds.csv' u "gammadot" nooutput
gc3 = STATS_min
set arrow 1 from first gc3*1e3, graph 0.9 to first gc3*1e3, graph 0.02 nohead dt 3 lc rgb "#555555"
set label 1 "{/Symbol g}_c" at first gc3*1e3, graph 0.94 center tc rgb "#555555"
set object 1 rect from graph 0, graph 0 to first gc3*1e3, graph 1 @shade
plot [1.724:1.736] D.'/multi_flow.csv' u (up("gammadot")*1e3):(up("T")) w p pt 7 ps 0.35 lc rgb "#1f5fbf" t "stable pieces (0, 2)", \
     D.'/multi_flow.csv' u (lo("gammadot")*1e3):(lo("T")) w p pt 7 ps 0.35 lc rgb "#c0392b" t "unstable pieces (1, 3)", \
     D.'/multi_jumps.csv' u (column("gammadot")*1e3):"T_fold":(0):(column("T_hot")-column("T_fold")) w vectors as 1 t "jump of a slow ramp", \
     D.'/multi_folds.csv' u (column("gammadot")*1e3):"T" w p pt 6 ps 2 lw 2 lc rgb "black" t "folds"
EOF
ls "$OUT"/*.png
