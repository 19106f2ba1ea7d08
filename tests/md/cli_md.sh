#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# CLI tests of `sqwell md`: exit codes and the parameter named for bad
# input, the summary's keys, determinism, snapshots.  Small and short runs
# (N = 108): the physics is tested in the C suites.  Usage: tests/md/cli_md.sh CLI
. "$(dirname "$0")/../cli_lib.sh"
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
# --ck: c_k at every sample time; sum k c_k = 1 at each, and sum k^2 c_k
# is the series' M2 at the same time
"$S" --format csv md $small --ck "$tmp/ck.csv" >"$tmp/ck_series.csv" || bad "md --ck"
awk -F, 'NR > 1 { m1[$1] += $2 * $4 } END { n = 0; for (t in m1) { n++; d = m1[t] - 1; if (d < 0) d = -d; if (d > 1e-12) exit 1 } exit !(n == 10) }' \
  "$tmp/ck.csv" && ok || bad "--ck: M1 != 1 or not 10 sample times"
# (the CSV repeats the summary's scalars on every row: the series' M2,
# whose name the summary's mean has too, is the column series.M2)
col() { head -n 1 "$tmp/ck_series.csv" | tr , '\n' | grep -n "^$1\$" | cut -d: -f1; }
awk -F, -v tc="$(col t)" -v mc="$(col series.M2)" 'FNR == 1 { next } NR == FNR { m2[$1 + 0] += $2 * $2 * $4; next }
  { d = m2[$tc + 0] - $mc; if (d < 0) d = -d; if (!(d <= 1e-12 * $mc)) bad = 1; n++ } END { exit bad || n != 10 }' \
  "$tmp/ck.csv" "$tmp/ck_series.csv" && ok || bad "--ck: sum k^2 c_k differs from the series' M2"
"$S" md $small --ck /dev/full >/dev/null 2>"$tmp/err"; [ $? -eq 3 ] && grep -q -- "--ck" "$tmp/err" && ok ||
  bad "--ck /dev/full: exit 3 naming --ck"

summary
