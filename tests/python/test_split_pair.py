"""HydraulicServo + TvblfController with their default parameters (the split preset of
docs/model.md 4.3, the plant's built-in flow error on) under libcosim (libcosimpy) and ecos
(ecospy) at the communication steps real masters use, 1 ms and 5 ms, over 0..50 s: every
constraint holds throughout (constraints_ok true at every communication point, |z_i| < k_ai
in the controller's own monitors) and the loop tracks.

Both masters are fixed-step Jacobi (one step of loop lag, tests/python/test_masters.py).
libcosim's observer shows the values read before the transfer (the controller's monitors
evaluated from the previous measurements), ecos's get_real those after it (from the
current ones): both views are checked. The true tracking error x(t) - yd(t) is z1 + (x -
x_meas) in either view (z1 = x_meas - yd(t)).

ecos (ecospy 0.7.2) does not stop on an FMU's fmi2Discard: it keeps stepping the others and
keeps reporting the failed FMU's last outputs (constraints_ok stays true in its view, u
frozen). So the tests also check that the controller really stepped to every communication
point: its monitor ka1 must follow k_a1(t) = c1 + a1 sin(w t) - D1 ([M8]-[M9]) at each t.

Self-contained: drives libcosimpy and ecospy directly.
"""
import numpy as np
import pytest
from fmpy import read_model_description

T_END = 50.0
CONNECTIONS = [("x", "x_meas"), ("v", "v_meas"), ("a", "a_meas"), ("PL", "PL_meas")]
MONITORS = ["z1", "z2", "z3", "ka1", "ka2", "ka3", "u", "x_meas"]


def _starts(path):
    md = read_model_description(str(path))
    return {v.name: float(v.start) for v in md.modelVariables
            if v.causality == "parameter" and v.type == "Real"}


def _vrs(path):
    md = read_model_description(str(path))
    return {v.name: v.valueReference for v in md.modelVariables}


def _libcosim(plant, ctrl, h, n):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    pv, cv = _vrs(plant), _vrs(ctrl)
    ex = CosimExecution.from_step_size(step_size=int(round(h * 1e9)))
    p = ex.add_local_slave(CosimLocalSlave(fmu_path=str(plant), instance_name="plant"))
    c = ex.add_local_slave(CosimLocalSlave(fmu_path=str(ctrl), instance_name="controller"))
    for a, b in CONNECTIONS:
        assert ex.connect_real_variables(p, pv[a], c, cv[b]) == 0
    assert ex.connect_real_variables(c, cv["u"], p, pv["u"]) == 0
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    mon = [cv[m] for m in MONITORS]
    ok_vr = [cv["constraints_ok"]]
    out = {m: np.full(n, np.nan) for m in MONITORS + ["x", "ok"]}
    t = np.full(n, np.nan)
    for k in range(n):
        if not ex.step(1):
            break  # a Discard from doStep fails the libcosim step: the arrays stay NaN
        t[k] = ex.status().current_time * 1e-9
        for m, v in zip(MONITORS, obs.last_real_values(c, mon)):
            out[m][k] = v
        out["ok"][k] = obs.last_boolean_values(c, ok_vr)[0]
        out["x"][k] = obs.last_real_values(p, [pv["x"]])[0]
    return t, out


def _ecos(plant, ctrl, h, n):
    from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure

    EcosLib.set_log_level("warn")
    ss = EcosSimulationStructure()
    ss.add_model("plant", str(plant))
    ss.add_model("controller", str(ctrl))
    for a, b in CONNECTIONS:
        ss.make_real_connection(f"plant::{a}", f"controller::{b}")
    ss.make_real_connection("controller::u", "plant::u")
    out = {m: np.full(n, np.nan) for m in MONITORS + ["x", "ok"]}
    t = np.full(n, np.nan)
    with EcosSimulation(structure=ss, step_size=h) as sim:
        assert sim.init() is not False, EcosLib.get_last_error()
        for k in range(n):
            t[k] = sim.step(1)
            for m in MONITORS:
                out[m][k] = sim.get_real(f"controller::{m}")
            out["ok"][k] = sim.get_bool("controller::constraints_ok")
            out["x"][k] = sim.get_real("plant::x")
        sim.terminate()
    return t, out


RUNS = {"libcosim": _libcosim, "ecos": _ecos}


@pytest.fixture(scope="module")
def runs(fmu_dir):
    plant, ctrl = fmu_dir / "HydraulicServo.fmu", fmu_dir / "TvblfController.fmu"
    cache = {}

    def get(master, h):
        if (master, h) not in cache:
            n = int(round(T_END / h))
            cache[(master, h)] = RUNS[master](plant, ctrl, h, n)
        return cache[(master, h)]

    return get


@pytest.mark.parametrize("h", [1e-3, 5e-3])
@pytest.mark.parametrize("master", ["libcosim", "ecos"])
def test_defaults_keep_every_constraint_over_50_s(master, h, runs, fmu_dir):
    t, v = runs(master, h)
    n = int(round(T_END / h))
    assert np.all(np.isfinite(t)), f"{master} at {h} s stopped at t = {np.nanmax(t)} s"
    np.testing.assert_allclose(t, h * np.arange(1, n + 1), rtol=0, atol=1e-6)
    assert np.all(v["ok"] != 0), \
        f"{master} at {h} s: constraints_ok false first at t = {t[np.argmin(v['ok'])]} s"
    # the controller stepped to every t (a stopped FMU's frozen outputs would not follow)
    st = _starts(fmu_dir / "TvblfController.fmu")
    ka1 = st["constraint.c1"] + st["constraint.a1"] * np.sin(st["constraint.w"] * t) \
        - st["constraint.D1"]
    np.testing.assert_allclose(v["ka1"], ka1, rtol=0, atol=1e-12)
    for i in (1, 2, 3):
        z, ka = v[f"z{i}"], v[f"ka{i}"]
        bad = np.flatnonzero(~(np.abs(z) < ka))
        assert bad.size == 0, f"{master} at {h} s: |z{i}| >= k_a{i} at t = {t[bad[0]]} s"


@pytest.mark.parametrize("h", [1e-3, 5e-3])
@pytest.mark.parametrize("master", ["libcosim", "ecos"])
def test_defaults_track(master, h, runs):
    """The loop follows the reference (not a loop at rest inside wide barriers): the rod
    travels over most of the reference's range, and the true tracking error over 40..50 s
    stays within the ServoLoop figure the split preset was tuned against (0.126 mm RMS,
    docs/model.md 4.3), and its maximum within the position barrier's 10 %."""
    t, v = runs(master, h)
    x = v["x"]
    assert np.ptp(x) > 0.025  # |yd| reaches 0.02 atan(1) = 15.7 mm on both sides
    err = v["z1"] + (x - v["x_meas"])  # x(t) - yd(t) in either master's view
    tail = t >= 40.0
    rms = float(np.sqrt(np.mean(err[tail] ** 2)))
    assert rms < 0.126e-3, f"{master} at {h} s: RMS z1 over 40..50 s = {rms * 1e3:.4f} mm"
    assert np.max(np.abs(err)) < 0.1 * np.min(v["ka1"])


def test_masters_see_the_same_loop(runs):
    """libcosim and ecos run the same coupled trajectory (the plant's x, which neither
    master's view shifts), to rounding."""
    for h in (1e-3, 5e-3):
        (_, lc), (_, ec) = runs("libcosim", h), runs("ecos", h)
        assert np.max(np.abs(lc["x"] - ec["x"])) < 1e-9 * np.max(np.abs(lc["x"]))
