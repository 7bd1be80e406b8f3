# Type stubs of the csef package (the extension csef._csef); docs/python.md has the details.
from typing import Any, Callable, Iterator, Optional, Sequence, Union
import enum
import os

import numpy as np
import numpy.typing as npt

from . import planner as planner, rula as rula, study as study

__version__: str

ArrayLike = Union[npt.ArrayLike, Sequence[float]]
# Every path argument: a str, bytes or os.PathLike (os.fsencode gives the file system's name).
PathArg = Union[str, bytes, "os.PathLike[str]", "os.PathLike[bytes]"]

class Error(RuntimeError):
    """A csef library error; the message is the one line the csef tool prints."""

class Status(enum.IntEnum):
    Ok = 0
    OutOfBounds = 1
    InvalidInput = 2
    DimensionMismatch = 3
    NotLoaded = 4

def status_name(code: int) -> str: ...

class Axis:
    name: str
    units: str           # 'rad' or 'm'
    long_name: str
    min: float           # units
    max: float           # units
    count: int
    spacing: float       # units
    nodes: npt.NDArray[np.float64]

class Sample:
    value: float                      # weighted rad
    gradient: npt.NDArray[np.float64]  # (D,), per axis unit
    status: Status
    def __iter__(self) -> Iterator[Any]: ...

class Samples:
    values: npt.NDArray[np.float64]     # (...,): q's leading shape
    gradients: npt.NDArray[np.float64]  # (..., D)
    statuses: npt.NDArray[np.uint8]     # (...,) Status codes
    def __iter__(self) -> Iterator[Any]: ...
    def __len__(self) -> int: ...       # the first leading axis

class Field:
    path: str
    closed: bool
    kind: str                 # 'csef' or 'tsef'
    model: Optional[str]
    dim: int
    shape: tuple[int, ...]    # grid points per axis
    axes: list[Axis]
    metadata: dict[str, Any]
    interpolation: str        # 'linear' or 'hermite'
    layer_names: list[str]
    values: npt.NDArray[np.float32]
    q_star: Optional[npt.NDArray[np.float32]]
    branch_count: Optional[npt.NDArray[np.float32]]
    reachable: Optional[npt.NDArray[np.float32]]
    def layer(self, name: str) -> npt.NDArray[np.float32]: ...
    # q of shape (D,) -> Sample; (..., D) -> Samples of q's leading shape.
    def sample(self, q: ArrayLike, check: bool = True) -> Union[Sample, Samples]: ...
    # The values alone: a float for q of shape (D,), else an array of q's leading shape.
    def __call__(self, q: ArrayLike,
                 check: bool = True) -> Union[float, npt.NDArray[np.float64]]: ...
    # xarray.DataArray, or with gradient=True an xarray.Dataset (xarray imported on call).
    def to_xarray(self, *, gradient: bool = False) -> Any: ...
    def close(self) -> None: ...
    def __enter__(self) -> "Field": ...
    def __exit__(self, *args: Any) -> None: ...

def load(path: PathArg) -> Field: ...
# progress(done, total): nodes or voxels baked over all arms, on the calling thread.
def bake(config: PathArg, *, out: Optional[PathArg] = None, threads: Optional[int] = None,
         quiet: bool = True, max_memory: int = 4 << 30,
         progress: Optional[Callable[[int, int], Any]] = None) -> list[dict[str, Any]]: ...

# Recorded motion graded frame by frame (docs/python.md, "Recorded motion: csef.assess");
# every array has one entry (row) per frame, n frames.
class ArmResult:
    arm: str                                        # 'right' or 'left'
    source: str                                     # the recording's joints or coordinates
    q: npt.NDArray[np.float64]                      # (n, 4) rad
    within_limits: npt.NDArray[np.bool_]            # (n,)
    axial_held: npt.NDArray[np.bool_]               # (n,)
    rula: npt.NDArray[np.int32]                     # (n,) grand score 1..7
    action_level: npt.NDArray[np.int32]             # (n,) 1..4
    upper_arm: npt.NDArray[np.int32]
    upper_arm_position: npt.NDArray[np.int32]
    lower_arm: npt.NDArray[np.int32]
    wrist: npt.NDArray[np.int32]
    wrist_twist: npt.NDArray[np.int32]
    score_a: npt.NDArray[np.int32]
    score_b: npt.NDArray[np.int32]
    wrist_arm: npt.NDArray[np.int32]
    neck_trunk_leg: npt.NDArray[np.int32]
    abducted: npt.NDArray[np.bool_]
    across_midline: npt.NDArray[np.bool_]
    out_to_side: npt.NDArray[np.bool_]
    elevation_deg: npt.NDArray[np.float64]
    extension_deg: npt.NDArray[np.float64]
    abduction_deg: npt.NDArray[np.float64]
    elbow_flexion_deg: npt.NDArray[np.float64]
    hand_lateral_m: npt.NDArray[np.float64]
    surrogate: npt.NDArray[np.float64]              # (n,) in [1, 7]
    surrogate_gradient: npt.NDArray[np.float64]     # (n, 4) per rad
    # With a field (None without): D = the field's dimension.
    field_value: Optional[npt.NDArray[np.float64]]     # (n,)
    field_gradient: Optional[npt.NDArray[np.float64]]  # (n, D) per axis unit
    improvement: Optional[npt.NDArray[np.float64]]     # (n, D) -grad/|grad|
    field_status: Optional[npt.NDArray[np.str_]]       # (n,) 'ok', 'out_of_bounds', ...
    summary: dict[str, Any]

class Assessment:
    recording: str
    format: str                      # 'bvh', 'mot' or 'sto'
    notes: list[str]
    time: npt.NDArray[np.float64]    # (n,) s
    height_m: float
    subject: Optional[str]           # the bake config, None for the default subject
    field: Optional[str]
    field_kind: Optional[str]        # 'csef', 'tsef' or None
    field_axes: list[str]
    field_units: list[str]
    arms: dict[str, ArmResult]       # 'right' first
    def summary_markdown(self) -> str: ...
    def csv(self) -> str: ...
    def write(self, out: PathArg, figures: bool = True) -> None: ...

def assess(recording: PathArg, subject: Optional[PathArg] = None, field: Optional[PathArg] = None,
           arm: Optional[str] = None, joints: Optional[dict[str, str]] = None) -> Assessment: ...
