#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# make validate: the error bars of `sqwell md` are honest on the paper's
# system (e = 0.99, lambda = 1.5, phi = 0.01, N = 1372, Lees-Edwards).  At
# gammadot* = 0.1 (T relaxes in ~1/zeta = 137 t0), 8 seeds of MD_TIME t0
# (default 15000: T's own error converges only with n >= 100 tau, and at
# 3000 t0 the seeds' T scattered at chi2/dof 4.8 against those lower
# bounds): chi2/dof of T and eta against each seed's own error below the
# 99 % point of chi2 with 7 dof (2.64).  The ensemble JSON stays in
# build/md/validate_0.1.json.  About 20 min of CPU.  Usage: tests/md/validate_md.sh build/sqwell.  "N passed, M failed".
. "$(dirname "$0")/../cli_lib.sh"
mkdir -p build/md
out=build/md/validate_0.1.json
"$S" --format json md --gammadot 0.1 --time "${MD_TIME:-15000}" --seeds 8 --jobs "${JOBS:-2}" >"$out" 2>"$tmp/err" ||
  bad "the ensemble run: $(cat "$tmp/err")"
cat "$tmp/err" >&2
for f in T eta eta_k; do
  python3 - "$out" "$f" <<'PY' && ok || bad "$f: the seeds scatter beyond their errors"
import json, sys
j = json.load(open(sys.argv[1]))
r = [r for r in j["summary"] if r["field"] == sys.argv[2]][0]
print("gammadot 0.1, 8 seeds x %g t0: %s = %.6g +- %.3g, chi2/dof %.3g (99 %%: %.3g), %d of 8 converged"
      % (j["time"], r["field"], r["value"], r["err"], r.get("chi2_dof", float("nan")), r["chi2_dof_99"],
         r["seeds_converged"]))
sys.exit(0 if r.get("chi2_dof", 1e300) < r["chi2_dof_99"] else 1)
PY
done
summary
