#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The DSMC oracle's refusals (red team 7): what printed nan, a negative
# viscosity or ran without end with exit 0 is refused (exit 2) or said
# (exit 3), naming the option.  Usage: tests/oracle/cli_dsmc.sh DSMC_BINARY
D=$1
errf=$(mktemp)
trap 'rm -f "$errf"' EXIT
pass=0 fail=0
expect() { # CODE TEXT ARGS...: exit CODE, nothing on stdout, TEXT on stderr
  code=$1 text=$2; shift 2
  out=$("$D" "$@" 2>"$errf"); rc=$?
  if [ "$rc" -eq "$code" ] && [ -z "$out" ] && grep -q -- "$text" "$errf"; then pass=$((pass + 1))
  else fail=$((fail + 1)); echo "FAIL: dsmc_usf $*: exit $rc, want $code with '$text': $(cat "$errf") $out"; fi
}
expect 2 "--replicas: 1: give 2 .. 1000" usf --gammadot 0.1 --N 100 --run 10 --warm 1 --replicas 1
expect 2 "--T0: 1e+200: give 1e-2 T_B <= T0 <= 1e2 T_B" usf --gammadot 0.1 --N 100 --run 10 --replicas 2 --T0 1e200
expect 2 "--T0: 1e-300" usf --gammadot 0.1 --N 100 --run 10 --replicas 2 --T0 1e-300
expect 2 "--dt: 1e-300: give 1e-3 .. 1" usf --gammadot 0.1 --N 100 --run 10 --replicas 2 --dt 1e-300
expect 2 "over the bounds 2e11 and 1e9" usf --gammadot 0.1 --N 1e7 --run 1e6 --replicas 1000
# a start 9 times Bagnold's T with a warm-up of 1 collision: still cooling
expect 3 "not steady, or too short to tell: heating / loss = " usf --gammadot 0.1 --N 100 --run 10 --warm 1 --replicas 2 --T0 60
# a run of about one step passed the steady check with a balance of 23.8 +- 24
expect 2 "--run: 1e-300: give 10 .. 1e6" usf --e 0.9 --gammadot 1 --N 100 --replicas 2 --warm 0 --run 1e-300
# red team 9: usf without shear or thermostat cooled without end (a hang at
# e = 0.1, a transient printed as a state at 0.5); a shear 1e150 times the
# collision rate at T0 hung in its candidate pairs; --warm out of range was
# a run failure (exit 1); a subnormal was "not a number"
expect 2 "--gammadot: 0 without --thermostat cools without end" usf --e 0.1 --gammadot 0 --T0 1 --N 20 --replicas 2 --run 10 --warm 100
expect 2 "--gammadot: 1 is 9.0.*e+150 times the collision rate at T0 = 1e-300" usf --e 1 --gammadot 1 --thermostat --T0 1e-300 --N 50 --replicas 2 --run 10 --warm 0
expect 2 "--warm: -5: give 0 .. 1e6" usf --e 0.9 --gammadot 0.01 --N 100 --warm -5
expect 2 "--phi: '1e-320' is below the smallest normal double" hcs --e 0.9 --phi 1e-320
# a default T0 out of reach is the --gammadot typed, not --T0
expect 2 "--gammadot: 1e-300: its Bagnold temperature" usf --e 0.9 --gammadot 1e-300 --N 100 --replicas 2
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
