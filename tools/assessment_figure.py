#!/usr/bin/env python3
"""The timeline figure of `csef assess`, from its frames.csv: one panel per arm with the RULA
grand score (steps) and the differentiable surrogate S over time, on the RULA action levels
(shaded bands, labelled), and with a baked field a second axis with the field's value.

A recording with more frames than the panel has room for (over 2 * BINS) is drawn per time
bin instead, so that hours of motion stay readable: the grand score as the worst frame of each
bin, S and the field as the range (min to max) of each bin, the bin width in the legend.

usage: assessment_figure.py FRAMES.csv TIMELINE.png"""
import sys

from csef_plot import fail, pyplot, read_csv

LEVELS = ((0.5, 2.5, "#d9f0d3", "1: acceptable (1-2)"),
          (2.5, 4.5, "#fff2b3", "2: investigate (3-4)"),
          (4.5, 6.5, "#fdd0a2", "3: change soon (5-6)"),
          (6.5, 7.5, "#f4a6a6", "4: change now (7)"))
BINS = 600  # time bins across a panel (about 1.5 px each at the figure's size)


def time_bins(t, np):
    """The first frame of each non-empty time bin, the bins' centres and their width (s), or
    None when every frame has room of its own."""
    if len(t) <= 2 * BINS or not t[-1] > t[0]:
        return None
    width = (t[-1] - t[0]) / BINS
    index = np.minimum(((t - t[0]) / width).astype(int), BINS - 1)
    starts = np.flatnonzero(np.r_[True, index[1:] != index[:-1]])
    return starts, t[0] + (index[starts] + 0.5) * width, width


def seconds_text(width):
    return "%.3g s" % width


def main(frames_csv, out_png):
    plt = pyplot()
    import numpy as np
    from matplotlib.patches import Patch
    f = read_csv(frames_csv)
    if "arm" not in f or len(f["arm"]) == 0:
        fail("%s: no frames" % frames_csv)
    arms = [a for a in ("right", "left") if a in set(f["arm"])]
    with_field = "field_value" in f
    rows = len(arms) * (2 if with_field else 1)
    heights = [3.0, 1.6] * len(arms) if with_field else [3.0] * len(arms)
    fig, axes = plt.subplots(rows, 1, figsize=(11.0, sum(heights) + 0.9), squeeze=False,
                             sharex=True, gridspec_kw={"height_ratios": heights})
    axes = axes[:, 0]
    for k, arm in enumerate(arms):
        ax = axes[k * 2 if with_field else k]
        sel = np.array([a == arm for a in f["arm"]])
        t = f["time_s"][sel]
        for lo, hi, colour, _ in LEVELS:
            ax.axhspan(lo, hi, color=colour, zorder=0)
        bins = time_bins(t, np)
        if bins is None:
            ax.plot(t, f["surrogate"][sel], color="tab:blue", lw=1.4, label="surrogate S")
            ax.step(t, f["rula"][sel], where="mid", color="0.1", lw=1.6, zorder=3,
                    label="RULA grand score")
        else:
            starts, centres, width = bins
            ax.fill_between(centres, np.minimum.reduceat(f["surrogate"][sel], starts),
                            np.maximum.reduceat(f["surrogate"][sel], starts), step="mid",
                            color="tab:blue", alpha=0.45, lw=0,
                            label="surrogate S, range per %s" % seconds_text(width))
            ax.step(centres, np.maximum.reduceat(f["rula"][sel], starts), where="mid",
                    color="0.1", lw=1.4, zorder=3,
                    label="RULA grand score, worst per %s" % seconds_text(width))
        ax.set_ylim(0.5, 7.5)
        ax.set_yticks(range(1, 8))
        ax.set_ylabel("%s arm\nscore (1-7)" % arm)
        ax.grid(alpha=0.3, axis="x")
        handles, labels = ax.get_legend_handles_labels()
        handles += [Patch(color=c, label=l) for _, _, c, l in LEVELS]
        labels += [l for _, _, _, l in LEVELS]
        ax.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8,
                  title="RULA action level", title_fontsize=8)
        if with_field:
            fx = axes[k * 2 + 1]
            ok = np.array([s == "ok" for s in np.array(f["field_status"])[sel]])
            value = np.where(ok, f["field_value"][sel], np.nan)
            inside = ok & (value <= 0.0)
            if bins is None:
                fx.plot(t, value, color="tab:red", lw=1.4, label="baked field f_e (inside its grid)")
                fx.fill_between(t, 0.0, 1.0, where=inside, color="tab:green", alpha=0.2,
                                transform=fx.get_xaxis_transform(), label="inside Omega (f_e = 0)")
            else:
                # fmin/fmax skip the NaN of frames outside the grid; a bin with none inside
                # stays NaN and is left blank.
                with np.errstate(invalid="ignore"):
                    fx.fill_between(centres, np.fmin.reduceat(value, starts),
                                    np.fmax.reduceat(value, starts), step="mid",
                                    color="tab:red", alpha=0.5, lw=0,
                                    label="baked field f_e (inside its grid), range per %s"
                                    % seconds_text(width))
                fx.fill_between(centres, 0.0, 1.0, where=np.maximum.reduceat(inside, starts),
                                step="mid", color="tab:green", alpha=0.2,
                                transform=fx.get_xaxis_transform(),
                                label="a frame inside Omega (f_e = 0)")
            fx.set_ylim(bottom=0.0)
            fx.set_ylabel("%s arm\nfield (weighted rad)" % arm)
            fx.grid(alpha=0.3)
            fx.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle("RULA over the recording, by action level" +
                 (", and the baked field" if with_field else ""))
    fig.tight_layout()
    fig.savefig(out_png, dpi=110, format="png")  # the staged name has no .png suffix


if __name__ == "__main__":
    if len(sys.argv) != 3:
        fail(__doc__.strip().splitlines()[-1])
    main(sys.argv[1], sys.argv[2])
