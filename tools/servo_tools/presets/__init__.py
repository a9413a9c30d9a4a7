"""The presets of docs/model.md section 4 as SSP 1.0 parameter sets (`.ssv`), one file per
preset and FMU, in this package's folder (tools/servo_tools/presets/<preset>/<Model>.ssv):

    paper              PaperExample                                  (model.md 4.1)
    physical           ServoLoop, HydraulicServo, TvblfController    (model.md 4.2)
    physical-split     ServoLoop, HydraulicServo, TvblfController    (model.md 4.3)
    physical-gaussian  ServoLoop, HydraulicServo, TvblfController    (model.md 3.2, 4.2)

Each file sets every parameter of its FMU (the FMI 2.0 names; `start_values` maps them to
the FMI 3.0 arrays), so that it gives the preset whatever the instance held before. A
preset exists for an FMU only where its parameters can express it: the paper's state-space
plant and constant g are no parameters of ServoLoop, nor is a two-chamber plant one of
PaperExample.

The values come from the model layer, not from a copy: `servo-sim --preset P --parameters
MODEL` (servo-model/src/bin/servo-sim.rs) configures the FMU model with the preset of
servo_model::presets, reads every parameter through its variable table and checks that
setting them on a default model gives the preset back. `servo-preset generate` writes the
files from it (units from the committed modelDescription/<Model>.xml);
tests/python/test_presets.py checks that the committed files are what it writes.

`servo-preset` (servo_tools.presets_cli) applies a preset in one command with fmpy,
libcosim or ecos; `servo-ssp --preset` writes an .ssp whose bindings are the preset's.
"""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

from ..models import MODELS
from ..ssv import build_ssv, read_ssv, xml_bytes
from ..system import FunctionLoad, project_root

DIR = Path(__file__).resolve().parent
PRESETS = ("paper", "physical", "physical-split", "physical-gaussian")
SECTION = {"paper": "model.md 4.1", "physical": "model.md 4.2",
           "physical-split": "model.md 4.3", "physical-gaussian": "model.md 3.2 and 4.2"}


class NotExpressible(ValueError):
    """A preset that an FMU's parameters cannot express (servo-sim's reason)."""


def ssv_path(preset: str, model: str, root=DIR) -> Path:
    return Path(root) / preset / f"{model}.ssv"


def available(root=DIR) -> dict:
    """{preset: [models with a parameter set]}, in the orders of PRESETS and MODELS."""
    return {p: [m for m in MODELS if ssv_path(p, m, root).is_file()] for p in PRESETS}


def values(preset: str, model: str) -> dict:
    """{parameter: value} of a preset for an FMU model (FMI 2.0 names)."""
    if preset not in PRESETS:
        raise KeyError(f"unknown preset {preset!r} (one of {', '.join(PRESETS)})")
    path = ssv_path(preset, model)
    if not path.is_file():
        where = ", ".join(available()[preset])
        raise KeyError(f"preset {preset} has no parameter set for {model} (it has: {where})")
    return read_ssv(path)


def model_of(fmu) -> str:
    """The modelIdentifier of an FMU (its Co-Simulation one, else its model name)."""
    from fmpy import read_model_description

    md = read_model_description(os.fspath(fmu))
    cs = md.coSimulation or md.modelExchange
    return cs.modelIdentifier if cs is not None else md.modelName


def start_values(preset: str, fmu, overrides=None) -> dict:
    """The preset's values as start values of this FMU for fmpy's simulate_fmu, plus the
    overrides: by name for FMI 2.0; for FMI 3.0 the indexed names of a vector parameter
    (gain.gamma1..3) become its array (gain.gamma = [..])."""
    from fmpy import read_model_description

    md = read_model_description(os.fspath(fmu))
    model = model_of(fmu)
    vals = values(preset, model)
    if md.fmiVersion.startswith("3"):
        changed = []
        for v in md.modelVariables:
            if v.shape and len(v.shape) == 1:
                parts = [f"{v.name}{i}" for i in range(1, v.shape[0] + 1)]
                if all(p in vals for p in parts):
                    vals[v.name] = [vals.pop(p) for p in parts]
            # FMI 3.0 2.2.4: a structural parameter is set in Configuration Mode only, which
            # simulate_fmu does not enter: one at its start value is left out, another refused
            if v.causality == "structuralParameter" and v.name in vals:
                if float(vals[v.name]) == float(v.start):
                    del vals[v.name]
                else:
                    changed.append(f"{v.name} = {vals[v.name]} (start {v.start})")
        if changed:
            raise NotExpressible(
                f"preset {preset} changes the structural parameters {', '.join(changed)} of "
                f"the FMI 3.0 {model}: they can be set in Configuration Mode only, which "
                "fmpy's simulate_fmu does not enter; use the FMI 2.0 archive (target/fmu)")
    names = {v.name for v in md.modelVariables}
    missing = sorted(set(vals) - names)
    if missing:
        raise KeyError(f"{fmu}: no variables {missing} for preset {preset}")
    vals.update(overrides or {})
    return vals


def system_values(preset: str, fmus: dict) -> dict:
    """{instance: {parameter: value}} of a preset for a system {instance: fmu_path} (as
    servo_tools.cosim runs it): each servo FMU gets its parameter set; a component that is
    not one of the servo FMUs (a load FMU, a FunctionLoad) gets none."""
    out = {}
    for inst, path in fmus.items():
        if isinstance(path, FunctionLoad):
            continue
        model = model_of(path)
        if model in MODELS:
            out[inst] = values(preset, model)
    return out


def simulate(preset: str, fmu, overrides=None, **kwargs):
    """fmpy.simulate_fmu of one FMU with a preset applied (then `overrides`, {name: value},
    on top); the other arguments go to simulate_fmu."""
    from fmpy import simulate_fmu

    return simulate_fmu(os.fspath(fmu), start_values=start_values(preset, fmu, overrides),
                        **kwargs)


# --- generation from the model layer -------------------------------------------------------

def servo_sim_command(root=None) -> list:
    """How to run servo-sim: `cargo run --release -q -p servo-model --bin servo-sim --` in
    the checkout (cargo rebuilds it when the model changed)."""
    return ["cargo", "run", "--release", "-q", "-p", "servo-model", "--bin", "servo-sim", "--"]


def parameter_lines(preset: str, model: str, command=None, root=None) -> list:
    """[(name, type, value text)] of `servo-sim --preset P --parameters MODEL`; raises
    NotExpressible with servo-sim's reason when the FMU cannot express the preset."""
    root = Path(root or project_root())
    cmd = list(command or servo_sim_command()) + ["--preset", preset, "--parameters", model]
    r = subprocess.run(cmd, cwd=root, capture_output=True, text=True)
    if r.returncode == 2:
        raise NotExpressible(r.stderr.strip())
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stderr}")
    out = []
    for line in r.stdout.splitlines():
        name, typ, text = line.split("\t")
        out.append((name, typ, text))
    return out


def _typed(typ, text):
    return {"Real": float, "Integer": int, "Boolean": lambda s: s == "true"}[typ](text)


def generate(out_dir=DIR, md_dir=None, command=None, root=None, progress=False) -> dict:
    """Writes <out_dir>/<preset>/<Model>.ssv for every preset and FMU that can express it
    (servo-sim decides), units from <md_dir>/<Model>.xml (default: the checkout's
    modelDescription/). Checks that the set names exactly the model description's
    parameters. Returns {preset: [models written]}."""
    from fmpy import read_model_description

    root = Path(root or project_root())
    md_dir = Path(md_dir or root / "modelDescription")
    mds = {m: read_model_description(str(md_dir / f"{m}.xml")) for m in MODELS}
    pairs = [(p, m) for p in PRESETS for m in MODELS]
    if progress:
        from tqdm import tqdm
        pairs = tqdm(pairs, desc="servo-sim --parameters", unit="set", leave=False)
    written = {p: [] for p in PRESETS}
    for preset, model in pairs:
        try:
            lines = parameter_lines(preset, model, command, root)
        except NotExpressible:
            continue
        md = mds[model]
        params = {v.name: v.type for v in md.modelVariables if v.causality == "parameter"}
        got = {name: typ for name, typ, _ in lines}
        if got != params:
            raise RuntimeError(f"servo-sim's parameters of {model} are not its model "
                               f"description's: {sorted(set(got) ^ set(params))} "
                               f"(types: {[n for n in got if got[n] != params.get(n)]})")
        typed = [(name, typ, _typed(typ, text)) for name, typ, text in lines]
        tree = build_ssv(typed, md, preset,
                         description=f"servo-fmu preset {preset} ({SECTION[preset]}) as "
                                     f"{model}'s parameters; written by servo-preset generate "
                                     "from servo-sim --parameters")
        path = ssv_path(preset, model, out_dir)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(xml_bytes(tree))
        written[preset].append(model)
    return written
