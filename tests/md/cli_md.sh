#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# CLI tests of `sqwell md`: exit codes and the parameter named for bad
# input (every value checked before anything runs), the summary's keys and
# verdicts, provenance (a run repeated from its own JSON), seed ensembles,
# files written whole or not at all, the c_k file against the series and
# against `sqwell clusters`.  Small and short runs (N = 108): the physics
# is tested in the C suites.  Usage: tests/md/cli_md.sh CLI
. "$(dirname "$0")/../cli_lib.sh"
small="--cells 3 --time 10 --sample 1"
PY=${PYTHON:-python3}
# until the run in folder $1 has begun (its --snapshot's temporary exists:
# the signal handlers are in place), at most 120 s (valgrind starts slowly)
wait_started() {
  i=0; while ! ls -A "$1" | grep -q '\.tmp$' && [ $i -lt 1200 ]; do sleep 0.1; i=$((i + 1)); done
}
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
expect_fail 2 seeds md $small --seeds 0
expect_fail 2 jobs md $small --seeds 2 --jobs 0
expect_fail 2 seeds md $small --seeds 2 --snapshot "$tmp/e.xyz"

# memory and time bounded for every accepted input: the sample count is
# checked before anything is allocated or simulated (these overflowed the
# heap, crashed, or ran 0 samples and exited 0)
expect_fail 2 "time = 2305843009213693952" md --time 2305843009213693952 --sample 1 --discard 0
expect_fail 2 "time = 288230376151711744" md --time 288230376151711744
expect_fail 2 "time = 1e20" md --time 1e20 --sample 1 --snapshot "$tmp/big.xyz"
[ -e "$tmp/big.xyz" ] && bad "--time 1e20 left a snapshot" || ok
# the cost: --time 1e300 --sample 1e299 (10 samples) ran into the event
# budget of each sample (a hang); refused by its estimate, naming --time
expect_fail 2 "time = 1e300 is too long a run: about" md --time 1e300 --sample 1e299
expect_fail 2 "time = 1e14 is too long a run" md --cells 3 --time 1e14 --sample 1e10
# a long run is warned of before it starts (the run itself stops at the
# missing folder): the estimate against the formula of docs/md.md with the
# Bagnold T from `sqwell bagnold`, and the formula against the events a
# short run counts (within a factor 2)
"$S" md --cells 10 --gammadot 10 --time 1e4 --sample 10 --snapshot "$tmp/no/such/x.xyz" >/dev/null 2>"$tmp/err"
rc=$?
"$S" --format json bagnold --gammadot 10 >"$tmp/b10.json"
"$S" --format csv md --cells 4 --time 40 --sample 1 >"$tmp/ev.csv" 2>/dev/null
"$PY" - "$tmp/err" "$tmp/b10.json" "$tmp/ev.csv" "$rc" <<'EOF2' && ok || bad "the cost estimate: exit $rc $(cat "$tmp/err")"
import csv, json, math, re, sys
def est(N, phi, lam, T, time):
    n = 6 * phi / math.pi
    chi = (1 - phi / 2) / (1 - phi) ** 3  # Carnahan-Starling
    return (N / 2 * 4 * n * chi * math.sqrt(math.pi * T) * (1 + 2 * lam * lam) + N * 3 * math.sqrt(2 * T / math.pi) / lam) * time
err = open(sys.argv[1]).read()
m = re.search(r"warning: --time = 1e4: about ([0-9.e+]+) events", err)
T = json.load(open(sys.argv[2]))["T"]
want = est(4000, 0.01, 1.5, T, 1e4)
assert sys.argv[4] == "2" and m and abs(float(m.group(1)) / want - 1) < 0.01, (m, want)
rows = [r for r in csv.DictReader(open(sys.argv[3])) if r.get("t") and r.get("events")]
rows = [r for r in rows if float(r["t"]) > 10]
ev = sum(float(r["events"]) for r in rows) / len(rows)
Tm = sum(float(r["T"]) for r in rows) / len(rows)
ratio = est(256, 0.01, 1.5, Tm, 1) / ev
assert 0.5 < ratio < 2, ratio
EOF2
# dense: the collision rate grows with chi (3.4x at phi = 0.49); the
# estimate of hard spheres at rest against the events a run counts
"$S" --e 1 --phi 0.49 --format csv md --boundary periodic --eps 0 --T0 1 --gammadot 0 --cells 4 \
  --time 4 --sample 0.5 >"$tmp/dense.csv" 2>/dev/null
"$S" --e 1 --phi 0.49 md --boundary periodic --eps 0 --T0 1 --gammadot 0 --cells 4 --time 1e7 \
  --sample 1e6 --snapshot "$tmp/no/such/x.xyz" >/dev/null 2>"$tmp/dense.err"
"$PY" - "$tmp/dense.csv" "$tmp/dense.err" <<'EOF2' && ok || bad "the dense estimate: $(cat "$tmp/dense.err")"
import csv, math, re, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r.get("t") and r.get("events")]
rows = [r for r in rows if float(r["t"]) > 1]
ev = sum(float(r["events"]) for r in rows) / (0.5 * len(rows))  # samples of 0.5 t0
phi, N = 0.49, 256
n, chi = 6 * phi / math.pi, (1 - phi / 2) / (1 - phi) ** 3
want = N / 2 * 4 * n * chi * math.sqrt(math.pi) + N * 3 * math.sqrt(2 / math.pi)
assert 0.5 < want / ev < 2, (want, ev)
# a sample of 1e6 t0 is about 5e9 events: refused by the per-sample cap
m = re.search(r"--sample = 1e6 is too long a sample: about ([0-9.e+]+) events", open(sys.argv[2]).read())
assert m and abs(float(m.group(1)) / (want * 1e6) - 1) < 0.01, m
EOF2
# too short for a steady mean: an error naming what was typed and what is
# a default (never NaN means with exit 0)
expect_fail 2 "time = 3 with --sample = 1 (the default)" md --cells 3 --time 3
expect_fail 2 "sample = 1 (the default) is out of range" md --cells 3 --time 0.5
# a detected discard at its cap (half the run: a start still relaxing) is
# warned about; an equilibrium start is not
"$S" --format json md --cells 3 --time 20 --sample 1 --gammadot 0.5 --T0 5000 >"$tmp/cap.json" 2>"$tmp/cap.err"
grep -q '"discard_used": 10,' "$tmp/cap.json" && grep -q "detected discard is half the run" "$tmp/cap.err" && ok ||
  bad "a capped discard without its warning: $(grep -o '"discard_used": [^,]*' "$tmp/cap.json") $(cat "$tmp/cap.err")"
"$S" --e 1 --format json md --cells 3 --time 20 --sample 1 --gammadot 0 --boundary periodic --eps 0 --T0 1 \
  >"$tmp/cap.json" 2>"$tmp/cap.err"
! grep -q "half the run" "$tmp/cap.err" && ok || bad "a discard below the cap warned about"
# a frame of --snapshot-every that is the file stdout goes to: refused
# before the run (the frame was renamed over the document)
"$S" md $small --snapshot "$tmp/G" --snapshot-every 1 >"$tmp/G.000002" 2>"$tmp/err"; rc=$?
[ "$rc" -eq 2 ] && grep -q "one of its frames (--snapshot-every) is the file the output document goes to" "$tmp/err" &&
  [ ! -e "$tmp/G" ] && ok || bad "a frame as stdout: exit $rc: $(cat "$tmp/err")"
# one sample too long to stop in (a signal waits for its end): refused
expect_fail 2 "--sample = 1e4 is too long a sample" md --cells 20 --time 4e4 --sample 1e4
# a run in which nothing happened is no converged steady mean
"$S" --format json md --cells 2 --phi 0.001 --time 4e-300 --sample 1e-300 >"$tmp/still.json" 2>"$tmp/err"
grep -q "no event in the run" "$tmp/err" && ! grep -q '"converged": true' "$tmp/still.json" &&
  grep -q '"T_err": null' "$tmp/still.json" && ok || bad "a run without events: $(head -c 300 "$tmp/err")"
# a --discard that leaves too little is named as a cause
expect_fail 2 "and --discard = 8.5: too short" md --cells 2 --time 10 --discard 8.5
# a file name's control bytes reach no terminal: text writes \xNN (CSV
# and JSON keep the name exact: tests/cli.sh round-trips it)
for f in text; do
  "$S" --format $f md $small --snapshot "$tmp/s$(printf '\033')[31m.xyz" >"$tmp/esc.out" 2>/dev/null
  ! grep -q "$(printf '\033')" "$tmp/esc.out" && grep -q 's\\x1b\[31m\.xyz' "$tmp/esc.out" && ok ||
    bad "md --format $f echoed a raw escape from --snapshot's name"
done
"$S" md --cells 3 --time 1 --sample 0.5 >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q -- "--sample = 0.5 with\|--sample = 0.5\b" "$tmp/err" && ! grep -q "(the default)" "$tmp/err" && ok ||
  bad "md --time 1 --sample 0.5: $(cat "$tmp/err")"
# empty file names are refused before anything runs, naming the option
# (--ck '' simulated and exited 0, --checkpoint '' simulated first)
for o in ck snapshot checkpoint restart; do
  expect_fail 2 "--$o: an empty file name" md $small --$o ''
done
# a name near NAME_MAX (250 bytes) works for every output and a restart:
# the temporary names are short (FILE.tmp-PID and FILE.tmp did not exist)
n250=$(printf '%0250d' 0)
S0=$(cd "$(dirname "$S")" && pwd)/$(basename "$S")
mkdir -p "$tmp/long" && (cd "$tmp/long" && "$S0" md --cells 2 --time 6 --ck "$n250.c" --snapshot "$n250.x" \
  --checkpoint "$n250.k" --checkpoint-every 2 >/dev/null 2>"$tmp/err" &&
  "$S0" md --cells 2 --time 8 --restart "$n250.k" --checkpoint "$n250.k" >/dev/null 2>>"$tmp/err") &&
  [ -s "$tmp/long/$n250.c" ] && [ -s "$tmp/long/$n250.x" ] && [ -s "$tmp/long/$n250.k" ] &&
  ! ls -A "$tmp/long" | grep -q '\.tmp' && ok || bad "250-byte names: $(head -c 300 "$tmp/err")"
# frames of a 252-byte --snapshot (FILE.000001: 259 bytes) cannot exist:
# refused before anything runs (it failed at the first frame, mid-run)
expect_fail 2 "its frames (--snapshot-every) would be named FILE.000001, 259 bytes" md $small --snapshot "$tmp/long/$n250.f" --snapshot-every 2
# the same file for two outputs
expect_fail 2 "same file" md $small --ck "$tmp/same" --snapshot "$tmp/same"
# text output: every value under its column, "-" where a row has none (the
# theory table's bagnold row, which has no piece, was shifted one left)
"$S" md $small >"$tmp/t.txt" 2>/dev/null
"$S" --format json bagnold --gammadot 0.1 >"$tmp/b.json"
bT=$(grep -o '"T": [^,}]*' "$tmp/b.json" | head -n 1 | sed 's/^[^:]*: //')
awk -v bT="$bT" '/^theory:/ { on = 1; next } on && !head { for (i = 1; i <= NF; i++) col[$i] = i; n = NF; head = 1; next }
  on && $1 == "bagnold" { found = 1; x = $(col["T_theory"]); if (NF != n || $(col["piece"]) != "-" || (x - bT)^2 > (1e-9 * bT)^2) bad = 1 }
  END { exit !(found && !bad) }' "$tmp/t.txt" && ok || bad "the theory table's bagnold row: $(grep -A 4 '^theory:' "$tmp/t.txt")"
# --time not a multiple of --sample: the last, shorter window is in the
# series but not in the means (it was weighed like a whole one)
"$S" --format json md --cells 3 --time 10.5 --sample 1 --discard 2 >"$tmp/w.json" 2>/dev/null
"$PY" - "$tmp/w.json" <<'EOF2' && ok || bad "the short last window in the means"
import json, sys
d = json.load(open(sys.argv[1]))
T = [r["T"] for r in d["series"]]
assert len(T) == 11 and d["steady_samples"] == 8, (len(T), d["steady_samples"])
want = sum(T[2:10]) / 8
assert abs(d["T"] - want) <= 1e-12 * abs(want), (d["T"], want)
EOF2
expect_fail 2 "3 whole samples" md --cells 3 --time 3.5 --sample 1
# a refusal names what the user typed, as typed: phi makes the default
# gammadot too fast (it blamed gammadot alone), e = 1 rules out the default
# T0 (it said "T0 = nan")
expect_fail 2 "with --phi = 1e-9" --phi 1e-9 md $small
expect_fail 2 "^sqwell: --e = 1.0000000000000001: the default T0" --e 1.0000000000000001 md $small
grep -q nan "$tmp/err" && bad "e = 1: a nan in the message: $(cat "$tmp/err")" || ok
# ... or under two names: "./x" and "x", a symbolic or a hard link, a frame
# of --snapshot-every (these ran, and left one mixed file or none)
mkdir "$tmp/al"
expect_fail 2 "same file" md $small --ck "$tmp/al/x" --snapshot "$tmp/al/./x"
expect_fail 2 "same file" md $small --ck "$tmp/al/x" --snapshot "$tmp/al/../al/x"
touch "$tmp/al/t"; ln -s t "$tmp/al/sym"; ln "$tmp/al/t" "$tmp/al/hard"
expect_fail 2 "same file" md $small --ck "$tmp/al/sym" --snapshot "$tmp/al/t"
expect_fail 2 "same file" md $small --ck "$tmp/al/hard" --snapshot "$tmp/al/t"
expect_fail 2 "its frames" md $small --ck "$tmp/al/f.000002" --snapshot "$tmp/al/./f" --snapshot-every 2
# the checkpoint and the file restarted from are outputs too (the rename at
# the end would replace a checkpoint with c_k rows)
expect_fail 2 "^sqwell: --checkpoint and --ck name the same file" md $small --ck "$tmp/al/./c" --checkpoint "$tmp/al/c"
expect_fail 2 "^sqwell: --restart and --snapshot name the same file" md $small --snapshot "$tmp/al/hard" --restart "$tmp/al/t"
expect_fail 2 "^sqwell: --checkpoint and --snapshot name the same file" md $small --snapshot "$tmp/al/g" --snapshot-every 1 --checkpoint "$tmp/al/g.000001"
[ "$(ls "$tmp/al" | tr '\n' ' ')" = "hard sym t " ] && [ ! -s "$tmp/al/t" ] && ok || bad "refused aliases left files: $(ls "$tmp/al")"
# an output that is the file the document goes to: renamed over it, the
# document was lost (exit 0); written in place into a pipe, mixed into it
"$S" md $small --snapshot "$tmp/al/doc.txt" >"$tmp/al/doc.txt" 2>"$tmp/err"; rc=$?
[ "$rc" -eq 2 ] && grep -q "standard\|stdout" "$tmp/err" && ok || bad "--snapshot = stdout's file: exit $rc"
"$S" md $small --ck /dev/stdout 2>"$tmp/err" | cat >/dev/null
grep -q "ck '/dev/stdout' is the file the output document goes to" "$tmp/err" && ok || bad "--ck /dev/stdout into a pipe: $(cat "$tmp/err")"
"$S" md $small --snapshot /dev/null >/dev/null 2>&1 && ok || bad "--snapshot /dev/null is no clash"
# a bad path is refused before simulating: a long run would not end soon
start=$(date +%s)
expect_fail 2 snapshot md --cells 3 --time 100000 --snapshot /nonexistent/x.xyz
[ $(($(date +%s) - start)) -lt 20 ] && ok || bad "--snapshot /nonexistent took $(($(date +%s) - start)) s"

# the summary (JSON): every input and the version, the headline means,
# one row per field with err, tau and the plateau verdict; no NaN anywhere
"$S" --format json md $small >"$tmp/a.json" 2>"$tmp/err" || bad "md json run: $(cat "$tmp/err")"
"$PY" - "$tmp/a.json" <<'EOF' && ok || bad "md json: keys, verdicts"
import json, sys
text = open(sys.argv[1]).read()
assert "nan" not in text.lower(), "a NaN in the output"
def nodup(pairs):
    keys = [k for k, _ in pairs]
    assert len(keys) == len(set(keys)), "a key twice: %r" % keys
    return dict(pairs)
j = json.loads(text, object_pairs_hook=nodup)
for k in ("version e lambda phi eps gammadot cells boundary wall T0 seed seeds time sample discard "
          "discard_used discard_detected N L steady_samples T T_err eta eta_err dT dT_err Pk_ratio "
          "M2 M2_err snapshot ck series summary theory").split():
    assert k in j, "no key " + k
assert j["version"] and j["e"] == 0.99 and j["cells"] == 3 and j["time"] == 10 and j["discard"] is None
assert len(j["series"]) == 10, len(j["series"])
rows = {r["field"]: r for r in j["summary"]}
for f in ("T", "eta", "eta_k", "eta_c", "p", "p_k", "p_c", "dT", "Pk_ratio", "M2", "inside"):
    r = rows[f]
    assert isinstance(r["converged"], bool), f
    # an error is quoted only with a plateau; otherwise a lower bound
    assert ("err" in r) == r["converged"] and ("err_lower_bound" in r) != r["converged"], r
# the parts add up (to round-off: each row is a mean of sums)
assert abs(rows["eta"]["value"] - rows["eta_k"]["value"] - rows["eta_c"]["value"]) < 1e-12 * rows["eta"]["value"]
assert abs(rows["p"]["value"] - rows["p_k"]["value"] - rows["p_c"]["value"]) < 1e-12 * rows["p"]["value"]
# the headline scalar error is null unless converged
assert (j["T_err"] is None) == (not rows["T"]["converged"])
# without a plateau: the model's estimate and its effective samples, the
# same number in the headline, never below the lower bound's level
# wherever the model sees at least a few effective samples
for f in ("T", "eta", "dT", "Pk_ratio", "M2"):
    r = rows[f]
    assert j[f + "_err_estimate"] is not None and j[f + "_err_estimate"] > 0, f
    if not r["converged"]:
        assert r["err_estimate"] == j[f + "_err_estimate"] and r["n_eff_model"] > 0, r
assert rows["T"]["n_eff_model"] <= j["steady_samples"], rows["T"]
# the theory beside: sigmas only where the error is converged
for t in j["theory"]:
    assert "T_theory" in t and "eta_theory" in t
    assert ("T_sigmas" in t) == rows["T"]["converged"]
EOF
# 10 t0 is far too short for T's plateau: a warning naming the run length
grep -q "warning: T: no plateau of its error.*model estimate +- .* effective samples); run >= .* t0 or use --seeds 8" "$tmp/err" && ok ||
  bad "md --time 10: no warning: $(cat "$tmp/err")"
grep -q "sqwell md: t = " "$tmp/err" && bad "md printed progress when stderr is not a terminal" || ok
# same seed: the same bytes; another seed: different
"$S" --format json md $small >"$tmp/b.json" 2>/dev/null
cmp -s "$tmp/a.json" "$tmp/b.json" && ok || bad "md is not deterministic"
"$S" --format json md $small --seed 2 >"$tmp/c.json" 2>/dev/null
cmp -s "$tmp/a.json" "$tmp/c.json" && bad "md ignores --seed" || ok

# provenance: the run repeated from its own JSON (every input read back
# from the output, nothing from this script) gives the same bytes
"$S" --e 0.95 --lambda 1.7 --phi 0.02 --nu12 derived --hardcore exact --method plain --format json \
  md --cells 3 --time 12 --sample 2 --seed 5 --gammadot 0.3 --discard 2 >"$tmp/p.json" 2>/dev/null ||
  bad "md provenance run"
args=$("$PY" - "$tmp/p.json" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
g = lambda k: repr(j[k]) if isinstance(j[k], float) else str(j[k])
a = ["--e", g("e"), "--lambda", g("lambda"), "--phi", g("phi"), "--nu12", j["nu12"],
     "--method", j["method"], "--hardcore", j["hardcore"], "--density", j["density"], "--format", "json", "md",
     "--gammadot", g("gammadot"), "--cells", g("cells"), "--boundary", j["boundary"], "--wall", j["wall"],
     "--T0", g("T0"), "--time", g("time"), "--sample", g("sample"), "--seed", g("seed"),
     "--seeds", g("seeds"), "--eps", g("eps")]
if j["discard"] is not None:
    a += ["--discard", g("discard")]
print(" ".join(a))
EOF
)
# shellcheck disable=SC2086
"$S" $args >"$tmp/p2.json" 2>/dev/null
cmp -s "$tmp/p.json" "$tmp/p2.json" && ok || bad "md run repeated from its JSON differs (sqwell $args)"
grep -q '"nu12": "derived", "method": "plain", "hardcore": "exact", "density": "dilute"' "$tmp/p.json" && ok ||
  bad "the model's conventions are not in md's output"
# Enskog's model: its one steady state beside the run, with its kinetic part
"$S" --density enskog --format json md --cells 2 --time 12 --sample 2 >"$tmp/en.json" 2>/dev/null &&
  "$PY" - "$tmp/en.json" <<'EOF' && ok || bad "md --density enskog: no Enskog state beside the run"
import json, sys
j = json.load(open(sys.argv[1]))
st = [t for t in j["theory"] if t["state"] == "enskog"]
assert j["density"] == "enskog" and len(st) == 1, j["theory"]
t = st[0]
assert 0 < t["eta_k_theory"] < t["eta_theory"] and t["T_theory"] > 0, t
eta_k = next(r for r in j["summary"] if r["field"] == "eta_k")["value"]
assert abs(t["eta_k_dev"] - (eta_k / t["eta_k_theory"] - 1)) < 1e-12
EOF
grep -q '"discard": 2,' "$tmp/p.json" && grep -q '"discard_detected": false' "$tmp/p.json" && ok ||
  bad "an explicit --discard is reported as given"

# gammadot 0: no viscosity exists; it is null/absent, never NaN with a 0 error
"$S" --format json md $small --boundary periodic --T0 1 >"$tmp/z.json" 2>/dev/null || bad "periodic run"
"$PY" - "$tmp/z.json" <<'EOF' && ok || bad "periodic at rest: eta must be null"
import json, sys
text = open(sys.argv[1]).read()
assert "nan" not in text.lower()
j = json.loads(text)
assert j["eta"] is None and j["eta_err"] is None and j["gammadot"] == 0
assert not any(r["field"].startswith("eta") for r in j["summary"])
assert "theory" not in j and all("eta" not in r for r in j["series"])
EOF
"$S" md $small --boundary periodic --T0 1 2>/dev/null | grep -i "eta.*nan" && bad "text output prints eta nan" || ok

# ensembles: per-seed rows, the mean of the seeds, bitwise the same for any --jobs
"$S" --format json md $small --seeds 3 --jobs 2 >"$tmp/e2.json" 2>/dev/null || bad "ensemble run"
"$S" --format json md $small --seeds 3 --jobs 1 >"$tmp/e1.json" 2>/dev/null
cmp -s "$tmp/e1.json" "$tmp/e2.json" && ok || bad "the ensemble depends on --jobs"
"$S" --format json md $small --seed 2 >"$tmp/s2.json" 2>/dev/null
"$PY" - "$tmp/e2.json" "$tmp/s2.json" <<'EOF' && ok || bad "ensemble: seeds, mean, Student-t"
import json, sys, statistics
def nodup(pairs):
    keys = [k for k, _ in pairs]
    assert len(keys) == len(set(keys)), "a key twice: %r" % keys
    return dict(pairs)
j = json.load(open(sys.argv[1]), object_pairs_hook=nodup)
one = json.load(open(sys.argv[2]), object_pairs_hook=nodup)
s = j["seed_runs"]
assert [r["seed"] for r in s] == [1, 2, 3] and j["seeds"] == 3 and "series" not in j
assert s[1]["T"] == one["T"], "seed 2 of the ensemble is the run with --seed 2"
T = [r["T"] for r in s]
assert abs(j["T"] - sum(T) / 3) < 1e-12 * j["T"]
row = [r for r in j["summary"] if r["field"] == "T"][0]
# Student-t at 2 dof, one sigma: t = 1.3213 (tables)
assert abs(row["err"] / (statistics.stdev(T) / 3 ** 0.5) - 1.32128) < 1e-4, row
assert "chi2_dof" in row and abs(row["chi2_dof_99"] - 9.21034 / 2) < 1e-4
EOF

# csv and text render
"$S" --format csv md $small --boundary walls >"$tmp/w.csv" 2>/dev/null || bad "md walls csv"
head -n 1 "$tmp/w.csv" | grep -q "gammadot_bulk" && ok || bad "walls csv has no gammadot_bulk"
"$S" --e 1 md $small --boundary periodic --eps 0 --T0 1 >/dev/null 2>&1 && ok || bad "md hard spheres"

# snapshots: the final frame and one per --snapshot-every, N + 2 lines each
"$S" md $small --snapshot "$tmp/s.xyz" --snapshot-every 4 >/dev/null 2>&1 || bad "md snapshot run"
for f in "$tmp/s.xyz" "$tmp/s.xyz.000001" "$tmp/s.xyz.000002"; do
  [ "$(wc -l <"$f" 2>/dev/null)" = 110 ] && head -n 1 "$f" | grep -qx 108 &&
    sed -n 2p "$f" | grep -q 'Lattice="' && ok || bad "snapshot $f"
done
[ -e "$tmp/s.xyz.000003" ] && bad "a third periodic snapshot" || ok
ls -A "$tmp" | grep -q '\.tmp' && bad "a temporary file left: $(ls -A "$tmp")" || ok
# a device is written in place, not replaced by a rename
"$S" md $small --snapshot /dev/null >/dev/null 2>&1 && [ -c /dev/null ] && ok || bad "--snapshot /dev/null"

# interrupted or failed: no file that looks complete.  SIGTERM and SIGHUP
# mid-run (a checkpoint written on the way): exit 128 + N, the message, no
# --snapshot, --ck or document, no temporary of any of them (SIGHUP killed
# the run by its default action and left FILE.tmp-PID); the checkpoint
# written on the way stays, whole (a restart reads it)
for sig in TERM:143 HUP:129; do
  name=${sig%%:*} want=${sig##*:} d="$tmp/sig$name"
  mkdir -p "$d"
  "$S" md --cells 3 --time 100000 --snapshot "$d/k.xyz" --ck "$d/k.csv" --checkpoint "$d/k.ck" \
    --checkpoint-every 50 >"$d/out" 2>"$d/err" &
  pid=$!
  i=0; while [ ! -s "$d/k.ck" ] && [ $i -lt 600 ]; do sleep 0.1; i=$((i + 1)); done
  sleep 0.2
  kill -"$name" "$pid" 2>/dev/null
  wait "$pid"; rc=$?
  [ "$rc" -eq "$want" ] && [ ! -e "$d/k.xyz" ] && [ ! -e "$d/k.csv" ] && [ ! -s "$d/out" ] &&
    ! ls -A "$d" | grep -q '\.tmp' && grep -q "stopped by SIG$name" "$d/err" && ok ||
    bad "SIG$name: exit $rc (want $want), left: $(ls -A "$d" | tr '\n' ' ') $(cat "$d/err")"
  "$S" md --cells 3 --time 100000 --restart "$d/k.ck" --seeds 1 --checkpoint "$d/k2.ck" >/dev/null 2>"$d/err2" &
  pid=$!; sleep 0.5; kill -TERM "$pid" 2>/dev/null; wait "$pid"; rc=$?
  [ "$rc" -eq 143 ] && ! grep -q "refused" "$d/err2" && ok || bad "SIG$name: the checkpoint left is not whole: $rc $(cat "$d/err2")"
done
# the stop message says what stays (it said "no output written" beside the
# frames of --snapshot-every and the checkpoint written before the signal):
# the frames it names are those on disk, each whole, and the checkpoint
d="$tmp/sigF"; mkdir -p "$d"
"$S" md --cells 5 --time 100000 --snapshot "$d/f.xyz" --snapshot-every 2 --checkpoint "$d/f.ck" \
  --checkpoint-every 20 >"$d/out" 2>"$d/err" &
pid=$!
i=0; while [ ! -s "$d/f.ck" ] && [ $i -lt 600 ]; do sleep 0.1; i=$((i + 1)); done
sleep 0.3
kill -TERM "$pid" 2>/dev/null
wait "$pid"; rc=$?
n=$(ls "$d" | grep -c '^f\.xyz\.[0-9]\{6\}$')
last=$(ls "$d" | grep '^f\.xyz\.[0-9]\{6\}$' | sort | tail -n 1)
want="sqwell md: stopped by SIGTERM: no document, --snapshot or --ck written (their temporary files removed); kept, each whole: the frames '$d/f.xyz.000001' to .${last#f.xyz.} (--snapshot-every) and the checkpoint '$d/f.ck' as last written (--checkpoint-every; --restart continues it)"
[ "$rc" -eq 143 ] && [ "$n" -ge 2 ] && [ "$last" = "$(printf 'f.xyz.%06d' "$n")" ] && [ "$(cat "$d/err")" = "$want" ] &&
  [ ! -e "$d/f.xyz" ] && ! ls -A "$d" | grep -q '\.tmp' && ok ||
  bad "stop message with frames: exit $rc, $n frames (last $last): $(cat "$d/err")"
cut=0
for f in "$d"/f.xyz.0*; do # each frame whole: its count line, the lattice line, its particles
  [ "$(wc -l <"$f")" -eq $(($(head -n 1 "$f") + 2)) ] || cut=1
done
[ $cut -eq 0 ] && ok || bad "a frame kept after the signal is cut"
# without frames or checkpoints nothing stays, and it says only that
d="$tmp/sigN"; mkdir -p "$d"
"$S" md --cells 5 --time 100000 --snapshot "$d/f.xyz" >"$d/out" 2>"$d/err" &
pid=$!; wait_started "$d"; sleep 0.3; kill -TERM "$pid" 2>/dev/null; wait "$pid"; rc=$?
[ "$rc" -eq 143 ] && [ "$(cat "$d/err")" = "sqwell md: stopped by SIGTERM: no document, --snapshot or --ck written (their temporary files removed)" ] &&
  [ -z "$(ls -A "$d" | grep -v '^out$\|^err$')" ] && ok || bad "stop message without frames: $rc $(cat "$d/err"; ls -A "$d")"
# within one long sample (about 3e7 events, tens of seconds; a background
# job of sh ignores SIGINT, hence TERM): the signal
# is acted on by the progress hook, not at the end of the sample
d="$tmp/sigL"; mkdir -p "$d"
"$S" md --cells 6 --time 4000 --sample 2000 --discard 0 --snapshot "$d/s.xyz" >"$d/out" 2>"$d/err" &
pid=$!; wait_started "$d"; sleep 1
t0=$(date +%s)
kill -TERM "$pid" 2>/dev/null; wait "$pid"; rc=$?
t1=$(date +%s)
# natively 0.1 s; the sample itself is about 15 s (12 min under valgrind)
[ "$rc" -eq 143 ] && [ $((t1 - t0)) -le 10 ] && [ ! -s "$d/out" ] && grep -q "stopped by SIGTERM" "$d/err" && ok ||
  bad "SIGTERM within a long sample: exit $rc $((t1 - t0)) s after the signal: $(cat "$d/err")"
# a failed write says why (ENOSPC on /dev/full), and stops the run at the
# failed frame rather than after the simulation
"$S" md --cells 3 --time 20 --snapshot /dev/full >/dev/null 2>"$tmp/err"; rc=$?
[ $rc -eq 3 ] && grep -q "^sqwell: --snapshot: error writing '/dev/full' (No space left on device)$" "$tmp/err" &&
  ! grep -q warning "$tmp/err" && ok || bad "--snapshot /dev/full: exit $rc, $(cat "$tmp/err")"
"$S" md --cells 3 --time 20 --ck "$tmp/nodir/x.csv" >/dev/null 2>"$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "^sqwell: --ck: cannot write '.*nodir/x.csv' (No such file or directory)$" "$tmp/err" && ok ||
  bad "--ck into a missing folder: exit $rc, $(cat "$tmp/err")"
# inelastic collapse (exit 3): e = 0.05 at phi = 0.3
"$S" --e 0.05 --phi 0.3 md --cells 3 --eps 0 --boundary periodic --T0 1 --time 100 \
  --snapshot "$tmp/x.xyz" --ck "$tmp/x.csv" >/dev/null 2>"$tmp/err"
rc=$?
[ $rc -eq 3 ] && grep -q collapse "$tmp/err" && ! ls "$tmp" | grep -q "^x\." && ok ||
  bad "collapse: exit $rc, files $(ls "$tmp" | grep '^x' | tr '\n' ' '): $(cat "$tmp/err")"

# `sqwell clusters` reads the final snapshot back: the same M2 and number of
# clusters as md's last series row and the same c_k as md's last --ck rows
# (same positions, Lees-Edwards shift D != 0; an independent reader)
"$S" --format json md --cells 3 --time 7 --sample 1 --snapshot "$tmp/c.xyz" --ck "$tmp/ck.csv" >"$tmp/m.json" 2>/dev/null
"$S" --format json clusters --snapshot "$tmp/c.xyz" >"$tmp/k.json" 2>/dev/null || bad "clusters reads md's snapshot"
"$PY" - "$tmp/m.json" "$tmp/k.json" "$tmp/ck.csv" <<'EOF' && ok || bad "md's snapshot, c_k and series disagree with sqwell clusters"
import csv, json, sys
m, k = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
rows = list(csv.DictReader(open(sys.argv[3])))
last = m["series"][-1]
assert last["t"] == 7 and last["M2"] == k["M2"] and last["clusters"] == k["n_clusters"], (last, k["M2"])
assert k["shift"] != 0
# the c_k at every sample time: sum k^2 c_k is the series' M2, sum n_k its clusters
times = sorted({float(r["t"]) for r in rows})
assert times == [r["t"] for r in m["series"]], times
for s in m["series"]:
    rs = [r for r in rows if float(r["t"]) == s["t"]]
    m2 = sum(int(r["k"]) ** 2 * float(r["c_k"]) for r in rs)
    assert abs(m2 - s["M2"]) <= 1e-12 * s["M2"] and sum(int(r["n_k"]) for r in rs) == s["clusters"]
# the last c_k against the clusters command's
ck = {int(r["k"]): float(r["c_k"]) for r in rows if float(r["t"]) == 7}
theirs = {int(r["k"]): r["c_k"] for r in k["sizes"] if r["c_k"] > 0}
assert ck.keys() == theirs.keys() and all(abs(ck[q] - theirs[q]) < 1e-15 for q in ck), (ck, theirs)
EOF
"$S" md $small --ck /dev/full >/dev/null 2>"$tmp/err"; [ $? -eq 3 ] && grep -q -- "--ck" "$tmp/err" && ok ||
  bad "--ck /dev/full: exit 3 naming --ck"
[ -c /dev/full ] && ok || bad "/dev/full was replaced"

# found by a red-team pass: a hot start that would never reach t, and frames
# every 1e-12 t0 (the next frame time was found by adding dt until past t)
expect_fail 2 T0 md --cells 2 --time 4 --T0 1e50
timeout 300 "$S" md --cells 2 --time 20 --snapshot "$tmp/fr" --snapshot-every 1e-12 >/dev/null 2>&1; rc=$?
[ "$rc" -ne 124 ] && [ -s "$tmp/fr.000001" ] && ok || bad "--snapshot-every 1e-12: exit $rc (124: it did not end)"
# ---- checkpoint and restart (docs/md.md "Checkpoint and restart") ----
# (under a runner, valgrind, every length here is a fifth: the same checks
# on shorter runs, so that the block stays minutes, not an hour)
k=1; [ -n "${SQW_RUNNER:-}" ] && k=5
# 0-200 t0 straight against 0-100 with --checkpoint then --restart to 200:
# stdout and stderr byte for byte, the final frame, the frames and the c_k
# rows after the restart point, under Lees-Edwards, walls and periodic, for
# hard spheres and the square well (N = 256)
mkdir -p "$tmp/st" "$tmp/rs"
SA=$(cd "$(dirname "$S")" && pwd)/$(basename "$S") # for the runs in those folders
for bc in lees-edwards walls periodic; do
  for eps in 0 1; do
    g=0.5; [ "$bc" = periodic ] && g=0
    o="md --cells 4 --phi 0.05 --T0 1 --e 0.9 --gammadot $g --boundary $bc --eps $eps --sample 2"
    (cd "$tmp/st" && rm -f ./* && "$SA" $o --time $((200 / k)) --ck ck.csv --snapshot f.xyz --snapshot-every $((50 / k)) >out 2>err)
    (cd "$tmp/rs" && rm -f ./* && "$SA" $o --time $((100 / k)) --checkpoint c.bin >/dev/null 2>&1 &&
      "$SA" $o --time $((200 / k)) --restart c.bin --ck ck.csv --snapshot f.xyz --snapshot-every $((50 / k)) >out 2>err)
    what="restart $bc eps $eps"
    [ -s "$tmp/st/out" ] && cmp -s "$tmp/st/out" "$tmp/rs/out" && cmp -s "$tmp/st/err" "$tmp/rs/err" && ok ||
      bad "$what: stdout or stderr differ from the straight run's"
    cmp -s "$tmp/st/f.xyz" "$tmp/rs/f.xyz" && cmp -s "$tmp/st/f.xyz.000003" "$tmp/rs/f.xyz.000003" &&
      cmp -s "$tmp/st/f.xyz.000004" "$tmp/rs/f.xyz.000004" && [ ! -e "$tmp/rs/f.xyz.000002" ] && ok ||
      bad "$what: the frames differ (or the restarted run rewrote the first run's)"
    awk -F, -v h=$((100 / k)) 'NR == 1 || $1 > h' "$tmp/st/ck.csv" | cmp -s - "$tmp/rs/ck.csv" && ok ||
      bad "$what: the c_k rows after the restart differ"
  done
done
# a restarted run's JSON: the whole series (the checkpoint's rows first)
# and the summary equal the straight run's; and the restart continues the
# checkpoint written by --checkpoint-every on the way (a 0-200 run that
# wrote every 30 t0 and at its end: restart to 260 against straight 260)
o="md --cells 3 --phi 0.05 --T0 1 --e 0.9 --gammadot 0.5 --sample 2"
"$S" --format json $o --time $((260 / k)) >"$tmp/s.json" 2>/dev/null
"$S" --format json $o --time $((200 / k)) --checkpoint "$tmp/e.bin" --checkpoint-every $((30 / k)) >/dev/null 2>&1
"$S" --format json $o --time $((260 / k)) --restart "$tmp/e.bin" --checkpoint "$tmp/e.bin" >"$tmp/r.json" 2>/dev/null
[ -s "$tmp/s.json" ] && cmp -s "$tmp/s.json" "$tmp/r.json" && ok || bad "restart to a longer --time: JSON differs"
ls -A "$tmp" | grep -q '\.tmp' && bad "a temporary checkpoint was left: $(ls "$tmp")" || ok

# options that contradict the checkpoint are refused naming the option
o="md --cells 3 --phi 0.05 --T0 1 --e 0.9 --gammadot 0.5 --sample 2"
"$S" $o --time 20 --checkpoint "$tmp/c3.bin" >/dev/null 2>&1
expect_fail 2 "--seed" $o --time 40 --restart "$tmp/c3.bin" --seed 2
expect_fail 2 "--cells" md --cells 4 --phi 0.05 --T0 1 --e 0.9 --gammadot 0.5 --sample 2 --time 40 --restart "$tmp/c3.bin"
expect_fail 2 "--boundary" $o --time 40 --restart "$tmp/c3.bin" --boundary walls
# periodic changes --gammadot's default (0): the boundary is named, not
# the gammadot the library met first
expect_fail 2 "^sqwell: --boundary contradicts the checkpoint '.*c3.bin' (boundary = lees-edwards there)" md --cells 3 --phi 0.05 --T0 1 --e 0.9 --sample 2 --time 40 --restart "$tmp/c3.bin" --boundary periodic
expect_fail 2 "--gammadot" md --cells 3 --phi 0.05 --T0 1 --e 0.9 --gammadot 0.4 --sample 2 --time 40 --restart "$tmp/c3.bin"
expect_fail 2 "--e" --e 0.8 md --cells 3 --phi 0.05 --T0 1 --gammadot 0.5 --sample 2 --time 40 --restart "$tmp/c3.bin"
expect_fail 2 "--sample" md --cells 3 --phi 0.05 --T0 1 --e 0.9 --gammadot 0.5 --sample 1 --time 40 --restart "$tmp/c3.bin"
expect_fail 2 "--time" $o --time 10 --restart "$tmp/c3.bin"
# the two values, as each run gave them: a detected discard (NAN) was
# printed "nan" on either side
expect_fail 2 "--discard = 5 contradicts the checkpoint '.*c3.bin' (discard not given (detected from T) there)" $o --time 40 --restart "$tmp/c3.bin" --discard 5
"$S" $o --time 20 --discard 4 --checkpoint "$tmp/c4.bin" >/dev/null 2>&1
expect_fail 2 "--discard not given (detected from T) contradicts the checkpoint '.*c4.bin' (discard = 4 there)" $o --time 40 --restart "$tmp/c4.bin"
expect_fail 2 "--sample = 1 contradicts the checkpoint '.*c3.bin' (sample = 2 there)" md --cells 3 --phi 0.05 --T0 1 --e 0.9 --gammadot 0.5 --sample 1 --time 40 --restart "$tmp/c3.bin"
"$S" $o --time 40 --restart "$tmp/c3.bin" --discard 5 2>&1 | grep -qi nan && bad "a restart's refusal printed nan" || ok
# the values in these messages as typed or as short as reads back: e was
# "0.90000000000000002 there", --e unset "0.98999999999999999"
expect_fail 2 "^sqwell: --e = 0.8 contradicts the checkpoint '.*c3.bin' (e = 0.9 there)" --e 0.8 md --cells 3 --phi 0.05 --T0 1 --gammadot 0.5 --sample 2 --time 40 --restart "$tmp/c3.bin"
expect_fail 2 "^sqwell: --e = 0.99 (unset) contradicts the checkpoint '.*c3.bin' (e = 0.9 there)" md --cells 3 --phi 0.05 --T0 1 --gammadot 0.5 --sample 2 --time 40 --restart "$tmp/c3.bin"
expect_fail 2 "^sqwell: --gammadot = 0.4 contradicts the checkpoint '.*c3.bin' (gammadot = 0.5 there)" md --cells 3 --phi 0.05 --T0 1 --e 0.9 --gammadot 0.4 --sample 2 --time 40 --restart "$tmp/c3.bin"
expect_fail 2 "--checkpoint-every needs" $o --time 10 --checkpoint-every 2
# each checkpoint holds the series so far: at most 10000 in a run (one
# every 1e-9 t0 of 10 t0 at --sample 0.001 took 115 s, quadratic in the run)
expect_fail 2 "^sqwell: --checkpoint-every = 1e-9 is out of range: at most 10000 checkpoints" $o --time 10 --checkpoint "$tmp/q.bin" --checkpoint-every 1e-9
expect_fail 2 "--seeds" $o --time 10 --seeds 2 --checkpoint "$tmp/x.bin"
expect_fail 2 "--checkpoint" $o --time 10 --checkpoint "$tmp/no/such/x.bin"
expect_fail 2 "same file" $o --time 10 --checkpoint "$tmp/same.bin" --ck "$tmp/same.bin"
expect_fail 2 "not a regular file" $o --time 10 --checkpoint /dev/null
[ -c /dev/null ] && ok || bad "/dev/null was replaced"
# bad files refused naming the file: foreign, truncated, corrupt, another
# format version, another library version, another layout, missing
printf 't,T\n0,1\n' >"$tmp/foreign.bin"
expect_fail 2 "foreign.bin' is refused: not a checkpoint" $o --time 40 --restart "$tmp/foreign.bin"
head -c 5000 "$tmp/c3.bin" >"$tmp/trunc.bin"
expect_fail 2 "trunc.bin' is refused: truncated" $o --time 40 --restart "$tmp/trunc.bin"
patch() { # FILE OUT OFFSET XOR
  "$PY" -c 'import sys; b = bytearray(open(sys.argv[1], "rb").read()); b[int(sys.argv[3])] ^= int(sys.argv[4]); open(sys.argv[2], "wb").write(b)' "$@"
}
n=$(wc -c <"$tmp/c3.bin")
patch "$tmp/c3.bin" "$tmp/flip.bin" $((n / 2)) 16
expect_fail 2 "flip.bin' is refused" $o --time 40 --restart "$tmp/flip.bin"
patch "$tmp/c3.bin" "$tmp/flip2.bin" $((n - 3)) 1
expect_fail 2 "flip2.bin' is refused: corrupt" $o --time 40 --restart "$tmp/flip2.bin"
patch "$tmp/c3.bin" "$tmp/fmt.bin" 8 1
expect_fail 2 "fmt.bin' is refused: format version" $o --time 40 --restart "$tmp/fmt.bin"
patch "$tmp/c3.bin" "$tmp/ver.bin" 18 1
expect_fail 2 "ver.bin' is refused: written by libsqwell" $o --time 40 --restart "$tmp/ver.bin"
patch "$tmp/c3.bin" "$tmp/lay.bin" 35 4
expect_fail 2 "lay.bin' is refused: its layout" $o --time 40 --restart "$tmp/lay.bin"
expect_fail 2 "missing.bin': cannot open" $o --time 40 --restart "$tmp/missing.bin"

# a write that fails part-way leaves the old checkpoint whole: past the
# file size limit (`ulimit -f`, EFBIG: sqwell ignores SIGXFSZ, so it is a
# failure it reports, exit 3, not a kill) and with no temporary file left
cp "$tmp/c3.bin" "$tmp/keep.bin"
sh -c 'ulimit -f 8; "$0" "$@"; echo $?' "$S" $o --time 40 --checkpoint "$tmp/keep.bin" >"$tmp/rc" 2>"$tmp/err"
[ "$(cat "$tmp/rc")" -eq 3 ] && cmp -s "$tmp/c3.bin" "$tmp/keep.bin" && ! ls -A "$tmp" | grep -q '\.tmp' &&
  grep -q "keep.bin" "$tmp/err" && ok ||
  bad "a write past ulimit -f: exit $(cat "$tmp/rc"), old checkpoint changed or a temporary left: $(cat "$tmp/err")"
# the same for --snapshot and --ck: exit 3, no temporary file left
mkdir -p "$tmp/fs" && sh -c 'ulimit -f 4; "$0" "$@"; echo $?' "$S" md --cells 3 --time 20 --snapshot "$tmp/fs/k.xyz" --ck "$tmp/fs/k.csv" >"$tmp/rc" 2>/dev/null
[ "$(cat "$tmp/rc")" -eq 3 ] && [ -z "$(ls -A "$tmp/fs")" ] && ok || bad "outputs past ulimit -f: exit $(cat "$tmp/rc"), left: $(ls -A "$tmp/fs")"
# a restart from the checkpoint of a run's end has no sample left to run:
# its final frame is still the run's (it was written empty)
mkdir -p "$tmp/end" && (cd "$tmp/end" && "$SA" md --cells 2 --time 6 --checkpoint e.ck --snapshot a.xyz >/dev/null 2>&1 &&
  "$SA" md --cells 2 --time 6 --restart e.ck --snapshot b.xyz >/dev/null 2>&1) &&
  [ -s "$tmp/end/b.xyz" ] && cmp -s "$tmp/end/a.xyz" "$tmp/end/b.xyz" && ok || bad "restart at the end: the final frame differs or is empty"
# a checkpoint that is the file the document goes to (it lost the document)
"$S" md --cells 2 --time 5 --checkpoint "$tmp/doc2" >"$tmp/doc2" 2>"$tmp/err"; rc=$?
[ "$rc" -eq 2 ] && grep -q "checkpoint '.*doc2' is the file the output document goes to" "$tmp/err" && ok ||
  bad "--checkpoint = stdout's file: exit $rc $(cat "$tmp/err")"
# ranges that failed after the whole run (x[0] of the series) or gave NaN
expect_fail 2 "^sqwell: --gammadot = 1e-150 is out of range: need 0 or 1e-08 <= gammadot <= 1.7976931348623157e+308" md --cells 2 --time 5 --gammadot 1e-150 --T0 1
expect_fail 2 "^sqwell: --T0 = 1e-300 is out of range: need 1e-08 <= T0 <= 1000000000000" md --cells 2 --time 5 --T0 1e-300
# a FIFO as an input or as an output without a reader is refused at once
# (the open would wait for the other end forever)
mkfifo "$tmp/ff"
for c in "--snapshot $tmp/ff" "--ck $tmp/ff" "--restart $tmp/ff"; do
  timeout 60 "$S" md --cells 2 --time 5 $c >/dev/null 2>"$tmp/err"; rc=$?
  [ "$rc" -eq 2 ] && ok || bad "md $c (a FIFO): exit $rc (124: it waited) $(cat "$tmp/err")"
done
# and kill -9 at an arbitrary moment of a run that writes a checkpoint
# at every sample: what is left at the name continues bitwise
o="md --cells 4 --phi 0.05 --T0 1 --e 0.9 --gammadot 0.5 --sample 0.5"
"$S" $o --time $((300 / k)) >"$tmp/k0.out" 2>/dev/null
for delay in 0.3 0.7; do
  rm -f "$tmp/k.bin"
  "$S" $o --time $((300 / k)) --checkpoint "$tmp/k.bin" --checkpoint-every 0.5 >/dev/null 2>&1 &
  pid=$!
  i=0; while [ ! -s "$tmp/k.bin" ] && [ $i -lt 1200 ]; do sleep 0.1; i=$((i + 1)); done
  sleep $delay
  kill -9 $pid 2>/dev/null && killed=yes || killed=no
  wait $pid 2>/dev/null
  "$S" $o --time $((300 / k)) --restart "$tmp/k.bin" >"$tmp/k1.out" 2>/dev/null
  [ $killed = yes ] && cmp -s "$tmp/k0.out" "$tmp/k1.out" && ok ||
    bad "kill -9 after $delay s (killed: $killed): the restart does not continue bitwise"
done

summary
