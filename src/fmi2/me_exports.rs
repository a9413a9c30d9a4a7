//! The 10 FMI 2.0 Model Exchange functions, exported unprefixed next to the 34 of
//! [`super`] (a child module of `exports`: the same component check, pointer and array
//! checks and panic guard, [`guarded!`]).

use super::{guard, Component};
use crate::component::completed_integrator_step;
use crate::fmi2::types::*;
use crate::fmi_core::args::{array_in, array_out, pointer_out};
use crate::fmi_core::me::EventInfo;
use crate::fmi_core::outcome::Outcome;
use crate::operations::Function;

/// `fmi2EventInfo` (fmi2FunctionTypes.h), filled by `fmi2NewDiscreteStates`.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct fmi2EventInfo {
    pub newDiscreteStatesNeeded: fmi2Boolean,
    pub terminateSimulation: fmi2Boolean,
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    pub nextEventTimeDefined: fmi2Boolean,
    pub nextEventTime: fmi2Real,
}

fn b(v: bool) -> fmi2Boolean {
    if v {
        fmi2True
    } else {
        fmi2False
    }
}

/// `fmi2EnterEventMode`.
///
/// # Safety
/// `c` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    guarded!(c, Function::EnterEventMode, |comp| comp
        .instance
        .enter_event_mode())
}

/// `fmi2NewDiscreteStates`: event iteration (the model's event rules; a barrier crossing
/// sets `terminateSimulation`).
///
/// # Safety
/// `c` is NULL or a live instance; `eventInfo` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    let f = Function::NewDiscreteStates;
    guarded!(c, f, |comp| {
        // SAFETY: contract: NULL or a writable fmi2EventInfo.
        let out = unsafe { pointer_out(&comp.instance, f, "eventInfo", eventInfo) }?;
        let mut info = EventInfo::default();
        let status = comp.instance.new_discrete_states(&mut info)?;
        out.write(fmi2EventInfo {
            newDiscreteStatesNeeded: b(info.new_discrete_states_needed),
            terminateSimulation: b(info.terminate_simulation),
            nominalsOfContinuousStatesChanged: b(info.nominals_of_continuous_states_changed),
            valuesOfContinuousStatesChanged: b(info.values_of_continuous_states_changed),
            nextEventTimeDefined: b(info.next_event_time.is_some()),
            nextEventTime: info.next_event_time.unwrap_or(0.0),
        });
        Ok(status)
    })
}

/// `fmi2EnterContinuousTimeMode`.
///
/// # Safety
/// `c` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    guarded!(c, Function::EnterContinuousTimeMode, |comp| comp
        .instance
        .enter_continuous_time_mode())
}

/// `fmi2CompletedIntegratorStep`.
///
/// # Safety
/// `c` is NULL or a live instance; the two flags are NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    let f = Function::CompletedIntegratorStep;
    // SAFETY: forwarded contract.
    guarded!(c, f, |comp| unsafe {
        completed_integrator_step(comp, f, enterEventMode, terminateSimulation)
    })
}

/// `fmi2SetTime`.
///
/// # Safety
/// `c` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    guarded!(c, Function::SetTime, |comp| comp.instance.set_time(time))
}

/// `fmi2SetContinuousStates`: `nx` must be the model's number of states.
///
/// # Safety
/// `c` is NULL or a live instance; `x` holds `nx` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    let f = Function::SetContinuousStates;
    guarded!(c, f, |comp| {
        // SAFETY: contract: `x` holds `nx` values.
        let x = unsafe { array_in(&comp.instance, f, "x", x, "nx", nx) }?;
        comp.instance.set_continuous_states(x)
    })
}

macro_rules! get_vector {
    ($(#[$doc:meta])* $name:ident, $f:ident, $arg:literal, $count:literal, $method:ident) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` is NULL or a live instance; the array has room for the announced count.
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component, values: *mut fmi2Real, n: usize) -> fmi2Status {
            let f = Function::$f;
            guarded!(c, f, |comp| {
                // SAFETY: contract: room for `n` values.
                let out = unsafe { array_out(&comp.instance, f, $arg, values, $count, n) }?;
                comp.instance.$method(out)
            })
        }
    };
}

get_vector!(
    /// `fmi2GetDerivatives`: the state derivatives from the model's right-hand side.
    fmi2GetDerivatives, GetDerivatives, "derivatives", "nx", get_derivatives
);
get_vector!(
    /// `fmi2GetEventIndicators`.
    fmi2GetEventIndicators, GetEventIndicators, "eventIndicators", "ni", get_event_indicators
);
get_vector!(
    /// `fmi2GetContinuousStates`.
    fmi2GetContinuousStates, GetContinuousStates, "x", "nx", get_continuous_states
);
get_vector!(
    /// `fmi2GetNominalsOfContinuousStates`.
    fmi2GetNominalsOfContinuousStates, GetNominalsOfContinuousStates, "x_nominal", "nx",
    get_nominals_of_continuous_states
);
