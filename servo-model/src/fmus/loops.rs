//! `ServoLoop` and `PaperExample`: plant and controller coupled inside one FMU
//! ([`ClosedLoop`], continuous coupling with the command held over each internal step,
//! model.md 3.3), with the paper's symbols as outputs (fmus.md).
//!
//! Both are [`LoopFmu`] with a different [`LoopKind`]: the preset, the units and the
//! parameter set differ, the mechanics do not.

use super::rows::{self, HasController, HasPlant};
use crate::closed_loop::{ClosedLoop, Sample};
use crate::controller::ControllerParams;
use crate::model::{require, DefaultExperiment, Model, ModelError, ModelInfo, StepResult};
use crate::plant::PlantParams;
use crate::presets::{self, Preset};
use crate::variables::{Dependencies, Variable};
use serde::{Deserialize, Serialize};
use std::fmt::Debug;
use std::marker::PhantomData;
use std::sync::OnceLock;

/// What distinguishes one closed-loop FMU from another.
pub trait LoopKind: Debug + Clone + Send + 'static {
    const INFO: ModelInfo;
    fn preset() -> Preset;
    fn table() -> &'static [Variable<LoopFmu<Self>>];
}

/// A closed-loop FMU model.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct LoopFmu<K: LoopKind> {
    /// Parameters as set by the user.
    pub preset: Preset,
    /// Input: external load force added to the preset's constant d [N].
    pub f_load: f64,
    pub cl: ClosedLoop,
    pub sample: Sample,
    initialized: bool,
    /// The grid of the FMI 2.0 archive this instance belongs to ([`crate::fmus::sized`]):
    /// the instance's, not the FMU state's (not serialized; kept when a state is loaded).
    #[serde(skip)]
    pub(super) me_grid: Option<[u32; 3]>,
    #[serde(skip)]
    kind: PhantomData<K>,
}

impl<K: LoopKind> Default for LoopFmu<K> {
    fn default() -> Self {
        Self::with_preset(K::preset())
    }
}

impl<K: LoopKind> LoopFmu<K> {
    /// A new instance with these parameters as its start values.
    pub(super) fn with_preset(preset: Preset) -> Self {
        let cl = ClosedLoop::unchecked(preset, 0.0);
        LoopFmu {
            preset,
            f_load: 0.0,
            sample: cl.sample(),
            cl,
            initialized: false,
            me_grid: None,
            kind: PhantomData,
        }
    }
}

impl<K: LoopKind> HasPlant for LoopFmu<K> {
    fn plant(&self) -> &PlantParams {
        &self.preset.plant
    }
    fn plant_mut(&mut self) -> &mut PlantParams {
        &mut self.preset.plant
    }
    fn plant_start(&self, i: usize) -> f64 {
        let p = &self.preset;
        [p.x0, p.v0, p.p1_0, p.p2_0][i.min(3)]
    }
    fn set_plant_start(&mut self, i: usize, v: f64) {
        let p = &mut self.preset;
        match i {
            0 => p.x0 = v,
            1 => p.v0 = v,
            2 => p.p1_0 = v,
            _ => p.p2_0 = v,
        }
    }
}

impl<K: LoopKind> HasController for LoopFmu<K> {
    fn ctrl(&self) -> &ControllerParams {
        &self.preset.controller
    }
    fn ctrl_mut(&mut self) -> &mut ControllerParams {
        &mut self.preset.controller
    }
}

impl<K: LoopKind> LoopFmu<K> {
    /// The preset the loop runs with: the user's parameters plus the load input.
    fn effective_preset(&self) -> Preset {
        let mut p = self.preset;
        p.d += self.f_load;
        p
    }

    /// The running loop's parameters are a copy of the instance's (`cl.preset`, with the
    /// load input of the last step in `d`); an FMU state whose copy differs is corrupted or
    /// foreign and is refused: it would run with parameters nobody checked, for example a
    /// solver step of 1e-310 that the layer's step budget (which reads `solver.step`) does
    /// not see (issue 14, fuzz finding of `deserialize_payload`: one `fmi2DoStep` of 1e-4 s
    /// would have taken 1e305 internal steps). Before initialization the copy may lag the
    /// parameters (it is rebuilt from them at `fmi2ExitInitializationMode`) and no step
    /// runs on it ([`Model::do_step`] refuses).
    fn validate_running_copy(&self) -> Result<(), ModelError> {
        if !self.initialized {
            return Ok(());
        }
        let running = &self.cl.preset;
        require(
            running.d.is_finite(),
            "F_load",
            running.d - self.preset.d,
            "a finite value (in the FMU state's running loop)",
        )?;
        let mut expected = self.preset;
        expected.d = running.d;
        if *running == expected {
            return Ok(());
        }
        let (name, value) = if running.step != expected.step {
            ("solver.step", running.step)
        } else {
            ("the running loop's parameters", f64::NAN)
        };
        Err(ModelError::InvalidParameter {
            name,
            value,
            requirement: "equal to the instance's parameters (the FMU state's running loop has other ones: a corrupted or foreign state)",
        })
    }

    /// Whether every state constraint and error barrier holds at the current sample.
    fn constraints_ok(&self) -> bool {
        let s = &self.sample;
        (0..3).all(|i| s.x[i].abs() < s.kb[i] && s.z[i].abs() < s.ka[i])
    }
}

impl<K: LoopKind> Model for LoopFmu<K> {
    const INFO: ModelInfo = K::INFO;

    fn variables() -> &'static [Variable<Self>] {
        K::table()
    }

    fn validate(&self) -> Result<(), ModelError> {
        let p = &self.preset;
        p.plant.validate()?;
        p.controller.validate()?;
        require(
            p.step > 0.0 && p.step.is_finite(),
            "solver.step",
            p.step,
            "0 < solver.step < inf",
        )?;
        require(
            p.w_amp.is_finite(),
            "disturbance.w_amp",
            p.w_amp,
            "a finite value",
        )?;
        require(
            self.f_load.is_finite(),
            "F_load",
            self.f_load,
            "a finite value",
        )?;
        let names = ["x_start", "v_start", "P1_start", "P2_start"];
        for (i, n) in names.iter().enumerate() {
            let v = self.plant_start(i);
            require(v.is_finite(), n, v, "a finite value")?;
        }
        self.validate_running_copy()
    }

    fn exit_initialization(&mut self, t0: f64) -> StepResult {
        Model::validate(self)?;
        self.cl = ClosedLoop::new(self.effective_preset(), t0)?;
        self.sample = self.cl.sample();
        self.initialized = true;
        Ok(None)
    }

    fn calculate_values(&mut self) -> StepResult {
        // Before initialization the outputs follow the parameters (InitialUnknowns); after
        // it no output depends directly on the input F_load.
        if !self.initialized {
            let t0 = self.cl.t;
            self.cl = ClosedLoop::unchecked(self.effective_preset(), t0);
            self.sample = self.cl.sample();
        }
        Ok(None)
    }

    fn do_step(&mut self, _t: f64, h: f64) -> StepResult {
        // the FMI layer steps only after initialization; an FMU state that says otherwise
        // is inconsistent, and its running loop was never checked against the parameters
        require(
            self.initialized,
            "the FMU state",
            0.0,
            "initialized before fmi2DoStep (the state's model was never initialized: a corrupted or foreign state)",
        )?;
        self.cl.preset.d = self.preset.d + self.f_load;
        let r = self.cl.advance(h);
        self.sample = self.cl.sample();
        r
    }

    fn solver_step(&self) -> Option<f64> {
        Some(self.preset.step)
    }

    fn last_consistent_time(&self) -> f64 {
        self.cl.t
    }
}

const NO: Dependencies = Dependencies::None;

/// The outputs in the paper's symbols. `l`: units of x1, x2, x3.
fn loop_outputs<K: LoopKind>(l: [&'static str; 3], pressures: bool) -> Vec<Variable<LoopFmu<K>>> {
    use rows::{bool_output, output};
    fn o<K: LoopKind>(
        name: &'static str,
        description: &'static str,
        unit: Option<&'static str>,
        get: fn(&LoopFmu<K>) -> f64,
    ) -> Variable<LoopFmu<K>> {
        output(name, description, unit, NO, get)
    }
    let [l0, l1, l2] = l.map(Some);
    let mut v = vec![
        o::<K>("yd", "Reference yd [M7]", l0, |s| s.sample.yd),
        o::<K>("x1", "Position x1 [M6]", l0, |s| s.sample.x[0]),
        o::<K>("x2", "Velocity x2 [M6]", l1, |s| s.sample.x[1]),
        o::<K>(
            "x3",
            "Acceleration x3 as measured by the controller [M6]",
            l2,
            |s| s.sample.x[2],
        ),
        o::<K>("z1", "Tracking error z1 = x1 - yd [M10]", l0, |s| {
            s.sample.z[0]
        }),
        o::<K>("z2", "Error z2 = x2 - alpha1 [M11]", l1, |s| s.sample.z[1]),
        o::<K>("z3", "Error z3 = x3 - alpha2 [M12]", l2, |s| s.sample.z[2]),
        o::<K>("ka1", "Error barrier k_a1 [M9]", l0, |s| s.sample.ka[0]),
        o::<K>("ka2", "Error barrier k_a2 [M9]", l1, |s| s.sample.ka[1]),
        o::<K>("ka3", "Error barrier k_a3 [M9]", l2, |s| s.sample.ka[2]),
        o::<K>("kb1", "State constraint k_b1 [M8]", l0, |s| s.sample.kb[0]),
        o::<K>("kb2", "State constraint k_b2 [M8]", l1, |s| s.sample.kb[1]),
        o::<K>("kb3", "State constraint k_b3 [M8]", l2, |s| s.sample.kb[2]),
        o::<K>("u", "Valve command u [M13]", Some("V"), |s| s.sample.u),
        o::<K>(
            "W1",
            "Weight W1 of network 1, or its norm for multi-node networks [M14]",
            None,
            |s| s.sample.w[0],
        ),
        o::<K>(
            "W2",
            "Weight W2 of network 2, or its norm [M14]",
            None,
            |s| s.sample.w[1],
        ),
        o::<K>(
            "W3",
            "Weight W3 of network 3, or its norm [M14]",
            None,
            |s| s.sample.w[2],
        ),
        o::<K>("PL", "Load pressure PL [M4]", Some("Pa"), |s| {
            s.sample.plant.pl
        })
        .display("bar"),
    ];
    if pressures {
        v.push(
            o::<K>("P1", "Chamber 1 pressure P1 [M5]", Some("Pa"), |s| {
                s.sample.plant.p1
            })
            .display("bar"),
        );
        v.push(
            o::<K>("P2", "Chamber 2 pressure P2 [M5]", Some("Pa"), |s| {
                s.sample.plant.p2
            })
            .display("bar"),
        );
    }
    v.push(o::<K>(
        "barrier_usage",
        "max_i |z_i|/k_ai (model.md 5)",
        None,
        |s| s.cl.out.barrier_usage,
    ));
    v.push(bool_output(
        "constraints_ok",
        "true while |x_i| < k_bi and |z_i| < k_ai for i = 1..3",
        NO,
        |s: &LoopFmu<K>| s.constraints_ok(),
    ));
    v
}

/// Loop parameters common to both kinds: disturbance (|w_amp| <= `w_max`) and solver step.
fn loop_params<K: LoopKind>(flow_unit: &'static str, w_max: f64) -> Vec<Variable<LoopFmu<K>>> {
    use rows::param;
    vec![
        param(
            "disturbance.w_amp",
            "Amplitude of the flow modelling error w(t) = w_amp (sin t + 2) [M4], [M5] (model.md 4)",
            Some(flow_unit),
            |s: &LoopFmu<K>| s.preset.w_amp,
            |s, v| s.preset.w_amp = v,
        )
        .range(-w_max, w_max),
        rows::solver_step(
            "Internal fixed RK4 step of plant and weights (u held over each step, model.md 3.3)",
            |s: &LoopFmu<K>| s.preset.step,
            |s, v| s.preset.step = v,
        ),
    ]
}

/// Kind of [`ServoLoop`].
#[derive(Debug, Clone)]
pub struct ServoLoopKind;

/// Kind of [`PaperExample`].
#[derive(Debug, Clone)]
pub struct PaperKind;

/// Plant + controller of the physical preset (model.md 4.2) in one FMU, SI units.
pub type ServoLoop = LoopFmu<ServoLoopKind>;
/// The paper's example exactly as model.md 4.1 defines it, in mm.
pub type PaperExample = LoopFmu<PaperKind>;

static SERVO_LOOP_TABLE: OnceLock<Vec<Variable<ServoLoop>>> = OnceLock::new();
static PAPER_TABLE: OnceLock<Vec<Variable<PaperExample>>> = OnceLock::new();

impl LoopKind for ServoLoopKind {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "ServoLoop",
        model_name: "ServoLoop",
        description: "Hydraulic servo (two-chamber plant) under the adaptive RBF-NN TVBLF \
                      controller, coupled inside one FMU (physical preset, model.md 4.2)",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 50.0,
            step_size: 1e-2,
            tolerance: None,
        },
        documentation_html: super::docs::SERVO_LOOP,
    };
    fn preset() -> Preset {
        presets::physical()
    }
    fn table() -> &'static [Variable<ServoLoop>] {
        SERVO_LOOP_TABLE.get_or_init(|| {
            let mut v = vec![rows::input(
                "F_load",
                "External load force on the rod, added to the constant load d [M1]",
                Some("N"),
                |s: &ServoLoop| s.f_load,
                |s, v| s.f_load = v,
            )];
            v.extend(loop_outputs::<ServoLoopKind>(["m", "m/s", "m/s2"], true));
            v.extend(rows::plant_rows::<ServoLoop>());
            v.extend(rows::controller_rows::<ServoLoop>(["m", "m/s", "m/s2"]));
            v.extend(rows::g_pressure_rows::<ServoLoop>());
            v.extend(loop_params::<ServoLoopKind>("m3/s", rows::W_AMP_MAX_SI));
            v
        })
    }
}

impl LoopKind for PaperKind {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "PaperExample",
        model_name: "PaperExample",
        description: "The paper's simulation example as model.md 4.1 defines it: state-space \
                      plant [M6] under the adaptive RBF-NN TVBLF controller, in mm",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 50.0,
            step_size: 1e-2,
            tolerance: None,
        },
        documentation_html: super::docs::PAPER_EXAMPLE,
    };
    fn preset() -> Preset {
        presets::paper()
    }
    fn table() -> &'static [Variable<PaperExample>] {
        PAPER_TABLE.get_or_init(|| {
            let mut v = loop_outputs::<PaperKind>(["mm", "mm/s", "mm/s2"], false);
            v.extend(rows::controller_rows::<PaperExample>([
                "mm", "mm/s", "mm/s2",
            ]));
            v.extend(loop_params::<PaperKind>("m3/s", rows::W_AMP_MAX_PAPER));
            v
        })
    }
}
