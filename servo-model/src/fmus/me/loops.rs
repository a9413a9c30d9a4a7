//! The loops' Model Exchange (`ServoLoop`, `PaperExample`): the plant's states, then the
//! weights, under one right-hand side.

use super::controller::*;
use super::plant::*;
use super::tangents::*;
use super::*;
use crate::closed_loop::Sample;
use crate::dual::{Dual, Real};
use nalgebra::SVector;

// ----- the loops ----------------------------------------------------------------------------

/// The loop's derivative dependencies: plant states s0..s4 (`pl` the pressure states the
/// measurement uses), then the weights.
pub(crate) fn loop_dependencies(
    k: usize,
    two_chamber: bool,
    with_input: bool,
) -> Option<Vec<Known>> {
    let meas: Vec<usize> = if two_chamber {
        vec![0, 1, 2, 3]
    } else {
        vec![0, 1, 2]
    };
    match k {
        0 => Some(states(&[1])),
        1 if two_chamber => {
            let mut d = states(&[1, 2, 3]);
            if with_input {
                d.push(Known::Input("F_load"));
            }
            Some(d)
        }
        1 => Some(states(&[2])),
        2..=4 => None,
        k => weight_dependencies(k - PLANT_STATES, PLANT_STATES, &states(&meas)),
    }
}

macro_rules! loop_model_exchange {
    ($kind:ty, $rows:ident, $units:expr, $two_chamber:expr, $with_input:expr) => {
        static $rows: OnceLock<Vec<MeVariable>> = OnceLock::new();

        impl ModelExchange for LoopFmu<$kind> {
            const STATES: usize = PLANT_STATES + WEIGHT_STATES;
            const EVENT_INDICATORS: usize = PLANT_INDICATORS.len() + CONTROLLER_INDICATORS.len();

            fn me_variables() -> &'static [MeVariable] {
                $rows.get_or_init(|| {
                    let mut s = plant_specs($units);
                    s.extend(weight_specs());
                    rows(s)
                })
            }
            fn arrays() -> &'static ArrayLayout {
                static LAYOUT: OnceLock<ArrayLayout> = OnceLock::new();
                LAYOUT.get_or_init(|| {
                    ArrayLayout::resolve::<Self>(
                        Self::me_variables(),
                        &NET_GRIDS,
                        &controller_arrays(),
                    )
                })
            }
            fn me_derivative_dependencies(k: usize) -> Option<Vec<Known>> {
                if !$two_chamber && (k == 3 || k == 4) {
                    // the unused slot of [M6], and the spool (no spool lag in this FMU)
                    return Some(Vec::new());
                }
                loop_dependencies(k, $two_chamber, $with_input)
            }
            fn me_grid(&self) -> Option<[u32; 3]> {
                self.me_grid
            }
            fn keep_me_grid(&mut self, grid: Option<[u32; 3]>) {
                self.me_grid = grid;
            }
            fn set_me_grid(&mut self, grid: [u32; 3]) {
                let mut p = self.preset;
                apply_grid(&mut p.controller, grid);
                *self = LoopFmu::with_preset(p);
                self.me_grid = Some(grid);
            }
            fn me_nodes_needed(&self) -> usize {
                self.preset.controller.net.nodes()
            }
            fn me_event_indicator_description(k: usize) -> &'static str {
                PLANT_INDICATORS
                    .iter()
                    .chain(CONTROLLER_INDICATORS.iter())
                    .nth(k)
                    .copied()
                    .unwrap_or("")
            }
            fn me_get_states(&self, x: &mut [f64]) {
                loop_get_states(self, x)
            }
            fn me_set_states(&mut self, x: &[f64]) {
                loop_set_states(self, x)
            }
            fn me_set_time(&mut self, t: f64) {
                self.cl.t = t;
            }
            fn me_derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
                loop_derivatives(self, dx)
            }
            fn me_event_indicators(&self, z: &mut [f64]) -> Result<(), ModelError> {
                loop_indicators(self, z);
                Ok(())
            }
            fn me_update_outputs(&mut self) -> StepResult {
                loop_update_outputs(self)
            }
            fn me_event_update(&mut self) -> Result<bool, ModelError> {
                loop_event(self)
            }
            const DIRECTIONAL_DERIVATIVES: bool = true;
            fn directional(
                &self,
                cs: bool,
                ds: &[f64],
                du: &[f64],
                d_der: &mut [f64],
            ) -> Result<Box<Self>, ModelError> {
                loop_directional(self, cs, ds, du, d_der)
            }
        }
    };
}

loop_model_exchange!(ServoLoopKind, SERVO_LOOP_ROWS, PlantUnits::Si, true, true);
loop_model_exchange!(PaperKind, PAPER_ROWS, PlantUnits::PaperMm, false, false);

pub(crate) fn loop_get_states<K: crate::fmus::loops::LoopKind>(l: &LoopFmu<K>, x: &mut [f64]) {
    x[..PLANT_STATES].copy_from_slice(l.cl.state.x.as_slice());
    get_weights(&l.cl.state.w, &mut x[PLANT_STATES..]);
}

pub(crate) fn loop_set_states<K: crate::fmus::loops::LoopKind>(l: &mut LoopFmu<K>, x: &[f64]) {
    l.cl.state
        .x
        .as_mut_slice()
        .copy_from_slice(&x[..PLANT_STATES]);
    set_weights(&mut l.cl.state.w, &x[PLANT_STATES..]);
}

/// The loop's plant inputs at time t with command u: the load d plus the F_load input and
/// the flow error w(t) = w_amp (sin t + 2) (model.md 4).
pub(crate) fn loop_inputs<K: crate::fmus::loops::LoopKind>(
    l: &LoopFmu<K>,
    t: f64,
    u: f64,
) -> PlantInputs {
    let p = &l.cl.preset;
    PlantInputs {
        u,
        d: l.preset.d + l.f_load,
        d_dot: 0.0,
        w: crate::presets::builtin_flow_error(p.w_amp, t),
    }
}

pub(crate) fn loop_derivatives<K: crate::fmus::loops::LoopKind>(
    l: &LoopFmu<K>,
    dx: &mut [f64],
) -> Result<(), ModelError> {
    let cl = &l.cl;
    let p = &cl.preset;
    let t = cl.t;
    let k = p.plant.coeffs();
    let m = k.measure(&cl.state.x);
    let r = p.controller.reference(t);
    // the weights first: they also give u of [M13] at (t, states)
    let u = weight_derivatives(
        &p.controller,
        t,
        &r,
        &m,
        &cl.state.w,
        &mut dx[PLANT_STATES..],
    )?;
    let inp = loop_inputs(l, t, u);
    plant_rhs(&k, t, &cl.state.x, &inp, dx)
}

pub(crate) fn loop_indicators<K: crate::fmus::loops::LoopKind>(l: &LoopFmu<K>, z: &mut [f64]) {
    let cl = &l.cl;
    let p = &cl.preset;
    let t = cl.t;
    let k = p.plant.coeffs();
    let m = k.measure(&cl.state.x);
    let r = p.controller.reference(t);
    // the command before saturation: the saturation indicators cross zero at the bound
    // and do not stay at it (the clamped u would)
    let u = control(&p.controller, t, &r, &m, &cl.state.w).map_or(0.0, |o| o.u_unsat);
    let (zp, zc) = z.split_at_mut(PLANT_INDICATORS.len());
    plant_indicators(&p.plant, &k, &cl.state.x, u, zp);
    controller_indicators(&p.controller, t, &r, &m, &cl.state.w, zc);
}

pub(crate) fn loop_update_outputs<K: crate::fmus::loops::LoopKind>(
    l: &mut LoopFmu<K>,
) -> StepResult {
    l.cl.preset.d = l.preset.d + l.f_load;
    let t = l.cl.t;
    let p = &l.cl.preset;
    let m = p.plant.measure(&l.cl.state.x);
    let r = p.controller.reference(t);
    let c = p.controller.constraints(t);
    match p.controller.evaluate(t, &r, &c, &m, &l.cl.state.w) {
        Ok(o) => l.cl.out = o,
        Err(_) => {
            l.cl.out.u = 0.0;
            l.cl.out.ka = [c.ka[0][0], c.ka[1][0], c.ka[2][0]];
            l.cl.out.kb = [c.kb[0][0], c.kb[1][0], c.kb[2][0]];
        }
    }
    l.cl.reference = r;
    l.sample = l.cl.sample();
    Ok(None)
}

pub(crate) fn loop_event<K: crate::fmus::loops::LoopKind>(
    l: &mut LoopFmu<K>,
) -> Result<bool, ModelError> {
    let t = l.cl.t;
    plant_event(&l.cl.preset.plant, t, &l.cl.state.x)?;
    let p = l.cl.preset.controller;
    let m = l.cl.preset.plant.measure(&l.cl.state.x);
    let r = p.reference(t);
    controller_event(&p, t, &r, &m, &mut l.cl.state.w, MePlant::Inside)
}

// ----- exact derivatives by dual numbers ------------------------------------------------

/// A loop: the plant [M1]-[M6] with u of [M13] following the states, the weights [M14],
/// and the sample of the outputs, along the seeds of the states and F_load.
fn loop_directional<K: crate::fmus::loops::LoopKind>(
    l: &LoopFmu<K>,
    cs: bool,
    ds: &[f64],
    du: &[f64],
    d_der: &mut [f64],
) -> Result<Box<LoopFmu<K>>, ModelError> {
    let mut f = vec![0.0; PLANT_STATES + WEIGHT_STATES];
    loop_derivatives(l, &mut f)?;
    let cl = &l.cl;
    let p = &cl.preset;
    let t = cl.t;
    let k = p.plant.coeffs();
    let r = p.controller.reference(t);
    // the reference and the constraints at a constant (dual) time: tangent 0
    let c = p.controller.constraints(Dual::c(t));
    let is_frozen = frozen(&p.controller, t, &r, &k.measure(&cl.state.x), &cl.state.w)?;
    let x = dual_plant_state(&cl.state.x, ds);
    let m = k.measure(&x);
    let rd = Reference {
        yd: r.yd.map(Dual::c),
    };
    let (dp, dw) = d_der.split_at_mut(PLANT_STATES);
    let ds_w = ds.get(PLANT_STATES..).unwrap_or(&[]);
    let w = (!is_frozen).then_some(&cl.state.w);
    let out = controller_tangent(&p.controller, &rd, &c, &m, w, ds_w, dw);
    let f_load = seed_of::<LoopFmu<K>>(du, "F_load");
    let d = Dual::new(l.preset.d + l.f_load, f_load);
    let inp = PlantInputs {
        u: out.u,
        d,
        d_dot: Dual::c(0.0),
        w: Dual::c(crate::presets::builtin_flow_error(p.w_amp, t)),
    };
    let mut dx = SVector::<Dual, PLANT_STATES>::from_element(Dual::c(0.0));
    k.rhs(t, &x, &inp, &mut dx)?;
    for (o, v) in dp.iter_mut().zip(dx.iter()) {
        *o = v.d;
    }
    let mut tangent = Box::new(l.clone());
    if cs {
        // Co-Simulation: the outputs follow the states, which are not knowns there
        tangent.sample = Sample::default();
        tangent.cl.out = ControlOutput::default();
        return Ok(tangent);
    }
    let n = cl.state.w.active();
    let wd = dual_weights(&cl.state.w, ds_w);
    // W_i of the sample: the weight, or the norm (d||w|| = w.dw/||w||)
    let norms: [Dual; 3] = std::array::from_fn(|i| {
        if n == 1 {
            wd[i][0]
        } else {
            let v = cl.state.w.w[i].rows(0, n).norm();
            let dot: f64 = wd[i][..n].iter().map(|w| w.v * w.d).sum();
            Dual::new(v, if v > 0.0 { dot / v } else { 0.0 })
        }
    });
    let sample = Sample::of(&k, t, r.yd[0], &x, norms, &out, d);
    let tc = control_tangent(&out);
    tangent.sample = Sample {
        t: 0.0,
        yd: sample.yd.d,
        x: tangents(sample.x),
        z: tangents(sample.z),
        ka: tangents(sample.ka),
        kb: tangents(sample.kb),
        u: sample.u.d,
        w: tangents(sample.w),
        plant: plant_outputs_tangent(&sample.plant),
    };
    tangent.cl.out = tc;
    Ok(tangent)
}
