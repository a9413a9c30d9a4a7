"""CasADi as a Model Exchange client (casadi, pinned in requirements.txt).

CasADi's DaeBuilder loads an FMU's modelDescription.xml and wraps the binary as a CasADi
function: it sets the states and inputs with fmi2SetReal/fmi3SetFloat64 (in Continuous-Time
Mode), reads the state derivatives, and takes Jacobians from the FMU's directional
derivatives. The tests

- load every FMI 2.0 archive and the FMI 3.0 HydraulicServo, build f(x, u) -> ode and
  f(t, x, u) -> ode with DaeBuilder.create, evaluate them at a point of an fmpy CVode
  trajectory, and compare CasADi's Jacobians with respect to x and u with central
  differences of the same function;
- solve one small problem with CasADi: the steady state (v, P1, P2) of the two-chamber plant
  at a given valve command and load (Newton with the FMU's Jacobian), checked against the
  equations of docs/model.md ([M1], [M2], [M5]);
- the FMI 3.0 archives with structural parameters (the network grid of TvblfController,
  ServoLoop, PaperExample) are outside what CasADi reads (its causality enum has no
  structuralParameter): the test states that limit, so that a CasADi that lifts it is noticed.
"""
import casadi as ca
import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from servo_tools.models import MODELS

# (model, FMI version) that CasADi loads
LOADED = [(m, 2) for m in MODELS] + [("HydraulicServo", 3)]


def _path(fmu_path, fmu3_path, model, fmi):
    return fmu_path(model) if fmi == 2 else fmu3_path(model)


def _valve_input(stop):
    t = np.linspace(0.0, stop, 11)
    return np.array([(ti, 0.02) for ti in t], dtype=[("time", np.float64), ("u", np.float64)])


def _trajectory_point(path, dae, model):
    """(t, x, u) halfway along fmpy's CVode run (the controller alone: a quarter of its run,
    which ends at its barrier with held zero measurements)."""
    xs, us = dae.x(), dae.u()
    stop = 1.0
    r = simulate_fmu(
        path,
        fmi_type="ModelExchange",
        solver="CVode",
        stop_time=stop,
        output_interval=0.01,
        output=xs + us,
        input=_valve_input(stop) if model == "HydraulicServo" else None,
    )
    k = len(r) // (4 if model == "TvblfController" else 2)
    return (
        float(r["time"][k]),
        np.array([r[n][k] for n in xs], dtype=float),
        np.array([r[n][k] for n in us], dtype=float),
    )


def _central_difference(fun, z0, j):
    h = 1e-6 * max(abs(z0[j]), 1e-3)
    zp, zm = z0.copy(), z0.copy()
    zp[j] += h
    zm[j] -= h
    return (np.array(fun(zp)).ravel() - np.array(fun(zm)).ravel()) / (2 * h)


def _assert_columns_match(who, J, fun, z0):
    J = np.atleast_2d(np.array(J))
    for j in range(len(z0)):
        cd = _central_difference(fun, z0, j)
        col = J[:, j]
        scale = max(np.max(np.abs(cd)), np.max(np.abs(col)), 1e-300)
        err = np.max(np.abs(cd - col))
        assert err <= 1e-5 * scale, f"{who}, column {j}: |J - CD| = {err:e}, scale {scale:e}"


@pytest.mark.parametrize("model,fmi", LOADED)
def test_casadi_builds_f_and_its_jacobians_match_central_differences(fmu_path, fmu3_path, model, fmi):
    path = _path(fmu_path, fmu3_path, model, fmi)
    dae = ca.DaeBuilder("m", path)
    md = read_model_description(path)
    assert len(dae.x()) == md.numberOfContinuousStates
    assert len(dae.x()) <= 10, "the default archives hold only the states they integrate"
    f_xu = dae.create("f", ["x", "u"], ["ode"])
    f = dae.create("ft", ["t", "x", "u"], ["ode"])
    t0, x0, u0 = _trajectory_point(path, dae, model)
    ode = np.array(f(t0, x0, u0)).ravel()
    assert ode.shape == (len(x0),) and np.all(np.isfinite(ode))
    # f(x, u) is f at the start time
    np.testing.assert_allclose(
        np.array(f_xu(x0, u0)).ravel(), np.array(f(0.0, x0, u0)).ravel(), rtol=1e-12, atol=0
    )
    if model != "TvblfController":
        # the state derivative of the position is the velocity (x' = v, [M1]; [M6] x1' = x2)
        assert ode[0] == pytest.approx(x0[1], rel=1e-12)
    J = f.factory("J", ["t", "x", "u"], ["jac:ode:x", "jac:ode:u"])
    Jx, Ju = J(t0, x0, u0)
    who = f"{model} (FMI {fmi}.0) at t = {t0}"
    _assert_columns_match(who + ", d ode/dx", Jx, lambda z: f(t0, z, u0), x0)
    if len(u0):
        _assert_columns_match(who + ", d ode/du", Ju, lambda z: f(t0, x0, z), u0)


@pytest.mark.parametrize("model", [m for m in MODELS if m != "HydraulicServo"])
def test_casadi_reads_no_structural_parameters(fmu3_path, model):
    """CasADi's limit, not the archive's: FMI 3.0 structuralParameter (the network grid)."""
    with pytest.raises(RuntimeError, match="No such enum: 'structuralParameter'"):
        ca.DaeBuilder("m", fmu3_path(model))


def test_casadi_finds_the_plants_steady_state_at_a_valve_command(fmu_path):
    """Newton (CasADi's rootfinder, with the FMU's Jacobian) on v' = P1' = P2' = 0 of the
    two-chamber plant at u = 0.02 and F_load = 500 N (x = 0, no spool lag). At the answer
    [M1] balances the forces, A (P1 - P2) = b v + d, and [M2], [M5] the flows: the valve's
    Q1 = Kf u sqrt(Ps - P1) and Q2 = Kf u sqrt(P2 - Pr) both equal A v + Cm PL + w/2, with
    w = w_amp (sin 0 + 2) the built-in flow error at t = 0 (model.md 4.2)."""
    path = fmu_path("HydraulicServo")
    md = read_model_description(path)
    par = {v.name: float(v.start) for v in md.modelVariables
           if v.causality == "parameter" and v.type == "Real"}
    assert par["valve.tau"] == 0.0
    dae = ca.DaeBuilder("m", path)
    assert dae.x() == ["state.x", "state.v", "state.P1", "state.P2", "state.x_s"]
    assert dae.u() == ["u", "F_load", "Q_error"]
    f = dae.create("f", ["t", "x", "u"], ["ode"])
    u0, load = 0.02, 500.0
    z = ca.MX.sym("z", 3)
    ode = f(0.0, ca.vertcat(0.0, z[0], z[1], z[2], 0.0), ca.DM([u0, load, 0.0]))
    G = ca.Function("G", [z], [ode[1:4]])
    rf = ca.rootfinder("rf", "newton", G, {"abstol": 1e-3, "max_iter": 100})
    Ps, Pr = par["supply.Ps"], par["supply.Pr"]
    v, P1, P2 = np.array(rf(ca.DM([1e-3, 0.6 * Ps, 0.4 * Ps]))).ravel()
    A, b, Cm, Kf = par["cylinder.A"], par["load.b"], par["cylinder.Cm"], par["valve.Kf"]
    w = par["disturbance.w_amp"] * 2.0
    PL = P1 - P2
    assert Pr < P2 < P1 < Ps
    assert A * PL == pytest.approx(b * v + load, rel=1e-9)  # [M1] with x'' = 0
    q = A * v + Cm * PL + w / 2  # [M5] with P1' = P2' = 0
    assert Kf * u0 * np.sqrt(Ps - P1) == pytest.approx(q, rel=1e-9)  # [M2], u >= 0
    assert Kf * u0 * np.sqrt(P2 - Pr) == pytest.approx(q, rel=1e-9)
