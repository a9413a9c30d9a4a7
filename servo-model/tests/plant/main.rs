//! Integration tests of the plant (model.md section 1): equilibrium, valve signs, agreement
//! of the three variants, the mm scaling of [M6], parameter validation, warnings, stroke
//! limit, saturation and spool lag.

mod limits;
mod validation;
mod valve;
mod variants;

use servo_model::model::{ModelError, ModelWarning};
use servo_model::ode::{OdeSystem, Rk4};
use servo_model::plant::{
    PlantCoeffs, PlantInputs, PlantParams, PlantState, PlantVariant, WarningLatch,
};
use servo_model::presets;
use std::f64::consts::PI;

/// The plant driven by inputs that are a function of time (evaluated at every RK4 stage).
struct Driven<F: Fn(f64) -> PlantInputs> {
    c: PlantCoeffs,
    input: F,
}

impl<F: Fn(f64) -> PlantInputs> OdeSystem<PlantState> for Driven<F> {
    fn rhs(&mut self, t: f64, x: &PlantState, dx: &mut PlantState) -> Result<(), ModelError> {
        let inp = (self.input)(t);
        self.c.rhs(t, x, &inp, dx)
    }
}

/// Integrates `n` RK4 steps of size `h` from `x0`; returns the states at t = 0, h, ..., n h.
fn simulate<F: Fn(f64) -> PlantInputs>(
    p: &PlantParams,
    x0: PlantState,
    input: F,
    h: f64,
    n: usize,
) -> Result<Vec<PlantState>, ModelError> {
    let mut sys = Driven {
        c: p.coeffs(),
        input,
    };
    let mut x = x0;
    let mut rk = Rk4::new(&x);
    let mut out = Vec::with_capacity(n + 1);
    out.push(x);
    for k in 0..n {
        rk.step(&mut sys, k as f64 * h, &mut x, h)?;
        out.push(x);
    }
    Ok(out)
}

fn physical() -> PlantParams {
    presets::physical().plant
}

fn paper() -> PlantParams {
    presets::paper().plant
}

fn with_variant(mut p: PlantParams, v: PlantVariant) -> PlantParams {
    p.variant = v;
    p
}

fn inputs(u: f64) -> PlantInputs {
    PlantInputs {
        u,
        ..PlantInputs::default()
    }
}

fn max_abs(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, |m, x| m.max(x.abs()))
}
