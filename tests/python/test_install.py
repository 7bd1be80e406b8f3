"""After `cmake --install`, the package imports from <prefix>/lib/python3/dist-packages and
finds the installed libcsef_*.so through its rpath (no LD_LIBRARY_PATH)."""

import os
import pathlib
import subprocess
import sys

import pytest

BUILD = os.environ.get("CSEF_BUILD_DIR")
CMAKE = os.environ.get("CSEF_CMAKE", "cmake")


@pytest.mark.skipif(not BUILD, reason="CSEF_BUILD_DIR not set (run through ctest)")
def test_installed_package(work, fields):
    prefix = work / "prefix"
    subprocess.run([CMAKE, "--install", BUILD, "--prefix", str(prefix)], check=True,
                   stdout=subprocess.DEVNULL)
    site = prefix / "lib/python3/dist-packages"
    assert (site / "csef/__init__.py").exists() and (site / "csef/__init__.pyi").exists()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_LIBRARY_PATH")}
    env["PYTHONPATH"] = str(site)
    script = ("import csef, sys; f = csef.load(sys.argv[1]); "
              "print(csef.__file__); print(f.sample([0.5, -0.5]).value)")
    r = subprocess.run([sys.executable, "-c", script, str(fields["planar"])], env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    where, value = r.stdout.split()
    assert pathlib.Path(where).resolve().is_relative_to(site.resolve())
    ldd = subprocess.run(["ldd", str(next((site / "csef").glob("_csef*.so")))],
                         capture_output=True, text=True, env=env).stdout
    libs = [line for line in ldd.splitlines() if "libcsef_" in line]
    assert libs and all(str(prefix.resolve()) in line or str(prefix) in line for line in libs), ldd
