#!/usr/bin/env python3
"""The Fig. 5 figures of `csef experiment table1` (2-DoF arm), from the CSV files in DIR:
fig5_workspace.png  the four cases' hand paths over the TSEF F_e (task space, m);
fig5_joint_space.png the same paths' postures over the CSEF f_e (joint space, rad).

usage: plot_table1.py DIR   (reads tsef_field.csv, csef_field.csv, paths.csv, cases.csv)
   or: plot_table1.py TSEF_FIELD.csv CSEF_FIELD.csv PATHS.csv CASES.csv WORKSPACE.png JOINT.png
       (every file named, as `csef experiment` calls it on its staged outputs; PNG whatever
       the names end with)"""
import os
import sys

from csef_plot import fail, pyplot, read_csv

STYLE = {"csef": dict(color="tab:red", ls="-", lw=2.0, label="CSEF planner"),
         "tsef": dict(color="tab:blue", ls="--", lw=1.8, label="TSEF planner (A*)"),
         "ptp": dict(color="0.15", ls=":", lw=1.8, label="PTP (min-jerk line)")}


def grid(c, a, b):
    import numpy as np
    xs, ys = np.unique(c[a]), np.unique(c[b])
    v = c["value"].reshape(len(xs), len(ys))
    r = c["reachable"].reshape(len(xs), len(ys))
    return xs, ys, np.where(r > 0, v, np.nan)


def panels(plt, field, paths, cases, a, b, cols, unit, bar, title, out):
    import numpy as np
    xs, ys, v = grid(field, a, b)
    names = list(dict.fromkeys(cases["case"]))
    labels = dict(zip(cases["case"], cases["label"]))
    fig, axes = plt.subplots(1, len(names), figsize=(5.2 * len(names), 5.2), squeeze=False)
    for ax, name in zip(axes[0], names):
        im = ax.pcolormesh(xs, ys, v.T, cmap="viridis", shading="auto")
        if np.nanmax(v) > 0:
            ax.contour(xs, ys, v.T, levels=[1e-6], colors="white", linewidths=1.2)
        for planner in ("tsef", "ptp", "csef"):
            sel = [i for i, (cn, pn) in enumerate(zip(paths["case"], paths["planner"]))
                   if cn == name and pn == planner]
            if not sel:
                continue
            px, py = paths[cols[0]][sel], paths[cols[1]][sel]
            ax.plot(px, py, **STYLE[planner])
        sel = [i for i, cn in enumerate(paths["case"]) if cn == name]
        if sel:
            ax.plot(paths[cols[0]][sel[0]], paths[cols[1]][sel[0]], "o", color="limegreen",
                    ms=10, mec="k", label="start", zorder=5)
            last = [i for i in sel if paths["planner"][i] == "csef"] or sel
            ax.plot(paths[cols[0]][last[-1]], paths[cols[1]][last[-1]], "o", color="purple",
                    ms=10, mec="k", label="target", zorder=5)
        ax.set_title("(%s) %s" % (name, labels.get(name, "").strip('"')))
        ax.set_xlabel("%s (%s)" % (a, unit))
        ax.set_ylabel("%s (%s)" % (b, unit))
        ax.set_aspect("equal")
        fig.colorbar(im, ax=ax, shrink=0.8, label=bar)
    axes[0][0].legend(loc="lower left", fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=90, format="png")


def main(argv):
    if len(argv) == 2:
        names = ("tsef_field.csv", "csef_field.csv", "paths.csv", "cases.csv",
                 "fig5_workspace.png", "fig5_joint_space.png")
        files = [os.path.join(argv[1], n) for n in names]
    elif len(argv) == 7:
        files = argv[1:7]
    else:
        fail("usage: plot_table1.py DIR, or the four CSVs and the two PNGs")
    plt = pyplot()
    tsef, csef, paths, cases = (read_csv(f) for f in files[:4])
    panels(plt, tsef, paths, cases, "x", "y", ("x", "y"), "m",
           "TSEF F_e (rad, weighted; white line: F_e = 0)",
           "Hand paths over the TSEF (unreachable: blank)", files[4])
    panels(plt, csef, paths, cases, "q1", "q2", ("q1", "q2"), "rad",
           "CSEF f_e (rad, weighted; white line: boundary of Omega)",
           "Joint paths over the CSEF", files[5])


if __name__ == "__main__":
    main(sys.argv)
