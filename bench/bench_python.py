"""Batched lookups from Python: csef's Field.sample against SciPy's RegularGridInterpolator
(method "linear", the hand-made alternative) on the same grid, the same node values and the
same points, side by side in one run (docs/python.md, docs/benchmarks.md).

    PYTHONPATH=build/release/python /usr/bin/python3 bench/bench_python.py [N] [REPEATS]

For each field: csef's n-linear value + analytic gradient of N random points in one call
(GIL released, C++ loop), SciPy's value alone, and SciPy's value + a central-difference
gradient (2 D more evaluations, the cheapest way to get a gradient out of it). Rates are
medians of REPEATS runs, in million points per second; the ratios are csef / SciPy. The
script also checks that both interpolate the same numbers (max |value difference|).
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


def median_rate(fn, n):
    times = []
    for _ in range(REPEATS):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return n / statistics.median(times) / 1e6


def bench(name, path):
    f = csef.load(str(path))
    axes = [a.nodes for a in f.axes]
    scipy = RegularGridInterpolator(axes, f.values.astype(np.float64), method="linear")
    rng = np.random.default_rng(1)
    lo = np.array([a.min for a in f.axes])
    hi = np.array([a.max for a in f.axes])
    q = rng.uniform(lo, hi, size=(N, f.dim))
    h = 1e-6 * (hi - lo)

    def scipy_fd():
        v = scipy(q)
        g = np.empty_like(q)
        for i in range(f.dim):
            e = np.zeros(f.dim)
            e[i] = h[i]
            g[:, i] = (scipy(q + e) - scipy(q - e)) / (2 * h[i])
        return v, g

    values = f.sample(q).values
    diff = np.abs(values - scipy(q)).max()
    c = median_rate(lambda: f.sample(q), N)
    s = median_rate(lambda: scipy(q), N)
    sg = median_rate(scipy_fd, N)
    nodes = "x".join(str(a.count) for a in f.axes)
    print(f"| {name} | {f.dim} | {nodes} | {c:.2f} | {s:.2f} | {sg:.3f} | {c / s:.1f}x | "
          f"{c / sg:.0f}x | {diff:.1e} |")


def main():
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        fields = [("paper 2-DoF", "paper_2dof.ini"), ("2-DoF TSEF", "paper_2dof_tsef.ini"),
                  ("4-DoF upper limb", "upper_limb_4dof.ini")]
        print(f"N = {N} random points inside the grid, median of {REPEATS} runs, "
              f"Mpoints/s; csef {csef.__version__}")
        print("| field | D | nodes | csef value+gradient | SciPy value | SciPy value+FD gradient "
              "| csef/SciPy value | csef/SciPy value+gradient | max value diff |")
        print("|---|---|---|---:|---:|---:|---:|---:|---:|")
        for name, config in fields:
            [w] = csef.bake(str(ROOT / "configs" / config), out=str(tmp / (config + ".h5")))
            bench(name, w["path"])


if __name__ == "__main__":
    main()
