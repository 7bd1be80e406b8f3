"""csef.assess against `csef assess` on the shipped sample recording, csef.rula.score on the
same postures and Field.sample on the same field."""

import csv
import io
import os
import pathlib
import subprocess

import numpy as np
import pytest

import csef
from conftest import SOURCE, TOOL, UPPER

SAMPLE = SOURCE / "recordings/sample_reach.bvh"
KEYS = ["right_upper_arm", "right_forearm", "right_hand", "left_upper_arm", "left_forearm",
        "left_hand"]


@pytest.fixture(scope="module")
def sample():
    return csef.assess(str(SAMPLE))


def tool_frames(tmp_path, *extra):
    """The rows of frames.csv that `csef assess` writes for the sample."""
    out = tmp_path / "tool"
    subprocess.run([TOOL, "assess", str(SAMPLE), "--no-figures", "--out", str(out), *extra],
                   check=True, stdout=subprocess.DEVNULL)
    return list(csv.DictReader((out / "frames.csv").open()))


def tool_error(*args):
    r = subprocess.run([TOOL, "assess", *args], capture_output=True, text=True)
    assert r.returncode != 0
    prefix = "csef assess: "
    assert r.stderr.startswith(prefix)
    return r.stderr[len(prefix):].strip()


def test_shapes(sample):
    n = len(sample.time)
    assert n == 121 and sample.time.dtype == np.float64 and sample.format == "bvh"
    assert sample.recording == str(SAMPLE) and sample.subject is None
    assert sample.field is None and sample.field_kind is None and sample.field_axes == []
    assert isinstance(sample.notes, list) and all(isinstance(x, str) for x in sample.notes)
    assert list(sample.arms) == ["right", "left"]
    for side, arm in sample.arms.items():
        assert arm.arm == side and isinstance(arm.source, str) and arm.source
        assert arm.q.shape == (n, 4) and arm.q.dtype == np.float64
        assert arm.surrogate_gradient.shape == (n, 4)
        for name in ["within_limits", "axial_held", "abducted", "across_midline", "out_to_side"]:
            a = getattr(arm, name)
            assert a.shape == (n,) and a.dtype == np.bool_, name
        for name in ["rula", "action_level", "upper_arm", "upper_arm_position", "lower_arm",
                     "wrist", "wrist_twist", "score_a", "score_b", "wrist_arm", "neck_trunk_leg"]:
            a = getattr(arm, name)
            assert a.shape == (n,) and a.dtype.kind == "i", name
        for name in ["elevation_deg", "extension_deg", "abduction_deg", "elbow_flexion_deg",
                     "hand_lateral_m", "surrogate"]:
            a = getattr(arm, name)
            assert a.shape == (n,) and a.dtype == np.float64, name
        assert ((arm.rula >= 1) & (arm.rula <= 7)).all()
        assert ((arm.action_level >= 1) & (arm.action_level <= 4)).all()
        for name in ["field_value", "field_gradient", "improvement", "field_status"]:
            assert getattr(arm, name) is None
        s = arm.summary
        assert s["frames"] == n and s["level_frames"].shape == (4,)
        assert s["level_frames"].sum() == n
        assert s["duration_s"] == sample.time[-1] - sample.time[0]
        assert abs(s["level_seconds"].sum() - s["duration_s"]) < 1e-12
        assert 1 <= len(s["worst"]) <= 5 and all(0 <= i < n for i in s["worst"])
        assert s["surrogate_max"] == arm.surrogate.max()
        assert s["field_mean"] is None and s["field_inside"] is None
        assert repr(arm).startswith(f"<csef.ArmResult {side} (")
    assert repr(sample).startswith(f"<csef.Assessment {SAMPLE} (bvh): 121 frames")


def test_same_as_the_tool(sample, tmp_path):
    rows = tool_frames(tmp_path)
    arms = list(sample.arms.values())
    assert len(rows) == len(sample.time) * len(arms)
    for k, row in enumerate(rows):
        i, arm = k // len(arms), arms[k % len(arms)]
        assert (int(row["frame"]), row["arm"]) == (i, arm.arm)
        assert float(row["time_s"]) == sample.time[i]
        # 17 significant digits: the text reads back to the same double.
        assert [float(row[f"q{j}"]) for j in range(1, 5)] == list(arm.q[i])
        assert int(row["rula"]) == arm.rula[i]
        assert int(row["action_level"]) == arm.action_level[i]
        assert float(row["surrogate"]) == arm.surrogate[i]
        assert [float(row[f"dS_dq{j}"]) for j in range(1, 5)] == list(arm.surrogate_gradient[i])
    # The module's CSV is the tool's file.
    assert sample.csv() == (tmp_path / "tool/frames.csv").read_text()
    assert sample.summary_markdown() == (tmp_path / "tool/summary.md").read_text()


def test_rula_score_on_every_frame(sample):
    for side, arm in sample.arms.items():
        r = csef.rula.score(arm.q, arm=side)
        np.testing.assert_array_equal(r["score"], arm.rula)
        np.testing.assert_array_equal(r["upper_arm"], arm.upper_arm)
        np.testing.assert_array_equal(r["lower_arm"], arm.lower_arm)
        np.testing.assert_array_equal(r["within_limits"], arm.within_limits)
        assert np.abs(r["surrogate"]["value"] - arm.surrogate).max() <= 1e-12
        assert np.abs(r["surrogate"]["gradient"] - arm.surrogate_gradient).max() <= 1e-12


def test_pathlike_and_write(sample, tmp_path):
    a = csef.assess(pathlib.Path(SAMPLE), subject=None)
    np.testing.assert_array_equal(a.arms["right"].q, sample.arms["right"].q)
    a.write(tmp_path / "out", figures=False)
    assert sorted(os.listdir(tmp_path / "out")) == ["assessment.h5", "frames.csv", "summary.md"]
    assert (tmp_path / "out/frames.csv").read_text() == sample.csv()


def png_size(path):
    """(width, height) of a PNG file, from its IHDR chunk."""
    head = path.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def test_write_with_the_figure(sample, tmp_path):
    """write() draws the timeline as `csef assess` does: the same figure from the same frames."""
    sample.write(tmp_path / "py")
    assert sorted(os.listdir(tmp_path / "py")) == ["assessment.h5", "frames.csv", "summary.md",
                                                   "timeline.png"]
    width, height = png_size(tmp_path / "py/timeline.png")
    assert width >= 600 and height >= 400
    subprocess.run([TOOL, "assess", str(SAMPLE), "--out", str(tmp_path / "tool")], check=True,
                   stdout=subprocess.DEVNULL)
    assert (tmp_path / "py/frames.csv").read_bytes() == (tmp_path / "tool/frames.csv").read_bytes()
    assert png_size(tmp_path / "py/timeline.png") == png_size(tmp_path / "tool/timeline.png")


def test_one_arm(sample):
    left = csef.assess(SAMPLE, arm="left")
    assert list(left.arms) == ["left"]
    np.testing.assert_array_equal(left.arms["left"].q, sample.arms["left"].q)
    assert list(csef.assess(SAMPLE, arm="right").arms) == ["right"]
    assert list(csef.assess(SAMPLE, arm="both").arms) == ["right", "left"]


def test_joint_names(sample, tmp_path):
    renamed = tmp_path / "renamed.bvh"
    renamed.write_text(SAMPLE.read_text().replace("JOINT RightArm\n", "JOINT Humerus\n"))
    with pytest.raises(csef.Error) as plain:
        csef.assess(renamed)
    assert str(plain.value) == tool_error(str(renamed), "--no-figures", "--out",
                                          str(tmp_path / "x"))
    a = csef.assess(renamed, joints={"right_upper_arm": "Humerus"})
    np.testing.assert_array_equal(a.arms["right"].q, sample.arms["right"].q)
    np.testing.assert_array_equal(a.arms["left"].q, sample.arms["left"].q)


def test_errors(tmp_path):
    missing = tmp_path / "missing.bvh"
    with pytest.raises(csef.Error) as e:
        csef.assess(missing)
    assert str(e.value) == tool_error(str(missing), "--out", str(tmp_path / "x"))
    assert "\n" not in str(e.value) and str(missing) in str(e.value)
    with pytest.raises(ValueError, match="^arm 'middle': expected right, left or both$"):
        csef.assess(SAMPLE, arm="middle")
    with pytest.raises(ValueError) as e:
        csef.assess(SAMPLE, joints={"elbow": "X"})
    assert str(e.value) == ("joints 'elbow=X': unknown joint 'elbow' (" + ", ".join(KEYS) + ")")
    with pytest.raises(ValueError, match="^joints 'right_hand=': an empty joint name$"):
        csef.assess(SAMPLE, joints={"right_hand": ""})
    with pytest.raises(TypeError, match="^joints: expected a dict"):
        csef.assess(SAMPLE, joints=["right_hand=X"])
    with pytest.raises(TypeError, match="^recording: expected a str, bytes or os.PathLike path"):
        csef.assess(1)
    with pytest.raises(csef.Error, match="/nonexistent.ini: no such file"):
        csef.assess(SAMPLE, subject="/nonexistent.ini")
    with pytest.raises(csef.Error, match="field.model is planar2"):
        csef.assess(SAMPLE, subject=SOURCE / "configs/paper_2dof.ini")


@pytest.fixture(scope="module")
def field(tmp_path_factory):
    """A small CSEF field of the default subject's right arm, baked by csef.bake."""
    work = tmp_path_factory.mktemp("assess")
    config = work / "upper.ini"
    config.write_text(UPPER.format(arm="right"))
    csef.bake(config, out=work / "upper.h5", threads=2)
    return work / "upper.h5"


def test_with_a_field(field, sample, tmp_path):
    a = csef.assess(SAMPLE, field=field)
    assert list(a.arms) == ["right"]  # the field's arm
    assert a.field == str(field) and a.field_kind == "csef"
    assert a.field_axes == ["q1", "q2", "q3", "q4"]
    arm = a.arms["right"]
    n = len(a.time)
    assert arm.field_value.shape == (n,) and arm.field_gradient.shape == (n, 4)
    assert arm.improvement.shape == (n, 4) and arm.field_status.shape == (n,)
    np.testing.assert_array_equal(arm.q, sample.arms["right"].q)
    f = csef.load(field)
    values, gradients, statuses = f.sample(arm.q)
    np.testing.assert_array_equal(arm.field_value, values)
    np.testing.assert_array_equal(arm.field_gradient, gradients)
    assert list(arm.field_status) == [csef.status_name(int(s)) for s in statuses]
    for i in range(n):
        s = f.sample(arm.q[i])
        assert s.value == arm.field_value[i]
    norm = np.linalg.norm(gradients, axis=1, keepdims=True)
    expected = np.where(norm > 0, -gradients / np.where(norm > 0, norm, 1), 0.0)
    assert np.abs(arm.improvement - expected).max() <= 1e-15
    inside = statuses == csef.Status.Ok
    summary = arm.summary
    assert summary["field_inside"] == inside.sum()
    if inside.any():
        assert abs(summary["field_mean"] - values[inside].mean()) <= 1e-12
    assert repr(a).endswith(f", field {field} (csef)>")
    rows = tool_frames(tmp_path, "--field", str(field))
    assert [float(r["field_value"]) for r in rows] == list(arm.field_value)
    assert [r["field_status"] for r in rows] == list(arm.field_status)
    with pytest.raises(csef.Error) as e:
        csef.assess(SAMPLE, field=field, arm="left")
    assert str(e.value) == tool_error(str(SAMPLE), "--field", str(field), "--arm", "left",
                                      "--out", str(tmp_path / "x"))



def long_recording(path, frames):
    """The sample's frames repeated to `frames` frames (a long recording of the same reach)."""
    head, motion = SAMPLE.read_text().split("MOTION\n", 1)
    lines = motion.strip("\n").split("\n")
    rows = lines[2:]
    path.write_text(head + "MOTION\nFrames: %d\n%s\n" % (frames, lines[1]) +
                    "".join(rows[i % len(rows)] + "\n" for i in range(frames)))
    return path


def test_a_long_recording_is_drawn_per_time_bin(field, tmp_path):
    import sys
    sys.path.insert(0, str(SOURCE / "tools"))
    import assessment_figure as fig
    # The bins against a brute force: each frame in the bin its time falls in, every bin's
    # frames contiguous, the worst frame of each bin its maximum.
    t = np.sort(np.random.default_rng(3).uniform(0.0, 50.0, 5000))
    starts, centres, width = fig.time_bins(t, np)
    assert width == (t[-1] - t[0]) / fig.BINS and len(starts) <= fig.BINS and starts[0] == 0
    index = np.minimum(np.floor((t - t[0]) / width), fig.BINS - 1)
    for b, (lo, hi) in enumerate(zip(starts, list(starts[1:]) + [len(t)])):
        assert np.all(index[lo:hi] == index[lo]) and (hi == len(t) or index[hi] != index[lo])
        assert abs(centres[b] - (t[0] + (index[lo] + 0.5) * width)) <= 1e-12
    values = np.random.default_rng(4).normal(size=len(t))
    worst = np.maximum.reduceat(values, starts)
    for b, (lo, hi) in enumerate(zip(starts, list(starts[1:]) + [len(t)])):
        assert worst[b] == values[lo:hi].max()
    assert fig.time_bins(t[: 2 * fig.BINS], np) is None  # room for every frame: drawn as is

    # The whole figure of a 3000-frame recording with a field: drawn per bin, the same layout.
    a = csef.assess(long_recording(tmp_path / "long.bvh", 3000), field=field)
    assert len(a.arms["right"].rula) == 3000
    a.write(tmp_path / "long")
    csef.assess(SAMPLE, field=field).write(tmp_path / "short")
    assert png_size(tmp_path / "long/timeline.png") == png_size(tmp_path / "short/timeline.png")

def test_the_example_of_docs_python_md_runs(tmp_path, monkeypatch, capsys):
    # The block under "## Recorded motion", exactly as the page shows it, from a folder
    # holding the sample recording.
    import re
    import shutil
    page = (SOURCE / "docs" / "python.md").read_text()
    section = page[page.index("\n## Recorded motion: `csef.assess`\n"):]
    block = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    (tmp_path / "recordings").mkdir()
    shutil.copy(SAMPLE, tmp_path / "recordings")
    monkeypatch.chdir(tmp_path)
    exec(compile(block, "docs/python.md", "exec"), {})
    assert (tmp_path / "sample-assessment" / "frames.csv").is_file()


def test_a_path_that_is_not_utf8(sample, tmp_path):
    path = os.fsencode(tmp_path) + b"/reach_\xff.bvh"
    with open(path, "wb") as f:
        f.write(SAMPLE.read_bytes())
    a = csef.assess(path)
    assert os.fsencode(a.recording) == path
    np.testing.assert_array_equal(a.arms["right"].q, sample.arms["right"].q)
    a.write(os.fsdecode(path) + "-out", figures=False)
    assert os.path.isfile(path + b"-out/frames.csv")
    with pytest.raises(csef.Error) as e:
        csef.assess(path + b".missing")
    assert os.fsencode(str(e.value)).startswith(path + b".missing: ")
