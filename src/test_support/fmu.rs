//! An owned FMU instance of a real model (through `fmi2Instantiate`, or of the toy model
//! through `instantiate_with`) with a recording logger, for the tests and the benches.
//! Every method is a thin wrapper around one exported C function.

use super::{instantiate, Recorder};
use crate::fmi2::types::*;
use crate::fmi2::*;
use servo_model::fmus::{FmuDescriptor, ModelEntry};
use servo_model::variables::{Causality, VarType};
use std::ptr::null_mut;

pub const OK: fmi2Status = fmi2Status::fmi2OK;
pub const WARNING: fmi2Status = fmi2Status::fmi2Warning;
pub const DISCARD: fmi2Status = fmi2Status::fmi2Discard;
pub const ERROR: fmi2Status = fmi2Status::fmi2Error;

/// The models under test: the four real ones and (for states the real models reach only
/// with effort) the toy model.
pub fn real_models() -> &'static [ModelEntry] {
    servo_model::fmus::MODELS
}

/// One live instance; freed on drop (unless already freed through [`Fmu::free`]).
pub struct Fmu {
    pub c: fmi2Component,
    pub rec: Box<Recorder>,
    pub entry: &'static ModelEntry,
    pub desc: FmuDescriptor,
    /// Time of the next step.
    pub t: f64,
    pub h: f64,
}

// SAFETY: an FMU instance may be used from any thread, one call at a time (FMI 2.0); the
// recorder is a Mutex.
unsafe impl Send for Fmu {}

impl Fmu {
    pub fn new(entry: &'static ModelEntry) -> Fmu {
        Fmu::named(entry, "inst")
    }

    pub fn named(entry: &'static ModelEntry, name: &str) -> Fmu {
        let rec = Box::<Recorder>::default();
        let c = instantiate(entry, name, &rec);
        assert!(!c.is_null(), "{}: {:?}", entry.model_identifier, rec.all());
        let desc = (entry.describe)();
        let h = desc.info.default_experiment.step_size;
        Fmu {
            c,
            rec,
            entry,
            desc,
            t: 0.0,
            h,
        }
    }

    pub fn id(&self) -> &'static str {
        self.entry.model_identifier
    }

    /// Value references of the variables with this type and causality.
    pub fn vrs(&self, ty: VarType, causality: Option<Causality>) -> Vec<u32> {
        self.desc
            .variables
            .iter()
            .filter(|v| v.var_type == ty && causality.map_or(true, |c| v.meta.causality == c))
            .map(|v| v.vr)
            .collect()
    }

    pub fn outputs(&self) -> Vec<u32> {
        self.vrs(VarType::Real, Some(Causality::Output))
    }

    /// The value reference of the variable called `name`.
    pub fn vr_of(&self, name: &str) -> u32 {
        self.desc
            .variables
            .iter()
            .find(|v| v.meta.name == name)
            .unwrap_or_else(|| panic!("{}: no variable {name}", self.id()))
            .vr
    }

    pub fn name_of(&self, vr: u32) -> &'static str {
        self.desc.variables[vr as usize].meta.name
    }

    pub fn setup(&mut self) -> fmi2Status {
        self.t = 0.0;
        // SAFETY: live instance.
        unsafe { fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0) }
    }
    pub fn enter(&mut self) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { fmi2EnterInitializationMode(self.c) }
    }
    pub fn exit(&mut self) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    pub fn reset(&mut self) -> fmi2Status {
        self.t = 0.0;
        // SAFETY: live instance.
        unsafe { fmi2Reset(self.c) }
    }
    pub fn terminate(&mut self) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { fmi2Terminate(self.c) }
    }

    /// Reset + setup + enter + exit; panics unless every call gives OK or Warning.
    pub fn init(&mut self) {
        let s = [self.reset(), self.setup(), self.enter(), self.exit()];
        assert!(
            s.iter().all(|&s| s <= WARNING),
            "{}: init {s:?}: {:?}",
            self.id(),
            self.rec.all()
        );
    }

    /// One step of `h` from the FMU's time (advances `self.t` unless the status is an error).
    pub fn step(&mut self, h: f64) -> fmi2Status {
        // SAFETY: live instance.
        let s = unsafe { fmi2DoStep(self.c, self.t, h, fmi2False) };
        if s <= WARNING {
            self.t += h;
        }
        s
    }

    pub fn get_real(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut v = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of nvr elements.
        let s = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    /// `fmi2GetReal` into a caller's buffer (no allocation; for the benches).
    pub fn get_real_into(&self, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: arrays of nvr elements.
        unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    pub fn real(&self, vr: u32) -> f64 {
        let (s, v) = self.get_real(&[vr]);
        assert!(s <= WARNING, "GetReal {vr}: {s:?} {:?}", self.rec.all());
        v[0]
    }
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: arrays of nvr elements.
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        // SAFETY: arrays of nvr elements.
        unsafe { fmi2SetInteger(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        // SAFETY: arrays of nvr elements.
        unsafe { fmi2SetBoolean(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    /// All Real outputs; panics if the read fails.
    pub fn output_values(&self) -> Vec<f64> {
        let vrs = self.outputs();
        let (s, v) = self.get_real(&vrs);
        assert!(
            s <= WARNING,
            "{}: GetReal {s:?} {:?}",
            self.id(),
            self.rec.all()
        );
        v
    }

    /// The names of non-finite Real outputs (empty: all finite).
    pub fn non_finite_outputs(&self) -> Vec<&'static str> {
        let vrs = self.outputs();
        let (_, v) = self.get_real(&vrs);
        vrs.iter()
            .zip(v)
            .filter(|(_, x)| !x.is_finite())
            .map(|(&r, _)| self.name_of(r))
            .collect()
    }

    pub fn terminated_flag(&self) -> Option<bool> {
        let mut b = -1;
        // SAFETY: live instance, writable out value.
        let s = unsafe { fmi2GetBooleanStatus(self.c, fmi2Terminated, &mut b) };
        (s == OK).then_some(b != 0)
    }

    pub fn last_successful_time(&self) -> Option<f64> {
        let mut t = f64::NAN;
        // SAFETY: live instance, writable out value.
        let s = unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut t) };
        (s == OK).then_some(t)
    }

    /// Reset, initialise and take `n` default steps: the instance is usable. Err explains.
    pub fn usable(&mut self, n: usize) -> Result<(), String> {
        let s = self.reset();
        if s != OK {
            return Err(format!("Reset gave {s:?}"));
        }
        let s = [self.setup(), self.enter(), self.exit()];
        if s.iter().any(|&s| s > WARNING) {
            return Err(format!(
                "init after Reset gave {s:?}: {:?}",
                self.rec.last()
            ));
        }
        for k in 0..n {
            let s = self.step(self.h);
            if s > WARNING {
                return Err(format!(
                    "step {k} after Reset gave {s:?}: {:?}",
                    self.rec.last()
                ));
            }
        }
        let bad = self.non_finite_outputs();
        if !bad.is_empty() {
            return Err(format!("non-finite outputs after Reset + run: {bad:?}"));
        }
        Ok(())
    }

    /// Frees the instance now.
    pub fn free(&mut self) {
        if !self.c.is_null() {
            // SAFETY: live instance, not used afterwards (c is cleared).
            unsafe { fmi2FreeInstance(self.c) };
            self.c = null_mut();
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        self.free();
    }
}
