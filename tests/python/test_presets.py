"""The presets as SSP parameter sets (servo_tools.presets, tools/servo_tools/presets/*/*.ssv):
generated from the model layer (servo-sim --parameters), valid SSV, and applying one gives
exactly the run with the preset's values set by hand, with fmpy (Python and command line),
libcosim and ecos (through an .ssp whose bindings are the preset's), on one FMU and on the
split pair.

"By hand" is what docs/model.md section 4 says each preset changes against the FMU's own
defaults: the values below are written here, not read from the .ssv files. Equal means
bit-identical: the same parameter values reach the same model through either path."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from lxml import etree

from servo_tools import cosim, presets, ssp
from servo_tools.ssv import read_ssv

BIN = Path(sys.executable).parent
# docs/model.md 4.3: the split pair's defaults are the physical preset with c3 = 3, gamma1 = 100
SPLIT = {"constraint.c3": 3.0, "gain.gamma1": 100.0}
PHYSICAL = {"constraint.c3": 0.3, "gain.gamma1": 20.0}
# model.md 3.2 / presets.rs: 3 x 3 Gaussian nodes over (x1/c1, x2/c2), Theta = (1, 1000, 0.01)
GAUSS = {"net.gaussian": True, "net.grid1": 3, "net.grid2": 3, "net.grid3": 1,
         "net.scale_x1": 0.025, "net.scale_x2": 0.06, "net.scale_x3": 0.0,
         "adapt.Theta2": 1000.0, "adapt.Theta3": 1e-2}
# (preset, FMU) -> the start values that make the FMU's defaults that preset
BY_HAND = {
    ("paper", "PaperExample"): {},
    ("physical", "ServoLoop"): {},
    ("physical-split", "ServoLoop"): SPLIT,
    ("physical-gaussian", "ServoLoop"): GAUSS,
}
# preset -> the split pair's start values (the pair's defaults are physical-split)
PAIR_BY_HAND = {
    "physical": {"controller": PHYSICAL},
    "physical-split": {},
    "physical-gaussian": {"controller": {**PHYSICAL, **GAUSS}},
}
OUT = ["x1", "z1", "z2", "z3", "u", "W1", "W2", "W3", "constraints_ok"]
PAIR_REC = [("plant", "x"), ("controller", "z1"), ("controller", "z3"), ("controller", "u")]
# the pair over 0..0.1 s at 1 ms (the physical preset's narrow z3 barrier is crossed at
# 0.15 s under a Jacobi master at this step: that is why the split preset exists)
H, N = 1e-3, 100


def test_every_preset_has_its_parameter_sets():
    got = presets.available()
    assert got["paper"] == ["PaperExample"]
    for p in ("physical", "physical-split", "physical-gaussian"):
        assert got[p] == ["HydraulicServo", "TvblfController", "ServoLoop"], p


def test_committed_sets_are_what_the_model_layer_writes(tmp_path):
    """servo-preset generate (servo-sim --parameters) reproduces every committed file."""
    written = presets.generate(tmp_path)
    assert written == presets.available()
    for p, models in written.items():
        for m in models:
            assert presets.ssv_path(p, m, tmp_path).read_bytes() == \
                presets.ssv_path(p, m).read_bytes(), f"{p}/{m}.ssv is stale: run servo-preset generate"


@pytest.mark.parametrize("preset,model", [("paper", "ServoLoop"), ("paper", "HydraulicServo"),
                                          ("physical", "PaperExample")])
def test_model_layer_refuses_a_preset_an_fmu_cannot_express(preset, model):
    with pytest.raises(presets.NotExpressible) as e:
        presets.parameter_lines(preset, model)
    assert "cannot express" in str(e.value) and model in str(e.value)


def test_sets_are_valid_ssv_naming_every_parameter(fmu_dir):
    schema = etree.XMLSchema(etree.parse(str(ssp.schema_dir() / "SystemStructureParameterValues.xsd")))
    for p, models in presets.available().items():
        for m in models:
            path = presets.ssv_path(p, m)
            tree = etree.parse(str(path))
            assert schema.validate(tree), (path, schema.error_log)
            assert tree.getroot().get("name") == p
            md = read_model_description(str(fmu_dir / f"{m}.fmu"))
            params = {v.name for v in md.modelVariables if v.causality == "parameter"}
            assert set(read_ssv(path)) == params, path


@pytest.mark.parametrize("preset,model", [("paper", "PaperExample"), ("physical", "ServoLoop"),
                                          ("physical-split", "HydraulicServo"),
                                          ("physical-split", "TvblfController")])
def test_an_fmus_own_preset_is_its_start_values(preset, model, fmu_dir):
    """Each FMU's defaults are its preset (model.md 4): the set equals the XML's starts."""
    md = read_model_description(str(fmu_dir / f"{model}.fmu"))
    conv = {"Real": float, "Integer": int, "Boolean": lambda s: s == "true"}
    starts = {v.name: conv[v.type](v.start) for v in md.modelVariables
              if v.causality == "parameter"}
    assert presets.values(preset, model) == starts


_defaults = {}


def _run(fmu, start_values):
    return simulate_fmu(str(fmu), stop_time=1.0, output_interval=0.01, output=OUT,
                        start_values=start_values)


@pytest.mark.parametrize("preset,model", list(BY_HAND))
def test_fmpy_run_of_a_preset_is_the_run_by_hand(preset, model, fmu_dir):
    fmu = fmu_dir / f"{model}.fmu"
    applied = presets.simulate(preset, fmu, stop_time=1.0, output_interval=0.01, output=OUT)
    by_hand = _run(fmu, BY_HAND[(preset, model)])
    for name in OUT:
        assert np.array_equal(applied[name], by_hand[name]), (preset, model, name)
    if BY_HAND[(preset, model)]:  # the preset does change the run
        if model not in _defaults:
            _defaults[model] = _run(fmu, {})
        assert not np.array_equal(applied["u"], _defaults[model]["u"])


def test_fmpy_command_line_with_a_preset(fmu_dir, tmp_path):
    """`fmpy simulate --start-values $(servo-preset show P M --fmpy-args)` = presets.simulate."""
    fmu = fmu_dir / "ServoLoop.fmu"
    args = subprocess.run([str(BIN / "servo-preset"), "show", "physical-split", "ServoLoop",
                           "--fmpy-args"], capture_output=True, text=True, check=True).stdout.split()
    out = tmp_path / "out.csv"
    subprocess.run([str(BIN / "fmpy"), "simulate", str(fmu), "--stop-time", "0.5",
                    "--output-interval", "0.01", "--output-variables", "z1", "u",
                    "--output-file", str(out), "--start-values", *args], check=True,
                   capture_output=True)
    cli = np.genfromtxt(out, delimiter=",", names=True)
    py = presets.simulate("physical-split", fmu, stop_time=0.5, output_interval=0.01,
                          output=["z1", "u"])
    for name in ("z1", "u"):
        np.testing.assert_allclose(cli[name], py[name], rtol=1e-12, atol=0)
    by_hand = simulate_fmu(str(fmu), stop_time=0.5, output_interval=0.01, output=["u"],
                           start_values=SPLIT)
    np.testing.assert_allclose(cli["u"], by_hand["u"], rtol=1e-12, atol=0)


def test_fmi3_archive_takes_the_arrays_and_refuses_structural_changes(fmu3_path):
    fmu = fmu3_path("ServoLoop")
    applied = presets.simulate("physical-split", fmu, stop_time=0.5, output_interval=0.01,
                               output=["z1", "u"])
    by_hand = simulate_fmu(fmu, stop_time=0.5, output_interval=0.01, output=["z1", "u"],
                           start_values={"constraint.c3": 3.0, "gain.gamma": [100.0, 20.0, 20.0]})
    for name in ("z1", "u"):
        assert np.array_equal(applied[name], by_hand[name]), name
    with pytest.raises(presets.NotExpressible, match="net.grid1.*Configuration Mode"):
        presets.start_values("physical-gaussian", fmu)


@pytest.mark.parametrize("preset", list(PAIR_BY_HAND))
def test_split_pair_preset_in_the_python_master(preset, fmu_dir):
    fmus, conns = cosim.servo_system(fmu_dir)
    applied = cosim.run_python(fmus, conns, H, N, PAIR_REC,
                               start_values=presets.system_values(preset, fmus))
    by_hand = cosim.run_python(fmus, conns, H, N, PAIR_REC, start_values=PAIR_BY_HAND[preset])
    for key in PAIR_REC:
        assert np.array_equal(applied[key], by_hand[key]), (preset, key)


@pytest.mark.parametrize("master", ["libcosim", "ecos"])
@pytest.mark.parametrize("preset", list(PAIR_BY_HAND))
def test_split_pair_preset_through_an_ssp(master, preset, fmu_dir, tmp_path):
    """servo-ssp --preset: libcosim (all bindings) and ecos (the set named at init) run the
    archive as the system with the values set by hand."""
    fmus, conns = cosim.servo_system(fmu_dir)
    path = ssp.write_ssp(tmp_path / "pair.ssp", fmus, conns, preset=preset)
    assert ssp.validate_ssp(path) == []
    if master == "libcosim":
        applied = cosim.run_libcosim_file(path, fmus, H, N, PAIR_REC, kind="ssp")
        by_hand = cosim.run_libcosim(fmus, conns, H, N, PAIR_REC,
                                     start_values=PAIR_BY_HAND[preset])
    else:
        applied = cosim.run_ecos_ssp(path, fmus, H, N, PAIR_REC, parameter_set=ssp.PARAMETER_SET)
        by_hand = cosim.run_ecos(fmus, conns, H, N, PAIR_REC, start_values=PAIR_BY_HAND[preset])
    for key in PAIR_REC:
        assert np.array_equal(applied[key], by_hand[key]), (master, preset, key)


@pytest.mark.parametrize("preset,model", [("physical-gaussian", "ServoLoop"),
                                          ("paper", "PaperExample")])
def test_one_fmu_preset_in_libcosim(preset, model, fmu_dir, tmp_path):
    fmus = {"servo": str(fmu_dir / f"{model}.fmu")}
    path = ssp.write_ssp(tmp_path / "one.ssp", fmus, [], preset=preset)
    rec = [("servo", n) for n in ("z1", "u", "W1")]
    applied = cosim.run_libcosim_file(path, fmus, H, N, rec, kind="ssp")
    by_hand = cosim.run_libcosim(fmus, [], H, N, rec,
                                 start_values={"servo": BY_HAND[(preset, model)]})
    for key in rec:
        assert np.array_equal(applied[key], by_hand[key]), key


def test_servo_preset_run_prints_labelled_figures(fmu_dir):
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    r = subprocess.run([str(BIN / "servo-preset"), "run", "physical-gaussian", "--stop-time", "0.5",
                        "--fmu-dir", str(fmu_dir)], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    out = r.stdout
    assert "preset physical-gaussian on ServoLoop, fmpy, 0..0.5 s" in out
    assert "RMS z1 over 0..0.5 s = " in out and "min over t of k_a1 - |z1| = " in out
    assert "constraints_ok throughout: yes" in out
    bad = subprocess.run([str(BIN / "servo-preset"), "run", "paper", "ServoLoop"],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "no parameter set for ServoLoop" in bad.stderr
