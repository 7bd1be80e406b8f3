# Type stubs of the csef package (the extension csef._csef); docs/python.md has the details.
from typing import Any, Iterator, Optional, Sequence, Union
import enum

import numpy as np
import numpy.typing as npt

from . import planner as planner, rula as rula, study as study

__version__: str

ArrayLike = Union[npt.ArrayLike, Sequence[float]]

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
    values: npt.NDArray[np.float64]     # (n,)
    gradients: npt.NDArray[np.float64]  # (n, D)
    statuses: npt.NDArray[np.uint8]     # (n,) Status codes
    def __iter__(self) -> Iterator[Any]: ...
    def __len__(self) -> int: ...

class Field:
    path: str
    closed: bool
    kind: str                 # 'csef' or 'tsef'
    model: Optional[str]
    dim: int
    axes: list[Axis]
    metadata: dict[str, Any]
    interpolation: str        # 'linear' or 'hermite'
    layer_names: list[str]
    values: npt.NDArray[np.float32]
    q_star: Optional[npt.NDArray[np.float32]]
    branch_count: Optional[npt.NDArray[np.float32]]
    reachable: Optional[npt.NDArray[np.float32]]
    def layer(self, name: str) -> npt.NDArray[np.float32]: ...
    def sample(self, q: ArrayLike, check: bool = True) -> Union[Sample, Samples]: ...
    def close(self) -> None: ...
    def __enter__(self) -> "Field": ...
    def __exit__(self, *args: Any) -> None: ...

def load(path: str) -> Field: ...
def bake(config: str, *, out: Optional[str] = None, threads: Optional[int] = None,
         quiet: bool = True, max_memory: int = 4 << 30) -> list[dict[str, Any]]: ...
