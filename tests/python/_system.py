"""Helpers for the system-level tests (masters, load, SSP/OSP): the common experiment and
reference runs."""
import numpy as np
from fmpy import simulate_fmu

from servo_tools import cosim
from servo_tools.load import build_load_fmu  # noqa: F401  (re-exported for the tests)

H = 1e-4       # communication step [s]
T_END = 5.0    # experiment length [s]
N = int(round(T_END / H))
RECORD = cosim.MONITORS + [("plant", "x")]
# ServoLoop with the split pair's defaults (docs/model.md 4.3: its physical preset with
# constraint.c3 = 3.0 and gain.gamma1 = 100); both have the flow error w = w_amp (sin t + 2)
# built in (HydraulicServo's disturbance.w_amp), so the reference keeps it on
LOOP_START = {"constraint.c3": 3.0, "gain.gamma1": 100.0}


def servo_loop(fmu_path, h=H, t_end=T_END):
    """ServoLoop through fmpy on the co-simulation's output grid, without t = 0."""
    res = simulate_fmu(fmu_path("ServoLoop"), stop_time=t_end, output_interval=h,
                       output=["x1", "z1", "z2", "z3", "ka1", "ka2", "ka3", "u"],
                       start_values=LOOP_START)
    return res[1:]


def assert_constraints_kept(res, post=False, what=""):
    """|z_i| < k_ai at every sample (from the controller's own outputs) and
    constraints_ok true throughout."""
    vals = res.post if post else res.values
    for i in (1, 2, 3):
        z = vals[("controller", f"z{i}")]
        ka = vals[("controller", f"ka{i}")]
        assert np.all(np.isfinite(z)), f"{what}: z{i} not finite"
        bad = np.flatnonzero(np.abs(z) >= ka)
        assert bad.size == 0, (f"{what}: |z{i}| >= k_a{i} first at t = {res.time[bad[0]]} s "
                               f"(z = {z[bad[0]]}, k_a = {ka[bad[0]]})")
    ok = vals[("controller", "constraints_ok")]
    assert np.all(ok != 0), f"{what}: constraints_ok false at t = {res.time[np.argmin(ok)]} s"


def max_rel_dev(a, b, keys, scale):
    """max_k |a - b| / scale[key] over the keys (a, b: dicts of arrays)."""
    return {k: float(np.max(np.abs(a[k] - b[k])) / scale[k]) for k in keys}
