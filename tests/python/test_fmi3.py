"""The FMI 3.0 archives (target/fmu3) simulated by fmpy, against their FMI 2.0 twins
(target/fmu): the same library, the same core and model code, so Co-Simulation is
bit-identical; Model Exchange runs the same CVode on the same right-hand sides.

- CS, every model, its default experiment: every output column equal, bit for bit;
- ME, every model: fixed-step runs bit-identical (the same right-hand side on the listed
  states), CVode bit-identical where the state vectors are the same, else within a stated
  tolerance (both list 3 x nodes weights of the default grid);
- the structural grid: the Gaussian ServoLoop reproduces servo-sim's physical-gaussian
  preset, and the ME state vector follows the grid;
- a barrier crossing (the controller alone, its measurements frozen): with Event Mode and
  early return fmpy gets the early return at the crossing, the event, terminateSimulation
  from fmi3UpdateDiscreteStates and the reason; without, terminateSimulation at the same
  point with the reason;
- fmpy's FMU3Slave: the exact output derivatives and Jacobians of the 2.0 twin.
"""
import ctypes

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from servo_tools.models import MODELS


class Log:
    """An fmpy FMI 3.0 logger callback (instanceEnvironment, status, category, message)."""

    def __init__(self):
        self.messages = []

    def __call__(self, *args):
        message = args[-1]
        self.messages.append(message.decode() if isinstance(message, bytes) else str(message))

    def text(self):
        return "\n".join(self.messages)


# The FMI 2.0 runs here use fmpy's default logger (printed, read with capfd): a logger of our
# own would go through fmpy's FMI 2.0 logger proxy, which keeps the last callback in one
# process-wide static and does not forget it when simulate_fmu returns, so the next FMI 2.0
# run with the default logger would call a freed callback (fmpy 0.3.32).


def columns(r):
    return [n for n in r.dtype.names if r[n].dtype.kind == "f"]


@pytest.mark.parametrize("model", MODELS)
def test_cs_default_experiment_is_bit_identical_to_fmi2(fmu_path, fmu3_path, model, capfd):
    log3 = Log()
    r2 = simulate_fmu(fmu_path(model))
    out = capfd.readouterr()
    log2 = out.out + out.err
    r3 = simulate_fmu(fmu3_path(model), logger=log3)
    names = columns(r2)
    assert names and all(n in r3.dtype.names for n in names)
    if model == "TvblfController":
        # alone, it crosses a barrier: FMI 2.0 stops with a Discard, FMI 3.0 with
        # terminateSimulation (fmpy records the 3.0 stop at the step's end: compare before)
        assert "barrier crossed" in log2 and "barrier crossed" in log3.text()
        assert "terminateSimulation = true" in log3.text()
        n = len(r2) - 1
        assert len(r3) == len(r2)
    else:
        n = len(r2)
        assert len(r3) == n
    for name in names:
        a, b = r2[name][:n].astype(float), r3[name][:n].astype(float)
        assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), name


@pytest.mark.parametrize("model", MODELS)
def test_me_matches_fmi2(fmu_path, fmu3_path, model):
    """Model Exchange on both interfaces. With the same arithmetic the runs agree to the
    last bit: fmpy's fixed-step Euler on every model (both list the plant's states and the 3
    weights of the default 1 x 1 x 1 grid: the FMI 2.0 archive is sized for it), and CVode,
    checked to 1e-12 relative on HydraulicServo and to 1e-3 of each column's largest
    magnitude on the controller models at relative_tolerance = 1e-8."""
    euler = dict(fmi_type="ModelExchange", solver="Euler", step_size=1e-4,
                 output_interval=0.05, stop_time=0.3)
    r2 = simulate_fmu(fmu_path(model), **euler)
    r3 = simulate_fmu(fmu3_path(model), logger=Log(), **euler)
    assert len(r3) == len(r2)
    for name in ["time"] + columns(r2):
        a, b = r3[name].astype(float), r2[name].astype(float)
        assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), name
    kw = dict(fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8,
              output_interval=0.05, stop_time=1.0)
    r2 = simulate_fmu(fmu_path(model), **kw)
    r3 = simulate_fmu(fmu3_path(model), logger=Log(), **kw)
    same_states = model == "HydraulicServo"
    assert len(r3) == len(r2)
    # the controller alone ends at a barrier event, located by each run's own steps
    assert abs(r3["time"][-1] - r2["time"][-1]) <= (0 if same_states else 1e-9)
    for name in columns(r2):
        a, b = r3[name].astype(float), r2[name].astype(float)
        if same_states:
            np.testing.assert_allclose(a, b, rtol=1e-12, atol=0, err_msg=name)
        else:
            np.testing.assert_allclose(a, b, rtol=0, atol=1e-3 * max(np.abs(b).max(), 1e-300),
                                       err_msg=name)


def test_me_state_vector_follows_the_structural_grid(fmu3_path):
    """Model Exchange of the 3.0 TvblfController through fmpy's FMU3Model: the default grid
    lists three weights, a 4 x 2 x 1 grid set in Configuration Mode 24, and the states are the
    weight arrays' values."""
    from fmpy import extract
    from fmpy.fmi3 import FMU3Model
    path = fmu3_path("TvblfController")
    md = read_model_description(path)
    assert md.numberOfContinuousStates == 3
    vr = {v.name: v.valueReference for v in md.modelVariables}
    for grid, n in (((1, 1, 1), 3), ((4, 2, 1), 24)):
        fmu = FMU3Model(guid=md.instantiationToken, unzipDirectory=extract(path),
                        modelIdentifier="TvblfController")
        fmu.instantiate()
        fmu.enterConfigurationMode()
        fmu.setUInt64([vr["net.grid1"], vr["net.grid2"], vr["net.grid3"]], list(grid))
        fmu.exitConfigurationMode()
        fmu.setBoolean([vr["net.gaussian"]], [True])
        fmu.enterInitializationMode(startTime=0.0)
        fmu.exitInitializationMode()
        assert fmu.getNumberOfContinuousStates() == n
        x = np.zeros(n)
        fmu.getContinuousStates(x.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), n)
        w = fmu.getFloat64([vr["weights.W1"], vr["weights.W2"], vr["weights.W3"]], nValues=n)
        assert np.array_equal(x, np.array(w))
        fmu.terminate()
        fmu.freeInstance()


def test_barrier_crossing_with_event_mode_returns_early(fmu_path, fmu3_path):
    model = "TvblfController"
    r2 = simulate_fmu(fmu_path(model), output_interval=0.1, stop_time=3.0)
    t_stop = r2["time"][-1]
    assert 0 < t_stop < 3.0
    log = Log()
    r3 = simulate_fmu(fmu3_path(model), logger=log, output_interval=0.1, stop_time=3.0,
                      use_event_mode=True, early_return_allowed=True, debug_logging=True)
    text = log.text()
    assert "returned early" in text and "barrier crossed" in text, text
    assert "terminateSimulation = true" in text
    # the early return lands where FMI 2.0 stopped (not at the next output point)
    assert t_stop in r3["time"], (t_stop, r3["time"][-3:])
    assert r3["time"][-1] < 3.0
    # without event mode: terminateSimulation at the same point, with the reason
    log = Log()
    r3 = simulate_fmu(fmu3_path(model), logger=log, output_interval=0.1, stop_time=3.0,
                      early_return_allowed=True)
    assert "barrier crossed" in log.text() and "terminateSimulation = true" in log.text()
    assert r3["time"][-1] == t_stop


def test_fmu3slave_output_derivatives_and_jacobian(fmu3_path, fmu_path):
    """The exact output derivatives and directional derivatives through fmpy's FMI 3.0
    bindings equal the FMI 2.0 twin's."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave
    from fmpy.fmi3 import FMU3Slave
    model = "HydraulicServo"
    out = {}
    for path, cls in ((fmu_path(model), FMU2Slave), (fmu3_path(model), FMU3Slave)):
        md = read_model_description(path)
        vr = {v.name: v.valueReference for v in md.modelVariables}
        token = md.guid if cls is FMU2Slave else md.instantiationToken
        fmu = cls(guid=token, unzipDirectory=extract(path), modelIdentifier=model)
        fmu.instantiate()
        if cls is FMU2Slave:
            fmu.setupExperiment(startTime=0.0)
            fmu.enterInitializationMode()
        else:
            fmu.enterInitializationMode(startTime=0.0)
        fmu.exitInitializationMode()
        for k in range(20):
            fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
        outs = [vr["x"], vr["v"], vr["a"], vr["PL"]]
        if cls is FMU2Slave:
            d = fmu.getRealOutputDerivatives(outs, [1] * 4)
            j = fmu.getDirectionalDerivative([vr["a"]], [vr["u"]], [1.0])
        else:
            d = fmu.getOutputDerivatives(outs, [1] * 4)
            j = fmu.getDirectionalDerivative([vr["a"]], [vr["u"]], [1.0])
        out[cls.__name__] = (list(d), list(j))
        fmu.terminate()
        fmu.freeInstance()
    assert out["FMU3Slave"] == out["FMU2Slave"]
    assert any(v != 0.0 for v in out["FMU3Slave"][0])


def _configured_servo_loop(path, grid):
    """An FMI 3.0 ServoLoop Co-Simulation instance whose network grid was set in
    Configuration Mode (fmpy's simulate_fmu sets start values in Instantiated, where
    structural parameters cannot be set), ready for simulate_fmu(fmu_instance=...)."""
    from fmpy import extract
    from fmpy.fmi3 import FMU3Slave
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU3Slave(guid=md.instantiationToken, unzipDirectory=extract(path),
                    modelIdentifier="ServoLoop")
    fmu.instantiate()
    fmu.enterConfigurationMode()
    fmu.setUInt64([vr["net.grid1"], vr["net.grid2"], vr["net.grid3"]], list(grid))
    fmu.exitConfigurationMode()
    return md, fmu


def test_gaussian_servo_loop_through_the_structural_grid_reproduces_servo_sim(fmu3_path,
                                                                             tmp_path):
    """ServoLoop's Gaussian configuration, selected through the structural parameters
    net.grid1..3 = 3, 3, 1 (Configuration Mode) and the parameters of presets.rs's
    physical_gaussian (the basis on, inputs x1/c1 and x2/c2, width 1, unit amplitudes as
    the array net.Phi, Theta as the array adapt.Theta), against
    `servo-sim --preset physical-gaussian`: the same RK4 steps of the same equations;
    they differ only in how step start times are formed (rounding at the 1e-16 level).
    Tolerance: 1e-6 of each column's largest magnitude. The weight arrays have the nine
    nodes: the FMU's state vector is 5 + 27 in Model Exchange."""
    from conftest import run_servo_sim
    path = fmu3_path("ServoLoop")
    md, fmu = _configured_servo_loop(path, (3, 3, 1))
    start = {v.name: v.start for v in md.modelVariables}
    assert start["net.gaussian"] == "false"
    c1, c2 = float(start["constraint.c1"]), float(start["constraint.c2"])
    values = {"net.gaussian": True, "net.scale_x1": c1, "net.scale_x2": c2,
              "net.scale_x3": 0.0, "net.span": 1.0, "net.width": 1.0,
              "net.normalized": True, "net.Phi": [1.0, 1.0, 1.0],
              "adapt.Theta": [1.0, 1000.0, 1e-2]}
    stop, every = 5.0, 0.01
    names = ["yd", "x1", "x2", "x3", "z1", "z2", "z3", "u"]
    # (fmpy records arrays in the shape of the XML's start values, 1 x 1 x 1: the weights
    # are read from the instance after the run, which simulate_fmu leaves Terminated)
    res = simulate_fmu(path, fmu_instance=fmu, start_values=values, stop_time=stop,
                       output_interval=every, output=names, logger=Log())
    vr = {v.name: v.valueReference for v in md.modelVariables}
    w1 = np.array(fmu.getFloat64([vr["weights.W1"]], nValues=9))
    assert np.ptp(w1) > 0, "the nine nodes adapt differently"
    fmu.freeInstance()
    ref = run_servo_sim(tmp_path, "physical-gaussian", "--stop", str(stop), "--every",
                        str(every))
    assert len(res) == len(ref)
    np.testing.assert_allclose(res["time"], ref["t"], atol=1e-9)
    for n in names:
        scale = max(np.abs(ref[n]).max(), 1e-12)
        err = np.abs(res[n] - ref[n]).max()
        assert err <= 1e-6 * scale, f"{n}: max deviation {err} of {scale}"
    # the constant basis (the default configuration) is another trajectory
    plain = simulate_fmu(path, stop_time=stop, output_interval=every, output=["z1"])
    assert np.abs(plain["z1"] - ref["z1"]).max() > 1e-3 * np.abs(ref["z1"]).max()


@pytest.mark.parametrize("interface", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("model", MODELS)
def test_cli_simulates_the_default_experiment(fmu3_path, model, interface, tmp_path):
    """`fmpy simulate` of every FMI 3.0 archive, both interfaces, its default experiment:
    exit 0 and finite results; the loops keep their constraints to the end, the controller
    alone (constant measurements) stops at its barrier with the reason."""
    import subprocess
    import sys
    from pathlib import Path
    fmpy = str(Path(sys.executable).with_name("fmpy"))
    out = tmp_path / f"{model}.csv"
    r = subprocess.run([fmpy, "simulate", fmu3_path(model), "--interface-type", interface,
                        "--output-file", str(out)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    data = np.genfromtxt(out, delimiter=",", names=True, dtype=None, encoding=None)
    for name in data.dtype.names:
        if data[name].dtype.kind == "f":
            assert np.all(np.isfinite(data[name])), f"{model}: {name} not finite"
    md = read_model_description(fmu3_path(model))
    if model == "TvblfController":
        assert data["time"][-1] < 1.0
        assert "barrier crossed" in r.stdout + r.stderr
    else:
        assert data["time"][-1] == pytest.approx(float(md.defaultExperiment.stopTime))
    if model in ("ServoLoop", "PaperExample"):
        assert np.all(np.char.lower(data["constraints_ok"].astype(str)) == "true")
