//! A toy model with one variable of each kind the exporter handles, for the tests.
#![allow(dead_code)]

use serde::{Deserialize, Serialize};
use servo_model::fmus::{describe, FmuDescriptor};
use servo_model::model::{DefaultExperiment, Model, ModelError, ModelInfo, StepResult};
use servo_model::variables::{
    Access, Causality as C, Dependencies, Initial, VarMeta, Variability as V, Variable,
};
use std::path::PathBuf;

/// y = k u, x' = y, with a few extra variables.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Toy {
    pub u: f64,
    pub d: f64,
    pub k: f64,
    pub eps: f64,
    pub y: f64,
    pub x: f64,
    pub p: f64,
    pub n: i32,
    pub ok: bool,
    pub k2: f64,
    pub q: f64,
    pub t: f64,
}

impl Default for Toy {
    fn default() -> Self {
        Toy {
            u: 0.5,
            d: -1.25e3,
            k: 2.0,
            eps: 1e-12,
            y: 0.0,
            x: 0.0,
            p: 1e5,
            n: 0,
            ok: true,
            k2: 4.0,
            q: 0.0,
            t: 0.0,
        }
    }
}

pub const TOY_DESCRIPTION: &str = "A toy <gain> & \"friends\" 'quoted'";

const TOY_VARS: &[Variable<Toy>] = &[
    Variable {
        meta: VarMeta {
            causality: C::Input,
            unit: Some("V"),
            ..VarMeta::new("u", "Command <u> & \"co\" 'x' [M1]")
        },
        access: Access::Real {
            get: |m: &Toy| m.u,
            set: Some(|m: &mut Toy, v| m.u = v),
        },
    },
    Variable {
        meta: VarMeta {
            causality: C::Input,
            unit: Some("N"),
            display_unit: Some("kN"),
            ..VarMeta::new("load.F", "External force")
        },
        access: Access::Real {
            get: |m: &Toy| m.d,
            set: Some(|m: &mut Toy, v| m.d = v),
        },
    },
    Variable {
        meta: VarMeta {
            causality: C::Parameter,
            variability: V::Tunable,
            min: Some(0.0),
            max: Some(10.0),
            ..VarMeta::new("gain.k", "Gain k")
        },
        access: Access::Real {
            get: |m: &Toy| m.k,
            set: Some(|m: &mut Toy, v| m.k = v),
        },
    },
    Variable {
        meta: VarMeta {
            causality: C::Parameter,
            variability: V::Fixed,
            unit: Some("s"),
            min: Some(0.0),
            ..VarMeta::new("solver.eps", "A tiny time")
        },
        access: Access::Real {
            get: |m: &Toy| m.eps,
            set: Some(|m: &mut Toy, v| m.eps = v),
        },
    },
    Variable {
        meta: VarMeta {
            causality: C::Output,
            unit: Some("m/s"),
            display_unit: Some("mm/s"),
            dependencies: Dependencies::On(&["u", "load.F"]),
            ..VarMeta::new("y", "Output y = k u (direct feedthrough)")
        },
        access: Access::Real {
            get: |m: &Toy| m.y,
            set: None,
        },
    },
    Variable {
        meta: VarMeta {
            causality: C::Output,
            unit: Some("m"),
            dependencies: Dependencies::None,
            ..VarMeta::new("x", "State x")
        },
        access: Access::Real {
            get: |m: &Toy| m.x,
            set: None,
        },
    },
    Variable {
        meta: VarMeta {
            causality: C::Output,
            initial: Some(Initial::Exact),
            unit: Some("Pa"),
            display_unit: Some("bar"),
            dependencies: Dependencies::None,
            ..VarMeta::new("p", "Pressure with an exact start")
        },
        access: Access::Real {
            get: |m: &Toy| m.p,
            set: None,
        },
    },
    Variable {
        meta: VarMeta {
            causality: C::Output,
            variability: V::Discrete,
            dependencies: Dependencies::None,
            ..VarMeta::new("n", "Step counter")
        },
        access: Access::Integer {
            get: |m: &Toy| m.n,
            set: None,
        },
    },
    Variable {
        meta: VarMeta {
            causality: C::Output,
            variability: V::Discrete,
            dependencies: Dependencies::None,
            ..VarMeta::new("ok", "All well")
        },
        access: Access::Boolean {
            get: |m: &Toy| m.ok,
            set: None,
        },
    },
    Variable {
        meta: VarMeta {
            causality: C::CalculatedParameter,
            variability: V::Fixed,
            ..VarMeta::new("k2", "k squared")
        },
        access: Access::Real {
            get: |m: &Toy| m.k2,
            set: None,
        },
    },
    Variable {
        meta: VarMeta {
            unit: Some("m3/s"),
            display_unit: Some("L/min"),
            ..VarMeta::new("flow.Q", "A local flow")
        },
        access: Access::Real {
            get: |m: &Toy| m.q,
            set: None,
        },
    },
    Variable {
        meta: VarMeta {
            causality: C::Independent,
            unit: Some("s"),
            ..VarMeta::new("time", "Simulation time")
        },
        access: Access::Real {
            get: |m: &Toy| m.t,
            set: None,
        },
    },
];

impl Model for Toy {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Toy",
        model_name: "Toy model",
        description: TOY_DESCRIPTION,
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 2.0,
            step_size: 1e-3,
            tolerance: None,
        },
        documentation_html: "<p>y = k&nbsp;u</p>",
    };

    fn variables() -> &'static [Variable<Self>] {
        TOY_VARS
    }

    fn validate(&self) -> Result<(), ModelError> {
        Ok(())
    }

    fn exit_initialization(&mut self, _t0: f64) -> StepResult {
        Ok(None)
    }

    fn do_step(&mut self, t: f64, h: f64) -> StepResult {
        self.y = self.k * self.u;
        self.x += h * self.y;
        self.t = t + h;
        Ok(None)
    }

    fn last_consistent_time(&self) -> f64 {
        self.t
    }
}

/// The toy's descriptor (valid).
pub fn toy() -> FmuDescriptor {
    describe::<Toy>()
}

/// The toy for FMI 3.0: without its own independent variable (the last row), since the
/// 3.0 writer adds `time` itself (at the value reference that row had).
pub fn toy3() -> FmuDescriptor {
    let mut d = toy();
    let t = d.variables.pop().expect("the toy has rows");
    assert_eq!(
        t.meta.causality,
        C::Independent,
        "the toy's last row is its time"
    );
    d
}

/// The top-level elements of a model description appear in the schema's order (the same
/// in FMI 2.0 and 3.0 for the elements the writer uses).
pub fn assert_element_order(xml: &str) {
    let order = [
        "<CoSimulation ",
        "<UnitDefinitions>",
        "<LogCategories>",
        "<DefaultExperiment ",
        "<ModelVariables>",
        "<ModelStructure>",
    ];
    let pos: Vec<usize> = order
        .iter()
        .map(|t| xml.find(t).unwrap_or_else(|| panic!("missing {t}")))
        .collect();
    assert!(pos.windows(2).all(|w| w[0] < w[1]), "element order {pos:?}");
}

/// The index (0-based) of a toy variable by name.
pub fn idx(desc: &FmuDescriptor, name: &str) -> usize {
    desc.variables
        .iter()
        .position(|v| v.meta.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

/// A fresh, empty scratch directory under cargo's per-target temp dir.
pub fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("build-fmu-tests")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create scratch dir");
    dir
}

impl servo_model::model::ModelExchange for Toy {}
