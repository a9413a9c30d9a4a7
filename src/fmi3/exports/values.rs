//! Getting and setting values (every FMI 3.0 type, arrays through the array view), Configuration Mode, and the capabilities not offered.
#![allow(non_snake_case)]

use super::*;

// ===== getting and setting values =========================================================

macro_rules! get_values {
    ($(#[$doc:meta])* $name:ident, $f:ident, $t:ty, |$inst:ident, $vr:ident, $out:ident| $body:expr) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `instance` is NULL or a live instance; `valueReferences` holds
        /// `nValueReferences` elements, `values` room for `nValues`.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $t,
            nValues: usize,
        ) -> fmi3Status {
            let f = Function::$f;
            guarded!(instance, f, |comp| {
                let apart = Span::of(values, nValues);
                // SAFETY: contract: `valueReferences` holds `nValueReferences` elements
                // (copied first if they overlap `values`).
                let $vr = unsafe {
                    array_in_apart(&comp.instance, f, "valueReferences", valueReferences, "nValueReferences", nValueReferences, apart, &mut comp.scratch.vr)
                }?;
                // SAFETY: contract: `values` has room for `nValues` elements; no input left
                // in use overlaps it.
                let $out = unsafe { array_out(&comp.instance, f, "values", values, "nValues", nValues) }?;
                let $inst = &mut comp.instance;
                $body
            })
        }
    };
}

macro_rules! set_values {
    ($(#[$doc:meta])* $name:ident, $f:ident, $t:ty, |$inst:ident, $vr:ident, $values:ident| $body:expr) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `instance` is NULL or a live instance; `valueReferences` holds
        /// `nValueReferences` elements, `values` `nValues`.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $t,
            nValues: usize,
        ) -> fmi3Status {
            let f = Function::$f;
            guarded!(instance, f, |comp| {
                // SAFETY: contract: `valueReferences` holds `nValueReferences` elements.
                let $vr = unsafe {
                    array_in(&comp.instance, f, "valueReferences", valueReferences, "nValueReferences", nValueReferences)
                }?;
                // SAFETY: contract: `values` holds `nValues` elements.
                let $values = unsafe { array_in(&comp.instance, f, "values", values, "nValues", nValues) }?;
                let $inst = &mut comp.instance;
                $body
            })
        }
    };
}

/// A typed Get or Set of `n` values through the array view: arrays become their element
/// rows ([`Instance::expand`], which checks `n` against their sizes and refuses inner
/// element rows), then `body` runs on the scalar rows. `not_structural`: the type name under
/// which a structural parameter (UInt64) must be refused (Int32, which the core would
/// otherwise serve). Scalar lists (the step's hot path) pass through untouched.
fn with_elements(
    inst: &mut Instance,
    f: Function,
    vr: &[u32],
    n: usize,
    not_structural: Option<&str>,
    body: impl FnOnce(&mut Instance, &[u32]) -> Outcome,
) -> Outcome {
    if let Some(ty) = not_structural {
        inst.call(f, |this| this.refuse_structural(f, vr, ty))?;
    }
    if !inst.needs_expansion(vr) {
        return body(inst, vr);
    }
    let mut e = Expanded::default();
    inst.call(f, |this| this.expand(f, vr, n, "nValues", &mut e))?;
    body(inst, e.as_slice())
}

get_values!(
    /// `fmi3GetFloat64`: the Real variables of FMI 2.0 (arrays in row-major order),
    /// `time` and the event indicators.
    fmi3GetFloat64, GetReal, fmi3Float64, |inst, vr, out| {
        with_elements(inst, Function::GetReal, vr, out.len(), None, |i, e| i.get_real(e, out))
    }
);
get_values!(
    /// `fmi3GetInt32`: the Integer variables of FMI 2.0 but the structural parameters.
    fmi3GetInt32, GetInteger, fmi3Int32, |inst, vr, out| {
        with_elements(inst, Function::GetInteger, vr, out.len(), Some("Int32"), |i, e| i.get_integer(e, out))
    }
);
get_values!(
    /// `fmi3GetBoolean` (C `bool` values).
    fmi3GetBoolean, GetBoolean, fmi3Boolean, |inst, vr, out| {
        with_elements(inst, Function::GetBoolean, vr, out.len(), None, |i, e| i.get_boolean(e, out))
    }
);
get_values!(
    /// `fmi3GetUInt64`: the structural parameters (the network grid).
    fmi3GetUInt64, GetUInt64, fmi3UInt64, |inst, vr, out| inst.get_uint64(vr, out)
);
set_values!(
    /// `fmi3SetFloat64`: NaN/inf refused; the whole array is checked before any value changes.
    fmi3SetFloat64, SetReal, fmi3Float64, |inst, vr, values| {
        with_elements(inst, Function::SetReal, vr, values.len(), None, |i, e| i.set_real(e, values))
    }
);
set_values!(
    /// `fmi3SetInt32`.
    fmi3SetInt32, SetInteger, fmi3Int32, |inst, vr, values| {
        with_elements(inst, Function::SetInteger, vr, values.len(), Some("Int32"), |i, e| i.set_integer(e, values))
    }
);
set_values!(
    /// `fmi3SetBoolean` (any nonzero byte is true).
    fmi3SetBoolean, SetBoolean, fmi3Boolean, |inst, vr, values| {
        with_elements(inst, Function::SetBoolean, vr, values.len(), None, |i, e| i.set_boolean(e, values))
    }
);
set_values!(
    /// `fmi3SetUInt64`: the structural parameters, in Configuration Mode.
    fmi3SetUInt64, SetUInt64, fmi3UInt64, |inst, vr, values| inst.set_uint64(vr, values)
);

/// Get and Set of the types no variable of these models has: `nValueReferences = 0` is
/// OK, any value reference is refused naming it and its real type.
macro_rules! absent_types {
    ($($get:ident, $fget:ident, $set:ident, $fset:ident, $t:ty, $label:literal;)*) => {$(
        get_values!(
            #[doc = concat!("`", stringify!($get), "`: no ", $label, " variables.")]
            $get, $fget, $t, |inst, vr, _out| inst.absent_type(Function::$fget, $label, vr)
        );
        set_values!(
            #[doc = concat!("`", stringify!($set), "`: no ", $label, " variables.")]
            $set, $fset, $t, |inst, vr, _values| inst.absent_type(Function::$fset, $label, vr)
        );
    )*};
}

absent_types! {
    fmi3GetFloat32, GetFloat32, fmi3SetFloat32, SetFloat32, fmi3Float32, "Float32";
    fmi3GetInt8, GetInt8, fmi3SetInt8, SetInt8, fmi3Int8, "Int8";
    fmi3GetUInt8, GetUInt8, fmi3SetUInt8, SetUInt8, fmi3UInt8, "UInt8";
    fmi3GetInt16, GetInt16, fmi3SetInt16, SetInt16, fmi3Int16, "Int16";
    fmi3GetUInt16, GetUInt16, fmi3SetUInt16, SetUInt16, fmi3UInt16, "UInt16";
    fmi3GetUInt32, GetUInt32, fmi3SetUInt32, SetUInt32, fmi3UInt32, "UInt32";
    fmi3GetInt64, GetInt64, fmi3SetInt64, SetInt64, fmi3Int64, "Int64";
    fmi3GetString, GetString, fmi3SetString, SetString, fmi3String, "String";
}

/// `fmi3GetBinary`: no Binary variables.
///
/// # Safety
/// `instance` is NULL or a live instance; `valueReferences` holds `nValueReferences`
/// elements, `valueSizes` and `values` room for `nValues`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    let f = Function::GetBinary;
    guarded!(instance, f, |comp| {
        // SAFETY: contract: `valueReferences` holds `nValueReferences` elements.
        let vr = unsafe {
            array_in(
                &comp.instance,
                f,
                "valueReferences",
                valueReferences,
                "nValueReferences",
                nValueReferences,
            )
        }?;
        // not written: only checked
        check_out(
            &comp.instance,
            f,
            "valueSizes",
            valueSizes,
            "nValues",
            nValues,
        )?;
        check_out(&comp.instance, f, "values", values, "nValues", nValues)?;
        comp.instance.absent_type(f, "Binary", vr)
    })
}

/// `fmi3SetBinary`: no Binary variables.
///
/// # Safety
/// `instance` is NULL or a live instance; `valueReferences` holds `nValueReferences`
/// elements, `valueSizes` and `values` `nValues`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    let f = Function::SetBinary;
    guarded!(instance, f, |comp| {
        // SAFETY: contract: `valueReferences` holds `nValueReferences` elements.
        let vr = unsafe {
            array_in(
                &comp.instance,
                f,
                "valueReferences",
                valueReferences,
                "nValueReferences",
                nValueReferences,
            )
        }?;
        // SAFETY: contract: `nValues` sizes (not read).
        unsafe {
            array_in(
                &comp.instance,
                f,
                "valueSizes",
                valueSizes,
                "nValues",
                nValues,
            )
        }?;
        // SAFETY: contract: `nValues` pointers (not read).
        unsafe { array_in(&comp.instance, f, "values", values, "nValues", nValues) }?;
        comp.instance.absent_type(f, "Binary", vr)
    })
}

/// `fmi3GetClock`: no Clock variables.
///
/// # Safety
/// `instance` is NULL or a live instance; both arrays hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Clock,
) -> fmi3Status {
    let f = Function::GetClock;
    guarded!(instance, f, |comp| {
        // SAFETY: contract: `valueReferences` holds `nValueReferences` elements.
        let vr = unsafe {
            array_in(
                &comp.instance,
                f,
                "valueReferences",
                valueReferences,
                "nValueReferences",
                nValueReferences,
            )
        }?;
        // not written: only checked
        check_out(
            &comp.instance,
            f,
            "values",
            values,
            "nValueReferences",
            nValueReferences,
        )?;
        comp.instance.absent_type(f, "Clock", vr)
    })
}

/// `fmi3SetClock`: no Clock variables.
///
/// # Safety
/// `instance` is NULL or a live instance; both arrays hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Clock,
) -> fmi3Status {
    let f = Function::SetClock;
    guarded!(instance, f, |comp| {
        // SAFETY: contract: `valueReferences` holds `nValueReferences` elements.
        let vr = unsafe {
            array_in(
                &comp.instance,
                f,
                "valueReferences",
                valueReferences,
                "nValueReferences",
                nValueReferences,
            )
        }?;
        // SAFETY: contract: `nValueReferences` values (not read).
        unsafe {
            array_in(
                &comp.instance,
                f,
                "values",
                values,
                "nValueReferences",
                nValueReferences,
            )
        }?;
        comp.instance.absent_type(f, "Clock", vr)
    })
}

// ===== Configuration Mode =================================================================

/// `fmi3EnterConfigurationMode`: from Instantiated, for the models with structural
/// parameters (the network grid); Reconfiguration Mode is refused with the reason.
///
/// # Safety
/// `instance` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    let f = Function::EnterConfigurationMode;
    guarded!(instance, f, |comp| comp.instance.enter_configuration_mode())
}

/// `fmi3ExitConfigurationMode`: back to Instantiated once the arrays fit.
///
/// # Safety
/// `instance` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    let f = Function::ExitConfigurationMode;
    guarded!(instance, f, |comp| comp.instance.exit_configuration_mode())
}

// ===== capabilities not offered ===========================================================

macro_rules! refused {
    ($(#[$doc:meta])* $name:ident, $f:ident, $why:literal, ($($arg:ident: $t:ty),*)) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `instance` is NULL or a live instance (no other argument is read).
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $t),*) -> fmi3Status {
            $(let _ = $arg;)*
            let f = Function::$f;
            guarded!(instance, f, |comp| comp.instance.refuse(f, $why))
        }
    };
}

refused!(
    /// `fmi3GetNumberOfVariableDependencies`.
    fmi3GetNumberOfVariableDependencies, GetNumberOfVariableDependencies,
    "not supported by this FMU (providesPerElementDependencies is false in modelDescription.xml; the dependencies are in its ModelStructure)",
    (_valueReference: fmi3ValueReference, _nDependencies: *mut usize)
);
refused!(
    /// `fmi3GetVariableDependencies`.
    fmi3GetVariableDependencies, GetVariableDependencies,
    "not supported by this FMU (providesPerElementDependencies is false in modelDescription.xml; the dependencies are in its ModelStructure)",
    (
        _dependent: fmi3ValueReference,
        _elementIndicesOfDependent: *mut usize,
        _independents: *mut fmi3ValueReference,
        _elementIndicesOfIndependents: *mut usize,
        _dependencyKinds: *mut fmi3DependencyKind,
        _nDependencies: usize
    )
);
refused!(
    /// `fmi3EvaluateDiscreteStates`.
    fmi3EvaluateDiscreteStates, EvaluateDiscreteStates,
    "not supported by this FMU (providesEvaluateDiscreteStates is false in modelDescription.xml)", ()
);
refused!(
    /// `fmi3ActivateModelPartition` (Scheduled Execution).
    fmi3ActivateModelPartition, ActivateModelPartition,
    "not supported by this FMU (no ScheduledExecution interface)",
    (_clockReference: fmi3ValueReference, _activationTime: fmi3Float64)
);
refused!(
    /// `fmi3GetIntervalDecimal`.
    fmi3GetIntervalDecimal, GetIntervalDecimal, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _intervals: *mut fmi3Float64, _qualifiers: *mut fmi3IntervalQualifier)
);
refused!(
    /// `fmi3GetIntervalFraction`.
    fmi3GetIntervalFraction, GetIntervalFraction, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64, _qualifiers: *mut fmi3IntervalQualifier)
);
refused!(
    /// `fmi3GetShiftDecimal`.
    fmi3GetShiftDecimal, GetShiftDecimal, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _shifts: *mut fmi3Float64)
);
refused!(
    /// `fmi3GetShiftFraction`.
    fmi3GetShiftFraction, GetShiftFraction, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64)
);
refused!(
    /// `fmi3SetIntervalDecimal`.
    fmi3SetIntervalDecimal, SetIntervalDecimal, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _intervals: *const fmi3Float64)
);
refused!(
    /// `fmi3SetIntervalFraction`.
    fmi3SetIntervalFraction, SetIntervalFraction, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64)
);
refused!(
    /// `fmi3SetShiftDecimal`.
    fmi3SetShiftDecimal, SetShiftDecimal, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _shifts: *const fmi3Float64)
);
refused!(
    /// `fmi3SetShiftFraction`.
    fmi3SetShiftFraction, SetShiftFraction, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64)
);
