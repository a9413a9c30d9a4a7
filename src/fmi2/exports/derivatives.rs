//! The exact Jacobian (fmi2GetDirectionalDerivative), input and output derivatives, and the capabilities not offered.
#![allow(non_snake_case)]

use super::*;

// ===== derivatives and capabilities not offered =======================================================

/// `fmi2GetDirectionalDerivative`: the exact directional derivative of the outputs (and,
/// in Model Exchange, the state derivatives) along a seed of the inputs (and states).
///
/// # Safety
/// `c` is NULL or a live instance; `vUnknown_ref` and `dvUnknown` hold `nUnknown`
/// elements, `vKnown_ref` and `dvKnown` hold `nKnown`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let f = Function::GetDirectionalDerivative;
    guarded!(c, f, |comp| {
        // the inputs that overlap `dvUnknown` (an in-place seed, say) are copied first
        let apart = Span::of(dvUnknown, nUnknown);
        let (i, scratch) = (&comp.instance, &mut comp.scratch);
        // SAFETY: contract: `vUnknown_ref` holds `nUnknown` value references.
        let unknown = unsafe {
            array_in_apart(
                i,
                f,
                "vUnknown_ref",
                vUnknown_ref,
                "nUnknown",
                nUnknown,
                apart,
                &mut scratch.vr,
            )
        }?;
        // SAFETY: contract: `vKnown_ref` holds `nKnown` value references.
        let known = unsafe {
            array_in_apart(
                i,
                f,
                "vKnown_ref",
                vKnown_ref,
                "nKnown",
                nKnown,
                apart,
                &mut scratch.vr2,
            )
        }?;
        // SAFETY: contract: `dvKnown` holds `nKnown` seeds.
        let dv_known = unsafe {
            array_in_apart(
                i,
                f,
                "dvKnown",
                dvKnown,
                "nKnown",
                nKnown,
                apart,
                &mut scratch.real,
            )
        }?;
        // SAFETY: contract: `dvUnknown` has room for `nUnknown` values; no input left in
        // use overlaps it.
        let dv_unknown = unsafe { array_out(i, f, "dvUnknown", dvUnknown, "nUnknown", nUnknown) }?;
        comp.instance
            .get_directional_derivative(unknown, known, dv_known, dv_unknown)
    })
}

/// `fmi2SetRealInputDerivatives`: the input derivatives (orders 1..2) applied over the next
/// step (fmi2Error for a model that holds its inputs, canInterpolateInputs="false").
///
/// # Safety
/// `c` is NULL or a live instance; `vr`, `order` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    let f = Function::SetRealInputDerivatives;
    guarded!(c, f, |comp| {
        // SAFETY: contract: `vr` holds `nvr` value references.
        let vr = unsafe { array_in(&comp.instance, f, "vr", vr, "nvr", nvr) }?;
        // SAFETY: contract: `order` holds `nvr` orders.
        let order = unsafe { array_in(&comp.instance, f, "order", order, "nvr", nvr) }?;
        // SAFETY: contract: `value` holds `nvr` values.
        let values = unsafe { array_in(&comp.instance, f, "value", value, "nvr", nvr) }?;
        comp.instance.set_real_input_derivatives(vr, order, values)
    })
}

/// `fmi2GetRealOutputDerivatives`: exact output derivatives from the model's equations
/// (orders 1..maxOutputDerivativeOrder; fmi2Error where that is 0).
///
/// # Safety
/// `c` is NULL or a live instance; `vr` and `order` hold `nvr` elements, `value` has room
/// for `nvr` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let f = Function::GetRealOutputDerivatives;
    guarded!(c, f, |comp| {
        let apart = Span::of(value, nvr);
        let (i, scratch) = (&comp.instance, &mut comp.scratch);
        // SAFETY: contract: `vr` holds `nvr` value references (copied if they overlap `value`).
        let vr = unsafe { array_in_apart(i, f, "vr", vr, "nvr", nvr, apart, &mut scratch.vr) }?;
        // SAFETY: contract: `order` holds `nvr` orders (copied if they overlap `value`).
        let order =
            unsafe { array_in_apart(i, f, "order", order, "nvr", nvr, apart, &mut scratch.int) }?;
        // SAFETY: contract: `value` has room for `nvr` values; no input left in use overlaps it.
        let out = unsafe { array_out(i, f, "value", value, "nvr", nvr) }?;
        comp.instance.get_real_output_derivatives(vr, order, out)
    })
}

/// `fmi2CancelStep`: not supported (no asynchronous steps; fmi2Error).
///
/// # Safety
/// `c` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    let f = Function::CancelStep;
    guarded!(c, f, |comp| comp
        .instance
        .unsupported(f, "canRunAsynchronuously=\"false\""))
}
