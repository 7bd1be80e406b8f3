"""csef: configuration-space ergonomic fields from Python (docs/python.md).

    import csef
    f = csef.load("out/upper_limb_4dof.h5")      # a baked field file
    s = f.sample([0.0, 0.3, 0.0, 0.5])           # one point: s.value, s.gradient, s.status
    values, gradients, statuses = f.sample(q)    # q of shape (..., D): arrays of shape (...)
    f(q), f.shape, f.axes, f.to_xarray()         # values alone; grid; axes; xarray.DataArray
    csef.bake("configs/paper_2dof.ini", out="out/paper_2dof.h5", progress=print)
    csef.rula.score([0, 0.5, 0, 0.5])["score"]   # RULA grand score; (..., 4) for a batch
    csef.planner.case2(f2, q0, target)           # paths and Table I metrics
    a = csef.assess("recordings/sample_reach.bvh")  # recorded motion, frame by frame
    a.arms["right"].rula, a.arms["right"].summary  # (n,) grand scores; time per action level

Units: joint axes and postures in rad, task-space axes, hand paths and targets in m, field
values in weighted rad (the CSEF f_e, the TSEF F_e), gradients per axis unit.
"""

from ._csef import (ArmResult, Assessment, Axis, Error, Field, Sample, Samples, Status,
                    __version__, assess, bake, load, status_name)
from . import planner, rula, study

__all__ = ["ArmResult", "Assessment", "Axis", "Error", "Field", "Sample", "Samples", "Status",
           "assess", "bake", "load", "planner", "rula", "status_name", "study", "__version__"]
