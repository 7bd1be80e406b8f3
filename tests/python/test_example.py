"""examples/python/field_tour.py runs to the end."""

import os
import subprocess
import sys

from conftest import SOURCE


def test_field_tour(work):
    r = subprocess.run([sys.executable, str(SOURCE / "examples/python/field_tour.py"),
                        str(work / "tour")], capture_output=True, text=True, env=os.environ)
    assert r.returncode == 0, r.stderr
    assert "case 2: reached" in r.stdout and "RULA grand score" in r.stdout
