"""The FMI 3.0 archives (target/fmu3) simulated by fmpy, against their FMI 2.0 twins
(target/fmu): the same library, the same core and model code, so Co-Simulation is
bit-identical; Model Exchange runs the same CVode on the same right-hand sides.

- CS, every model, its default experiment: every output column equal, bit for bit;
- ME, every model, CVode: the same trajectories (the state vector, derivatives and outputs
  are the same functions; fmpy's 3.0 and 2.0 ME loops call them in the same order, so the
  runs agree to the last bit, checked to 1e-12 relative);
- a barrier crossing (the controller alone, its measurements frozen): with Event Mode and
  early return fmpy gets the early return at the crossing, the event, terminateSimulation
  from fmi3UpdateDiscreteStates and the reason; without, terminateSimulation at the same
  point with the reason;
- fmpy's FMU3Slave: the exact output derivatives and Jacobians of the 2.0 twin.
"""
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
def test_me_cvode_matches_fmi2(fmu_path, fmu3_path, model):
    kw = dict(fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8,
              output_interval=0.05, stop_time=1.0)
    r2 = simulate_fmu(fmu_path(model), **kw)
    r3 = simulate_fmu(fmu3_path(model), logger=Log(), **kw)
    assert len(r3) == len(r2)
    assert r3["time"][-1] == r2["time"][-1]
    for name in columns(r2):
        np.testing.assert_allclose(r3[name].astype(float), r2[name].astype(float),
                                   rtol=1e-12, atol=0, err_msg=name)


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
