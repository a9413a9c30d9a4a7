//! Getting and setting values (every FMI 3.0 type, arrays through the array view), Configuration Mode, and the capabilities not offered.
#![allow(non_snake_case)]

use super::*;
use crate::component::{get_values, set_values, ValueArgs};

// ===== getting and setting values =========================================================

/// The names of the typed Get/Set arguments in the FMI 3.0 headers.
const VALUE_ARGS: ValueArgs = ["valueReferences", "nValueReferences", "values", "nValues"];

/// A typed Get or Set of `n` values through the array view: arrays become their element
/// rows ([`Instance::expand`], which checks `n` against their sizes and refuses inner
/// element rows), then `body` runs on the scalar rows. `not_structural`: the type name under
/// which a structural parameter (UInt64) must be refused (Int32, which the core would
/// otherwise serve). Scalar lists (the step's hot path) pass through untouched.
#[inline(always)]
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

/// What serves one typed Get or Set (the same words for both): `elements(not_structural,
/// method)`, the core's `method` on the element rows ([`with_elements`]); `scalars(method)`,
/// the core's `method` on the value references as they are; `absent`, a type no variable
/// has (`nValueReferences = 0` is OK, any value reference is refused naming it and its
/// type).
macro_rules! serve {
    (elements($ns:expr, $method:ident), $f:expr, $label:literal) => {
        |inst, vr, v| with_elements(inst, $f, vr, v.len(), $ns, |i, e| i.$method(e, v))
    };
    (scalars($method:ident), $f:expr, $label:literal) => {
        |inst, vr, v| inst.$method(vr, v)
    };
    (absent, $f:expr, $label:literal) => {
        |inst, vr, _| inst.absent_type($f, $label, vr)
    };
}

/// The typed Get and Set exports, one row per FMI 3.0 type: the two C names, the C element
/// type, the two operations, the type's name, and what serves the Get and the Set
/// ([`serve!`]); the bodies are the component's `get_values` and `set_values`.
macro_rules! typed_values {
    ($(
        $(#[$doc:meta])*
        $get:ident / $set:ident, $t:ty, $fget:ident / $fset:ident, $label:literal,
        $sget:ident $(($($aget:tt)*))? / $sset:ident $(($($aset:tt)*))?;
    )*) => {$(
        #[doc = concat!("`", stringify!($get), "`.")]
        $(#[$doc])*
        ///
        /// # Safety
        /// `instance` is NULL or a live instance; `valueReferences` holds
        /// `nValueReferences` elements, `values` room for `nValues`.
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $t,
            nValues: usize,
        ) -> fmi3Status {
            let f = Function::$fget;
            guarded!(instance, f, |comp| {
                let (vr, v) = ((valueReferences, nValueReferences), (values, nValues));
                // SAFETY: forwarded contract.
                unsafe { get_values(comp, f, VALUE_ARGS, vr, v, serve!($sget $(($($aget)*))?, f, $label)) }
            })
        }

        #[doc = concat!("`", stringify!($set), "`.")]
        $(#[$doc])*
        ///
        /// # Safety
        /// `instance` is NULL or a live instance; `valueReferences` holds
        /// `nValueReferences` elements, `values` `nValues`.
        #[no_mangle]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $t,
            nValues: usize,
        ) -> fmi3Status {
            let f = Function::$fset;
            guarded!(instance, f, |comp| {
                let (vr, v) = ((valueReferences, nValueReferences), (values, nValues));
                // SAFETY: forwarded contract.
                unsafe { set_values(comp, f, VALUE_ARGS, vr, v, serve!($sset $(($($aset)*))?, f, $label)) }
            })
        }
    )*};
}

typed_values! {
    /// The Real variables of FMI 2.0 (arrays in row-major order), `time` and the event
    /// indicators. Set: NaN/inf refused; the whole array is checked before any value
    /// changes.
    fmi3GetFloat64 / fmi3SetFloat64, fmi3Float64, GetReal / SetReal, "Float64",
        elements(None, get_real) / elements(None, set_real);
    /// The Integer variables of FMI 2.0 but the structural parameters.
    fmi3GetInt32 / fmi3SetInt32, fmi3Int32, GetInteger / SetInteger, "Int32",
        elements(Some("Int32"), get_integer) / elements(Some("Int32"), set_integer);
    /// C `bool` values (on Set any nonzero byte is true).
    fmi3GetBoolean / fmi3SetBoolean, fmi3Boolean, GetBoolean / SetBoolean, "Boolean",
        elements(None, get_boolean) / elements(None, set_boolean);
    /// The structural parameters (the network grid); set in Configuration Mode.
    fmi3GetUInt64 / fmi3SetUInt64, fmi3UInt64, GetUInt64 / SetUInt64, "UInt64",
        scalars(get_uint64) / scalars(set_uint64);
    /// No Float32 variables.
    fmi3GetFloat32 / fmi3SetFloat32, fmi3Float32, GetFloat32 / SetFloat32, "Float32", absent / absent;
    /// No Int8 variables.
    fmi3GetInt8 / fmi3SetInt8, fmi3Int8, GetInt8 / SetInt8, "Int8", absent / absent;
    /// No UInt8 variables.
    fmi3GetUInt8 / fmi3SetUInt8, fmi3UInt8, GetUInt8 / SetUInt8, "UInt8", absent / absent;
    /// No Int16 variables.
    fmi3GetInt16 / fmi3SetInt16, fmi3Int16, GetInt16 / SetInt16, "Int16", absent / absent;
    /// No UInt16 variables.
    fmi3GetUInt16 / fmi3SetUInt16, fmi3UInt16, GetUInt16 / SetUInt16, "UInt16", absent / absent;
    /// No UInt32 variables.
    fmi3GetUInt32 / fmi3SetUInt32, fmi3UInt32, GetUInt32 / SetUInt32, "UInt32", absent / absent;
    /// No Int64 variables.
    fmi3GetInt64 / fmi3SetInt64, fmi3Int64, GetInt64 / SetInt64, "Int64", absent / absent;
    /// No String variables.
    fmi3GetString / fmi3SetString, fmi3String, GetString / SetString, "String", absent / absent;
}

/// The value references of a Get or Set of Binary or Clock, checked as the other typed
/// calls check theirs (for the message that refuses them).
///
/// # Safety
/// `vr` holds `n` elements.
unsafe fn value_references<'a>(
    inst: &Instance,
    f: Function,
    vr: *const fmi3ValueReference,
    n: usize,
) -> Outcome<&'a [u32]> {
    // SAFETY: forwarded contract.
    unsafe { array_in(inst, f, "valueReferences", vr, "nValueReferences", n) }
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
        let vr = unsafe { value_references(&comp.instance, f, valueReferences, nValueReferences) }?;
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
        let vr = unsafe { value_references(&comp.instance, f, valueReferences, nValueReferences) }?;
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
        let vr = unsafe { value_references(&comp.instance, f, valueReferences, nValueReferences) }?;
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
        let vr = unsafe { value_references(&comp.instance, f, valueReferences, nValueReferences) }?;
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

/// The capabilities not offered, one group per reason they are refused with: per row the
/// C name, the operation and the C arguments (none is read).
macro_rules! refused {
    ($($why:literal: $($(#[$doc:meta])* $name:ident / $f:ident ($($arg:ident: $t:ty),*);)*)*) => {$($(
        #[doc = concat!("`", stringify!($name), "`: refused, ", $why, ".")]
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
    )*)*};
}

refused! {
    "not supported by this FMU (providesPerElementDependencies is false in modelDescription.xml; the dependencies are in its ModelStructure)":
    fmi3GetNumberOfVariableDependencies / GetNumberOfVariableDependencies
        (_valueReference: fmi3ValueReference, _nDependencies: *mut usize);
    fmi3GetVariableDependencies / GetVariableDependencies (
        _dependent: fmi3ValueReference,
        _elementIndicesOfDependent: *mut usize,
        _independents: *mut fmi3ValueReference,
        _elementIndicesOfIndependents: *mut usize,
        _dependencyKinds: *mut fmi3DependencyKind,
        _nDependencies: usize
    );
    "not supported by this FMU (providesEvaluateDiscreteStates is false in modelDescription.xml)":
    fmi3EvaluateDiscreteStates / EvaluateDiscreteStates ();
    "not supported by this FMU (no ScheduledExecution interface)":
    /// (Scheduled Execution)
    fmi3ActivateModelPartition / ActivateModelPartition
        (_clockReference: fmi3ValueReference, _activationTime: fmi3Float64);
    "this FMU has no clocks":
    fmi3GetIntervalDecimal / GetIntervalDecimal
        (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _intervals: *mut fmi3Float64, _qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetIntervalFraction / GetIntervalFraction
        (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64, _qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetShiftDecimal / GetShiftDecimal
        (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _shifts: *mut fmi3Float64);
    fmi3GetShiftFraction / GetShiftFraction
        (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64);
    fmi3SetIntervalDecimal / SetIntervalDecimal
        (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _intervals: *const fmi3Float64);
    fmi3SetIntervalFraction / SetIntervalFraction
        (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64);
    fmi3SetShiftDecimal / SetShiftDecimal
        (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _shifts: *const fmi3Float64);
    fmi3SetShiftFraction / SetShiftFraction
        (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64);
}
