#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# CLI tests: keys, formats, exit codes, error messages, values against the
# reference file.  Usage: tests/cli.sh build/sqwell
. "$(dirname "$0")/cli_lib.sh"

# json_keys CMD...: the keys of the flat JSON object, in order
json_keys() { "$S" --format json "$@" | tr -d '{}' | tr ',' '\n' | sed 's/^ *"\([^"]*\)".*/\1/' | tr '\n' ' '; }
check_keys() {
  want=$1; shift
  got=$(json_keys "$@")
  [ "$got" = "$want" ] && ok || bad "keys of $*: '$got' want '$want'"
}

check_keys "lambda T zeta1 nu0 nu11 nu12 dzeta1_dT dnu0_dT dnu11_dT dnu12_dT " integrals --T 0.91
check_keys "T nu zeta dnu_dT dzeta_dT " rates --T 0.91
check_keys "gammadot T eta dT " bagnold --gammadot 0.05

check_keys "piece T gammadot eta Pxy dP dT stable " steady --T 0.91
# enskog: the Grad-Enskog state; a dilute model gives steady's numbers
check_keys "density hardcore chi T gammadot eta eta_k Pxy Pxy_k p p_k dP dP_k dT Pxx Pyy Pzz " enskog --T 0.91
[ "$("$S" --format json enskog --T 0.91 | sed 's/.*"gammadot": \([^,]*\),.*/\1/')" = "$("$S" --format json steady --T 0.91 | sed 's/.*"gammadot": \([^,]*\),.*/\1/')" ] \
  && ok || bad "enskog of a dilute model: steady's gammadot"
"$S" --format csv --e 0.7 --phi 0.05 --hardcore exact --density enskog enskog --gammadot 5 | awk -F, 'NR == 2 {exit !($3 > 1.137 && $3 < 1.1372 && $4 > 150)}' \
  && ok || bad "enskog --gammadot: chi(0.05) and a hot state"
expect_fail 2 "density" --density enskog steady --T 1
expect_fail 2 "density" --density packed enskog --T 1
expect_fail 2 "hardcore" --hardcore second enskog --T 1
expect_fail 2 "gammadot" enskog
expect_fail 2 "gammadot" enskog --T 1 --gammadot 1
expect_fail 1 "gammadot" --e 0.7 --phi 0.05 --density enskog enskog --gammadot 0.5
check_keys "T_c gammadot_c eta_c C1 C2 T_lb T_nu0 n_folds sqrt_law folds T gammadot eta global_minimum " critical
"$S" --format json shear --gammadot 0.03 | grep -q '^{"gammadot": 0.029999999999999999, "states": \[{"branch": "upper", "piece": 0, "T": [0-9.e-]*, "gammadot": [0-9.e-]*, "eta": [0-9.e-]*, "Pxy": -[0-9.e-]*, "dP": [0-9.e-]*, "dT": [0-9.e-]*, "stable": true}, {"branch": "lower", "piece": 1, .*"stable": false}\]}$' \
  && ok || bad "shear JSON: $("$S" --format json shear --gammadot 0.03)"
[ "$("$S" --format json shear --gammadot 0.01)" = '{"gammadot": 0.01, "states": []}' ] && ok || bad "shear below gammadot_c: empty list"
"$S" --format csv flow --Tmin 0.01 --Tmax 10 --points 5 >"$tmp/flow" && [ "$(head -n 1 "$tmp/flow")" = "exists,branch,piece,T,gammadot,eta,Pxy,dP,dT,stable" ] \
  && [ "$(wc -l <"$tmp/flow")" -eq 6 ] && ok || bad "flow CSV: header and 5 rows"
# text by default, like every command: a "points:" table of --points rows
"$S" flow --Tmin 0.01 --Tmax 10 --points 5 >"$tmp/flow" && [ "$(head -n 1 "$tmp/flow")" = "points:" ] \
  && [ "$(wc -l <"$tmp/flow")" -eq 7 ] && ok || bad "flow: text by default: $(head -n 2 "$tmp/flow")"
# below T_lb (0.0191) a row says exists false and has no values: empty in
# CSV, null in JSON, never "none" or nan
"$S" --format csv flow --Tmin 0.005 --Tmax 0.03 --points 4 | awk -F, 'NR > 1 && $1 == "false" {if ($0 !~ /^false,,,[0-9.e-]+,,,,,,$/) b++; n++} END {exit !(n == 3 && !b)}' \
  && ok || bad "flow below T_lb, CSV: $("$S" --format csv flow --Tmin 0.005 --Tmax 0.03 --points 4)"
"$S" --format json flow --Tmin 0.005 --Tmax 0.03 --points 2 | grep -q '^{"points": \[{"exists": false, "branch": null, "piece": null, "T": 0.0050000000000000001, "gammadot": null, "eta": null, "Pxy": null, "dP": null, "dT": null, "stable": null}, {"exists": true, "branch": "lower"' \
  && ok || bad "flow below T_lb, JSON"
# the defaults: 50 temperatures from 1.01 T_lb (T_lb from critical) to 1000,
# every one with a steady state; at other parameters too
for m in "" "--e 0.95 --lambda 1.2"; do
  Tlb=$("$S" --format csv $m critical | awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "T_lb") c = i} NR == 2 {print $c}')
  "$S" --format csv $m flow | awk -F, -v lb="$Tlb" 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "T") c = i}
    NR > 1 {n++; if ($1 != "true") b++; if (NR == 2) f = $c; l = $c}
    END {r = f / (1.01 * lb) - 1; exit !(n == 50 && !b && r < 1e-14 && r > -1e-14 && l == 1000)}' \
    && ok || bad "flow defaults $m: $("$S" --format csv $m flow | sed -n 2p)"
done
"$S" --format json flow --Tmin 0.5 --Tmax 2 --points 3 | grep -q '^{"points": \[{"exists": true, "branch": "lower", "piece": 1, "T": 0.5,' && ok || bad "flow JSON"
"$S" --format json stability --T 0.5 | grep -q '^{"T": 0.5, "matrix": "fixed-shear", "eigenvalues": \[{"re": [0-9.e-]*, "im": 0}, {"re": -' && ok || bad "stability JSON"
"$S" --format json stability --T 0.5 --matrix paper --s-linear yes | grep -q '"matrix": "paper", "s_linear": ' && ok || bad "stability paper s_linear"
"$S" --format json evolve --gammadot 0.03 --T0 1 --time 1e7 --points 10 | grep -q '^{"gammadot": 0.029999999999999999, "reason": "steady", "series": \[{"t": 0, "T": 1, "dP": 0, "Pxy": 0}, ' && ok || bad "evolve JSON"
"$S" --format json evolve --gammadot 0.01 --T0 1 --time 1e7 | grep -q '"reason": "cold"' && ok || bad "evolve below gammadot_c: cold"
"$S" --format json evolve --gammadot 0.05 --T0 1 --time 5 | grep -q '"reason": "time"' && ok || bad "evolve time limit"
# shear and evolve agree on the final state
Tshear=$("$S" --format csv shear --gammadot 0.03 | awk -F, 'NR == 2 {print $4}')
Tev=$("$S" --format csv evolve --gammadot 0.03 --T0 1 --time 1e7 | tail -n 1 | awk -F, '{print $4}')
awk -v a="$Tshear" -v b="$Tev" 'BEGIN { r = (a - b) / a; if (r < 0) r = -r; exit !(r < 1e-6) }' && ok || bad "evolve ends on the shear state ($Tev vs $Tshear)"
"$S" | grep -q "reproduced" && ok || bad "main job says the paper's critical point is reproduced"
"$S" --method plain critical --format csv | tail -n 1 | awk -F, '{ exit !($1 > 0.9100 && $1 < 0.9102) }' && ok || bad "plain path critical"

# the man page formats without a warning and documents every command
groff -man -Tutf8 -ww -z sqwell.1 2>"$tmp/man.err" && [ ! -s "$tmp/man.err" ] && ok || bad "man page warnings: $(cat "$tmp/man.err")"
for c in version integrals rates bagnold steady shear enskog flow critical stability evolve; do
  grep -q "^\.B.* $c\|^\.B $c\|^\.BI \"$c" sqwell.1 && ok || bad "man page lacks $c"
done

# 17 significant digits in JSON
# %.17g: 17 significant digits, trailing zeros dropped
"$S" --format json rates --T 0.91 | grep -q '"nu": 0\.[0-9]\{15,17\}[,}]' && ok || bad "17 digits in JSON"
# CSV: header + one row; text: readable table
[ "$("$S" --format csv rates --T 1 | wc -l)" -eq 2 ] && ok || bad "csv has 2 lines"
"$S" rates --T 1 | grep -q '^nu ' && ok || bad "text table"
"$S" --help | grep -q integrals && ok || bad "--help lists commands"
"$S" rates --help | grep -q -- '--T' && ok || bad "rates --help"
v=$(sed -n "s/^#define SQW_VERSION_STRING \"\(.*\)\"/\1/p" include/sqwell.h); "$S" version | grep -q "$v" && ok || bad "version"
"$S" --e=0.9 --format=json rates --T=2 >/dev/null && ok || bad "--name=value form"
"$S" rates --T 2 --lambda 2 >/dev/null && ok || bad "global option after the command"

# CLI values against the independent reference (1e-10 relative)
ref=tests/reference_integrals.txt
for lam in 1.05 1.5 5; do
  for T in 0.001 0.91 10000; do
    line=$("$S" --lambda $lam --nu12 derived --format csv integrals --T $T | tail -n 1)
    awk -v l=$lam -v t=$T -v line="$line" '
      BEGIN { split(line, v, ","); name["zeta1"]=3; name["nu0"]=4; name["nu11"]=5; name["nu12_noK"]=6; bad=0; n=0 }
      $1 == l && $2 + 0 == t + 0 && ($3 in name) {
        want = $4; if ($3 == "nu12_noK") want = want * 0.2
        got = v[name[$3]]; r = (got - want) / want; if (r < 0) r = -r
        n++; if (r > 1e-10) { bad = 1; print "rel " r " " $3 > "/dev/stderr" }
      }
      END { exit (bad || n != 4) }' "$ref" && ok || bad "CLI integrals vs reference lambda=$lam T=$T"
  done
done

# Bad input: exit 2, parameter named, nothing on stdout
for v in nan inf -inf 0 -1 1.5 "" abc 0.9x 0x1p-1 " 0.5"; do
  expect_fail 2 "e" --e "$v" rates --T 1
done
for v in nan inf 1 0.5 -3 "" 1.5y 0x2; do expect_fail 2 "lambda" --lambda "$v" rates --T 1; done
for v in nan inf 0 0.5 0.7 -0.01 "" 1e; do expect_fail 2 "phi" --phi "$v" rates --T 1; done
for v in nan inf -inf 0 -1 "" x 1e-3q 0x10; do
  expect_fail 2 "T" rates --T "$v"
  expect_fail 2 "T" integrals --T "$v"
  expect_fail 2 "gammadot" bagnold --gammadot "$v"
done
expect_fail 2 "T" rates
expect_fail 2 "gammadot" bagnold
expect_fail 2 "nu12" --nu12 both rates --T 1
expect_fail 2 "format" --format xml rates --T 1
expect_fail 2 "bogus" rates --T 1 --bogus 3
expect_fail 2 "frobnicate" frobnicate
expect_fail 2 "twice" rates --T 1 --T 2
expect_fail 2 "twice" --e 0.9 --e 0.8 rates --T 1
expect_fail 2 "needs a value" rates --T
expect_fail 1 "e = 1" --e 1 bagnold --gammadot 0.1
expect_fail 1 "e = 1" --e 1 critical
expect_fail 1 "T = 0.01" steady --T 0.01
expect_fail 1 "T = 0.01" stability --T 0.01
for v in nan inf 0 -1 "" x; do
  expect_fail 2 "T" steady --T "$v"
  expect_fail 2 "T" stability --T "$v"
  expect_fail 2 "gammadot" shear --gammadot "$v"
  expect_fail 2 "gammadot" evolve --gammadot "$v" --T0 1 --time 10
  expect_fail 2 "T0" evolve --gammadot 0.03 --T0 "$v" --time 10
  expect_fail 2 "time" evolve --gammadot 0.03 --T0 1 --time "$v"
  expect_fail 2 "Tmin" flow --Tmin "$v" --Tmax 10 --points 3
done
for v in nan inf "" x; do
  expect_fail 2 "dP0" evolve --gammadot 0.03 --T0 1 --time 10 --dP0 "$v"
  expect_fail 2 "Pxy0" evolve --gammadot 0.03 --T0 1 --time 10 --Pxy0 "$v"
done
# absurdly large or small values are outside the accepted ranges
expect_fail 2 "need 1e-08 <= T <= 1000000000000" rates --T 1e300
expect_fail 2 "T" steady --T 1e-300
expect_fail 2 "gammadot" shear --gammadot 1e300
expect_fail 2 "gammadot" bagnold --gammadot 1e300
expect_fail 2 "lambda" --lambda 1e300 rates --T 1
expect_fail 2 "lambda" --lambda 101 rates --T 1
expect_fail 2 "phi" --phi 1e-300 rates --T 1
expect_fail 2 "e" --e 1e300 rates --T 1
expect_fail 2 "dP0" evolve --gammadot 0.03 --T0 1 --time 10 --dP0 1e300
expect_fail 2 "Pxy0" evolve --gammadot 0.03 --T0 1 --time 10 --Pxy0 -1e300
expect_fail 2 "time" evolve --gammadot 0.03 --T0 1 --time 1e300
expect_fail 2 "T0" evolve --gammadot 0.03 --T0 1e300 --time 10
expect_fail 2 "Tmax" flow --Tmin 1 --Tmax 1e300 --points 3
expect_fail 2 "points" evolve --gammadot 0.03 --T0 1 --time 10 --points 1e300
expect_fail 2 "Tmax" flow --Tmin 1 --Tmax 0.5 --points 3
for v in 1 0 -3 2.5 nan 1e7 x; do expect_fail 2 "points" flow --Tmin 0.1 --Tmax 1 --points "$v"; done
expect_fail 2 "points" evolve --gammadot 0.03 --T0 1 --time 10 --points 1
expect_fail 2 "matrix" stability --T 1 --matrix jacobian
expect_fail 2 "s-linear" stability --T 1 --s-linear maybe
expect_fail 2 "T0" evolve --gammadot 0.03 --time 10
expect_fail 2 "method" --method fastest rates --T 1


# A failed write is exit 3 with a message, on every
# path that writes (glibc drops its buffer after a failed write, so the
# final fflush alone succeeds; the help paths skipped the check).
# expect_write_fail DESC REDIRECT ARGS...: REDIRECT is "full" or "closed"
expect_write_fail() {
  desc=$1 how=$2; shift 2
  # the reason too (strerror of the failing call: it was "cannot write the output" alone)
  if [ "$how" = full ]; then "$S" "$@" >/dev/full 2>"$tmp/err"; rc=$? why="No space left on device"
  else "$S" "$@" >&- 2>"$tmp/err"; rc=$? why="Bad file descriptor"; fi
  [ "$rc" -eq 3 ] && grep -q "^sqwell: cannot write the output ($why)$" "$tmp/err" && ok \
    || bad "$desc: sqwell $* >$how exited $rc: $(cat "$tmp/err")"
}
for n in 1237 1255 1630 2473; do
  expect_write_fail "row 1" full --format json flow --Tmin 0.01 --Tmax 10 --points $n
done
for f in text csv json; do
  for c in "rates --T 1" "shear --gammadot 0.03" "shear --gammadot 0.01" "flow --Tmin 0.1 --Tmax 1 --points 3" \
           "evolve --gammadot 0.03 --T0 1 --time 10" version critical "stability --T 0.5"; do
    # (CSV of no states writes nothing, so it cannot fail)
    [ "$f $c" = "csv shear --gammadot 0.01" ] && continue
    # shellcheck disable=SC2086
    expect_write_fail "write paths" full --format $f $c
    # shellcheck disable=SC2086
    expect_write_fail "write paths" closed --format $f $c
  done
done
expect_write_fail "main job" full
expect_write_fail "main job" closed
expect_write_fail "row 2" full --help
expect_write_fail "row 2" closed --help
expect_write_fail "row 2" full rates --help
expect_write_fail "row 2" closed rates --help
# row 1b: SIGPIPE ignored (inherited), the reader goes away after 10 bytes
for n in 1237 2473 20000; do
  sh -c "trap '' PIPE; { \"$S\" --format json flow --Tmin 0.01 --Tmax 10 --points $n 2>\"$tmp/err\"; echo \$? >\"$tmp/rc\"; } | head -c 10 >/dev/null"
  [ "$(cat "$tmp/rc")" = 3 ] && grep -q "^sqwell: cannot write the output (Broken pipe)$" "$tmp/err" && ok || bad "row 1b: n = $n into head -c 10 exited $(cat "$tmp/rc"): $(cat "$tmp/err")"
done
# errors still go to stderr and keep their code when stdout is closed
"$S" rates --T 0 >&- 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "T = 0 is out of range" "$tmp/err" && ok || bad "usage error with stdout closed"

# row 9: messages show the value as given (or %.17g), never a rounding
# that contradicts the range
expect_msg() { # CODE TEXT ARGS...: exit CODE, stderr contains TEXT, stdout empty
  code=$1 text=$2; shift 2
  "$S" "$@" >"$tmp/out" 2>"$tmp/err"; rc=$?
  [ "$rc" -eq "$code" ] && [ ! -s "$tmp/out" ] && grep -qF -- "$text" "$tmp/err" && ok \
    || bad "sqwell $*: exit $rc, want $code and '$text' in: $(cat "$tmp/err")"
}
expect_msg 2 "--points = 1000001 is out of range" flow --Tmin 1 --Tmax 2 --points 1000001
expect_msg 2 "need Tmin = 1.01 T_lb = 0.01932251964 (the default) < Tmax" flow --Tmax 0.01
expect_msg 2 "--points = 1000000.5 is out of range: need an integer 2 <= points <= 1000000" flow --Tmin 1 --Tmax 2 --points 1000000.5
expect_msg 2 "--Tmax = 1.00000000001e12 is out of range" flow --Tmin 1 --Tmax 1.00000000001e12 --points 3
expect_msg 2 "need Tmin = 0.30000000000000004 < Tmax" flow --Tmin 0.30000000000000004 --Tmax 0.3 --points 3
expect_msg 2 "--Tmin = 9.9999999e-9 is out of range" flow --Tmin 9.9999999e-9 --Tmax 1 --points 3
expect_msg 2 "--points = 1000001 is out of range" evolve --gammadot 0.03 --T0 1 --time 10 --points 1000001
for o in T; do
  expect_msg 2 "--$o = 1e-400 is not representable as a double" rates --$o 1e-400
  expect_msg 2 "--$o = 1e400 is not representable as a double" rates --$o 1e400
  expect_msg 2 "--$o = -1e-310 is not representable as a double" steady --$o -1e-310
done
expect_msg 2 "--phi = 1e-400 is not representable as a double" --phi 1e-400 rates --T 1
expect_msg 2 "--e = 1e-330 is not representable as a double" --e 1e-330 critical
expect_msg 2 "--gammadot = 1e-400 is not representable as a double" shear --gammadot 1e-400
expect_msg 2 "--dP0 = 1e-400 is not representable as a double" evolve --gammadot 0.03 --T0 1 --time 10 --dP0 1e-400
expect_msg 2 "--T = 1.0000000000000001e-9 is out of range: need 1e-08 <= T <= 1000000000000" rates --T 1.0000000000000001e-9
expect_msg 2 "--kmin = 1.0000000001 is out of range: need an integer 1 <= kmin" clusters --snapshot /nonexistent --kmin 1.0000000001 --kmax 3
expect_msg 2 "--kmin = 3, --kmax = 2: need both" clusters --snapshot /nonexistent --kmin 3 --kmax 2
expect_msg 2 "--kmin = (none), --kmax = 2: need both" clusters --snapshot /nonexistent --kmax 2
# the ranges the table knows are checked before any model, the value as typed
expect_msg 2 "--T = 1.0000000000000001e12 is out of range: need 1e-08 <= T <= 1000000000000" rates --T 1.0000000000000001e12
# a range only the library knows: its bound, the value as typed
expect_msg 2 "--gammadot = 1e300 is out of range: need 2.2250738585072014e-308 <= gammadot <= 12130.968487313245" shear --gammadot 1e300

# row 10: CSV is a table with data or nothing: no header without a row
"$S" --format csv shear --gammadot 0.01 >"$tmp/out" 2>"$tmp/err" && [ ! -s "$tmp/out" ] && ok \
  || bad "row 10: CSV of no states: '$(cat "$tmp/out")'"
[ "$("$S" --format csv shear --gammadot 0.03 | wc -l)" -eq 3 ] && ok || bad "CSV of two states: header and 2 rows"
"$S" --format csv version | awk -F, 'NR == 1 && $1 == "version" {h = 1} NR == 2 && $1 ~ /^[0-9]+\.[0-9]+\.[0-9]+$/ {v = 1} END {exit !(h && v && NR == 2)}' \
  && ok || bad "CSV of scalars: header and one line"

# row 11: flow streams its rows: peak memory does not grow with --n.
# Before the fix 1e5 points took 70 MB more than 10 points.  Under ASan
# the quarantine keeps freed blocks (RSS grows with all allocations), so
# it is switched off for this measure; valgrind's freed-block list does
# the same and cannot be, so there memory is left to the other two runs.
if [ -x /usr/bin/time ] && [ -z "${SQW_RUNNER:-}" ]; then
  rss() { ASAN_OPTIONS="${ASAN_OPTIONS:-}:quarantine_size_mb=0" /usr/bin/time -f %M \
            "$S" flow --Tmin 0.01 --Tmax 10 --points "$1" 2>&1 >/dev/null | tail -n 1; }
  r0=$(rss 10) r1=$(rss 100000)
  [ $((r1 - r0)) -lt 6000 ] && ok || bad "row 11: flow --points 100000 peak RSS $r1 KB vs $r0 KB for 10 points"
fi
if [ -x /usr/bin/time ]; then
  # the chunks (1024 rows) join: one header, every T once, increasing, from Tmin to Tmax
  "$S" --format csv flow --Tmin 0.01 --Tmax 10 --points 2049 >"$tmp/f1"
  awk -F, 'NR == 1 {h = ($1 == "exists"); for (i = 1; i <= NF; i++) if ($i == "T") c = i}
    NR > 1 {if ($c + 0 <= last || $1 == "exists") bad = 1; last = $c + 0; n++}
    NR == 2 {first = $c} END {exit !(h && c && !bad && n == 2049 && first == 0.01 && last == 10)}' "$tmp/f1" \
    && ok || bad "row 11: 2049 rows across chunks"
else
  bad "row 11: /usr/bin/time is missing (make check installs it)"
fi

# rows 4 and 7: evolve from a start whose first trial step overshoots runs;
# every run ends (hot: T left the range) or reports (the step budget)
expect_reason() { # REASON ARGS...
  want=$1; shift
  "$S" --format json "$@" >"$tmp/out" 2>"$tmp/err" && grep -q "\"reason\": \"$want\"" "$tmp/out" && ok \
    || bad "sqwell $*: want reason $want: $(head -c 200 "$tmp/out") $(cat "$tmp/err")"
}
expect_reason time --phi 0.49 evolve --gammadot 1 --T0 1e9 --time 1e-3
expect_reason time evolve --gammadot 1 --T0 9.9e11 --time 0.01
expect_reason hot --e 1 evolve --gammadot 1e4 --T0 1 --time 1e15
# the issue's case: once 24 s for tmax 1e3 and endless for 1e15; now 1e7
# evaluations, 0.8 s (30 s under valgrind, which leaves it to the C suite
# "transients")
[ -z "${SQW_RUNNER:-}" ] && expect_msg 3 "evaluations (the budget) reached only t = " --e 1 evolve --gammadot 1 --T0 1 --time 1e15


# Deprecated spellings still work, say so once on stderr,
# and give the same output as the new ones
"$S" flow --Tmin 0.5 --Tmax 2 --points 4 >"$tmp/new" 2>"$tmp/new.err"
"$S" flow --Tmin 0.5 --Tmax 2 --n 4 >"$tmp/old" 2>"$tmp/old.err"
cmp -s "$tmp/new" "$tmp/old" && [ ! -s "$tmp/new.err" ] && [ "$(cat "$tmp/old.err")" = "sqwell: --n is deprecated: use --points" ] \
  && ok || bad "flow --n alias: $(cat "$tmp/old.err")"
"$S" --format json evolve --gammadot 0.03 --T0 1 --time 100 >"$tmp/new" 2>"$tmp/new.err"
"$S" --format json evolve --gammadot 0.03 --T0 1 --tmax=100 >"$tmp/old" 2>"$tmp/old.err"
cmp -s "$tmp/new" "$tmp/old" && [ ! -s "$tmp/new.err" ] && [ "$(cat "$tmp/old.err")" = "sqwell: --tmax is deprecated: use --time" ] \
  && ok || bad "evolve --tmax alias: $(cat "$tmp/old.err")"
expect_fail 2 "twice" flow --Tmin 0.5 --Tmax 2 --points 4 --n 4
expect_fail 2 "twice" evolve --gammadot 0.03 --T0 1 --time 10 --tmax 10
expect_fail 2 "option --time given twice, as --time and as --tmax" evolve --gammadot 0.03 --time 1e6 --tmax 5
# a value a double cannot hold: the option's own range, not a 0 it refuses
# (the message said "out of range" as for any value: it says why: no double holds it)
expect_fail 2 "time = 1e-320 is not representable as a double: its magnitude is below the smallest normal one, 2.2250738585072014e-308 (it would be read as 0 or lose its digits); need 2.2250738585072014e-308 <= time <= 1000000000000000" evolve --gammadot 0.03 --T0 1 --time 1e-320
expect_fail 2 "e-list: 1e-320 is not representable as a double: its magnitude is below the smallest normal one" map --lambda-list 1.5 --e-list 0.5,1e-320
expect_fail 2 "e = 1e-320 is not representable as a double: its magnitude is below the smallest normal one" --e 1e-320 md --cells 3
expect_fail 2 "e = 1e-310 is not representable as a double" --e 1e-310 bagnold --gammadot 0.1
expect_fail 2 "gammadot = 1e400 is not representable as a double: its magnitude is above the largest, 1.7976931348623157e+308 (it would be read as inf); need 0 or 1e-08 <= gammadot <= 1.7976931348623157e+308" md --gammadot 1e400
# a text table's columns stay apart for values that fill the width (19:
# -1.23456789012e-300 was glued to the column before it): every row has as
# many words as the head, and the dP column reads back the value given
"$S" evolve --gammadot 0.03 --T0 1 --time 10 --dP0 -1.23456789012e-300 >"$tmp/wide.txt" 2>/dev/null
awk '/^series:/ { on = 1; next } on && !n { n = NF; c = 0; for (i = 1; i <= NF; i++) if ($i == "dP") c = i; next }
  on && NF != n { bad = 1 } on && !first { first = 1; if ($c != "-1.23456789012e-300") bad = 1 }
  END { exit !(n == 4 && c && first && !bad) }' "$tmp/wide.txt" && ok || bad "a 19-character value glued to its neighbour: $(sed -n 4,5p "$tmp/wide.txt")"
# user text in messages: bounded (40 bytes, then ...) and escaped
"$S" bagnold --gammadot "$(awk 'BEGIN { for (i = 0; i < 100000; i++) printf "1"; printf "x" }')" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && [ "$(wc -c <"$tmp/err")" -lt 200 ] && grep -q "'1111111111111111111111111111111111111111\.\.\.'" "$tmp/err" && ok || bad "a 100 kB value: $(head -c 300 "$tmp/err")"
"$S" bagnold --gammadot "$(printf '\033[31m1')" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && ! grep -q "$(printf '\033')" "$tmp/err" && grep -q 'x1b\[31m1' "$tmp/err" && ok || bad "an escape sequence in a value reaches stderr"
"$S" "$(printf 'nope\033[2J')" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && ! grep -q "$(printf '\033')" "$tmp/err" && ok || bad "an escape sequence in a command name reaches stderr"
expect_msg 2 "--n = 1 is out of range: need an integer 2 <= points <= 1000000" flow --Tmin 1 --Tmax 2 --n 1
# an alias belongs to its command: md has --time of its own, no --tmax
expect_fail 2 "unknown option --tmax" md --cells 3 --tmax 10
# every value is checked before anything runs, even an option the run
# would not reach: the enum word after a valid T
expect_fail 2 "s-linear" stability --T 0.01 --s-linear maybe

# --help comes from the option tables: every option of every command, its
# range and default
for c in integrals rates bagnold steady shear enskog flow critical evolve stability map clusters md version; do
  "$S" $c --help >"$tmp/help" 2>&1 && grep -q "^usage: sqwell \[global options\] $c" "$tmp/help" && ok || bad "$c --help: $(head -n 2 "$tmp/help")"
done
"$S" flow --help | grep -q -- '--points N .*an integer 2 <= points <= 1000000 (default 50) \[--n: deprecated alias\]' && ok || bad "flow --help: points"
"$S" evolve --help | grep -q -- '--time t .*0 < time <= 1000000000000000 (required) \[--tmax: deprecated alias\]' && ok || bad "evolve --help: time"
"$S" stability --help | grep -q -- '--matrix fixed-shear|paper .*(default fixed-shear)' && ok || bad "stability --help: matrix"
for o in gammadot cells boundary wall T0 time discard sample seed eps snapshot snapshot-every ck; do
  "$S" md --help | grep -q -- "^  --$o " && ok || bad "md --help lacks --$o"
done
"$S" --help | grep -q -- '--format text|csv|json' && ok || bad "global --help: format"

# The main job in every format: the same numbers as its text
"$S" --format json >"$tmp/sum.json" && ok || bad "summary json"
"$S" --format csv >"$tmp/sum.csv" && ok || bad "summary csv"
[ "$(wc -l <"$tmp/sum.csv")" -eq 12 ] && ok || bad "summary csv: header, 1 fold, 10 flow rows: $(wc -l <"$tmp/sum.csv") lines"

# JSON of every command parses (python3 json), and every field equals the
# CSV of the same command and the text (12 digits, another path); strings
# with quotes, backslashes, line breaks, control characters, a comma and
# bytes that are not UTF-8 (a snapshot file name) round-trip
cat >"$tmp/rt.py" <<'PY'
import csv, io, json, math, os, subprocess, sys
S, tmp = sys.argv[1], sys.argv[2]
fails = []
def run(args):
    r = subprocess.run([S] + args, capture_output=True)
    if r.returncode != 0:
        raise RuntimeError("sqwell %s: exit %d: %s" % (args, r.returncode, r.stderr))
    return r.stdout.decode("utf-8")
def same(j, c, t, where):
    # j from JSON; c the CSV cell (None: no such column); t the text value (or None)
    if c is None:
        ok = False
    elif isinstance(j, bool):
        ok = c == ("true" if j else "false")
    elif j is None:
        ok = c in ("", "nan")
    elif isinstance(j, (int, float)):
        ok = float(c) == j and "%.17g" % j == "%.17g" % float(c)
        if ok and t is not None:
            ok = t not in ("-", "nan") and abs(float(t) - j) <= 1e-11 * abs(j)
    else:
        ok = c == j and (t is None or t == j)
    if not ok:
        fails.append("%s: json %r, csv %r, text %r" % (where, j, c, t))
def text_scalars(out):
    vals = {}
    for line in out.splitlines():
        if line.endswith(":") or line.startswith(" "):
            break
        k, _, v = line.partition("  ")
        vals[k] = v.strip()
    return vals
def check(args, text=True):
    where = repr(" ".join(args))
    try:
        j = json.loads(run(["--format", "json"] + args))
        rows = list(csv.reader(io.StringIO(run(["--format", "csv"] + args), newline="")))
        txt = text_scalars(run(["--format", "text"] + args)) if text else {}
    except Exception as e:  # noqa: BLE001 - the test reports any failure
        fails.append("%s: %s" % (where, e))
        return None
    lists = [k for k, v in j.items() if isinstance(v, list)]
    scal = [k for k in j if k not in lists]
    head = rows[0] if rows else []
    n = 0
    if not lists:
        if len(rows) != 2 or head != scal:
            fails.append("%s: CSV %r against JSON keys %r" % (where, head, scal))
            return j
        for k, c in zip(head, rows[1]):
            same(j[k], c, txt.get(k), where + " " + k)
            n += 1
    else:
        want_rows = [(l, r) for l in lists for r in j[l]]
        if len(rows) != (len(want_rows) + 1 if want_rows else 0):
            fails.append("%s: %d CSV lines for %d rows" % (where, len(rows), len(want_rows)))
            return j
        # a row key that is a scalar's too (md's T, M2; shear's gammadot)
        # is headed LIST.KEY: a CSV reader keyed by name keeps both
        if len(set(head)) != len(head):
            fails.append("%s: CSV header repeats a name: %r" % (where, head))
        def col(l, k):
            return l + "." + k if k in scal else k
        ns = len(scal) + (len(lists) > 1)
        if head[:len(scal)] != scal or (len(lists) > 1 and head[len(scal)] != "list"):
            fails.append("%s: CSV header %r against JSON keys %r" % (where, head, scal))
            return j
        for (l, r), line in zip(want_rows, rows[1:]):
            for i, k in enumerate(scal):
                same(j[k], line[i], txt.get(k), where + " " + k)
            if len(lists) > 1 and line[len(scal)] != l:
                fails.append("%s: list column %r, want %r" % (where, line[len(scal)], l))
            cells = dict(zip(head[ns:], line[ns:]))
            if len(lists) == 1 and head[ns:] != [col(l, k) for k in r]:
                fails.append("%s: CSV row keys %r, JSON %r" % (where, head[ns:], list(r)))
            for k, v in r.items():
                same(v, cells.get(col(l, k)), None, "%s %s.%s" % (where, l, k))
                n += 1
            extra = [k for k in head[ns:] if k not in [col(l, c) for c in r] and cells[k] != ""]
            if extra:
                fails.append("%s: CSV cells %r not in the JSON row" % (where, extra))
    if n == 0:
        fails.append("%s: no field compared" % where)
    return j

# inputs that need 17 digits: the output gives back the very double
def x17(v):
    return repr(math.nextafter(v, 2 * v))
def echo(j, want, where):
    for k, v in want.items():
        got = j.get(k) if j is not None else None
        if got != float(v):
            fails.append("%s: %s = %r, want the input %s" % (where, k, got, v))
T, g, e, lam = x17(0.91), x17(0.03), x17(0.98), x17(1.5)
j = check(["--e", e, "--lambda", lam, "--phi", x17(0.01)], text=False)  # its text: own layout
echo(j, {"e": e, "lambda": lam, "phi": x17(0.01)}, "summary")
check(["version"])
echo(check(["--lambda", lam, "integrals", "--T", T]), {"T": T, "lambda": lam}, "integrals")
echo(check(["--nu12", "derived", "rates", "--T", T]), {"T": T}, "rates")
echo(check(["bagnold", "--gammadot", g]), {"gammadot": g}, "bagnold")
echo(check(["steady", "--T", T]), {"T": T}, "steady")
echo(check(["shear", "--gammadot", g]), {"gammadot": g}, "shear")
j = check(["flow", "--Tmin", x17(0.01), "--Tmax", x17(10), "--points", "7"])
if j:
    echo(j["points"][0], {"T": x17(0.01)}, "flow")
    echo(j["points"][-1], {"T": x17(10)}, "flow")
check(["critical"])
check(["--lambda", "2.2", "critical"])
j = check(["--phi", "0.05", "map", "--e-list", e + ",1", "--lambda-list", lam])
if j:
    echo(j["points"][0], {"e": e, "lambda": lam}, "map")
echo(check(["evolve", "--gammadot", g, "--T0", "1", "--time", "100", "--points", "5"]),
     {"gammadot": g}, "evolve")
echo(check(["stability", "--T", T, "--matrix", "paper", "--s-linear", "yes"]), {"T": T}, "stability")
name = 'q"uote\\back\nline\ttab\x01ctl,comma \u00e9.xyz'
path = os.path.join(tmp, name)
j = check(["md", "--cells", "3", "--time", "4", "--sample", "1", "--snapshot", path], text=False)
if j is not None and j.get("snapshot") != path:
    fails.append("md: snapshot %r, want %r" % (j.get("snapshot"), path))
j = check(["clusters", "--snapshot", path, "--cutoff", x17(1.2)], text=False)
echo(j, {"cutoff": x17(1.2)}, "clusters")
if j is not None and j.get("snapshot") != path:
    fails.append("clusters: snapshot %r, want %r" % (j.get("snapshot"), path))
# a byte that is not UTF-8 is U+FFFD: the JSON stays valid
bad = os.path.join(tmp.encode(), b"x\xffy.xyz")
with open(path, "rb") as f, open(bad, "wb") as g:
    g.write(f.read())
r = subprocess.run([S, "--format", "json", "clusters", "--snapshot", bad], capture_output=True)
try:
    got = json.loads(r.stdout.decode("utf-8"))["snapshot"]
    if got != os.path.join(tmp, "x\ufffdy.xyz"):
        fails.append("non-UTF-8 name: %r" % got)
except Exception as e:  # noqa: BLE001
    fails.append("non-UTF-8 name: %s %r" % (e, r.stdout[:200]))
for f in fails:
    print("FAIL: " + f.replace("\n", "\\n"))
print("done %d" % len(fails))
PY
python3 "$tmp/rt.py" "$S" "$tmp" >"$tmp/rt.out" 2>&1
grep '^FAIL' "$tmp/rt.out" | while read -r l; do echo "$l"; done
grep -q '^done 0$' "$tmp/rt.out" && ok || bad "JSON round trip: $(grep -v '^FAIL' "$tmp/rt.out" | tail -n 5)"

# Every message about a value the user typed names
# the option with its dashes and shows the value as typed, also where the
# library checks it (it prints "name = %.17g", which is not what was typed)
expect_msg 2 "sqwell: --e = 1e30 is out of range: need 2.2250738585072014e-308 <= e <= 1" --e 1e30 version
expect_msg 2 "sqwell: --e = -0 is out of range: need 2.2250738585072014e-308 <= e <= 1" --e -0 rates --T 1
expect_msg 2 "sqwell: --lambda = 9999999999999999999999 is out of range: need 1.0001 <= lambda <= 100" \
  rates --T 1 --lambda 9999999999999999999999
expect_msg 2 "sqwell: --phi = 1e-13 is out of range: need 1e-12 <= phi < 0.5" --phi=1e-13 critical
expect_msg 2 "sqwell: --gammadot = 1e30 is out of range: need 2.2250738585072014e-308 <= gammadot <= " bagnold --gammadot 1e30
expect_msg 2 "sqwell: --gammadot = 2e4 is out of range: need 2.2250738585072014e-308 <= gammadot <= " shear --gammadot 2e4
expect_msg 2 "sqwell: --gammadot = 2e4 is out of range: need 2.2250738585072014e-308 <= gammadot <= " evolve --gammadot 2e4 --T0 1 --time 1
expect_msg 2 "sqwell: --dP0 = 5 is out of range: need -1.5 <= dP0 <= 3" evolve --gammadot 0.1 --T0 1 --time 1 --dP0 5
expect_msg 2 "sqwell: --Pxy0 = 0.9 is out of range: need -0.88191710368819687 <= Pxy0 <= 0.88191710368819687" \
  evolve --gammadot 0.1 --T0 1 --time 1 --dP0 2 --Pxy0 0.9
expect_msg 2 "sqwell: --T0 = 0.00001 is out of range: need T0 > T_lb = " evolve --gammadot 0.1 --T0 0.00001 --time 1
expect_msg 1 "sqwell: --T = 0.0010: no steady state at or below T_lb = " steady --T 0.0010
expect_msg 2 "sqwell: --cells = 1: the box" md --cells 1
expect_msg 2 "sqwell: --discard = 0.1 is out of range: need 0 or 2.2250738585072014e-308 <= discard < 0.1 (--time = 0.1)" md --discard 0.1 --time 0.1
expect_msg 2 "sqwell: --sample = 0.3 is out of range: need 2.2250738585072014e-308 <= sample <= 0.2 (--time = 0.2)" md --sample 0.3 --time 0.2
expect_msg 2 "sqwell: --lambda = 4.0 is out of range: need 1 < lambda <= 2" --lambda 4.0 md

# a font escape written through an interpreting printf is a form feed: the
# page showed "mdRP--gammadot" (groff -ww does not warn of it)
! grep -q "$(printf '\f')" sqwell.1 && ok || bad "man page holds a form feed (a broken \\fR)"
# every option of every command (its --help, from the tables) is in the man
# page and in docs/cli.md, whose "Options of every command" blocks are the
# --help text itself (tests/readme.sh checks them against the binary)
for c in "" version integrals rates bagnold steady shear flow critical map evolve stability clusters md; do
  # shellcheck disable=SC2086
  for o in $("$S" $c --help | sed -n 's/^  --\([A-Za-z0-9-]*\).*/\1/p'); do
    grep -q -- "\\\\-\\\\-$o\\([^a-zA-Z0-9-]\\|\$\\)" sqwell.1 && ok || bad "man page lacks ${c:-global} --$o"
    grep -q -- "^  --$o " docs/cli.md && ok || bad "docs/cli.md lacks ${c:-global} --$o"
  done
done

# Every global option against every command (second red team, C1/C2): a
# command reads the option (its output differs from the run without it),
# or its result does not depend on it and a note on stderr says so (the
# same output: version's, integrals' --e, bagnold's --lambda), or it
# refuses it before anything runs (exit 2, nothing on stdout, the option
# named as typed: map's --e, --lambda, whose values are the lists'); never
# accepted and silently ignored, nor failing late (--density enskog map:
# rows of "no-convergence", exit 0).
"$S" md --cells 2 --time 8 --sample 1 --snapshot "$tmp/g.xyz" >/dev/null 2>&1
# This loop and the ranges' below (about 800 runs of parse-level checks)
# use the bare binary under SQW_RUNNER: each run is 0.5 s of CPU under
# valgrind, and the ASan run of this script covers them for memory errors.
G=$SQW_BIN
for c in "version" "integrals --T 1" "rates --T 1" "bagnold --gammadot 0.1" "steady --T 1" \
         "shear --gammadot 0.1" "enskog --T 1" "flow --points 3" "critical" \
         "map --e-list 0.9 --lambda-list 1.5" "evolve --gammadot 0.05 --T0 1 --time 5" \
         "stability --T 1" "clusters --snapshot $tmp/g.xyz" "clusters --snapshot $tmp/g.xyz --cutoff 1.2" \
         "md --cells 2 --time 8 --sample 1" "md --cells 2 --time 8 --sample 1 --boundary periodic --T0 1" \
         "md --cells 2 --time 8 --sample 1 --eps 0" ""; do
  # shellcheck disable=SC2086
  "$G" --format csv $c >"$tmp/base" 2>/dev/null || bad "global options: '$c' alone failed"
  for o in "--e 0.9" "--lambda 1.3" "--phi 0.05" "--nu12 derived" "--method plain" "--hardcore exact" \
           "--density enskog"; do
    # (evolve on the plain path runs out of its evaluation budget: issue 20 row 13)
    [ "$o $c" = "--method plain evolve --gammadot 0.05 --T0 1 --time 5" ] && continue
    # shellcheck disable=SC2086
    "$G" --format csv $o $c >"$tmp/out" 2>"$tmp/err"; rc=$?
    if [ $rc -eq 0 ] && cmp -s "$tmp/out" "$tmp/base"; then
      grep -q -- "^sqwell: note: ${o% *} = ${o#* } does not enter command " "$tmp/err" && ok ||
        bad "'$o' accepted and silently ignored by '$c'"
    elif [ $rc -eq 0 ]; then
      ok # read (md echoes the words beside a note when it has no theory rows)
    else
      [ $rc -eq 2 ] && [ ! -s "$tmp/out" ] && grep -q -- "^sqwell: ${o% *} = ${o#* }: command " "$tmp/err" && ok ||
        bad "'$o $c': exit $rc, not refused naming the option: $(head -c 300 "$tmp/err")"
    fi
  done
done
# the refusals' words: what the command reads, or where the value goes
expect_note() { # TEXT ARGS...: exit 0, TEXT a line of stderr
  text=$1; shift
  "$S" "$@" >"$tmp/out" 2>"$tmp/err"; rc=$?
  [ "$rc" -eq 0 ] && [ -s "$tmp/out" ] && grep -qxF -- "$text" "$tmp/err" && ok \
    || bad "sqwell $*: exit $rc, want 0 and '$text' in: $(cat "$tmp/err")"
}
expect_note "sqwell: note: --e = 0.9 does not enter command integrals (of the model's options it reads only --lambda, --nu12, --method)" --e 0.9 integrals --T 1
expect_note "sqwell: note: --lambda = 2 does not enter command version (it reads none of the model's options)" --lambda 2 version
expect_note "sqwell: note: --method = plain does not enter command bagnold (of the model's options it reads only --e, --phi, --density)" --method plain bagnold --gammadot 0.1
expect_note "sqwell: note: --nu12 = derived does not enter command md (md's theory rows use it, and a run with --boundary periodic has none)" --nu12 derived md --boundary periodic --cells 2 --time 4 --T0 1
expect_note "sqwell: note: --hardcore = exact does not enter command md (md's theory rows use it, and a run with --gammadot 0 has none)" --hardcore exact md --gammadot 0 --cells 2 --time 4 --T0 1
expect_msg 2 "sqwell: --density = enskog: command critical is the dilute theory's; an Enskog model's steady states are command enskog (--T T or --gammadot G)" --density enskog critical
expect_msg 2 "sqwell: --density = enskog: command bagnold is the dilute theory's" --density enskog bagnold --gammadot 0.1
# a sweep's task is checked the same way, before any task runs; a note is
# said once for the plan (it was lost with the tasks' captured messages)
printf 'command = bagnold\ngammadot = 0.1\nlambda = 1.3, 1.5\n' >"$tmp/n.plan"
"$S" --format csv sweep --plan "$tmp/n.plan" >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc -eq 0 ] && [ "$(cat "$tmp/err")" = "sqwell: $tmp/n.plan: task 0 (bagnold --gammadot 0.1 --lambda 1.3): note: --lambda = 1.3 does not enter command bagnold (of the model's options it reads only --e, --phi, --density) (and the like in other tasks)" ] &&
  ok || bad "sweep's note: exit $rc, $(cat "$tmp/err")"
printf 'command = map\ne-list = 0.9\nlambda-list = 1.5\ne = 0.8, 0.9\n' >"$tmp/g.plan"
expect_msg 2 "--e = 0.8: command map does not use it (its grid's values of e are --e-list)" sweep --plan "$tmp/g.plan"
# flow at e = 1 says why in flow's words (it said "no critical point")
expect_msg 1 "sqwell: --e = 1: no sheared steady state exists at e = 1 (no cooling, zeta = 0), so there is no flow curve" --e 1 flow
# a flow curve without T_lb (and so without a minimum) starts at SQW_T_MIN by
# default: it exited 1, "no critical point", although every T has a state
"$S" --format csv --e 0.9999999999999999 --lambda 1.0001 flow --points 2 >"$tmp/out" 2>"$tmp/err" &&
  awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "T") c = i} NR > 1 && $1 == "true" {n++; T[n] = $c}
           END {exit !(n == 2 && T[1] == 1e-08 && T[2] == 1000)}' "$tmp/out" && ok ||
  bad "flow without T_lb: $(cat "$tmp/err" "$tmp/out")"

# Every range a message states holds only values the option accepts (G:
# "need a finite number" for a subnormal --e, "need gammadot >= 0" for md's
# 1e-320, "need T0 > 0" for 1e400).  For every numeric option of every
# command (from its --help) a few hostile values provoke its messages; each
# range stated is parsed, and its ends (closed) or the doubles next to
# them (open), and 0 when stated, are given back: none may be refused by a
# message stating that same range again, nor as not representable (a value
# within it that another option narrows, --sample above --time, is refused
# with the narrower range, which is checked in its turn).
python3 - "$G" "$tmp" >"$tmp/ranges" 2>&1 <<'EOF'
import math, re, subprocess, sys
S, tmp = sys.argv[1], sys.argv[2]
snap = tmp + "/g.xyz"
# a base line per command whose checks pass and whose work is refused at
# once after them (md: a restart file that does not exist; sweep: a plan)
base = {"": ["rates", "--T", "1"], "integrals": ["--T", "1"], "rates": ["--T", "1"],
        "bagnold": ["--gammadot", "0.1"], "steady": ["--T", "1"], "shear": ["--gammadot", "0.1"],
        "enskog": ["--T", "1"], "flow": ["--points", "3"], "map": ["--e-list", "0.9", "--lambda-list", "1.5"],
        "evolve": ["--gammadot", "0.05", "--T0", "1", "--time", "5"], "stability": ["--T", "1"],
        "clusters": ["--snapshot", snap], "md": ["--cells", "3", "--restart", tmp + "/none.ck"],
        "sweep": ["--plan", tmp + "/none.plan"]}
def opts(cmd):
    h = subprocess.run([S] + ([cmd] if cmd else []) + ["--help"], capture_output=True, text=True).stdout
    if not cmd:
        h = h.split("commands:")[0]
    # the numeric ones: not a file, not one of words
    return [m.group(1) for m in re.finditer(r"^  --([A-Za-z0-9-]+) (?!FILE)(?!\S*\|)\S+ ", h, re.M)]
def line(cmd, name, val):
    b = list(base[cmd])
    if cmd == "":  # a global option
        return ["--" + name, val] + b
    if "--" + name in b:
        b[b.index("--" + name) + 1] = val
    else:
        b += ["--" + name, val]
    return [cmd] + b
def run(args):
    r = subprocess.run([S] + args, capture_output=True, text=True, timeout=120)
    return r.returncode, r.stderr
num = r"(-?[0-9.]+(?:e[-+]?[0-9]+)?)"
def values(rng, name):
    """the values the range text states at its ends"""
    out = []
    rng = re.sub(r"^an integer ", "", rng)
    for part in re.split(r", | or ", rng):
        part = part.strip()
        if part == "0":
            out.append(0.0); continue
        nm = re.escape(name)
        m = re.fullmatch(num + r" (<=?) (\|?)" + nm + r"\|? (<=?) " + num, part)
        if m:
            lo, lop, ab, hop, hi = float(m.group(1)), m.group(2), m.group(3), m.group(4), float(m.group(5))
            a = lo if lop == "<=" else math.nextafter(lo, math.inf)
            z = hi if hop == "<=" else math.nextafter(hi, -math.inf)
            out += [a, z] + ([-a, -z] if ab else [])
            continue
        m = re.fullmatch(nm + r" (>=?|<=?) " + num, part)
        if m:
            v, op = float(m.group(2)), m.group(1)
            out.append(v if "=" in op else math.nextafter(v, math.inf if ">" in op else -math.inf))
            continue
        # a range in other terms (md: "N (gammadot L)^2 <= X"): no end to give back
    return out
fails = checked = 0
for cmd in base:
    for name in opts(cmd):
        seen = set()
        for bad in ["1e-320", "-1e-320", "1e400", "-1e400", "-1", "0", "0.5", "1e308", "-1e308"]:
            rc, err = run(line(cmd, name, bad))
            for m in re.finditer(r"--" + re.escape(name) + r"(?: = |: )\S+ (?:is out of range|is not representable as a double).*?; need (.*)$|--" + re.escape(name) + r" = \S+ is out of range: need (.*)$", err, re.M):
                rng = (m.group(1) or m.group(2))
                rng = re.sub(r" \(.*$|, half the .*$", "", rng).strip()
                if rng in seen:
                    continue
                seen.add(rng)
                for v in values(rng, name):
                    text = repr(v) if v != int(v) or abs(v) >= 1e16 else "%d" % v
                    rc2, err2 = run(line(cmd, name, text))
                    checked += 1
                    pre = r"--%s(?: = |: )%s " % (re.escape(name), re.escape(text))
                    same = re.search(pre + r"is out of range: need (.*)$", err2, re.M)
                    if re.search(pre + "is not representable", err2) or (
                            same and re.sub(r" \(.*$|, half the .*$", "", same.group(1)).strip() == rng):
                        fails += 1
                        print("FAIL: %s --%s: the range '%s' offers %s, refused: %s" % (cmd or "global", name, rng, text, err2.strip()[:300]))
print("checked %d values, %d refused" % (checked, fails))
sys.exit(1 if fails or checked < 100 else 0)
EOF
rc=$?
grep '^FAIL' "$tmp/ranges" | head -n 20 | while read -r l; do echo "$l"; done
[ $rc -eq 0 ] && ok || bad "ranges: $(tail -n 3 "$tmp/ranges")"

summary
