"""The CSEF planners (paper section IV: Case 1, Case 2, bimanual), the TSEF A* and PTP baselines on
loaded fields, with NumPy paths and the Table I metrics (docs/planner.md)."""

from ._csef import planner as _planner

case1 = _planner.case1
case2 = _planner.case2
ptp = _planner.ptp
bimanual = _planner.bimanual
tsef_astar = _planner.tsef_astar

__all__ = ["case1", "case2", "ptp", "bimanual", "tsef_astar"]
