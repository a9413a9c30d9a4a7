"""What the console commands share: the system arguments of servo-ssp and servo-osp
(`--fmu-dir`, `--load`, `--set inst.var=value ...`), the parsing of `inst.var=value`
overrides, and the problem report. Where the checkout is comes from `system` (re-exported
here for the commands)."""
from __future__ import annotations

from .system import default_fmu_dir, project_root, servo_system  # noqa: F401  (re-exported)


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
