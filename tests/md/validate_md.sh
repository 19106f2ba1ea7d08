#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# make validate: the error bars of `sqwell md` are honest on the paper's
# system (e = 0.99, lambda = 1.5, phi = 0.01, N = 1372, Lees-Edwards).
# First the short ensembles, 4 seeds of 2400 t0 at gammadot* = 0.05 and of
# 1200 t0 at 0.1, where a seed's T has no plateau and its error is the
# model's estimate; then at gammadot* = 0.1 (T relaxes in ~1/zeta = 137 t0)
# 8 seeds of MD_TIME t0 (default 15000: T's own error converges only with
# n >= 100 tau).  Each: chi2/dof of T and eta against each seed's own
# error below the 99 % point of chi2 (3.78 for 4 seeds, 2.64 for 8).  The
# ensemble JSONs stay in build/md/.  About 25 min of CPU.  Usage:
# tests/md/validate_md.sh build/sqwell.  "N passed, M failed".
. "$(dirname "$0")/../cli_lib.sh"
mkdir -p build/md
# chi2/dof of FIELD in an ensemble JSON below its 99 % point
calib() {
  python3 - "$1" "$2" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
r = [r for r in j["summary"] if r["field"] == sys.argv[2]][0]
print("gammadot %g, %d seeds x %g t0: %s = %.6g +- %.3g, chi2/dof %.3g (99 %%: %.3g), %d converged"
      % (j["gammadot"], j["seeds"], j["time"], r["field"], r["value"], r["err"],
         r.get("chi2_dof", float("nan")), r["chi2_dof_99"], r["seeds_converged"]))
sys.exit(0 if r.get("chi2_dof", 1e300) < r["chi2_dof_99"] else 1)
PY
}
# The short ensembles of issue 19: 4 seeds of 2400 t0 at 0.05 (about 5
# tau_T after the discard: no seed's T has a plateau, and chi2 is against
# the model's estimate) and of 1200 t0 at 0.1; a few CPU minutes.
for gt in "0.05 2400" "0.1 1200"; do
  set -- $gt
  sh_out=build/md/validate_$1_short.json
  "$S" --format json md --gammadot "$1" --time "$2" --seeds 4 --jobs "${JOBS:-2}" >"$sh_out" 2>"$tmp/err" ||
    bad "the ensemble run at $1: $(cat "$tmp/err")"
  for f in T eta; do calib "$sh_out" "$f" && ok || bad "$1 x $2 t0: $f: the seeds scatter beyond their errors"; done
done
out=build/md/validate_0.1.json
"$S" --format json md --gammadot 0.1 --time "${MD_TIME:-15000}" --seeds 8 --jobs "${JOBS:-2}" >"$out" 2>"$tmp/err" ||
  bad "the ensemble run: $(cat "$tmp/err")"
cat "$tmp/err" >&2
for f in T eta eta_k; do
  calib "$out" "$f" && ok || bad "$f: the seeds scatter beyond their errors"
done
summary
