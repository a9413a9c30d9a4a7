"""fmi2GetDirectionalDerivative (issue 10, item 4) from a third-party host: fmpy's
FMU2Model/FMU2Slave bindings of the release archives.

- The archives declare providesDirectionalDerivative="true" in both interfaces.
- The exact linearization of HydraulicServo at rest (x = 0, P1 = P2 = Ps/2, u = 0), built
  column by column from fmi2GetDirectionalDerivative, has the hydraulic mode of the
  textbook: a complex pair whose magnitude is the natural frequency
  omega_h = sqrt(Bv A^2/m (1/V01 + 1/V02)) (model.md [M1], [M5]; at u = 0 the valve
  contributes nothing), a rigid-body eigenvalue 0 for the position and the leakage
  mode -Bv Cm (1/V01 + 1/V02)-like decay of the mean pressure; the Jacobian agrees with
  central differences of fmi2GetDerivatives.
- The controller in Co-Simulation: du/dx_meas from fmi2GetDirectionalDerivative agrees
  with a central difference of fmi2SetReal/fmi2GetReal.
"""
import numpy as np
import pytest
from fmpy import read_model_description

from test_model_exchange import _get, _me_instance, _ptr


@pytest.mark.parametrize("model", ["HydraulicServo", "TvblfController", "ServoLoop",
                                   "PaperExample"])
def test_the_xml_declares_directional_derivatives(fmu_path, model):
    md = read_model_description(fmu_path(model))
    assert md.modelExchange.providesDirectionalDerivative
    assert md.coSimulation.providesDirectionalDerivative


def _jacobian(fmu, md):
    """d der(x)/dx of all states, column by column from fmi2GetDirectionalDerivative."""
    der = [d.variable.valueReference for d in md.derivatives]
    states = [d.variable.derivative.valueReference for d in md.derivatives]
    return np.array([fmu.getDirectionalDerivative(der, [s], [1.0]) for s in states]).T


def test_plant_linearization_has_the_hydraulic_natural_frequency(fmu_path, tmp_path):
    md = read_model_description(fmu_path("HydraulicServo"))
    fmu, vr, starts, nx = _me_instance(fmu_path, "HydraulicServo", tmp_path)
    try:
        jac = _jacobian(fmu, md)
        p = {k: float(starts[k]) for k in ["load.m", "cylinder.A", "oil.Bv", "cylinder.V01",
                                           "cylinder.V02"]}
        omega_h = np.sqrt(p["oil.Bv"] * p["cylinder.A"] ** 2 / p["load.m"]
                          * (1 / p["cylinder.V01"] + 1 / p["cylinder.V02"]))
        # the active states x, v, P1, P2 (the spool without lag is inactive: a zero column)
        lam = np.linalg.eigvals(jac[:4, :4])
        pair = lam[np.abs(lam.imag) > 0]
        assert len(pair) == 2, lam
        assert abs(np.abs(pair[0]) / omega_h - 1) < 1e-2, (pair, omega_h)
        assert np.all(pair.real < 0)  # damped by the viscous friction and the leakage
        assert np.min(np.abs(lam)) < 1e-9 * omega_h  # the position: a rigid-body mode
        assert np.all(jac[:, 4] == 0) and np.all(jac[4, :] == 0)
        # and it is the Jacobian: central differences of fmi2GetDerivatives
        x0 = _get(fmu.getContinuousStates, nx)
        nominal = _get(fmu.getNominalsOfContinuousStates, nx)
        for k in range(4):
            h = 1e-6 * max(abs(x0[k]), nominal[k])
            xp, xm = x0.copy(), x0.copy()
            xp[k] += h
            xm[k] -= h
            fmu.setContinuousStates(_ptr(xp), nx)
            dp = _get(fmu.getDerivatives, nx)
            fmu.setContinuousStates(_ptr(xm), nx)
            dm = _get(fmu.getDerivatives, nx)
            fmu.setContinuousStates(_ptr(x0), nx)
            fd = (dp - dm) / (2 * h)
            scale = np.max(np.abs(fd))
            assert np.allclose(jac[:, k], fd, rtol=1e-6, atol=1e-9 * scale), (k, jac[:, k], fd)
    finally:
        fmu.terminate()
        fmu.freeInstance()


def test_controller_output_jacobian_in_co_simulation(fmu_path, tmp_path):
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    path = fmu_path("TvblfController")
    md = read_model_description(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path, unzipdir=str(tmp_path / "c")),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="c")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu.instantiate()
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.doStep(0.0, 1e-3)
        u, x = vr["u"], vr["x_meas"]
        (du_dx,) = fmu.getDirectionalDerivative([u], [x], [1.0])
        x0 = fmu.getReal([x])[0]
        h = 1e-8
        fmu.setReal([x], [x0 + h])
        up = fmu.getReal([u])[0]
        fmu.setReal([x], [x0 - h])
        um = fmu.getReal([u])[0]
        fmu.setReal([x], [x0])
        fd = (up - um) / (2 * h)
        assert du_dx != 0 and abs(du_dx - fd) <= 1e-5 * abs(fd), (du_dx, fd)
    finally:
        fmu.terminate()
        fmu.freeInstance()
