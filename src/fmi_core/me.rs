//! The Model Exchange face of the core: the 10 ME functions as methods of the one
//! [`Instance`] (same lifecycle, logging, snapshots, argument checks and value tables as
//! Co-Simulation; only the state table — the faces' Model Exchange column of
//! [`crate::operations`] — and these methods differ).
//!
//! - Time is set by the importer (`fmi2SetTime`), states by `fmi2SetContinuousStates`;
//!   both only mark the outputs stale (the next Get recomputes them once,
//!   [`servo_model::model::ModelExchange::me_update_outputs`]).
//! - `fmi2GetDerivatives` and `fmi2GetEventIndicators` evaluate the model's own right-hand
//!   side and indicators at the current time, states and inputs; they allocate nothing.
//! - `fmi2NewDiscreteStates` applies the model's event rules (the W3 floor) and, when the
//!   model reports a reason to stop (a barrier margin k_ai -/+ z_i reached zero, a chamber
//!   volume reached zero), sets `terminateSimulation = true` and logs the same reason that
//!   Co-Simulation logs with its Discard.

#![forbid(unsafe_code)]

use super::instance::Instance;
use super::layer::Interface;
use super::outcome::{Done, Outcome};
use super::state::MachineState;
use crate::operations::Function;
use servo_model::dyn_model::MAX_ME_STATES;
use servo_model::model::ModelError;

/// What `fmi2NewDiscreteStates` reports (`fmi2EventInfo` without the C types).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_of_continuous_states_changed: bool,
    pub values_of_continuous_states_changed: bool,
    pub next_event_time: Option<f64>,
}

impl Instance {
    /// Model Exchange of an archive sized for a network grid (an FMI 2.0 archive built for
    /// it; the FMI 3.0 entries have no fixed grid: their grid is structural): the
    /// configuration must fit the state vector the archive declares (its nodes per
    /// network).
    pub(super) fn check_state_capacity(&self, f: Function) -> Outcome<()> {
        if self.layer.interface != Interface::ModelExchange {
            return Ok(());
        }
        let Some(g) = self.model.me_grid() else {
            return Ok(());
        };
        let capacity = g.iter().product::<u32>() as usize;
        let needed = self.model.me_nodes_needed();
        if needed <= capacity {
            return Ok(());
        }
        Err(self.error(
            f,
            format_args!(
                "the networks have {needed} nodes (net.gaussian, net.grid1*net.grid2*net.grid3), but this archive's Model Exchange state vector holds {capacity} per network (grid {} x {} x {}); use the FMI 3.0 archive (its grid is structural) or an FMI 2.0 archive built for this grid (build-fmu --grid G1xG2xG3)",
                g[0], g[1], g[2]
            ),
        ))
    }

    /// Number of continuous states and of event indicators.
    pub fn me_sizes(&self) -> (usize, usize) {
        self.model.me_sizes()
    }

    fn sizes_match(
        &self,
        f: Function,
        what: &str,
        arg: &'static str,
        n: usize,
        expected: usize,
    ) -> Outcome<()> {
        if n == expected {
            Ok(())
        } else {
            Err(self.error(
                f,
                format_args!(
                    "{} = {n}, but this model has {expected} {what} (see modelDescription.xml)",
                    self.face.arg(arg)
                ),
            ))
        }
    }

    /// A model error during an ME evaluation: fmi2Error naming the function and time.
    fn model_failure(&self, f: Function, e: ModelError) -> super::outcome::Failure {
        self.error(f, format_args!("at t = {} s: {e}", self.time()))
    }

    pub fn enter_event_mode(&mut self) -> Outcome {
        let f = Function::EnterEventMode;
        self.call(f, |this| {
            if this.layer.interface == Interface::CoSimulation && !this.event_mode_used {
                return Err(this.error(
                    f,
                    format_args!(
                        "this instance was instantiated with eventModeUsed = false: Event Mode is not available"
                    ),
                ));
            }
            this.layer.machine = MachineState::EventMode;
            Ok(Done::Ok)
        })
    }

    /// `fmi3EnterStepMode` (Co-Simulation with Event Mode): from Event Mode back to
    /// stepping. After a request to terminate (which an importer should answer with
    /// fmi3Terminate; fmpy enters Step Mode first) a Warning: the next `fmi3DoStep` does not
    /// advance and repeats `terminateSimulation`.
    pub fn enter_step_mode(&mut self) -> Outcome {
        let f = Function::EnterStepMode;
        self.call(f, |this| {
            this.layer.machine = MachineState::StepComplete;
            if let Some(reason) = this.pending_stop.take() {
                // Event Mode left without fmi3UpdateDiscreteStates: the stop still holds
                this.layer.terminated = true;
                return Ok(this.warning(
                    f,
                    format_args!(
                        "the model stopped at t = {} s: {reason}; {} will not advance (terminateSimulation)",
                        this.layer.last_successful_time,
                        this.fname(Function::DoStep)
                    ),
                ));
            }
            if this.layer.terminated {
                return Ok(this.warning(
                    f,
                    format_args!(
                        "the simulation was asked to terminate at t = {} s (see the previous messages); {} will not advance, call {}",
                        this.layer.last_successful_time,
                        this.fname(Function::DoStep),
                        this.fname(Function::Terminate)
                    ),
                ));
            }
            Ok(Done::Ok)
        })
    }

    /// `fmi3GetNumberOfContinuousStates` / `fmi3GetNumberOfEventIndicators`.
    pub fn get_number_of(&mut self, f: Function, n: &mut usize) -> Outcome {
        self.call(f, |this| {
            let (_, indicators) = this.model.me_sizes();
            *n = if f == Function::GetNumberOfEventIndicators {
                indicators
            } else {
                this.state_segments().len()
            };
            Ok(Done::Ok)
        })
    }

    pub fn enter_continuous_time_mode(&mut self) -> Outcome {
        let f = Function::EnterContinuousTimeMode;
        self.call(f, |this| {
            this.layer.machine = MachineState::ContinuousTimeMode;
            Ok(Done::Ok)
        })
    }

    /// `fmi2NewDiscreteStates`: the model's event rules; a reason to stop ends the
    /// simulation (`terminate_simulation`, reason logged as a warning, instance usable:
    /// Terminate, Get and the FMU-state functions remain legal).
    pub fn new_discrete_states(&mut self, info: &mut EventInfo) -> Outcome {
        let f = Function::NewDiscreteStates;
        self.call(f, |this| {
            *info = EventInfo::default();
            if this.layer.interface == Interface::CoSimulation {
                // FMI 3.0 Co-Simulation Event Mode: no discrete states; after a step that
                // returned early at a model stop, the request to terminate
                if let Some(reason) = this.pending_stop.take() {
                    let t = this.time();
                    info.terminate_simulation = true;
                    this.layer.terminated = true;
                    this.layer.last_successful_time = t;
                    return Ok(this.warning(
                        f,
                        format_args!(
                            "simulation ends at t = {t} s: {reason} (terminateSimulation = true)"
                        ),
                    ));
                }
                info.terminate_simulation = this.layer.terminated;
                return Ok(Done::Ok);
            }
            let status = this.refresh(f)?;
            match this.model.me_event_update() {
                Ok(changed) => {
                    info.values_of_continuous_states_changed = changed;
                    if changed {
                        this.layer.dirty = true;
                    }
                    Ok(status)
                }
                Err(e) => {
                    let t = this.time();
                    info.terminate_simulation = true;
                    this.layer.terminated = true;
                    this.layer.last_successful_time = t;
                    let w = this.warning(
                        f,
                        format_args!(
                            "simulation ends at t = {t} s: {e} (terminateSimulation = true)"
                        ),
                    );
                    Ok(status.worst(w))
                }
            }
        })
    }

    /// `fmi2CompletedIntegratorStep`: nothing to do between steps (no step events); a
    /// simulation already asked to end keeps `terminate_simulation`.
    pub fn completed_integrator_step(
        &mut self,
        enter_event_mode: &mut bool,
        terminate_simulation: &mut bool,
    ) -> Outcome {
        let f = Function::CompletedIntegratorStep;
        self.call(f, |this| {
            *enter_event_mode = false;
            *terminate_simulation = this.layer.terminated;
            Ok(Done::Ok)
        })
    }

    pub fn set_time(&mut self, t: f64) -> Outcome {
        let f = Function::SetTime;
        self.call(f, |this| {
            if !t.is_finite() {
                return Err(this.error(f, format_args!("time = {t} is not finite")));
            }
            this.layer.clock = super::clock::Clock::new(t);
            this.model.me_set_time(t);
            this.layer.dirty = true;
            Ok(Done::Ok)
        })
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Outcome {
        let f = Function::SetContinuousStates;
        self.call(f, |this| {
            let (n, _) = this.model.me_sizes();
            let seg = this.state_segments();
            this.sizes_match(f, "continuous states", "nx", x.len(), seg.len())?;
            if let Some(i) = x.iter().position(|v| !v.is_finite()) {
                let name = this.state_name(i);
                return Err(this.error(
                    f,
                    format_args!(
                        "x[{i}] ({name}) = {} is not a finite number; nothing was set",
                        x[i]
                    ),
                ));
            }
            if seg.is_all(n) {
                this.model.me_set_states(x);
            } else {
                // the listed states into the full vector (the others keep their values)
                let mut full = this.full_states(n);
                this.model.me_get_states(&mut full);
                seg.scatter(x, &mut full);
                this.model.me_set_states(&full);
                this.me_scratch = full;
            }
            this.layer.dirty = true;
            Ok(Done::Ok)
        })
    }

    /// The scratch vector of the full state vector (`n` values; allocated at
    /// instantiation, so nothing is allocated here). Put it back into `me_scratch` after use.
    fn full_states(&mut self, n: usize) -> Vec<f64> {
        let mut v = std::mem::take(&mut self.me_scratch);
        v.resize(n, 0.0);
        v
    }

    /// Name of listed continuous state `i` (for messages).
    fn state_name(&self, i: usize) -> &'static str {
        let Some(i) = self.state_segments().full_index(i) else {
            return "?";
        };
        self.model
            .me_variables()
            .iter()
            .find(
                |v| matches!(v.kind, servo_model::model::MeKind::State { index, .. } if index == i),
            )
            .map_or("?", |v| v.meta.name)
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Outcome {
        let f = Function::GetDerivatives;
        self.call(f, |this| {
            // a loaded FMU state may carry a configuration beyond this archive's states
            this.check_state_capacity(f)?;
            let (n, _) = this.model.me_sizes();
            let seg = this.state_segments();
            this.sizes_match(f, "continuous states", "nx", dx.len(), seg.len())?;
            let r = if seg.is_all(n) {
                this.model.me_derivatives(dx)
            } else {
                let mut full = this.full_states(n);
                let r = this.model.me_derivatives(&mut full);
                seg.gather(&full, dx);
                this.me_scratch = full;
                r
            };
            match r {
                Ok(()) => Ok(Done::Ok),
                Err(e) => Err(this.model_failure(f, e)),
            }
        })
    }

    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> Outcome {
        let f = Function::GetEventIndicators;
        self.call(f, |this| {
            let (_, m) = this.model.me_sizes();
            this.sizes_match(f, "event indicators", "ni", z.len(), m)?;
            match this.model.me_event_indicators(z) {
                Ok(()) => Ok(Done::Ok),
                Err(e) => Err(this.model_failure(f, e)),
            }
        })
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Outcome {
        let f = Function::GetContinuousStates;
        self.call(f, |this| {
            let (n, _) = this.model.me_sizes();
            let seg = this.state_segments();
            this.sizes_match(f, "continuous states", "nx", x.len(), seg.len())?;
            if seg.is_all(n) {
                this.model.me_get_states(x);
            } else {
                let mut full = this.full_states(n);
                this.model.me_get_states(&mut full);
                seg.gather(&full, x);
                this.me_scratch = full;
            }
            Ok(Done::Ok)
        })
    }

    pub fn get_nominals_of_continuous_states(&mut self, x: &mut [f64]) -> Outcome {
        let f = Function::GetNominalsOfContinuousStates;
        self.call(f, |this| {
            let (n, _) = this.model.me_sizes();
            let seg = this.state_segments();
            this.sizes_match(f, "continuous states", "nx", x.len(), seg.len())?;
            let mut full = [1.0; MAX_ME_STATES];
            let full = &mut full[..n];
            for v in this.model.me_variables() {
                if let servo_model::model::MeKind::State { index, nominal } = v.kind {
                    if let Some(slot) = full.get_mut(index) {
                        *slot = nominal;
                    }
                }
            }
            seg.gather(full, x);
            Ok(Done::Ok)
        })
    }
}
