//! FMI 2.0 Model Exchange through the C ABI, on every FMU: the state machine (every call in
//! every state, against an independent copy of the standard's table), the life cycle,
//! derivatives against the Co-Simulation right-hand side, FMU states and their images,
//! reset, several instances on threads, and a barrier crossing ending the simulation.

mod jacobians;
mod life;
mod states;
mod stops;

#[path = "../common/mod.rs"]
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
