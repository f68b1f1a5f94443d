"""Result types of the gaitcont module: plain attribute records holding numpy arrays.

The C++ bindings fill them; every attribute is documented with the function that returns
it (and in docs/python.md). ``to_dict()`` gives the attributes as a dict.
"""

import types

import numpy as np

__all__ = ["Result", "Table", "Trajectory", "Gait", "Walk", "Branch", "BranchEvent",
           "Continuation", "Curve", "Optimization", "Sensitivity", "Lyapunov", "OrbitDiagram",
           "FloorSteps"]


class Result(types.SimpleNamespace):
    """A record of named results (attributes); ``to_dict()`` returns them as a dict."""

    def to_dict(self):
        return dict(vars(self))

    def __repr__(self):
        parts = []
        for key, value in vars(self).items():
            if key in ("report", "solver_report", "brief"):
                continue
            if isinstance(value, np.ndarray):
                parts.append(f"{key}=<array {value.shape} {value.dtype}>")
            elif isinstance(value, (Table, list, dict)) or (isinstance(value, str) and len(value) > 60):
                size = value.data.shape if isinstance(value, Table) else len(value)
                parts.append(f"{key}=<{type(value).__name__} {size}>")
            else:
                parts.append(f"{key}={value!r}")
        return f"gaitcont.{type(self).__name__}({', '.join(parts)})"

    def __str__(self):
        report = vars(self).get("report")
        return report if isinstance(report, str) else repr(self)


class Table:
    """An (n, k) float64 array ``data`` with named columns ``columns`` (a tuple of k names).

    ``table["speed"]`` is a column (a view of shape (n,)); ``len(table)`` is n;
    ``table.to_dict()`` gives {column: array}.
    """

    __slots__ = ("data", "columns")

    def __init__(self, data, columns):
        self.data = np.asarray(data, dtype=float)
        self.columns = tuple(columns)
        if self.data.ndim != 2 or self.data.shape[1] != len(self.columns):
            raise ValueError(f"data: shape {self.data.shape} does not match {len(self.columns)} columns")

    def __getitem__(self, name):
        try:
            return self.data[:, self.columns.index(name)]
        except ValueError:
            raise KeyError(f"no column {name!r}; columns are {', '.join(self.columns)}") from None

    def __contains__(self, name):
        return name in self.columns

    def __len__(self):
        return self.data.shape[0]

    @property
    def shape(self):
        return self.data.shape

    def to_dict(self):
        return {c: self.data[:, i] for i, c in enumerate(self.columns)}

    def __repr__(self):
        return f"gaitcont.{type(self).__name__}(shape={self.data.shape}, columns={self.columns})"


class Trajectory(Table):
    """A sampled trajectory: column "t" (time, s) then the model's trajectory columns
    (torso_biped: theta1, theta2, theta3, dtheta1, dtheta2, dtheta3, u1, u2, E, Xg, Zg)."""

    __slots__ = ()


class Gait(Result):
    """A periodic gait (gaitcont.gait)."""


class Walk(Result):
    """A walk of several steps (gaitcont.simulate)."""


class Branch(Result):
    """A branch of gaits in one parameter (gaitcont.branch, gaitcont.continue_)."""


class BranchEvent(Result):
    """A located event of a branch, or one of its ends."""


class Continuation(Result):
    """The branches of one continuation run (gaitcont.continue_); iterable over them."""

    def __iter__(self):
        return iter(self.branches)

    def __len__(self):
        return len(self.branches)

    def __getitem__(self, index):
        return self.branches[index]


class Curve(Result):
    """A bifurcation curve in two parameters (gaitcont.curve)."""


class Optimization(Result):
    """The fastest stable gait found (gaitcont.optimize)."""


class Sensitivity(Result):
    """The gait sensitivity norm of a gait (gaitcont.sensitivity)."""


class Lyapunov(Result):
    """Lyapunov exponents of the return map along a walk (gaitcont.lyapunov)."""


class OrbitDiagram(Result):
    """An orbit diagram over one parameter (gaitcont.orbit)."""


class FloorSteps(Result):
    """The largest step down and up a gait survives (gaitcont.floor_steps)."""
