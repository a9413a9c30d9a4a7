"""FMI 2.0 Model Exchange of the four FMUs through fmpy (self-contained: fmpy and numpy only,
plus the fixtures `fmu_dir` / `fmu_path` of conftest.py).

- both interfaces described for the same modelIdentifier, states with their derivatives
  (fmpy's validation of the whole archive, ModelStructure/Derivatives and InitialUnknowns
  included, is test_fmus.py::test_validate_fmu_finds_no_problems);
- CVode with a tight tolerance runs the default experiment of every FMU;
- explicit Euler: the fmpy default (one Euler step per output interval) on every FMU, where
  a step too long for the loop's stiff closed-loop dynamics ends cleanly at a barrier with
  the Co-Simulation message, and Euler with a stable step on the loops;
- the command line (`fmpy simulate --interface-type ModelExchange`, also `--solver Euler`);
- ServoLoop and PaperExample in ME agree with their CS runs to a tolerance derived from the
  CS zero-order hold (Richardson: the CS error is first order in the internal step h, so
  |CS(h) - ME| ~ |CS(h) - CS(h/2)| * 2) plus the CVode tolerance;
- a barrier crossing in ME stops cleanly, with terminateSimulation and the message.
"""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from servo_tools.models import MODELS

from _system import LOOP_START

LOOPS = ["ServoLoop", "PaperExample"]

# CVode relative tolerance of the "tight" runs
RTOL = 1e-8


class Log:
    """An fmpy logger callback that keeps the messages."""

    def __init__(self):
        self.messages = []

    def __call__(self, component, instance_name, status, category, message):
        self.messages.append(message.decode() if isinstance(message, bytes) else str(message))

    def text(self):
        return "\n".join(self.messages)


@pytest.mark.parametrize("model", MODELS)
def test_both_interfaces_are_described(fmu_path, model):
    # fmpy's validation of the whole archive, ModelExchange included, is
    # test_fmus.py::test_validate_fmu_finds_no_problems
    md = read_model_description(fmu_path(model))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == model
    assert md.numberOfContinuousStates == len(md.derivatives) > 0
    assert md.numberOfEventIndicators > 0
    for d in md.derivatives:
        assert d.variable.derivative is not None
        assert d.variable.name == f"der({d.variable.derivative.name})"
    # a state a parameter may switch off says so
    assert any("derivative 0" in (d.variable.derivative.description or "") for d in md.derivatives)


@pytest.mark.parametrize("model", MODELS)
def test_cvode_runs_the_default_experiment(fmu_path, model):
    md = read_model_description(fmu_path(model))
    log = Log()
    r = simulate_fmu(
        fmu_path(model),
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=RTOL,
        output_interval=0.05,
        logger=log,
    )
    stop = md.defaultExperiment.stopTime
    if model == "TvblfController":
        # the controller alone with its default (zero) measurements: the position error
        # grows with the reference until z3 reaches its barrier, in CS (a Discard) as in ME
        # (terminateSimulation), at the same time (CS: within its internal step 1e-4 s)
        cs_log = Log()
        cs = simulate_fmu(fmu_path(model), stop_time=1.0, logger=cs_log)
        t_cs = cs["time"][-1]
        assert "barrier crossed" in cs_log.text() and "barrier crossed" in log.text()
        assert t_cs - 1e-4 <= r["time"][-1] <= t_cs + 2e-4, (t_cs, r["time"][-1])
        return
    assert r["time"][-1] == pytest.approx(float(stop)), log.text()
    for name in r.dtype.names:
        assert np.all(np.isfinite(r[name].astype(float))), name
    if "constraints_ok" in r.dtype.names:
        assert np.all(r["constraints_ok"]), "the constraints hold along the continuous-time loop"


@pytest.mark.parametrize("model", MODELS)
def test_euler_with_fmpys_default_step_ends_cleanly(fmu_path, model):
    """fmpy's Euler takes one step per output interval (0.1 s for the 50 s experiments):
    the plant completes without its flow error (with it, Euler is thrown to a stroke end and
    the run ends cleanly); the closed loops are stiff (pressure and
    backstepping modes of 1e3..1e5 1/s), so explicit Euler with 0.1 s leaves the barrier at
    the first steps, and the FMU ends the run cleanly with the barrier message."""
    md = read_model_description(fmu_path(model))
    log = Log()
    r = simulate_fmu(fmu_path(model), fmi_type="ModelExchange", solver="Euler", logger=log)
    if model != "HydraulicServo":
        # the loops: Euler too long for their stiff modes; the controller alone: its zero
        # default measurements cross the barrier (as in CS, see the CVode test)
        assert r["time"][-1] < float(md.defaultExperiment.stopTime)
        assert "barrier crossed" in log.text() or "state constraint crossed" in log.text()
        assert "terminateSimulation = true" in log.text()
    else:
        # the plant alone: its built-in flow error (disturbance.w_amp, on by default) excites
        # the stiff pressure modes, which explicit Euler at 0.1 s cannot follow: the piston is
        # thrown to a stroke end and the FMU ends the run cleanly with that reason
        assert r["time"][-1] < float(md.defaultExperiment.stopTime)
        assert "stroke limit" in log.text() and "terminateSimulation = true" in log.text()
        for name in r.dtype.names:
            assert np.all(np.isfinite(r[name].astype(float))), name
        # without the flow error the plant stays at its equilibrium and Euler completes
        log = Log()
        r = simulate_fmu(fmu_path(model), fmi_type="ModelExchange", solver="Euler", logger=log,
                         start_values={"disturbance.w_amp": 0.0})
        assert r["time"][-1] == pytest.approx(float(md.defaultExperiment.stopTime)), log.text()
        for name in r.dtype.names:
            assert np.all(np.isfinite(r[name].astype(float))), name


@pytest.mark.parametrize("model, h, stop", [("PaperExample", 1e-4, 0.5), ("ServoLoop", 1e-5, 0.02)])
def test_euler_with_a_stable_step_follows_cvode(fmu_path, model, h, stop):
    log = Log()
    kw = dict(fmi_type="ModelExchange", stop_time=stop, output=["x1", "z1", "u"], logger=log)
    # fmpy's Euler takes one step per output interval
    eu = simulate_fmu(fmu_path(model), solver="Euler", step_size=h, output_interval=h, **kw)
    cv = simulate_fmu(fmu_path(model), solver="CVode", relative_tolerance=RTOL, output_interval=h,
                      record_events=False, **kw)
    assert eu["time"][-1] == pytest.approx(stop), log.text()
    n = min(len(eu), len(cv))
    # Euler's global error is first order: O(h) relative to the range of each signal
    for v in ["x1", "z1"]:
        scale = np.max(np.abs(cv[v][:n]))
        assert np.max(np.abs(eu[v][:n] - cv[v][:n])) <= 0.05 * scale, v


@pytest.mark.parametrize("model", MODELS)
def test_command_line(fmu_path, tmp_path, model):
    fmpy = [str(Path(sys.executable).with_name("fmpy"))]
    for extra, stop in [([], "5"), (["--solver", "Euler"], None)]:
        out = tmp_path / f"{model}-{len(extra)}.csv"
        cmd = fmpy + ["simulate", "--interface-type", "ModelExchange", fmu_path(model),
                      "--output-file", str(out)] + extra
        if stop is not None:
            cmd += ["--stop-time", stop]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
        assert p.returncode == 0, p.stdout + p.stderr
        data = np.genfromtxt(out, delimiter=",", names=True)
        assert len(data) > 1


def _run(fmu, fmi_type, stop, out, **kw):
    return simulate_fmu(fmu, fmi_type=fmi_type, stop_time=stop, output_interval=0.01, output=out, **kw)


@pytest.mark.parametrize("model, stop", [("ServoLoop", 2.0), ("PaperExample", 2.0)])
def test_me_agrees_with_cs_within_the_zero_order_hold(fmu_path, model, stop):
    """CS holds u over each internal step h (model.md 3.3); ME is the continuous-time loop.
    The CS error is first order in h, so e(h) = |CS(h) - ME| ~ 2 |CS(h) - CS(h/2)|; the bound
    allows a factor 1.5 on that and the CVode error (RTOL relative)."""
    fmu = fmu_path(model)
    md = read_model_description(fmu)
    h = next(float(v.start) for v in md.modelVariables if v.name == "solver.step")
    out = ["x1", "x2", "z1", "u"]
    me = _run(fmu, "ModelExchange", stop, out, solver="CVode", relative_tolerance=RTOL,
              record_events=False)
    cs = _run(fmu, "CoSimulation", stop, out)
    cs2 = _run(fmu, "CoSimulation", stop, out, start_values={"solver.step": h / 2})
    n = min(len(me), len(cs), len(cs2))
    assert n > 100
    for v in out:
        hold = np.max(np.abs(cs[v][:n] - cs2[v][:n]))
        bound = 3.0 * hold + 100 * RTOL * np.max(np.abs(me[v][:n]))
        err = np.max(np.abs(cs[v][:n] - me[v][:n]))
        assert err <= bound, f"{v}: |CS - ME| = {err:g} > {bound:g} (|CS(h) - CS(h/2)| = {hold:g})"
        # and the comparison is not trivial: the zero-order hold is visible
        assert hold > 0.0, v


def test_a_barrier_crossing_in_me_stops_cleanly_with_the_message(fmu_path):
    """A load step far beyond what the z3 barrier allows: the ME run ends at the crossing
    with terminateSimulation and the Co-Simulation Discard's reason."""
    fmu = fmu_path("ServoLoop")
    signal = np.array([(0.0, 0.0), (0.2, 0.0), (0.2, 2e5), (1.0, 2e5)],
                      dtype=[("time", np.float64), ("F_load", np.float64)])
    log = Log()
    r = simulate_fmu(fmu, fmi_type="ModelExchange", solver="CVode", relative_tolerance=RTOL,
                     stop_time=1.0, input=signal, output_interval=1e-3, logger=log,
                     output=["z1", "z2", "z3", "ka1", "ka2", "ka3"])
    text = log.text()
    assert "barrier crossed" in text and "terminateSimulation = true" in text, text
    assert 0.2 < r["time"][-1] < 1.0
    # up to the last recorded point every margin was still positive (within the event margin)
    for i in "123":
        assert np.all(np.abs(r["z" + i][:-1]) < r["ka" + i][:-1])


def _ptr(a):
    from ctypes import POINTER, c_double

    return a.ctypes.data_as(POINTER(c_double))


def _get(fn, n):
    """Calls an fmpy ME getter (pointer, count) and returns the values."""
    a = np.zeros(n)
    fn(_ptr(a), n)
    return a


def _me_instance(fmu_path, model, tmp, start_values=None):
    """An fmpy FMU2Model of `model` in continuous-time mode (parameters from `start_values`
    set before initialization), and its value references."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Model

    md = read_model_description(fmu_path(model))
    unzip = extract(fmu_path(model), unzipdir=str(tmp / model))
    fmu = FMU2Model(guid=md.guid, unzipDirectory=unzip,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName=model)
    fmu.instantiate()
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    for name, value in (start_values or {}).items():
        fmu.setReal([vrs[name]], [value])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    starts = {v.name: v.start for v in md.modelVariables}
    return fmu, vr, starts, md.numberOfContinuousStates


def test_plant_and_controller_as_two_me_fmus_reproduce_servo_loop(fmu_path, tmp_path):
    """HydraulicServo and TvblfController coupled by a master (x, v, a, PL -> controller;
    u -> plant; the plant's built-in flow error w(t), Q_error = 0) form the same ODE as
    ServoLoop in ME with the split pair's controller defaults (LOOP_START): the same RK4
    (step 1e-6 s) over both gives the same trajectory to rounding."""
    plant, pv, ps, npx = _me_instance(fmu_path, "HydraulicServo", tmp_path)
    ctrl, cv, _, ncx = _me_instance(fmu_path, "TvblfController", tmp_path)
    loop, lv, ls, nlx = _me_instance(fmu_path, "ServoLoop", tmp_path, LOOP_START)
    assert nlx == npx + ncx
    # the plant's default flow error is the loop's
    assert float(ps["disturbance.w_amp"]) == float(ls["disturbance.w_amp"])
    meas = [cv[n] for n in ("x_meas", "v_meas", "a_meas", "PL_meas")]
    outs = [pv[n] for n in ("x", "v", "a", "PL")]

    def coupled(t, x):
        plant.setTime(t)
        ctrl.setTime(t)
        xp, xc = np.ascontiguousarray(x[:npx]), np.ascontiguousarray(x[npx:])
        plant.setContinuousStates(_ptr(xp), npx)
        ctrl.setContinuousStates(_ptr(xc), ncx)
        ctrl.setReal(meas, plant.getReal(outs))
        u = ctrl.getReal([cv["u"]])[0]
        plant.setReal([pv["u"], pv["Q_error"]], [u, 0.0])
        return np.concatenate([_get(plant.getDerivatives, npx), _get(ctrl.getDerivatives, ncx)])

    def single(t, x):
        loop.setTime(t)
        xl = np.ascontiguousarray(x)
        loop.setContinuousStates(_ptr(xl), nlx)
        return _get(loop.getDerivatives, nlx)

    def rk4(f, x, t, h, n):
        for _ in range(n):
            k1 = f(t, x)
            k2 = f(t + h / 2, x + h / 2 * k1)
            k3 = f(t + h / 2, x + h / 2 * k2)
            k4 = f(t + h, x + h * k3)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            t += h
        return x

    x0 = np.concatenate([_get(plant.getContinuousStates, npx), _get(ctrl.getContinuousStates, ncx)])
    assert np.array_equal(x0, _get(loop.getContinuousStates, nlx))
    assert np.array_equal(coupled(0.0, x0), single(0.0, x0))
    xa = rk4(coupled, x0, 0.0, 1e-6, 500)
    xb = rk4(single, x0, 0.0, 1e-6, 500)
    nominal = _get(loop.getNominalsOfContinuousStates, nlx)
    assert np.max(np.abs(xa - xb) / nominal) < 1e-9
    assert np.max(np.abs(xa - x0) / nominal) > 1e-6, "the states moved"
    for f in (plant, ctrl, loop):
        f.terminate()
        f.freeInstance()


# ----- CVODE root finding over every indicator, 0..50 s -------------------------------------

ARCHIVES = [(m, v) for v in (2, 3) for m in MODELS]
CVODE_STOP = 50.0


def _hydraulic_servo_input():
    """A valve command for the plant alone that opens the valve both ways (with u = 0 held
    the valve-opening indicator would sit at its root by the input's choice)."""
    t = np.arange(0.0, CVODE_STOP + 0.005, 0.01)
    return np.array(list(zip(t, 0.02 * np.sin(np.pi * t))), dtype=[("time", np.float64), ("u", np.float64)])


class AnyLog(Log):
    """A logger for FMI 2.0 (component, instance, status, category, message) and FMI 3.0
    (environment, status, category, message) callbacks alike."""

    def __call__(self, *args):
        m = args[-1]
        self.messages.append(m.decode() if isinstance(m, bytes) else str(m))


def _cvode_run(path, model, **kw):
    log = AnyLog()
    r = simulate_fmu(
        path,
        fmi_type="ModelExchange",
        solver="CVode",
        stop_time=CVODE_STOP,
        output_interval=0.01,
        input=_hydraulic_servo_input() if model == "HydraulicServo" else None,
        logger=log,
        **kw,
    )
    return r, log


@pytest.mark.parametrize("model,fmi", ARCHIVES)
def test_cvode_root_finding_over_every_indicator_0_50_s(fmu_path, fmu3_path, model, fmi):
    """fmpy's CVode (CVODE with its root finding over every event indicator, fmpy's default
    tolerance) runs 0..50 s of every archive without a root-finder error (an error raises):
    it reaches the stop time or ends with terminateSimulation and the reason logged. The
    loops keep constraints_ok = 1 throughout, or end with the reason."""
    path = fmu_path(model) if fmi == 2 else fmu3_path(model)
    outputs = ["constraints_ok"] if model in LOOPS else None
    r, log = _cvode_run(path, model, output=outputs)
    ended_early = r["time"][-1] < CVODE_STOP - 1e-9
    if ended_early:
        assert "simulation ends at t =" in log.text(), log.text()
        assert "terminateSimulation = true" in log.text()
    else:
        assert "error" not in log.text().lower(), log.text()
    if model in LOOPS:
        ok = np.asarray(r["constraints_ok"], dtype=bool)
        assert ok.all() or (
            ended_early and ("state constraint crossed" in log.text() or "barrier crossed" in log.text())
        ), f"constraints_ok = 0 at t = {r['time'][~ok][:4]} without a reason: {log.text()}"
    if model == "TvblfController":
        # alone with zero measurements the error grows to its barrier (as in CS)
        assert ended_early and "running without a plant" in log.text(), log.text()


@pytest.mark.parametrize("model", MODELS)
def test_no_indicator_stays_at_zero_over_an_interval(fmu_path, model):
    """Along fmpy's CVode run 0..50 s, read every event indicator at each output point
    (0.01 s apart, in Continuous-Time Mode): none is exactly 0 at two consecutive points (an
    indicator that sat at its root over an interval would make CVODE's root finder stop
    with 'Root found at and very near t')."""
    from ctypes import POINTER, c_double

    path = fmu_path(model)
    nz = read_model_description(path).numberOfEventIndicators
    z = np.zeros(nz)
    rows = []

    def step_finished(time, recorder):
        recorder.fmu.getEventIndicators(z.ctypes.data_as(POINTER(c_double)), nz)
        rows.append((time, z.copy()))
        return True

    _cvode_run(path, model, step_finished=step_finished)
    assert len(rows) > 10
    zero = np.array([row == 0.0 for _, row in rows])
    both = zero[1:] & zero[:-1]
    bad = sorted({int(k) for k in np.nonzero(both.any(axis=0))[0]})
    assert not bad, (
        f"{model}: indicators {bad} are 0 at consecutive points, e.g. t = "
        f"{[rows[i][0] for i in np.nonzero(both[:, bad[0]])[0][:3]]}"
    )


# ----- the Reference FMUs' fmusim, when present ---------------------------------------------

def _fmusim():
    import os
    import shutil

    return os.environ.get("FMUSIM") or shutil.which("fmusim")


@pytest.mark.parametrize("model,fmi", ARCHIVES)
def test_reference_fmusim_cvode_runs_every_archive(fmu_path, fmu3_path, tmp_path, model, fmi):
    """`fmusim --interface-type me --solver cvode` (the Reference FMUs' simulator built with
    CVODE; $FMUSIM or fmusim on PATH) over 0..50 s: no CVODE error (no 'Root found at and
    very near'); the run reaches 50 s or ends with terminateSimulation and its reason."""
    exe = _fmusim()
    if not exe:
        pytest.skip("SKIPPED: fmusim (Reference FMUs, built with CVODE) not found: set FMUSIM or put it on PATH")
    path = fmu_path(model) if fmi == 2 else fmu3_path(model)
    out = tmp_path / "out.csv"
    extra = []
    if model == "HydraulicServo":
        # the valve command of the fmpy runs (u = 0 held would keep the valve-opening
        # indicator at its root by the input's choice)
        table = tmp_path / "input.csv"
        table.write_text("time,u\n" + "".join(f"{t},{u}\n" for t, u in _hydraulic_servo_input()))
        extra = ["--input-file", str(table), "--output-interval", "0.01"]
    r = subprocess.run(
        [exe, "--interface-type", "me", "--solver", "cvode", "--stop-time", str(CVODE_STOP),
         *extra, "--output-file", str(out), path],
        capture_output=True, text=True, timeout=900,
    )
    text = r.stdout + r.stderr
    assert "CVODE ERROR" not in text and "identically 0" not in text, text[-2000:]
    last = float(out.read_text().strip().splitlines()[-1].split(",")[0])
    if last < CVODE_STOP * (1 - 1e-6):
        assert "simulation ends at t =" in text and "terminateSimulation = true" in text, text[-2000:]
    else:
        assert r.returncode == 0, text[-2000:]
