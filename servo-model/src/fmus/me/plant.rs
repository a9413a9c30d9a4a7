//! The plant's Model Exchange: its right-hand side, event indicators and events, and the
//! `HydraulicServo` hooks.

use super::*;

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
            inp.w += crate::fmus::hydraulic_servo::builtin_flow_error(self.w_amp, self.t);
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
        crate::fmus::tangents::servo_directional(self, cs, (ds, du, 0.0), d_der)
    }
}
