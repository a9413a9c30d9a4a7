//! Rules of the standards through the C ABI, on every model where they apply:
//! - FMI 3.0.2 section 2.3.2: `fmi3Get{VariableType}` in Instantiated returns the start
//!   values of modelDescription.xml (and leaves the instance usable);
//! - section 2.3.6: the structural parameters set in Configuration Mode read back there;
//! - sections 3.2.1 and 2.3.5: `fmi3SetFloat64` of a continuous-time state in
//!   Continuous-Time Mode, and in Event Mode (`reinit = false`), acts like
//!   `fmi3SetContinuousStates` for that element;
//! - FMI 2.0 (an interoperability choice, CasADi sets states this way): `fmi2SetReal` of a
//!   continuous state in Continuous-Time Mode acts like `fmi2SetContinuousStates` for it;
//!   in Event Mode it stays refused;
//! - section 2.3.1 (`loggingOn`): with `loggingOn = fmi3False` the FMU passes no event
//!   message, only the reasons of statuses worse than OK (the documented deviation: the
//!   same section requires those reasons; the Reference FMUs keep their errors).

mod common;

use common::*;
use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use servo_fmu::fmi3::types::*;
use servo_fmu::fmi3::*;
use servo_fmu::test_support::fmi3::{instantiate_cs, instantiate_cs_logging, instantiate_me, Log3};
use servo_model::fmus::{FmuDescriptor, ModelEntry, MODELS};
use servo_model::variables::{Value, VarType};
use std::ffi::CString;
use std::ptr::null;

const OK3: fmi3Status = fmi3Status::fmi3OK;
const ERROR3: fmi3Status = fmi3Status::fmi3Error;
const OK2: fmi2Status = fmi2Status::fmi2OK;
const ERROR2: fmi2Status = fmi2Status::fmi2Error;

fn entry(id: &str) -> &'static ModelEntry {
    MODELS
        .iter()
        .find(|e| e.model_identifier == id)
        .unwrap_or_else(|| panic!("no model {id}"))
}

/// The scalar rows of the FMI 3.0 view of type `t` with a start value (no array element,
/// no structural parameter).
fn scalars_with_start(d: &FmuDescriptor, t: VarType) -> Vec<(u32, Value)> {
    let l = &d.arrays;
    d.variables
        .iter()
        .filter(|v| v.var_type == t)
        .filter(|v| {
            l.array(v.vr).is_none() && l.inner_element(v.vr).is_none() && !l.is_structural(v.vr)
        })
        .filter_map(|v| v.start.map(|s| (v.vr, s)))
        .collect()
}

fn free3(c: fmi3Instance) {
    // SAFETY: a live instance, freed once.
    unsafe { fmi3FreeInstance(c) }
}

/// 3.0.2 section 2.3.2: Get of start values in Instantiated, every typed getter the models
/// have variables of, both interfaces; the instance is then still usable.
#[test]
fn typed_getters_return_the_start_values_in_instantiated() {
    let mut checked = 0;
    for e in MODELS {
        let d = (e.describe)();
        for me in [false, true] {
            let log = Log3::default();
            let c = if me {
                instantiate_me(e, &log)
            } else {
                instantiate_cs(e, &log, false, false)
            };
            let id = e.model_identifier;
            // Float64
            let reals = scalars_with_start(&d, VarType::Real);
            assert!(!reals.is_empty(), "{id}");
            let vr: Vec<u32> = reals.iter().map(|r| r.0).collect();
            let mut out = vec![f64::NAN; vr.len()];
            // SAFETY: live instance; the arrays hold their counts.
            let s =
                unsafe { fmi3GetFloat64(c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), out.len()) };
            assert_eq!(s, OK3, "{id}: {:?}", log.all());
            for ((r, start), got) in reals.iter().zip(&out) {
                let Value::Real(want) = start else { panic!() };
                assert_eq!(got.to_bits(), want.to_bits(), "{id} vr {r}");
            }
            checked += vr.len();
            // Int32
            let ints = scalars_with_start(&d, VarType::Integer);
            let vr: Vec<u32> = ints.iter().map(|r| r.0).collect();
            let mut out = vec![i32::MIN; vr.len()];
            // SAFETY: as above.
            let s = unsafe { fmi3GetInt32(c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), out.len()) };
            assert_eq!(s, OK3, "{id}: {:?}", log.all());
            for ((r, start), got) in ints.iter().zip(&out) {
                assert_eq!(Value::Integer(*got), *start, "{id} vr {r}");
            }
            checked += vr.len();
            // Boolean
            let bools = scalars_with_start(&d, VarType::Boolean);
            let vr: Vec<u32> = bools.iter().map(|r| r.0).collect();
            let mut out = vec![7u8; vr.len()];
            // SAFETY: as above.
            let s =
                unsafe { fmi3GetBoolean(c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), out.len()) };
            assert_eq!(s, OK3, "{id}: {:?}", log.all());
            for ((r, start), got) in bools.iter().zip(&out) {
                assert_eq!(Value::Boolean(*got != 0), *start, "{id} vr {r}");
            }
            checked += vr.len();
            // UInt64: the structural parameters
            let vr = d.arrays.structural.clone();
            let mut out = vec![u64::MAX; vr.len()];
            // SAFETY: as above.
            let s = unsafe { fmi3GetUInt64(c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), out.len()) };
            assert_eq!(s, OK3, "{id}: {:?}", log.all());
            for (r, got) in vr.iter().zip(&out) {
                let start = d
                    .variables
                    .iter()
                    .find(|v| v.vr == *r)
                    .and_then(|v| v.start);
                assert_eq!(start, Some(Value::Integer(*got as i32)), "{id} vr {r}");
            }
            checked += vr.len();
            assert!(log.errors_since(0).is_empty(), "{id}: {:?}", log.all());
            // still in Instantiated: initialization goes on
            // SAFETY: live instance.
            unsafe {
                assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK3);
                assert_eq!(fmi3ExitInitializationMode(c), OK3, "{id}: {:?}", log.all());
            }
            free3(c);
        }
    }
    assert!(checked > 100, "{checked} values checked");
}

/// 3.0.2 section 2.3.6 (and the reading of the operation table): what fmi3SetUInt64 set in
/// Configuration Mode reads back there with fmi3GetUInt64, and after
/// fmi3ExitConfigurationMode.
#[test]
fn structural_parameters_read_back_in_configuration_mode() {
    let mut models = 0;
    for e in MODELS {
        let d = (e.describe)();
        let vr = d.arrays.structural.clone();
        if vr.is_empty() {
            continue;
        }
        models += 1;
        let id = e.model_identifier;
        let log = Log3::default();
        let c = instantiate_cs(e, &log, false, false);
        let want: Vec<u64> = (0..vr.len() as u64).map(|k| 3 - k.min(2)).collect();
        let mut got = vec![0u64; vr.len()];
        // SAFETY: live instance; the arrays hold their counts.
        unsafe {
            assert_eq!(fmi3EnterConfigurationMode(c), OK3, "{id}: {:?}", log.all());
            assert_eq!(
                fmi3SetUInt64(c, vr.as_ptr(), vr.len(), want.as_ptr(), want.len()),
                OK3
            );
            let s = fmi3GetUInt64(c, vr.as_ptr(), vr.len(), got.as_mut_ptr(), got.len());
            assert_eq!(s, OK3, "{id}: {:?}", log.all());
            assert_eq!(got, want, "{id} in Configuration Mode");
            // a Float64 start value in Configuration Mode too
            let reals = scalars_with_start(&d, VarType::Real);
            let mut x = [f64::NAN];
            assert_eq!(fmi3GetFloat64(c, &reals[0].0, 1, x.as_mut_ptr(), 1), OK3);
            assert_eq!(Value::Real(x[0]), reals[0].1, "{id}");
            assert_eq!(fmi3ExitConfigurationMode(c), OK3, "{id}: {:?}", log.all());
            got.fill(0);
            assert_eq!(
                fmi3GetUInt64(c, vr.as_ptr(), vr.len(), got.as_mut_ptr(), got.len()),
                OK3
            );
            assert_eq!(got, want, "{id} in Instantiated");
        }
        assert!(log.errors_since(0).is_empty(), "{id}: {:?}", log.all());
        free3(c);
    }
    assert!(models >= 2, "{models} models with structural parameters");
}

/// Derivatives and states of an FMI 3.0 ME instance.
fn me3_vectors(c: fmi3Instance, nx: usize) -> (Vec<f64>, Vec<f64>) {
    let (mut x, mut dx) = (vec![f64::NAN; nx], vec![f64::NAN; nx]);
    // SAFETY: live instance; the arrays hold nx values.
    unsafe {
        assert_eq!(fmi3GetContinuousStates(c, x.as_mut_ptr(), nx), OK3);
        assert_eq!(
            fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), nx),
            OK3
        );
    }
    (x, dx)
}

/// An FMI 3.0 ME instance of HydraulicServo after initialization, moving (valve open), in
/// Event Mode or (`ctm`) Continuous-Time Mode; its number of states.
fn me3_moving(log: &Log3, ctm: bool) -> (fmi3Instance, usize, FmuDescriptor) {
    let e = entry("HydraulicServo");
    let d = (e.describe)();
    let c = instantiate_me(e, log);
    let u = d.variables.iter().find(|v| v.meta.name == "u").unwrap().vr;
    let mut nx = 0;
    let (mut b1, mut b2, mut b3, mut b4, mut b5, mut t) = (0, 0, 0, 0, 0, 0.0);
    // SAFETY: live instance; valid arguments.
    unsafe {
        assert_eq!(fmi3SetFloat64(c, &u, 1, &0.05, 1), OK3);
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK3);
        assert_eq!(fmi3ExitInitializationMode(c), OK3);
        assert_eq!(fmi3GetNumberOfContinuousStates(c, &mut nx), OK3);
        assert_eq!(
            fmi3UpdateDiscreteStates(c, &mut b1, &mut b2, &mut b3, &mut b4, &mut b5, &mut t),
            OK3
        );
        if ctm {
            assert_eq!(fmi3EnterContinuousTimeMode(c), OK3);
            assert_eq!(fmi3SetTime(c, 0.01), OK3);
        }
    }
    (c, nx, d)
}

/// 3.0.2 sections 3.2.1 and 2.3.5: fmi3SetFloat64 of continuous-time states in
/// Continuous-Time Mode and in Event Mode equals fmi3SetContinuousStates for them.
#[test]
fn fmi3_states_settable_by_value_reference() {
    for ctm in [true, false] {
        let (la, lb) = (Log3::default(), Log3::default());
        let (a, nx, d) = me3_moving(&la, ctm);
        let (b, _, _) = me3_moving(&lb, true);
        let (mut x, _) = me3_vectors(b, nx);
        // two states at once: the piston position and the chamber pressure P1
        let vr = [d.me.states[0].state_vr, d.me.states[2].state_vr];
        let v = [2e-3, x[2] * 1.25];
        x[0] = v[0];
        x[2] = v[1];
        // SAFETY: live instances; the arrays hold their counts.
        unsafe {
            assert_eq!(
                fmi3SetFloat64(a, vr.as_ptr(), 2, v.as_ptr(), 2),
                OK3,
                "{:?}",
                la.all()
            );
            if !ctm {
                assert_eq!(fmi3EnterContinuousTimeMode(a), OK3);
                assert_eq!(fmi3SetTime(a, 0.01), OK3);
            }
            assert_eq!(fmi3SetContinuousStates(b, x.as_ptr(), nx), OK3);
            let mut back = [0.0; 2];
            assert_eq!(fmi3GetFloat64(a, vr.as_ptr(), 2, back.as_mut_ptr(), 2), OK3);
            assert_eq!(back, v);
        }
        let (xa, da) = me3_vectors(a, nx);
        let (xb, db) = me3_vectors(b, nx);
        assert_eq!(xa, xb, "ctm {ctm}");
        assert_eq!(da, db, "ctm {ctm}");
        assert!(da.iter().any(|v| *v != 0.0));
        free3(a);
        free3(b);
    }
}

/// Co-Simulation with Event Mode (2.3.5 is a common state): a state set in Event Mode is
/// where the next step starts.
#[test]
fn fmi3_cs_state_set_in_event_mode_starts_the_next_step() {
    let e = entry("HydraulicServo");
    let d = (e.describe)();
    let x_vr = d.me.states[0].state_vr;
    let log = Log3::default();
    let c = instantiate_cs(e, &log, true, false);
    let (mut b1, mut b2, mut b3, mut b4, mut b5, mut t) = (0, 0, 0, 0, 0, 0.0);
    let mut x = [0.0];
    // SAFETY: live instance; valid arguments.
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK3);
        assert_eq!(fmi3ExitInitializationMode(c), OK3);
        assert_eq!(
            fmi3SetFloat64(c, &x_vr, 1, &1e-3, 1),
            OK3,
            "{:?}",
            log.all()
        );
        assert_eq!(
            fmi3UpdateDiscreteStates(c, &mut b1, &mut b2, &mut b3, &mut b4, &mut b5, &mut t),
            OK3
        );
        assert_eq!(fmi3EnterStepMode(c), OK3);
        assert_eq!(fmi3GetFloat64(c, &x_vr, 1, x.as_mut_ptr(), 1), OK3);
        assert_eq!(x[0], 1e-3);
        // in Step Mode a state is no input or tunable parameter (4.2.1): refused
        let from = log.len();
        assert_eq!(fmi3SetFloat64(c, &x_vr, 1, &2e-3, 1), ERROR3);
        assert!(log.errors_since(from)[0].contains("cannot be set in state StepMode"));
    }
    free3(c);
}

/// An FMI 2.0 ME instance of HydraulicServo after initialization, moving, in Event Mode or
/// Continuous-Time Mode.
struct Me2 {
    c: fmi2Component,
    rec: Box<Recorder>,
    nx: usize,
    d: FmuDescriptor,
}

impl Drop for Me2 {
    fn drop(&mut self) {
        // SAFETY: live instance, freed once.
        unsafe { fmi2FreeInstance(self.c) }
    }
}

impl Me2 {
    fn new(ctm: bool) -> Me2 {
        let e = entry("HydraulicServo");
        let d = (e.describe)();
        let rec = Box::<Recorder>::default();
        let cb = callbacks(&rec);
        let guid = guid_c(e);
        let name = CString::new("me2").unwrap();
        let u = d.variables.iter().find(|v| v.meta.name == "u").unwrap().vr;
        let mut info = fmi2EventInfo::default();
        // SAFETY: valid strings and callbacks (the recorder outlives the instance).
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2ModelExchange,
                guid.as_ptr(),
                null(),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        // SAFETY: live instance; valid arguments.
        unsafe {
            assert_eq!(fmi2SetReal(c, &u, 1, &0.05), OK2);
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK2);
            assert_eq!(fmi2EnterInitializationMode(c), OK2);
            assert_eq!(fmi2ExitInitializationMode(c), OK2);
            assert_eq!(fmi2NewDiscreteStates(c, &mut info), OK2);
            if ctm {
                assert_eq!(fmi2EnterContinuousTimeMode(c), OK2);
                assert_eq!(fmi2SetTime(c, 0.01), OK2);
            }
        }
        let nx = d.me.states.len();
        Me2 { c, rec, nx, d }
    }

    fn vectors(&self) -> (Vec<f64>, Vec<f64>) {
        let (mut x, mut dx) = (vec![f64::NAN; self.nx], vec![f64::NAN; self.nx]);
        // SAFETY: live instance; nx values.
        unsafe {
            assert_eq!(
                fmi2GetContinuousStates(self.c, x.as_mut_ptr(), self.nx),
                OK2
            );
            assert_eq!(fmi2GetDerivatives(self.c, dx.as_mut_ptr(), self.nx), OK2);
        }
        (x, dx)
    }
}

/// FMI 2.0: fmi2SetReal of continuous states in Continuous-Time Mode acts like
/// fmi2SetContinuousStates for those elements (CasADi's way of setting x); in Event Mode it
/// is still refused with the reason.
#[test]
fn fmi2_set_real_of_states_in_continuous_time_mode() {
    let a = Me2::new(true);
    let b = Me2::new(true);
    let (mut x, _) = b.vectors();
    let vr = [a.d.me.states[0].state_vr, a.d.me.states[2].state_vr];
    let v = [2e-3, x[2] * 1.25];
    x[0] = v[0];
    x[2] = v[1];
    let mut back = [0.0; 2];
    // SAFETY: live instances; the arrays hold their counts.
    unsafe {
        assert_eq!(
            fmi2SetReal(a.c, vr.as_ptr(), 2, v.as_ptr()),
            OK2,
            "{:?}",
            a.rec.all()
        );
        assert_eq!(fmi2SetContinuousStates(b.c, x.as_ptr(), b.nx), OK2);
        assert_eq!(fmi2GetReal(a.c, vr.as_ptr(), 2, back.as_mut_ptr()), OK2);
    }
    assert_eq!(back, v);
    let (xa, da) = a.vectors();
    let (xb, db) = b.vectors();
    assert_eq!(xa, xb);
    assert_eq!(da, db);
    assert!(da.iter().any(|v| *v != 0.0));
    // Event Mode: refused, the instance then in state Error
    let e = Me2::new(false);
    // SAFETY: live instance.
    assert_eq!(unsafe { fmi2SetReal(e.c, &vr[0], 1, &1e-3) }, ERROR2);
    assert!(
        e.rec.contains("cannot be set in state EventMode"),
        "{:?}",
        e.rec.all()
    );
}

/// 3.0.2 section 2.3.1: with loggingOn = fmi3False no event message reaches the logger;
/// the reasons of Warning and Error still do (documented deviation, `fmi3::logger`), until
/// fmi3SetDebugLogging switches their categories off. With loggingOn = fmi3True the events
/// are passed too.
#[test]
fn fmi3_logging_off_passes_only_the_reasons_of_bad_statuses() {
    let e = entry("HydraulicServo");
    let cat = CString::new("logNoSuchCategory").unwrap();
    let warn = CString::new("logStatusWarning").unwrap();
    for on in [false, true] {
        let log = Log3::default();
        let c = instantiate_cs_logging(e, &log, false, false, on);
        let count = |status: fmi3Status| {
            log.all()
                .iter()
                .filter(|r| r.status == status as i32)
                .count()
        };
        // SAFETY: live instance; one category name each.
        unsafe {
            // an unknown category: fmi3Warning with its reason
            assert_eq!(
                fmi3SetDebugLogging(c, 0, 1, [cat.as_ptr()].as_ptr()),
                fmi3Status::fmi3Warning
            );
            assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK3);
        }
        assert_eq!(count(fmi3Status::fmi3Warning), 1, "{:?}", log.all());
        let events = log
            .all()
            .iter()
            .filter(|r| r.category == "logEvents")
            .count();
        assert_eq!(events > 0, on, "{:?}", log.all());
        // an error is passed either way
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi3ExitConfigurationMode(c) }, ERROR3);
        assert_eq!(log.errors_since(0).len(), 1, "{:?}", log.all());
        // the importer switches the warnings off: the next one is silent
        // SAFETY: live instance; one category name each.
        unsafe {
            assert_eq!(fmi3Reset(c), OK3);
            assert_eq!(fmi3SetDebugLogging(c, 0, 1, [warn.as_ptr()].as_ptr()), OK3);
            assert_eq!(
                fmi3SetDebugLogging(c, 0, 1, [cat.as_ptr()].as_ptr()),
                fmi3Status::fmi3Warning
            );
        }
        assert_eq!(count(fmi3Status::fmi3Warning), 1, "{:?}", log.all());
        free3(c);
    }
}
