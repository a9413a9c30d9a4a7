"""The derivative interfaces of the FMI 2.0 Co-Simulation FMUs (issue 11, item 3), from
Python: HydraulicServo declares canInterpolateInputs="true" and maxOutputDerivativeOrder="1",
TvblfController canInterpolateInputs="true" and maxOutputDerivativeOrder="1" (u' exact).

* fmpy.simulate_fmu(..., set_input_derivatives=True) on HydraulicServo with a ramp on u
  (with fmpy 0.3.32's derivative buffer sized to the inputs, see the fixture): it runs, and at a coarse communication step the interpolated input lands much closer to a
  fine run than the held one.
* The split pair under the Python master (servo_tools.cosim.run_python) with the inputs'
  derivatives handed over - from the plant's exact output derivatives (OMSimulator's way) or
  from backward differences (fmpy's way): it keeps its constraints at 1 ms and the
  derivatives change the result.
"""
import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from servo_tools import cosim


def test_the_xml_declares_the_derivative_capabilities(fmu_dir):
    p = read_model_description(str(fmu_dir / "HydraulicServo.fmu")).coSimulation
    c = read_model_description(str(fmu_dir / "TvblfController.fmu")).coSimulation
    assert p.canInterpolateInputs and p.maxOutputDerivativeOrder == 1
    assert c.canInterpolateInputs and c.maxOutputDerivativeOrder == 1


@pytest.fixture
def fmpy_input_derivatives_fixed(monkeypatch):
    """fmpy 0.3.32's Input allocates room for 9 input derivatives per variable type
    (``derivatives=(value_type * 9)()``) and fails (ValueError: Can only assign sequence of
    same size) for any other number of continuous Real inputs - HydraulicServo has 3. The
    fix sizes that buffer to the inputs; nothing else of fmpy changes."""
    import fmpy.simulation as sim

    init = sim.Input.__init__

    def fixed(self, *args, **kwargs):
        init(self, *args, **kwargs)
        self.continuous = [c._replace(derivatives=(c.derivatives._type_ * len(c.vrs))())
                           for c in self.continuous]

    monkeypatch.setattr(sim.Input, "__init__", fixed)


def _plant_with_ramp(fmu_dir, h, derivatives):
    # u ramps from 0 to 0.2 V over 0.5 s (a constant slope: fmpy's derivative is exact)
    # (every input in the table: fmpy 0.3.32 fails to set derivatives of a partial one)
    signal = np.array([(0.0, 0.0, 0.0, 0.0), (0.5, 0.2, 0.0, 0.0)],
                      dtype=[("time", np.float64), ("u", np.float64), ("F_load", np.float64),
                             ("Q_error", np.float64)])
    r = simulate_fmu(str(fmu_dir / "HydraulicServo.fmu"), stop_time=0.5, output_interval=h,
                     input=signal, output=["x", "v", "u"], set_input_derivatives=derivatives)
    return r


def test_fmpy_set_input_derivatives_on_the_plant(fmu_dir, fmpy_input_derivatives_fixed):
    fine = _plant_with_ramp(fmu_dir, 1e-4, False)
    held = _plant_with_ramp(fmu_dir, 0.02, False)
    interp = _plant_with_ramp(fmu_dir, 0.02, True)
    x_ref = fine["x"][-1]
    assert abs(x_ref) > 1e-4  # the ramp moves the piston
    e_held = abs(held["x"][-1] - x_ref)
    e_interp = abs(interp["x"][-1] - x_ref)
    # held over 0.02 s the command lags by 0.01 s on average; interpolated it does not.
    # Measured: x(0.5) = 5.0e-3 m, error 2.2e-4 m held, 7.9e-6 m interpolated (factor 28).
    assert e_interp < 0.1 * e_held, (e_interp, e_held, x_ref)


@pytest.mark.parametrize("derivatives", ["output", "backward"])
def test_split_pair_with_input_derivatives(fmu_dir, derivatives):
    fmus, conns = cosim.servo_system(fmu_dir)
    h, n = 1e-3, 2000
    rec = [("plant", "x"), ("controller", "z1"), ("controller", "x_meas"),
           ("controller", "u"), ("controller", "constraints_ok")]
    base = cosim.run_python(fmus, conns, h, n, rec)
    with_d = cosim.run_python(fmus, conns, h, n, rec, derivatives=derivatives)
    assert np.all(with_d[("controller", "constraints_ok")] != 0)
    # the controller's measurement moved along its derivative within the step: after the
    # step it reads x(t_k) + x'(t_k) h (or the backward slope), no longer the held x(t_k)
    diff = np.max(np.abs(with_d[("controller", "u")] - base[("controller", "u")]))
    assert diff > 0.0
    x_meas_moved = np.abs(with_d[("controller", "x_meas")][1:] - with_d[("plant", "x")][:-1])
    assert np.max(x_meas_moved) > 0.0
