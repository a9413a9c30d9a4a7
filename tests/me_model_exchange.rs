//! FMI 2.0 Model Exchange through the C ABI, on every FMU: the state machine (every call in
//! every state, against an independent copy of the standard's table), the life cycle,
//! derivatives against the Co-Simulation right-hand side, FMU states and their images,
//! reset, several instances on threads, and a barrier crossing ending the simulation.

mod common;

use common::*;
use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use servo_fmu::fmi_core::state::MachineState;
use servo_fmu::operations::Function;
use servo_model::fmus::{FmuDescriptor, ModelEntry, MODELS};
use std::ffi::{c_char, CString};
use std::ptr::{null, null_mut};

/// The variable with value reference `vr`.
fn var(d: &FmuDescriptor, vr: u32) -> &servo_model::fmus::VarDescription {
    d.variables
        .iter()
        .find(|v| v.vr == vr)
        .unwrap_or_else(|| panic!("no variable with value reference {vr}"))
}

/// The FMI 2.0 archives as shipped: a model with networks sized for its default grid
/// (the plant's states and three weights), the others as registered.
fn archives() -> &'static [&'static ModelEntry] {
    static A: std::sync::OnceLock<Vec<&'static ModelEntry>> = std::sync::OnceLock::new();
    A.get_or_init(|| {
        MODELS
            .iter()
            .map(|e| e.sized(servo_model::fmus::DEFAULT_GRID).unwrap_or(e))
            .collect()
    })
}

const OK: fmi2Status = fmi2Status::fmi2OK;
const WARNING: fmi2Status = fmi2Status::fmi2Warning;
const ERROR: fmi2Status = fmi2Status::fmi2Error;

/// One instance of `entry` instantiated with the given fmuType.
struct Inst {
    c: fmi2Component,
    rec: Box<Recorder>,
    desc: FmuDescriptor,
    entry: &'static ModelEntry,
}

// SAFETY: one call at a time per instance (FMI 2.0); the recorder is a Mutex.
unsafe impl Send for Inst {}

impl Inst {
    fn new(entry: &'static ModelEntry, ty: fmi2Type) -> Inst {
        let rec = Box::<Recorder>::default();
        let cb = callbacks(&rec);
        let name = CString::new("me").unwrap();
        let guid = guid_c(entry);
        // SAFETY: valid strings and callbacks; the recorder outlives the instance.
        let c = unsafe { fmi2Instantiate(name.as_ptr(), ty, guid.as_ptr(), null(), &cb, 0, 0) };
        assert!(!c.is_null(), "{}: {:?}", entry.model_identifier, rec.all());
        Inst {
            c,
            rec,
            desc: entry.describe_sized(),
            entry,
        }
    }
    fn me(entry: &'static ModelEntry) -> Inst {
        Inst::new(entry, fmi2ModelExchange)
    }
    fn id(&self) -> &'static str {
        self.entry.model_identifier
    }
    fn nx(&self) -> usize {
        self.desc.me.states.len()
    }
    fn nz(&self) -> usize {
        self.desc.me.event_indicators.len()
    }
    fn vr(&self, name: &str) -> u32 {
        self.desc
            .variables
            .iter()
            .find(|v| v.meta.name == name)
            .unwrap_or_else(|| panic!("{}: no {name}", self.id()))
            .vr
    }
    /// Inputs that make the model move (the plant at rest with u = 0 has derivative 0).
    fn excite(&mut self) {
        if self.id() == "HydraulicServo" {
            let (u, f) = (self.vr("u"), self.vr("F_load"));
            assert_eq!(self.set_real(&[u, f], &[0.05, 100.0]), OK);
        }
    }
    /// Setup, init, exit: EventMode (ME) or StepComplete (CS).
    fn init(&mut self) {
        self.excite();
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), OK);
            let s = fmi2ExitInitializationMode(self.c);
            assert!(
                s == OK || s == WARNING,
                "{}: {:?}",
                self.id(),
                self.rec.all()
            );
        }
    }
    /// Event iteration after initialization, then continuous-time mode.
    fn enter_ctm(&mut self) {
        let info = self.new_discrete_states();
        assert_eq!(info.terminateSimulation, 0, "{}", self.id());
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2EnterContinuousTimeMode(self.c) }, OK);
    }
    fn new_discrete_states(&mut self) -> fmi2EventInfo {
        let mut info = fmi2EventInfo::default();
        // SAFETY: live instance, writable struct.
        let s = unsafe { fmi2NewDiscreteStates(self.c, &mut info) };
        assert!(s == OK || s == WARNING, "{s:?} {:?}", self.rec.all());
        info
    }
    fn states(&self) -> Vec<f64> {
        let mut x = vec![0.0; self.nx()];
        // SAFETY: room for nx values.
        assert_eq!(
            unsafe { fmi2GetContinuousStates(self.c, x.as_mut_ptr(), x.len()) },
            OK
        );
        x
    }
    fn set_states(&mut self, x: &[f64]) -> fmi2Status {
        // SAFETY: nx values.
        unsafe { fmi2SetContinuousStates(self.c, x.as_ptr(), x.len()) }
    }
    fn derivatives(&self) -> Vec<f64> {
        let mut d = vec![0.0; self.nx()];
        // SAFETY: room for nx values.
        let s = unsafe { fmi2GetDerivatives(self.c, d.as_mut_ptr(), d.len()) };
        assert_eq!(s, OK, "{}: {:?}", self.id(), self.rec.all());
        d
    }
    fn indicators(&self) -> Vec<f64> {
        let mut z = vec![0.0; self.nz()];
        // SAFETY: room for nz values.
        let s = unsafe { fmi2GetEventIndicators(self.c, z.as_mut_ptr(), z.len()) };
        assert_eq!(s, OK, "{}: {:?}", self.id(), self.rec.all());
        z
    }
    fn set_time(&mut self, t: f64) {
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2SetTime(self.c, t) }, OK);
    }
    fn reals(&self, vr: &[u32]) -> Vec<f64> {
        let mut v = vec![0.0; vr.len()];
        // SAFETY: nvr values each.
        let s = unsafe { fmi2GetReal(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        assert!(s == OK || s == WARNING, "{s:?} {:?}", self.rec.all());
        v
    }
    fn set_real(&mut self, vr: &[u32], v: &[f64]) -> fmi2Status {
        // SAFETY: nvr values each.
        unsafe { fmi2SetReal(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    /// Explicit Euler in continuous-time mode from the current time, `n` steps of `h`,
    /// with event handling; returns the final time and whether the FMU asked to stop.
    fn euler(&mut self, t0: f64, h: f64, n: usize) -> (f64, bool) {
        let mut t = t0;
        let mut z_old = self.indicators();
        for _ in 0..n {
            let x = self.states();
            let d = self.derivatives();
            t += h;
            self.set_time(t);
            let x1: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a + h * b).collect();
            assert_eq!(self.set_states(&x1), OK);
            let (mut ev, mut term) = (0, 0);
            // SAFETY: live instance, writable flags.
            let s = unsafe { fmi2CompletedIntegratorStep(self.c, 1, &mut ev, &mut term) };
            assert_eq!(s, OK);
            let z = self.indicators();
            let crossed = z.iter().zip(&z_old).any(|(a, b)| (a > &0.0) != (b > &0.0));
            z_old = z;
            if crossed || ev != 0 {
                // SAFETY: live instance.
                assert_eq!(unsafe { fmi2EnterEventMode(self.c) }, OK);
                let info = self.new_discrete_states();
                if info.terminateSimulation != 0 {
                    return (t, true);
                }
                // SAFETY: live instance.
                assert_eq!(unsafe { fmi2EnterContinuousTimeMode(self.c) }, OK);
                z_old = self.indicators();
            }
        }
        (t, false)
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        // SAFETY: live or NULL.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

// ===== the state machine ==================================================================

/// The ME states the tests reach, in this order.
const STATES: [&str; 6] = [
    "Instantiated",
    "InitializationMode",
    "EventMode",
    "ContinuousTimeMode",
    "Terminated",
    "Error",
];

/// FMI 2.0 section 3.2.3, written out independently of the operation table (`src/operations.rs`): one character per
/// state of [`STATES`], X legal.
fn legal(f: &str) -> &'static str {
    match f {
        "fmi2SetDebugLogging"
        | "fmi2Reset"
        | "fmi2GetFMUstate"
        | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate"
        | "fmi2SerializedFMUstateSize"
        | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => "XXXXXX",
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => "X-----",
        "fmi2ExitInitializationMode" => "-X----",
        "fmi2Terminate" => "--XX--",
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" => "-XXXXX",
        "fmi2SetReal" => "XXXX--",
        "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" => "XXX---",
        "fmi2GetDirectionalDerivative" => "-XXXXX",
        "fmi2EnterEventMode" => "---X--",
        "fmi2NewDiscreteStates" | "fmi2EnterContinuousTimeMode" => "--X---",
        "fmi2CompletedIntegratorStep" | "fmi2SetContinuousStates" => "---X--",
        "fmi2SetTime" => "--XX--",
        "fmi2GetDerivatives" | "fmi2GetEventIndicators" | "fmi2GetContinuousStates" => "-XXXXX",
        "fmi2GetNominalsOfContinuousStates" => "XXXXXX",
        // Co-Simulation only
        "fmi2SetRealInputDerivatives"
        | "fmi2GetRealOutputDerivatives"
        | "fmi2DoStep"
        | "fmi2CancelStep"
        | "fmi2GetStatus"
        | "fmi2GetRealStatus"
        | "fmi2GetIntegerStatus"
        | "fmi2GetBooleanStatus"
        | "fmi2GetStringStatus" => "------",
        other => panic!("{other}"),
    }
}

fn me_state(name: &str) -> MachineState {
    match name {
        "Instantiated" => MachineState::Instantiated,
        "InitializationMode" => MachineState::InitializationMode,
        "EventMode" => MachineState::EventMode,
        "ContinuousTimeMode" => MachineState::ContinuousTimeMode,
        "Terminated" => MachineState::Terminated,
        _ => MachineState::Error,
    }
}

/// The functions that take an instance (all exports but these three).
fn instance_functions() -> impl Iterator<Item = &'static str> {
    EXPORTED_FUNCTIONS.iter().copied().filter(|f| {
        !matches!(
            *f,
            "fmi2Instantiate" | "fmi2GetVersion" | "fmi2GetTypesPlatform" | "fmi2FreeInstance"
        )
    })
}

#[test]
fn the_layers_me_table_is_the_standards() {
    for f in instance_functions() {
        let func: Function = *Function::ALL
            .iter()
            .find(|g| g.fmi2().name == f)
            .unwrap_or_else(|| panic!("{f} has no row"));
        for (i, s) in STATES.iter().enumerate() {
            assert_eq!(
                func.fmi2().me.contains(me_state(s)),
                legal(f).as_bytes()[i] == b'X',
                "{f} in {s}"
            );
        }
    }
}

/// Drives a fresh ME instance into `state`.
fn enter(inst: &mut Inst, state: &str) {
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2Reset(inst.c), OK);
        match state {
            "Instantiated" => {}
            "InitializationMode" => {
                assert_eq!(fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0), OK);
                assert_eq!(fmi2EnterInitializationMode(inst.c), OK);
            }
            _ => {
                inst.init();
                match state {
                    "EventMode" => {}
                    "ContinuousTimeMode" => inst.enter_ctm(),
                    "Terminated" => assert_eq!(fmi2Terminate(inst.c), OK),
                    _ => assert_eq!(fmi2SetTime(inst.c, f64::NAN), ERROR),
                }
            }
        }
    }
}

/// Calls `f` with harmless arguments (`nvr = 0`, state arrays of the right size).
fn call(inst: &mut Inst, f: &str, state: fmi2FMUstate, image: &[u8]) -> fmi2Status {
    let c = inst.c;
    let mut x = vec![0.0; inst.nx()];
    let x0 = vec![0.0; inst.nx()];
    let mut z = vec![0.0; inst.nz()];
    let (mut i, mut r, mut st) = (0i32, 0.0f64, OK);
    let mut sp: fmi2String = null();
    let mut slot: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    let mut info = fmi2EventInfo::default();
    let mut img = image.to_vec();
    // SAFETY: every pointer points to live memory with room for the announced counts.
    unsafe {
        match f {
            "fmi2SetDebugLogging" => fmi2SetDebugLogging(c, 1, 0, null()),
            "fmi2SetupExperiment" => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
            "fmi2Terminate" => fmi2Terminate(c),
            "fmi2Reset" => fmi2Reset(c),
            "fmi2GetReal" => fmi2GetReal(c, null(), 0, null_mut()),
            "fmi2GetInteger" => fmi2GetInteger(c, null(), 0, null_mut()),
            "fmi2GetBoolean" => fmi2GetBoolean(c, null(), 0, null_mut()),
            "fmi2GetString" => fmi2GetString(c, null(), 0, null_mut()),
            "fmi2SetReal" => fmi2SetReal(c, null(), 0, null()),
            "fmi2SetInteger" => fmi2SetInteger(c, null(), 0, null()),
            "fmi2SetBoolean" => fmi2SetBoolean(c, null(), 0, null()),
            "fmi2SetString" => fmi2SetString(c, null(), 0, null()),
            "fmi2GetFMUstate" => {
                let s = fmi2GetFMUstate(c, &mut slot);
                if !slot.is_null() {
                    fmi2FreeFMUstate(c, &mut slot);
                }
                s
            }
            "fmi2SetFMUstate" => fmi2SetFMUstate(c, state),
            "fmi2FreeFMUstate" => fmi2FreeFMUstate(c, &mut slot), // NULL slot: no-op
            "fmi2SerializedFMUstateSize" => fmi2SerializedFMUstateSize(c, state, &mut size),
            "fmi2SerializeFMUstate" => {
                fmi2SerializeFMUstate(c, state, img.as_mut_ptr() as *mut c_char, img.len())
            }
            "fmi2DeSerializeFMUstate" => {
                let s =
                    fmi2DeSerializeFMUstate(c, img.as_ptr() as *const c_char, img.len(), &mut slot);
                if !slot.is_null() {
                    fmi2FreeFMUstate(c, &mut slot);
                }
                s
            }
            "fmi2GetDirectionalDerivative" => {
                fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut())
            }
            "fmi2SetRealInputDerivatives" => {
                fmi2SetRealInputDerivatives(c, null(), 0, null(), null())
            }
            "fmi2GetRealOutputDerivatives" => {
                fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut())
            }
            "fmi2DoStep" => fmi2DoStep(c, 0.0, 1e-3, 0),
            "fmi2CancelStep" => fmi2CancelStep(c),
            "fmi2GetStatus" => fmi2GetStatus(c, fmi2DoStepStatus, &mut st),
            "fmi2GetRealStatus" => fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut r),
            "fmi2GetIntegerStatus" => fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut i),
            "fmi2GetBooleanStatus" => fmi2GetBooleanStatus(c, fmi2Terminated, &mut i),
            "fmi2GetStringStatus" => fmi2GetStringStatus(c, fmi2DoStepStatus, &mut sp),
            "fmi2EnterEventMode" => fmi2EnterEventMode(c),
            "fmi2NewDiscreteStates" => fmi2NewDiscreteStates(c, &mut info),
            "fmi2EnterContinuousTimeMode" => fmi2EnterContinuousTimeMode(c),
            "fmi2CompletedIntegratorStep" => {
                let mut e = 0;
                fmi2CompletedIntegratorStep(c, 1, &mut e, &mut i)
            }
            "fmi2SetTime" => fmi2SetTime(c, 0.0),
            "fmi2SetContinuousStates" => fmi2SetContinuousStates(c, x0.as_ptr(), x0.len()),
            "fmi2GetContinuousStates" => fmi2GetContinuousStates(c, x.as_mut_ptr(), x.len()),
            "fmi2GetDerivatives" => fmi2GetDerivatives(c, x.as_mut_ptr(), x.len()),
            "fmi2GetNominalsOfContinuousStates" => {
                fmi2GetNominalsOfContinuousStates(c, x.as_mut_ptr(), x.len())
            }
            "fmi2GetEventIndicators" => fmi2GetEventIndicators(c, z.as_mut_ptr(), z.len()),
            other => panic!("no call for {other}"),
        }
    }
}

#[test]
fn every_call_in_every_me_state() {
    let mut failures = Vec::new();
    let mut cases = 0;
    for &e in archives() {
        let mut inst = Inst::me(e);
        // a state and its image, taken in EventMode (valid in every state)
        inst.init();
        let mut state: fmi2FMUstate = null_mut();
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2GetFMUstate(inst.c, &mut state) }, OK);
        let mut size = 0;
        // SAFETY: live state.
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(inst.c, state, &mut size) },
            OK
        );
        let mut image = vec![0u8; size];
        // SAFETY: buffer of `size` bytes.
        assert_eq!(
            unsafe {
                fmi2SerializeFMUstate(inst.c, state, image.as_mut_ptr() as *mut c_char, size)
            },
            OK
        );
        let d = (e.describe)();
        let orders = (d.input_derivative_order, d.output_derivative_order);
        for f in instance_functions() {
            for (k, s) in STATES.iter().enumerate() {
                enter(&mut inst, s);
                inst.rec.clear();
                let status = call(&mut inst, f, state, &image);
                cases += 1;
                let is_legal = legal(f).as_bytes()[k] == b'X';
                let illegal_logged = inst.rec.contains("illegal call in state");
                // the derivative functions: not offered by some models (their metadata);
                // where offered they are Co-Simulation functions, illegal in every ME state
                let unsupported = match f {
                    "fmi2GetDirectionalDerivative" => !d.directional_derivatives,
                    "fmi2CancelStep" => true,
                    "fmi2SetRealInputDerivatives" => orders.0 == 0,
                    "fmi2GetRealOutputDerivatives" => orders.1 == 0,
                    _ => false,
                };
                let ok = if unsupported {
                    // capabilities not offered: fmi2Error in every state, as in CS
                    status == ERROR
                        && inst
                            .rec
                            .contains(&format!("{f}: not supported by this FMU"))
                } else if is_legal {
                    !illegal_logged
                        && (status <= WARNING
                            || (f == "fmi2ExitInitializationMode" && status == ERROR))
                } else {
                    let m = inst
                        .rec
                        .all()
                        .last()
                        .map(|r| r.message.clone())
                        .unwrap_or_default();
                    status == ERROR && m.starts_with(&format!("{f}: illegal call in state {s}"))
                };
                if !ok {
                    failures.push(format!(
                        "{} {f} in {s} (legal {is_legal}): {status:?} {:?}",
                        e.model_identifier,
                        inst.rec.all().last()
                    ));
                }
            }
        }
        // SAFETY: live state of this instance.
        unsafe { fmi2FreeFMUstate(inst.c, &mut state) };
    }
    assert!(
        failures.is_empty(),
        "{} of {cases}:\n{}",
        failures.len(),
        failures.join("\n")
    );
    println!("{cases} ME state cases");
}

#[test]
fn cs_instances_refuse_the_me_functions_and_me_instances_the_cs_ones() {
    for &e in archives() {
        let mut cs = Inst::new(e, fmi2CoSimulation);
        cs.init();
        cs.rec.clear();
        let mut d = vec![0.0; cs.nx()];
        // SAFETY: room for nx values.
        let s = unsafe { fmi2GetDerivatives(cs.c, d.as_mut_ptr(), d.len()) };
        assert_eq!(s, ERROR);
        assert!(
            cs.rec.contains("fmi2GetDerivatives: illegal call in state StepComplete: not a function of the interface this instance was instantiated for (fmi2CoSimulation)"),
            "{:?}",
            cs.rec.all()
        );
        let mut me = Inst::me(e);
        me.init();
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2DoStep(me.c, 0.0, 1e-3, 0) }, ERROR);
        assert!(me.rec.contains("fmi2DoStep: illegal call in state EventMode: not a function of the interface this instance was instantiated for (fmi2ModelExchange)"));
    }
}

// ===== life cycle, sizes, nominals ========================================================

#[test]
fn life_cycle_on_every_fmu() {
    for &e in archives() {
        let mut inst = Inst::me(e);
        assert!(inst.nx() > 0 && inst.nz() > 0, "{}", inst.id());
        inst.init();
        inst.enter_ctm();
        let x = inst.states();
        assert!(x.iter().all(|v| v.is_finite()), "{}", inst.id());
        let d = inst.derivatives();
        assert!(d.iter().all(|v| v.is_finite()), "{}", inst.id());
        let z = inst.indicators();
        assert!(z.iter().all(|v| v.is_finite()), "{}: {z:?}", inst.id());
        // nominals: positive, from the XML
        let mut n = vec![0.0; inst.nx()];
        // SAFETY: room for nx values.
        assert_eq!(
            unsafe { fmi2GetNominalsOfContinuousStates(inst.c, n.as_mut_ptr(), n.len()) },
            OK
        );
        for (k, s) in inst.desc.me.states.iter().enumerate() {
            assert_eq!(n[k], s.nominal);
            assert!(s.nominal > 0.0);
        }
        // the state variables read the same values as GetContinuousStates, the
        // derivative variables the same as GetDerivatives
        let svr: Vec<u32> = inst.desc.me.states.iter().map(|s| s.state_vr).collect();
        let dvr: Vec<u32> = inst
            .desc
            .me
            .states
            .iter()
            .map(|s| s.derivative_vr)
            .collect();
        assert_eq!(inst.reals(&svr), x, "{}", inst.id());
        assert_eq!(inst.reals(&dvr), d, "{}", inst.id());
        // wrong sizes are refused with the count in the message
        let mut short = vec![0.0; inst.nx() - 1];
        // SAFETY: room for nx - 1 values.
        let s = unsafe { fmi2GetDerivatives(inst.c, short.as_mut_ptr(), short.len()) };
        assert_eq!(s, ERROR);
        assert!(
            inst.rec.contains(&format!(
                "fmi2GetDerivatives: nx = {}, but this model has {} continuous states",
                inst.nx() - 1,
                inst.nx()
            )),
            "{:?}",
            inst.rec.all()
        );
        // SAFETY: live instance (Error state: Reset is legal).
        assert_eq!(unsafe { fmi2Reset(inst.c) }, OK);
        inst.init();
        inst.enter_ctm();
        // a NaN state is refused and names the state
        let mut bad = inst.states();
        bad[0] = f64::NAN;
        assert_eq!(inst.set_states(&bad), ERROR);
        let name = inst.desc.variables[inst.desc.me.states[0].state_vr as usize]
            .meta
            .name;
        assert!(
            inst.rec.contains(&format!("x[0] ({name}) = NaN")),
            "{:?}",
            inst.rec.all()
        );
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmi2Reset(inst.c), OK);
        }
        inst.init();
        inst.enter_ctm();
        let (t, stopped) = inst.euler(0.0, 1e-5, 20);
        assert!(!stopped, "{}: {:?}", inst.id(), inst.rec.all());
        assert!((t - 2e-4).abs() < 1e-12);
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmi2EnterEventMode(inst.c), OK);
            assert_eq!(fmi2Terminate(inst.c), OK);
        }
        let out: Vec<u32> = inst
            .desc
            .variables
            .iter()
            .filter(|v| {
                v.meta.causality == servo_model::variables::Causality::Output
                    && v.var_type == servo_model::variables::VarType::Real
            })
            .map(|v| v.vr)
            .collect();
        assert!(
            inst.reals(&out).iter().all(|v| v.is_finite()),
            "{}",
            inst.id()
        );
    }
}

// ===== derivatives = the Co-Simulation right-hand side =====================================

/// One CS step of h from the start (one internal RK4 step) moves the states by h times the
/// ME derivative, up to O(h^2 |f'| ) and rounding.
#[test]
fn derivatives_are_the_cs_right_hand_side() {
    for &e in archives() {
        let mut me = Inst::me(e);
        me.init();
        me.enter_ctm();
        let x0 = me.states();
        let d = me.derivatives();
        let svr: Vec<u32> = me.desc.me.states.iter().map(|s| s.state_vr).collect();
        let mut cs = Inst::new(e, fmi2CoSimulation);
        cs.init();
        assert_eq!(cs.reals(&svr), x0, "{}: same start state", me.id());
        let h = 1e-8;
        // SAFETY: live instance.
        let s = unsafe { fmi2DoStep(cs.c, 0.0, h, 0) };
        assert!(s <= WARNING, "{:?}", cs.rec.all());
        let x1 = cs.reals(&svr);
        // the derivative one Euler step later: RK4 differs from h f(x0) by about
        // h (f(x0 + h f) - f(x0))/2
        me.set_time(h);
        let xe: Vec<f64> = x0.iter().zip(&d).map(|(a, b)| a + h * b).collect();
        assert_eq!(me.set_states(&xe), OK);
        let d1 = me.derivatives();
        let mut checked = 0;
        for k in 0..x0.len() {
            let fd = (x1[k] - x0[k]) / h;
            // second-order term, relative 1e-6, and rounding of x (eps |x| / h)
            // (+ 1e-9 nominal per second for higher orders at a state at rest)
            let nominal = me.desc.me.states[k].nominal;
            let tol =
                (d1[k] - d[k]).abs() + 1e-6 * d[k].abs() + 4e-16 * x0[k].abs() / h + 1e-9 * nominal;
            assert!(
                (fd - d[k]).abs() <= tol,
                "{} state {k}: CS (x1 - x0)/h = {fd:e}, ME derivative {:e}",
                me.id(),
                d[k]
            );
            if d[k] != 0.0 {
                checked += 1;
            }
        }
        assert!(checked > 0, "{}: all derivatives zero", me.id());
    }
}

// ===== FMU states, serialization, reset ====================================================

#[test]
fn fmu_states_and_images_in_model_exchange() {
    for &e in archives() {
        let mut inst = Inst::me(e);
        inst.init();
        inst.enter_ctm();
        inst.euler(0.0, 1e-5, 5);
        let x = inst.states();
        let d = inst.derivatives();
        let mut s: fmi2FMUstate = null_mut();
        // SAFETY: live instance; slot.
        assert_eq!(unsafe { fmi2GetFMUstate(inst.c, &mut s) }, OK);
        let mut size = 0;
        // SAFETY: live state.
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(inst.c, s, &mut size) },
            OK
        );
        let mut image = vec![0u8; size];
        // SAFETY: `size` bytes.
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(inst.c, s, image.as_mut_ptr() as *mut c_char, size) },
            OK
        );
        inst.euler(5e-5, 1e-5, 5);
        assert_ne!(inst.states(), x);
        // SAFETY: live state.
        assert_eq!(unsafe { fmi2SetFMUstate(inst.c, s) }, OK);
        assert_eq!(inst.states(), x, "{}", inst.id());
        assert_eq!(inst.derivatives(), d);
        // still in continuous-time mode
        inst.set_time(5e-5);
        // a fresh ME instance restores the image
        let mut other = Inst::me(e);
        let mut s2: fmi2FMUstate = null_mut();
        // SAFETY: `size` bytes; slot.
        assert_eq!(
            unsafe {
                fmi2DeSerializeFMUstate(other.c, image.as_ptr() as *const c_char, size, &mut s2)
            },
            OK
        );
        // SAFETY: live state.
        assert_eq!(unsafe { fmi2SetFMUstate(other.c, s2) }, OK);
        assert_eq!(other.states(), x);
        assert_eq!(other.derivatives(), d);
        // a Co-Simulation instance refuses the ME state
        let cs = Inst::new(e, fmi2CoSimulation);
        let mut s3: fmi2FMUstate = null_mut();
        // SAFETY: `size` bytes; slot.
        unsafe {
            fmi2DeSerializeFMUstate(cs.c, image.as_ptr() as *const c_char, size, &mut s3);
        }
        if !s3.is_null() {
            // SAFETY: live state of `cs`.
            assert_eq!(unsafe { fmi2SetFMUstate(cs.c, s3) }, ERROR);
        }
        assert!(
            cs.rec.contains("fmi2ModelExchange") || cs.rec.contains("is not a state of"),
            "{:?}",
            cs.rec.all()
        );
        // SAFETY: live states.
        unsafe {
            fmi2FreeFMUstate(inst.c, &mut s);
            fmi2FreeFMUstate(other.c, &mut s2);
        }
        let _ = &mut other;
    }
}

#[test]
fn reset_returns_to_a_fresh_model_exchange_instance() {
    for &e in archives() {
        let mut inst = Inst::me(e);
        inst.init();
        inst.enter_ctm();
        let x0 = inst.states();
        let d0 = inst.derivatives();
        inst.euler(0.0, 1e-5, 10);
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2Reset(inst.c) }, OK);
        // Instantiated again, still a Model Exchange instance
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2SetTime(inst.c, 0.0) }, ERROR);
        assert!(inst
            .rec
            .contains("fmi2SetTime: illegal call in state Instantiated"));
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2Reset(inst.c) }, OK);
        inst.init();
        inst.enter_ctm();
        assert_eq!(inst.states(), x0);
        assert_eq!(inst.derivatives(), d0);
    }
}

// ===== threads ============================================================================

#[test]
fn instances_on_threads_give_the_same_numbers() {
    let run = |e: &'static ModelEntry| -> Vec<u64> {
        let mut inst = Inst::me(e);
        inst.init();
        inst.enter_ctm();
        inst.euler(0.0, 1e-5, 200);
        inst.states().iter().map(|v| v.to_bits()).collect()
    };
    let reference: Vec<Vec<u64>> = archives().iter().map(|&e| run(e)).collect();
    let handles: Vec<_> = (0..8)
        .map(|k| {
            let e = archives()[k % MODELS.len()];
            std::thread::spawn(move || (k % MODELS.len(), run(e)))
        })
        .collect();
    for h in handles {
        let (k, bits) = h.join().unwrap();
        assert_eq!(bits, reference[k], "{}", MODELS[k].model_identifier);
    }
}

// ===== barrier crossings ==================================================================

#[test]
fn a_barrier_crossing_ends_the_simulation_with_the_cs_message() {
    // the controller alone: a measured position far outside the barrier k_a1
    let e = *archives()
        .iter()
        .find(|e| e.model_identifier == "TvblfController")
        .unwrap();
    let mut inst = Inst::me(e);
    inst.init();
    inst.enter_ctm();
    let z = inst.indicators();
    assert!(
        z[1..7].iter().all(|&v| v > 0.0),
        "margins positive at the start: {z:?}"
    );
    // beyond the barrier k_a1 (the reference starts at 0), within the constraint k_b1
    let x = inst.vr("x_meas");
    let (ka1, kb1) = (
        inst.reals(&[inst.vr("ka1")])[0],
        inst.reals(&[inst.vr("kb1")])[0],
    );
    assert_eq!(inst.set_real(&[x], &[0.5 * (ka1 + kb1)]), OK);
    let z = inst.indicators();
    assert!(z[1] < 0.0 || z[2] < 0.0, "k_a1 -/+ z1 negative: {z:?}");
    // derivatives beyond the barrier: the controller is frozen (W' = 0)
    assert!(inst.derivatives().iter().all(|&v| v == 0.0));
    // SAFETY: live instance.
    assert_eq!(unsafe { fmi2EnterEventMode(inst.c) }, OK);
    let mut info = fmi2EventInfo::default();
    // SAFETY: live instance, writable struct.
    let s = unsafe { fmi2NewDiscreteStates(inst.c, &mut info) };
    assert_eq!(s, WARNING);
    assert_eq!(info.terminateSimulation, 1);
    assert!(
        inst.rec.contains("fmi2NewDiscreteStates: simulation ends at t = 0 s: barrier crossed at t = 0 s: |z1| >= k_a1"),
        "{:?}",
        inst.rec.all()
    );
    // Model Exchange's words: no fixed solver step, no held command
    assert!(!inst.rec.contains("solver step") && !inst.rec.contains("held"));
    let (mut ev, mut term) = (0, 0);
    // SAFETY: live instance (EventMode: CompletedIntegratorStep is illegal; Terminate is legal)
    assert_eq!(unsafe { fmi2Terminate(inst.c) }, OK);
    let _ = (&mut ev, &mut term);

    // the loop: states pushed beyond the barrier in continuous-time mode, then a step
    for id in ["ServoLoop", "PaperExample"] {
        let e = *archives()
            .iter()
            .find(|e| e.model_identifier == id)
            .unwrap();
        let mut inst = Inst::me(e);
        inst.init();
        inst.enter_ctm();
        let mut x = inst.states();
        let ka1 = inst.reals(&[inst.vr("ka1")])[0];
        let kb1 = inst.reals(&[inst.vr("kb1")])[0];
        let z1 = inst.reals(&[inst.vr("z1")])[0];
        // z1 to 1.05 k_a1 (beyond the barrier), x1 within k_b1
        x[0] += 1.05 * ka1 - z1;
        // (PaperExample starts with k_a1 = k_b1: there the constraint is reached first)
        let reason = if x[0].abs() < kb1 {
            "barrier crossed"
        } else {
            "state constraint crossed"
        };
        assert_eq!(inst.set_states(&x), OK);
        assert!(inst.indicators().iter().any(|&v| v < 0.0));
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2EnterEventMode(inst.c) }, OK);
        let info = inst.new_discrete_states();
        assert_eq!(info.terminateSimulation, 1, "{id}: {:?}", inst.rec.all());
        assert!(inst.rec.contains(reason), "{id}: {:?}", inst.rec.all());
        assert!(
            inst.rec
                .contains("the command follows the states continuously")
                && !inst.rec.contains("solver step")
                && !inst.rec.contains("held"),
            "{id}: {:?}",
            inst.rec.all()
        );
    }
}

/// The controller alone in Model Exchange, its measurement never moving while the
/// reference does: the barrier crossing says that it runs without a plant (as in
/// Co-Simulation).
#[test]
fn the_controller_alone_says_it_runs_without_a_plant() {
    let e = *archives()
        .iter()
        .find(|e| e.model_identifier == "TvblfController")
        .unwrap();
    let mut inst = Inst::me(e);
    inst.init();
    inst.enter_ctm();
    // Euler with the inputs held (x_meas = 0), an event at every sign change, until the
    // simulation ends
    let mut t = 0.0;
    let mut z0 = inst.indicators();
    let h = 1e-3;
    let mut ended = false;
    while t < 20.0 && !ended {
        let x = inst.states();
        let d = inst.derivatives();
        let x: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a + h * b).collect();
        t += h;
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2SetTime(inst.c, t) }, OK);
        assert_eq!(inst.set_states(&x), OK);
        let z = inst.indicators();
        if z.iter().zip(&z0).any(|(a, b)| (a > &0.0) != (b > &0.0)) {
            // SAFETY: live instance.
            assert_eq!(unsafe { fmi2EnterEventMode(inst.c) }, OK);
            let info = inst.new_discrete_states();
            ended = info.terminateSimulation == 1;
            if !ended {
                // SAFETY: live instance.
                assert_eq!(unsafe { fmi2EnterContinuousTimeMode(inst.c) }, OK);
            }
        }
        z0 = z;
    }
    assert!(ended, "still running at t = {t}: {:?}", inst.rec.all());
    assert!(
        inst.rec
            .contains("the controller is running without a plant"),
        "{:?}",
        inst.rec.all()
    );
}

/// A state constraint |x_i| < k_bi reached in Model Exchange: its margins k_bi -/+ x_i
/// are event indicators, and the event ends the simulation with the reason (never a
/// silent constraints_ok = 0).
#[test]
fn a_state_constraint_crossing_ends_the_simulation_with_the_reason() {
    for id in ["ServoLoop", "PaperExample", "TvblfController"] {
        let e = *archives()
            .iter()
            .find(|e| e.model_identifier == id)
            .unwrap();
        let mut inst = Inst::me(e);
        inst.init();
        inst.enter_ctm();
        let plant = PLANT_INDICATORS_OF(id);
        let z = inst.indicators();
        let kb3 = inst.reals(&[inst.vr("kb3")])[0];
        let margins = &z[plant + 13..plant + 19];
        assert!(margins.iter().all(|&v| v > 0.0), "{id}: {margins:?}");
        // a measured acceleration just beyond k_b3 with the barrier k_a3 still kept is not
        // reachable by setting one state; so move x3 beyond k_b3 and look at the indicator
        if id == "TvblfController" {
            let a = inst.vr("a_meas");
            assert_eq!(inst.set_real(&[a], &[1.01 * kb3]), OK);
        } else {
            let mut x = inst.states();
            let ka1 = inst.reals(&[inst.vr("kb1")])[0];
            x[0] = 1.0001 * ka1; // x1 just beyond k_b1 (and beyond the barrier k_a1 < k_b1)
            assert_eq!(inst.set_states(&x), OK);
        }
        let z = inst.indicators();
        assert!(
            z[plant + 13..plant + 19].iter().any(|&v| v < 0.0),
            "{id}: {z:?}"
        );
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2EnterEventMode(inst.c) }, OK);
        let info = inst.new_discrete_states();
        assert_eq!(info.terminateSimulation, 1, "{id}: {:?}", inst.rec.all());
        let which = if id == "TvblfController" { 3 } else { 1 };
        assert!(
            inst.rec.contains(&format!(
                "simulation ends at t = 0 s: state constraint crossed at t = 0 s: |x{which}| >= k_b{which}"
            )),
            "{id}: {:?}",
            inst.rec.all()
        );
    }
}

#[allow(non_snake_case)]
fn PLANT_INDICATORS_OF(id: &str) -> usize {
    if id == "TvblfController" {
        0
    } else {
        servo_model::fmus::me::PLANT_INDICATORS.len()
    }
}

#[test]
fn the_xml_declares_what_the_binary_does() {
    for &e in archives() {
        let inst = Inst::me(e);
        let d = &inst.desc;
        // every state has a derivative variable, listed once, in state order
        let mut seen = std::collections::HashSet::new();
        for s in &d.me.states {
            assert!(seen.insert(s.derivative_vr));
            assert!(var(d, s.derivative_vr).meta.name.starts_with("der("));
        }
        // inactive states say so
        let inactive =
            d.me.states
                .iter()
                .filter(|s| var(d, s.state_vr).meta.description.contains("derivative 0"))
                .count();
        assert!(inactive > 0, "{}", e.model_identifier);
        assert!(d.me.event_indicators.iter().all(|s| !s.is_empty()));
    }
}

// ===== directional derivatives ===========================================================

impl Inst {
    /// fmi2GetDirectionalDerivative: J seed for the unknowns `unknown`.
    fn directional(&self, unknown: &[u32], known: &[u32], seed: &[f64]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; unknown.len()];
        // SAFETY: the arrays hold the announced counts.
        let s = unsafe {
            fmi2GetDirectionalDerivative(
                self.c,
                unknown.as_ptr(),
                unknown.len(),
                known.as_ptr(),
                known.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        (s, out)
    }
    fn real_vrs(&self, causality: servo_model::variables::Causality) -> Vec<u32> {
        self.desc
            .variables
            .iter()
            .filter(|v| {
                v.var_type == servo_model::variables::VarType::Real && v.meta.causality == causality
            })
            .map(|v| v.vr)
            .collect()
    }
    /// The unknowns of the ME Jacobian: every state derivative, then every Real output.
    fn me_unknowns(&self) -> Vec<u32> {
        let mut u: Vec<u32> = self
            .desc
            .me
            .states
            .iter()
            .map(|s| s.derivative_vr)
            .collect();
        u.extend(self.real_vrs(servo_model::variables::Causality::Output));
        u
    }
    /// TvblfController alone: moves x_meas, v_meas, a_meas halfway towards z1 = z2 = z3 = 0
    /// (x1 - z1, then alpha1, then alpha2 at the new values).
    fn track_reference(&mut self) {
        for (input, target) in [("x_meas", "z1"), ("v_meas", "alpha1"), ("a_meas", "alpha2")] {
            let (i, o) = (self.vr(input), self.vr(target));
            let now = self.reals(&[i, o]);
            let goal = if target == "z1" {
                now[0] - now[1]
            } else {
                now[1]
            };
            assert_eq!(self.set_real(&[i], &[0.5 * (now[0] + goal)]), OK);
        }
    }
    /// The unknowns' values: derivatives, then the outputs (read after the change).
    fn unknown_values(&self) -> Vec<f64> {
        let mut v = self.derivatives();
        v.extend(self.reals(&self.real_vrs(servo_model::variables::Causality::Output)));
        v
    }
}

/// Compares a Jacobian column with the central difference (f(+h) - f(-h))/2h, whose error
/// is O(h^2) from the third derivative (a relative 1e-5 here, plus 1e-7 of the column's
/// size) and the rounding of f, about eps |f|/h (allowed 8 times).
fn assert_column_matches(
    id: &str,
    what: &str,
    ad: &[f64],
    (fp, fm, h): (&[f64], &[f64], f64),
    names: &[String],
) {
    let fd: Vec<f64> = fp
        .iter()
        .zip(fm)
        .map(|(p, m)| (p - m) / (2.0 * h))
        .collect();
    let scale = fd.iter().chain(ad).fold(0.0_f64, |m, v| m.max(v.abs()));
    for k in 0..ad.len() {
        let (a, f) = (ad[k], fd[k]);
        let rounding = 8.0 * f64::EPSILON * fp[k].abs().max(fm[k].abs()) / h;
        let tol = 1e-5 * f.abs().max(a.abs()) + 1e-7 * scale + rounding;
        assert!(
            (a - f).abs() <= tol,
            "{id}, {what}: d {} = {a:e} (dual numbers) vs {f:e} (central difference), tolerance {tol:e}",
            names[k]
        );
    }
}

/// The perturbation of an input for a central difference: 1e-6 of its size (of its
/// magnitude, or the typical size of its unit where it is near 0).
fn input_step(unit: Option<&str>, v0: f64) -> f64 {
    let typical = match unit {
        Some("Pa") => 1e6,
        Some("m3/s") => 1e-4,
        Some("m") => 1e-2,
        _ => 1.0,
    };
    1e-6 * v0.abs().max(typical)
}

/// The exact Jacobian (fmi2GetDirectionalDerivative, dual numbers) against central
/// differences of fmi2GetDerivatives and fmi2GetReal, at three points along an explicit
/// Euler trajectory of each FMU in Model Exchange: every state derivative and every Real
/// output with respect to each active state and each Real input (one column per call, as
/// a solver asks for them); a combined seed gives the combination of the columns.
#[test]
fn directional_derivatives_match_central_differences_along_a_trajectory() {
    use servo_model::variables::Causality;
    for &e in archives() {
        let mut inst = Inst::me(e);
        inst.init();
        inst.enter_ctm();
        let unknown = inst.me_unknowns();
        let names: Vec<String> = unknown
            .iter()
            .map(|&vr| var(&inst.desc, vr).meta.name.to_string())
            .collect();
        let inputs = inst.real_vrs(Causality::Input);
        let mut t = 0.0;
        for _point in 0..3 {
            // 0.04 s of explicit Euler; the controller alone has no plant: its measurement
            // inputs are moved halfway to where its errors vanish every 1e-3 s, so that it
            // stays inside its barriers
            for _ in 0..40 {
                let (t1, stop) = inst.euler(t, 1e-4, 10);
                assert!(!stop, "{}: {:?}", inst.id(), inst.rec.all().last());
                t = t1;
                if inst.id() == "TvblfController" {
                    inst.track_reference();
                }
            }
            let x = inst.states();
            // the active states: nonzero, or with a nonzero derivative (the inactive slots
            // of the fixed state vector are 0 with derivative 0)
            let d0 = inst.derivatives();
            let active: Vec<usize> = (0..x.len())
                .filter(|&k| x[k] != 0.0 || d0[k] != 0.0)
                .collect();
            assert!(active.len() >= 3, "{}: {active:?}", inst.id());
            for &k in &active {
                let s = &inst.desc.me.states[k];
                let h = 1e-6 * x[k].abs().max(s.nominal);
                let (st, ad) = inst.directional(&unknown, &[s.state_vr], &[1.0]);
                assert_eq!(st, OK, "{}: {:?}", inst.id(), inst.rec.all().last());
                let mut xp = x.clone();
                xp[k] = x[k] + h;
                assert_eq!(inst.set_states(&xp), OK);
                let fp = inst.unknown_values();
                xp[k] = x[k] - h;
                assert_eq!(inst.set_states(&xp), OK);
                let fm = inst.unknown_values();
                assert_eq!(inst.set_states(&x), OK);
                let what = format!("t = {t:.2} s, column state {k}");
                assert_column_matches(inst.id(), &what, &ad, (&fp, &fm, h), &names);
            }
            for &u in &inputs {
                let v0 = inst.reals(&[u])[0];
                let h = input_step(var(&inst.desc, u).meta.unit, v0);
                let (st, ad) = inst.directional(&unknown, &[u], &[1.0]);
                assert_eq!(st, OK, "{}: {:?}", inst.id(), inst.rec.all().last());
                assert_eq!(inst.set_real(&[u], &[v0 + h]), OK);
                let fp = inst.unknown_values();
                assert_eq!(inst.set_real(&[u], &[v0 - h]), OK);
                let fm = inst.unknown_values();
                assert_eq!(inst.set_real(&[u], &[v0]), OK);
                let name = var(&inst.desc, u).meta.name;
                let what = format!("t = {t:.2} s, column {name}");
                assert_column_matches(inst.id(), &what, &ad, (&fp, &fm, h), &names);
            }
            // linearity: a combined seed gives the combination of the columns
            let ks: Vec<u32> = active
                .iter()
                .take(2)
                .map(|&k| inst.desc.me.states[k].state_vr)
                .collect();
            let (_, a) = inst.directional(&unknown, &ks[..1], &[2.0]);
            let (_, b) = inst.directional(&unknown, &ks[1..2], &[-0.5]);
            let (_, ab) = inst.directional(&unknown, &ks, &[2.0, -0.5]);
            for ((x, y), z) in a.iter().zip(&b).zip(&ab) {
                let tol = 1e-12 * (x.abs() + y.abs());
                assert!((x + y - z).abs() <= tol, "{}: {x} + {y} vs {z}", inst.id());
            }
        }
    }
}

/// Co-Simulation: the Jacobian of the outputs with respect to the inputs at a communication
/// point against central differences of fmi2SetReal/fmi2GetReal (TvblfController feeds
/// its measurements through to u, z, alpha; the plant and the loops have no direct
/// feedthrough: 0, and their outputs do not move with an input either).
#[test]
fn co_simulation_directional_derivatives_are_the_output_jacobian() {
    use servo_model::variables::Causality;
    for &e in archives() {
        let mut inst = Inst::new(e, fmi2CoSimulation);
        inst.init();
        // SAFETY: live instance.
        assert_eq!(
            unsafe { fmi2DoStep(inst.c, 0.0, 0.01, 1) },
            OK,
            "{}",
            inst.id()
        );
        let outputs = inst.real_vrs(Causality::Output);
        let names: Vec<String> = outputs
            .iter()
            .map(|&vr| var(&inst.desc, vr).meta.name.to_string())
            .collect();
        let mut nonzero = 0;
        for &u in &inst.real_vrs(Causality::Input) {
            let v0 = inst.reals(&[u])[0];
            let h = input_step(var(&inst.desc, u).meta.unit, v0);
            let (st, ad) = inst.directional(&outputs, &[u], &[1.0]);
            assert_eq!(st, OK, "{}: {:?}", inst.id(), inst.rec.all().last());
            assert_eq!(inst.set_real(&[u], &[v0 + h]), OK);
            let fp = inst.reals(&outputs);
            assert_eq!(inst.set_real(&[u], &[v0 - h]), OK);
            let fm = inst.reals(&outputs);
            assert_eq!(inst.set_real(&[u], &[v0]), OK);
            let name = var(&inst.desc, u).meta.name;
            let what = format!("CS, column {name}");
            assert_column_matches(inst.id(), &what, &ad, (&fp, &fm, h), &names);
            nonzero += ad.iter().filter(|v| **v != 0.0).count();
        }
        let feedthrough = inst.id() == "TvblfController";
        assert_eq!(nonzero > 0, feedthrough, "{}", inst.id());
    }
}

/// Bad operands of fmi2GetDirectionalDerivative: errors naming the argument, the value
/// reference and the variable; after fmi2Reset the instance works again.
#[test]
fn directional_derivative_operands_are_checked() {
    use servo_model::variables::{Causality, VarType};
    for &e in archives() {
        let mut inst = Inst::me(e);
        inst.init();
        inst.enter_ctm();
        let out = inst.real_vrs(Causality::Output)[0];
        let par = inst
            .desc
            .variables
            .iter()
            .find(|v| v.meta.causality == Causality::Parameter && v.var_type == VarType::Real)
            .unwrap()
            .vr;
        let state = inst.desc.me.states[0].state_vr;
        let der = inst.desc.me.states[0].derivative_vr;
        // (unknowns, knowns, seeds, what the message must contain)
        type Case<'a> = (&'a [u32], &'a [u32], &'a [f64], &'a str);
        let cases: [Case; 5] = [
            (&[out], &[par], &[1.0], "vKnown_ref[0]"),
            (&[par], &[state], &[1.0], "vUnknown_ref[0]"),
            (
                &[der],
                &[999_999],
                &[1.0],
                "vKnown_ref[0] = 999999 is not a value reference",
            ),
            (&[der], &[state], &[f64::NAN], "dvKnown[0] = NaN"),
            (&[state], &[state], &[1.0], "vUnknown_ref[0]"),
        ];
        for (unknown, known, seed, msg) in cases {
            inst.rec.clear();
            let (st, _) = inst.directional(unknown, known, seed);
            assert_eq!(st, ERROR, "{}: {msg}", inst.id());
            assert!(
                inst.rec.contains("fmi2GetDirectionalDerivative") && inst.rec.contains(msg),
                "{}: {msg}: {:?}",
                inst.id(),
                inst.rec.all()
            );
        }
        // NULL arrays with counts > 0: refused, naming the argument (nothing is read or
        // written through them)
        let mut v = [0.0];
        let one = [1.0];
        // SAFETY: the NULL arrays are announced with counts > 0 on purpose; the others are
        // live and hold one element.
        let nulls = unsafe {
            [
                (
                    fmi2GetDirectionalDerivative(
                        inst.c,
                        null(),
                        1,
                        &state,
                        1,
                        one.as_ptr(),
                        v.as_mut_ptr(),
                    ),
                    "vUnknown_ref",
                ),
                (
                    fmi2GetDirectionalDerivative(
                        inst.c,
                        &der,
                        1,
                        null(),
                        1,
                        one.as_ptr(),
                        v.as_mut_ptr(),
                    ),
                    "vKnown_ref",
                ),
                (
                    fmi2GetDirectionalDerivative(
                        inst.c,
                        &der,
                        1,
                        &state,
                        1,
                        null(),
                        v.as_mut_ptr(),
                    ),
                    "dvKnown",
                ),
                (
                    fmi2GetDirectionalDerivative(
                        inst.c,
                        &der,
                        1,
                        &state,
                        1,
                        one.as_ptr(),
                        null_mut(),
                    ),
                    "dvUnknown",
                ),
            ]
        };
        for (st, arg) in nulls {
            assert_eq!(st, ERROR, "{}: NULL {arg}", inst.id());
            assert!(
                inst.rec.contains(&format!("argument {arg} is")),
                "{arg}: {:?}",
                inst.rec.all()
            );
        }
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2Reset(inst.c) }, OK);
        inst.init();
        inst.enter_ctm();
        let (st, v) = inst.directional(&[der], &[state], &[1.0]);
        assert_eq!(st, OK, "{}", inst.id());
        assert!(v[0].is_finite());
        // Co-Simulation: a state is not a known
        let mut cs = Inst::new(e, fmi2CoSimulation);
        cs.init();
        let (st, _) = cs.directional(&[out], &[state], &[1.0]);
        assert_eq!(st, ERROR);
        assert!(
            cs.rec.contains("the states are not knowns"),
            "{:?}",
            cs.rec.all()
        );
    }
}

// ===== archives sized for a network grid =================================================

/// The default archives of the models with networks list the plant's states and three
/// weights; one built for the 3 x 3 x 1 Gaussian grid lists 27 weights and integrates
/// them; a configuration with more nodes than the archive's state vector holds is refused
/// when initialization ends (and the full-grid FMI 3.0 token still lists every slot).
#[test]
fn sized_archives_list_the_states_of_their_grid() {
    for e in MODELS.iter().filter(|e| e.has_grid()) {
        let plant = if e.model_identifier == "TvblfController" {
            0
        } else {
            5
        };
        let inst = Inst::me(e.sized(servo_model::fmus::DEFAULT_GRID).unwrap());
        assert_eq!(inst.nx(), plant + 3);
        let g = inst.vr("net.grid1");
        // SAFETY: live instance, one value.
        assert_eq!(unsafe { fmi2SetInteger(inst.c, &g, 1, &3) }, OK);
        let b = inst.vr("net.gaussian");
        // SAFETY: live instance, one value.
        assert_eq!(unsafe { fmi2SetBoolean(inst.c, &b, 1, &1) }, OK);
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(inst.c), OK);
            assert_eq!(fmi2ExitInitializationMode(inst.c), ERROR);
        }
        assert!(
            inst.rec.contains("the networks have 3 nodes")
                && inst.rec.contains("holds 1 per network"),
            "{:?}",
            inst.rec.all()
        );

        let sized = e.sized([3, 3, 1]).unwrap();
        let mut inst = Inst::me(sized);
        assert_eq!(inst.nx(), plant + 27);
        assert_eq!(inst.id(), format!("{}_3x3x1", e.model_identifier));
        inst.init();
        inst.enter_ctm();
        let x0 = inst.states();
        assert_eq!(x0.len(), plant + 27);
        let (t, _) = inst.euler(0.0, 1e-5, 200);
        assert!(t > 0.0);
        let x = inst.states();
        // the Gaussian nodes adapt: more than one weight per network moves
        let moved = (0..27).filter(|&k| x[plant + k] != x0[plant + k]).count();
        assert!(moved > 3, "{}: {moved} weights moved", inst.id());

        let mut full = Inst::me(e);
        full.init();
        let mut x = vec![0.0; plant + 768];
        // SAFETY: room for the values.
        let s = unsafe { fmi2GetContinuousStates(full.c, x.as_mut_ptr(), x.len()) };
        assert_eq!(s, OK, "{:?}", full.rec.all());
    }
}

// ===== Jacobian of the initial unknowns ====================================================

/// In Initialization Mode (FMI 2.0 section 2.1.9) fmi2GetDirectionalDerivative gives the
/// Jacobian of the initial unknowns (the Real outputs; in Model Exchange also the states,
/// whose start values do not follow the inputs, and their derivatives) with respect to the
/// Real inputs, in both interfaces, equal to central differences of the values read in
/// Initialization Mode; a parameter or a state as known is refused with a Discard that
/// leaves the instance usable.
#[test]
fn directional_derivatives_in_initialization_mode_match_central_differences() {
    for &e in archives() {
        for ty in [fmi2ModelExchange, fmi2CoSimulation] {
            let mut inst = Inst::new(e, ty);
            inst.excite();
            // SAFETY: live instance.
            unsafe {
                assert_eq!(fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0), OK);
                assert_eq!(fmi2EnterInitializationMode(inst.c), OK);
            }
            let me = ty == fmi2ModelExchange;
            let mut unknown = inst.real_vrs(servo_model::variables::Causality::Output);
            if me {
                for s in &inst.desc.me.states {
                    unknown.push(s.derivative_vr);
                    unknown.push(s.state_vr);
                }
            }
            let names: Vec<String> = unknown
                .iter()
                .map(|&vr| var(&inst.desc, vr).meta.name.to_string())
                .collect();
            let what = format!("{} ({})", inst.id(), if me { "ME" } else { "CS" });
            for u in inst.real_vrs(servo_model::variables::Causality::Input) {
                let (s, ad) = inst.directional(&unknown, &[u], &[1.0]);
                assert_eq!(s, OK, "{what}: {:?}", inst.rec.all());
                let v0 = inst.reals(&[u])[0];
                let h = input_step(var(&inst.desc, u).meta.unit, v0);
                assert_eq!(inst.set_real(&[u], &[v0 + h]), OK);
                let fp = inst.reals(&unknown);
                assert_eq!(inst.set_real(&[u], &[v0 - h]), OK);
                let fm = inst.reals(&unknown);
                assert_eq!(inst.set_real(&[u], &[v0]), OK);
                let name = &var(&inst.desc, u).meta.name;
                assert_column_matches(&what, name, &ad, (&fp, &fm, h), &names);
            }
            // refused knowns: Discard, still in Initialization Mode
            let p = inst
                .desc
                .variables
                .iter()
                .find(|v| {
                    v.meta.causality == servo_model::variables::Causality::Parameter
                        && v.var_type == servo_model::variables::VarType::Real
                })
                .unwrap()
                .vr;
            let mut refused = vec![p];
            if me {
                refused.push(inst.desc.me.states[0].state_vr);
            }
            for k in refused {
                let (s, _) = inst.directional(&unknown[..1], &[k], &[1.0]);
                assert_eq!(s, fmi2Status::fmi2Discard, "{what}: {:?}", inst.rec.all());
            }
            // SAFETY: live instance: still usable
            let s = unsafe { fmi2ExitInitializationMode(inst.c) };
            assert!(s == OK || s == WARNING, "{what}: {:?}", inst.rec.all());
        }
    }
}

/// The same in FMI 3.0 (section 3.2.3: fmi3GetDirectionalDerivative in Initialization
/// Mode), Model Exchange and Co-Simulation: the Jacobian of the Real outputs with respect to
/// the Real inputs against central differences of fmi3GetFloat64 in Initialization Mode; a
/// parameter as known is a Discard.
#[test]
fn fmi3_directional_derivatives_in_initialization_mode_match_central_differences() {
    use servo_fmu::fmi3::types::*;
    use servo_fmu::fmi3::*;
    use servo_fmu::test_support::fmi3::{instantiate_cs, instantiate_me, Log3};
    use servo_model::variables::{Causality, VarType};
    for e in MODELS {
        let d = (e.describe)();
        let real = |c: Causality| -> Vec<u32> {
            d.variables
                .iter()
                .filter(|v| v.meta.causality == c && v.var_type == VarType::Real)
                .filter(|v| {
                    d.arrays.inner_element(v.vr).is_none() && d.arrays.array(v.vr).is_none()
                })
                .map(|v| v.vr)
                .collect()
        };
        let (inputs, outputs) = (real(Causality::Input), real(Causality::Output));
        let names: Vec<String> = outputs
            .iter()
            .map(|&vr| var(&d, vr).meta.name.to_string())
            .collect();
        for me in [true, false] {
            let log = Log3::default();
            let c = if me {
                instantiate_me(e, &log)
            } else {
                instantiate_cs(e, &log, false, false)
            };
            assert!(!c.is_null());
            let get = |vr: &[u32]| -> Vec<f64> {
                let mut v = vec![f64::NAN; vr.len()];
                // SAFETY: live instance; arrays of the announced sizes.
                let s =
                    unsafe { fmi3GetFloat64(c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), v.len()) };
                assert_eq!(s, fmi3Status::fmi3OK, "{:?}", log.all());
                v
            };
            let set = |vr: u32, x: f64| {
                // SAFETY: live instance; one value.
                let s = unsafe { fmi3SetFloat64(c, &vr, 1, &x, 1) };
                assert_eq!(s, fmi3Status::fmi3OK, "{:?}", log.all());
            };
            // SAFETY: live instance.
            let s = unsafe { fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0) };
            assert_eq!(s, fmi3Status::fmi3OK);
            if e.model_identifier == "HydraulicServo" {
                set(inputs[0], 0.05);
                set(inputs[1], 100.0);
            }
            let jd = |known: u32| -> (fmi3Status, Vec<f64>) {
                let mut out = vec![f64::NAN; outputs.len()];
                // SAFETY: live instance; arrays of the announced sizes.
                let s = unsafe {
                    fmi3GetDirectionalDerivative(
                        c,
                        outputs.as_ptr(),
                        outputs.len(),
                        &known,
                        1,
                        &1.0,
                        1,
                        out.as_mut_ptr(),
                        out.len(),
                    )
                };
                (s, out)
            };
            let what = format!(
                "{} FMI 3.0 ({})",
                e.model_identifier,
                if me { "ME" } else { "CS" }
            );
            for &u in &inputs {
                let (s, ad) = jd(u);
                assert_eq!(s, fmi3Status::fmi3OK, "{what}: {:?}", log.all());
                let v0 = get(&[u])[0];
                let h = input_step(var(&d, u).meta.unit, v0);
                set(u, v0 + h);
                let fp = get(&outputs);
                set(u, v0 - h);
                let fm = get(&outputs);
                set(u, v0);
                assert_column_matches(&what, var(&d, u).meta.name, &ad, (&fp, &fm, h), &names);
            }
            let p = real(Causality::Parameter)[0];
            assert_eq!(jd(p).0, fmi3Status::fmi3Discard, "{what}");
            // SAFETY: live instance, still usable; freed once.
            unsafe {
                let s = fmi3ExitInitializationMode(c);
                assert!(
                    s == fmi3Status::fmi3OK || s == fmi3Status::fmi3Warning,
                    "{what}: {:?}",
                    log.all()
                );
                fmi3FreeInstance(c);
            }
        }
    }
}
