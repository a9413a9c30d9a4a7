"""The servo system every master here runs, and where the checkout keeps the FMUs.

What `cosim` and `python_master` (the masters), `cli` (the commands' shared arguments),
`ssp`, `osp` and `presets` need, in one module that imports none of them: the plant +
controller connections (design/fmus.md), the optional load's, the controller monitors the
tests and figures watch, `servo_system` (the instances and their FMUs), the components'
variables by name (`variables`, also of a `FunctionLoad`), a run's `Result`, and the
default paths.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy import read_model_description

# plant outputs -> controller inputs, controller u -> plant u (design/fmus.md)
SERVO_CONNECTIONS = [
    ("plant", "x", "controller", "x_meas"),
    ("plant", "v", "controller", "v_meas"),
    ("plant", "a", "controller", "a_meas"),
    ("plant", "PL", "controller", "PL_meas"),
    ("controller", "u", "plant", "u"),
]
# a load model between the rod motion and the plant's external force input
LOAD_CONNECTIONS = [
    ("plant", "x", "load", "x"),
    ("plant", "v", "load", "v"),
    ("load", "F_load", "plant", "F_load"),
]
# what the tests and figures watch on the controller
MONITORS = [("controller", n) for n in
            ("u", "z1", "z2", "z3", "ka1", "ka2", "ka3", "x_meas", "constraints_ok")]


def servo_system(fmu_dir, load_fmu=None):
    """The plant + controller system (+ the load when its FMU is given): ({instance:
    fmu_path}, connections)."""
    fmu_dir = Path(fmu_dir)
    fmus = {"plant": str(fmu_dir / "HydraulicServo.fmu"),
            "controller": str(fmu_dir / "TvblfController.fmu")}
    conns = list(SERVO_CONNECTIONS)
    if load_fmu is not None:
        fmus["load"] = load_fmu if not isinstance(load_fmu, (str, os.PathLike)) \
            else str(load_fmu)
        conns += LOAD_CONNECTIONS
    return fmus, conns


def project_root(start: str | os.PathLike | None = None) -> Path:
    """The servo-fmu checkout that contains `start` (default: the current directory): the
    nearest ancestor holding Cargo.toml and build-fmu/. Without one, `start` itself, so the
    default paths become paths relative to where the command runs."""
    here = Path(start or os.getcwd()).resolve()
    for d in (here, *here.parents):
        if (d / "Cargo.toml").is_file() and (d / "build-fmu").is_dir():
            return d
    return here


def default_fmu_dir() -> Path:
    """Where build-fmu writes the FMI 2.0 FMUs: <checkout>/target/fmu."""
    return project_root() / "target" / "fmu"


@dataclass
class Variable:
    vr: int
    type: str  # Real, Integer, Boolean, String
    causality: str


_MD_CACHE: dict = {}


def variables(fmu_path) -> dict[str, Variable]:
    """name -> Variable of an FMU (cached per path), or of a `FunctionLoad`."""
    if isinstance(fmu_path, FunctionLoad):
        return fmu_path.variables
    key = os.fspath(fmu_path)
    if key not in _MD_CACHE:
        md = read_model_description(key)
        _MD_CACHE[key] = {v.name: Variable(v.valueReference, v.type, v.causality)
                          for v in md.modelVariables}
    return _MD_CACHE[key]


@dataclass
class Result:
    """Samples after each step (t = h, 2h, ..., n h). ``values[(inst, var)]`` is an array;
    for ``run_python`` ``post`` holds the values read after the connection transfer.

    A run that an FMU stopped (``run_python(..., on_stop="return")``) holds the samples up
    to the last completed step; ``stopped_at`` is the communication point whose step
    failed, ``reason`` what the FMU logged for it (else the call's error), ``messages``
    every (status, category, message) the FMUs logged, when captured."""
    time: np.ndarray
    values: dict
    post: dict = field(default_factory=dict)
    log: str = ""
    stopped_at: float | None = None
    reason: str = ""
    messages: list = field(default_factory=list)

    def __getitem__(self, key):
        return self.values[key]

    @property
    def completed(self) -> bool:
        return self.stopped_at is None


class FunctionLoad:
    """A load given as a Python function, in the place of a load FMU (x, v in; F_load out):
    ``F_load = f(t, x, v)`` [N], the force the load exerts against the rod (the plant's input
    F_load = d of model.md [M1]: m x'' = A PL - b x' - d, so a positive value opposes positive
    motion), with x [m] and v [m/s] the rod's position and velocity.

    Under ``run_python`` it behaves as a direct-feedthrough FMU would: its output is
    computed when the master reads it, from the inputs the master last handed it and its
    own time t (the communication point it was stepped to). So a Jacobi master applies
    over [t_k, t_k + h] the force of the motion at t_{k-1} (what libcosim does with a load
    FMU such as RodLoad), and Gauss-Seidel with the load first the force of the motion at
    t_k. Only ``run_python`` can run it (libcosim and ecos load FMUs)."""

    inputs = ("x", "v")
    output = "F_load"

    def __init__(self, f, name: str | None = None):
        if not callable(f):
            raise TypeError(f"FunctionLoad: f must be callable F_load(t, x, v), got {f!r}")
        self.f = f
        self.name = name or getattr(f, "__name__", "F_load")
        self.variables = {n: Variable(i, "Real", "input") for i, n in enumerate(self.inputs)}
        self.variables[self.output] = Variable(len(self.inputs), "Real", "output")

    def __repr__(self):
        return f"FunctionLoad({self.name})"


def check_names(fmus, connections, record, start_values):
    for src, sv, dst, dv in connections:
        for inst, name in ((src, sv), (dst, dv)):
            if name not in variables(fmus[inst]):
                raise KeyError(f"{inst} ({fmus[inst]}) has no variable {name!r}")
    for inst, name in record:
        if name not in variables(fmus[inst]):
            raise KeyError(f"{inst} has no variable {name!r}")
    for inst, vals in (start_values or {}).items():
        for name in vals:
            if name not in variables(fmus[inst]):
                raise KeyError(f"{inst} has no variable {name!r}")
