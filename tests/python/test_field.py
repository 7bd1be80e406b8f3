"""csef.load and Field.sample against the C++ runtime on the same files: identical doubles."""

import subprocess

import h5py
import numpy as np
import pytest

import csef
from conftest import TOOL, random_points, reference


@pytest.mark.parametrize("name", ["planar", "upper", "planar_tsef"])
@pytest.mark.parametrize("mode", ["linear", "hermite"])
def test_batch_and_single_match_the_cxx_runtime_exactly(fields, name, mode):
    f = csef.load(str(fields[name]))
    f.interpolation = mode
    q = random_points(f, 500, seed=len(name))
    values, gradients, statuses = f.sample(q)
    ref_v, ref_g, ref_s = reference(fields[name], q, mode)
    np.testing.assert_array_equal(values, ref_v)
    np.testing.assert_array_equal(gradients, ref_g)
    np.testing.assert_array_equal(statuses, ref_s)
    assert (statuses == csef.Status.OutOfBounds).any() and (statuses == csef.Status.Ok).any()
    for i in range(0, 500, 50):  # the one-point path gives the same doubles
        s = f.sample(q[i])
        assert s.value == values[i]
        np.testing.assert_array_equal(s.gradient, gradients[i])
        assert int(s.status) == statuses[i]


def test_matches_csef_query_output(fields):
    # `csef query` prints %.9g: the module's value rounded the same way is the same text.
    f = csef.load(str(fields["planar"]))
    q = random_points(f, 20, seed=7)
    text = "\n".join(",".join(repr(x) for x in row) for row in q) + "\n"
    out = subprocess.run([TOOL, "query", str(fields["planar"])], input=text, text=True,
                         capture_output=True, check=True).stdout.split()
    values, gradients, statuses = f.sample(q)
    for line, v, g, s in zip(out, values, gradients, statuses):
        parts = line.split(",")
        assert parts[0] == "%.9g" % v
        assert parts[1:3] == ["%.9g" % x for x in g]
        assert parts[3] == csef.status_name(int(s))


def test_axes_metadata_and_layers_match_the_file(fields):
    f = csef.load(str(fields["upper"]))
    assert f.kind == "csef" and f.model == "upper_limb4" and f.dim == 4
    with h5py.File(fields["upper"], "r") as h:
        for axis in f.axes:
            coords = h[axis.name][()]
            # min and max are the file's first and last coordinates; nodes are the runtime's
            # min + spacing * i, within rounding of the stored coordinates.
            assert (axis.min, axis.max) == (coords[0], coords[-1])
            np.testing.assert_allclose(axis.nodes, coords, rtol=0, atol=4 * np.finfo(float).eps)
            assert axis.units == "rad" and axis.count == 9
            assert axis.units == text(h[axis.name].attrs["units"])
        np.testing.assert_array_equal(f.values, h["value"][()])
        np.testing.assert_array_equal(f.layer("gradient"), h["gradient"][()])
        for key, value in f.metadata.items():
            stored = h.attrs[key]
            if isinstance(stored, bytes):
                stored = text(stored)
            if isinstance(value, list):
                assert [text(x) for x in stored] == value
            else:
                assert stored == value
    assert f.metadata["model"] == "upper_limb4"
    assert f.q_star is None and f.reachable is None
    assert f.layer_names == ["value", "gradient"]


def text(attribute):
    """Schema 2 stores fixed-length strings (no global heap); h5py reads them as bytes."""
    return attribute.decode() if isinstance(attribute, bytes) else attribute


def test_tsef_layers(fields):
    f = csef.load(str(fields["planar_tsef"]))
    assert f.kind == "tsef" and [a.units for a in f.axes] == ["m", "m"]
    nx, ny = (a.count for a in f.axes)
    assert f.q_star.shape == (nx, ny, 2)
    assert f.branch_count.shape == (nx, ny) and f.reachable.shape == (nx, ny)
    assert set(np.unique(f.reachable)) <= {0.0, 1.0}
    # Every reachable voxel has a feasible branch (0 < count <= 2 elbow branches).
    assert (f.branch_count[f.reachable == 1] >= 1).all()
    assert (f.branch_count <= 2).all()
    with h5py.File(fields["planar_tsef"], "r") as h:
        np.testing.assert_array_equal(f.q_star, h["q_star"][()])


def test_gradient_is_the_derivative_of_the_value(fields):
    # Inside a cell the n-linear interpolant's partial derivative along an axis is exact for
    # a central difference that stays within the cell (it is linear along each axis).
    f = csef.load(str(fields["planar"]))
    h = f.axes[0].spacing
    q = np.array([f.axes[0].nodes[20] + 0.5 * h, f.axes[1].nodes[33] + 0.5 * h])
    s = f.sample(q)
    for i in range(2):
        e = np.zeros(2)
        e[i] = 0.25 * h
        fd = (f.sample(q + e).value - f.sample(q - e).value) / (0.5 * h)
        assert abs(fd - s.gradient[i]) <= 1e-12 * max(1.0, abs(fd)) + 1e-12


def test_nonfinite_input(fields):
    f = csef.load(str(fields["planar"]))
    with pytest.raises(ValueError, match=r"q\[1, 0\] is nan: coordinates must be finite"):
        f.sample([[0.0, 0.0], [np.nan, 0.0]])
    with pytest.raises(ValueError, match=r"q\[1\] is inf"):
        f.sample([0.0, np.inf])
    # check=False: the runtime's rule, status invalid_input and a zero gradient.
    v, g, s = f.sample(np.array([[0.0, np.nan]]), check=False)
    assert s[0] == csef.Status.InvalidInput and (g == 0).all() and np.isfinite(v).all()


def test_bad_shapes_and_dtypes(fields):
    f = csef.load(str(fields["planar"]))
    with pytest.raises(ValueError, match=r"q has shape \(3,\): expected \(2,\) or \(n, 2\)"):
        f.sample([1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"q has shape \(4, 3\)"):
        f.sample(np.zeros((4, 3)))
    with pytest.raises(ValueError, match=r"q has shape \(2, 2, 2\)"):
        f.sample(np.zeros((2, 2, 2)))
    with pytest.raises(TypeError, match="q has dtype complex128"):
        f.sample(np.zeros(2, dtype=complex))
    with pytest.raises(TypeError, match="q has dtype <U1"):
        f.sample(["a", "b"])
    with pytest.raises(TypeError, match="q has dtype bool"):
        f.sample(np.zeros(2, dtype=bool))
    # Integer and float32 points are converted exactly; strided views are fine.
    assert f.sample(np.array([0, 0])).value == f.sample([0.0, 0.0]).value
    q = random_points(f, 10, seed=3)
    np.testing.assert_array_equal(f.sample(q[::2]).values, f.sample(q).values[::2])
    assert len(f.sample(np.zeros((0, 2)))) == 0


def test_interpolation_mode(fields, work):
    f = csef.load(str(fields["planar"]))
    assert f.interpolation == "linear"
    f.interpolation = "hermite"
    assert f.interpolation == "hermite"
    with pytest.raises(ValueError, match="interpolation 'cubic' is not linear or hermite"):
        f.interpolation = "cubic"


def test_closed_field(fields):
    f = csef.load(str(fields["planar"]))
    with f:
        assert f.sample([0.0, 0.0]).status == csef.Status.Ok
    assert f.closed
    for use in (lambda: f.sample([0.0, 0.0]), lambda: f.axes, lambda: f.metadata):
        with pytest.raises(ValueError, match="the field is closed"):
            use()


def test_missing_and_broken_files(work):
    with pytest.raises(csef.Error) as e:
        csef.load(str(work / "nope.h5"))
    assert str(e.value).startswith(str(work / "nope.h5") + ": ")
    assert "\n" not in str(e.value)
    junk = work / "junk.h5"
    junk.write_bytes(b"not hdf5 at all" * 10)
    with pytest.raises(csef.Error, match="junk.h5: "):
        csef.load(str(junk))
    # The same one line as `csef inspect` prints after its "csef inspect: " prefix.
    err = subprocess.run([TOOL, "inspect", str(junk)], capture_output=True, text=True).stderr
    with pytest.raises(csef.Error) as e:
        csef.load(str(junk))
    assert err.strip() == "csef inspect: " + str(e.value)


def test_help_shows_docstrings():
    assert "GIL released" in csef.Field.sample.__doc__
    assert "csef.Error" in csef.load.__doc__
    assert "subject=" in csef.rula.score.__doc__


def test_threads_sample_at_once_and_get_the_serial_answers(fields):
    # The batch runs without the GIL: several Python threads sampling one field at once get
    # exactly the answers of a serial run.
    import threading
    f = csef.load(str(fields["upper"]))
    q = random_points(f, 20000, seed=11)
    expected = f.sample(q)
    results = [None] * 4

    def work(i):
        results[i] = f.sample(q)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        np.testing.assert_array_equal(r.values, expected.values)
        np.testing.assert_array_equal(r.gradients, expected.gradients)
