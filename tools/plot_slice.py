#!/usr/bin/env python3
"""Figure of a field slice (csef slice): the value over two axes with a colour bar, Omega
(value <= 0) white, unreachable task-space points grey, iso-lines every 0.25 rad.

usage: plot_slice.py SLICE.csv OUT.png XLABEL YLABEL BARLABEL CUT TITLE
SLICE.csv has the columns <x>, <y>, value, g_<x>, g_<y>, status (csef slice --csv); values
above CUT (>= 0) are unreachable (interpolated with the TSEF penalty); CUT < 0: none."""
import sys
import textwrap

from csef_plot import fail, pyplot, read_csv


def main(argv):
    if len(argv) != 8:
        fail("usage: plot_slice.py SLICE.csv OUT.png XLABEL YLABEL BARLABEL CUT TITLE")
    path, out, xlabel, ylabel, barlabel, cut, title = argv[1:8]
    cut = float(cut)
    plt = pyplot()
    import numpy as np
    c = read_csv(path)
    names = list(c.keys())
    x, y, v = c[names[0]], c[names[1]], c["value"]
    xs, ys = np.unique(x), np.unique(y)
    if len(xs) * len(ys) != len(v):
        fail("%s: not a regular slice (%d x %d axis values, %d rows)" % (path, len(xs), len(ys), len(v)))
    grid = np.full((len(ys), len(xs)), np.nan)
    grid[np.searchsorted(ys, y), np.searchsorted(xs, x)] = v
    unreachable = grid > cut if cut >= 0 else np.zeros_like(grid, dtype=bool)
    shown = np.where(unreachable, np.nan, grid)
    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    cmap = plt.get_cmap("viridis").copy()
    cmap.set_bad("0.63")  # unreachable: grey
    im = ax.pcolormesh(xs, ys, np.ma.masked_invalid(shown), cmap=cmap, shading="auto")
    inside = np.where(shown <= 0, 1.0, np.nan)
    if np.any(inside == 1.0):
        ax.contourf(xs, ys, inside, levels=[0.5, 1.5], colors="white")
    top = np.nanmax(shown) if np.any(np.isfinite(shown)) else 0.0
    if top > 0.25:
        ax.contour(xs, ys, shown, levels=np.arange(0.25, top, 0.25), colors="k",
                   linewidths=0.4, alpha=0.6)
    fig.colorbar(im, ax=ax, label=barlabel + "; white: Omega, grey: unreachable")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title("\n".join(textwrap.wrap(title, 70)), fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=100, format="png")


if __name__ == "__main__":
    main(sys.argv)
