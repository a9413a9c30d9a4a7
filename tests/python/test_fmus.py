"""The four FMUs under fmpy: validation, the `fmpy simulate` CLI, PaperExample against
servo-sim, and plant + controller co-simulated with two FMU2Slave instances against the
internally coupled ServoLoop."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.util import fmu_info
from fmpy import extract

from servo_tools.models import MODELS

FMPY = str(Path(sys.executable).with_name("fmpy"))


@pytest.mark.parametrize("model", MODELS)
def test_validate_fmu_finds_no_problems(fmu_path, model):
    """`fmpy validate` (the command line, which runs fmpy.validation.validate_fmu: schema,
    both the ModelExchange and the CoSimulation interface, the variables) finds nothing.
    The one validation of each archive: it takes seconds on the ~1 MB descriptions."""
    r = subprocess.run([FMPY, "validate", fmu_path(model)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "No problems found" in r.stdout


@pytest.mark.parametrize("model", MODELS)
def test_cli_info(fmu_path, model):
    info = fmu_info(fmu_path(model))
    assert "2.0" in info and model in info


@pytest.mark.parametrize("model", MODELS)
def test_cli_simulate_runs_the_default_experiment(fmu_path, model, tmp_path):
    """`fmpy simulate` completes (exit 0, finite results) for every FMU. The plant and the
    loops run the whole default experiment. The controller alone sees constant inputs
    (x_meas = 0 while the built-in reference moves), so its error z2 reaches the barrier
    within a fraction of a second: it must stop cleanly with the reason in the log."""
    out = tmp_path / f"{model}.csv"
    r = subprocess.run([FMPY, "simulate", fmu_path(model), "--output-file", str(out)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    data = np.genfromtxt(out, delimiter=",", names=True, dtype=None, encoding=None)
    md = read_model_description(fmu_path(model))
    for name in data.dtype.names:
        if data[name].dtype.kind == "f":
            assert np.all(np.isfinite(data[name])), f"{model}: {name} not finite"
    if model in ("ServoLoop", "PaperExample"):
        assert np.all(np.char.lower(data["constraints_ok"].astype(str)) == "true")
    if model == "TvblfController":
        assert data["time"][-1] < 1.0
        assert "barrier crossed" in r.stdout + r.stderr
    else:
        assert data["time"][-1] == pytest.approx(float(md.defaultExperiment.stopTime))


def test_cli_simulate_controller_with_external_reference(fmu_path, tmp_path):
    """With --start-values the controller runs on its external reference (zero here, as
    are its inputs): the whole default experiment, u = 0 throughout."""
    out = tmp_path / "c.csv"
    r = subprocess.run([FMPY, "simulate", fmu_path("TvblfController"), "--output-file", str(out),
                        "--start-values", "reference.external", "true"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    data = np.genfromtxt(out, delimiter=",", names=True, dtype=None, encoding=None)
    assert data["time"][-1] == pytest.approx(50.0)
    assert np.all(data["u"] == 0.0)


@pytest.mark.parametrize("model", MODELS)
def test_model_description_units_and_guid(fmu_path, model):
    md = read_model_description(fmu_path(model), validate=True)
    assert md.fmiVersion == "2.0"
    assert md.coSimulation.modelIdentifier == model
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    units = {u.name for u in md.unitDefinitions}
    for v in md.modelVariables:
        assert v.description, v.name
        if v.unit is not None:
            assert v.unit in units


def test_paper_example_reproduces_servo_sim(fmu_path, paper_reference):
    """PaperExample through fmpy against `servo-sim --preset paper`. Both run the same RK4
    steps of 1e-3 s with u held; they differ only in how the step start times are formed
    (t0 + k h per communication interval vs. per output interval), i.e. rounding at the
    1e-16 relative level, amplified by the loop's sensitivity over 50 s. Tolerance: 1e-6 of
    each constraint's size."""
    ref = paper_reference
    names = ["yd", "x1", "x2", "x3", "z1", "z2", "z3", "u", "W1", "W2", "W3"]
    res = simulate_fmu(fmu_path("PaperExample"), output_interval=0.01, output=names)
    assert len(res) == len(ref)
    np.testing.assert_allclose(res["time"], ref["t"], atol=1e-9)
    scale = {"yd": 40, "x1": 40, "x2": 60, "x3": 150, "z1": 40, "z2": 60, "z3": 150,
             "u": max(1.0, np.abs(ref["u"]).max()), "W1": 100, "W2": 100, "W3": 100}
    for n in names:
        err = np.abs(res[n] - ref[n]).max()
        assert err <= 1e-6 * scale[n], f"{n}: max deviation {err}"


def _slave(path, name):
    md = read_model_description(path)
    d = extract(path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=d,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return s, vr


def cosimulate(fmu_path, t_stop, h):
    plant, pv = _slave(fmu_path("HydraulicServo"), "plant")
    ctrl, cv = _slave(fmu_path("TvblfController"), "controller")
    for s in (plant, ctrl):
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
    outs = [pv[n] for n in ("x", "v", "a", "PL")]
    ins = [cv[n] for n in ("x_meas", "v_meas", "a_meas", "PL_meas")]
    ctrl.setReal(ins, plant.getReal(outs))
    for s in (plant, ctrl):
        s.exitInitializationMode()
    n = int(round(t_stop / h))
    rec = np.zeros((n + 1, 5))
    mon = [cv["u"], cv["z1"], cv["ka1"]]
    for k in range(n + 1):
        t = k * h
        y = plant.getReal(outs)
        ctrl.setReal(ins, y)
        u, z1, ka1 = ctrl.getReal(mon)
        rec[k] = (t, y[0], u, z1, ka1)
        if k == n:
            break
        plant.setReal([pv["u"]], [u])
        plant.doStep(t, h)  # fmpy raises on any status above Warning
        ctrl.doStep(t, h)
    for s in (plant, ctrl):
        s.terminate()
        s.freeInstance()
    return rec


def _servo_loop(fmu_path, t_stop, h, names):
    return simulate_fmu(fmu_path("ServoLoop"), stop_time=t_stop, output_interval=h,
                        start_values={"constraint.c3": 3.0, "gain.gamma1": 100.0,
                                      "solver.step": h},
                        output=names)


def test_cosimulated_plant_and_controller_reproduce_servo_loop(fmu_path):
    """Plant and controller as two FMU2Slaves at h = 1e-4 s against ServoLoop. The master
    reads the plant at t_k, feeds the controller and applies u_k over [t_k, t_k + h]: the
    command is the same zero-order hold as inside ServoLoop. What differs is the weight law
    [M14]: the controller FMU integrates it with its inputs held at x(t_k), ServoLoop with
    the RK4 stage states. That is a first-order (O(h)) coupling error, so the deviation must
    halve when h halves (checked below), and at 1e-4 s it stays below 1 % of the position
    barrier k_a1 (x1, z1) and 1e-3 V (u). ServoLoop runs with the split pair's controller
    defaults (docs/model.md 4.3: constraint.c3 = 3.0, gain.gamma1 = 100); both have the flow
    error w(t) built in (the plant FMU's disturbance.w_amp)."""
    t_stop, h = 5.0, 1e-4
    rec = cosimulate(fmu_path, t_stop, h)
    ref = _servo_loop(fmu_path, t_stop, h, ["x1", "u", "z1", "ka1"])
    assert len(ref) == len(rec)
    np.testing.assert_allclose(ref["time"], rec[:, 0], atol=1e-9)
    ka1 = ref["ka1"].min()
    dev = np.abs(rec[:, 1] - ref["x1"]).max()
    print(f"co-simulation vs ServoLoop: max |x1 deviation| = {dev:.3e} m, k_a1 >= {ka1:.3e} m")
    assert dev < 0.01 * ka1
    assert np.abs(rec[:, 3] - ref["z1"]).max() < 0.01 * ka1
    assert np.abs(rec[:, 2] - ref["u"]).max() < 1e-3
    # the co-simulated loop keeps its barrier
    assert np.all(np.abs(rec[:, 3]) < rec[:, 4])


def test_cosimulation_error_is_first_order_in_the_step(fmu_path):
    """The deviation from ServoLoop comes from the zero-order hold of the controller's inputs
    during its weight integration: halving h must halve it (ratio 2 +- 20 %)."""
    devs = []
    for h in (2e-4, 1e-4):
        rec = cosimulate(fmu_path, 2.0, h)
        ref = _servo_loop(fmu_path, 2.0, h, ["x1"])
        devs.append(np.abs(rec[:, 1] - ref["x1"]).max())
    ratio = devs[0] / devs[1]
    assert 1.6 < ratio < 2.4, devs


def test_barrier_crossing_stops_fmpy_cleanly_with_a_reason(fmu_path, capfd):
    """At a 1 ms internal step the physical loop jumps across a barrier (model.md 5): the
    FMU returns fmi2Discard with terminated = true, fmpy stops early without an exception,
    and the log names t, i, z_i and k_ai."""
    res = simulate_fmu(fmu_path("ServoLoop"), start_values={"solver.step": 1e-3},
                       output=["z1", "ka1"])
    assert 0.0 < res["time"][-1] < 50.0
    out = capfd.readouterr()
    text = out.out + out.err
    assert "barrier" in text and "k_a" in text, text[-2000:]
    assert np.all(np.isfinite(res["z1"]))
