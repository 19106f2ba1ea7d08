#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# CLI tests of `sqwell md`: exit codes and the parameter named for bad
# input, the summary's keys, determinism, snapshots.  Small and short runs
# (N = 108): the physics is tested in the C suites.  Usage: tests/cli_md.sh CLI
set -u
if [ -n "${SQW_RUNNER:-}" ]; then
  wrapped=$(mktemp)
  printf '#!/bin/sh\nexec %s %s "$@"\n' "$SQW_RUNNER" "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")" >"$wrapped"
  chmod +x "$wrapped"
  S=$wrapped
else
  S=$1
fi
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp" ${wrapped:-}' EXIT

expect_fail() { # CODE PARAM ARGS...
  code=$1 param=$2; shift 2
  "$S" "$@" >"$tmp/out" 2>"$tmp/err"; rc=$?
  if [ "$rc" -ne "$code" ]; then bad "sqwell $* exited $rc, want $code"; return; fi
  if [ -s "$tmp/out" ]; then bad "sqwell $* wrote to stdout"; return; fi
  if ! grep -q -- "$param" "$tmp/err"; then bad "sqwell $*: stderr does not name $param: $(cat "$tmp/err")"; return; fi
  ok
}
small="--cells 3 --time 10 --sample 1"
expect_fail 2 cells md --cells 0
expect_fail 2 cells md --cells 2.5
expect_fail 2 phi --phi 0.3 md --boundary walls --cells 3
expect_fail 2 phi --phi 0.6 md --cells 3
expect_fail 2 time md --cells 3 --time -1
expect_fail 2 time md --cells 3 --time nan
expect_fail 2 boundary md --cells 3 --boundary sideways
expect_fail 2 gammadot md --cells 3 --gammadot -0.1
expect_fail 2 gammadot md --cells 3 --boundary periodic --gammadot 0.1
expect_fail 2 T0 md --cells 3 --boundary periodic
expect_fail 2 discard md $small --discard 10
expect_fail 2 sample md $small --sample 0
expect_fail 2 eps md $small --eps 0.5
expect_fail 2 wall md $small --boundary walls --wall sticky
expect_fail 2 snapshot md $small --snapshot-every 1
expect_fail 2 snapshot md $small --snapshot "$tmp/no/such/dir/x.xyz"

# the summary's keys (JSON), and the series with one row per sample
"$S" --format json md $small >"$tmp/a.json" 2>"$tmp/err" || bad "md json run: $(cat "$tmp/err")"
for k in N L boundary gammadot T0 T T_err eta eta_err dT dT_err Pxy Pxy_err Pk_ratio M2 M2_err series; do
  grep -q "\"$k\":" "$tmp/a.json" && ok || bad "md json has no key $k"
done
n=$(grep -o '"t":' "$tmp/a.json" | wc -l)
[ "$n" -eq 10 ] && ok || bad "md series has $n rows, want 10"
[ -s "$tmp/err" ] && bad "md wrote to stderr when it is not a terminal" || ok
# same seed: the same bytes; another seed: different
"$S" --format json md $small >"$tmp/b.json"
cmp -s "$tmp/a.json" "$tmp/b.json" && ok || bad "md is not deterministic"
"$S" --format json md $small --seed 2 >"$tmp/c.json"
cmp -s "$tmp/a.json" "$tmp/c.json" && bad "md ignores --seed" || ok
# csv: a header and 10 rows
"$S" --format csv md $small --boundary walls >"$tmp/w.csv" || bad "md walls csv"
[ "$(wc -l <"$tmp/w.csv")" -eq 11 ] && ok || bad "md csv has $(wc -l <"$tmp/w.csv") lines"
# hard spheres, periodic, elastic: runs
"$S" --e 1 md $small --boundary periodic --eps 0 --T0 1 >/dev/null && ok || bad "md hard spheres"
# snapshots: the final frame and one per --snapshot-every, N + 2 lines each
"$S" md $small --snapshot "$tmp/s.xyz" --snapshot-every 4 >/dev/null || bad "md snapshot run"
for f in "$tmp/s.xyz" "$tmp/s.xyz.000001" "$tmp/s.xyz.000002"; do
  [ "$(wc -l <"$f" 2>/dev/null)" = 110 ] && head -n 1 "$f" | grep -qx 108 &&
    sed -n 2p "$f" | grep -q 'Lattice="' && ok || bad "snapshot $f"
done
[ -e "$tmp/s.xyz.000003" ] && bad "a third periodic snapshot" || ok
# `sqwell clusters` reads the snapshot back: the same M2 and number of
# clusters as md's last row (same positions, Lees-Edwards shift D != 0)
"$S" --format json md --cells 3 --time 7 --sample 7 --snapshot "$tmp/c.xyz" >"$tmp/m.json"
"$S" --format json clusters --snapshot "$tmp/c.xyz" >"$tmp/k.json" || bad "clusters reads md's snapshot"
last() { grep -o "\"$1\": [^,}]*" "$2" | tail -n 1 | sed 's/.*: //'; }
[ "$(last M2 "$tmp/m.json")" = "$(last M2 "$tmp/k.json")" ] &&
  [ "$(last clusters "$tmp/m.json")" = "$(last n_clusters "$tmp/k.json")" ] && ok ||
  bad "M2/clusters of md ($(last M2 "$tmp/m.json")) and of its snapshot ($(last M2 "$tmp/k.json"))"
grep -q '"shift": 0,' "$tmp/k.json" && bad "snapshot shift is 0" || ok
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
