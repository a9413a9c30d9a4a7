//! Controller tests (model.md 2-3): exact derivatives against finite differences, the
//! control law [M13] against an independent transcription and the Lyapunov function,
//! feasibility and barrier errors, networks (3.2), adaptive laws [M14], parameter checks.

mod derivatives;
mod law;
mod networks;
mod validation;

use servo_model::controller::{
    BasisKind, Constraints, ControllerParams, GMode, Measurement, Reference, ReferenceMode,
    Weights, MAX_NODES,
};
use servo_model::model::ModelError;
use servo_model::ode::{OdeSystem, Rk4};
use servo_model::presets;

use nalgebra::SVector;

fn paper() -> ControllerParams {
    presets::paper().controller
}

fn physical() -> ControllerParams {
    presets::physical().controller
}

/// Sample times: dense near t = 0, where the (1 - e^{-t}) factor of [M7] matters, then coarser.
fn times(t_end: f64) -> Vec<f64> {
    let mut ts: Vec<f64> = (0..=300).map(|k| k as f64 * 0.01).collect();
    let mut t = 3.0;
    while t <= t_end {
        ts.push(t);
        t += 0.0713;
    }
    ts
}

/// Central finite difference check of `exact` = d/dt `value` over `ts`:
/// max |(v(t+h) - v(t-h))/(2h) - exact(t)| <= rel_tol * max_t |exact(t)|.
/// Returns (max error, scale) for the caller's message.
fn fd_check<F: FnMut(f64) -> (f64, f64)>(
    what: &str,
    ts: &[f64],
    h: f64,
    rel_tol: f64,
    mut f: F,
) -> (f64, f64) {
    let mut max_err = 0.0_f64;
    let mut scale = 0.0_f64;
    let mut worst_t = 0.0;
    for &t in ts {
        let (vp, _) = f(t + h);
        let (vm, _) = f(t - h);
        let (_, exact) = f(t);
        let fd = (vp - vm) / (2.0 * h);
        let err = (fd - exact).abs();
        if err > max_err {
            max_err = err;
            worst_t = t;
        }
        scale = scale.max(exact.abs());
    }
    assert!(scale > 0.0, "{what}: derivative identically zero");
    assert!(
        max_err <= rel_tol * scale,
        "{what}: finite-difference mismatch {max_err:e} at t = {worst_t} (scale {scale:e}, tol {:e})",
        rel_tol * scale
    );
    (max_err, scale)
}

// Step sizes and tolerances. A central difference with step h has truncation error
// |f'''| h^2/6 and round-off ~ 1e-16 |f|/h. The signals here have time scales >= 1/25 s
// (w_k = 5 rad/s in [M8], its square in the k_a derivatives, wd = 1.26 rad/s and its
// harmonics in [M7]), so with h = 1e-4 the relative truncation error is <~ (25 h)^2/6 ~ 1e-6
// at worst and usually far less; rel_tol = 2e-5 leaves a safety factor >= 20. A wrong sign or
// a missing term in any derivative changes it by >= 1e-3 of its scale somewhere on the
// sampled trajectories (terms of [M7] involving b = 1 - e^{-t} are O(1) for t < 3, which is
// why `times` samples that interval densely), i.e. >= 50 times the tolerance.
// (Checked by mutation: flipping the sign of single terms of alpha1', alpha2', rho12' or
// yd''' makes these tests fail.)
const H: f64 = 1e-4;
const REL_TOL: f64 = 2e-5;
