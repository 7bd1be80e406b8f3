#!/usr/bin/env python3
"""Figure of a sensitivity sweep (csef simulate --sensitivity): per parameter a panel with the
CSEF score reduction against PTP (%) and its 95 % interval per subject at each value, the
config's own value (base) first; refused points are marked at the top of their panel.

usage: plot_sensitivity.py SENSITIVITY.csv OUT.png"""
import sys

from csef_plot import fail, pyplot, read_csv


def main():
    if len(sys.argv) != 3:
        fail(__doc__.strip().splitlines()[-1])
    plt = pyplot()
    c = read_csv(sys.argv[1])
    params = list(c["parameter"])
    values = [str(v) for v in c["value"]]
    subjects = [s for s in dict.fromkeys(c["subject"]) if s != "all"]
    base = [i for i in range(len(params)) if int(c["base"][i]) == 1]
    names = [p for p in dict.fromkeys(params) if p != "base"]
    if not names:
        fail("%s: no sweep points" % sys.argv[1])
    fig, axes = plt.subplots(1, len(names), figsize=(3.0 * len(names), 3.6), sharey=True,
                             squeeze=False)
    colours = plt.get_cmap("tab10")
    for ax, name in zip(axes[0], names):
        rows = base + [i for i in range(len(params)) if params[i] == name]
        labels = list(dict.fromkeys("base" if i in base else values[i] for i in rows))
        xof = {i: labels.index("base" if i in base else values[i]) for i in rows}
        for i in rows:
            if str(c["refused"][i]):
                ax.annotate("refused", (xof[i], 0.97), xycoords=("data", "axes fraction"),
                            ha="center", va="top", fontsize=8, color="tab:red", rotation=90)
        for k, s in enumerate(subjects):
            xs, ys, lo, hi = [], [], [], []
            for i in rows:
                if c["subject"][i] != s or str(c["refused"][i]):
                    continue
                xs.append(xof[i] + 0.12 * (k - (len(subjects) - 1) / 2))
                ys.append(c["reduction_pct"][i])
                lo.append(c["reduction_pct"][i] - c["ci_low_pct"][i])
                hi.append(c["ci_high_pct"][i] - c["reduction_pct"][i])
            ax.errorbar(xs, ys, yerr=[lo, hi], fmt="o", ms=4, capsize=3, color=colours(k),
                        label=s)
        ax.set_xlim(-0.6, len(labels) - 0.4)
        ax.axhline(0.0, color="0.5", lw=0.8)
        ax.set_xticks(range(len(labels)))
        ax.set_xticklabels(labels, fontsize=8)
        ax.set_title(name, fontsize=9)
        ax.set_xlabel("value")
    axes[0][0].set_ylabel("CSEF score reduction vs PTP (%), 95 % CI")
    axes[0][-1].legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=100, format="png")


if __name__ == "__main__":
    main()
