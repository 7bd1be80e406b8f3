#!/usr/bin/env python3
"""The figures of `csef experiment table1` on the 4-DoF upper limb, from the CSV files in DIR:
fig_4dof_hand_paths.png  the named cases' 3-D hand paths (task frame, m), one panel per
                         planner, coloured by the analytic CSEF f_e, start and target marked;
fig_4dof_f_e.png         f_e along each path over normalised time t / T, one panel per case,
                         one line per planner.

usage: plot_table1_4dof.py DIR   (reads paths.csv and cases.csv)
   or: plot_table1_4dof.py PATHS.csv CASES.csv HAND_PATHS.png F_E.png
       (every file named, as `csef experiment` calls it on its staged outputs)"""
import os
import sys

from csef_plot import fail, pyplot, read_csv

PLANNERS = ("csef", "tsef", "ptp")
NAMES = {"csef": "CSEF planner", "tsef": "TSEF planner (A*)", "ptp": "PTP (min-jerk line)"}
STYLE = {"csef": dict(color="tab:red", ls="-", lw=2.0),
         "tsef": dict(color="tab:blue", ls="--", lw=1.8),
         "ptp": dict(color="0.15", ls=":", lw=1.8)}
F_E = "CSEF f_e (rad, weighted)"


def rows(paths, case, planner):
    return [i for i, (c, p) in enumerate(zip(paths["case"], paths["planner"]))
            if c == case and p == planner]


def hand_paths(plt, paths, cases, names, labels, out):
    import numpy as np
    from matplotlib.colors import Normalize
    from mpl_toolkits.mplot3d.art3d import Line3DCollection
    f_e = paths["f_e_csef"]
    norm = Normalize(vmin=float(np.min(f_e)), vmax=float(np.max(f_e)))
    fig = plt.figure(figsize=(6.0 * len(PLANNERS), 6.0))
    collection = None
    for n, planner in enumerate(PLANNERS):
        ax = fig.add_subplot(1, len(PLANNERS), n + 1, projection="3d")
        for name in names:
            sel = rows(paths, name, planner)
            if not sel:
                continue
            xyz = np.column_stack([paths[a][sel] for a in ("x", "y", "z")])
            if len(sel) > 1:
                segments = np.stack([xyz[:-1], xyz[1:]], axis=1)
                collection = Line3DCollection(segments, cmap="viridis", norm=norm, lw=2.5)
                collection.set_array(0.5 * (f_e[sel][:-1] + f_e[sel][1:]))
                ax.add_collection3d(collection)
            target = cases["target"][name]
            ax.text(*xyz[0], "  (%s)" % name, fontsize=9)
            ax.text(*target, "  (%s)" % name, fontsize=9, color="purple")
            ax.scatter(*xyz[0], color="limegreen", s=60, edgecolors="k", depthshade=False,
                       label="start" if name == names[0] else None)
            ax.scatter(*target, color="purple", marker="*", s=140, edgecolors="k",
                       depthshade=False, label="target" if name == names[0] else None)
        everything = np.vstack([np.column_stack([paths[a] for a in ("x", "y", "z")]),
                                np.array([cases["target"][n] for n in names])])
        lo, hi = everything.min(axis=0), everything.max(axis=0)
        for i, setter in enumerate((ax.set_xlim, ax.set_ylim, ax.set_zlim)):
            pad = 0.05 * max(hi[i] - lo[i], 1e-3)
            setter(lo[i] - pad, hi[i] + pad)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_zlabel("z (m)")
        ax.set_title(NAMES[planner])
        ax.legend(loc="upper left", fontsize=8)
    if collection is not None:
        fig.colorbar(collection, ax=fig.axes, shrink=0.6, pad=0.02, label=F_E)
    cases_text = "; ".join("(%s) %s" % (n, labels.get(n, "")) for n in names)
    fig.suptitle("Hand paths of the 4-DoF cases (task frame, m), coloured by the analytic CSEF "
                 "f_e\n" + cases_text, fontsize=10)
    fig.savefig(out, dpi=90, format="png")


def f_e_profiles(plt, paths, names, labels, out):
    import numpy as np
    fig, axes = plt.subplots(1, len(names), figsize=(5.0 * len(names), 4.2), squeeze=False)
    for ax, name in zip(axes[0], names):
        for planner in PLANNERS:
            sel = rows(paths, name, planner)
            if not sel:
                continue
            t = paths["t"][sel]
            tau = t / t[-1] if t[-1] > 0 else np.linspace(0.0, 1.0, len(sel))
            ax.plot(tau, paths["f_e_csef"][sel], label=NAMES[planner], **STYLE[planner])
        ax.set_title("(%s) %s" % (name, labels.get(name, "")))
        ax.set_xlabel("normalised time t / T (1)")
        ax.set_ylabel(F_E)
        ax.set_xlim(0.0, 1.0)
        ax.set_ylim(bottom=0.0)
        ax.grid(alpha=0.3)
    axes[0][0].legend(loc="best", fontsize=8)
    fig.suptitle("f_e along the path (analytic CSEF at each waypoint's posture)")
    fig.tight_layout()
    fig.savefig(out, dpi=90, format="png")


def main(argv):
    if len(argv) == 2:
        names = ("paths.csv", "cases.csv", "fig_4dof_hand_paths.png", "fig_4dof_f_e.png")
        files = [os.path.join(argv[1], n) for n in names]
    elif len(argv) == 5:
        files = argv[1:5]
    else:
        fail("usage: plot_table1_4dof.py DIR, or the two CSVs and the two PNGs")
    plt = pyplot()
    paths = read_csv(files[0])
    cases = read_csv(files[1])
    for column in ("case", "planner", "t", "x", "y", "z", "f_e_csef"):
        if column not in paths:
            fail("%s: no column '%s' (not a 4-DoF experiment?)" % (files[0],
                                                                  column))
    if len(paths["t"]) == 0:
        fail("%s: no waypoints" % files[0])
    names = list(dict.fromkeys(paths["case"]))
    labels = {c: l.strip('"') for c, l in zip(cases["case"], cases["label"])}
    cases["target"] = {c: (x, y, z) for c, x, y, z in
                       zip(cases["case"], cases["target_x"], cases["target_y"], cases["target_z"])}
    hand_paths(plt, paths, cases, names, labels, files[2])
    f_e_profiles(plt, paths, names, labels, files[3])


if __name__ == "__main__":
    main(sys.argv)
