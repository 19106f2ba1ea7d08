#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The paper's simulation section (docs/paper.md):
# MD runs of the sheared cohesive gas, fits through the library
# (bench/paper_fit: sqw_fit_m2, sqw_fit_powerlaw, sqw_cluster_scale,
# sqw_cluster_find), figures (gnuplot pngcairo, 800 px wide) into build/paper/,
# every number plotted from the data files in build/paper/data/, and a
# summary of the measured numbers in build/paper/summary.txt.
# Independent runs go two at a time (PAPER_JOBS) on the 2-core machine, the
# sqwell ones through `sqwell sweep` (MPI=1: `mpirun build/sqwell-mpi sweep`).
# QUICK=1: the same pipeline at a tiny scale (N = 256 and 500, short runs)
# for CI, every figure and the summary marked "QUICK: not a result"; both
# end with a check of every file: "N passed, M failed".  CLI output is read
# by column name (scripts/csvcol.sh); each data file written here has a
# "# name name ..." header line that the figures read by name (dcol).
# Usage: scripts/paper.sh build/sqwell build/bench
set -eu
S=$1
FIT=$2/paper_fit
STRESS=$2/paper_stress
QUICK=${QUICK:-}
OUT=${PAPER_OUT:-build/paper}
D=$OUT/data
R=$OUT/runs
# PAPER_REUSE=1: keep the runs of the last call and redo only the analysis
[ -n "${PAPER_REUSE:-}" ] || rm -rf "$OUT"
rm -rf "$D"
mkdir -p "$D" "$R"
start=$(date +%s)

# ---- scale ----------------------------------------------------------------
# K: run length of a steady run at T* = 68 (gammadot* = 0.1); other rates run
# K sqrt(68/T_B) (the same number of collisions per particle), the first third
# discarded.  The clustering runs at gammadot* = 0.01 last TM with a snapshot
# every TSNAP (c_k at CKT).
if [ -n "$QUICK" ]; then
  CPU_MAX=60 K=60 CELLS=4 CELLS_BIG=5 SEEDS="1 2" SEEDS_BIG=1 TM=60 TSNAP=20 CKT="20 40 60"
  FLOW99="0.1 0.5" FLOW90="0.5" FLOW70="1" TEFF=60 GEFF="0.005 0.01" GPK="0.1"
  TPK=60 GWALL="0.1" NSLAB=8 TPROF=60 KMAX=6 PKB=20
else
  CPU_MAX=300 K=1000 CELLS=7 CELLS_BIG=14 SEEDS="1 2 3 4" SEEDS_BIG="1 2" TM=300 TSNAP=30 CKT="150 180 210"
  FLOW99="0.03 0.05 0.1 0.2 0.5 1" FLOW90="0.1 0.2 0.5 1" FLOW70="0.3 0.5 1" TEFF=400
  GEFF="0.003 0.005 0.01 0.015" GPK="0.05 0.1 0.5" TPK=500 GWALL="0.03 0.05 0.1 0.2 0.5"
  NSLAB=24 TPROF=2000 KMAX=10 PKB=100
fi
csv() { "$S" --format csv "$@"; }
. "$(dirname "$0")/csvcol.sh"
# sqwell md's CSV repeats the summary scalars on every row, then the series
# columns; a series column named like a scalar (T, eta, M2) is headed
# series.NAME.  scol FILE NAME: the column NAME (series.NAME for the
# series), without its header; first FILE NAME: the summary value.
scol() { cols "$1" "$2" | sed 1d; }
first() { val "$1" "$2"; }
# an error bar, or nan where md gives none (no plateau: the run is too short
# to say; the column must exist)
ferr() { _e=$(cols "$1" "$2" | sed -n 2p) || exit 3; echo "${_e:-nan}"; }
runlen() { # TB [FACTOR]: K sqrt(68/TB), at most 4 K
  awk -v T="$1" -v k="$K" -v f="${2:-1}" 'BEGIN{t = f * k * sqrt(68 / T); if (t > 4 * f * k) t = 4 * f * k; printf "%d", t + 0.5}'
}
third() { awk -v t="$1" 'BEGIN{printf "%d", t / 3}'; }

# ---- the jobs (one shell command a line, longest first) --------------------
# job OUTFILE COMMAND...: at most CPU_MAX s of CPU (PAPER_CPU_MAX); the output
# is renamed into place only on success, a failure is listed in runs/FAILED
J=$OUT/jobs.txt
: >"$J"
CPU_MAX=${PAPER_CPU_MAX:-$CPU_MAX}
# The sqwell runs go through the sweep driver (docs/sweep.md): one plan line
# each, its whole output into OUTFILE (written as OUTFILE.part and renamed
# when the run succeeded); the others (paper_stress) stay shell jobs.
P=$OUT/plan.txt
: >"$P"
job() {
  o=$1
  shift
  if [ "$1" = "$S" ]; then
    shift
    echo "task $o = $*" >>"$P"
  else
    echo "(ulimit -t $CPU_MAX; $* >$o.part) && mv $o.part $o || echo '$(basename "$o") (status '\$?')' >>$R/FAILED" >>"$J"
  fi
}
# e = 0.7 at gammadot* = 0.2 (1.3 gammadot_c of the theory): the steady run of
# sqwell md did not end in 5 min of CPU (an earlier attempt); this series,
# flushed per window, shows what happens within the CPU limit
[ -n "$QUICK" ] || job "$R/probe_e0.7_g0.2.dat" "$STRESS 0.7 0.2 $CELLS $(runlen 8.5) 20 1 lees-edwards"
# 2. clustering at gammadot* = 0.01: M2(t), snapshots for c_k and the pictures
for s in $SEEDS_BIG; do
  job "$R/m2_big_s$s.csv" $S --format csv --e 0.99 md --gammadot 0.01 --cells $CELLS_BIG --time $TM --sample 1 --seed $s --snapshot $R/snapB_s$s.xyz --snapshot-every $TSNAP
done
for s in $SEEDS; do
  job "$R/m2_s$s.csv" $S --format csv --e 0.99 md --gammadot 0.01 --cells $CELLS --time $TM --sample 1 --seed $s --snapshot $R/snap_s$s.xyz --snapshot-every $TSNAP
done
# 1. steady flow curves (Lees-Edwards) and 5. flat walls, both rules
for e in 0.99 0.9 0.7; do
  case $e in 0.99) gs=$FLOW99 ;; 0.9) gs=$FLOW90 ;; *) gs=$FLOW70 ;; esac
  for g in $gs; do
    TB=$(csv --e "$e" bagnold --gammadot "$g" | val - T)
    t=$(runlen "$TB")
    smp=$(awk -v t="$t" 'BEGIN{printf "%.6g", t / 300}')
    job "$R/flow_e${e}_g$g.csv" $S --format csv --e $e md --gammadot $g --cells $CELLS --time $t --discard $(third "$t") --sample $smp
  done
done
for w in bounce-back printed; do
  for g in $GWALL 0.01; do
    TB=$(csv bagnold --gammadot "$g" | val - T)
    t=$(runlen "$TB" 0.5)
    [ "$g" = 0.01 ] && t=$TM
    smp=$(awk -v t="$t" 'BEGIN{printf "%.6g", t / 300}')
    job "$R/walls_${w}_g$g.csv" $S --format csv md --boundary walls --wall $w --gammadot $g --cells $CELLS --time $t --discard $(third "$t") --sample $smp
  done
  job "$R/profile_$w.dat" $STRESS 0.99 0.05 $CELLS $TPROF 10 1 $w $NSLAB $(third "$TPROF")
done
# 3. effective flow curve and 4. stress shares below and above gammadot_c
for g in $GEFF; do
  job "$R/stress_g$g.dat" $STRESS 0.99 $g $CELLS $TEFF 10 1 lees-edwards
done
for g in $GPK; do
  job "$R/stress_g$g.dat" $STRESS 0.99 $g $CELLS $TPK 10 1 lees-edwards
done
echo "paper: $(wc -l <"$P") sqwell runs through sqwell sweep, $(wc -l <"$J") other runs, ${PAPER_JOBS:-2} at a time"
if [ -z "${PAPER_REUSE:-}" ]; then
  # MPI=1: the same plan on mpirun's ranks (build/sqwell-mpi, make mpi);
  # PAPER_JOBS tasks at once either way.  A failed run is a row of the
  # sweep's result: it goes to runs/FAILED like a failed shell job.
  if [ -n "${MPI:-}" ]; then
    mpirun --oversubscribe -n $((${PAPER_JOBS:-2} + 1)) "$S-mpi" sweep --plan "$P" --output "$R/sweep.json" --progress 60 || true
  else
    "$S" sweep --plan "$P" --jobs "${PAPER_JOBS:-2}" --output "$R/sweep.json" --progress 60 || true
  fi
  [ -s "$R/sweep.json" ] || { echo "paper: the sweep of the sqwell runs wrote no result" >&2; exit 1; }
  grep '"status": "failed"' "$R/sweep.json" | sed -n 's/.*"output": "\([^"]*\)".*/\1/p' |
    while read -r f; do echo "$(basename "$f") (sweep: failed, see runs/sweep.json)" >>"$R/FAILED"; done
  tr '\n' '\0' <"$J" | xargs -0 -n 1 -P "${PAPER_JOBS:-2}" sh -c
fi
runs_done=$(date +%s)

# ---- theory and Bagnold ----------------------------------------------------
csv critical >"$D/critical.csv"
gc=$(first "$D/critical.csv" gammadot_c)
Tlb=$(first "$D/critical.csv" T_lb)
# the theory's flow curve at each e, both branches (branch gammadot T eta dT)
for e in 0.99 0.9 0.7; do
  lb=$(csv --e "$e" critical | val - T_lb)
  { echo "# branch gammadot T eta dT"
    csv --e "$e" flow --Tmin "$(awk -v t="$lb" 'BEGIN{print t * 1.0005}')" --Tmax 20000 --points 400 |
      cols - exists branch gammadot T eta dT | awk -F, 'NR > 1 && $1 == "true" {print $2, $3, $4, $5, $6}'
  } >"$D/theory_flow_e$e.dat"
done
echo "# e gammadot_c" >"$D/gammadot_c.dat"
for e in 0.99 0.9 0.7; do
  echo "$e $(csv --e "$e" critical | val - gammadot_c)" >>"$D/gammadot_c.dat"
  { echo "# gammadot T eta dT"
    for g in $(awk 'BEGIN{for (i = 0; i <= 40; i++) print 0.001 * 10^(i * 3.0 / 40)}'); do
      csv --e "$e" bagnold --gammadot "$g" | cols - gammadot T eta dT | sed -n 2p | tr , ' '
    done
  } >"$D/bagnold_e$e.dat"
done
etaB1=$(csv bagnold --gammadot 1 | val - eta) # eta_B = etaB1 * gammadot

# ---- 1. flow curve -----------------------------------------------------------
echo "# e gammadot T T_err eta eta_err dT dT_err Pk_ratio M2 time T_theory eta_theory dT_theory T_B eta_B dT_B" >"$D/flow_md.dat"
for f in "$R"/flow_e*.csv; do
  e=$(basename "$f" | sed 's/flow_e\([0-9.]*\)_g.*/\1/')
  g=$(basename "$f" .csv | sed 's/.*_g//')
  # (no state below gammadot_c: an empty document, "nan nan nan")
  th=$(csv --e "$e" shear --gammadot "$g" | { cols - branch T eta dT 2>/dev/null || :; } | awk -F, '$1 == "upper" {print $2, $3, $4; exit}')
  [ -n "$th" ] || th="nan nan nan"
  bg=$(csv --e "$e" bagnold --gammadot "$g" | cols - T eta dT | sed -n 2p | tr , ' ')
  echo "$e $g $(first "$f" T) $(ferr "$f" T_err) $(first "$f" eta) $(ferr "$f" eta_err) $(first "$f" dT) $(ferr "$f" dT_err) $(first "$f" Pk_ratio) $(first "$f" M2) $(scol "$f" t | tail -n 1) $th $bg"
done | sort -k1,1gr -k2,2g >>"$D/flow_md.dat"

# ---- 2. clustering at gammadot* = 0.01 ----------------------------------------
# t_c as measured: the paper does not define it ("M2 rises steeply after
# t* = 180"); here it is the first time the 5-sample running mean of M2
# exceeds M2_TC = 5 (about 4 times the level of a homogeneous sheared gas,
# 1.2-1.3, docs/simulation.md s.7), searched where the 15 t0 fit window still fits
M2_TC=${M2_TC:-5}
tc_of() { # FILE (t M2 rows)
  awk -v tm="$TM" -v th="$M2_TC" '/^#/ {next} {t[++n]=$1; m[n]=$2} END{tc = "nan"
    for (i = 5; i <= n; i++) {if (t[i] + 15 > tm) break; a = 0; for (j = 0; j < 5; j++) a += m[i-j]
      if (a / 5 > th) {tc = t[i]; break}} print tc}' "$1"
}
echo "# N seed tc_rule t_c alpha1 alpha1_err alpha2 alpha2_err K0 rms n_used" >"$D/m2_fit.dat"
for f in "$R"/m2_s*.csv "$R"/m2_big_s*.csv; do
  N=$(first "$f" N)
  s=$(echo "$f" | sed 's/.*_s\([0-9]*\)\.csv/\1/')
  { echo "# t M2"; cols "$f" t series.M2 | sed 1d | tr , ' '; } >"$D/m2_N${N}_s$s.dat"
  tc=$(tc_of "$D/m2_N${N}_s$s.dat")
  [ "$tc" = nan ] && tc=$(awk -v tm="$TM" 'BEGIN{print tm - 15}') # never reached: the last window
  for rule in M2=$M2_TC paper; do
    [ $rule = paper ] && tc=$(awk -v q="$QUICK" -v tm="$TM" 'BEGIN{print q ? tm / 2 : 180}')
    fit=$(sed 1d "$D/m2_N${N}_s$s.dat" | "$FIT" m2 "$tc" "$tc" "$(awk -v t="$tc" 'BEGIN{print t + 15}')")
    echo "$N $s $rule $tc $fit" >>"$D/m2_fit.dat"
  done
done
# c_k at the chosen times, counts summed over seeds; fits over 1 <= k <= KMAX
echo "# N t beta beta_err chi2_dof n_used n_skipped ln_amp" >"$D/ck_fit.dat"
for t in $CKT; do
  i=$(awk -v t="$t" -v s="$TSNAP" 'BEGIN{printf "%06d", t / s + 0.5}')
  for kind in snap snapB; do
    : >"$D/ck.tmp"
    for x in "$R"/${kind}_s*.xyz.$i; do
      csv clusters --snapshot "$x" | cols - k n_k | sed 1d | tr , ' ' >>"$D/ck.tmp"
    done
    N=$(head -n 1 "$R"/${kind}_s1.xyz.$i | tr -d ' ')
    awk -v N="$N" '{n[$1]+=$2; c++} END{for (k in n) print k, n[k]}' "$D/ck.tmp" | sort -g >"$D/ck_N${N}_t$t.dat"
    ns=$(ls "$R"/${kind}_s*.xyz.$i | wc -l)
    # c_k = n_k / (N * number of frames)
    awk -v N="$N" -v ns="$ns" 'BEGIN{print "# k n_k c_k"} {print $1, $2, $2 / (N * ns)}' "$D/ck_N${N}_t$t.dat" >"$D/ck.tmp"
    mv "$D/ck.tmp" "$D/ck_N${N}_t$t.dat"
    echo "$N $t $(awk '!/^#/ {print $1, $2}' "$D/ck_N${N}_t$t.dat" | "$FIT" powerlaw 1 "$KMAX")" >>"$D/ck_fit.dat"
  done
done
# snapshots of the N = 4 CELLS^3 seed-1 run, clusters labelled by size
for t in $CKT; do
  i=$(awk -v t="$t" -v s="$TSNAP" 'BEGIN{printf "%06d", t / s + 0.5}')
  x=$R/snap_s1.xyz.$i
  L=$(sed -n 2p "$x" | sed 's/.*Lattice="\([^ ]*\) .*/\1/')
  sh=$(sed -n 2p "$x" | sed 's/.* shift=\([^ ]*\).*/\1/')
  { echo "# x y z size"; awk 'NR>2{print $2, $3, $4}' "$x" | "$FIT" labels "$L" "$sh"; } >"$D/snap_t$t.dat"
done

# ---- 3. effective flow curve, 4. stress shares ---------------------------------
# paper_stress's windows: t T eta_k eta Pk_P Pkxy_Pxy dPk_dP M2 (bench/paper_stress.c)
for f in "$R"/stress_g*.dat; do
  { echo "# t T eta_k eta Pk_P Pkxy_Pxy dPk_dP M2"; cat "$f"; } >"$D/$(basename "$f")"
done
for g in $GEFF; do
  { echo "# t M2 eta_k gammadot eta_eff_paper gammadot_eff_paper eta_eff_gas gammadot_eff_gas"
    awk -v g="$g" '{print $1, $8, $3, g}' "$R/stress_g$g.dat" | "$FIT" scale; } >"$D/eff_g$g.dat"
done
# collapse onto Bagnold: eta_eff / eta_B(gammadot_eff) over the windows with
# 1e-3 < gammadot_eff < gammadot_c and M2 >= 2 (clustered), per form
for form in paper gas; do
  cat "$D"/eff_g*.dat | grep -v '^#' | awk -v f=$form -v gc="$gc" -v c="$etaB1" '{
      e = f == "paper" ? $5 : $7; g = f == "paper" ? $6 : $8
      if ($2 >= 2 && g > 1e-3 && g < gc) {r = e / (c * g); n++; s += r; ss += r * r}}
    END{m = s / n; printf "%s %d %.4g %.3g %.3g\n", f, n, m, sqrt((ss / n - m * m) / (n - 1)), sqrt(ss / n - m * m)}'
done >"$D/eff_collapse.dat"
# the exponent a of eta/eta_B(gammadot) ~ M2^a over the same windows (OLS in
# log-log, eta > 0): the paper's form collapses the data if a = -2/3, the
# cluster gas if a = +2/3 (eta_eff/eta_B(gammadot_eff) = (eta/eta_B) M2^(+-2/3))
cat "$D"/eff_g*.dat | grep -v '^#' | awk -v gc="$gc" -v c="$etaB1" '$2 >= 2 && $3 > 0 && $6 > 1e-3 {
    x = log($2); y = log($3 / (c * $4)); n++; sx += x; sy += y; sxx += x * x; sxy += x * y; syy += y * y}
  END{b = (n * sxy - sx * sy) / (n * sxx - sx * sx); a0 = (sy - b * sx) / n
    rss = syy - a0 * sy - b * sxy; se = sqrt(rss / (n - 2) / (sxx - sx * sx / n))
    printf "exponent %d %.4g %.3g\n", n, b, se}' >>"$D/eff_collapse.dat"
# Appendix C in blocks of PKB t0 (the paper's dtau = 100): per block the mean
# of the 10 t0 windows' P^k/P and dP^k/dP, and P^k_xy/P_xy as the ratio of
# the block means of eta_k and eta (columns 3, 4: the window ratio is noisy
# where P_xy changes sign).  pk_blocks: t_mid Pk_P Pkxy_Pxy dPk_dP over the
# whole run; pk_summary: mean and standard error over the blocks after the
# first third, beside the dilute hard-sphere 1/(1 + 2(1+e) phi g(d)).
blocks='{b = int(($1 - t0 - 1e-9) / B); if ($1 <= t0) next; c[b]++; if (b + 1 > nb) nb = b + 1
  for (j = 3; j <= 7; j++) s[b,j] += $j; m = $8}
  function val(b, j) {return j == 6 ? s[b,3] / s[b,4] : s[b,j] / c[b]}'
for g in $GEFF $GPK; do
  awk -v B="$PKB" -v t0=0 "$blocks"'
    END{print "# t Pk_P Pkxy_Pxy dPk_dP"; for (b = 0; b < nb; b++) if (c[b]) printf "%g %.6f %.6f %.6f\n", (b + 0.5) * B, val(b,5), val(b,6), val(b,7)}' \
    "$R/stress_g$g.dat" >"$D/pk_blocks_g$g.dat"
done
hs=$(awk 'BEGIN{e = 0.99; p = 0.01; g = (1 - p/2) / (1 - p)^3; print 1 / (1 + 2 * (1 + e) * p * g)}')
echo "# gammadot t_range Pk_P err Pkxy_Pxy err dPk_dP err M2_end hs_dilute" >"$D/pk_summary.dat"
for g in $GEFF $GPK; do
  tend=$(tail -n 1 "$R/stress_g$g.dat" | awk '{print $1}')
  t0=$(third "$tend")
  awk -v B="$PKB" -v t0="$t0" -v g="$g" -v hs="$hs" -v te="$tend" "$blocks"'
    END{printf "%s %d-%d", g, t0, te
      for (j = 5; j <= 7; j++) {S = 0; SS = 0; n = 0
        for (b = 0; b < nb; b++) if (c[b]) {v = val(b, j); S += v; SS += v * v; n++}
        mm = S / n; printf " %.4f %.4f", mm, (n > 1 ? sqrt((SS / n - mm * mm) / (n - 1)) : 0)}
      printf " %.4g %.4f\n", m, hs}' "$R/stress_g$g.dat" >>"$D/pk_summary.dat"
done

# ---- 5. walls ----------------------------------------------------------------
echo "# rule gammadot gammadot_bulk eta eta_err T T_err" >"$D/walls.dat"
for f in "$R"/walls_*.csv; do
  w=$(basename "$f" | sed 's/walls_\(.*\)_g.*/\1/')
  echo "$w $(basename "$f" .csv | sed 's/.*_g//') $(first "$f" gammadot_bulk) $(first "$f" eta) $(ferr "$f" eta_err) $(first "$f" T) $(ferr "$f" T_err)"
done | sort -k1,1 -k2,2g >>"$D/walls.dat"
for w in bounce-back printed; do
  { echo "# y n vx"; sed -n '/^# profile/,$p' "$R/profile_$w.dat" | sed 1d; } >"$D/profile_$w.dat"
done

# e = 0.7 probe (complete, or what the CPU limit left)
for f in "$R/probe_e0.7_g0.2.dat" "$R/probe_e0.7_g0.2.dat.part"; do
  [ -s "$f" ] && { echo "# t T eta_k eta Pk_P Pkxy_Pxy dPk_dP M2"; cat "$f"; } >"$D/probe_e0.7_g0.2.dat"
done

# ---- figures -------------------------------------------------------------------
# the box of the wall runs (walls at y = +-L/2) for the profiles
Lw=$(first "$(ls "$R"/walls_*.csv | head -n 1)" L)
sh scripts/paper/figures.sh "$D" "$OUT" "$gc" "$etaB1" "$CKT" "$PKB" "$NSLAB" "$Lw" "$QUICK"

# ---- summary and check ----------------------------------------------------------
{ [ -z "$QUICK" ] || echo "QUICK: not a result (make paper QUICK=1: N = 256 and 500, runs of 60 t0; the pipeline's check, not its numbers)"
  sh scripts/paper/summary.sh "$D"; } >"$OUT/summary.txt"
end=$(date +%s)
echo "paper: runs $((runs_done - start)) s, total $((end - start)) s wall" | tee -a "$OUT/summary.txt"
cat "$OUT/summary.txt"
sh scripts/paper/check.sh "$OUT" "$CKT" "$GEFF $GPK"
