#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Writes the figures into build/figures/ (PNG, gnuplot pngcairo, 800 px
# wide).  Every number plotted comes from the sqwell CLI: the data files
# are in build/figures/data/.  Usage: scripts/figures.sh build/sqwell
set -eu
S=$1
OUT=build/figures
D=$OUT/data
mkdir -p "$D"
csv() { "$S" --format csv "$@"; }

# ---- data ---------------------------------------------------------------
csv critical >"$D/critical.csv"
Tc=$(awk -F, 'NR==2{print $1}' "$D/critical.csv")
gc=$(awk -F, 'NR==2{print $2}' "$D/critical.csv")
etac=$(awk -F, 'NR==2{print $3}' "$D/critical.csv")
C1=$(awk -F, 'NR==2{print $4}' "$D/critical.csv")
C2=$(awk -F, 'NR==2{print $5}' "$D/critical.csv")
Tlb=$(awk -F, 'NR==2{print $6}' "$D/critical.csv")
Tlo=$(awk -v t="$Tlb" 'BEGIN{printf "%.17g", t * 1.0005}')

# flow curve, upper and lower branch (columns: exists,branch,piece,T,gammadot,eta,Pxy,dP,dT,stable)
csv flow --Tmin "$Tlo" --Tmax 3000 --points 600 | awk -F, 'NR>1 && $1=="true"' >"$D/flow.csv"
# near the critical point, for the insets
csv flow --Tmin "$(awk -v t="$Tc" 'BEGIN{print 0.7*t}')" --Tmax "$(awk -v t="$Tc" 'BEGIN{print 1.4*t}')" --points 200 |
  awk -F, 'NR>1 && $1=="true"' >"$D/flow_zoom.csv"
# Bagnold references at the same shear rates (gammadot,T,eta,dT)
: >"$D/bagnold.csv"
for g in $(awk -F, 'NR % 12 == 1 {print $5}' "$D/flow.csv"); do
  csv bagnold --gammadot "$g" | tail -n 1 >>"$D/bagnold.csv"
done
# rates over T (T,nu,zeta,dnu_dT,dzeta_dT)
: >"$D/rates.csv"
for T in $(awk 'BEGIN{for (i = 0; i <= 150; i++) printf "%.17g\n", 0.002 * 10^(i * 7.0 / 150)}'); do
  csv rates --T "$T" | tail -n 1 >>"$D/rates.csv"
done
# eigenvalues of both matrices along the flow curve (T,re1,re2,re3 [,s_linear])
: >"$D/eig_fixed.csv"
: >"$D/eig_paper.csv"
for T in $(awk -v lo="$Tlo" 'BEGIN{for (i = 0; i <= 120; i++) printf "%.17g\n", lo * (300/lo)^(i/120)}'); do
  csv stability --T "$T" --s-linear yes | awk -F, 'NR>1{r[NR-1]=$4; s=$3} END{print '"$T"' "," r[1] "," r[2] "," r[3] "," s}' >>"$D/eig_fixed.csv"
  csv stability --T "$T" --matrix paper --s-linear yes | awk -F, 'NR>1{r[NR-1]=$4; s=$3} END{print '"$T"' "," r[1] "," r[2] "," r[3] "," s}' >>"$D/eig_paper.csv"
done
# stability diagram: critical point against e for several lambda (lambda,e,T_c,gammadot_c),
# one process and one table build per lambda (sqwell map); points without one are left out
elist=$(awk 'BEGIN{for (i = 0; i <= 24; i++) printf "%s%.10g", (i ? "," : ""), 1 - 10^(-0.5 - i * 3.0 / 24)}')
csv map --e-list "$elist" --lambda-list 1.2,1.5,2,3 | awk -F, 'NR > 1 && $3 == "ok" {print $1 "," $2 "," $4 "," $5}' >"$D/diagram.csv"
# transients above and below gammadot_c (t,T per run)
for spec in "1.5 0.05" "1.5 1" "1.5 20" "1.05 1" "0.9 1" "0.5 1"; do
  set -- $spec
  g=$(awk -v f="$1" -v g="$gc" 'BEGIN{printf "%.17g", f * g}')
  csv evolve --gammadot "$g" --T0 "$2" --time 1e7 --points 400 | awk -F, 'NR>1{print $3 "," $4}' >"$D/evolve_$1_$2.csv"
done

# a flow curve that folds three times (e = 0.9999, lambda = 1.2): the pieces,
# the folds (kind,T,gammadot in columns 9-11 of critical's CSV) and where a
# slow ramp jumps: from a fold of the cold stable piece to the hot piece
M="--e 0.9999 --lambda 1.2"
csv $M critical | awk -F, 'NR>1{print $9 "," $10 "," $11}' >"$D/multi_folds.csv"
mlb=$(csv $M critical | awk -F, 'NR==2{print $6}')
csv $M flow --Tmin "$(awk -v t="$mlb" 'BEGIN{printf "%.17g", t * 1.02}')" --Tmax 1 --points 900 |
  awk -F, 'NR>1 && $1=="true"' >"$D/multi_flow.csv"
: >"$D/multi_jumps.csv"
for k in 2 3; do
  fold=$(sed -n "${k}p" "$D/multi_folds.csv")
  g=$(echo "$fold" | cut -d, -f3); Tf=$(echo "$fold" | cut -d, -f2)
  Thot=$(csv $M shear --gammadot "$g" | awk -F, 'NR==2{print $4}')
  echo "$g,$Tf,$Thot" >>"$D/multi_jumps.csv"
done

# ---- figures ------------------------------------------------------------
# steady MD states beside the theory (issue 11), recorded by scripts/md_theory.sh
MD=data/md_theory_vs_md.csv
gp() { gnuplot -e "Tc=$Tc; gc=$gc; etac=$etac; C1=$C1; C2=$C2; Tlb=$Tlb; D='$D'; OUT='$OUT'; MD='$MD'" -; }

gp <<'EOF'
set terminal pngcairo size 800,600 font "Sans,11"
set datafile separator ","
set output OUT.'/temperature.png'
set multiplot
set logscale xy
set xlabel "shear rate {/Symbol g}* = {/Symbol g} (md^2/{/Symbol e})^{1/2}"
set ylabel "temperature T* = T/{/Symbol e}"
set key top left
set title "Temperature against shear rate (e = 0.99, {/Symbol l} = 1.5, {/Symbol f} = 0.01)"
set xtics (0.02, 0.05, 0.1, 0.2, 0.5)
set format y "10^{%L}"
set object 1 rect from graph 0, graph 0 to first gc, graph 1 fc rgb "#dddddd" fs solid 0.6 noborder behind
set label 1 "no steady state" at graph 0.02, graph 0.6 tc rgb "#555555"
plot [0.015:0.6] D.'/flow.csv' u (strcol(10) eq "true" ? $5 : 1/0):4 w l lw 2 lc rgb "#1f5fbf" t "upper branch (stable)", \
     D.'/flow.csv' u (strcol(10) eq "false" ? $5 : 1/0):4 every 6 w p pt 2 ps 0.8 lc rgb "#c0392b" t "lower branch (unstable)", \
     D.'/bagnold.csv' u 1:2 w l dt 2 lw 1.5 lc rgb "black" t "Bagnold, hard spheres (Santos et al.)", \
     MD u 1:2:3 w yerrorbars pt 7 ps 1 lw 1.5 lc rgb "black" t "event-driven MD, N = 1372 (data/md\\_theory\\_vs\\_md.csv)"
unset object 1; unset label 1; unset title
set origin 0.5, 0.12; set size 0.45, 0.42
unset logscale
set xlabel "{/Symbol g}*" offset 0,0.5 font ",9"; set ylabel "T*" offset 1.5,0 font ",9"
set tics font ",8"; unset key
set object 2 rect from graph 0, graph 0 to first gc, graph 1 fc rgb "#dddddd" fs solid 0.6 noborder behind
set xtics 0.0002 format "%.4f"; set format y "%g"
plot [gc*0.996:gc*1.013] [0.5:1.6] D.'/flow_zoom.csv' u (strcol(10) eq "true" ? $5 : 1/0):4 w l lw 2 lc rgb "#1f5fbf", \
     D.'/flow_zoom.csv' u (strcol(10) eq "false" ? $5 : 1/0):4 every 4 w p pt 2 ps 0.6 lc rgb "#c0392b", \
     '+' u (gc):(Tc) every ::0::0 w p pt 7 ps 0.8 lc rgb "black"
unset multiplot
EOF

gp <<'EOF'
set terminal pngcairo size 800,600 font "Sans,11"
set datafile separator ","
set clip points
set output OUT.'/viscosity.png'
law = sqrt(C2**2 * etac**2 / (C1 * gc))
set multiplot
set logscale xy
set xlabel "shear rate {/Symbol g}*"
set ylabel "viscosity {/Symbol h}* = {/Symbol h} d^2/(m{/Symbol e})^{1/2}"
set key top left
set title "Viscosity against shear rate (e = 0.99, {/Symbol l} = 1.5, {/Symbol f} = 0.01)"
set xtics (0.02, 0.05, 0.1, 0.2, 0.5)
set format y "10^{%L}"
set object 1 rect from graph 0, graph 0 to first gc, graph 1 fc rgb "#dddddd" fs solid 0.6 noborder behind
set samples 400
plot [0.015:0.6] D.'/flow.csv' u (strcol(10) eq "true" ? $5 : 1/0):6 w l lw 2 lc rgb "#1f5fbf" t "upper branch (stable)", \
     D.'/flow.csv' u (strcol(10) eq "false" ? $5 : 1/0):6 every 6 w p pt 2 ps 0.8 lc rgb "#c0392b" t "lower branch (unstable)", \
     D.'/bagnold.csv' u 1:3 w l dt 2 lw 1.5 lc rgb "black" t "Bagnold", \
     MD u 1:4:5 w yerrorbars pt 7 ps 1 lw 1.5 lc rgb "black" t "event-driven MD, N = 1372", \
     [gc:gc*1.05] etac + law*sqrt(x - gc) w l dt 3 lw 2 lc rgb "#27ae60" t "{/Symbol h}_c {/Symbol \261} (C_2^2{/Symbol h}_c^2/C_1{/Symbol g}_c)^{1/2}({/Symbol g}-{/Symbol g}_c)^{1/2}", \
     [gc:gc*1.05] etac - law*sqrt(x - gc) w l dt 3 lw 2 lc rgb "#27ae60" notitle
unset object 1; unset title
set origin 0.52, 0.1; set size 0.45, 0.42
unset logscale
set xlabel "{/Symbol g}*" offset 0,0.5 font ",9"; set ylabel "{/Symbol h}*" offset 1.5,0 font ",9"
set tics font ",8"; unset key
set object 2 rect from graph 0, graph 0 to first gc, graph 1 fc rgb "#dddddd" fs solid 0.6 noborder behind
set xtics 0.0002 format "%.4f"; set format y "%g"
plot [gc*0.996:gc*1.013] D.'/flow_zoom.csv' u (strcol(10) eq "true" ? $5 : 1/0):6 w l lw 2 lc rgb "#1f5fbf", \
     D.'/flow_zoom.csv' u (strcol(10) eq "false" ? $5 : 1/0):6 every 4 w p pt 2 ps 0.6 lc rgb "#c0392b", \
     [gc:gc*1.013] etac + law*sqrt(x - gc) w l dt 3 lw 2 lc rgb "#27ae60", \
     [gc:gc*1.013] etac - law*sqrt(x - gc) w l dt 3 lw 2 lc rgb "#27ae60"
unset multiplot
EOF

gp <<'EOF'
set terminal pngcairo size 800,600 font "Sans,11"
set datafile separator ","
set output OUT.'/temperature_difference.png'
set logscale xy
set xlabel "shear rate {/Symbol g}*"
set ylabel "temperature difference {/Symbol D}T* = {/Symbol D}P*"
set key top left
set title "Temperature difference against shear rate (e = 0.99, {/Symbol l} = 1.5)"
set xtics (0.02, 0.05, 0.1, 0.2, 0.5)
set format y "10^{%L}"
set object 1 rect from graph 0, graph 0 to first gc, graph 1 fc rgb "#dddddd" fs solid 0.6 noborder behind
plot [0.015:0.6] D.'/flow.csv' u (strcol(10) eq "true" ? $5 : 1/0):9 w l lw 2 lc rgb "#1f5fbf" t "upper branch (stable)", \
     D.'/flow.csv' u (strcol(10) eq "false" ? $5 : 1/0):9 every 6 w p pt 2 ps 0.8 lc rgb "#c0392b" t "lower branch (unstable)", \
     D.'/bagnold.csv' u 1:4 w l dt 2 lw 1.5 lc rgb "black" t "Bagnold {/Symbol D}T_B", \
     MD u 1:6:7 w yerrorbars pt 7 ps 1 lw 1.5 lc rgb "black" t "event-driven MD, N = 1372"
EOF

gp <<'EOF'
set terminal pngcairo size 800,600 font "Sans,11"
set datafile separator ","
set output OUT.'/rates.png'
set multiplot
set logscale x
set xlabel "temperature T* = T/{/Symbol e}"
set ylabel "rate {/Symbol \264} (md^2/{/Symbol e})^{1/2}"
set key top left
set title "Collision frequency {/Symbol n} and cooling rate {/Symbol z} (e = 0.99, {/Symbol l} = 1.5, {/Symbol f} = 0.01)"
set arrow 1 from Tlb, graph 0 to Tlb, graph 1 nohead dt 3 lc rgb "gray"
set label 1 "T_{lb}: {/Symbol n} = {/Symbol z}" at Tlb*1.1, graph 0.08
plot [0.002:3] D.'/rates.csv' u 1:2 w l lw 2 lc rgb "#1f5fbf" t "{/Symbol n}*", \
     D.'/rates.csv' u 1:3 w l dt 2 lw 2 lc rgb "#c0392b" t "{/Symbol z}*", \
     0 w l lc rgb "gray" notitle
unset title; unset arrow 1; unset label 1
set origin 0.12, 0.42; set size 0.42, 0.4
set xlabel "T*" offset 0,0.5 font ",9"; set ylabel "{/Symbol z}*/T*^{1/2}" offset 1.5,0 font ",9" tc rgb "black"
set tics font ",8"; unset key
set label 2 "5{/Symbol d}/6 {/Symbol \327} (16/5) n* {/Symbol p}^{1/2}" at graph 0.25, graph 0.25 font ",8"
nstar = 6*0.01/pi
plot [1:10000] D.'/rates.csv' u 1:($3/sqrt($1)) w l lw 2 lc rgb "#c0392b", 5*0.01/6*16/5*nstar*sqrt(pi) dt 2 lc rgb "black"
unset multiplot
EOF

gp <<'EOF'
set terminal pngcairo size 800,800 font "Sans,11"
set datafile separator ","
set output OUT.'/eigenvalues.png'
set multiplot layout 2,1
set logscale x
set xlabel "temperature T*"
set ylabel "Re s_1 ({/Symbol e}/md^2)^{1/2}"
set key top right
set title "Leading eigenvalue along the steady curve (e = 0.99, {/Symbol l} = 1.5, {/Symbol f} = 0.01)"
set arrow 1 from Tc, graph 0 to Tc, graph 1 nohead dt 3 lc rgb "gray"
set label 1 "T_c" at Tc*1.1, graph 0.9
set yrange [-0.006:0.006]
plot D.'/eig_fixed.csv' u 1:2 w l lw 2 lc rgb "#1f5fbf" t "fixed-shear Jacobian, Re s_1", \
     D.'/eig_fixed.csv' u 1:5 every 3 w p pt 6 ps 0.8 lc rgb "#1f5fbf" t "its s_{linear} = -A_3/A_2", \
     D.'/eig_paper.csv' u 1:2 w l lw 2 dt 2 lc rgb "#c0392b" t "paper's matrix M: zero mode", 0 w l lc rgb "gray" notitle
unset title
set title "The other two eigenvalues (complex pair where they coincide)"
set ylabel "Re s_{2,3} ({/Symbol e}/md^2)^{1/2}"
set key bottom left
set yrange [-2.2:0.05]
plot D.'/eig_fixed.csv' u 1:3 w l lw 2 lc rgb "#1f5fbf" t "fixed shear, s_2", \
     D.'/eig_fixed.csv' u 1:4 every 4 w p pt 2 ps 0.8 lc rgb "#1f5fbf" t "fixed shear, s_3", \
     D.'/eig_paper.csv' u 1:3 w l lw 2 dt 2 lc rgb "#c0392b" t "M, s_2", \
     D.'/eig_paper.csv' u 1:4 every 4 w p pt 6 ps 0.8 lc rgb "#c0392b" t "M, s_3"
unset multiplot
EOF

gp <<'EOF'
set terminal pngcairo size 800,600 font "Sans,11"
set datafile separator ","
set output OUT.'/critical_condition.png'
set logscale x
set xlabel "temperature T*"
set ylabel "F(T*) = ({/Symbol n}-2{/Symbol z}){/Symbol z}{/Symbol n}' + {/Symbol n}^2{/Symbol z}'"
set title "Critical condition F(T) (e = 0.99, {/Symbol l} = 1.5, {/Symbol f} = 0.01)"
set key top left
set object 1 rect from graph 0, graph 0 to first Tlb, graph 1 fc rgb "#dddddd" fs solid 0.6 noborder behind
set label 1 sprintf("T_c = %.6f", Tc) at Tc*1.3, graph 0.6
F(n, z, dn, dz) = (n - 2*z)*z*dn + n*n*dz
plot [0.01:100] [-1.5e-5:1.5e-5] D.'/rates.csv' u 1:(F($2,$3,$4,$5)) w l lw 2 lc rgb "#1f5fbf" t "F(T*)", \
     0 w l lc rgb "gray" notitle, '+' u (Tc):(0) every ::0::0 w p pt 7 ps 1.5 lc rgb "#c0392b" t "root: T_c"
EOF

gp <<'EOF'
set terminal pngcairo size 800,800 font "Sans,11"
set datafile separator ","
set output OUT.'/stability_diagram.png'
set multiplot layout 2,1
set logscale xy
set xlabel "inelasticity 1 - e"
set ylabel "critical shear rate {/Symbol g}_c*"
set key top left
set title "Stability diagram: no uniform shear below {/Symbol g}_c ({/Symbol f} = 0.01)"
plot for [l in "1.2 1.5 2 3"] D.'/diagram.csv' u ($1 == l+0 ? 1-$2 : 1/0):4 w lp pt 7 ps 0.5 lw 2 t sprintf("{/Symbol l} = %s", l)
unset title
set ylabel "critical temperature T_c*"
unset logscale y
plot for [l in "1.2 1.5 2 3"] D.'/diagram.csv' u ($1 == l+0 ? 1-$2 : 1/0):3 w lp pt 7 ps 0.5 lw 2 t sprintf("{/Symbol l} = %s", l)
unset multiplot
EOF

gp <<'EOF'
set terminal pngcairo size 800,600 font "Sans,11"
set datafile separator ","
set output OUT.'/transients.png'
set logscale xy
set xlabel "time t* = t ({/Symbol e}/md^2)^{1/2}"
set ylabel "temperature T*"
set key at graph 0.98, graph 0.5 right
set title "Transients at fixed shear rate (e = 0.99, {/Symbol l} = 1.5, {/Symbol f} = 0.01)"
set arrow 1 from graph 0, first Tlb to graph 1, first Tlb nohead dt 3 lc rgb "gray"
set label 1 "T_{lb}" at graph 0.9, first Tlb*1.3
plot [1:*] D.'/evolve_1.5_0.05.csv' u 1:2 w l lw 2 lc rgb "#1f5fbf" t "{/Symbol g} = 1.5 {/Symbol g}_c, T_0 = 0.05", \
     D.'/evolve_1.5_1.csv' u 1:2 w l lw 2 lc rgb "#2980b9" t "{/Symbol g} = 1.5 {/Symbol g}_c, T_0 = 1", \
     D.'/evolve_1.5_20.csv' u 1:2 w l lw 2 lc rgb "#5dade2" t "{/Symbol g} = 1.5 {/Symbol g}_c, T_0 = 20", \
     D.'/evolve_1.05_1.csv' u 1:2 w l lw 2 lc rgb "#27ae60" t "{/Symbol g} = 1.05 {/Symbol g}_c, T_0 = 1", \
     D.'/evolve_0.9_1.csv' u 1:2 w l lw 2 lc rgb "#e67e22" t "{/Symbol g} = 0.9 {/Symbol g}_c: runs cold", \
     D.'/evolve_0.5_1.csv' u 1:2 w l lw 2 lc rgb "#c0392b" t "{/Symbol g} = 0.5 {/Symbol g}_c: runs cold"
EOF
gp <<'EOF'
set terminal pngcairo size 800,600 font "Sans,11"
set datafile separator ","
set output OUT.'/multi_fold.png'
set logscale y
set format y "10^{%L}"
set xlabel "shear rate {/Symbol g}* (10^{-3})"
set ylabel "temperature T*"
set key bottom right
set title "A flow curve that folds three times (e = 0.9999, {/Symbol l} = 1.2, {/Symbol f} = 0.01)"
set style arrow 1 head filled size screen 0.015,20 lw 1.5 lc rgb "#555555"
stats D.'/multi_folds.csv' u 3 nooutput
gc3 = STATS_min
set arrow 1 from first gc3*1e3, graph 0.93 to first gc3*1e3, graph 0.05 as 1 dt 2
set label 1 "below {/Symbol g}_c: no uniform state" at first gc3*1e3, graph 0.96 center tc rgb "#555555"
plot [1.724:1.736] D.'/multi_flow.csv' u (strcol(10) eq "true" ? $5*1e3 : 1/0):4 w p pt 7 ps 0.35 lc rgb "#1f5fbf" t "stable pieces (0, 2)", \
     D.'/multi_flow.csv' u (strcol(10) eq "false" ? $5*1e3 : 1/0):4 w p pt 7 ps 0.35 lc rgb "#c0392b" t "unstable pieces (1, 3)", \
     D.'/multi_jumps.csv' u ($1*1e3):2:(0):($3-$2) w vectors as 1 t "a slow ramp leaves the cold piece at its folds", \
     D.'/multi_folds.csv' u ($3*1e3):2 w p pt 6 ps 1.5 lw 2 lc rgb "black" t "folds (sqwell critical)"
EOF
ls "$OUT"/*.png
