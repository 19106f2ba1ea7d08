#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# bench_peer.sh - sqwell's engine against F. Smallenburg's EDMD codes (EPJE
# 45, 22 (2022); Cell = cell list, Single = neighbour list) on elastic hard
# spheres at rest (T = 1, periodic, FCC start): collisions per CPU second.
# Each peer variant is copied to a scratch folder outside the repository,
# its parameters (N, packfrac, maxtime, writeinterval, FCC start) set by
# sed (no thermostat), and built with its own Makefile.  Every run is timed from T1 to T2
# (sqwell: one timed sqw_md_advance call; the peer: the difference of a run
# to T1 and a run to T2, so both starts are excluded).  The codes run
# interleaved, REPS times (default 3); the medians and the median of the
# per-repetition ratios are printed.  Usage: bench/bench_peer.sh DRIVER
# (`make bench-peer`); PEER=folder of the peer, REPS=k, SCALE=x (the timed
# spans), ROWS=1,2,3,4 (which rows); BASE=another bench_peer driver (e.g.
# an older tree's) runs interleaved too, with the median of sqwell/BASE.
set -eu
driver=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
peer=${PEER:-/work/shared/peers/smallenburg-edmd}
reps=${REPS:-3}
scale=${SCALE:-1}
base=${BASE:+$(cd "$(dirname "$BASE")" && pwd)/$(basename "$BASE")}
[ -d "$peer/Cell" ] || { echo "bench_peer: no peer at $peer (set PEER)" >&2; exit 2; }
scr=$(mktemp -d "${TMPDIR:-/tmp}/sqwell_bench_peer.XXXXXX")
trap 'rm -rf "$scr"' EXIT INT TERM

# build VARIANT N PHI T: the peer binary running to T; prints its path
build() {
  d="$scr/$1-$2-$3-$4"
  mkdir -p "$d"
  cp "$peer/$1"/* "$d"/
  chmod -R u+w "$d"
  src=$(ls "$d"/md*.c)
  # the peer stops before an event at exactly maxtime: run a hair past T so
  # that its write at T (the "Collisions" read) happens; no thermostat
  # (Single has one by default): both codes are microcanonical like sqwell
  tmax=$(awk -v t="$4" 'BEGIN { printf "%.9g", t * (1 + 1e-7) }')
  sed -i -e "s/^double maxtime = [^;]*;/double maxtime = $tmax;/" \
         -e "s/^const int usethermostat = [^;]*;/const int usethermostat = 0;/" \
         -e "s/^double writeinterval = [^;]*;/double writeinterval = $4;/" \
         -e "s/^int initialconfig = [^;]*;/int initialconfig = 1;/" \
         -e "s/^double packfrac = [^;]*;/double packfrac = $3;/" \
         -e "s/^int N = [^;]*;/int N = $2;/" "$src"
  for want in "maxtime = $tmax;" "writeinterval = $4;" "initialconfig = 1;" "packfrac = $3;" "N = $2;"; do
    grep -q "$want" "$src" || { echo "bench_peer: could not set $want in $src" >&2; exit 2; }
  done
  (cd "$d" && make -s >/dev/null 2>&1) || { echo "bench_peer: peer build failed in $d" >&2; exit 2; }
  echo "$d"
}

# peer VARIANT N PHI T1 T2 -> "rate" (collisions per CPU second, T1 to T2)
peer_rate() {
  a=$(cd "$scr/$1-$2-$3-$4" && "$driver" exec ./md)
  b=$(cd "$scr/$1-$2-$3-$5" && "$driver" exec ./md)
  echo "$a $b" | awk '{ printf "%.6g\n", ($3 - $1) / ($4 - $2) }'
}

median() { sort -g | awk '{ x[NR] = $1 } END { print (NR % 2) ? x[(NR + 1) / 2] : (x[NR / 2] + x[NR / 2 + 1]) / 2 }'; }

echo "sqwell against the peer (Smallenburg EDMD, $peer): elastic hard spheres, T = 1, periodic"
echo "collisions per CPU second, T1 to T2; medians of $reps interleaved repetitions"
if [ -n "$base" ]; then
  printf "%8s %6s %8s %8s %11s %11s %11s %13s %11s %12s\n" N phi T1 T2 "peer Cell" "peer Single" \
    sqwell "sqwell/Cell" base "sqwell/base"
else
  printf "%8s %6s %8s %8s %11s %11s %11s %13s\n" N phi T1 T2 "peer Cell" "peer Single" sqwell "sqwell/Cell"
fi
# cells phi T1 span: T1 (not scaled) is past the FCC start's transient (the
# first collisions come at t ~ 0.4 at phi = 0.1, ~1.4 at 0.01); T2 = T1 +
# SCALE x span, about 3 s of sqwell each at 0.3.0's speed.  ROWS=1,3 picks rows.
rows=${ROWS:-1,2,3,4}
k=0
for row in "10 0.01 150 1350" "10 0.1 40 360" "30 0.1 2 2" "50 0.1 2 0.8"; do
  k=$((k + 1))
  case ",$rows," in *",$k,"*) ;; *) continue ;; esac
  set -- $row
  cells=$1 phi=$2 t1=$3
  n=$((4 * cells * cells * cells))
  t2=$(awk -v a="$3" -v t="$4" -v s="$scale" 'BEGIN { printf "%.6g", a + t * s }')
  for v in Cell Single; do
    build $v $n $phi $t1 >/dev/null
    build $v $n $phi $t2 >/dev/null
  done
  : >"$scr/cell" ; : >"$scr/single" ; : >"$scr/sq" ; : >"$scr/ratio" ; : >"$scr/base" ; : >"$scr/rbase"
  for r in $(seq "$reps"); do
    c=$(peer_rate Cell $n $phi $t1 $t2)
    s=$(peer_rate Single $n $phi $t1 $t2)
    q=$("$driver" sqwell $cells $phi $t1 $t2 | awk '{ printf "%.6g\n", $2 / $3 }')
    echo "$c" >>"$scr/cell"; echo "$s" >>"$scr/single"; echo "$q" >>"$scr/sq"
    awk -v q="$q" -v c="$c" 'BEGIN { printf "%.4g\n", q / c }' >>"$scr/ratio"
    if [ -n "$base" ]; then
      o=$("$base" sqwell $cells $phi $t1 $t2 | awk '{ printf "%.6g\n", $2 / $3 }')
      echo "$o" >>"$scr/base"
      awk -v q="$q" -v o="$o" 'BEGIN { printf "%.4g\n", q / o }' >>"$scr/rbase"
    fi
  done
  if [ -n "$base" ]; then
    printf "%8d %6s %8s %8s %11.4g %11.4g %11.4g %13.3f %11.4g %12.3f\n" $n $phi $t1 $t2 \
      "$(median <"$scr/cell")" "$(median <"$scr/single")" "$(median <"$scr/sq")" \
      "$(median <"$scr/ratio")" "$(median <"$scr/base")" "$(median <"$scr/rbase")"
  else
    printf "%8d %6s %8s %8s %11.4g %11.4g %11.4g %13.3f\n" $n $phi $t1 $t2 \
      "$(median <"$scr/cell")" "$(median <"$scr/single")" "$(median <"$scr/sq")" "$(median <"$scr/ratio")"
  fi
  rm -rf "$scr"/Cell-* "$scr"/Single-*
done
echo "target: sqwell/Cell >= 1.2 at every row"
