#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# CLI tests of `sqwell clusters`: values on known snapshots, formats,
# options against the file's keys, and malformed files (exit 2, the line
# named).  Usage: tests/clusters/cli_clusters.sh build/sqwell
. "$(dirname "$0")/../cli_lib.sh"
S=$SQW_BIN # the runner is applied per call below (sq)
# SQW_RUNNER (e.g. valgrind) wraps every call of the tool.  clusters makes
# no model (no tables to spare): a model option such as --method does not
# enter it, and a note says so (it was accepted and silently ignored)
sq() { ${SQW_RUNNER:-} "$S" "$@"; }
json() { sq --format json clusters "$@"; }

# B's image above, at (x_B + shift, y_B + 20), is 0.4 from A; C and D are
# 1.4 apart; E is alone.  The periodic image of B is far from A.
cat >"$tmp/le.xyz" <<'EOF'
5
Lattice="20 0 0 0 20 0 0 0 20" Properties=species:S:1:pos:R:3 time=12.5 shift=7 gammadot=0.01
A 3 9.8 5
A 16 -9.8 5
A 1 1 1
A 2.4 1 1
A -8 -8 -8
EOF
f=$tmp/le.xyz
want='{"n": 5, "Lx": 20, "Ly": 20, "Lz": 20, "boundary": "lees-edwards", "shift": 7, "cutoff": 1.5, "time": 12.5, "gammadot": 0.01, "n_clusters": 3, "largest": 2, "M2": 1.8, "snapshot": "'"$f"'", "sizes": [{"k": 1, "n_k": 1, "c_k": 0.20000000000000001}, {"k": 2, "n_k": 2, "c_k": 0.40000000000000002}]}'
[ "$(json --snapshot "$f")" = "$want" ] && ok || bad "LE snapshot JSON: $(json --snapshot "$f")"
json --snapshot "$f" --boundary periodic | grep -q '"boundary": "periodic", "shift": 0, .*"n_clusters": 4, "largest": 2, "M2": 1.399999' && ok || bad "periodic: B apart from A"
json --snapshot "$f" --shift 0 | grep -q '"shift": 0, .*"n_clusters": 4,' && ok || bad "--shift overrides shift="
# a shift of -0 (fmod keeps the sign) is printed 0, in [0, Lx) as promised
json --snapshot "$f" --shift -0 | grep -q '"shift": 0, ' && ok || bad "--shift -0 printed as -0"
sed 's/shift=7/shift=-0/' "$f" >"$tmp/m0.xyz"
json --snapshot "$tmp/m0.xyz" | grep -q '"shift": 0, ' && ok || bad "shift=-0 printed as -0"
# the shift as used, reduced into [0, Lx): 27, -13 and 20 k + 7 are the
# file's 7 (it was printed as given, 1e+300 for a shift the images read mod Lx)
for sh in 27 -13 2000000000000007; do
  json --snapshot "$f" --shift $sh | grep -q '"shift": 7, .*"n_clusters": 3,' && ok || bad "--shift $sh = 7 mod Lx: $(json --snapshot "$f" --shift $sh)"
done
json --snapshot "$f" --shift -1e-300 | grep -q '"shift": 0, .*"n_clusters": 4,' && ok || bad "--shift -1e-300: 0, not Lx"
json --snapshot "$f" --boundary walls | grep -q '"boundary": "walls", "shift": 0, .*"n_clusters": 4,' && ok || bad "walls"
# the cutoff defaults to lambda: C and D (1.4 apart) split at lambda = 1.3
sq --lambda 1.3 --format json clusters --snapshot "$f" | grep -q '"cutoff": 1.3, .*"n_clusters": 4,' && ok || bad "cutoff = lambda"
json --snapshot "$f" --cutoff 0.3 | grep -q '"n_clusters": 5, "largest": 1, "M2": 1,' && ok || bad "--cutoff 0.3: monomers"
${SQW_RUNNER:-} "$S" clusters --snapshot "$f" | grep -q '^M2  *1.8$' && ok || bad "text output"
# the model's options clusters does not read are said not to enter it,
# naming the option as typed (they were accepted silently); lambda is read
# as the default cutoff only, so said so beside --cutoff; the output is the
# same as without them
sq --format csv clusters --snapshot "$f" >"$tmp/base"
for o in "--e 0.9" "--phi 0.05" "--nu12 derived" "--method plain" "--hardcore exact" "--density enskog"; do
  # shellcheck disable=SC2086
  sq --format csv $o clusters --snapshot "$f" >"$tmp/out" 2>"$tmp/err"; rc=$?
  [ $rc -eq 0 ] && cmp -s "$tmp/out" "$tmp/base" && grep -q -- "^sqwell: note: ${o% *} = ${o#* } does not enter command clusters" "$tmp/err" &&
    ok || bad "clusters $o: exit $rc, $(cat "$tmp/err")"
done
sq --lambda 1.2 clusters --snapshot "$f" --cutoff 1.5 >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc -eq 0 ] && grep -qx -- "sqwell: note: --lambda = 1.2 does not enter command clusters (lambda is the default of --cutoff, and --cutoff = 1.5 is given)" "$tmp/err" &&
  ok || bad "clusters --lambda beside --cutoff: exit $rc, $(cat "$tmp/err")"
# without --cutoff, lambda is the cutoff: B's image is 0.4 from A, C and D
# are 1.4 apart: --lambda 1.2 keeps C and D apart (M2 = (4 + 1 + 1 + 1) / 5)
sq --format csv --lambda 1.2 clusters --snapshot "$f" | awk -F, 'NR == 2 {exit !($7 == 1.2 && $12 == 1.4)}' &&
  ok || bad "clusters --lambda 1.2 is the cutoff: $(sq --format csv --lambda 1.2 clusters --snapshot "$f" | head -n 2)"
[ "$(sq --format csv clusters --snapshot "$f" | head -n 1)" = "n,Lx,Ly,Lz,boundary,shift,cutoff,time,gammadot,n_clusters,largest,M2,snapshot,k,n_k,c_k" ] \
  && [ "$(sq --format csv clusters --snapshot "$f" | wc -l)" -eq 3 ] && ok || bad "CSV header and one row per size"

# velocities, boundary= in the file, no time/gammadot, CRLF line ends
printf '3\r\nLattice="10 0 0 0 10 0 0 0 10" boundary=walls\r\nA 1 4.8 1 0.1 0 0\r\nA 1 -4.8 1 0 0 0\r\nA 5 0 5 1 1 1\r\n\r\n' >"$tmp/walls.xyz"
json --snapshot "$tmp/walls.xyz" | grep -q '"boundary": "walls", .*"time": null, "gammadot": null, "n_clusters": 3,' && ok || bad "boundary=walls from the file"
json --snapshot "$tmp/walls.xyz" --boundary periodic | grep -q '"n_clusters": 2,' && ok || bad "--boundary overrides boundary="
printf '0\nLattice="10 0 0 0 10 0 0 0 10"\n' >"$tmp/empty.xyz"
json --snapshot "$tmp/empty.xyz" | grep -q '"n": 0, .*"n_clusters": 0, "largest": 0, "M2": 0, "snapshot": "[^"]*", "sizes": \[\]' && ok || bad "N = 0"

# a random gas: M1 = sum k n_k / N = 1 and M2 = sum k^2 n_k / N from the rows
awk 'BEGIN { srand(7); n = 3000; L = 40; print n; printf "Lattice=\"%d 0 0 0 %d 0 0 0 %d\" shift=13.7\n", L, L, L;
  for (i = 0; i < n; i++) printf "A %.6f %.6f %.6f\n", L * rand(), L * (rand() - 0.5), L * rand() }' >"$tmp/gas.xyz"
sq --format csv clusters --snapshot "$tmp/gas.xyz" --cutoff 1.5 | awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { n = $c["n"]; m2 = $c["M2"]; k = $c["k"]; nk = $c["n_k"]; s1 += k * nk; s2 += k * k * nk }
  END { d = s2 / n - m2; if (d < 0) d = -d; exit !(s1 == n && d < 1e-12 * m2 && m2 > 1.3) }' && ok || bad "gas: M1 = 1 and M2 from the size rows"

# the power-law fit: 16 monomers, 4 pairs, a chain of 4 on a grid 5 apart
# (counts 16, 4, 0, 1 at k = 1..4: beta = 2 exactly, the empty bin skipped)
awk 'BEGIN { print 28; print "Lattice=\"40 0 0 0 40 0 0 0 40\"";
  for (i = 0; i < 16; i++) printf "A %d %d 0\n", 5 * (i % 8), 5 * int(i / 8);
  for (i = 0; i < 4; i++) printf "A %d 15 0\nA %d 16 0\n", 5 * i, 5 * i;
  for (i = 0; i < 4; i++) printf "A %d 25 0\n", i }' >"$tmp/pl.xyz"
json --snapshot "$tmp/pl.xyz" --kmin 1 --kmax 4 >"$tmp/pl.json"
grep -q '"M2": 1.7142857142857' "$tmp/pl.json" && grep -q '"beta_loglog_bins": 3,' "$tmp/pl.json" &&
  sed 's/.*"beta_loglog": \([^,]*\),.*/\1/' "$tmp/pl.json" | awk '{ d = $1 - 2; exit !(d < 1e-12 && d > -1e-12) }' \
  && ok || bad "log-log beta of counts 16, 4, 0, 1: $(cat "$tmp/pl.json")"
# the ML beta keeps the empty bin: it solves <ln k>_beta = (4 ln 2 + ln 4)/21
# over k = 1..4 (bisection here, independent of the library's solver)
grep -q '"beta_bins": 4,' "$tmp/pl.json" &&
  sed 's/.*"beta": \([^,]*\),.*/\1/' "$tmp/pl.json" | awk '
  function m(b,  k, s, w) { s = 0; w = 0; for (k = 1; k <= 4; k++) { s += k^-b * log(k); w += k^-b }; return s / w }
  { t = 6 * log(2) / 21; lo = 0; hi = 10; for (i = 0; i < 200; i++) { c = (lo + hi) / 2; if (m(c) > t) lo = c; else hi = c }
    d = $1 - c; exit !(d < 1e-9 && d > -1e-9 && c > 2.3) }' \
  && ok || bad "ML beta of counts 16, 4, 0, 1: $(cat "$tmp/pl.json")"
sq clusters --snapshot "$tmp/pl.xyz" --kmin 1 >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "kmax" "$tmp/err" && ok || bad "--kmin alone"
sq clusters --snapshot "$tmp/pl.xyz" --kmin 1 --kmax 29 >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "kmax" "$tmp/err" && ok || bad "--kmax > N"
sq clusters --snapshot "$tmp/pl.xyz" --kmin 2 --kmax 3 >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^sqwell: --kmin = 2, --kmax = 3: need kmax >= kmin + 2" "$tmp/err" && ! grep -q "len" "$tmp/err" && ok || bad "too few sizes: $(cat "$tmp/err")"
# a range the ML fit takes but the log-log one cannot (two non-empty bins of
# three): beta, and beta_loglog null with the reason on stderr
json --snapshot "$tmp/pl.xyz" --kmin 2 --kmax 4 >"$tmp/pl2.json" 2>"$tmp/err" &&
  grep -q '"beta_loglog": null' "$tmp/pl2.json" && grep -q '"beta": [0-9]' "$tmp/pl2.json" &&
  grep -q 'warning: beta_loglog' "$tmp/err" && ok || bad "ML without log-log: $(cat "$tmp/pl2.json" "$tmp/err")"

# malformed files: exit 2, FILE:LINE on stderr, nothing on stdout
expect_bad() { # LINE WHAT CONTENT
  printf '%b' "$3" >"$tmp/bad.xyz"
  sq clusters --snapshot "$tmp/bad.xyz" >"$tmp/out" 2>"$tmp/err"; rc=$?
  if [ "$rc" -ne 2 ]; then bad "$2: exit $rc, want 2"; return; fi
  if [ -s "$tmp/out" ]; then bad "$2: wrote to stdout"; return; fi
  grep -q "bad.xyz:$1: " "$tmp/err" && ok || bad "$2: stderr does not name line $1: $(cat "$tmp/err")"
}
L='Lattice="10 0 0 0 10 0 0 0 10"'
expect_bad 1 "empty file" ''
expect_bad 1 "N not a number" "two\n$L\n"
expect_bad 1 "negative N" "-1\n$L\n"
expect_bad 1 "N with more" "1 2\n$L\nA 1 1 1\n"
expect_bad 1 "N beyond the file" "100000000\n$L\nA 1 1 1\n"
expect_bad 2 "no comment line" "0\n"
expect_bad 2 "no Lattice" "1\ntime=3\nA 1 1 1\n"
expect_bad 2 "tilted Lattice" "1\nLattice=\"10 0 0 2 10 0 0 0 10\"\nA 1 1 1\n"
expect_bad 2 "short Lattice" "1\nLattice=\"10 0 0 0 10 0 0 0\"\nA 1 1 1\n"
expect_bad 2 "negative side" "1\nLattice=\"10 0 0 0 -10 0 0 0 10\"\nA 1 1 1\n"
expect_bad 2 "unterminated quote" "1\nLattice=\"10 0 0 0 10 0 0 0 10\nA 1 1 1\n"
expect_bad 2 "not key=value" "1\n$L junk\nA 1 1 1\n"
expect_bad 2 "shift not a number" "1\n$L shift=abc\nA 1 1 1\n"
expect_bad 2 "infinite shift" "1\n$L shift=inf\nA 1 1 1\n"
expect_bad 2 "hexadecimal time" "1\n$L time=0x10\nA 1 1 1\n"
expect_bad 2 "duplicate key" "1\n$L time=1 time=2\nA 1 1 1\n"
expect_bad 2 "other Properties" "1\n$L Properties=species:S:1:pos:R:2\nA 1 1 1\n"
expect_bad 3 "columns against Properties" "1\n$L Properties=species:S:1:pos:R:3:vel:R:3\nA 1 1 1\n"
expect_bad 3 "too few columns" "1\n$L\nA 1 1\n"
expect_bad 4 "too many columns" "2\n$L\nA 1 1 1\nA 1 1 1 2 2 2 2\n"
expect_bad 4 "4 then 7 columns" "2\n$L\nA 1 1 1\nA 1 1 1 2 2 2\n"
expect_bad 4 "coordinate not a number" "2\n$L\nA 1 1 1\nA 1 y 1\n"
expect_bad 3 "NaN coordinate" "1\n$L\nA 1 nan 1\n"
expect_bad 3 "velocity not a number" "1\n$L\nA 1 1 1 0 0 v\n"
expect_bad 5 "fewer lines than N" "3\n$L\nA 1 1 1\nA 2 2 2\n"
expect_bad 5 "a second frame" "2\n$L\nA 1 1 1\nA 2 2 2\n2\n"
expect_bad 1 "NUL byte" "1\n$L\nA 1 1 1\n\0000x\n"
expect_bad 2 "unknown boundary=" "1\n$L boundary=slab\nA 1 1 1\n"
expect_bad 2 "a side beyond 1e100" "1\nLattice=\"1e101 0 0 0 10 0 0 0 10\"\nA 1 1 1\n"
expect_bad 3 "a subnormal coordinate" "1\n$L\nA 1 1e-320 1\n"
expect_bad 3 "y beyond 2^50 Ly" "1\n$L\nA 1 1e17 1\n"
grep -q "box->\|pos\[" "$tmp/err" && bad "y beyond 2^50 Ly: internal names: $(cat "$tmp/err")" || ok
# words of the file and its name are quoted bounded (40 bytes, then ...)
# and escaped: no control byte (ESC) reaches the terminal
esc=$(printf '\033')
awk 'BEGIN { printf "1\nLattice=\"10 0 0 0 10 0 0 0 10\"\nA 1 "; for (i = 0; i < 1000000; i++) printf "1"; print "x 1" }' >"$tmp/long.xyz"
sq clusters --snapshot "$tmp/long.xyz" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && [ "$(wc -c <"$tmp/err")" -lt 400 ] && grep -q "long.xyz:3: y: '1111.*\.\.\.'" "$tmp/err" && ok || bad "a 1 MB number: $(head -c 300 "$tmp/err")"
printf '1\nLattice="10 0 0 0 10 0 0 0 10"\nA 1 \033[2J\033]0;x\007 1\n' >"$tmp/esc.xyz"
sq clusters --snapshot "$tmp/esc.xyz" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && ! grep -q "$esc" "$tmp/err" && grep -q 'esc.xyz:3: .*\\x1b\[2J' "$tmp/err" && ok || bad "escape sequences in a file reach stderr"
mkdir -p "$tmp/d$esc[31m"; cp "$tmp/esc.xyz" "$tmp/d$esc[31m/s.xyz"
sq clusters --snapshot "$tmp/d$esc[31m/s.xyz" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && ! grep -q "$esc" "$tmp/err" && ok || bad "an escape sequence in the file name reaches stderr"
sq clusters --snapshot "$f" --cutoff 1e-320 >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q -- "--cutoff = 1e-320 is not representable as a double: its magnitude is below the smallest normal one, 2.2250738585072014e-308 (it would be read as 0 or lose its digits); need 2.2250738585072014e-308 <= cutoff <= 1.7976931348623157e+308" "$tmp/err" && ok || bad "--cutoff 1e-320: $(cat "$tmp/err")"
sq --lambda 30 clusters --snapshot "$f" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "lambda = 30" "$tmp/err" && ok || bad "cutoff = lambda beyond half the box: $(cat "$tmp/err")"
# coincident particles are one cluster, whatever the cutoff (strictly
# closer than it), in linear time
awk 'BEGIN { n = 40000; print n; print "Lattice=\"20 0 0 0 20 0 0 0 20\""; for (i = 0; i < n; i++) print "A 1 1 1" }' >"$tmp/co.xyz"
json --snapshot "$tmp/co.xyz" --cutoff 1e-300 | grep -q '"n_clusters": 1, "largest": 40000, "M2": 40000,' && ok || bad "coincident, cutoff 1e-300"
# bad options: exit 2 naming them
sq clusters --snapshot "$f" --boundary slab >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "slab" "$tmp/err" && ok || bad "--boundary slab"
sq clusters --snapshot "$f" --cutoff 10 >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "cutoff" "$tmp/err" && ok || bad "--cutoff 10 >= L/2"
sq clusters --snapshot "$f" --cutoff -1 >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "cutoff" "$tmp/err" && ok || bad "--cutoff -1"
sq clusters --snapshot "$f" --shift x >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "shift" "$tmp/err" && ok || bad "--shift x"
sq clusters --snapshot "$tmp/none.xyz" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "none.xyz" "$tmp/err" && ok || bad "missing file"
sq clusters --snapshot /dev/null >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "regular file" "$tmp/err" && ok || bad "a device is refused"
sq clusters >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "snapshot" "$tmp/err" && ok || bad "no --snapshot"

# a FIFO snapshot is refused at once, as not a regular file (the open waited)
mkfifo "$tmp/ff.xyz"
timeout 60 "$S" clusters --snapshot "$tmp/ff.xyz" >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" -eq 2 ] && grep -q "regular file" "$tmp/err" && ok || bad "a FIFO snapshot: exit $rc $(cat "$tmp/err")"

summary
