"""A third-party load model (RodLoad, exported by PythonFMU from tools/servo_tools/load/RodLoad.py)
attached to the plant's rod: x, v in, F_load out (design/fmus.md). Co-simulated with plant
and controller under libcosim, ecos and the Python FMU2Slave master."""
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from _system import H, N, RECORD, assert_constraints_kept, build_load_fmu, cosim

FMPY = str(Path(sys.executable).with_name("fmpy"))
F = ("load", "F_load")
X = ("plant", "x")
# a spring-damper the controller rides through: 100 N at 1 cm, 100 N s/m
SOFT = {"load": {"k": 1.0e4, "c": 100.0}}


@pytest.fixture(scope="module")
def load_fmu(tmp_path_factory):
    return build_load_fmu(tmp_path_factory.mktemp("load"))


@pytest.fixture(scope="module")
def system(fmu_dir, load_fmu):
    return cosim.servo_system(fmu_dir, load_fmu)


def test_load_fmu_validates_and_is_from_another_exporter(load_fmu):
    assert validate_fmu(str(load_fmu)) == []
    r = subprocess.run([FMPY, "validate", str(load_fmu)], capture_output=True, text=True)
    assert r.returncode == 0 and "No problems found" in r.stdout, r.stdout + r.stderr
    md = read_model_description(str(load_fmu))
    assert md.generationTool.startswith("PythonFMU")
    names = {v.name: v for v in md.modelVariables}
    assert names["x"].causality == names["v"].causality == "input"
    assert names["F_load"].causality == "output"
    for p in ("k", "c", "x0", "x_c", "k_c", "c_c"):
        assert names[p].variability == "tunable" and names[p].initial == "exact"
    # a Python host is needed: the FMU says so and its binary leaves libpython unresolved
    assert md.coSimulation.needsExecutionTool
    with zipfile.ZipFile(load_fmu) as z:
        assert "binaries/linux64/RodLoad.so" in z.namelist()
        assert "resources/RodLoad.py" in z.namelist()


def test_load_binary_needs_libpython(load_fmu, tmp_path):
    d = extract(str(load_fmu), str(tmp_path / "x"))
    out = subprocess.run(["nm", "-D", "--undefined-only", f"{d}/binaries/linux64/RodLoad.so"],
                         capture_output=True, text=True, check=True).stdout
    assert "Py_Initialize" in out or "PyObject_CallMethod" in out


def _force(p, x, v):
    f = p["k"] * (x - p["x0"]) + p["c"] * v
    if x > p["x_c"]:
        f += max(0.0, p["k_c"] * (x - p["x_c"]) + p["c_c"] * v)
    return f


def test_load_force_law_and_work(load_fmu):
    """F_load follows its law (spring-damper; press contact beyond x_c that only pushes),
    with direct feedthrough, and E_load integrates F v over each step."""
    md = read_model_description(str(load_fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(load_fmu)),
                  modelIdentifier="RodLoad", instanceName="load")
    p = {"k": 3.0e4, "c": 150.0, "x0": 0.002, "x_c": 0.01, "k_c": 2.0e6, "c_c": 1.0e3}
    s.instantiate()
    s.setReal([vr[n] for n in p], list(p.values()))
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    for x, v in [(0.0, 0.0), (0.005, -0.02), (-0.01, 0.05), (0.012, 0.01), (0.0101, -0.5)]:
        s.setReal([vr["x"], vr["v"]], [x, v])
        got = s.getReal([vr["F_load"]])[0]
        assert got == pytest.approx(_force(p, x, v), rel=1e-12, abs=1e-12), (x, v)
    # the last point: contact would pull (c_c v dominates) and contributes nothing
    assert got == pytest.approx(p["k"] * (0.0101 - p["x0"]) + p["c"] * -0.5)
    s.setReal([vr["x"], vr["v"]], [0.004, 0.03])
    e0 = s.getReal([vr["E_load"]])[0]
    s.doStep(0.0, 0.01)
    e1 = s.getReal([vr["E_load"]])[0]
    assert e1 - e0 == pytest.approx(_force(p, 0.004, 0.03) * 0.03 * 0.01, rel=1e-12)
    s.terminate()
    s.freeInstance()


@pytest.fixture(scope="module")
def runs(system):
    rec = RECORD + [F]
    return {
        "python": cosim.run_python(*system, H, N, rec, start_values=SOFT),
        "libcosim": cosim.run_libcosim(*system, H, N, rec, start_values=SOFT),
        "ecos": cosim.run_ecos(*system, H, N, rec, start_values=SOFT),
    }


@pytest.mark.parametrize("master", ["python", "libcosim", "ecos"])
def test_controller_keeps_its_constraints_with_the_load(master, runs, fmu_dir):
    res = runs[master]
    assert res.time[-1] == pytest.approx(N * H)
    assert_constraints_kept(res, what=f"{master} + RodLoad")
    # the load acts: its force is a sizeable part of the cylinder's force A Ps
    f = res[F]
    md = read_model_description(str(Path(fmu_dir) / "HydraulicServo.fmu"))
    start = {v.name: float(v.start) for v in md.modelVariables if v.start is not None
             and v.type == "Real"}
    assert np.max(np.abs(f)) > 0.05 * start["cylinder.A"] * start["supply.Ps"]
    # and it is the spring-damper's force on the plant's rod: F = k x + c v, where the
    # damping part is bounded by c max|v| < c k_b2 (k_b2 <= 0.062 m/s in this preset)
    spring = SOFT["load"]["k"] * res[X]
    assert np.max(np.abs(f - spring)) < SOFT["load"]["c"] * 0.062


def test_masters_agree_with_the_load_attached(runs):
    """libcosim = the Python master's pre-transfer view and ecos = its post-transfer view,
    to rounding, with three FMUs from two exporters in the loop."""
    py = runs["python"]
    for master, view in (("libcosim", py.values), ("ecos", py.post)):
        res = runs[master]
        for key in [X, F, ("controller", "u"), ("controller", "z3")]:
            scale = np.max(np.abs(view[key]))
            dev = np.max(np.abs(res[key] - view[key])) / scale
            assert dev < 1e-9, (master, key, dev)


def test_load_changes_the_motion(runs, system, fmu_dir):
    """With the load the controller needs a different command: compare with the same
    system without it (the plant's F_load input stays 0)."""
    fmus, conns = cosim.servo_system(fmu_dir)
    bare = cosim.run_python(fmus, conns, H, N, [("controller", "u")])
    du = np.max(np.abs(runs["python"][("controller", "u")] - bare[("controller", "u")]))
    # the spring's force k x needs A Kf-scale extra command; at least 1 % of max|u|
    assert du > 0.01 * np.max(np.abs(bare[("controller", "u")]))


def test_press_contact_beyond_the_barrier_budget_stops_cleanly(system, capfd):
    """A stiff press contact (1e6 N/m from x = 10 mm) is where the controller cannot keep
    its constraints: on contact the load force rises at k_c v (~ 6e4 N/s), so the rod's
    acceleration changes by ~ k_c v / m ~ 1.5e3 m/s^3, far beyond what the controller can
    follow inside its barriers (the physical preset's k_a3 ~ 0.2 m/s^2 is crossed first; with
    the split pair's defaults, docs/model.md 4.3, k_a3 ~ 2.9 m/s^2 holds a little longer and
    the velocity error z2 crosses k_a2 ~ 0.035 m/s as the contact stops the rod). The
    controller FMU must stop the step with fmi2Discard and name the barrier and its cause (the
    valve pushed to its limit against the contact, the load pressure at the supply
    pressure); the master stops there, not later, and never with non-finite values."""
    press = {"load": {"k": 0.0, "c": 0.0, "x_c": 0.01, "k_c": 1.0e6, "c_c": 2.0e3}}
    with pytest.raises(FMICallException) as exc:
        cosim.run_python(*system, H, N, [X], start_values=press)
    assert exc.value.status == 2  # fmi2Discard
    text = capfd.readouterr()
    log = text.out + text.err
    assert "barrier crossed" in log and ("|z2| >= k_a2" in log or "|z3| >= k_a3" in log), \
        log[-2000:]
    # the contact stops the rod and the controller pushes the valve to its limit: the
    # message names that first (since when, the load pressure against the supply)
    assert "the valve command has been saturated at u = 10 V" in log, log[-2000:]
    assert "the actuator is at its capacity" in log, log[-2000:]
    assert "smaller communication step" not in log, log[-2000:]
    # where: just after the rod first reaches the contact position
    fmus, conns = system
    free = cosim.run_python(fmus, conns, H, N, [X], start_values={"load": {"k": 0.0, "c": 0.0}})
    t_contact = free.time[np.argmax(free[X] > 0.01)]
    t_stop = float(log.split("barrier crossed at t = ")[1].split(" s")[0])
    # the physical preset stopped within 0.1 s of contact; the split defaults' wider z3
    # barrier holds the contact for ~0.35 s until z2 crosses (measured: contact at 1.057 s,
    # stop at 1.410 s)
    assert t_contact <= t_stop < t_contact + 0.5, (t_contact, t_stop)
