#!/usr/bin/python3
"""Plots c(z) and c0(z) from one or more run.h5 files (log-log): scripts/plot_cz.py OUT.png RUN.h5 [LABEL] ..."""
import sys
import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

out, args = sys.argv[1], sys.argv[2:]
fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
for k in range(0, len(args), 2):
    path, label = args[k], args[k + 1] if k + 1 < len(args) else args[k]
    with h5py.File(path, "r") as f:
        z = f["observables/c_of_z/depth"][:]
        c = f["observables/c_of_z/c"][:]
        c0 = f["observables/c_of_z/c0"][:]
    line, = ax.loglog(z, c, "o", ms=4, label=f"{label}: measured c(z)")
    ax.loglog(z, c0, "-", color=line.get_color(), lw=1, label=f"{label}: analytic c0(z)")
ax.set_xlabel("depth z (grains or rows below the surface)")
ax.set_ylabel("pulse speed c (grains or rows per unit time)")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out)
