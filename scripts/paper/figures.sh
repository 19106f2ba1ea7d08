#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Figures of make paper (scripts/paper.sh), drawn from the data files only.
# Usage: figures.sh DATA_DIR OUT_DIR gammadot_c eta_B(1) "CK_TIMES" PK_BLOCK
set -eu
D=$1 OUT=$2 gc=$3 cB=$4 CKT=$5 PKB=$6
gp() { gnuplot -e "set terminal pngcairo size 800,600 font ',11'; set output '$OUT/$1'" -; }
lst() { ls $1 2>/dev/null | tr '\n' ' '; }

# 1. flow curves: simulation (points with error bars), theory branches, Bagnold
for q in T eta dT; do
  case $q in T) c=3 tc=3 bc=2 ;; eta) c=5 tc=4 bc=3 ;; *) c=7 tc=5 bc=4 ;; esac
  gp "flow_$q.png" <<GP
set logscale xy; set key top left; set grid
set xlabel 'gammadot*'; set ylabel '$q*'
set title sprintf('Steady states, Lees-Edwards, phi = 0.01, lambda = 1.5 (gammadot_c = %.4f at e = 0.99)', $gc); set format y '%g'; set format x '%g'
f(b) = b
plot '$D/theory_flow.dat' u 2:(strcol(1) eq 'upper' ? \$$tc : NaN) w l lw 2 lc rgb '#1f77b4' t 'theory e = 0.99, upper branch', \
     '$D/theory_flow.dat' u 2:(strcol(1) eq 'lower' ? \$$tc : NaN) w l dt 2 lc rgb '#1f77b4' t 'theory e = 0.99, lower branch (unstable)', \
     '$D/bagnold_e0.99.dat' u 1:$bc w l lc rgb 'black' t 'Bagnold e = 0.99', \
     '$D/bagnold_e0.9.dat' u 1:$bc w l lc rgb '#d62728' t 'Bagnold e = 0.9', \
     '$D/bagnold_e0.7.dat' u 1:$bc w l lc rgb '#2ca02c' t 'Bagnold e = 0.7', \
     '$D/flow_md.dat' u 2:(\$1 == 0.99 ? \$$c : NaN):$((c + 1)) w yerr pt 7 lc rgb 'black' t 'MD e = 0.99', \
     '$D/flow_md.dat' u 2:(\$1 == 0.9 ? \$$c : NaN):$((c + 1)) w yerr pt 5 lc rgb '#d62728' t 'MD e = 0.9', \
     '$D/flow_md.dat' u 2:(\$1 == 0.7 ? \$$c : NaN):$((c + 1)) w yerr pt 9 lc rgb '#2ca02c' t 'MD e = 0.7'
GP
done

# 2. M2(t), the 1/M2 fit, c_k, snapshots
plot=""
for f in $(lst "$D/m2_N*_s*.dat"); do
  b=$(basename "$f" .dat)
  case $b in *_s1) w=2 ;; *) w=1 ;; esac
  plot="$plot '$f' u 1:2 w l lw $w t '$(echo "$b" | sed 's/m2_N\([0-9]*\)_s/N = \1, seed /')',"
done
gp m2.png <<GP
set logscale y; set key top left; set grid
set xlabel 't*'; set ylabel 'M2 (lambda d clusters)'
set title 'Mean cluster size at gammadot* = 0.01 (below gammadot_c)'
plot ${plot%,}
GP
plot=""
while read -r N s rule tc a1 a1e a2 a2e K0 rms n; do
  [ "$rule" != paper ] && [ "$s" = 1 ] || continue
  plot="$plot '$D/m2_N${N}_s1.dat' u (\$1 - $tc):(1/\$2) w p pt 7 ps 0.6 t 'N = $N: t_c = $tc', ($a1 - $a2 * x) w l lw 2 t sprintf('fit: alpha1 = %.3f, alpha2 = %.4f', $a1, $a2),"
done <<EOT
$(grep -v '^#' "$D/m2_fit.dat")
EOT
gp m2_fit.png <<GP
set key top right; set grid; set xrange [-20:40]; set yrange [0:*]
set xlabel 't* - t_c*'; set ylabel '1/M2'
set title '1/M2 = alpha1 - alpha2 (t - t_c), fitted over 0 <= t - t_c <= 15 (seed 1)'
set arrow from 0, graph 0 to 0, graph 1 nohead dt 3; set arrow from 15, graph 0 to 15, graph 1 nohead dt 3
plot ${plot%,}
GP
plot="" pt=6
for t in $CKT; do
  for f in $(lst "$D/ck_N*_t$t.dat"); do
    N=$(basename "$f" | sed 's/ck_N\([0-9]*\)_t.*/\1/')
    b=$(awk -v N="$N" -v t="$t" '$1 == N && $2 == t {printf "%.3f +- %.3f", $3, $4}' "$D/ck_fit.dat")
    plot="$plot '$f' u 1:3 w p pt $pt t 'N = $N, t* = $t: beta = $b',"
    pt=$((pt + 1))
  done
done
gp ck.png <<GP
set logscale xy; set grid; set key bottom left
set xlabel 'k'; set ylabel 'c_k = n_k / N'; set xrange [0.8:200]; set format y '10^{%T}'
set title 'Cluster size distribution at gammadot* = 0.01 (beta fitted over 1 <= k <= 10)'
plot ${plot} 0.5 * x**(-2.67) w l dt 2 lc rgb 'black' t 'k^{-2.67} (paper)', 0.5 * x**(-2.5) w l dt 3 lc rgb 'gray30' t 'k^{-5/2} (Smoluchowski at gelation)'
GP
n=$(echo "$CKT" | wc -w)
smax=$(cat "$D"/snap_t*.dat | awk '$4 > m {m = $4} END{print m}')
panels=""
for t in $CKT; do
  panels="$panels set title 't* = $t'; plot '$D/snap_t$t.dat' u 1:2:4 w p pt 7 ps 0.35 lc palette notitle;"
done
gnuplot -e "set terminal pngcairo size 800,360 font ',9'; set output '$OUT/snapshots.png'" - <<GP
set multiplot layout 1,$n title 'x-y projection at gammadot* = 0.01, colour: size of the particle''s cluster'
set size ratio -1; set logscale cb; set cbrange [1:$smax]; set palette rgb 33,13,10; set xtics 10; set ytics 10
set xlabel 'x'; set ylabel 'y'; unset key
$panels
unset multiplot
GP

# 3. effective flow curve in both scalings, with Bagnold
plot1="" plot2=""
for f in $(lst "$D/eff_g*.dat"); do
  g=$(basename "$f" .dat | sed 's/eff_g//')
  plot1="$plot1 '$f' u 6:5 w lp pt 7 ps 0.6 t 'gammadot* = $g',"
  plot2="$plot2 '$f' u 8:7 w lp pt 7 ps 0.6 t 'gammadot* = $g',"
done
gp effective.png <<GP
set multiplot layout 1,2 title 'eta_{eff} against gammadot_{eff} below gammadot_c (windows of 10 t0; eta = -P^k_{xy}/gammadot)'
set logscale xy; set grid; set key top left font ',8'; set format x '%g'; set format y '%g'
set xlabel 'gammadot_{eff}*'; set ylabel 'eta_{eff}*'
set title "paper: eta M2^{-1/6}, gammadot M2^{-5/6}"
plot $plot1 $cB * x w l lw 2 lc rgb 'black' t 'Bagnold'
set title "cluster gas: eta M2^{+1/6}, gammadot M2^{+5/6}"
plot $plot2 $cB * x w l lw 2 lc rgb 'black' t 'Bagnold'
unset multiplot
GP

# 4. kinetic share of the stress over time
hs=$(awk 'NR==2{print $NF}' "$D/pk_summary.dat")
for j in 5 6 7; do
  case $j in 5) y='P^k/P (trace)' ;; 6) y='P^k_{xy}/P_{xy}' ;; *) y='dP^k/dP' ;; esac
  p=""
  for f in $(lst "$D/pk_blocks_g*.dat"); do
    g=$(basename "$f" .dat | sed 's/pk_blocks_g//')
    p="$p '$f' u 1:$((j - 3)) w lp pt 7 ps 0.6 t 'gammadot* = $g',"
  done
  eval "plot$j=\"\$p\""
done
gnuplot -e "set terminal pngcairo size 800,900 font ',10'; set output '$OUT/pk_ratio.png'" - <<GP
set multiplot layout 3,1 title sprintf('Kinetic share of the stress (block means over %s t0), gammadot_c = %.4f', '$PKB', $gc)
set grid; set key outside right font ',8'; set xlabel 't*'; set yrange [0.5:2]
set ylabel 'P^k/P'; set logscale y; set yrange [0.5:10]
plot $plot5 $hs w l dt 2 lc rgb 'black' t 'dilute HS 1/(1+2(1+e) phi g(d))'
set ylabel 'P^k_{xy}/P_{xy}'; unset logscale y; set yrange [0.5:2]
plot $plot6 $hs w l dt 2 lc rgb 'black' t 'dilute HS'
set ylabel 'dP^k/dP'
plot $plot7 $hs w l dt 2 lc rgb 'black' t 'dilute HS'
unset multiplot
GP

# 5. flat walls
gp walls_eta.png <<GP
set logscale xy; set grid; set key top left
set xlabel 'bulk gammadot* (walls: slope of the v_x profile)'; set ylabel 'eta*'
set title 'Flat walls (Appendix A) beside Lees-Edwards, e = 0.99'
plot '$D/walls.dat' u 3:(strcol(1) eq 'bounce-back' ? \$4 : NaN):5 w yerr pt 7 t 'walls, bounce-back', \
     '$D/walls.dat' u 3:(strcol(1) eq 'printed' ? \$4 : NaN):5 w yerr pt 5 t 'walls, printed rule', \
     '$D/flow_md.dat' u 2:(\$1 == 0.99 ? \$5 : NaN):6 w yerr pt 9 t 'Lees-Edwards', \
     '$D/bagnold_e0.99.dat' u 1:3 w l lc rgb 'black' t 'Bagnold'
GP
gp walls_profiles.png <<GP
set multiplot layout 2,1 title 'Profiles between flat walls at gammadot* = 0.05 (24 slabs)'
set grid; set key top left; set xlabel 'y'
set ylabel 'number density'
plot '$D/profile_bounce-back.dat' u 1:2 w lp pt 7 t 'bounce-back', '$D/profile_printed.dat' u 1:2 w lp pt 5 t 'printed', 0.01 * 6 / pi w l dt 2 lc rgb 'black' t 'mean'
set ylabel 'mean v_x'
plot '$D/profile_bounce-back.dat' u 1:3 w lp pt 7 t 'bounce-back', '$D/profile_printed.dat' u 1:3 w lp pt 5 t 'printed', 0.05 * x w l dt 2 lc rgb 'black' t 'imposed 0.05 y'
unset multiplot
GP

# e = 0.7, gammadot* = 0.2: what the CPU-limited series shows (full run only)
if [ -s "$D/probe_e0.7_g0.2.dat" ]; then
  gp probe_e07.png <<GP
set multiplot layout 2,1 title 'e = 0.7, gammadot* = 0.2 (1.3 gammadot_c of the theory), windows of 20 t0'
set grid; set xlabel 't*'; set logscale y
set ylabel 'T*'; plot '$D/probe_e0.7_g0.2.dat' u 1:2 w lp pt 7 ps 0.5 notitle
set ylabel 'M2'; plot '$D/probe_e0.7_g0.2.dat' u 1:8 w lp pt 7 ps 0.5 notitle
unset multiplot
GP
fi
