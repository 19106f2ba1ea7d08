#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The theory-beside-simulation table of docs/md.md from ensemble JSONs of
`sqwell --format json md --seeds M`: one row per file (MD means with their
Student-t errors, the upper branch's and Bagnold's values, chi2/dof of T
and eta against the seeds' own errors), then the deviations from the upper
branch in % and in sigmas.  Usage: scripts/md_table.py RUN.json ..."""
import json
import sys


def fmt(x, d):
    return "%.*g" % (d, x)


def main(paths):
    rows, devs = [], []
    for p in paths:
        j = json.load(open(p))
        s = {r["field"]: r for r in j["summary"]}
        th = [t for t in j["theory"] if t.get("piece") == 0]
        bg = [t for t in j["theory"] if t["state"] == "bagnold"]
        if not th or not bg or j.get("seeds", 1) < 2:
            sys.exit("%s: needs an ensemble (--seeds) with the theory's upper branch" % p)
        up, b = th[0], bg[0]
        tag = "%d x %g" % (j["seeds"], j["time"])
        pm = lambda f, d: "%s +- %s" % (fmt(s[f]["value"], d), fmt(s[f]["err"], 2))
        rows.append("| %g | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s, %s |" % (
            j["gammadot"], tag, pm("T", 5), fmt(up["T_theory"], 4), fmt(b["T_theory"], 4),
            pm("eta", 4), pm("eta_k", 4), fmt(up["eta_theory"], 4), fmt(b["eta_theory"], 4),
            pm("dT", 3), fmt(up["dT_theory"], 3), fmt(s["M2"]["value"], 4),
            fmt(s["Pk_ratio"]["value"], 4), fmt(s["T"]["chi2_dof"], 3), fmt(s["eta"]["chi2_dof"], 3)))
        parts = []
        for f, t in (("T", "T_theory"), ("eta", "eta_theory"), ("eta_k", "eta_theory")):
            d = s[f]["value"] - up[t]
            parts.append("%s %+.1f %% (%+.1f sigma)" % (f, 100 * d / up[t], d / s[f]["err"]))
        devs.append("- gammadot* = %g (%d seeds x %g t0) against the upper branch: %s" % (
            j["gammadot"], j["seeds"], j["time"], ", ".join(parts)))
    print("| gammadot* | seeds x t0 | T* MD | T* theory | T* Bagnold | eta* MD (total) | eta_k* MD "
          "| eta* theory | eta* Bagnold | dT* MD | dT* theory | M2 | P^k/P | chi2/dof T, eta |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    print()
    print("\n".join(devs))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
