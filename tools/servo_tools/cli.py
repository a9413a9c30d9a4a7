"""What the console commands share: where the checkout is (for their default paths) and
the `inst.var=value` override syntax of servo-ssp and servo-osp."""
from __future__ import annotations

import os
from pathlib import Path


def project_root(start: str | os.PathLike | None = None) -> Path:
    """The servo-fmu checkout that contains `start` (default: the current directory): the
    nearest ancestor holding Cargo.toml and build-fmu/. Without one, `start` itself, so the
    defaults below become paths relative to where the command runs."""
    here = Path(start or os.getcwd()).resolve()
    for d in (here, *here.parents):
        if (d / "Cargo.toml").is_file() and (d / "build-fmu").is_dir():
            return d
    return here


def default_fmu_dir() -> Path:
    """Where build-fmu writes the FMUs: <checkout>/target/fmu."""
    return project_root() / "target" / "fmu"


def parse_value(text: str):
    """"true"/"false" -> bool, an integer literal -> int, anything else -> float."""
    v = text.strip()
    if v.lower() in ("true", "false"):
        return v.lower() == "true"
    try:
        return int(v)
    except ValueError:
        return float(v)


def parse_sets(items) -> dict:
    """["controller.constraint.c1=0.03", ...] -> {"controller": {"constraint.c1": 0.03}}"""
    out: dict = {}
    for item in items or []:
        key, sep, value = item.partition("=")
        inst, dot, name = key.partition(".")
        if not (sep and dot and inst and name):
            raise ValueError(f"override {item!r} is not of the form instance.variable=value")
        out.setdefault(inst, {})[name] = parse_value(value)
    return out


def report_problems(problems, path) -> int:
    """Prints each validation problem and the written path; the command's exit status."""
    for p in problems:
        print("problem:", p)
    print(path)
    return 1 if problems else 0
