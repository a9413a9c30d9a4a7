"""The Python load hook (servo_tools.cosim.run_load_hook, FunctionLoad): the split pair with
a load F_load(t, x, v) written as a Python function, under the Python master's Jacobi and
Gauss-Seidel couplings.

* It is the same run as the existing path, the PythonFMU load RodLoad (tools/servo_tools/
  load) in the same master, and under Jacobi as libcosim with RodLoad: to 1e-12 of the
  signal's range against the Python master (measured: equal to the bit, the force law is
  the same floating-point expression), 1e-9 against libcosim (test_load.py's tolerance for
  libcosim against the Python master: libcosim forms t_k from integer nanoseconds).
* The stiff spring of the docs (k = 1e5 N/m at 1 ms) saturates the valve: k x grows past
  the cylinder's capacity A (Ps - Pr) = 1 400 N, u sits at its limit, and the controller
  FMU stops the run; the hook ends there with the FMU's own message as its reason.
"""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from _system import build_load_fmu
from servo_tools import cosim

K, C = 1.0e4, 100.0            # a soft spring-damper the controller rides through
H, T = 1e-3, 1.0
KEYS = [("plant", "x"), ("load", "F_load"), ("controller", "u"), ("controller", "z3")]
ORDER = {"jacobi": None, "gauss-seidel": ["load", "controller", "plant"]}


def soft(t, x, v):
    return K * x + C * v


@pytest.fixture(scope="module")
def load_fmu(tmp_path_factory):
    return build_load_fmu(tmp_path_factory.mktemp("load"))


@pytest.fixture(scope="module")
def rodload(fmu_dir, load_fmu):
    """The same spring-damper as RodLoad: k, c, no contact (x_c far beyond the stroke)."""
    fmus, conns = cosim.servo_system(fmu_dir, load_fmu)
    start = {"load": {"k": K, "c": C, "x0": 0.0, "x_c": 1.0}}
    return fmus, conns, start


def _rel(a, b):
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300))


@pytest.mark.parametrize("master", ["jacobi", "gauss-seidel"])
def test_hook_is_the_rodload_fmu_in_the_same_master(master, fmu_dir, rodload):
    fmus, conns, start = rodload
    n = int(round(T / H))
    ref = cosim.run_python(fmus, conns, H, n, KEYS, start_values=start, scheme=master,
                           order=ORDER[master])
    hook = cosim.run_load_hook(soft, H, T, master, fmu_dir, record=KEYS, progress=False)
    assert hook.completed and len(hook.time) == n
    np.testing.assert_array_equal(hook.time, ref.time)
    for key in KEYS:
        assert _rel(hook[key], ref[key]) <= 1e-12, (master, key, _rel(hook[key], ref[key]))
    # the load acts: a sizeable force, and the two couplings see it differently
    assert np.max(np.abs(hook[("load", "F_load")])) > 50.0


def test_masters_differ_and_jacobi_is_libcosims(fmu_dir, rodload):
    fmus, conns, start = rodload
    n = int(round(T / H))
    jac = cosim.run_load_hook(soft, H, T, "jacobi", fmu_dir, record=KEYS, progress=False)
    gs = cosim.run_load_hook(soft, H, T, "gauss-seidel", fmu_dir, record=KEYS, progress=False)
    assert _rel(jac[("controller", "u")], gs[("controller", "u")]) > 1e-6
    lc = cosim.run_libcosim(fmus, conns, H, n, KEYS, start_values=start)
    for key in KEYS:
        assert _rel(jac[key], lc[key]) < 1e-9, (key, _rel(jac[key], lc[key]))


def test_stiff_spring_saturates_the_valve_and_stops_with_the_fmus_reason(fmu_dir, tmp_path):
    """The docs' example: F_load = k x, k = 1e5 N/m, 1 ms, Gauss-Seidel (no lag)."""
    res = cosim.run_load_hook(lambda t, x, v: 1e5 * x, 1e-3, 5.0, "gauss-seidel", fmu_dir,
                              progress=False)
    assert not res.completed
    assert 1.0 < res.stopped_at < 5.0
    assert res.time[-1] == pytest.approx(res.stopped_at)
    # the reason is what the controller FMU logged with its fmi2Discard
    discards = [text for status, _, text in res.messages if status == 2]
    assert discards and res.reason == "\n".join(discards)
    assert "barrier crossed" in res.reason
    # the FMU's own message names the cause first, not the step or the barrier
    assert "the valve command has been saturated at u = -10 V" in res.reason, res.reason
    assert "the actuator is at its capacity" in res.reason, res.reason
    assert "smaller communication step" not in res.reason, res.reason
    # and the cause: the command sat at its limit while k x exceeded A (Ps - Pr)
    cap = cosim.capacity(fmu_dir)
    assert cap["force"] == pytest.approx(2e-4 * 7e6)
    since = cosim.saturated_since(res, cap["u_max"])
    assert since is not None and since < res.stopped_at
    assert abs(res[("load", "F_load")][-1]) > cap["force"]
    text = cosim.describe_run(res, fmu_dir)
    assert f"stopped by an FMU in the step from t = {res.stopped_at:g} s" in text
    assert "valve saturated: |u| = u_max from t = " in text and "exceeds the capacity" in text
    png = cosim.plot_load_run(res, tmp_path / "spring.png", fmu_dir)
    assert Path(png).stat().st_size > 20_000


def test_stiff_spring_command_line_under_jacobi(fmu_dir, tmp_path):
    """servo-cosim --load: exit status 3 when an FMU stopped the run, the reason printed."""
    exe = Path(sys.executable).with_name("servo-cosim")
    r = subprocess.run([str(exe), str(fmu_dir), "--load", "1e5*x", "--step", "1e-3",
                        "--stop-time", "5", "--plot", str(tmp_path / "j.png")],
                       capture_output=True, text=True)
    assert r.returncode == 3, r.stdout + r.stderr
    assert "under Jacobi at h = 0.001 s over 0..5 s" in r.stdout
    assert "stopped by an FMU in the step from t = " in r.stdout
    assert "reason: fmi2DoStep: " in r.stdout and "barrier crossed" in r.stdout
    assert (tmp_path / "j.png").stat().st_size > 20_000


def test_progress_is_reported(fmu_dir):
    class Bar:
        def __init__(self):
            self.n, self.closed = 0, False

        def update(self, k):
            self.n += k

        def close(self):
            self.closed = True

    bar = Bar()
    res = cosim.run_load_hook(soft, 1e-3, 0.5, "jacobi", fmu_dir, progress=bar)
    assert res.completed and bar.closed and bar.n == 500


def test_a_bad_load_function_is_named(fmu_dir):
    with pytest.raises(TypeError, match="F_load"):
        cosim.FunctionLoad(3.0)
    with pytest.raises(FloatingPointError, match=r"load: F_load\(.*\) = nan"):
        cosim.run_load_hook(lambda t, x, v: float("nan"), 1e-3, 0.1, "jacobi", fmu_dir,
                            progress=False)
    with pytest.raises(ValueError, match="unknown names"):
        cosim.load_function("k*x")
    f = cosim.load_function("2e4*x + 10*v - np.sin(t)")
    assert f(0.5, 0.01, 0.2) == pytest.approx(2e4 * 0.01 + 10 * 0.2 - np.sin(0.5))


def test_captured_messages_leave_other_runs_logging_as_before(fmu_dir, capfd):
    """A hook run captures the FMUs' messages in its own list; a later run with fmpy's
    default callbacks still prints its FMU's messages, and the first list does not grow."""
    from fmpy.fmi1 import FMICallException

    stiff = cosim.FunctionLoad(lambda t, x, v: 1e5 * x, "spring")
    first = cosim.run_load_hook(stiff, 1e-3, 3.0, "jacobi", fmu_dir, progress=False)
    assert not first.completed and first.messages
    kept = list(first.messages)
    capfd.readouterr()
    fmus, conns = cosim.servo_system(fmu_dir, stiff)
    with pytest.raises(FMICallException):
        cosim.run_python(fmus, conns, 1e-3, 3000, KEYS)
    out = capfd.readouterr()
    assert "barrier crossed" in out.out + out.err
    assert first.messages == kept
