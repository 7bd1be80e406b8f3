"""Shared fixtures: small fields baked once per test session by the csef tool (so the
module's results are checked against files it did not write), and the C++ reference."""

import os
import pathlib
import subprocess

import numpy as np
import pytest

TOOL = os.environ.get("CSEF_TOOL", "csef")
REFERENCE = os.environ.get("CSEF_REFERENCE", "csef_py_reference")
SOURCE = pathlib.Path(os.environ.get("CSEF_SOURCE_DIR", pathlib.Path(__file__).parents[2]))

PLANAR = """[field]
kind = csef
model = planar2
[subject]
name = test-2dof
[task]
region = ball
q_opt = pi/4, -pi/3
epsilon = 0.5
weights = 1, 1
[grid]
points = 61, 61
"""

PLANAR_TSEF = """[field]
kind = tsef
model = planar2
[subject]
name = test-2dof
[task]
region = ball
q_opt = pi/4, -pi/3
epsilon = 0.5
weights = 1, 1
p0 = 0, 0
[grid]
spacing = 0.05
"""

UPPER = """[field]
kind = csef
model = upper_limb4
[subject]
name = test-4dof
height = 1.75
arm = {arm}
[task]
region = point
q_opt = 0, 0, 0, pi/6
weights = 1, 1, 1, 2
[grid]
points = 9, 9, 9, 9
"""


def tool_bake(config: pathlib.Path, out: pathlib.Path) -> None:
    subprocess.run([TOOL, "bake", str(config), "--out", str(out), "--quiet"], check=True,
                   stdout=subprocess.DEVNULL)


@pytest.fixture(scope="session")
def work(tmp_path_factory) -> pathlib.Path:
    return tmp_path_factory.mktemp("csef")


@pytest.fixture(scope="session")
def fields(work):
    """Paths of the baked test fields, by name."""
    files = {}
    for name, text in [("planar", PLANAR), ("planar_tsef", PLANAR_TSEF),
                       ("upper", UPPER.format(arm="right")), ("both", UPPER.format(arm="both"))]:
        config = work / f"{name}.ini"
        config.write_text(text)
        tool_bake(config, work / f"{name}.h5")
        files[name] = work / f"{name}.h5"
        files[name + ".ini"] = config
    files["both_right"] = work / "both_right.h5"
    files["both_left"] = work / "both_left.h5"
    return files


def reference(path, points: np.ndarray, mode: str = "linear"):
    """The C++ runtime's lookups of `points` (n, D), exactly: (values, gradients, statuses)."""
    text = "\n".join(",".join(float(x).hex() for x in row) for row in points) + "\n"
    out = subprocess.run([REFERENCE, str(path), mode], input=text, capture_output=True,
                         text=True, check=True).stdout.split()
    rows = [line.split(",") for line in out]
    values = np.array([float.fromhex(r[0]) for r in rows])
    gradients = np.array([[float.fromhex(x) for x in r[1:-1]] for r in rows])
    statuses = np.array([int(r[-1]) for r in rows], dtype=np.uint8)
    return values, gradients, statuses


def random_points(field, n: int, seed: int, margin: float = 0.1) -> np.ndarray:
    """n points uniform over the grid's box widened by `margin` of each axis (some outside)."""
    rng = np.random.default_rng(seed)
    lo = np.array([a.min for a in field.axes])
    hi = np.array([a.max for a in field.axes])
    width = hi - lo
    return rng.uniform(lo - margin * width, hi + margin * width, size=(n, len(lo)))
