"""Shared helpers of the csef figure scripts: matplotlib with the Agg backend (files only,
no display), CSV reading with numpy, one-line errors."""
import sys


def fail(message):
    print(message)
    sys.exit(2)


def pyplot():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy  # noqa: F401
    except ImportError as e:
        fail("matplotlib and numpy are needed for figures (Debian: python3-matplotlib "
             "python3-numpy): %s" % e)
    return plt


def read_csv(path):
    """A CSV with a header row as a dict of column name -> numpy array (numbers) or list."""
    import csv
    import numpy as np
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail("%s: %s" % (path, e.strerror))
    if not rows:
        fail("%s: empty file" % path)
    header, body = rows[0], rows[1:]
    cols = {}
    for i, name in enumerate(header):
        values = [r[i] for r in body if len(r) == len(header)]
        try:
            cols[name] = np.array([float(v) for v in values])
        except ValueError:
            cols[name] = values
    return cols
