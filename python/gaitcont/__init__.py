"""gaitcont: limit cycles, stability and continuation of walking robots with impacts.

The C++ library is the only implementation; this package exposes it (docs/python.md):

    import gaitcont
    p = gaitcont.Params("data/params/table1.yaml", psi=0.05)   # or a dict, or keywords
    g = gaitcont.gait(p)                        # fixed point, figures, multipliers
    w = gaitcont.simulate(p, steps=20)          # per-step table and dense trajectory
    b = gaitcont.branch(p, param="l_T", from_=0.0, to=1.0, start=0.3)
    o = gaitcont.optimize(p, algorithm="cobyla")
    c = gaitcont.curve(p, from_event="pd", param="l_T", from_=0.0, to=1.0,
                       param2="R", from2=0.0, to2=0.45)   # a bifurcation in two parameters
    s = gaitcont.sensitivity(p, disturbances=["floor"])   # gait sensitivity norm
    l = gaitcont.lyapunov(p, steps=500)         # Lyapunov exponents along a walk
    d = gaitcont.orbit(p, param="gamma", from_=0.07, to=0.09)   # orbit diagram
    f = gaitcont.floor_steps(p)                 # largest step down / up survived
    gaitcont.load_plugin("libmy_walker.so")     # a model plugin (docs/plugins.md)

Options are keyword arguments named as the command line's; results are plain objects
with numpy arrays; bad input raises ValueError naming the field; the GIL is released
during computations and Ctrl-C (KeyboardInterrupt) stops them.
"""

from ._gaitcont import (Params, __version__, branch, continue_, curve, floor_steps,  # noqa: F401
                        gait, load_plugin, lyapunov, models, optimize, orbit, sensitivity,
                        simulate)
from ._types import (Branch, BranchEvent, Continuation, Curve, FloorSteps, Gait,  # noqa: F401
                     Lyapunov, Optimization, OrbitDiagram, Result, Sensitivity, Table,
                     Trajectory, Walk)

__all__ = ["Params", "models", "load_plugin", "simulate", "gait", "branch", "continue_", "curve",
           "optimize", "sensitivity", "lyapunov", "orbit", "floor_steps",
           "Result", "Table", "Trajectory", "Gait", "Walk", "Branch", "BranchEvent",
           "Continuation", "Curve", "Optimization", "Sensitivity", "Lyapunov", "OrbitDiagram",
           "FloorSteps", "__version__"]
