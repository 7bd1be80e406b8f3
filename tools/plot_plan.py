#!/usr/bin/env python3
"""Figure of one planned path (csef plan): the hand path, the joints and f_e over time.

usage: plot_plan.py PATH.csv OUT.png DOF TASK_DIM TITLE
PATH.csv has the columns t, q1..qDOF, x, y[, z], f_e (m, rad, s)."""
import sys

from csef_plot import fail, pyplot, read_csv


def main(argv):
    if len(argv) != 6:
        fail("usage: plot_plan.py PATH.csv OUT.png DOF TASK_DIM TITLE")
    path, out, dof, task, title = argv[1], argv[2], int(argv[3]), int(argv[4]), argv[5]
    plt = pyplot()
    c = read_csv(path)
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    # Hand path: x-y in the plane of the 2-DoF arm, side view x-z for the upper limb.
    v = "y" if task == 2 else "z"
    ax[0].plot(c["x"], c[v], "-", color="tab:red", label="hand path")
    ax[0].plot(c["x"][:1], c[v][:1], "o", color="tab:green", ms=9, label="start")
    ax[0].plot(c["x"][-1:], c[v][-1:], "o", color="tab:purple", ms=9, label="end")
    ax[0].set_xlabel("x (m)")
    ax[0].set_ylabel("%s (m)" % v)
    ax[0].set_aspect("equal", adjustable="datalim")
    ax[0].set_title("hand path (task frame)")
    ax[0].legend()
    for j in range(1, dof + 1):
        ax[1].plot(c["t"], c["q%d" % j], label="q%d" % j)
    ax[1].set_xlabel("t (s)")
    ax[1].set_ylabel("joint angle (rad)")
    ax[1].set_title("joint path")
    ax[1].legend()
    ax[2].plot(c["t"], c["f_e"], color="tab:blue", label="f_e (planner's field)")
    ax[2].set_xlabel("t (s)")
    ax[2].set_ylabel("f_e (rad, weighted)")
    ax[2].set_title("ergonomic field along the path")
    ax[2].legend()
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=100, format="png")


if __name__ == "__main__":
    main(sys.argv)
