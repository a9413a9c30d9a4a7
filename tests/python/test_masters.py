"""HydraulicServo + TvblfController co-simulated by two third-party masters, libcosim
(libcosimpy) and ecos (ecospy), at h = 1e-4 s over 0..5 s.

How the masters couple (established here, not assumed):
* Both step every FMU over [t_k, t_k + h] with the inputs set after the previous step, then
  read each connected output once and write it to the connected inputs (fixed-step Jacobi).
  The controller's u is a direct-feedthrough output, read before its own inputs change, so
  the plant applies over [t_k, t_k + h] the command computed from the measurements of
  t_{k-1}: one step of lag around the loop, in *both* masters.
* libcosim's last-value observer shows the values read after the step, before the transfer:
  the controller's x_meas lags the plant's x by one step.
* ecos's get_real shows the values after the transfer: x_meas equals x, no visible lag,
  although the loop itself carries the same one-step delay.
So each master must reproduce, to rounding, a Python master over FMU2Slave that makes the
same calls in the same order (cosim.run_python, scheme "jacobi"); and both must stay within
the coupling error of the internally coupled ServoLoop.
"""
import numpy as np
import pytest
from fmpy import read_model_description

from _system import (H, N, RECORD, T_END, assert_constraints_kept, cosim,
                     max_rel_dev, servo_loop)

X = ("plant", "x")
U = ("controller", "u")
Z1 = ("controller", "z1")
XM = ("controller", "x_meas")


@pytest.fixture(scope="module")
def system(fmu_dir):
    return cosim.servo_system(fmu_dir)


@pytest.fixture(scope="module")
def emulated(system):
    return cosim.run_python(*system, H, N, RECORD, scheme="jacobi")


@pytest.fixture(scope="module")
def libcosim_run(system):
    return cosim.run_libcosim(*system, H, N, RECORD, log_level="INFO")


@pytest.fixture(scope="module")
def ecos_run(system):
    return cosim.run_ecos(*system, H, N, RECORD, log_level="info")


@pytest.fixture(scope="module")
def reference(fmu_path):
    return servo_loop(fmu_path)


def _scales(res):
    """Per-variable scale for rounding-level comparisons: the signal's own size."""
    return {k: max(float(np.max(np.abs(v))), 1e-300) for k, v in res.items()}


def test_time_grid(libcosim_run, ecos_run):
    t = H * np.arange(1, N + 1)
    # libcosim counts integer nanoseconds: exact grid
    np.testing.assert_allclose(libcosim_run.time, t, rtol=0, atol=1e-12)
    # ecos adds h in floating point: drifts by rounding only (a step count, not a stop time,
    # must end its runs)
    np.testing.assert_allclose(ecos_run.time, t, rtol=0, atol=1e-9)
    assert libcosim_run.time[-1] == pytest.approx(T_END)


@pytest.mark.parametrize("master", ["libcosim", "ecos"])
def test_master_keeps_every_constraint(master, libcosim_run, ecos_run):
    res = {"libcosim": libcosim_run, "ecos": ecos_run}[master]
    assert_constraints_kept(res, what=master)
    # the loop actually tracks: the position follows the reference within the barrier and
    # moves by more than the barrier (not a loop sitting at rest)
    assert np.ptp(res[X]) > 2 * np.max(res[("controller", "ka1")])


def test_libcosim_is_the_jacobi_call_sequence(libcosim_run, emulated):
    """libcosim's observer = the emulator's values before the transfer, to rounding (the
    only difference: libcosim forms t_k from integer ns)."""
    dev = max_rel_dev(libcosim_run.values, emulated.values, RECORD[:-2] + [X],
                      _scales(emulated.values))
    assert max(dev.values()) < 1e-9, dev


def test_ecos_is_the_jacobi_call_sequence(ecos_run, emulated):
    """ecos's get_real = the emulator's values after the transfer, to rounding."""
    dev = max_rel_dev(ecos_run.values, emulated.post, RECORD[:-2] + [X],
                      _scales(emulated.post))
    assert max(dev.values()) < 1e-9, dev


def test_observed_lag(libcosim_run, ecos_run):
    """libcosim shows x_meas one step behind x; ecos shows none."""
    lc, ec = libcosim_run, ecos_run
    assert np.array_equal(lc[XM][1:], lc[X][:-1])
    assert lc[XM][0] == 0.0
    assert np.array_equal(ec[XM], ec[X])


def test_loop_lag_is_one_step_in_both_masters(system, libcosim_run, ecos_run, emulated):
    """The coupled dynamics of both masters differ from a lag-free (Gauss-Seidel) master by
    far more than from the one-step-lag emulator: the plant trajectories (identical in the
    pre and post views) carry the lag."""
    n = 5000  # 0.5 s is enough to separate the schemes
    gs = cosim.run_python(*system, H, n, [X], scheme="gauss-seidel",
                          order=["controller", "plant"])
    scale = np.max(np.abs(emulated[X][:n]))
    for res in (libcosim_run, ecos_run):
        d_jacobi = np.max(np.abs(res[X][:n] - emulated[X][:n])) / scale
        d_gs = np.max(np.abs(res[X][:n] - gs[X])) / scale
        assert d_jacobi < 1e-9
        assert d_gs > 1e-5 > 1e3 * d_jacobi


@pytest.mark.parametrize("master", ["libcosim", "ecos"])
def test_master_matches_servo_loop_within_the_coupling_error(master, libcosim_run, ecos_run,
                                                              reference):
    """Against ServoLoop (same plant and controller coupled continuously inside one FMU,
    its flow disturbance off as in the co-simulation; fmpy, same output grid).

    The strict check is the one above (each master = the emulated Jacobi sequence to
    rounding). This one bounds what the coupling itself costs. Two O(h) effects separate the
    co-simulation from ServoLoop: the one-step lag of u, and the weight law integrated with
    the measurements held over the step (ServoLoop uses the RK4 stage states);
    test_coupling_error_is_first_order checks that they scale with h. What a user needs is
    that they are small against the constraints, so the tolerances are fractions of the
    barriers: x within 1 % of k_a1 (the tracking envelope); z_i within 10 % of k_ai, so
    the barrier usage seen in ServoLoop carries over to the co-simulation within 10 points;
    u within 5 % of max|u|. At h = 1e-4 s the deviations are about 0.2 % of k_a1 for x and
    z1, 1.2 % of k_a2, 5 % of k_a3 (z3 is the acceleration error, the most sensitive to a
    delayed command) and 0.3 % (libcosim) / 1.2 % (ecos, post-transfer view) of max|u|."""
    res = {"libcosim": libcosim_run, "ecos": ecos_run}[master]
    ref = reference
    np.testing.assert_allclose(res.time, ref["time"], atol=1e-9)
    ka = {i: float(np.min(ref[f"ka{i}"])) for i in (1, 2, 3)}
    checks = [(X, "x1", 0.01 * ka[1]), (Z1, "z1", 0.1 * ka[1]),
              (("controller", "z2"), "z2", 0.1 * ka[2]), (("controller", "z3"), "z3", 0.1 * ka[3]),
              (U, "u", 0.05 * float(np.max(np.abs(ref["u"]))))]
    view = res.values
    for key, name, tol in checks:
        # ecos's monitors are evaluated after the transfer, libcosim's before: the same
        # trajectory, seen on either side of the transfer
        dev = float(np.max(np.abs(view[key] - ref[name])))
        assert dev < tol, f"{master} {name}: deviation {dev} >= tolerance {tol}"


def test_coupling_error_is_first_order(system, fmu_path):
    """The deviation from ServoLoop halves with h (first-order coupling error), which is
    what the 1 % tolerance above rests on. Run with the emulator (the masters reproduce it
    to rounding) at h and 2h over 1 s."""
    t_end = 1.0
    dev = {}
    for h in (H, 2 * H):
        n = int(round(t_end / h))
        res = cosim.run_python(*system, h, n, [X], scheme="jacobi")
        ref = servo_loop(fmu_path, h=h, t_end=t_end)
        dev[h] = float(np.max(np.abs(res[X] - ref["x1"])))
    ratio = dev[2 * H] / dev[H]
    assert 1.6 < ratio < 2.5, dev


def test_masters_log_no_warning_or_error(system, capfd):
    """A short run of each master at its info level: neither libcosim (with FMI Library
    inside) nor ecos logs a warning or an error about the FMUs."""
    cosim.run_libcosim(*system, H, 100, [X], log_level="INFO")
    cosim.run_ecos(*system, H, 100, [X], log_level="info")
    out = capfd.readouterr()
    text = out.out + out.err
    bad = [line for line in text.splitlines()
           if any(tag in line.lower() for tag in ("[warning]", "[warn]", "[error]", "[fatal]",
                                                  "[critical]"))]
    assert not bad, "\n".join(bad)
    # libcosim did load both binaries (the log is not empty because logging was off)
    assert text.count("Loading 'linux64' binary") >= 2, text[-2000:]


def test_start_values_reach_the_fmus(system):
    """A start value given to each master changes the run the same way: with the
    controller's position barrier raised (constraint.c1), k_a1 follows in both."""
    sv = {"controller": {"constraint.c1": 0.03}}
    rec = [("controller", "ka1")]
    lc = cosim.run_libcosim(*system, H, 10, rec, start_values=sv)
    ec = cosim.run_ecos(*system, H, 10, rec, start_values=sv)
    py = cosim.run_python(*system, H, 10, rec, start_values=sv)
    base = cosim.run_python(*system, H, 10, rec)
    md = read_model_description(system[0]["controller"])
    c1 = next(float(v.start) for v in md.modelVariables if v.name == "constraint.c1")
    d = 0.03 - c1  # k_a1 = c1 + a1 sin(w t) - D1 shifts by the change of c1
    for r in (lc, ec, py):
        np.testing.assert_allclose(r[rec[0]] - base[rec[0]], d, rtol=1e-9)


def test_servo_cosim_prints_labelled_margins_and_is_quiet(fmu_dir):
    """servo-cosim: each master's margins by name and unit, no bare tuple, and libcosim
    and ecos at warning level unless --verbose."""
    import subprocess
    import sys
    from pathlib import Path

    exe = Path(sys.executable).with_name("servo-cosim")
    r = subprocess.run([str(exe), str(fmu_dir)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    for master in ("libcosim", "ecos"):
        assert f"{master}: HydraulicServo + TvblfController, h = 1e-4 s, t_end = 1 s" in r.stdout
    for i, unit in ((1, "mm"), (2, "mm/s"), (3, "mm/s^2")):
        assert r.stdout.count(f"min over t of k_a{i} - |z{i}| = ") == 2
        assert f" {unit}\n" in r.stdout
    assert r.stdout.count("constraints_ok throughout: yes") == 2
    assert "(" not in r.stdout and "[" not in r.stdout  # no tuple or list printed
    quiet = len((r.stdout + r.stderr).splitlines())
    assert quiet == 10, r.stdout + r.stderr
    loud = subprocess.run([str(exe), str(fmu_dir), "--verbose"], capture_output=True, text=True)
    assert loud.returncode == 0
    assert len((loud.stdout + loud.stderr).splitlines()) > quiet + 5
