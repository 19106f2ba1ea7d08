# SPDX-License-Identifier: GPL-3.0-or-later
"""The atlas: MD seed ensembles against every theory variant and Bagnold.

    /usr/bin/python3 scripts/atlas.py [--cli build/sqwell] [--out build/atlas]
                                      [--subset quick|full] [--seeds M] [--jobs J]
                                      [--scale S] [--table docs/atlas.md]

For each state point (e, phi, eps, gammadot) it runs `sqwell md --seeds M --jobs J` and
reads the ensemble's means and calibrated errors (null where md reports a non-converged
error: kept as null, never used for a significance), then asks the CLI for the theory at
the same shear rate: the paper's model (first order in 1-e, dilute), the hard core exact
in e (dilute), both with Enskog (docs/physics.md sections 11-12), and Bagnold.  Hard
spheres (eps = 0) have no energy scale: every shear rate is the same state rescaled
(T ~ gammadot^2, eta ~ gammadot), so the hard-sphere theory is taken at T = 1e10, where
the well is invisible, and rescaled to the run's shear rate; the MD runs one rate per e.

Writes OUT/atlas.csv (one row per state point), OUT/atlas_T.svg and OUT/atlas_eta.svg
(theory / MD - 1 with the MD's error bars) and OUT/table.md; with --table FILE it also
replaces the block between the markers `<!-- atlas:begin -->` and `<!-- atlas:end -->`
of FILE by the table.  Outputs are written under a temporary name and renamed.
--subset quick (the default) is what 2 shared cores run in about half an hour; --subset
dense the hard spheres at phi = 0.05 (where Enskog's corrections are largest); --subset
full is the issue's whole grid (e 0.99, 0.9, 0.7; phi 0.01, 0.05; eps 0, 1; gammadot
from 1.2 to 50 gammadot_c), far more CPU.  --scale multiplies every run's length.
"""
import argparse
import csv
import io
import json
import math
import os
import subprocess
import sys
import time

VARIANTS = [  # name, global options, what it is
    ("fo_dil", ["--hardcore", "first-order", "--density", "dilute"], "paper (first order, dilute)"),
    ("ex_dil", ["--hardcore", "exact", "--density", "dilute"], "hard core exact in e, dilute"),
    ("fo_ens", ["--hardcore", "first-order", "--density", "enskog"], "first order, Enskog"),
    ("ex_ens", ["--hardcore", "exact", "--density", "enskog"], "hard core exact in e, Enskog"),
]
QUANTITIES = ["T", "eta", "eta_k", "dT", "Pk_ratio"]
T_HS = 1e10  # where the square-well theory is hard spheres to 1e-10


def cli(exe, args):
    r = subprocess.run([exe, "--format", "json"] + args, capture_output=True, text=True)
    if r.returncode != 0:
        return None, r.stderr.strip()
    return json.loads(r.stdout), None


def gammadot_c(exe, e, phi):
    d, err = cli(exe, ["--e", repr(e), "--phi", repr(phi), "critical"])
    if d is None:
        sys.exit("atlas: critical point at e=%g phi=%g: %s" % (e, phi, err))
    return d["gammadot_c"]


def theory_row(exe, e, phi, eps, g):
    """Every variant's T, eta, eta_k, dT, P^k/P at shear rate g (None where none)."""
    out = {}
    base = ["--e", repr(e), "--phi", repr(phi)]
    for name, opts, _ in VARIANTS:
        if eps == 0:
            d, _ = cli(exe, base + opts + ["enskog", "--T", repr(T_HS)])
            if d is not None:  # rescale the hard-sphere state to g
                s = g / d["gammadot"]
                d = dict(T=d["T"] * s * s, eta=d["eta"] * s, eta_k=d["eta_k"] * s,
                         dT=d["dT"] * s * s, p_k=d["p_k"], p=d["p"])
        else:
            d, _ = cli(exe, base + opts + ["enskog", "--gammadot", repr(g)])
        for q in QUANTITIES:
            if d is None:
                out[name + "_" + q] = None
            elif q == "Pk_ratio":
                out[name + "_" + q] = d["p_k"] / d["p"]
            else:
                out[name + "_" + q] = d[q]
    b, _ = cli(exe, base + ["bagnold", "--gammadot", repr(g)])
    for q in QUANTITIES:
        out["bagnold_" + q] = None
    if b is not None:
        out.update(bagnold_T=b["T"], bagnold_eta=b["eta"], bagnold_eta_k=b["eta"],
                   bagnold_dT=b["dT"], bagnold_Pk_ratio=1.0)
    return out


def md_row(exe, e, phi, eps, g, T0, seeds, jobs, t_run, cells):
    args = ["--e", repr(e), "--phi", repr(phi), "md", "--eps", str(eps), "--gammadot", repr(g),
            "--T0", repr(T0), "--time", repr(t_run), "--seeds", str(seeds), "--jobs", str(jobs),
            "--cells", str(cells)]
    t0 = time.time()
    d, err = cli(exe, args)
    wall = time.time() - t0
    if d is None:
        return {"md_status": "failed: " + err, "md_wall_s": wall}
    summ = {r["field"]: r for r in d["summary"]}
    row = {"md_status": "ok", "md_wall_s": wall, "N": d["N"], "discard_used": d["discard_used"]}
    for q in QUANTITIES:
        r = summ.get(q)
        row["md_" + q] = r["value"] if r else None
        # the ensemble's calibrated error, null when md says it is not converged
        row["md_" + q + "_err"] = r["err"] if r and r.get("converged") else None
    return row


def plan(subset, exe):
    """The state points: (e, phi, eps, gammadot, gammadot/gammadot_c or None)."""
    pts = []
    es = [0.99, 0.9, 0.7]
    phis = {"quick": [0.01], "dense": [0.05], "full": [0.01, 0.05]}[subset]
    for phi in phis:
        for e in es:
            # hard spheres: one rate (every rate is the same state rescaled), at T_B ~ 600
            cT = 5 * math.pi * (2 + e) / (432 * (1 - e) * (1 + e) ** 2 * (3 - e) ** 2) / phi ** 2
            T_target = 100.0 if e == 0.99 else 600.0
            pts.append((e, phi, 0, math.sqrt(T_target / cT), None))
            if subset == "dense":  # hard spheres only: the Enskog corrections at their largest
                continue
            gc = gammadot_c(exe, e, phi)
            ks = {"quick": {0.99: [10], 0.9: [2, 10], 0.7: [2, 10]},
                  "full": {x: [1.2, 2, 5, 10, 20, 50] for x in es}}[subset][e]
            for k in ks:
                pts.append((e, phi, 1, k * gc, k))
    return pts


def run_length(exe, e, phi, g, scale):
    """At least 40 cooling times 1/zeta of the Bagnold state, at least 100 t0, at most 3000."""
    b, _ = cli(exe, ["--e", repr(e), "--phi", repr(phi), "bagnold", "--gammadot", repr(g)])
    nstar = 6 * phi / math.pi
    omega = 16.0 / 5 * nstar * math.sqrt(math.pi * b["T"])
    zeta = 5.0 / 12 * (1 - e * e) * omega
    return b["T"], min(3000.0, max(100.0, 40 / zeta)) * scale


def fmt(x, digits=4):
    if x is None:
        return "null"
    if isinstance(x, float):
        return "%.*g" % (digits, x)
    return str(x)


def deviation(th, md, err):
    """(th/md - 1) in %, and its significance in MD sigmas (None without a calibrated error)."""
    if th is None or md is None:
        return None, None
    dev = th / md - 1
    sig = (th - md) / err if err else None
    return dev, sig


def table(rows):
    lines = ["| eps | e | phi | gammadot | /gammadot_c | seeds x t0 | MD T | MD eta | MD eta_k | MD dT | MD P^k/P |"
             + "".join(" %s T, eta |" % v[0] for v in VARIANTS) + " Bagnold T, eta |",
             "|" + "---|" * (11 + len(VARIANTS) + 1)]
    for r in rows:
        cells = [str(r["eps"]), fmt(r["e"]), fmt(r["phi"]), fmt(r["gammadot"]),
                 fmt(r["gammadot_over_c"]) if r["gammadot_over_c"] else "(any)",
                 "%d x %g" % (r["seeds"], r["time"])]
        for q in QUANTITIES:
            v, er = r.get("md_" + q), r.get("md_" + q + "_err")
            cells.append("%s +- %s" % (fmt(v, 5), fmt(er, 2)) if v is not None else "failed")
        for name in [v[0] for v in VARIANTS] + ["bagnold"]:
            parts = []
            for q in ("T", "eta"):
                dev, sig = deviation(r.get(name + "_" + q), r.get("md_" + q), r.get("md_" + q + "_err"))
                if dev is None:
                    parts.append("none")
                else:
                    parts.append("%+.1f %%%s" % (100 * dev, " (%+.0f s)" % sig if sig is not None else " (no err)"))
            cells.append(", ".join(parts))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def svg(rows, q, path):
    """theory/MD - 1 for quantity q, one column per state point, a marker per variant."""
    W, H, L, R, T, B = 900, 420, 70, 170, 20, 90
    pts = [r for r in rows if r.get("md_" + q)]
    names = [v[0] for v in VARIANTS] + ["bagnold"]
    colours = ["#1f77b4", "#2ca02c", "#ff7f0e", "#d62728", "#7f7f7f"]
    vals = [abs(r.get(n + "_" + q) / r["md_" + q] - 1) for r in pts for n in names
            if r.get(n + "_" + q) is not None]
    ymax = max([0.02] + vals) * 1.1
    def X(i): return L + (i + 0.5) * (W - L - R) / max(1, len(pts))
    def Y(v): return T + (H - T - B) * (0.5 - v / (2 * ymax))
    o = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="11">' % (W, H),
         '<rect width="100%" height="100%" fill="white"/>',
         '<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="black"/>' % (L, Y(0), W - R, Y(0)),
         '<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (L, T, L, H - B)]
    for f in (-1, -0.5, 0.5, 1):
        v = f * ymax / 1.1
        o.append('<text x="%d" y="%.1f" text-anchor="end">%+.1f %%</text>' % (L - 4, Y(v) + 4, 100 * v))
        o.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (L, Y(v), W - R, Y(v)))
    o.append('<text x="12" y="%d" transform="rotate(-90 12 %d)">%s theory / MD - 1</text>' % ((H - B) // 2, (H - B) // 2, q))
    for i, r in enumerate(pts):
        err = r.get("md_" + q + "_err")
        if err:
            e = err / r["md_" + q]
            o.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="black" stroke-width="6" opacity="0.3"/>'
                     % (X(i), Y(-e), X(i), Y(e)))
        for k, n in enumerate(names):
            v = r.get(n + "_" + q)
            if v is not None:
                o.append('<circle cx="%.1f" cy="%.1f" r="4" fill="%s"/>' % (X(i) + 6 * (k - 2), Y(v / r["md_" + q] - 1), colours[k]))
        lab = "eps%d e%g %s" % (r["eps"], r["e"], ("%gc" % r["gammadot_over_c"]) if r["gammadot_over_c"] else "HS")
        o.append('<text x="%.1f" y="%d" transform="rotate(60 %.1f %d)">%s</text>' % (X(i), H - B + 12, X(i), H - B + 12, lab))
    for k, n in enumerate(names):
        o.append('<circle cx="%d" cy="%d" r="4" fill="%s"/><text x="%d" y="%d">%s</text>'
                 % (W - R + 12, T + 14 + 16 * k, colours[k], W - R + 20, T + 18 + 16 * k, n))
    o.append('<text x="%d" y="%d">grey: MD error (68 %%)</text>' % (W - R + 8, T + 18 + 16 * len(names)))
    o.append("</svg>")
    write(path, "\n".join(o) + "\n")


# the columns of a row that are the state point and its MD run, not theory
MD_KEYS = ("eps", "e", "phi", "gammadot", "gammadot_over_c", "seeds", "time", "N", "discard_used")


def read_csv(path):
    """The rows of an atlas CSV, each value as its type: int, float, str, or None if empty."""
    if not os.path.isfile(path):
        sys.exit("atlas: --md-from %s: no such file" % path)

    def val(x):
        if x == "":
            return None
        for t in (int, float):
            try:
                return t(x)
            except ValueError:
                pass
        return x
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2 or any(len(r) != len(rows[0]) for r in rows[1:]):
        sys.exit("atlas: --md-from %s: need a header and rows of as many columns (an atlas CSV)"
                 % path)
    out = [dict(zip(rows[0], map(val, r))) for r in rows[1:]]
    # the state point and the MD means the theory is set beside: each in
    # its range, or the rows are refused (a gammadot of -1 gave negative
    # viscosities, 1e300 inf, md_T = 0 a traceback after the table)
    def ok(v, lo, hi):
        return isinstance(v, (int, float)) and math.isfinite(v) and lo < v <= hi
    for i, r in enumerate(out, 2):
        bad = [k for k, lo, hi in (("e", 0, 1), ("phi", 0, 0.5), ("gammadot", 0, 1e150))
               if not ok(r.get(k), lo, hi)]
        bad += [] if r.get("eps") in (0, 1) else ["eps"]
        bad += [k for k in ("md_T", "md_eta") if r.get(k) is not None and not ok(r[k], 0, 1e300)]
        # every error >= 0 and finite where given (-0.26 flipped the sigmas'
        # signs, nan and inf were printed), the run's size a number
        bad += [k for k, v in r.items() if k.endswith("_err") and v is not None
                and not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0)]
        bad += [k for k, lo, hi in (("seeds", 1, 1e6), ("time", 0, 1e300)) if not ok(r.get(k), lo, hi)]
        g = r.get("gammadot_over_c")
        bad += [] if g is None or ok(g, 0, 1e300) else ["gammadot_over_c"]
        if bad:
            sys.exit("atlas: --md-from %s:%d: %s out of range (%s)"
                     % (path, i, ", ".join(bad), ", ".join("%s = %r" % (k, r.get(k)) for k in bad)))
    return out


def write(path, text):
    tmp = path + ".part"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cli", default="build/sqwell")
    ap.add_argument("--out", default="build/atlas")
    ap.add_argument("--subset", choices=["quick", "dense", "full"], default="quick")
    ap.add_argument("--marker", default="atlas", help="the table goes between <!-- M:begin --> and <!-- M:end -->")
    ap.add_argument("--seeds", type=int, default=4)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--cells", type=int, default=7)
    ap.add_argument("--scale", type=float, default=1.0)
    ap.add_argument("--table", default=None)
    ap.add_argument("--md-from", default=None, metavar="CSV",
                    help="take the MD columns from an atlas CSV written before (data/atlas_*.csv) and "
                         "compute only the theory: the table again after a change of the theory")
    a = ap.parse_args()
    if not (a.seeds >= 2 and a.jobs >= 1 and 1 <= a.cells <= 20 and 0 < a.scale <= 100):
        sys.exit("atlas: need --seeds >= 2, --jobs >= 1, 1 <= --cells <= 20, 0 < --scale <= 100")
    os.makedirs(a.out, exist_ok=True)
    rows = []
    pts = [] if a.md_from else plan(a.subset, a.cli)
    for r in read_csv(a.md_from) if a.md_from else []:
        r = {k: v for k, v in r.items() if k in MD_KEYS or k.startswith("md_")}
        r.update(theory_row(a.cli, r["e"], r["phi"], r["eps"], r["gammadot"]))
        rows.append(r)
    for i, (e, phi, eps, g, k) in enumerate(pts):
        T0, t_run = run_length(a.cli, e, phi, g, a.scale)
        r = dict(eps=eps, e=e, phi=phi, gammadot=g, gammadot_over_c=k, seeds=a.seeds, time=t_run)
        r.update(md_row(a.cli, e, phi, eps, g, T0, a.seeds, a.jobs, t_run, a.cells))
        r.update(theory_row(a.cli, e, phi, eps, g))
        rows.append(r)
        print("atlas: %d/%d eps=%d e=%g phi=%g gammadot=%.4g: MD T = %s +- %s (%.0f s)"
              % (i + 1, len(pts), eps, e, phi, g, fmt(r.get("md_T"), 6), fmt(r.get("md_T_err"), 2),
                 r["md_wall_s"]), file=sys.stderr, flush=True)
    keys = list(rows[0].keys())
    for r in rows:
        keys += [k for k in r if k not in keys]
    # csv quotes a field with a comma (an md_status message), so it reads back
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(keys)
    for r in rows:
        w.writerow(["" if r.get(k) is None else repr(r[k]) if isinstance(r[k], float) else str(r[k])
                    for k in keys])
    # the figures first: a failure there leaves no table that looks complete
    svg(rows, "T", os.path.join(a.out, "atlas_T.svg"))
    svg(rows, "eta", os.path.join(a.out, "atlas_eta.svg"))
    tab = table(rows)
    write(os.path.join(a.out, "table.md"), tab)
    write(os.path.join(a.out, "atlas.csv"), buf.getvalue())
    if a.table:
        text = open(a.table).read()
        b, e = "<!-- %s:begin -->\n" % a.marker, "<!-- %s:end -->" % a.marker
        i, j = text.index(b) + len(b), text.index(e)
        write(a.table, text[:i] + tab + text[j:])
    print("atlas: wrote %s/atlas.csv, table.md, atlas_T.svg, atlas_eta.svg" % a.out, file=sys.stderr)


if __name__ == "__main__":
    main()
