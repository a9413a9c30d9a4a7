//! Shared class: input and output derivatives of every variable at every order (FMI 2.0:
//! fmi2SetRealInputDerivatives and fmi2GetRealOutputDerivatives; FMI 3.0:
//! fmi3GetOutputDerivatives). Where the model declares the capability, inputs (set) and
//! outputs (get) at orders 1..max are accepted (output derivatives finite, or an error
//! naming why that output has none); every other variable, order 0 and max + 1, unknown
//! value references and non-finite values are an Error naming the function, the argument
//! and the value, and the instance is in state Error and usable after Reset. Where the
//! capability is not declared, every call is an error saying so.

use crate::face::{refused, Face, Status};
use servo_fmu::test_support::matrix::Matrix;
use servo_model::variables::Causality;

/// One variable the derivative functions are tried on.
pub struct DerVar {
    pub vr: u32,
    pub causality: Causality,
    pub real: bool,
    pub name: String,
}

/// What the message of `f` on `v` at `order` must contain (`max`: the declared maximum
/// order).
fn needles<F: Face>(v: &DerVar, wanted: Causality, order: i32, max: i32) -> Vec<String> {
    let (vr, name) = (v.vr, &v.name);
    let [a_vr, a_order, _] = F::DERIVATIVE_ARGS;
    let culprit = format!("{a_vr}[0] = {vr} ({name})");
    if !v.real {
        vec![culprit, "is a".into()]
    } else if v.causality != wanted {
        vec![format!("{culprit} has causality")]
    } else if order < 1 || order > max {
        vec![
            format!("{a_order}[0] = {order} for "),
            format!("{culprit} is not available"),
        ]
    } else {
        // an output without a derivative: the reason, by name
        vec![format!("{culprit}, order {order}")]
    }
}

fn every_variable<F: Face>(
    m: &mut Matrix,
    k: &mut F,
    f: &'static str,
    max: i32,
    wanted: Causality,
) {
    let id = F::model_id_of(k);
    for v in k.derivative_variables() {
        for order in 0..=max + 1 {
            k.initialize();
            k.step_at(k.time(), k.step_size());
            let from = k.mark();
            let s = k.call_derivative(f, v.vr, order, 0.5);
            let served = v.real && v.causality == wanted && (1..=max).contains(&order);
            let r = if served && s == Status::Ok {
                k.recover()
            } else {
                let needles = needles::<F>(&v, wanted, order, max);
                let needles: Vec<&str> = needles.iter().map(String::as_str).collect();
                refused(k, from, s, f, &needles)
            };
            m.case(f, format!("{id} {} (vr {}) order {order}", v.name, v.vr), r);
        }
    }
}

fn unknown_and_non_finite<F: Face>(m: &mut Matrix, k: &mut F, f: &'static str, wanted: Causality) {
    let id = F::model_id_of(k);
    let [a_vr, _, a_value] = F::DERIVATIVE_ARGS;
    let unknown = k.first_unknown_vr() + 7;
    k.initialize();
    let from = k.mark();
    let s = k.call_derivative(f, unknown, 1, 1.0);
    let culprit = format!("{a_vr}[0] = {unknown}");
    let r = refused(k, from, s, f, &["unknown value reference", &culprit]);
    m.case(f, format!("{id} unknown vr"), r);
    if wanted != Causality::Input {
        return;
    }
    let vars = k.derivative_variables();
    let input = vars
        .iter()
        .find(|v| v.causality == Causality::Input && v.real);
    let v = input.expect("an input");
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        k.initialize();
        let from = k.mark();
        let s = k.call_derivative(f, v.vr, 1, bad);
        let (vr, name) = (v.vr, &v.name);
        let needle = format!("{a_value}[0] = {bad} (order 1 derivative of {name}, vr {vr})");
        let r = refused(k, from, s, f, &[&needle, "is not a finite number"]);
        m.case(f, format!("{id} {name} = {bad}"), r);
    }
}

pub fn derivative_arguments<F: Face>() {
    let mut m = Matrix::default();
    for model in F::state_models() {
        let mut k = F::open(&model, F::modes()[0]);
        for (f, max, wanted) in k.derivative_functions() {
            if max == 0 {
                k.initialize();
                let from = k.mark();
                let vr = k.derivative_variables()[0].vr;
                let s = k.call_derivative(f, vr, 1, 1.0);
                let r = refused(&mut k, from, s, f, &["not supported by this FMU"]);
                m.case(f, format!("{} not declared", F::model_id(&model)), r);
                continue;
            }
            every_variable(&mut m, &mut k, f, max, wanted);
            unknown_and_non_finite(&mut m, &mut k, f, wanted);
        }
    }
    m.finish_face(F::VERSION, F::CLASSES, "input and output derivatives");
}
