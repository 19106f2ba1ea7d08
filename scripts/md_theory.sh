#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Theory beside simulation: steady MD states of the
# paper's system (e = 0.99, lambda = 1.5, phi = 0.01, N = 1372,
# Lees-Edwards) at gammadot* = 0.03 ... 0.5 next to the library's upper
# branch (`sqwell shear`, first state) and Bagnold.  Writes
# build/md/theory_vs_md.csv (one row per shear rate) and keeps each run's
# JSON in build/md/ (data/md_theory_vs_md.csv is a stored run of it, which
# make figures reads by column name).  The run length is ~1500 t0 at T* = 68 and scales as
# T^(-1/2) (the same number of collisions per particle); the first third
# is discarded.  MD_TIME_SCALE=x multiplies it; MD_SEEDS="1 2 3" runs
# one row per seed (default 1: near gammadot_c the block-average error of
# one run is smaller than the seed-to-seed scatter, docs/md.md).  About
# 5 min of CPU per seed.
# Usage: scripts/md_theory.sh build/sqwell
set -eu
S=$1
OUT=build/md
mkdir -p "$OUT"
scale=${MD_TIME_SCALE:-1}
key() { # FILE KEY: the first scalar KEY of a flat JSON document
  grep -o "\"$2\": [^,}]*" "$1" | head -n 1 | sed 's/.*: //'
}
csv=$OUT/theory_vs_md.csv
echo "gammadot,seed,T_md,T_err,eta_md,eta_err,dT_md,dT_err,M2,Pk_ratio,T_theory,eta_theory,dT_theory,T_bagnold,eta_bagnold,dT_bagnold,time,discard" >"$csv"
for g in 0.03 0.05 0.1 0.2 0.5; do
  "$S" --format json bagnold --gammadot "$g" >"$OUT/bagnold_$g.json"
  "$S" --format json shear --gammadot "$g" >"$OUT/shear_$g.json"
  TB=$(key "$OUT/bagnold_$g.json" T)
  t=$(awk -v T="$TB" -v s="$scale" 'BEGIN{printf "%d", s * 1500 * sqrt(68 / T) + 0.5}')
  d=$(awk -v t="$t" 'BEGIN{printf "%d", t / 3}')
  smp=$(awk -v t="$t" 'BEGIN{printf "%.6g", t / 300}')
  for seed in ${MD_SEEDS:-1}; do
    m=$OUT/md_${g}_$seed.json
    "$S" --format json md --gammadot "$g" --time "$t" --discard "$d" --sample "$smp" --seed "$seed" >"$m"
    echo "$g,$seed,$(key "$m" T),$(key "$m" T_err),$(key "$m" eta),$(key "$m" eta_err),$(key "$m" dT),$(key "$m" dT_err),$(key "$m" M2),$(key "$m" Pk_ratio),$(key "$OUT/shear_$g.json" T),$(key "$OUT/shear_$g.json" eta),$(key "$OUT/shear_$g.json" dT),$TB,$(key "$OUT/bagnold_$g.json" eta),$(key "$OUT/bagnold_$g.json" dT),$t,$d" >>"$csv"
  done
done
cat "$csv"
