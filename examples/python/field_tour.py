"""A tour of the csef Python module: bake the paper's 2-DoF field, look it up in a batch,
score a posture with RULA and plan with Case 2. Run from the repository root with the
module on PYTHONPATH (docs/python.md):

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/field_tour.py [OUT_DIR]
"""

import math
import pathlib
import sys

import numpy as np

import csef

root = pathlib.Path(__file__).resolve().parents[2]
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out")
out.mkdir(parents=True, exist_ok=True)

# Bake (the same files and errors as `csef bake`).
[written] = csef.bake(str(root / "configs/paper_2dof.ini"), out=str(out / "paper_2dof.h5"))
print(f"baked {written['nodes']} nodes in {written['seconds']:.3f} s -> {written['path']}")

# Load and look up: one point, then a batch of n points (values, gradients, statuses).
field = csef.load(written["path"])
print(field, [(a.name, a.units, a.count) for a in field.axes])
one = field.sample([0.5, -0.5])
print(f"f_e(0.5, -0.5) = {one.value:.6f} rad, gradient {one.gradient}, {one.status.name}")
q = np.random.default_rng(1).uniform(-math.pi, math.pi, size=(10000, 2))
values, gradients, statuses = field.sample(q)
print(f"{len(values)} lookups: {np.mean(values <= 0):.1%} inside Omega, "
      f"max f_e {values.max():.3f} rad, all ok: {bool((statuses == csef.Status.Ok).all())}")

# RULA of a 4-DoF posture (rad) of the default subject.
r = csef.rula.score([0.0, math.pi / 4, 0.0, math.pi / 6])
print(f"RULA grand score {r['score']}, surrogate {r['surrogate']['value']:.3f}")

# Case 2: from q0 to a hand target (m), with the Table I metrics.
plan = csef.planner.case2(field, [0.0, 0.5], [1.2, 0.6])
m = plan["metrics"]
print(f"case 2: {plan['status']}, {m['waypoints']} waypoints in {plan['time'][-1]:.2f} s, "
      f"avg f_e {m['avg_f_e']:.4f}, max f_e {m['max_f_e']:.4f} rad")
