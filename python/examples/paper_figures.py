# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's two kinetic-theory figures from Python: temperature and
viscosity against shear rate, each branch of the flow curve with the
hard-sphere (Bagnold) reference, at the paper's parameters or at yours.

    PYTHONPATH=python /usr/bin/python3 python/examples/paper_figures.py [--e E] [--lambda L] [--phi PHI] [OUTDIR]

Needs numpy and matplotlib for this interpreter: Debian's /usr/bin/python3
with python3-numpy and python3-matplotlib (make deps EXTRA_DEPS=python-figures).
Writes OUTDIR/temperature.png and OUTDIR/viscosity.png (default
build/figures/python, or build/figures/python/e<E>_lambda<L>_phi<PHI> away
from the paper's e = 0.99, lambda = 1.5, phi = 0.01)."""
import argparse, os, sys

try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FormatStrFormatter, LogLocator
except ModuleNotFoundError as exc:
    sys.exit("%s: %s for %s; Debian's /usr/bin/python3 has it with python3-numpy and "
             "python3-matplotlib (make deps EXTRA_DEPS=python-figures):\n"
             "    PYTHONPATH=python /usr/bin/python3 %s" % (sys.argv[0], exc, sys.executable, " ".join(sys.argv)))
import sqwell

ap = argparse.ArgumentParser(description="temperature and viscosity against shear rate")
ap.add_argument("--e", type=float, default=0.99, help="restitution coefficient (0.99)")
ap.add_argument("--lambda", dest="lambda_", type=float, default=1.5, help="well range / diameter (1.5)")
ap.add_argument("--phi", type=float, default=0.01, help="packing fraction (0.01)")
ap.add_argument("outdir", nargs="?", help="output folder")
a = ap.parse_args()
paper = (a.e, a.lambda_, a.phi) == (0.99, 1.5, 0.01)
out = a.outdir or ("build/figures/python" if paper else
                   "build/figures/python/e%g_lambda%g_phi%g" % (a.e, a.lambda_, a.phi))
os.makedirs(out, exist_ok=True)
try:
    m = sqwell.Model(e=a.e, lambda_=a.lambda_, phi=a.phi)
    c = m.critical_point()
except sqwell.SqwellError as exc:                                    # a bad parameter, by name
    sys.exit("%s: %s" % (sys.argv[0], exc))
fc = m.flow_curve(np.geomspace(c.T_lb * 1.0005, 3000, 600))         # one C call
fc = fc[fc["exists"]]
rates = np.geomspace(0.66 * c.gammadot_c, 25 * c.gammadot_c, 40)
bagnold = [m.bagnold(g) for g in rates]                               # hard spheres
params = "e = %g, λ = %g, φ = %g" % (a.e, a.lambda_, a.phi)
for name, field, label in [("temperature", "T", "temperature $T^* = T/\\varepsilon$"),
                           ("viscosity", "eta", "viscosity $\\eta^* = \\eta d^2/(m\\varepsilon)^{1/2}$")]:
    fig, ax = plt.subplots(figsize=(7, 5.5))
    for stable, style, color in [(True, "-", "#1f5fbf"), (False, "--", "#c0392b")]:
        s = fc[fc["stable"] == stable]
        ax.loglog(s["gammadot"], s[field], style, color=color,
                  label="upper branch (stable)" if stable else "lower branch (unstable)")
    ax.loglog(rates, [getattr(b, field) for b in bagnold], "k:", label="Bagnold (hard spheres)")
    ax.axvspan(rates[0], c.gammadot_c, color="0.9", zorder=0)
    ax.axvline(c.gammadot_c, color="grey", lw=0.8, label="$\\dot\\gamma^*_c$ = %.4f" % c.gammadot_c)
    ax.set(xlim=(rates[0], rates[-1]), xlabel="shear rate $\\dot\\gamma^* = \\dot\\gamma (md^2/\\varepsilon)^{1/2}$",
           ylabel=label, title="%s against shear rate (%s)" % (name.capitalize(), params))
    ax.xaxis.set_major_locator(LogLocator(subs=(1, 2, 5)))          # 1-2-5 on every decade
    ax.xaxis.set_major_formatter(FormatStrFormatter("%g"))
    ax.xaxis.set_minor_formatter(FormatStrFormatter(""))
    # the lowest decade labelled (eta's lower branch falls without bound: from 1e-3)
    ax.set_ylim(bottom=1e-3 if field == "eta" else 10 ** np.floor(np.log10(fc[field].min())))
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, frameon=False)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".png"), dpi=120)
    print(os.path.join(out, name + ".png"))
