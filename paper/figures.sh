#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Figures of make paper (paper/run.sh), drawn from the data files only,
# each column taken by the name in its file's "# name ..." header (dcol,
# scripts/csvcol.sh: a missing one stops the script).  One style with make
# figures: enhanced text, the key beside or below the data, decades as 10^k.
# QUICK (the last argument non-empty) marks every figure "QUICK: not a result".
# Usage: figures.sh DATA_DIR OUT_DIR gammadot_c eta_B(1) "CK_TIMES" PK_BLOCK NSLAB L_WALLS [QUICK]
set -eu
D=$1 OUT=$2 gc=$3 cB=$4 CKT=$5 PKB=$6 NSLAB=$7 LW=$8 QUICK=${9:-}
. "$(dirname "$0")/../scripts/csvcol.sh"
if [ -n "$QUICK" ]; then Q="QUICK: not a result - "; else Q=""; fi
STYLE="set datafile commentschars '#'
set key outside below center horizontal spacing 1.1 samplen 3
set title font ',12'; set border lw 1.2; set xtics out nomirror; set ytics out nomirror; set grid lc rgb '#e8e8e8'
Q = '$Q'
if (strlen(Q) > 0) { set label 99 'QUICK: not a result' at screen 0.5, screen 0.55 center rotate by 25 tc rgb '#f2b8b8' font ',44' back }"
# gp FILE [W H [FONT]]: a gnuplot script from stdin into OUT/FILE, run from a
# file (gnuplot 5.4 does not read a { } block from a pipe)
gp() {
  _g=$(mktemp "${TMPDIR:-/tmp}/paperfig.XXXXXX")
  { echo "set terminal pngcairo enhanced size ${2:-800},${3:-600} font 'Sans,${4:-13}'"
    echo "set output '$OUT/$1'"; echo "$STYLE"; cat; } >"$_g"
  gnuplot "$_g" || { rm -f "$_g"; return 1; }
  rm -f "$_g"
}
lst() { ls $1 2>/dev/null | tr '\n' ' '; }
G='{/Symbol g}' ETA='{/Symbol h}' DOT='{/Symbol \327}'
XG="shear rate $G* = $G(md^2/{/Symbol e})^{1/2}"

# 1. flow curves: simulation (points with error bars), the theory's branches
# and Bagnold at each e
f=$D/flow_md.dat
ce=$(dcol "$f" e) cg=$(dcol "$f" gammadot)
for q in T eta dT; do
  case $q in
  T) c=$(dcol "$f" T) ce2=$(dcol "$f" T_err) y="temperature T* = T/{/Symbol e}" ;;
  eta) c=$(dcol "$f" eta) ce2=$(dcol "$f" eta_err) y="viscosity $ETA* = $ETA d^2/(m{/Symbol e})^{1/2}" ;;
  *) c=$(dcol "$f" dT) ce2=$(dcol "$f" dT_err) y="temperature difference {/Symbol D}T*" ;;
  esac
  tg=$(dcol "$D/theory_flow_e0.99.dat" gammadot) tq=$(dcol "$D/theory_flow_e0.99.dat" "$q")
  bg=$(dcol "$D/bagnold_e0.99.dat" gammadot) bq=$(dcol "$D/bagnold_e0.99.dat" "$q")
  plot=""
  for spec in "0.99 #1f5fbf 7" "0.9 #c0392b 5" "0.7 #27ae60 9"; do
    set -- $spec
    plot="$plot '$D/theory_flow_e$1.dat' u $tg:(strcol(1) eq 'upper' ? \$$tq : NaN) w l lw 2.5 lc rgb '$2' t 'e = $1: theory, stable',"
    plot="$plot '$D/theory_flow_e$1.dat' u $tg:(strcol(1) eq 'lower' ? \$$tq : NaN) w l lw 1.5 dt (8,4) lc rgb '$2' t 'theory, unstable',"
    plot="$plot '$D/bagnold_e$1.dat' u $bg:$bq w l lw 1.5 dt 3 lc rgb '$2' t 'Bagnold',"
    plot="$plot '$f' u $cg:(\$$ce == $1 ? \$$c : NaN):$ce2 w yerrorbars pt $3 ps 1.3 lw 1.5 lc rgb '$2' t 'MD',"
  done
  gp "flow_$q.png" 800 800 <<GP
set logscale xy; set format x "%g"; set format y "10^{%L}"; set mxtics 10; set mytics 10
set key vertical maxrows 4 font ',11' width -3
set xlabel "$XG"; set ylabel "$y"
set title Q."Steady states, Lees-Edwards ({/Symbol l} = 1.5, {/Symbol f} = 0.01)"
set xrange [0.01:3]
$( [ "$q" = eta ] && echo 'set yrange [1e-3:*]' || echo 'set yrange [*:*]' )
plot ${plot%,}
GP
done

# 2. M2(t), the 1/M2 fit, c_k, snapshots
plot=""
for f in $(lst "$D/m2_N*_s*.dat"); do
  b=$(basename "$f" .dat)
  case $b in *_s1) w=2.5 ;; *) w=1.2 ;; esac
  plot="$plot '$f' u $(dcol "$f" t):$(dcol "$f" M2) w l lw $w t '$(echo "$b" | sed 's/m2_N\([0-9]*\)_s/N = \1, seed /')',"
done
gp m2.png <<GP
set logscale y; set format y "%g"; set ytics (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000); set mytics 10
set key font ',11'
set xlabel 't* = t ({/Symbol e}/md^2)^{1/2}'; set ylabel 'mean cluster size M_2 (clusters within {/Symbol l}d)'
set title Q.'Mean cluster size at $G* = 0.01 (below ${G}_c)'
plot ${plot%,}
GP
plot="" k=0
while read -r N s rule tc a1 a1e a2 a2e K0 rms n; do
  [ "$rule" != paper ] && [ "$s" = 1 ] || continue
  m=$D/m2_N${N}_s1.dat
  k=$((k + 1)); case $k in 1) lc='#1f5fbf' ;; 2) lc='#c0392b' ;; *) lc='#27ae60' ;; esac
  plot="$plot '$m' u (\$$(dcol "$m" t) - $tc):(1/\$$(dcol "$m" M2)) w p pt 7 ps 0.7 lc rgb '$lc' t 'N = $N: t_c = $tc', ($a1 - $a2 * x) w l lw 2.5 lc rgb '$lc' t sprintf('fit: {/Symbol a}_1 = %.3f, {/Symbol a}_2 = %.4f', $a1, $a2),"
done <<EOT
$(grep -v '^#' "$D/m2_fit.dat")
EOT
gp m2_fit.png <<GP
set xrange [-20:40]; set yrange [0:*]; set key font ',11' maxrows 2
set xlabel 't* - t_c*'; set ylabel '1/M_2'
set title Q.'1/M_2 = {/Symbol a}_1 - {/Symbol a}_2 (t - t_c), fitted over 0 {/Symbol \243} t - t_c {/Symbol \243} 15 (seed 1)'
set arrow from 0, graph 0 to 0, graph 1 nohead dt 3; set arrow from 15, graph 0 to 15, graph 1 nohead dt 3
plot ${plot%,}
GP
plot="" pt=4 kmax=1 cmin=1
for t in $CKT; do
  for f in $(lst "$D/ck_N*_t$t.dat"); do
    N=$(basename "$f" | sed 's/ck_N\([0-9]*\)_t.*/\1/')
    b=$(awk -v N="$N" -v t="$t" '$1 == N && $2 == t {printf "%.2f {/Symbol \\261} %.2f", $3, $4}' "$D/ck_fit.dat")
    ck=$(dcol "$f" k) cc=$(dcol "$f" c_k)
    plot="$plot '$f' u $ck:$cc w p pt $pt ps 1.2 t 'N = $N, t* = $t: {/Symbol b} = $b',"
    kmax=$(awk -v c="$ck" -v m="$kmax" '!/^#/ && $c > m {m = $c} END{print m}' "$f")
    cmin=$(awk -v c="$cc" -v m="$cmin" '!/^#/ && $c > 0 && $c < m {m = $c} END{print m}' "$f")
    pt=$((pt + 1))
  done
done
gp ck.png 800 700 <<GP
set logscale xy; set format x "%g"; set format y '10^{%L}'; set mxtics 10; set mytics 10
set xtics (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000)
set key font ',11' maxrows 5
set xlabel 'cluster size k'; set ylabel 'c_k = n_k / N'
set xrange [0.8:$kmax * 1.5]; set yrange [$cmin / 2:1]
set title Q.'Cluster size distribution at $G* = 0.01 ({/Symbol b}: fit over 1 {/Symbol \243} k {/Symbol \243} 10)'
plot ${plot} 0.5 * x**(-2.67) w l dt 2 lc rgb 'black' t 'k^{-2.67} (paper)', 0.5 * x**(-2.5) w l dt 3 lc rgb 'gray30' t 'k^{-5/2} (Smoluchowski at gelation)'
GP
n=$(echo "$CKT" | wc -w)
smax=$(cat "$D"/snap_t*.dat | awk '!/^#/ && $4 > m {m = $4} END{print m}')
# the box: x in [0, L], y in [-L/2, L/2] (from the positions' extent)
Lb=$(cat "$D"/snap_t*.dat | awk '!/^#/ {if ($1 > m) m = $1; if (2 * $2 > m) m = 2 * $2; if (-2 * $2 > m) m = -2 * $2} END{print m}')
panels="" i=0
for t in $CKT; do
  i=$((i + 1))
  sx=$(dcol "$D/snap_t$t.dat" x) sy=$(dcol "$D/snap_t$t.dat" y) ss=$(dcol "$D/snap_t$t.dat" size)
  cb="unset colorbox"
  [ "$i" = "$n" ] && cb="set colorbox user origin screen 0.92, screen 0.18 size screen 0.02, screen 0.62"
  panels="$panels set title 't* = $t' font ',13'; $cb; set origin ($i - 1) * 0.3, 0.05; set size 0.3, 0.85; plot '$D/snap_t$t.dat' u $sx:$sy:$ss w p pt 7 ps 0.45 lc palette notitle;"
done
gp snapshots.png 1200 500 12 <<GP
set multiplot title Q.'x-y projection at $G* = 0.01; colour: the size of the particle''s cluster' font ',14'
set size ratio -1; set logscale cb; set cbrange [1:$smax]; set palette rgb 33,13,10
set cbtics (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000) font ',11'; set cblabel 'cluster size' font ',12'
set xrange [0:$Lb]; set yrange [-$Lb / 2:$Lb / 2]; set xtics 10 font ',11'; set ytics 10 font ',11'
set xlabel 'x/d' font ',12'; set ylabel 'y/d' font ',12' offset 1; unset key; unset grid
$panels
unset multiplot
GP

# 3. effective flow curve in both scalings, with Bagnold
plot1="" plot2="" pt=7
for f in $(lst "$D/eff_g*.dat"); do
  g=$(basename "$f" .dat | sed 's/eff_g//')
  plot1="$plot1 '$f' u $(dcol "$f" gammadot_eff_paper):$(dcol "$f" eta_eff_paper) w p pt $pt ps 1.1 t '$G* = $g',"
  plot2="$plot2 '$f' u $(dcol "$f" gammadot_eff_gas):$(dcol "$f" eta_eff_gas) w p pt $pt ps 1.1 t '$G* = $g',"
  pt=$((pt - 2))
done
gp effective.png 1000 600 <<GP
set multiplot layout 1,2 title Q.'{/Symbol h}_{eff} against ${G}_{eff} below ${G}_c (windows of 10 t_0; {/Symbol h} = -P^k_{xy}/$G)' font ',14'
set logscale xy; set format x '10^{%L}'; set format y '10^{%L}'; set mxtics 10; set mytics 10
set key font ',12'
set xlabel '${G}_{eff}*'; set ylabel '{/Symbol h}_{eff}*'
set title "paper: {/Symbol h}_{eff} = {/Symbol h} M_2^{-1/6}, ${G}_{eff} = $G M_2^{-5/6}"
plot $plot1 $cB * x w l lw 2 lc rgb 'black' t 'Bagnold'
set title "cluster gas: {/Symbol h}_{eff} = {/Symbol h} M_2^{+1/6}, ${G}_{eff} = $G M_2^{+5/6}"
plot $plot2 $cB * x w l lw 2 lc rgb 'black' t 'Bagnold'
unset multiplot
GP

# 4. kinetic share of the stress over time
hs=$(awk 'NR==2{print $NF}' "$D/pk_summary.dat")
for q in Pk_P Pkxy_Pxy dPk_dP; do
  p=""
  for f in $(lst "$D/pk_blocks_g*.dat"); do
    g=$(basename "$f" .dat | sed 's/pk_blocks_g//')
    p="$p '$f' u $(dcol "$f" t):$(dcol "$f" $q) w lp pt 7 ps 0.8 lw 1.5 t '$G* = $g',"
  done
  eval "plot_$q=\"\$p\""
done
gp pk_ratio.png 800 900 12 <<GP
set multiplot layout 3,1 title sprintf('%sKinetic share of the stress, blocks of %s t_0 (${G}_c = %.4f)', Q, '$PKB', $gc) font ',13'
set lmargin at screen 0.12; set rmargin at screen 0.70
set key outside right top vertical font ',11'; set xlabel 't*'
set ylabel 'P^k/P (trace)'; set logscale y; set yrange [0.5:10]; set ytics (0.5, 1, 2, 5, 10); set mytics 10
plot $plot_Pk_P $hs w l dt 2 lc rgb 'black' t 'dilute hard spheres'
set ylabel 'P^k_{xy}/P_{xy}'; unset logscale y; set yrange [0.5:2]; set ytics 0.25; set mytics 1
plot $plot_Pkxy_Pxy $hs w l dt 2 lc rgb 'black' t 'dilute hard spheres'
set ylabel '{/Symbol D}P^k/{/Symbol D}P'
plot $plot_dPk_dP $hs w l dt 2 lc rgb 'black' t 'dilute hard spheres'
unset multiplot
GP

# 5. flat walls
w=$D/walls.dat m=$D/flow_md.dat b=$D/bagnold_e0.99.dat
wg=$(dcol "$w" gammadot_bulk) we=$(dcol "$w" eta) wee=$(dcol "$w" eta_err)
gp walls_eta.png <<GP
set logscale xy; set format x "%g"; set format y "10^{%L}"; set mxtics 10; set mytics 10
set xlabel 'bulk shear rate $G* (walls: the slope of the v_x profile)'; set ylabel 'viscosity {/Symbol h}*'
set title Q.'Flat walls (Appendix A) beside Lees-Edwards, e = 0.99'
plot '$w' u $wg:(strcol(1) eq 'bounce-back' ? \$$we : NaN):$wee w yerrorbars pt 7 ps 1.2 lw 1.5 t 'walls, bounce-back', \
     '$w' u $wg:(strcol(1) eq 'printed' ? \$$we : NaN):$wee w yerrorbars pt 5 ps 1.2 lw 1.5 t 'walls, printed rule', \
     '$m' u $(dcol "$m" gammadot):(\$$(dcol "$m" e) == 0.99 ? \$$(dcol "$m" eta) : NaN):$(dcol "$m" eta_err) w yerrorbars pt 9 ps 1.3 lw 1.5 t 'Lees-Edwards', \
     '$b' u $(dcol "$b" gammadot):$(dcol "$b" eta) w l lc rgb 'black' t 'Bagnold'
GP
pb=$D/profile_bounce-back.dat pp=$D/profile_printed.dat
py=$(dcol "$pb" y) pn=$(dcol "$pb" n) pv=$(dcol "$pb" vx)
gp walls_profiles.png 800 800 <<GP
set multiplot layout 2,1 title Q.'Profiles between flat walls at $G* = 0.05 ($NSLAB slabs)' font ',13'
set lmargin at screen 0.14; set rmargin at screen 0.72
set key outside right top vertical font ',11'; set xlabel 'y/d'
L = $LW
set arrow 1 from -L/2, graph 0 to -L/2, graph 1 nohead lw 3 lc rgb '#555555'
set arrow 2 from L/2, graph 0 to L/2, graph 1 nohead lw 3 lc rgb '#555555'
set label 1 'wall' at -L/2 + 0.6, graph 0.08 left font ',11'; set label 2 'wall' at L/2 - 0.6, graph 0.08 right font ',11'
set xrange [-L/2 - 1:L/2 + 1]
set ylabel 'number density n d^3'
plot '$pb' u $py:$pn w lp pt 7 t 'bounce-back', '$pp' u $py:$pn w lp pt 5 t 'printed rule', 0.01 * 6 / pi w l dt 2 lc rgb 'black' t 'mean 6{/Symbol f}/{/Symbol p}'
set ylabel 'mean v_x ({/Symbol e}/m)^{1/2}'
plot '$pb' u $py:$pv w lp pt 7 t 'bounce-back', '$pp' u $py:$pv w lp pt 5 t 'printed rule', 0.05 * x w l dt 2 lc rgb 'black' t 'imposed 0.05 y'
unset multiplot
GP

# e = 0.7, gammadot* = 0.2: what the CPU-limited series shows (full run only)
f=$D/probe_e0.7_g0.2.dat
if [ -s "$f" ]; then
  gp probe_e07.png 800 800 <<GP
set multiplot layout 2,1 title Q.'e = 0.7, $G* = 0.2 (1.3 ${G}_c of the theory), windows of 20 t_0' font ',13'
set xlabel 't*'; set logscale y; set format y '%g'; unset key
set ylabel 'temperature T*'; plot '$f' u $(dcol "$f" t):$(dcol "$f" T) w lp pt 7 ps 0.6
set ylabel 'M_2'; set ytics (1, 2, 5, 10, 20, 50, 100); plot '$f' u $(dcol "$f" t):$(dcol "$f" M2) w lp pt 7 ps 0.6
unset multiplot
GP
fi
