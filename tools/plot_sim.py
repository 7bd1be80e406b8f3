#!/usr/bin/env python3
"""The figures of `csef simulate`, from its CSV files:
sim_scores.png      RULA surrogate of the executed human posture over time, per trial;
sim_score_bands.png per subject, the mean +- sd over its trials of the surrogate against the
                    time after the onset (the start delay removed), both methods, one common
                    y axis;
sim_rmse.png        RMSE between each method's planned and executed human joints, per subject
                    (and arm) and joint, mean +- sd over the trials;
sim_hand_paths.png  3-D hand paths of every trial and method, start and end marked, in the
                    frame the trial logs name in their "frame" attribute: the robot base
                    frame for guidance and drilling, the world frame of the two Pandas for
                    co-carrying;
sim_activation.png  mean muscle activation (static optimisation) of the paper's five muscles,
                    per subject (and arm) and method, mean +- sd over the trials.

usage: plot_sim.py SUMMARY.csv SERIES.csv DIR"""
import os
import sys

from csef_plot import fail, pyplot, read_csv

STYLE = {"csef": dict(color="tab:red", ls="-", lw=1.6, label="CSEF planner"),
         "ptp": dict(color="0.15", ls=":", lw=1.6, label="PTP (min-jerk line)"),
         "csef_online": dict(color="tab:blue", ls="--", lw=1.4, label="CSEF online")}


def main():
    if len(sys.argv) != 4:
        fail(__doc__.strip().splitlines()[-1])
    import numpy as np
    plt = pyplot()
    summary, series, out = read_csv(sys.argv[1]), read_csv(sys.argv[2]), sys.argv[3]
    trials = list(dict.fromkeys(series["trial"]))
    method = np.array(series["method"])
    trial = np.array(series["trial"])
    # The methods that ran, drawn in this order (PTP under the others).
    methods = [m for m in ("ptp", "csef", "csef_online") if (method == m).any()]

    # Score over time.
    n = len(trials)
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 2.8 * rows), squeeze=False)
    for ax, name in zip(axes.flat, trials):
        for m in methods:
            sel = (trial == name) & (method == m)
            if sel.any():
                ax.plot(series["time"][sel], series["surrogate"][sel], **STYLE[m])
        ax.set_title(name, fontsize=9)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("RULA surrogate")
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "sim_scores.png"), dpi=110)
    plt.close(fig)

    # Score bands per subject: mean +- sd over the trials at the common sample times (every
    # trial of a method logs the same ticks from its onset when the plans share a duration).
    subject = np.array(series["subject"])
    onset = series["time_after_onset"]
    subjects = list(dict.fromkeys(series["subject"]))
    fig, axes = plt.subplots(1, len(subjects), figsize=(4.0 * len(subjects), 3.2), sharey=True,
                             squeeze=False)
    for ax, s in zip(axes[0], subjects):
        for m in methods:
            curves = []
            for name in dict.fromkeys(trial[(subject == s) & (method == m)]):
                sel = (trial == name) & (method == m) & (onset >= -1e-9)
                curves.append((onset[sel], series["surrogate"][sel]))
            if not curves:
                continue
            n = min(len(c[0]) for c in curves)
            x = curves[0][0][:n]
            y = np.array([c[1][:n] for c in curves])
            mean, sd = y.mean(axis=0), y.std(axis=0)
            ax.plot(x, mean, **STYLE[m])
            ax.fill_between(x, mean - sd, mean + sd, color=STYLE[m]["color"], alpha=0.2, lw=0)
        ax.set_title("%s (%d curves per method: trials, or trial arms)" % (s, len(curves)),
                     fontsize=9)
        ax.set_xlabel("time after the onset (s)")
    axes[0][0].set_ylabel("RULA surrogate (mean +- sd)")
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "sim_score_bands.png"), dpi=110)
    plt.close(fig)

    # RMSE bars: per subject (and arm), per joint, per method; mean +- sd over the trials.
    sm = np.array(summary["method"])
    group = np.array(summary["subject"], dtype=object)
    if "arm" in summary:
        group = np.array([f"{s} {a} arm" for s, a in zip(summary["subject"], summary["arm"])],
                         dtype=object)
    panels = list(dict.fromkeys(group))
    fig, axes = plt.subplots(1, len(panels), figsize=(3.6 * len(panels), 3.4), squeeze=False,
                             sharey=True)
    width = 0.76 / max(len(methods), 1)
    for ax, g in zip(axes[0], panels):
        for i, m in enumerate(methods):
            sel = (sm == m) & (group == g)
            if not sel.any():
                continue
            mean = [np.mean(summary["rmse_q%d" % j][sel]) for j in range(1, 5)]
            sd = [np.std(summary["rmse_q%d" % j][sel]) for j in range(1, 5)]
            ax.bar(np.arange(4) + (i - (len(methods) - 1) / 2) * width, mean, width, yerr=sd,
                   capsize=3, color=STYLE[m]["color"], alpha=0.8, label=STYLE[m]["label"])
        ax.set_xticks(range(4))
        ax.set_xticklabels(["q1\nabduction", "q2\nflexion", "q3\nrotation", "q4\nelbow"],
                           fontsize=8)
        ax.set_title(g, fontsize=9)
    axes[0][0].set_ylabel("RMSE, own plan vs executed (rad)")
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "sim_rmse.png"), dpi=110)
    plt.close(fig)

    # 3-D hand paths.
    fig = plt.figure(figsize=(6.4, 5.6))
    ax = fig.add_subplot(projection="3d")
    for name in trials:
        for m in methods:
            sel = (trial == name) & (method == m)
            if sel.any():
                st = dict(STYLE[m])
                if name != trials[0]:
                    st.pop("label")
                x, y, z = series["hand_x"][sel], series["hand_y"][sel], series["hand_z"][sel]
                ax.plot(x, y, z, **st)
                ax.scatter([x[0]], [y[0]], [z[0]], marker="o", s=14, color="tab:green",
                           label="start" if name == trials[0] and m == methods[0] else None)
                ax.scatter([x[-1]], [y[-1]], [z[-1]], marker="x", s=18, color=STYLE[m]["color"],
                           label="end (target)" if name == trials[0] and m == methods[0] else None)
    # The frame the logs name: co-carrying's world of the two Pandas, else the robot's base.
    frame = "world frame of the two Pandas" if "arm" in summary else "robot base frame"
    ax.set_title("hand paths, %s" % frame, fontsize=9)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "sim_hand_paths.png"), dpi=110)
    plt.close(fig)

    plot_activation(plt, np, summary, methods, out)


# The paper's muscles and their heads among the summary's mean_a_<muscle> columns.
MUSCLES = [("anterior\ndeltoid", ["DELT1"]), ("posterior\ndeltoid", ["DELT3"]),
           ("biceps", ["BIClong", "BICshort"]), ("triceps", ["TRIlong", "TRIlat", "TRImed"]),
           ("brachialis", ["BRA"])]


def plot_activation(plt, np, summary, methods, out):
    """Bars like the paper's Figs. 8-9: one panel per subject (and arm), a group of bars per
    muscle, one bar per method; mean +- sd over the trials of each trial's time-mean."""
    if "mean_a_DELT1" not in summary:
        return
    group = np.array(summary["subject"], dtype=object)
    if "arm" in summary:
        group = np.array([f"{s} {a} arm" for s, a in zip(summary["subject"], summary["arm"])],
                         dtype=object)
    panels = list(dict.fromkeys(group))
    sm = np.array(summary["method"])
    fig, axes = plt.subplots(1, len(panels), figsize=(3.6 * len(panels), 3.4), squeeze=False,
                             sharey=True)
    width = 0.76 / max(len(methods), 1)
    for ax, panel in zip(axes.flat, panels):
        for i, m in enumerate(methods):
            sel = (group == panel) & (sm == m)
            if not sel.any():
                continue
            per = [np.mean([summary["mean_a_" + h][sel] for h in heads], axis=0)
                   for _, heads in MUSCLES]
            ax.bar(np.arange(len(MUSCLES)) + (i - (len(methods) - 1) / 2) * width,
                   [np.mean(v) for v in per], width,
                   yerr=[np.std(v, ddof=1) if len(v) > 1 else 0.0 for v in per], capsize=3,
                   color=STYLE[m]["color"], alpha=0.8, label=STYLE[m]["label"])
        ax.set_title(panel, fontsize=9)
        ax.set_xticks(range(len(MUSCLES)))
        ax.set_xticklabels([name for name, _ in MUSCLES], fontsize=8)
        ax.set_ylim(0, 1)
    axes.flat[0].set_ylabel("mean activation over the motion (0..1)")
    axes.flat[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "sim_activation.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
