"""RULA (McAtamney and Corlett 1993) of upper-limb postures: the discrete score with all its
parts and the differentiable surrogate with its gradient (docs/assessment.md)."""

from ._csef import rula as _rula

score = _rula.score

__all__ = ["score"]
