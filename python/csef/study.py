"""The studies of csef::study (docs/study.md): the paper's Table I experiment and the
closed-loop simulations of its HRC tasks, the same library calls and output files as
`csef experiment table1` and `csef simulate`.

    import csef
    r = csef.study.table1("configs/table1_2dof.ini", "out/table1", random=100, figures=False)
    print(r["markdown"])
    print(csef.study.simulate("configs/sim_guidance.ini", "out/sim", figures=False))
"""

from ._csef import study as _study

table1 = _study.table1
__all__ = ["table1"]
if hasattr(_study, "simulate"):  # built with the simulation (csef::sim)
    simulate = _study.simulate
    __all__.append("simulate")
