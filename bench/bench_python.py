"""Batched lookups from Python: csef's Field.sample against SciPy's RegularGridInterpolator
(method "linear", the hand-made alternative) on the same grid, the same node values and the
same points, side by side in one run (docs/python.md, docs/benchmarks.md).

    PYTHONPATH=build/release/python /usr/bin/python3 bench/bench_python.py [N] [REPEATS]

For each field: csef's n-linear value + analytic gradient of N random points in one call
(GIL released, C++ loop), SciPy's value alone, and SciPy's value + a central-difference
gradient (2 D more evaluations, the cheapest way to get a gradient out of it); then one
point per call from a Python loop (2000 points), as a script that queries point by point
would. Each round runs every variant once in turn; rates are medians over REPEATS rounds
(million points per second, or microseconds per call), ratios the median per-round ratio
SciPy time / csef time (how many times faster csef is). The script also checks that both
interpolate the same numbers (max |value difference|).
"""

import pathlib
import statistics
import sys
import tempfile
import time

import numpy as np
from scipy.interpolate import RegularGridInterpolator

import csef

ROOT = pathlib.Path(__file__).resolve().parents[1]
N = int(sys.argv[1]) if len(sys.argv) > 1 else 200000
REPEATS = int(sys.argv[2]) if len(sys.argv) > 2 else 7


def interleaved(fns):
    """Median seconds of each fn over REPEATS rounds that run every fn once, in turn, so that
    load on a shared machine hits all of them alike; and the median per-round ratio of each
    to the first."""
    times = [[] for _ in fns]
    for _ in range(REPEATS):
        for t, fn in zip(times, fns):
            start = time.perf_counter()
            fn()
            t.append(time.perf_counter() - start)
    medians = [statistics.median(t) for t in times]
    ratios = [statistics.median(b / a for a, b in zip(times[0], t)) for t in times]
    return medians, ratios


def bench(name, path):
    f = csef.load(str(path))
    axes = [a.nodes for a in f.axes]
    scipy = RegularGridInterpolator(axes, f.values.astype(np.float64), method="linear")
    rng = np.random.default_rng(1)
    lo = np.array([a.min for a in f.axes])
    hi = np.array([a.max for a in f.axes])
    h = 1e-6 * (hi - lo)
    q = rng.uniform(lo + 2 * h, hi - 2 * h, size=(N, f.dim))  # the differences stay inside

    def scipy_fd():
        v = scipy(q)
        g = np.empty_like(q)
        for i in range(f.dim):
            e = np.zeros(f.dim)
            e[i] = h[i]
            g[:, i] = (scipy(q + e) - scipy(q - e)) / (2 * h[i])
        return v, g

    diff = np.abs(f.sample(q).values - scipy(q)).max()
    (c, s, sg), (_, rs, rsg) = interleaved([lambda: f.sample(q), lambda: scipy(q), scipy_fd])
    # One point per call, as a Python loop would query (first 2000 points).
    few = q[:2000]
    (c1, s1), (_, r1) = interleaved([lambda: [f.sample(p) for p in few],
                                     lambda: [scipy(p) for p in few]])
    nodes = "x".join(str(a.count) for a in f.axes)
    mps = lambda t, n=N: n / t / 1e6
    print(f"| {name} | {f.dim} | {nodes} | {mps(c):.2f} | {mps(s):.2f} | {mps(sg):.3f} | "
          f"{rs:.1f}x | {rsg:.0f}x | {1e6 * c1 / len(few):.1f} | {1e6 * s1 / len(few):.1f} | "
          f"{r1:.0f}x | {diff:.1e} |")


def main():
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        fields = [("paper 2-DoF", "paper_2dof.ini"), ("2-DoF TSEF", "paper_2dof_tsef.ini"),
                  ("4-DoF upper limb", "upper_limb_4dof.ini")]
        print(f"N = {N} random points inside the grid, {REPEATS} rounds; csef {csef.__version__}")
        print("| field | D | nodes | csef value+gradient, Mpt/s | SciPy value, Mpt/s "
              "| SciPy value+FD gradient, Mpt/s | csef/SciPy value | csef/SciPy value+gradient "
              "| csef one point, us | SciPy one point, us | csef/SciPy one point "
              "| max value diff |")
        print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        for name, config in fields:
            [w] = csef.bake(str(ROOT / "configs" / config), out=str(tmp / (config + ".h5")))
            bench(name, w["path"])


if __name__ == "__main__":
    main()
