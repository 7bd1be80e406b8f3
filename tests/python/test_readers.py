"""Every HDF5 output of the tool opened as its users open it (docs/formats.md, "Opening a
field in xarray and ParaView"): xarray with the h5netcdf engine (fields, plan paths, single-arm
and co-carrying trial logs) and ParaView's NetCDF reader, headless (the fields). What they
show is checked against h5py's raw view of the same file, which applies no CF convention:
the dimensions and their coordinates, the units, and that a TSEF's unreachable voxels (the
penalty, CF's _FillValue) are masked, so its statistics are over the reachable voxels."""

import json
import pathlib
import subprocess
import sys

import h5py
import numpy as np
import pytest
import xarray as xr

from conftest import SOURCE, TOOL

# A CSEF on a non-square grid (21 x 16), so that a swapped axis order cannot pass.
CSEF_2D = """[field]
kind = csef
model = planar2
[subject]
name = readers-2dof
[task]
region = ball
q_opt = pi/4, -pi/3
epsilon = 0.5
weights = 1, 1
[grid]
points = 21, 16
"""

# The default 4-DoF TSEF (configs/upper_limb_4dof_tsef.ini) on an 8 cm grid: 5832 voxels,
# about a third of them reachable, baked in a fraction of a second.
TSEF_3D = """[field]
kind = tsef
model = upper_limb4
[subject]
name = readers-4dof
height = 1.75
arm = right
[task]
region = point
q_opt = 0, 0, 0, pi/6
weights = 1, 1, 1, 2
p0 = 0, 0, 0
[grid]
spacing = 0.08
"""


def run(*args, cwd=None):
    subprocess.run([TOOL, *args], check=True, stdout=subprocess.DEVNULL, cwd=cwd)


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    """The six kinds of HDF5 output, written by the tool, by name."""
    work = tmp_path_factory.mktemp("readers")
    out = {}
    for name, text in [("csef", CSEF_2D), ("tsef", TSEF_3D)]:
        (work / f"{name}.ini").write_text(text)
        run("bake", str(work / f"{name}.ini"), "--out", str(work / f"{name}.h5"), "--quiet")
        out[name] = work / f"{name}.h5"
    run("plan", str(SOURCE / "configs/table1_2dof.ini"), "--out", str(work / "plan"),
        "--no-figure")
    out["plan"] = work / "plan.h5"
    (work / "guidance.ini").write_text(
        "[simulation]\nscenario = guidance\ngrid_points = 9\n[subject.S1]\n"
        f"field = {SOURCE / 'configs/s1_guidance.ini'}\n[start.a]\nq = 0.4, 0.6, 0.2, -0.2\n")
    run("simulate", str(work / "guidance.ini"), "--out", str(work / "guidance"), "--no-figures")
    out["trial"] = work / "guidance/trials/S1_a_csef.h5"
    (work / "co.ini").write_text(
        "[simulation]\nscenario = cocarrying\ngrid_points = 7\nhold_time = 0.5\n[subject.S1]\n"
        f"field = {SOURCE / 'configs/s1_carrying.ini'}\n[object.A]\nwidth = 0.4\ndepth = 0.35\n"
        "[start.a]\ncenter = 0.35, 0, -0.25\n")
    run("simulate", str(work / "co.ini"), "--out", str(work / "co"), "--no-figures")
    out["cocarrying"] = work / "co/trials/S1_A_a_csef.h5"
    run("assess", str(SOURCE / "recordings/sample_reach.bvh"), "--field", str(out["tsef"]),
        "--out", str(work / "assess"), "--no-figures")
    out["assessment"] = work / "assess/assessment.h5"
    return out


def raw(path, name, group="/"):
    """A dataset's stored values and attributes, as h5py reads them (no CF decoding)."""
    with h5py.File(path, "r") as f:
        d = f[group][name]
        return d[...], {k: d.attrs[k] for k in d.attrs}


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def check_coordinate(ds, path, name, units, group="/"):
    """xarray's coordinate `name` holds the stored values, with their units."""
    values, attrs = raw(path, name, group)
    assert name in ds.coords and ds[name].dims == (name,)
    np.testing.assert_array_equal(ds[name].values, values)
    assert ds[name].attrs["units"] == text(attrs["units"]) == units


def check_every_variable_has_units(ds):
    missing = [n for n, v in ds.data_vars.items() if "units" not in v.attrs]
    assert not missing, f"variables without units: {missing}"


def labels(ds, name):
    return [text(x) for x in ds[name].values]


def test_csef_field_in_xarray(outputs):
    path = outputs["csef"]
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        assert ds["value"].dims == ("q1", "q2")
        assert dict(ds.sizes)["q1"] == 21 and dict(ds.sizes)["q2"] == 16
        for axis in ("q1", "q2"):
            check_coordinate(ds, path, axis, "rad")
            assert (float(ds[axis][0]), float(ds[axis][-1])) == pytest.approx(
                (-np.pi, np.pi), abs=1e-15)
        # The gradient's components are a named dimension, labelled after the axes.
        assert ds["gradient"].dims == ("q1", "q2", "gradient_component")
        assert labels(ds, "gradient_component_label") == ["d_q1", "d_q2"]
        check_every_variable_has_units(ds)
        # A CSEF has no unreachable nodes and no _FillValue: nothing is masked.
        value, _ = raw(path, "value")
        assert not ds["value"].isnull().any()
        np.testing.assert_array_equal(ds["value"].values, value)


def test_tsef_field_in_xarray_masks_the_unreachable_voxels(outputs):
    path = outputs["tsef"]
    value, value_attrs = raw(path, "value")
    reachable, reachable_attrs = raw(path, "reachable")
    assert value_attrs["_FillValue"].dtype == np.float32 and value_attrs["_FillValue"] == 1000
    inside = reachable == 1
    assert 0 < inside.sum() < inside.size
    np.testing.assert_array_equal(value[~inside], 1000)  # the penalty, as stored
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        for axis in ("x", "y", "z"):
            check_coordinate(ds, path, axis, "m")
            assert (float(ds[axis][0]), float(ds[axis][-1])) == pytest.approx((-0.68, 0.68))
        assert ds["value"].dims == ("x", "y", "z")
        # Masked exactly where the voxel is unreachable, so the statistics are the reachable
        # voxels' (h5py's mean over reachable == 1: about 2.55 rad here, 2.56 at 1 cm).
        np.testing.assert_array_equal(ds["value"].isnull().values, ~inside)
        assert float(ds["value"].mean()) == pytest.approx(float(value[inside].mean()), rel=1e-6)
        assert float(ds["value"].max()) == float(value[inside].max()) < 10
        assert float(ds["value"].min()) == float(value[inside].min())
        assert ds["runner_up"].isnull().values[~inside].all()
        # The flags say what their values mean.
        for name, meanings in [("reachable", "unreachable reachable"),
                               ("branch_switch", "smooth branch_switch")]:
            assert ds[name].attrs["flag_meanings"] == meanings
            np.testing.assert_array_equal(ds[name].attrs["flag_values"], [0, 1])
        assert reachable_attrs["flag_values"].dtype == np.float32
        # Named components: the gradient's after the axes, q*'s after the joints.
        assert ds["gradient"].dims == ("x", "y", "z", "gradient_component")
        assert labels(ds, "gradient_component_label") == ["d_x", "d_y", "d_z"]
        assert ds["q_star"].dims == ("x", "y", "z", "q_star_component")
        assert labels(ds, "q_star_component_label") == ["q1", "q2", "q3", "q4"]
        check_every_variable_has_units(ds)


def test_plan_path_in_xarray(outputs):
    path = outputs["plan"]
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        check_coordinate(ds, path, "time", "s")
        t = ds["time"].values
        assert t[0] == 0 and np.all(np.diff(t) > 0)
        assert ds["q"].dims == ("time", "joint") and labels(ds, "joint") == ["q1", "q2"]
        assert ds["hand"].dims == ("time", "task_axis") and labels(ds, "task_axis") == ["x", "y"]
        assert ds["f_e"].dims == ("time",)
        assert ds["q"].attrs["units"] == "rad" and ds["hand"].attrs["units"] == "m"
        assert ds["branch_jumps"].dims == ("branch_jumps",)
        check_every_variable_has_units(ds)
        q, _ = raw(path, "q")
        np.testing.assert_array_equal(ds["q"].values, q)


def check_trial_log(ds, path, group="/"):
    check_coordinate(ds, path, "time", "s", group)
    t = ds["time"].values
    assert t[0] == 0 and np.all(np.diff(t) > 0)
    assert ds["robot_q"].dims == ("time", "robot_joint")
    assert labels(ds, "robot_joint") == [f"q{i}" for i in range(1, 8)]
    assert ds["human_q"].dims == ("time", "human_joint")
    assert ds["hand"].dims == ("time", "xyz") and labels(ds, "xyz") == ["x", "y", "z"]
    assert ds["rula"].dims == ("time",)
    assert ds["robot_q"].attrs["units"] == "rad" and ds["interaction_force"].attrs["units"] == "N"
    check_every_variable_has_units(ds)
    hand, _ = raw(path, "hand", group)
    np.testing.assert_array_equal(ds["hand"].values, hand)


def test_assessment_in_xarray(outputs):
    path = outputs["assessment"]
    with xr.open_dataset(path, engine="h5netcdf", group="right") as ds:
        check_coordinate(ds, path, "time", "s", "right")
        t = ds["time"].values
        assert len(t) == 121 and t[0] == 0 and np.all(np.diff(t) > 0)
        assert ds["q"].dims == ("time", "joint") and labels(ds, "joint") == [f"q{i}" for i in range(1, 5)]
        assert ds["q"].attrs["units"] == "rad"
        assert ds["rula"].dims == ("time",) and int(ds["rula"].max()) <= 7
        # The field's lookups along its axes, the flags with their meanings.
        assert ds["field_gradient"].dims == ("time", "field_axis")
        assert labels(ds, "field_axis") == ["x", "y", "z"]
        assert ds["field_status"].attrs["flag_meanings"].split()[0] == "ok"
        assert ds["within_limits"].attrs["flag_meanings"] == "no yes"
        check_every_variable_has_units(ds)
        q, _ = raw(path, "q", "right")
        np.testing.assert_array_equal(ds["q"].values, q)
    with xr.open_dataset(path, engine="h5netcdf") as root:
        assert root.attrs["Conventions"] == "CF-1.8" and root.attrs["arms"] == "right"


def test_single_arm_trial_log_in_xarray(outputs):
    path = outputs["trial"]
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        check_trial_log(ds, path)
        assert ds["muscle_activation"].dims == ("time", "muscle")
        assert labels(ds, "muscle") == text(
            raw(path, "muscle_activation")[1]["muscles"]).split(",")


def test_cocarrying_trial_log_in_xarray(outputs):
    path = outputs["cocarrying"]
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        check_coordinate(ds, path, "time", "s")
        assert ds["hand_distance"].dims == ("time",)
        assert ds["object_force"].dims == ("time", "xyz")
        check_every_variable_has_units(ds)
    for arm in ("left", "right"):
        with xr.open_dataset(path, engine="h5netcdf", group=arm) as ds:
            check_trial_log(ds, path, arm)
            np.testing.assert_array_equal(ds["time"].values, raw(path, "time")[0])


# ParaView's NetCDF reader, in one process of its own for both fields (its Python prints to
# the terminal and keeps state): per file the image's extent, its bounds and every array's
# range, as one line of JSON. The reader shows one set of dimensions at a time: the field's
# axes, e.g. "(q1, q2)" (by default it may pick the gradient's, which has one more).
PARAVIEW = """
import json, sys
from paraview import servermanager
from paraview.simple import Delete, NetCDFReader
for path, dimensions in zip(sys.argv[1::2], sys.argv[2::2]):
    reader = NetCDFReader(FileName=[path])
    reader.Dimensions = dimensions
    reader.ReplaceFillValueWithNan = 1
    reader.UpdatePipeline()
    image = servermanager.Fetch(reader)
    arrays = image.GetPointData()
    print(json.dumps({
        "dimension_sets": list(reader.GetProperty("DimensionInfo")),
        "dimensions": list(image.GetDimensions()),
        "bounds": list(image.GetBounds()),
        "ranges": {arrays.GetArrayName(i): list(arrays.GetArray(i).GetRange())
                   for i in range(arrays.GetNumberOfArrays())},
    }))
    Delete(reader)
"""


@pytest.fixture(scope="module")
def paraview(outputs):
    """What ParaView shows of the CSEF and the TSEF, by name."""
    files = [("csef", "(q1, q2)"), ("tsef", "(x, y, z)")]
    args = [str(x) for name, dims in files for x in (outputs[name], dims)]
    r = subprocess.run([sys.executable, "-c", PARAVIEW, *args], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    # The reader reports netCDF errors as warnings and goes on: there must be none.
    assert "netCDF Error" not in r.stderr + r.stdout, r.stderr
    lines = [line for line in r.stdout.splitlines() if line.startswith("{")]
    assert len(lines) == len(files), r.stdout
    return {name: json.loads(line) for (name, _), line in zip(files, lines)}


def check_image(view, path, axes):
    """ParaView's image: VTK's x is the file's fastest axis (the last), so the extents and
    bounds are the axes' in reverse order (a 2-D field is one node thick)."""
    coords = [raw(path, a)[0] for a in reversed(axes)]
    expected_dims = [len(c) for c in coords] + [1] * (3 - len(coords))
    assert view["dimensions"] == expected_dims
    bounds = [x for c in coords for x in (c[0], c[-1])] + [0, 0] * (3 - len(coords))
    np.testing.assert_allclose(view["bounds"], bounds, rtol=0, atol=1e-12)


def test_csef_field_in_paraview(outputs, paraview):
    path = outputs["csef"]
    view = paraview["csef"]
    assert "(q1, q2, gradient_component)" in view["dimension_sets"]
    check_image(view, path, ["q1", "q2"])
    value, _ = raw(path, "value")
    assert view["ranges"]["value"] == [float(value.min()), float(value.max())]


def test_tsef_field_in_paraview_ranges_over_the_reachable_voxels(outputs, paraview):
    path = outputs["tsef"]
    view = paraview["tsef"]
    assert "(x, y, z, gradient_component)" in view["dimension_sets"]
    check_image(view, path, ["x", "y", "z"])
    value, _ = raw(path, "value")
    inside = raw(path, "reachable")[0] == 1
    # The penalty (1000) is _FillValue, so the value range is the reachable voxels' alone.
    assert view["ranges"]["value"] == [float(value[inside].min()), float(value[inside].max())]
    assert view["ranges"]["reachable"] == [0.0, 1.0]
