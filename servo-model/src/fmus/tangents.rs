//! Exact derivatives of the four FMUs by forward-mode dual numbers ([`crate::dual`]): the
//! directional derivatives of `fmi2GetDirectionalDerivative` (the hooks
//! [`crate::model::ModelExchange::directional`] of [`super::me`]) and the output
//! derivatives of `fmi2GetRealOutputDerivatives` (the same pass along the trajectory). Each
//! is one pass through the models' own generic equations; nothing here restates them.

use super::loops::LoopFmu;
use super::me::{control, loop_derivatives, PLANT_STATES, WEIGHT_STATES};
use super::{HydraulicServo, TvblfController};
use crate::closed_loop::Sample;
use crate::controller::{
    ControlOutput, ControllerParams, Measurement, Reference, ReferenceMode, Weights, MAX_NODES,
};
use crate::dual::{Dual, Real};
use crate::model::{Model, ModelError, ModelExchange};
use crate::plant::{PlantInputs, PlantOutputs, PlantState};
use nalgebra::SVector;

// ----- directional derivatives (fmi2GetDirectionalDerivative) --------------------------------
//
// One forward-mode pass with dual numbers ([`crate::dual`]) through the same right-hand
// sides and outputs as above: the states carry the seeds `ds`, the inputs those of `du`
// (by variable-table row). The f64 evaluation of the same point runs first, so that an
// error (a stroke end, a non-finite value) is reported as by fmi2GetDerivatives and the
// controller beyond a barrier is frozen as there (u = 0, W' = 0: tangents 0).

/// The seed of the table row named `name` of model `M` (0 if it has none).
fn seed_of<M: Model>(du: &[f64], name: &str) -> f64 {
    M::variables()
        .iter()
        .position(|v| v.meta.name == name)
        .and_then(|r| du.get(r).copied())
        .unwrap_or(0.0)
}

fn dual_plant_state(x: &PlantState, ds: &[f64]) -> SVector<Dual, PLANT_STATES> {
    SVector::from_fn(|i, _| Dual::new(x[i], ds.get(i).copied().unwrap_or(0.0)))
}

/// The weights of the n active nodes with the seeds `ds` (`MAX_NODES` per network).
fn dual_weights(w: &Weights, ds: &[f64]) -> Box<[[Dual; MAX_NODES]; 3]> {
    let mut d = Box::new([[Dual::c(0.0); MAX_NODES]; 3]);
    for (i, di) in d.iter_mut().enumerate() {
        for (j, dij) in di.iter_mut().enumerate().take(w.active()) {
            let s = ds.get(i * MAX_NODES + j).copied().unwrap_or(0.0);
            *dij = Dual::new(w.w[i][j], s);
        }
    }
    d
}

fn tangents<const N: usize>(a: [Dual; N]) -> [f64; N] {
    a.map(|x| x.d)
}

fn plant_outputs_tangent(o: &PlantOutputs<Dual>) -> PlantOutputs {
    PlantOutputs {
        x: o.x.d,
        v: o.v.d,
        a: o.a.d,
        p1: o.p1.d,
        p2: o.p2.d,
        pl: o.pl.d,
        q1: o.q1.d,
        q2: o.q2.d,
    }
}

fn control_tangent(o: &ControlOutput<Dual>) -> ControlOutput {
    ControlOutput {
        u: o.u.d,
        z: tangents(o.z),
        alpha: tangents(o.alpha),
        ka: tangents(o.ka),
        kb: tangents(o.kb),
        g: o.g.d,
        f_hat: tangents(o.f_hat),
        barrier_usage: o.barrier_usage.d,
        numerator: o.numerator.d,
        u_unsat: o.u_unsat.d,
        alpha_dot: tangents(o.alpha_dot),
    }
}

/// The law [M13] and the weight rates [M14] of a controller at (r, c, m) with weights `w`
/// along the seeds (`ds`: the weight seeds, `MAX_NODES` per network), their tangents into
/// `d_der` (zeroed first); `None`: the controller is frozen beyond a barrier (u = 0, W' = 0:
/// tangents 0).
fn controller_tangent(
    p: &ControllerParams,
    r: &Reference<Dual>,
    c: &crate::controller::Constraints<Dual>,
    m: &Measurement<Dual>,
    w: Option<&Weights>,
    ds: &[f64],
    d_der: &mut [f64],
) -> ControlOutput<Dual> {
    d_der.iter_mut().for_each(|v| *v = 0.0);
    let Some(w) = w else {
        return ControlOutput::default();
    };
    let n = w.active();
    let wd = dual_weights(w, ds);
    let mut dw = Box::new([[Dual::c(0.0); MAX_NODES]; 3]);
    let [dw1, dw2, dw3] = &mut *dw;
    let out = p.law_and_rates(
        r,
        c,
        m,
        [&wd[0][..n], &wd[1][..n], &wd[2][..n]],
        [&mut dw1[..n], &mut dw2[..n], &mut dw3[..n]],
    );
    for (i, dwi) in dw.iter().enumerate() {
        for (j, v) in dwi.iter().enumerate().take(n) {
            d_der[i * MAX_NODES + j] = v.d;
        }
    }
    out
}

/// Whether the f64 controller is frozen at (t, m, w) (beyond a barrier), or the error the
/// evaluation reports.
fn frozen(
    p: &ControllerParams,
    t: f64,
    r: &Reference,
    m: &Measurement,
    w: &Weights,
) -> Result<bool, ModelError> {
    match control(p, t, r, m, w) {
        Ok(_) => Ok(false),
        Err(ModelError::BarrierViolated { .. }) => Ok(true),
        Err(e) => Err(e),
    }
}

impl HydraulicServo {
    /// The plant's inputs as dual numbers (the built-in flow error of model.md 4.2 added to
    /// Q_error, as in [`ModelExchange::me_derivatives`]); `dd_dot`: the tangent of d'.
    fn dual_inputs(&self, du: &[f64], dd_dot: f64) -> PlantInputs<Dual> {
        type M = HydraulicServo;
        let mut w = self.inputs.w;
        if self.w_amp != 0.0 {
            w += super::hydraulic_servo::builtin_flow_error(self.w_amp, self.t);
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
pub(super) fn servo_directional(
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

/// TvblfController: [M13] and [M14] along the seeds of the measurement (and external
/// reference) inputs and the weights.
pub(super) fn controller_directional(
    s: &TvblfController,
    ds: &[f64],
    du: &[f64],
    d_der: &mut [f64],
) -> Result<Box<TvblfController>, ModelError> {
    type M = TvblfController;
    let mut f = vec![0.0; WEIGHT_STATES];
    s.me_derivatives(&mut f)?;
    let r = s.me_reference();
    // the constraints at a constant (dual) time: tangent 0
    let c = s.ctrl.constraints(Dual::c(s.t));
    let is_frozen = frozen(&s.ctrl, s.t, &r, &s.meas, &s.weights)?;
    let m = Measurement {
        x1: Dual::new(s.meas.x1, seed_of::<M>(du, "x_meas")),
        x2: Dual::new(s.meas.x2, seed_of::<M>(du, "v_meas")),
        x3: Dual::new(s.meas.x3, seed_of::<M>(du, "a_meas")),
        pl: Dual::new(s.meas.pl, seed_of::<M>(du, "PL_meas")),
    };
    let external = s.ctrl.reference == ReferenceMode::External;
    let names = ["yd", "yd_d", "yd_dd", "yd_ddd"];
    let rd = Reference {
        yd: std::array::from_fn(|k| {
            let sd = if external {
                seed_of::<M>(du, names[k])
            } else {
                0.0
            };
            Dual::new(r.yd[k], sd)
        }),
    };
    let w = (!is_frozen).then_some(&s.weights);
    let out = controller_tangent(&s.ctrl, &rd, &c, &m, w, ds, d_der);
    let mut tangent = Box::new(s.clone());
    tangent.out = control_tangent(&out);
    Ok(tangent)
}

/// A loop: the plant [M1]-[M6] with u of [M13] following the states, the weights [M14],
/// and the sample of the outputs, along the seeds of the states and F_load.
pub(super) fn loop_directional<K: super::loops::LoopKind>(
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
        w: Dual::c(super::hydraulic_servo::builtin_flow_error(p.w_amp, t)),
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

// ----- output derivatives along the trajectory (fmi2GetRealOutputDerivatives) ------------------
//
// The time derivative of an output at the communication point is its directional derivative
// along the trajectory: the states move with their right-hand side, the inputs with the
// derivatives the master set (fmi2SetRealInputDerivatives, else held: 0), the time-only
// signals (built-in reference, constraints) with time itself. One dual pass.

/// HydraulicServo: the copy of the model whose outputs are d/dt of the outputs ([M1]-[M5]
/// along dx/dt, the inputs along their set derivatives).
pub(super) fn servo_output_rates(s: &HydraulicServo) -> Result<Box<HydraulicServo>, ModelError> {
    // the inputs as the next step applies them from here: values, and d' = F_load' (the
    // right-hand side of a Co-Simulation stage, super::hydraulic_servo::inputs_along)
    let mut at = s.clone();
    at.inputs = super::hydraulic_servo::inputs_along(&s.inputs, &s.input_rates, 0.0);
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

/// TvblfController: the copy of the model whose outputs are d/dt of u, z, alpha, k_a, k_b,
/// f_hat, ... ([M7]-[M14] along time, the measurement (and external reference) inputs'
/// set derivatives and the weights' rates [M14]).
pub(super) fn controller_output_rates(
    s: &TvblfController,
) -> Result<Box<TvblfController>, ModelError> {
    let r = s.me_reference();
    let c = s.ctrl.constraints(s.t);
    // the outputs exist where the law does (else the FMU outputs its fail-safe u = 0)
    s.ctrl.evaluate(s.t, &r, &c, &s.meas, &s.weights)?;
    // the weights' rates at this point (the law with f64: the values of weight_rhs)
    let n = s.weights.active();
    let mut wd = Box::new([[0.0_f64; MAX_NODES]; 3]);
    {
        let [w1, w2, w3] = &s.weights.w;
        let [d1, d2, d3] = &mut *wd;
        s.ctrl.law_and_rates(
            &r,
            &c,
            &s.meas,
            [
                &w1.as_slice()[..n],
                &w2.as_slice()[..n],
                &w3.as_slice()[..n],
            ],
            [&mut d1[..n], &mut d2[..n], &mut d3[..n]],
        );
    }
    let slope = |i: usize| s.input_rates.slope(i, 0.0);
    let m = Measurement {
        x1: Dual::new(s.meas.x1, slope(0)),
        x2: Dual::new(s.meas.x2, slope(1)),
        x3: Dual::new(s.meas.x3, slope(2)),
        pl: Dual::new(s.meas.pl, slope(3)),
    };
    let t = Dual::new(s.t, 1.0);
    let rd = match s.ctrl.reference {
        ReferenceMode::Builtin => s.ctrl.reference(t),
        ReferenceMode::External => Reference {
            yd: std::array::from_fn(|k| Dual::new(s.ext_ref.yd[k], slope(4 + k))),
        },
    };
    let cd = s.ctrl.constraints(t);
    let mut seeds = vec![0.0; WEIGHT_STATES];
    for (i, wi) in wd.iter().enumerate() {
        seeds[i * MAX_NODES..i * MAX_NODES + n].copy_from_slice(&wi[..n]);
    }
    let mut d_der = vec![0.0; WEIGHT_STATES];
    let out = controller_tangent(&s.ctrl, &rd, &cd, &m, Some(&s.weights), &seeds, &mut d_der);
    let mut tangent = Box::new(s.clone());
    tangent.out = control_tangent(&out);
    Ok(tangent)
}
