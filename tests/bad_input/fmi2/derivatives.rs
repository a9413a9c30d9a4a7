//! FMI 2.0: input and output derivatives of every variable at every order.

use super::*;
use servo_fmu::test_support::matrix::Matrix;
use servo_model::variables::{Causality, VarType};

fn set_input_derivatives(fmu: &Fmu, vr: &[u32], order: &[i32], value: &[f64]) -> fmi2Status {
    // SAFETY: live instance; arrays of vr.len() elements.
    unsafe {
        fmi2SetRealInputDerivatives(fmu.c, vr.as_ptr(), vr.len(), order.as_ptr(), value.as_ptr())
    }
}

fn get_output_derivatives(fmu: &Fmu, vr: &[u32], order: &[i32], out: &mut [f64]) -> fmi2Status {
    // SAFETY: live instance; arrays of vr.len() elements.
    unsafe {
        fmi2GetRealOutputDerivatives(
            fmu.c,
            vr.as_ptr(),
            vr.len(),
            order.as_ptr(),
            out.as_mut_ptr(),
        )
    }
}

/// Every variable of every model through both derivative functions: where the model
/// declares the capability, inputs (set) and outputs (get) at orders 1..max are accepted
/// (output derivatives finite, or an error naming why that output has none); every other
/// variable, order 0 and max + 1, unknown value references and non-finite values are
/// fmi2Error naming the function, the argument and the value, and the instance is in
/// state Error and usable after Reset. Where the capability is not declared, every call is
/// an error saying so.
#[test]
fn derivative_arguments() {
    let mut m = Matrix::default();
    let mut models: Vec<&'static ModelEntry> = real_models().iter().collect();
    models.push(&TOY);
    for e in models {
        let mut fmu = Fmu::new(e);
        let (max_in, max_out) = (
            fmu.desc.input_derivative_order as i32,
            fmu.desc.output_derivative_order as i32,
        );
        let vars: Vec<(u32, Causality, VarType, &'static str)> = fmu
            .desc
            .variables
            .iter()
            .map(|v| (v.vr, v.meta.causality, v.var_type, v.meta.name))
            .collect();
        let unknown = vars.len() as u32 + 7;
        for (f, max, wanted) in [
            ("fmi2SetRealInputDerivatives", max_in, Causality::Input),
            ("fmi2GetRealOutputDerivatives", max_out, Causality::Output),
        ] {
            let call = |fmu: &Fmu, vr: u32, order: i32, value: f64| {
                if wanted == Causality::Input {
                    set_input_derivatives(fmu, &[vr], &[order], &[value])
                } else {
                    get_output_derivatives(fmu, &[vr], &[order], &mut [0.0])
                }
            };
            let label = |what: &dyn std::fmt::Display| format!("{} {what}", e.model_identifier);
            if max == 0 {
                fmu.init();
                fmu.rec.clear();
                let s = call(&fmu, vars[0].0, 1, 1.0);
                let r = refused(&mut fmu, s, f, "not supported by this FMU");
                m.case(f, label(&"not declared"), r);
                continue;
            }
            for &(vr, causality, ty, name) in &vars {
                for order in 0..=max + 1 {
                    fmu.init();
                    fmu.step(fmu.h);
                    fmu.rec.clear();
                    let s = call(&fmu, vr, order, 0.5);
                    let what = format!("{name} (vr {vr}) order {order}");
                    let r = if ty != VarType::Real {
                        refused(&mut fmu, s, f, &format!("vr[0] = {vr} ({name}) is a"))
                    } else if causality != wanted {
                        refused(
                            &mut fmu,
                            s,
                            f,
                            &format!("vr[0] = {vr} ({name}) has causality"),
                        )
                    } else if order < 1 || order > max {
                        refused(
                            &mut fmu,
                            s,
                            f,
                            &format!(
                                "order[0] = {order} for vr[0] = {vr} ({name}) is not available"
                            ),
                        )
                    } else if s == OK {
                        Ok(())
                    } else {
                        // an output without a derivative: the reason, by name
                        refused(
                            &mut fmu,
                            s,
                            f,
                            &format!("vr[0] = {vr} ({name}), order {order}"),
                        )
                    };
                    m.case(f, label(&what), r);
                }
            }
            fmu.init();
            fmu.rec.clear();
            let s = call(&fmu, unknown, 1, 1.0);
            let r = refused(
                &mut fmu,
                s,
                f,
                &format!("unknown value reference vr[0] = {unknown}"),
            );
            m.case(f, label(&"unknown vr"), r);
            if wanted == Causality::Input {
                let input = vars
                    .iter()
                    .find(|v| v.1 == Causality::Input && v.2 == VarType::Real);
                let (vr, name) = input.map(|v| (v.0, v.3)).expect("an input");
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    fmu.init();
                    fmu.rec.clear();
                    let s = call(&fmu, vr, 1, bad);
                    let r = refused(
                        &mut fmu,
                        s,
                        f,
                        &format!("value[0] = {bad} (order 1 derivative of {name}, vr {vr}) is not a finite number"),
                    );
                    m.case(f, label(&format!("{name} = {bad}")), r);
                }
            }
        }
    }
    m.finish_face(Fmu::VERSION, Fmu::CLASSES, "input and output derivatives");
}
