#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The measured numbers of make paper, as text (build/paper/summary.txt).
# Usage: summary.sh DATA_DIR
set -eu
D=$1
[ -s "$D/../runs/FAILED" ] && { echo "== runs that did not finish (CPU limit or error):"; cat "$D/../runs/FAILED"; }
echo "== 1. steady states (Lees-Edwards): MD +- block error, theory (upper branch), Bagnold; dev = MD/ref - 1"
awk '!/^#/{printf "e=%s g=%-5s T=%.4g+-%.2g (theory %.4g: %+.1f%%, Bagnold %.4g: %+.1f%%)  eta=%.4g+-%.2g (theory %.4g: %+.1f%%, Bagnold %.4g: %+.1f%%)  dT=%.4g+-%.2g (theory %.4g: %+.1f%%, Bagnold %.4g: %+.1f%%)  Pk/P=%.4f M2=%.3f t=%s\n",
  $1, $2, $3, $4, $12, 100*($3/$12-1), $15, 100*($3/$15-1), $5, $6, $13, 100*($5/$13-1), $16, 100*($5/$16-1), $7, $8, $14, 100*($7/$14-1), $17, 100*($7/$17-1), $9, $10, $11}' "$D/flow_md.dat"
echo "== 2. M2 at gammadot = 0.01: 1/M2 = alpha1 - alpha2 (t - t_c) over 0 <= t - t_c <= 15; mean +- standard error over seeds (sd/sqrt(n))"
awk '!/^#/{k=$1" "$3; n[k]++; for (j=4;j<=9;j++) if (j!=6 && j!=8) {s[k,j]+=$j; ss[k,j]+=$j*$j}}
  END{for (k in n) {printf "N=%s t_c rule=%s seeds=%d:", substr(k,1,index(k," ")-1), substr(k,index(k," ")+1), n[k]
    split("4 t_c 5 alpha1 7 alpha2 9 K0", a, " ")
    for (i=1;i<=8;i+=2) {j=a[i]; m=s[k,j]/n[k]; v=n[k]>1 ? (ss[k,j]/n[k]-m*m)/(n[k]-1) : 0; if (v<0) v=0; printf " %s=%.4g+-%.2g", a[i+1], m, sqrt(v)}
    printf "\n"}}' "$D/m2_fit.dat" | sort
echo "   per run (N seed rule t_c alpha1 err alpha2 err K0 rms n):"
grep -v '^#' "$D/m2_fit.dat" | sed 's/^/   /'
echo "== 2. c_k ~ k^-beta (counts summed over the seeds' frames; Poisson error; x sqrt(chi2/dof) if > 1)"
awk '!/^#/{f=$5>1?sqrt($5):1; printf "N=%s t=%s beta=%.3f+-%.3f (x sqrt(chi2)=%.3f) chi2/dof=%.2f bins=%s\n", $1, $2, $3, $4, $4*f, $5, $6}' "$D/ck_fit.dat"
echo "== 3. effective flow curve: eta_eff/eta_B(gammadot_eff) over windows with M2 >= 2, 1e-3 < gammadot_eff < gammadot_c"
awk '$1 != "exponent" {printf "form=%s windows=%d mean ratio=%.3g +- %.2g (sd %.2g)\n", $1, $2, $3, $4, $5}
  $1 == "exponent" {printf "eta/eta_B(gammadot) ~ M2^a: windows=%d a=%.3f +- %.3f (paper form collapses if a = -0.667, cluster gas if a = +0.667)\n", $2, $3, $4}' "$D/eff_collapse.dat"
echo "== 4. kinetic shares (blocks of dtau = 100 t0, QUICK 20, after the first third; mean +- standard error over blocks; the dilute HS value of P^k/P last)"
grep -v '^#' "$D/pk_summary.dat" | awk '{printf "g=%s t=%s Pk/P=%.4f+-%.4f Pk_xy/P_xy=%.4f+-%.4f dPk/dP=%.4f+-%.4f M2_end=%s HS=%s\n",$1,$2,$3,$4,$5,$6,$7,$8,$9,$10}'
echo "== 5. walls (eta from the wall stress over the bulk rate) beside Lees-Edwards; LE at the bulk rate taken as eta_LE(g) g_bulk/g (eta ~ g near Bagnold)"
awk 'NR==FNR{if (!/^#/ && $1==0.99) {le[$2]=$5; lee[$2]=$6}; next}
  !/^#/{printf "%-11s g=%-5s g_bulk=%.4g eta=%.4g+-%.2g T=%.4g", $1, $2, $3, $4, $5, $6
    if ($2 in le) {x = le[$2] * $3 / $2; printf "  LE eta(g)=%.4g+-%.2g, at g_bulk %.4g: walls/LE - 1 = %+.1f%% +- %.1f%%", le[$2], lee[$2], x, 100 * ($4 / x - 1), 100 * ($4 / x) * sqrt(($5 / $4)^2 + (lee[$2] / le[$2])^2)}
    printf "\n"}' "$D/flow_md.dat" "$D/walls.dat"
