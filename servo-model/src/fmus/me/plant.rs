//! The plant's Model Exchange: its right-hand side, event indicators and events, and the
//! `HydraulicServo` hooks.

use super::tangents::*;
use super::*;
use crate::dual::{Dual, Real};
use crate::model::{Model, OutputRates};
use crate::plant::PlantOutputs;
use nalgebra::SVector;

pub(crate) fn plant_indicators(
    p: &PlantParams,
    k: &PlantCoeffs,
    x: &PlantState,
    u: f64,
    z: &mut [f64],
) {
    z.iter_mut().for_each(|v| *v = 1.0);
    let u_sat = crate::plant::valve::saturate(u, p.u_max);
    z[0] = if p.tau_v > 0.0 { x[4] } else { u_sat };
    let _ = k;
    match p.variant {
        PlantVariant::TwoChamber => {
            let (p1, p2) = (x[2], x[3]);
            z[1] = (p.ps - p1) / p.ps;
            z[2] = (p2 - p.pr) / p.ps;
            z[3] = (p1 - p.pr) / p.ps;
            z[4] = (p.ps - p2) / p.ps;
            z[5] = (p.v01 + p.area * x[0]) / p.v01; // [M5] V1 = V01 + A x
            z[6] = (p.v02 - p.area * x[0]) / p.v02; // [M5] V2 = V02 - A x
        }
        PlantVariant::Lumped => {
            let dp = p.ps - p.pr;
            z[1] = (dp - x[2]) / p.ps; // [M3] drop for u >= 0
            z[2] = (dp + x[2]) / p.ps; // [M3] drop for u < 0
        }
        PlantVariant::StateSpace => {}
    }
    if p.u_max.is_finite() {
        z[7] = (p.u_max - u) / p.u_max;
        z[8] = (p.u_max + u) / p.u_max;
    }
}

/// Chamber volumes gone: the reason to stop at an event (the error Co-Simulation reports).
pub(crate) fn plant_event(p: &PlantParams, t: f64, x: &PlantState) -> Result<(), ModelError> {
    if p.variant == PlantVariant::TwoChamber {
        let v1 = p.v01 + p.area * x[0];
        let v2 = p.v02 - p.area * x[0];
        if v1 <= 0.0 {
            return Err(ModelError::StrokeLimit {
                t,
                chamber: 1,
                volume: v1,
            });
        }
        if v2 <= 0.0 {
            return Err(ModelError::StrokeLimit {
                t,
                chamber: 2,
                volume: v2,
            });
        }
    }
    Ok(())
}

pub(crate) fn plant_rhs(
    k: &PlantCoeffs,
    t: f64,
    x: &PlantState,
    inp: &PlantInputs,
    dx: &mut [f64],
) -> Result<(), ModelError> {
    let mut d = PlantState::zeros();
    k.rhs(t, x, inp, &mut d)?;
    dx[..PLANT_STATES].copy_from_slice(d.as_slice());
    Ok(())
}

// ----- HydraulicServo -----------------------------------------------------------------------

pub(crate) static SERVO_ROWS: OnceLock<Vec<MeVariable>> = OnceLock::new();

impl ModelExchange for HydraulicServo {
    const STATES: usize = PLANT_STATES;
    const EVENT_INDICATORS: usize = PLANT_INDICATORS.len();

    fn me_variables() -> &'static [MeVariable] {
        SERVO_ROWS.get_or_init(|| rows(plant_specs(PlantUnits::Si)))
    }
    fn me_derivative_dependencies(k: usize) -> Option<Vec<Known>> {
        plant_alone_dependencies(k)
    }
    fn me_event_indicator_description(k: usize) -> &'static str {
        PLANT_INDICATORS.get(k).copied().unwrap_or("")
    }
    fn me_output_dependencies(name: &str) -> (Option<Vec<usize>>, &'static [&'static str]) {
        // [M1], [M2]-[M5]: x, v are states; a follows the load force; the flows follow the
        // opening (u without spool lag) and the pressures
        match name {
            "x" => (Some(vec![0]), &[]),
            "v" => (Some(vec![1]), &[]),
            "a" => (Some(vec![1, 2, 3]), &["F_load"]),
            "P1" | "P2" | "PL" => (Some(vec![2, 3]), &[]),
            "Q1" | "Q2" => (Some(vec![2, 3, 4]), &["u"]),
            _ => (None, &[]),
        }
    }
    fn me_get_states(&self, x: &mut [f64]) {
        x.copy_from_slice(self.state.as_slice());
    }
    fn me_set_states(&mut self, x: &[f64]) {
        self.state.as_mut_slice().copy_from_slice(x);
    }
    fn me_set_time(&mut self, t: f64) {
        self.t = t;
    }
    fn me_derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
        // the Q_error input plus the built-in flow error w(t) of model.md 4.2, as the CS
        // stages apply it
        let mut inp = self.inputs;
        if self.w_amp != 0.0 {
            inp.w += crate::presets::builtin_flow_error(self.w_amp, self.t);
        }
        plant_rhs(&self.plant.coeffs(), self.t, &self.state, &inp, dx)
    }
    fn me_event_indicators(&self, z: &mut [f64]) -> Result<(), ModelError> {
        plant_indicators(
            &self.plant,
            &self.plant.coeffs(),
            &self.state,
            self.inputs.u,
            z,
        );
        Ok(())
    }
    fn me_update_outputs(&mut self) -> StepResult {
        self.out = self.plant.outputs(&self.state, &self.inputs);
        Ok(None)
    }
    fn me_event_update(&mut self) -> Result<bool, ModelError> {
        plant_event(&self.plant, self.t, &self.state)?;
        Ok(false)
    }
    const DIRECTIONAL_DERIVATIVES: bool = true;
    fn directional(
        &self,
        cs: bool,
        ds: &[f64],
        du: &[f64],
        d_der: &mut [f64],
    ) -> Result<Box<Self>, ModelError> {
        servo_directional(self, cs, (ds, du, 0.0), d_der)
    }
}

// ----- exact derivatives by dual numbers ------------------------------------------------

impl HydraulicServo {
    /// The plant's inputs as dual numbers (the built-in flow error of model.md 4.2 added to
    /// Q_error, as in [`ModelExchange::me_derivatives`]); `dd_dot`: the tangent of d'.
    fn dual_inputs(&self, du: &[f64], dd_dot: f64) -> PlantInputs<Dual> {
        type M = HydraulicServo;
        let mut w = self.inputs.w;
        if self.w_amp != 0.0 {
            w += crate::presets::builtin_flow_error(self.w_amp, self.t);
        }
        PlantInputs {
            u: Dual::new(self.inputs.u, seed_of::<M>(du, "u")),
            d: Dual::new(self.inputs.d, seed_of::<M>(du, "F_load")),
            d_dot: Dual::new(self.inputs.d_dot, dd_dot),
            w: Dual::new(w, seed_of::<M>(du, "Q_error")),
        }
    }
}

/// HydraulicServo: [M1]-[M5] and the outputs along the seeds.
fn servo_directional(
    s: &HydraulicServo,
    cs: bool,
    (ds, du, dd_dot): (&[f64], &[f64], f64),
    d_der: &mut [f64],
) -> Result<Box<HydraulicServo>, ModelError> {
    let mut f = [0.0; PLANT_STATES];
    s.me_derivatives(&mut f)?;
    let k = s.plant.coeffs();
    let x = dual_plant_state(&s.state, ds);
    let inp = s.dual_inputs(du, dd_dot);
    let mut dx = SVector::<Dual, PLANT_STATES>::from_element(Dual::c(0.0));
    k.rhs(s.t, &x, &inp, &mut dx)?;
    for (o, v) in d_der.iter_mut().zip(dx.iter()) {
        *o = v.d;
    }
    let mut tangent = Box::new(s.clone());
    // Co-Simulation: no output feeds through from an input (they follow the states, which
    // are not knowns there)
    tangent.out = if cs {
        PlantOutputs::default()
    } else {
        plant_outputs_tangent(&k.outputs(&x, &inp))
    };
    Ok(tangent)
}

/// The output derivatives along the trajectory (fmi2GetRealOutputDerivatives): the
/// directional derivative along dx/dt and the inputs' set derivatives.
impl OutputRates for HydraulicServo {
    fn output_rates(&self) -> Result<Box<Self>, ModelError> {
        servo_output_rates(self)
    }
}

/// HydraulicServo: the copy of the model whose outputs are d/dt of the outputs ([M1]-[M5]
/// along dx/dt, the inputs along their set derivatives).
fn servo_output_rates(s: &HydraulicServo) -> Result<Box<HydraulicServo>, ModelError> {
    // the inputs as the next step applies them from here: values, and d' = F_load' (the
    // right-hand side of a Co-Simulation stage, crate::fmus::hydraulic_servo::inputs_along)
    let mut at = s.clone();
    at.inputs = crate::fmus::hydraulic_servo::inputs_along(&s.inputs, &s.input_rates, 0.0);
    let mut f = [0.0; PLANT_STATES];
    at.me_derivatives(&mut f)?;
    let mut du = vec![0.0; HydraulicServo::variables().len()];
    // table rows 0..3 are the inputs u, F_load, Q_error, in the order of `input_rates`
    for (i, d) in du.iter_mut().enumerate().take(3) {
        *d = s.input_rates.slope(i, 0.0);
    }
    // d'' (the slope of the polynomial d' is linear in time)
    let dd_dot = s.input_rates.slope(1, 1.0) - s.input_rates.slope(1, 0.0);
    let mut d_der = [0.0; PLANT_STATES];
    servo_directional(&at, false, (&f, &du, dd_dot), &mut d_der)
}
