//! Stepping: Co-Simulation (fmi3DoStep with its step report) and Model Exchange (time, states, derivatives, event indicators, nominals).
#![allow(non_snake_case)]

use super::*;

// ===== stepping ===========================================================================

/// `fmi3DoStep`. With `eventModeUsed` and `earlyReturnAllowed`, a model stop inside the
/// step (barrier crossing, stroke end, non-finite value) returns early at the last
/// consistent point with `earlyReturn` and `eventHandlingNeeded`; otherwise it is a
/// Warning with the reason and `terminateSimulation` at that point (`earlyReturn` where
/// allowed), not FMI 2.0's Discard: in FMI 3.0 a Discard says the FMU is unchanged since
/// the call. `lastSuccessfulTime` is where the FMU stands after the call.
///
/// # Safety
/// `instance` is NULL or a live instance; the out-pointers are NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let f = Function::DoStep;
    guarded!(instance, f, |comp| {
        let i = &comp.instance;
        // SAFETY: contract: writable out-pointers (this and the three below).
        let event = unsafe { pointer_out(i, f, "eventHandlingNeeded", eventHandlingNeeded) }?;
        // SAFETY: as above.
        let term = unsafe { pointer_out(i, f, "terminateSimulation", terminateSimulation) }?;
        // SAFETY: as above.
        let early = unsafe { pointer_out(i, f, "earlyReturn", earlyReturn) }?;
        // SAFETY: as above.
        let last = unsafe { pointer_out(i, f, "lastSuccessfulTime", lastSuccessfulTime) }?;
        let mut report = StepReport::default();
        let r = comp.instance.do_step(
            currentCommunicationPoint,
            communicationStepSize,
            &mut report,
        );
        put(&event, report.event_handling_needed);
        put(&term, report.terminate_simulation);
        put(&early, report.early_return);
        last.write(report.last_successful_time);
        r
    })
}

// ===== Model Exchange =====================================================================

/// `fmi3SetTime`.
///
/// # Safety
/// `instance` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    guarded!(instance, Function::SetTime, |comp| comp
        .instance
        .set_time(time))
}

/// `fmi3SetContinuousStates`: all states, finite; nothing is set otherwise.
///
/// # Safety
/// `instance` is NULL or a live instance; `continuousStates` holds `nContinuousStates`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    let f = Function::SetContinuousStates;
    guarded!(instance, f, |comp| {
        // SAFETY: contract: `nContinuousStates` values.
        let x = unsafe {
            array_in(
                &comp.instance,
                f,
                "continuousStates",
                continuousStates,
                "nContinuousStates",
                nContinuousStates,
            )
        }?;
        comp.instance.set_continuous_states(x)
    })
}

macro_rules! me_array_out {
    ($(#[$doc:meta])* $name:ident, $f:ident, $arg:ident, $count:ident, $method:ident) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `instance` is NULL or a live instance; the array has room for its count.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            $arg: *mut fmi3Float64,
            $count: usize,
        ) -> fmi3Status {
            let f = Function::$f;
            guarded!(instance, f, |comp| {
                // SAFETY: contract: room for the count.
                let out = unsafe {
                    array_out(&comp.instance, f, stringify!($arg), $arg, stringify!($count), $count)
                }?;
                comp.instance.$method(out)
            })
        }
    };
}

me_array_out!(
    /// `fmi3GetContinuousStateDerivatives`: the models' own right-hand sides.
    fmi3GetContinuousStateDerivatives, GetDerivatives, derivatives, nContinuousStates, get_derivatives
);
me_array_out!(
    /// `fmi3GetEventIndicators` (listed in the XML's ModelStructure).
    fmi3GetEventIndicators, GetEventIndicators, eventIndicators, nEventIndicators, get_event_indicators
);
me_array_out!(
    /// `fmi3GetContinuousStates`.
    fmi3GetContinuousStates, GetContinuousStates, continuousStates, nContinuousStates, get_continuous_states
);
me_array_out!(
    /// `fmi3GetNominalsOfContinuousStates`.
    fmi3GetNominalsOfContinuousStates, GetNominalsOfContinuousStates, nominals, nContinuousStates, get_nominals_of_continuous_states
);

macro_rules! me_count {
    ($(#[$doc:meta])* $name:ident, $f:ident, $arg:ident) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `instance` is NULL or a live instance; the out-pointer is NULL or writable.
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $arg: *mut usize) -> fmi3Status {
            let f = Function::$f;
            guarded!(instance, f, |comp| {
                // SAFETY: contract: writable.
                let out = unsafe { pointer_out(&comp.instance, f, stringify!($arg), $arg) }?;
                let mut n = 0;
                let outcome = comp.instance.get_number_of(f, &mut n)?;
                out.write(n);
                Ok(outcome)
            })
        }
    };
}

me_count!(
    /// `fmi3GetNumberOfContinuousStates` (Model Exchange).
    fmi3GetNumberOfContinuousStates, GetNumberOfContinuousStates, nContinuousStates
);
me_count!(
    /// `fmi3GetNumberOfEventIndicators` (Model Exchange).
    fmi3GetNumberOfEventIndicators, GetNumberOfEventIndicators, nEventIndicators
);
