"""What the console commands share: where the checkout is (for their default paths), and
the system arguments of servo-ssp and servo-osp (`--fmu-dir`, `--load`, `--set
inst.var=value ...`)."""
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


def add_system_arguments(ap) -> None:
    """--fmu-dir, --load and --set on an argparse parser."""
    ap.add_argument("--fmu-dir", default=str(default_fmu_dir()),
                    help="the servo FMUs (default: target/fmu of the checkout)")
    ap.add_argument("--load", help="a load FMU (x, v in; F_load out) to include")
    ap.add_argument("--set", nargs="*", default=[], metavar="INST.VAR=VALUE",
                    help="start-value overrides")


def system_from_arguments(ap, a):
    """(fmus, connections, overrides) of servo_tools.cosim.servo_system from the parsed
    arguments; a malformed override is a usage error."""
    from .cosim import servo_system

    try:
        overrides = parse_sets(a.set)
    except ValueError as e:
        ap.error(str(e))
    fmus, conns = servo_system(a.fmu_dir, a.load)
    return fmus, conns, overrides


def report_problems(problems, path) -> int:
    """Prints each validation problem and the written path; the command's exit status."""
    for p in problems:
        print("problem:", p)
    print(path)
    return 1 if problems else 0
