//! The worked example of docs/architecture.md ("How to add a fifth model"): a
//! mass-spring-damper written against the model layer only, the way the four FMU models
//! are. Three tests take it through the same path as they do:
//!
//! - servo-model/tests/fifth_model.rs: the model layer (variable table, validation, steps);
//! - tests/fifth_model.rs (the FMI crate): instantiated and stepped through the C ABI;
//! - build-fmu/tests/fifth_model.rs: its modelDescription.xml generated and validated.
//!
//! ```text
//!   m x'' = F - k x - c x'        (explicit RK4 at `solver.step`, F held over a step)
//! ```

use serde::{Deserialize, Serialize};
use servo_model::model::{
    require, DefaultExperiment, Model, ModelError, ModelExchange, ModelInfo, StepResult,
};
use servo_model::variables::{Access, Causality, Dependencies, VarMeta, Variability, Variable};

/// Step 1: the model's state, parameters, inputs and outputs in one plain struct;
/// `Default` gives the instance right after instantiation (every start value).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Spring {
    pub force: f64,
    pub x: f64,
    pub v: f64,
    pub m: f64,
    pub k: f64,
    pub c: f64,
    pub x_start: f64,
    pub step: f64,
    pub t: f64,
}

impl Default for Spring {
    fn default() -> Self {
        Spring {
            force: 0.0,
            x: 0.01,
            v: 0.0,
            m: 1.0,
            k: 100.0,
            c: 2.0,
            x_start: 0.01,
            step: 1e-3,
            t: 0.0,
        }
    }
}

/// A parameter row: name, unit, lower bound, getter and setter.
const fn param(
    name: &'static str,
    unit: &'static str,
    min: f64,
    get: fn(&Spring) -> f64,
    set: fn(&mut Spring, f64),
) -> Variable<Spring> {
    Variable {
        meta: VarMeta {
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            unit: Some(unit),
            min: Some(min),
            ..VarMeta::new(name, "a parameter of m x'' = F - k x - c x'")
        },
        access: Access::Real {
            get,
            set: Some(set),
        },
    }
}

/// Step 2: the variable table, the one source of Get/Set, the XML and the tests (the value
/// reference of a variable is its row).
static VARIABLES: [Variable<Spring>; 8] = [
    Variable {
        meta: VarMeta {
            causality: Causality::Input,
            unit: Some("N"),
            ..VarMeta::new("F", "force on the mass, positive along x")
        },
        access: Access::Real {
            get: |s| s.force,
            set: Some(|s, v| s.force = v),
        },
    },
    Variable {
        meta: VarMeta {
            causality: Causality::Output,
            unit: Some("m"),
            dependencies: Dependencies::None,
            ..VarMeta::new("x", "position")
        },
        access: Access::Real {
            get: |s| s.x,
            set: None,
        },
    },
    Variable {
        meta: VarMeta {
            causality: Causality::Output,
            unit: Some("m/s"),
            dependencies: Dependencies::None,
            ..VarMeta::new("v", "velocity")
        },
        access: Access::Real {
            get: |s| s.v,
            set: None,
        },
    },
    param("m", "kg", 1e-6, |s| s.m, |s, v| s.m = v),
    param("k", "N/m", 0.0, |s| s.k, |s, v| s.k = v),
    param("c", "N.s/m", 0.0, |s| s.c, |s, v| s.c = v),
    param("x_start", "m", -1.0, |s| s.x_start, |s, v| s.x_start = v),
    param("solver.step", "s", 1e-7, |s| s.step, |s, v| s.step = v),
];

impl Spring {
    /// m x'' = F - k x - c x' as a first-order system.
    fn rhs(&self, x: f64, v: f64) -> (f64, f64) {
        (v, (self.force - self.k * x - self.c * v) / self.m)
    }

    /// One classical RK4 step of length `h`.
    fn rk4(&mut self, h: f64) {
        let (x, v) = (self.x, self.v);
        let k1 = self.rhs(x, v);
        let k2 = self.rhs(x + 0.5 * h * k1.0, v + 0.5 * h * k1.1);
        let k3 = self.rhs(x + 0.5 * h * k2.0, v + 0.5 * h * k2.1);
        let k4 = self.rhs(x + h * k3.0, v + h * k3.1);
        self.x += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        self.v += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
    }
}

/// Step 3: the model's behaviour, with no FMI in it.
impl Model for Spring {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Spring",
        model_name: "Spring",
        description: "mass-spring-damper: the worked example of docs/architecture.md",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 2.0,
            step_size: 0.01,
            tolerance: None,
        },
        documentation_html: "<p>m x'' = F - k x - c x'</p>",
    };

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }

    fn validate(&self) -> Result<(), ModelError> {
        require(
            self.m > 0.0 && self.m.is_finite(),
            "m",
            self.m,
            "0 < m < inf",
        )?;
        require(self.step > 0.0, "solver.step", self.step, "0 < solver.step")
    }

    fn exit_initialization(&mut self, t0: f64) -> StepResult {
        self.validate()?;
        (self.t, self.x, self.v) = (t0, self.x_start, 0.0);
        Ok(None)
    }

    fn do_step(&mut self, t: f64, h: f64) -> StepResult {
        let n = (h / self.step).ceil().max(1.0) as usize;
        for _ in 0..n {
            self.rk4(h / n as f64);
        }
        self.t = t + h;
        Ok(None)
    }

    fn solver_step(&self) -> Option<f64> {
        Some(self.step)
    }

    fn last_consistent_time(&self) -> f64 {
        self.t
    }
}

/// Co-Simulation only: the Model Exchange hooks keep their defaults (no states).
impl ModelExchange for Spring {}
