//! A tiny first-order-lag model for testing the FMI layer without the real FMU models
//! (the one copy: the library's unit tests, the integration tests, the fuzz targets).
//!
//! ```text
//!   y' = (K * u_held - y) / T,  u_held = u_eff at the step start, u_eff = if enabled { u } else { 0 }
//!                               (explicit Euler, n_sub sub-steps, or steps of integrator.dt if > 0)
//!   e  = u_eff - y                                                  (direct feedthrough, lazy)
//!   |y| > y_max during a step  -> BarrierViolated (Discard), model left at the last sub-step
//!   y crossing 1 upwards       -> a ModelWarning (edge-triggered)
//!   |u| > 100 when computing e -> a ModelWarning from calculate_values
//!   h == PANIC_STEP            -> panics
//! ```
//! Input derivatives (orders 1, 2) make u a polynomial over the step, u_held then being its
//! value at each sub-step's start; the output derivative is y' = (K u_eff - y)/T.
//! `integrator.dt` is the toy's fixed internal step, announced through the typed hook
//! `Model::solver_step` under a name other than `solver.step`.

use serde::{Deserialize, Serialize};
use servo_model::model::{
    DefaultExperiment, DerivativeError, Model, ModelError, ModelInfo, ModelWarning, StepResult,
};
use servo_model::variables::{
    Access, Causality, Dependencies, Initial, VarMeta, Variability, Variable,
};

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Lag {
    pub u: f64,
    pub y: f64,
    pub e: f64,
    pub t_const: f64,
    pub k: f64,
    pub y0: f64,
    pub y_max: f64,
    pub high: bool,
    pub steps: i32,
    pub n_sub: i32,
    pub enabled: bool,
    pub n_calc: i32,
    /// `integrator.dt`: fixed internal step [s]; 0 = n_sub sub-steps per call.
    pub dt: f64,
    pub t: f64,
    pub t_ok: f64,
    /// u' and u'' set by `fmi2SetRealInputDerivatives` (0: u held).
    pub u_rates: [f64; 2],
}

impl Default for Lag {
    fn default() -> Self {
        Lag {
            u: 0.0,
            y: 0.0,
            e: 0.0,
            t_const: 0.5,
            k: 2.0,
            y0: 0.0,
            y_max: 10.0,
            high: false,
            steps: 0,
            n_sub: 4,
            enabled: true,
            n_calc: 0,
            dt: 0.0,
            t: 0.0,
            t_ok: 0.0,
            u_rates: [0.0; 2],
        }
    }
}

/// Value references of [`Lag`] (row indices of its table).
pub mod vr {
    pub const U: u32 = 0;
    pub const Y: u32 = 1;
    pub const E: u32 = 2;
    pub const T_CONST: u32 = 3;
    pub const K: u32 = 4;
    pub const Y0: u32 = 5;
    pub const Y_MAX: u32 = 6;
    pub const HIGH: u32 = 7;
    pub const STEPS: u32 = 8;
    pub const N_SUB: u32 = 9;
    pub const ENABLED: u32 = 10;
    pub const N_CALC: u32 = 11;
    pub const VERSION: u32 = 12;
    pub const DT: u32 = 13;
    pub const COUNT: u32 = 14;
}

const fn meta(
    name: &'static str,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
) -> VarMeta {
    VarMeta {
        causality,
        variability,
        initial,
        ..VarMeta::new(name, "test variable")
    }
}

static LAG_VARIABLES: [Variable<Lag>; 14] = [
    Variable {
        meta: meta("u", Causality::Input, Variability::Continuous, None),
        access: Access::Real {
            get: |m| m.u,
            set: Some(|m, v| m.u = v),
        },
    },
    Variable {
        meta: VarMeta {
            dependencies: Dependencies::None,
            ..meta("y", Causality::Output, Variability::Continuous, None)
        },
        access: Access::Real {
            get: |m| m.y,
            set: None,
        },
    },
    Variable {
        meta: VarMeta {
            dependencies: Dependencies::On(&["u"]),
            ..meta("e", Causality::Output, Variability::Continuous, None)
        },
        access: Access::Real {
            get: |m| m.e,
            set: None,
        },
    },
    Variable {
        meta: VarMeta {
            min: Some(1e-3),
            ..meta("T", Causality::Parameter, Variability::Fixed, None)
        },
        access: Access::Real {
            get: |m| m.t_const,
            set: Some(|m, v| m.t_const = v),
        },
    },
    Variable {
        meta: VarMeta {
            min: Some(0.0),
            max: Some(100.0),
            ..meta("K", Causality::Parameter, Variability::Tunable, None)
        },
        access: Access::Real {
            get: |m| m.k,
            set: Some(|m, v| m.k = v),
        },
    },
    Variable {
        meta: meta("y0", Causality::Parameter, Variability::Fixed, None),
        access: Access::Real {
            get: |m| m.y0,
            set: Some(|m, v| m.y0 = v),
        },
    },
    Variable {
        meta: VarMeta {
            min: Some(0.0),
            ..meta("y_max", Causality::Parameter, Variability::Tunable, None)
        },
        access: Access::Real {
            get: |m| m.y_max,
            set: Some(|m, v| m.y_max = v),
        },
    },
    Variable {
        meta: VarMeta {
            dependencies: Dependencies::None,
            ..meta("high", Causality::Output, Variability::Discrete, None)
        },
        access: Access::Boolean {
            get: |m| m.high,
            set: None,
        },
    },
    Variable {
        meta: VarMeta {
            dependencies: Dependencies::None,
            ..meta("steps", Causality::Output, Variability::Discrete, None)
        },
        access: Access::Integer {
            get: |m| m.steps,
            set: None,
        },
    },
    Variable {
        meta: VarMeta {
            min: Some(1.0),
            max: Some(1000.0),
            ..meta("n_sub", Causality::Parameter, Variability::Fixed, None)
        },
        access: Access::Integer {
            get: |m| m.n_sub,
            set: Some(|m, v| m.n_sub = v),
        },
    },
    Variable {
        meta: meta("enabled", Causality::Parameter, Variability::Tunable, None),
        access: Access::Boolean {
            get: |m| m.enabled,
            set: Some(|m, v| m.enabled = v),
        },
    },
    Variable {
        meta: meta(
            "n_calc",
            Causality::Local,
            Variability::Discrete,
            Some(Initial::Calculated),
        ),
        access: Access::Integer {
            get: |m| m.n_calc,
            set: None,
        },
    },
    Variable {
        meta: meta(
            "version",
            Causality::Output,
            Variability::Constant,
            Some(Initial::Exact),
        ),
        access: Access::Integer {
            get: |_| 7,
            set: Some(|_, _| {}),
        },
    },
    Variable {
        meta: VarMeta {
            min: Some(0.0),
            ..meta(
                "integrator.dt",
                Causality::Parameter,
                Variability::Fixed,
                None,
            )
        },
        access: Access::Real {
            get: |m| m.dt,
            set: Some(|m, v| m.dt = v),
        },
    },
];

/// A step size that makes the toy panic (to test that panics never cross the ABI).
pub const PANIC_STEP: f64 = 12345.0;

impl Lag {
    fn u_eff(&self) -> f64 {
        if self.enabled {
            self.u
        } else {
            0.0
        }
    }
}

impl Model for Lag {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "ToyLag",
        model_name: "ToyLag",
        description: "first-order lag for testing the FMI layer",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 0.01,
            tolerance: None,
        },
        documentation_html: "",
    };

    fn variables() -> &'static [Variable<Self>] {
        &LAG_VARIABLES
    }

    fn validate(&self) -> Result<(), ModelError> {
        servo_model::model::require(self.t_const >= 1e-3, "T", self.t_const, "T >= 1e-3")?;
        servo_model::model::require(
            (0.0..=100.0).contains(&self.k),
            "K",
            self.k,
            "0 <= K <= 100",
        )?;
        servo_model::model::require(self.y_max > 0.0, "y_max", self.y_max, "y_max > 0")?;
        servo_model::model::require(
            (1..=1000).contains(&self.n_sub),
            "n_sub",
            self.n_sub as f64,
            "1 <= n_sub <= 1000",
        )?;
        Ok(())
    }

    fn exit_initialization(&mut self, t0: f64) -> StepResult {
        self.validate()?;
        if self.y0.abs() >= self.y_max {
            return Err(ModelError::InfeasibleStart {
                t: t0,
                i: 1,
                z: self.y0,
                ka: self.y_max,
            });
        }
        self.y = self.y0;
        self.t = t0;
        self.t_ok = t0;
        self.high = self.y > 1.0;
        self.e = self.u_eff() - self.y;
        Ok(None)
    }

    fn do_step(&mut self, t: f64, h: f64) -> StepResult {
        if h == PANIC_STEP {
            panic!("toy model asked to panic");
        }
        let n = if self.dt > 0.0 {
            let n = (h / self.dt).ceil();
            if n > 1e9 {
                // a guard of last resort (the FMI layer refuses such steps before)
                return Err(ModelError::InvalidParameter {
                    name: "integrator.dt",
                    value: self.dt,
                    requirement: "at most 1e9 internal steps per call",
                });
            }
            n as i32
        } else {
            self.n_sub.max(1)
        };
        let dt = h / n as f64;
        let mut warning = None;
        // the input at the step's start, held over the step (like a controller's held u);
        // it does not depend on whether a Get refreshed e before
        let [r1, r2] = self.u_rates;
        for i in 0..n {
            let s = i as f64 * dt;
            let u_held = self.u_eff()
                + if self.enabled {
                    s * (r1 + 0.5 * s * r2)
                } else {
                    0.0
                };
            let y_next = self.y + dt * (self.k * u_held - self.y) / self.t_const;
            let t_next = t + (i + 1) as f64 * dt;
            if !y_next.is_finite() {
                return Err(ModelError::NonFinite {
                    t: t_next,
                    name: "y",
                    value: y_next,
                });
            }
            if y_next.abs() > self.y_max {
                return Err(ModelError::BarrierViolated {
                    t: t_next,
                    i: 1,
                    z: y_next,
                    ka: self.y_max,
                });
            }
            self.y = y_next;
            self.t_ok = t_next;
            self.steps += 1;
            let high = self.y > 1.0;
            if high && !self.high {
                warning = Some(ModelWarning::VolumeNearZero {
                    t: t_next,
                    chamber: 1,
                    volume: self.y,
                });
            }
            self.high = high;
        }
        self.t = t + h;
        self.t_ok = self.t;
        self.u += h * (r1 + 0.5 * h * r2);
        self.u_rates[0] = r1 + h * r2;
        self.e = self.u_eff() - self.y;
        Ok(warning)
    }

    fn calculate_values(&mut self) -> StepResult {
        self.n_calc += 1;
        self.e = self.u_eff() - self.y;
        if self.u.abs() > 100.0 {
            return Ok(Some(ModelWarning::PressureOutOfRange {
                t: self.t,
                name: "u",
                value: self.u,
                lo: -100.0,
                hi: 100.0,
            }));
        }
        Ok(None)
    }

    fn solver_step(&self) -> Option<f64> {
        (self.dt > 0.0).then_some(self.dt)
    }

    fn last_consistent_time(&self) -> f64 {
        self.t_ok
    }

    const INPUT_DERIVATIVE_ORDER: u32 = 2;
    const OUTPUT_DERIVATIVE_ORDER: u32 = 1;

    fn set_input_derivative(
        &mut self,
        row: usize,
        order: u32,
        value: f64,
    ) -> Result<(), DerivativeError> {
        match (row as u32, order) {
            (vr::U, 1 | 2) => {
                self.u_rates[order as usize - 1] = value;
                Ok(())
            }
            _ => Err(DerivativeError::NotAvailable("no such input derivative")),
        }
    }

    fn output_derivative(&self, row: usize, order: u32) -> Result<f64, DerivativeError> {
        match (row as u32, order) {
            (vr::Y, 1) => Ok((self.k * self.u_eff() - self.y) / self.t_const),
            _ => Err(DerivativeError::NotAvailable("only y has a derivative")),
        }
    }
}

/// No Model Exchange states (the defaults): a Model Exchange instance of `Lag` has zero
/// continuous states and event indicators.
impl servo_model::model::ModelExchange for Lag {}
