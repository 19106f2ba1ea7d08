#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# `sqwell map` (shared tables per lambda) against `sqwell critical` (a
# model with its own tables) point by point: the same digits.  Usage:
# tests/cli_map.sh build/sqwell; the last line is "N passed, M failed".
. "$(dirname "$0")/cli_lib.sh"
S=$SQW_BIN # not under the runner: each map builds tables for every lambda

"$S" --phi 0.05 --nu12 derived map --e-list 0.9,0.99,1 --lambda-list 1.2,2 >"$tmp/map"; rc=$?
[ "$rc" -eq 0 ] && ok || bad "map exited $rc"
[ "$(head -n 1 "$tmp/map")" = "lambda,e,status,T_c,gammadot_c,eta_c,T_lb" ] && ok || bad "map header: $(head -n 1 "$tmp/map")"
[ "$(wc -l <"$tmp/map")" -eq 7 ] && ok || bad "map: 6 rows"
for l in 1.2 2; do
  for e in 0.9 0.99; do
    want=$("$S" --phi 0.05 --nu12 derived --e "$e" --lambda "$l" --format csv critical | awk -F, 'NR == 2 {print $1 "," $2 "," $3 "," $6}')
    got=$(awk -F, -v l="$l" -v e="$e" '$1 == l + 0 && $2 == e + 0 && $3 == "ok" {print $4 "," $5 "," $6 "," $7}' "$tmp/map")
    [ -n "$want" ] && [ "$got" = "$want" ] && ok || bad "map e=$e lambda=$l: '$got' want critical's '$want'"
  done
  # no critical point: every value is empty, never nan (docs/cli.md)
  [ "$(awk -F, -v l="$l" '$1 == l + 0 && $2 == 1 {print $3 "," $4 "," $5 "," $6 "," $7 "/" NF}' "$tmp/map")" = "no-solution,,,,/7" ] && ok || bad "map e=1 lambda=$l: no solution: $(grep "^$l,1," "$tmp/map")"
done
# the same in text (-) and JSON (null), beside a point that has one
"$S" --format text map --e-list 1,0.99 --lambda-list 1.5 | awk 'NR == 3 {ok = $3 == "no-solution" && $4 == "-" && $5 == "-" && $6 == "-" && $7 == "-" && NF == 7} END {exit !ok}' \
  && ok || bad "map text, no solution: $("$S" --format text map --e-list 1,0.99 --lambda-list 1.5)"
"$S" --format json map --e-list 1 --lambda-list 1.5 | grep -q '^{"points": \[{"lambda": 1.5, "e": 1, "status": "no-solution", "T_c": null, "gammadot_c": null, "eta_c": null, "T_lb": null}\]}$' \
  && ok || bad "map JSON, no solution: $("$S" --format json map --e-list 1 --lambda-list 1.5)"
# no document of any command prints nan or inf, whatever the format
for f in csv text json; do
  for c in "map --e-list 1,0.99 --lambda-list 1.5" "flow --Tmin 0.005 --Tmax 0.03 --points 4" "critical" "--e 1 critical"; do
    "$S" --format $f $c >"$tmp/out" 2>/dev/null
    ! grep -qiw -e nan -e inf -e -inf "$tmp/out" && ok || bad "$f $c prints nan/inf: $(grep -iw -e nan -e inf "$tmp/out" | head -n 2)"
  done
done
"$S" --format json map --e-list 0.99 --lambda-list 1.5 | grep -q '^{"points": \[{"lambda": 1.5, "e": 0.98999999999999999, "status": "ok", "T_c": 0.9101[0-9]*, "gammadot_c": 0.0228[0-9]*, "eta_c": [0-9.e-]*, "T_lb": [0-9.e-]*}\]}$' \
  && ok || bad "map JSON: $("$S" --format json map --e-list 0.99 --lambda-list 1.5)"
# the rows stream: a grid of 80000 points (e = 1: no critical point, fast)
# holds no more memory than one of 10000.  The reader takes the writer's
# peak resident size (VmHWM, /proc) at row NR, while the writer is still
# writing (the pipe blocks it); a map that buffered its rows would have
# built all 80000 (650 bytes each, 52 MB) before printing the first.  The
# difference of the two peaks takes out the runtime's own (ASan's: 23 MB;
# its quarantine of freed memory, 256 MB, is cut to 1 MB here).
ASAN_OPTIONS=${ASAN_OPTIONS:-}:quarantine_size_mb=1
export ASAN_OPTIONS
es=$(awk 'BEGIN { for (i = 0; i < 10000; i++) printf "%s1", i ? "," : "" }')
hwm() { # RS NR ARGS: VmHWM in kB of `sqwell ARGS` at its NR-th record (RS)
  rs=$1 nr=$2; shift 2
  mkfifo "$tmp/fifo"
  "$S" "$@" >"$tmp/fifo" &
  pid=$!
  awk -v pid="$pid" -v RS="$rs" -v nr="$nr" 'NR == nr { f = "/proc/" pid "/status"; RS = "\n"; while ((getline l < f) > 0) if (l ~ /^VmHWM/) { split(l, a, " "); print a[2] } }' "$tmp/fifo"
  wait "$pid"
  rm -f "$tmp/fifo"
}
nl='
'
for f in csv text json; do
  rs=$nl; [ "$f" = json ] && rs='}' # JSON is one line: count the rows' ends
  base=$(hwm "$rs" 100 --format "$f" map --lambda-list 1.5 --e-list "$es")
  kb=$(hwm "$rs" 70000 --format "$f" map --lambda-list 1.5,1.6,1.7,1.8,1.9,2,2.1,2.2 --e-list "$es")
  [ -n "$base" ] && [ -n "$kb" ] && [ $((kb - base)) -lt 16000 ] && ok ||
    bad "map --format $f: peak RSS ${kb:-?} kB at 80000 points, ${base:-?} kB at 10000 (want < 16 MB more)"
done
# bad input: exit 2, the option named, nothing on stdout
for args in "--e-list 0.9,1.5 --lambda-list 1.5" "--e-list 0.9 --lambda-list 1.5,0.8" \
            "--e-list 0.9,x --lambda-list 1.5" "--e-list , --lambda-list 1.5" "--e-list 0.9"; do
  # shellcheck disable=SC2086
  "$S" map $args >"$tmp/out" 2>"$tmp/err"; rc=$?
  [ "$rc" -eq 2 ] && [ ! -s "$tmp/out" ] && grep -q -- "-list" "$tmp/err" && ok || bad "map $args: exit $rc, $(cat "$tmp/err")"
done
# the grid's cap: 1e6 points (10000 x 10000 was accepted, a week of work;
# each list alone takes up to 10000), refused naming both lists as typed
e10k=$(awk 'BEGIN { for (i = 0; i < 10000; i++) printf "%s0.9", i ? "," : "" }')
l101=$(awk 'BEGIN { for (i = 0; i < 101; i++) printf "%s1.5", i ? "," : "" }')
"$S" map --e-list "$e10k" --lambda-list "$l101" >"$tmp/out" 2>"$tmp/err"; rc=$?
[ "$rc" -eq 2 ] && [ ! -s "$tmp/out" ] && grep -q -- "--e-list (10000 values) x --lambda-list (101 values) is 1010000 points, about 252 s at 0.00025 s a point on the fast path: at most 1000000 points" "$tmp/err" &&
  ok || bad "map of 1010000 points: exit $rc, $(cat "$tmp/err")"
# the cap bounds the time on the plain path too, which costs some 1000 times
# more a point: 1000 points (1001 were accepted, and 1e6, some 3 days)
e1001=$(awk 'BEGIN { for (i = 0; i < 1001; i++) printf "%s0.9", i ? "," : "" }')
"$S" --method plain map --e-list "$e1001" --lambda-list 1.5 >"$tmp/out" 2>"$tmp/err"; rc=$?
[ "$rc" -eq 2 ] && [ ! -s "$tmp/out" ] && grep -q -- "--e-list (1001 values) x --lambda-list (1 values) is 1001 points, about 250 s at 0.25 s a point on the plain path: at most 1000 points with --method plain" "$tmp/err" &&
  ok || bad "plain map of 1001 points: exit $rc, $(cat "$tmp/err")"
"$S" map --e-list "$e1001" --lambda-list 1.5 >/dev/null 2>&1 && ok || bad "fast map of 1001 points refused"
# and the cap's ratio of the two costs (0.25 s / 0.25 ms) is at least what a
# point costs on the plain path over the fast one (CPU time: 8 plain points
# against 10000 fast ones, over e 0.5 .. 0.97 and lambda 1.1 .. 3; 800 measured)
python3 - "$S" <<'EOF' >"$tmp/ratio" && ok || bad "the plain path's cost a point over the fast one's exceeds the cap's ratio, 1000: $(cat "$tmp/ratio")"
import resource, subprocess, sys
def cpu(args):
    t0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([sys.argv[1]] + args, check=True, stdout=subprocess.DEVNULL)
    t1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (t1.ru_utime + t1.ru_stime) - (t0.ru_utime + t0.ru_stime)
es = ",".join("%.6f" % (0.5 + 0.47 * i / 1249) for i in range(1250))
fast = cpu(["map", "--e-list", es, "--lambda-list", "1.2,1.5,2,3,1.3,1.8,2.5,1.1"]) / 10000
plain = cpu(["--method", "plain", "map", "--e-list", "0.5,0.7,0.9,0.97", "--lambda-list", "1.2,3"]) / 8
print("fast %.3g s, plain %.3g s a point: ratio %.0f" % (fast, plain, plain / fast))
sys.exit(not plain / fast < 1000)
EOF
# the global options map does not read are refused up front, naming the
# option as typed: --e and --lambda (its axes are the lists), --density
# enskog (gave every row "no-convergence", exit 0)
for o in "--e 0.9:e-list" "--lambda 1.3:lambda-list"; do
  a=${o%%:*} l=${o##*:}
  # shellcheck disable=SC2086
  "$S" $a map --e-list 0.9 --lambda-list 1.5 >"$tmp/out" 2>"$tmp/err"; rc=$?
  [ "$rc" -eq 2 ] && [ ! -s "$tmp/out" ] && grep -q -- "^sqwell: ${a% *} = ${a#* }: command map does not use it (its grid's values of ${l%-list} are --$l)" "$tmp/err" &&
    ok || bad "map with $a: exit $rc, $(cat "$tmp/out" "$tmp/err")"
done
"$S" --density enskog map --e-list 0.9,0.95 --lambda-list 1.5 >"$tmp/out" 2>"$tmp/err"; rc=$?
[ "$rc" -eq 2 ] && [ ! -s "$tmp/out" ] && grep -q -- "^sqwell: --density = enskog: command map is the dilute theory's" "$tmp/err" &&
  ok || bad "map with --density enskog: exit $rc, $(cat "$tmp/out" "$tmp/err")"
"$S" --density dilute --hardcore exact map --e-list 0.9 --lambda-list 1.5 | grep -q '^1.5,0.9[0-9]*,ok,' && ok || bad "map reads --density dilute and --hardcore"
summary

