# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's two kinetic-theory figures from Python: temperature and
viscosity against shear rate (e = 0.99, lambda = 1.5, phi = 0.01), each
branch of the flow curve with the hard-sphere (Bagnold) reference.

    PYTHONPATH=python python3 python/examples/paper_figures.py [OUTDIR]

Needs python3-matplotlib (make deps EXTRA_DEPS=python-figures); writes
OUTDIR/temperature.png and OUTDIR/viscosity.png (default build/figures/python)."""
import os, sys
import matplotlib; matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import sqwell

out = sys.argv[1] if len(sys.argv) > 1 else "build/figures/python"
os.makedirs(out, exist_ok=True)
m = sqwell.Model(e=0.99, lambda_=1.5, phi=0.01)
c = m.critical_point()
fc = m.flow_curve(np.geomspace(c.T_lb * 1.0005, 3000, 600))   # one C call
fc = fc[fc["exists"]]
rates = np.geomspace(0.015, 0.6, 40)
bagnold = [m.bagnold(g) for g in rates]                          # hard spheres
for name, field, label in [("temperature", "T", "T* = T/ε"), ("viscosity", "eta", "η*")]:
    fig, ax = plt.subplots(figsize=(7, 5))
    for stable, style in [(True, "-"), (False, "--")]:
        s = fc[fc["stable"] == stable]
        ax.loglog(s["gammadot"], s[field], style, label="stable" if stable else "unstable")
    ax.loglog(rates, [getattr(b, field) for b in bagnold], "k:", label="Bagnold (hard spheres)")
    ax.axvline(c.gammadot_c, color="grey", lw=0.8, label="γ̇*_c = %.4f" % c.gammadot_c)
    ax.set(xlim=(0.015, 0.6), xlabel="shear rate γ̇*", ylabel=label, title=name)
    ax.legend()
    fig.savefig(os.path.join(out, name + ".png"), dpi=120)
