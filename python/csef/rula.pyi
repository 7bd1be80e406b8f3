# Type stubs of csef.rula (docs/python.md, "RULA").
from typing import Any, Optional, Sequence, Union

import numpy.typing as npt

def score(q: Union[npt.ArrayLike, Sequence[float]], *, subject: Optional[str] = None,
          arm: Optional[str] = None) -> dict[str, Any]: ...
