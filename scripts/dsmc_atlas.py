#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The kinetic equation without closure beside MD and Grad (docs/atlas.md).

    python3 scripts/dsmc_atlas.py [--dsmc build/tests/oracle/dsmc_usf] [--cli build/sqwell]
                                  [--out data/dsmc_atlas.csv] [--table docs/atlas.md] [--jobs 2]

For every hard-sphere point of the atlas (data/atlas_quick.csv, data/atlas_dense.csv: e = 0.99,
0.9, 0.7 at phi = 0.01 and 0.05, the atlas's gammadot) and for e = 0.8 and 0.5 at phi = 0.01 (MD
run here with `sqwell md`, as the atlas runs it), it runs the DSMC oracle (tests/oracle/dsmc_usf.c,
Enskog, R independent replicas) and sets it beside the MD ensemble, Grad-Enskog (`ex_ens`) and
Bagnold (dilute Grad).  Then the dilute (Boltzmann) DSMC against Bagnold at the same points of
phi = 0.01 (Grad's closure alone), and the convergence runs (dt halved, N doubled).
Writes one CSV (every number with its error) and, with --table, the tables between the markers
<!-- dsmc:begin/end --> and <!-- dsmc-conv:begin/end --> of that file.
"""
import argparse
import csv
import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import atlas  # noqa: E402  (the atlas's CLI calls: theory_row, md_row, run_length, write)

DQ = ["T", "eta", "eta_k", "Pk_ratio", "Pyy_p", "dT_T", "a2", "a2_gauss", "balance"]


def dsmc(exe, e, phi, g, model="enskog", N=4000, dt=0.05, R=10, seed=1):
    """One DSMC state (R replicas): {quantity: (mean, err)} and the settings."""
    run = max(600.0, 40 / (1 - e * e))   # collisions per particle averaged: >= 20 T-relaxation times
    warm = max(60.0, 8 / (1 - e * e))
    args = [exe, "usf", "--e", repr(e), "--phi", repr(phi), "--gammadot", repr(g), "--N", str(N),
            "--dt", repr(dt), "--run", repr(run), "--warm", repr(warm), "--replicas", str(R),
            "--seed", str(seed), "--header"]
    if model == "boltzmann":
        args.append("--boltzmann")
    r = subprocess.run(["nice"] + args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("dsmc_atlas: %s: %s" % (" ".join(args), r.stderr.strip()))
    rows = list(csv.DictReader(r.stdout.splitlines()))
    d = rows[0]
    out = {"model": model, "N": N, "dt": dt, "replicas": R, "run": run, "warm": warm}
    for q in DQ:
        out[q] = (float(d[q]), float(d[q + "_err"]))
    return out


def md_points():
    """The atlas's hard-sphere rows (MD means and errors, theory columns)."""
    pts = []
    for f in ["data/atlas_quick.csv", "data/atlas_dense.csv"]:
        for r in csv.DictReader(open(f)):
            if r["eps"] == "0":
                pts.append({k: (float(v) if k not in ("md_status",) and v not in ("",) else v)
                            for k, v in r.items()})
    return pts


def extra_point(cli, e, phi, seeds, jobs):
    """A hard-sphere point the atlas did not run: gammadot where T_B = 600, MD as the atlas runs it."""
    cT = 5 * math.pi * (2 + e) / (432 * (1 - e) * (1 + e) ** 2 * (3 - e) ** 2) / phi ** 2
    g = math.sqrt(600.0 / cT)
    T0, t_run = atlas.run_length(cli, e, phi, g, 1.0)
    r = dict(eps=0.0, e=e, phi=phi, gammadot=g, seeds=seeds, time=t_run)
    r.update(atlas.md_row(cli, e, phi, 0, g, T0, seeds, jobs, t_run, 7))
    r.update(atlas.theory_row(cli, e, phi, 0, g))
    return r


def pm(x, s, d=4):
    return "%s +- %s" % (atlas.fmt(x, d + 1), atlas.fmt(s, 2))


def dev(a, sa, b, sb):
    """a / b - 1 in %, and its significance (combined errors where both have one)."""
    if a is None or b is None or b == "" or a == "":
        return "-"
    s = math.sqrt((sa or 0) ** 2 + (sb or 0) ** 2)
    return "%+.1f %%%s" % (100 * (a / b - 1), " (%+.1f s)" % ((a - b) / s) if s > 0 else "")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dsmc", default="build/tests/oracle/dsmc_usf")
    ap.add_argument("--cli", default="build/sqwell")
    ap.add_argument("--out", default="data/dsmc_atlas.csv")
    ap.add_argument("--table", default=None)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--replicas", type=int, default=10)
    ap.add_argument("--md-seeds", type=int, default=4)
    ap.add_argument("--from-csv", default=None, help="no runs: the tables from this CSV (one this script wrote)")
    a = ap.parse_args()
    if a.from_csv:
        rows = []
        for r in csv.DictReader(open(a.from_csv)):
            for k, v in r.items():
                try:
                    r[k] = float(v) if v != "" else None
                except ValueError:
                    pass
            rows.append(r)
        tables(rows, a.table)
        return
    if not (a.jobs >= 1 and a.replicas >= 2 and a.md_seeds >= 2):
        sys.exit("dsmc_atlas: need --jobs >= 1, --replicas >= 2, --md-seeds >= 2")
    pts = md_points()
    for e in (0.8, 0.5):
        print("dsmc_atlas: MD at e = %g, phi = 0.01" % e, file=sys.stderr, flush=True)
        pts.append(extra_point(a.cli, e, 0.01, a.md_seeds, a.jobs))
    # the runs: Enskog at every point, Boltzmann at phi = 0.01, convergence at e = 0.7
    jobs = []
    for i, p in enumerate(pts):
        jobs.append(("enskog", i, dict(model="enskog")))
        if p["phi"] == 0.01:
            jobs.append(("boltzmann", i, dict(model="boltzmann")))
        if p["e"] == 0.7:
            jobs.append(("dt/2", i, dict(model="enskog", dt=0.025)))
            jobs.append(("2N", i, dict(model="enskog", N=8000)))
            jobs.append(("2dt", i, dict(model="enskog", dt=0.1)))

    def work(j):
        kind, i, kw = j
        p = pts[i]
        res = dsmc(a.dsmc, p["e"], p["phi"], p["gammadot"], R=a.replicas, **kw)
        print("dsmc_atlas: %s e=%g phi=%g: T = %s" % (kind, p["e"], p["phi"], pm(*res["T"])),
              file=sys.stderr, flush=True)
        return kind, i, res

    with ThreadPoolExecutor(max_workers=a.jobs) as ex:
        results = list(ex.map(work, jobs))
    rows = []
    for kind, i, res in results:
        p = pts[i]
        r = dict(kind=kind, e=p["e"], phi=p["phi"], gammadot=p["gammadot"], model=res["model"],
                 N=res["N"], dt=res["dt"], replicas=res["replicas"], run=res["run"], warm=res["warm"])
        for q in DQ:
            r["dsmc_" + q], r["dsmc_" + q + "_err"] = res[q]
        for k in ["md_T", "md_T_err", "md_eta", "md_eta_err", "md_eta_k", "md_eta_k_err", "md_dT",
                  "md_dT_err", "md_Pk_ratio", "md_Pk_ratio_err", "seeds", "time", "N_md",
                  "ex_ens_T", "ex_ens_eta", "ex_ens_dT", "ex_ens_Pk_ratio", "ex_dil_T",
                  "bagnold_T", "bagnold_eta", "bagnold_dT"]:
            r[k] = p.get("N" if k == "N_md" else k)
        rows.append(r)
    keys = list(rows[0].keys())
    text = ",".join(keys) + "\n" + "".join(
        ",".join("" if r[k] is None else (repr(r[k]) if isinstance(r[k], float) else str(r[k]))
                 for k in keys) + "\n" for r in rows)
    atlas.write(a.out, text)
    tables(rows, a.table)
    print("dsmc_atlas: wrote %s" % a.out, file=sys.stderr)


def tables(rows, table):
    """The markdown tables; into `table` between their markers if given."""
    main_t = ["| e | phi | gammadot | DSMC T | MD T | DSMC/MD - 1 | Grad-Enskog/DSMC - 1 | "
              "Bagnold/DSMC - 1 | DSMC eta | MD eta | DSMC/MD - 1 | Grad-Enskog/DSMC - 1 | "
              "DSMC P^k/P | MD P^k/P | DSMC P_yy/p | DSMC dT/T | MD dT/T | Grad-Enskog dT/T | DSMC a2 |",
              "|---" * 19 + "|"]
    for r in rows:
        if r["kind"] != "enskog":
            continue
        T, sT = r["dsmc_T"], r["dsmc_T_err"]
        main_t.append("| %g | %g | %.4g | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.4f | %s |" % (
            r["e"], r["phi"], r["gammadot"], pm(T, sT), pm(r["md_T"], r["md_T_err"]),
            dev(T, sT, r["md_T"], r["md_T_err"]), dev(r["ex_ens_T"], 0, T, sT),
            dev(r["bagnold_T"], 0, T, sT),
            pm(r["dsmc_eta"], r["dsmc_eta_err"]), pm(r["md_eta"], r["md_eta_err"]),
            dev(r["dsmc_eta"], r["dsmc_eta_err"], r["md_eta"], r["md_eta_err"]),
            dev(r["ex_ens_eta"], 0, r["dsmc_eta"], r["dsmc_eta_err"]),
            pm(r["dsmc_Pk_ratio"], r["dsmc_Pk_ratio_err"], 5), pm(r["md_Pk_ratio"], r["md_Pk_ratio_err"], 5),
            pm(r["dsmc_Pyy_p"], r["dsmc_Pyy_p_err"]), pm(r["dsmc_dT_T"], r["dsmc_dT_T_err"]),
            pm(r["md_dT"] / r["md_T"], r["md_dT_err"] / r["md_T"]) if r["md_dT"] else "-",
            r["ex_ens_dT"] / r["ex_ens_T"], pm(r["dsmc_a2"], r["dsmc_a2_err"])))
    dil_t = ["| e | Boltzmann DSMC T / T_B | DSMC eta / eta_B | DSMC dT/T (Bagnold's) | DSMC a2 | "
             "a2 of the Gaussian with its <V_i V_j> | excess a2 | -a P_xy / loss |", "|---" * 8 + "|"]
    for r in rows:
        if r["kind"] != "boltzmann":
            continue
        dil_t.append("| %g | %s | %s | %s (%.4f) | %s | %.4f | %.4f | %s |" % (
            r["e"], pm(r["dsmc_T"] / r["bagnold_T"], r["dsmc_T_err"] / r["bagnold_T"]),
            pm(r["dsmc_eta"] / r["bagnold_eta"], r["dsmc_eta_err"] / r["bagnold_eta"]),
            pm(r["dsmc_dT_T"], r["dsmc_dT_T_err"]), r["bagnold_dT"] / r["bagnold_T"],
            pm(r["dsmc_a2"], r["dsmc_a2_err"]), r["dsmc_a2_gauss"], r["dsmc_a2"] - r["dsmc_a2_gauss"],
            pm(r["dsmc_balance"], r["dsmc_balance_err"], 5)))
    conv_t = ["| e | phi | run | N | dt (mean free times) | T | eta | P^k/P | a2 |", "|---" * 9 + "|"]
    for r in rows:
        if r["e"] != 0.7 or r["model"] != "enskog":
            continue
        conv_t.append("| %g | %g | %s | %d | %g | %s | %s | %s | %s |" % (
            r["e"], r["phi"], r["kind"], r["N"], r["dt"], pm(r["dsmc_T"], r["dsmc_T_err"]),
            pm(r["dsmc_eta"], r["dsmc_eta_err"]), pm(r["dsmc_Pk_ratio"], r["dsmc_Pk_ratio_err"], 5),
            pm(r["dsmc_a2"], r["dsmc_a2_err"])))
    tabs = {"dsmc": "\n".join(main_t) + "\n", "dsmc-dilute": "\n".join(dil_t) + "\n",
            "dsmc-conv": "\n".join(conv_t) + "\n"}
    for k, v in tabs.items():
        print(v, file=sys.stdout)
    if table:
        text = open(table).read()
        for k, v in tabs.items():
            b, e = "<!-- %s:begin -->\n" % k, "<!-- %s:end -->" % k
            if b in text and e in text:
                i, j = text.index(b) + len(b), text.index(e)
                text = text[:i] + v + text[j:]
        atlas.write(table, text)


if __name__ == "__main__":
    main()
