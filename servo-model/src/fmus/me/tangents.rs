//! Forward-mode dual numbers ([`crate::dual`]) for the exact derivatives of the four FMUs:
//! seeds in, tangents out. The passes themselves sit with each model's Model Exchange
//! (`plant.rs`, `controller.rs`, `loops.rs`): the directional derivatives of
//! `fmi2GetDirectionalDerivative` ([`crate::model::ModelExchange::directional`]) and the
//! output derivatives of `fmi2GetRealOutputDerivatives` ([`crate::model::OutputRates`], the
//! same pass along the trajectory). Each is one pass through the models' own generic
//! equations; nothing restates them.

use super::PLANT_STATES;
use crate::controller::{
    ControlOutput, ControllerParams, Measurement, Reference, Weights, MAX_NODES,
};
use crate::dual::{Dual, Real};
use crate::model::Model;
use crate::plant::{PlantOutputs, PlantState};
use nalgebra::SVector;

// ----- directional derivatives (fmi2GetDirectionalDerivative) --------------------------------
//
// One forward-mode pass with dual numbers ([`crate::dual`]) through the same right-hand
// sides and outputs as above: the states carry the seeds `ds`, the inputs those of `du`
// (by variable-table row). The f64 evaluation of the same point runs first, so that an
// error (a stroke end, a non-finite value) is reported as by fmi2GetDerivatives and the
// controller beyond a barrier is frozen as there (u = 0, W' = 0: tangents 0).

/// The seed of the table row named `name` of model `M` (0 if it has none).
pub(super) fn seed_of<M: Model>(du: &[f64], name: &str) -> f64 {
    M::variables()
        .iter()
        .position(|v| v.meta.name == name)
        .and_then(|r| du.get(r).copied())
        .unwrap_or(0.0)
}

pub(super) fn dual_plant_state(x: &PlantState, ds: &[f64]) -> SVector<Dual, PLANT_STATES> {
    SVector::from_fn(|i, _| Dual::new(x[i], ds.get(i).copied().unwrap_or(0.0)))
}

/// The weights of the n active nodes with the seeds `ds` (`MAX_NODES` per network).
pub(super) fn dual_weights(w: &Weights, ds: &[f64]) -> Box<[[Dual; MAX_NODES]; 3]> {
    let mut d = Box::new([[Dual::c(0.0); MAX_NODES]; 3]);
    for (i, di) in d.iter_mut().enumerate() {
        for (j, dij) in di.iter_mut().enumerate().take(w.active()) {
            let s = ds.get(i * MAX_NODES + j).copied().unwrap_or(0.0);
            *dij = Dual::new(w.w[i][j], s);
        }
    }
    d
}

pub(super) fn tangents<const N: usize>(a: [Dual; N]) -> [f64; N] {
    a.map(|x| x.d)
}

pub(super) fn plant_outputs_tangent(o: &PlantOutputs<Dual>) -> PlantOutputs {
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

pub(super) fn control_tangent(o: &ControlOutput<Dual>) -> ControlOutput {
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
pub(super) fn controller_tangent(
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
