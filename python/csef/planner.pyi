# Type stubs of csef.planner (docs/python.md, "Planners"). Every planner returns a dict of
# NumPy paths (q rad, hand m, time s, f_e weighted rad), status, message and metrics.
from typing import Any, Optional, Sequence, Union

import numpy.typing as npt

from . import Field

Vector = Union[npt.ArrayLike, Sequence[float]]

def case1(field: Field, q0: Vector, *, p0: Optional[Vector] = None, step: float = 0.01,
          tolerance: float = 1e-3, max_iterations: int = 20000,
          max_joint_speed: float = 1.0) -> dict[str, Any]: ...
def case2(field: Field, q0: Vector, target: Vector, *, tsef: Optional[Field] = None,
          p0: Optional[Vector] = None, step: float = 0.01, w_goal: float = 1.0,
          w_grad: float = 0.5, w_noise: float = 0.05, seed: int = 1, tol_m: float = 1e-4,
          max_iterations: int = 20000, max_joint_speed: float = 1.0) -> dict[str, Any]: ...
def ptp(field: Field, q0: Vector, target: Vector, *, p0: Optional[Vector] = None,
        waypoints: int = 101, max_hand_speed: float = 0.5,
        min_duration: float = 0.5) -> dict[str, Any]: ...
def tsef_astar(tsef: Field, q0: Vector, target: Vector, *, lambda_: float = 0.02,
               max_expansions: int = 1000000, jump_rad: float = 0.5,
               swivel_samples: int = 128) -> dict[str, Any]: ...
def bimanual(left: Field, right: Field, q0_left: Vector, q0_right: Vector,
             target_left: Vector, target_right: Vector, *, p0_left: Optional[Vector] = None,
             p0_right: Optional[Vector] = None, d_task: float = ...,
             eps: float = 1e-3, max_iterations: int = 20000) -> dict[str, Any]: ...
