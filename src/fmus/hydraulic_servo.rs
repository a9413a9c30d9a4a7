//! `HydraulicServo`: the plant alone (model.md section 1; fmus.md).
//!
//! Inputs u, F_load, Q_error are held over each communication step; the outputs are
//! computed at the end of the step from the state and the held inputs, so no output
//! depends directly on an input (ModelStructure: `dependencies=""` everywhere).

use super::rows::{self, HasPlant};
use crate::model::{
    finite, require, DefaultExperiment, Model, ModelError, ModelInfo, ModelWarning, StepResult,
};
use crate::ode::{OdeSystem, Rk4, SubSteps};
use crate::plant::{PlantInputs, PlantOutputs, PlantParams, PlantState, WarningLatch};
use crate::variables::{Dependencies, Variable};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// The plant FMU's model.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct HydraulicServo {
    pub plant: PlantParams,
    /// Start values x, v, P1, P2.
    pub start: [f64; 4],
    /// Internal solver step [s].
    pub step: f64,
    pub inputs: PlantInputs,
    pub state: PlantState,
    pub t: f64,
    pub out: PlantOutputs,
    latch: WarningLatch,
    #[serde(skip, default = "scratch")]
    rk: Rk4<PlantState>,
}

fn scratch() -> Rk4<PlantState> {
    Rk4::new(&PlantState::zeros())
}

impl Default for HydraulicServo {
    fn default() -> Self {
        let p = crate::presets::physical();
        let mut me = HydraulicServo {
            plant: p.plant,
            start: [p.x0, p.v0, p.p1_0, p.p2_0],
            step: p.step,
            inputs: PlantInputs::default(),
            state: PlantState::zeros(),
            t: 0.0,
            out: PlantOutputs::default(),
            latch: WarningLatch::default(),
            rk: scratch(),
        };
        me.load_start_state();
        me
    }
}

impl HydraulicServo {
    /// Sets the state from the start parameters and recomputes the outputs.
    fn load_start_state(&mut self) {
        let [x, v, p1, p2] = self.start;
        self.state = self.plant.initial_state(x, v, p1, p2);
        self.out = self.plant.outputs(&self.state, &self.inputs);
    }

    /// Integrates [t, t + h] with the inputs held, in solver steps of `self.step`.
    fn integrate(&mut self, t: f64, h: f64) -> StepResult {
        let plan = SubSteps::new(h, self.step);
        let n = plan.count();
        let mut warning: Option<ModelWarning> = None;
        let mut sys = HeldInputs {
            p: &self.plant,
            inp: self.inputs,
        };
        for k in 0..n {
            let (tk, dt) = plan.step(t, k);
            let mut next = self.state;
            self.rk.step(&mut sys, tk, &mut next, dt)?;
            let t_end = if k + 1 == n { t + h } else { tk + dt };
            for i in 0..next.len() {
                finite(t_end, "plant state", next[i])?;
            }
            self.state = next;
            self.t = t_end;
            if let Some(w) = self.plant.check_state(t_end, &self.state, &mut self.latch) {
                warning.get_or_insert(w);
            }
        }
        Ok(warning)
    }
}

impl HasPlant for HydraulicServo {
    fn plant(&self) -> &PlantParams {
        &self.plant
    }
    fn plant_mut(&mut self) -> &mut PlantParams {
        &mut self.plant
    }
    fn plant_start(&self, i: usize) -> f64 {
        self.start[i]
    }
    fn set_plant_start(&mut self, i: usize, v: f64) {
        self.start[i] = v;
    }
}

struct HeldInputs<'a> {
    p: &'a PlantParams,
    inp: PlantInputs,
}

impl OdeSystem<PlantState> for HeldInputs<'_> {
    #[inline]
    fn rhs(&mut self, t: f64, x: &PlantState, dx: &mut PlantState) -> Result<(), ModelError> {
        self.p.rhs(t, x, &self.inp, dx)
    }
}

const NO: Dependencies = Dependencies::None;

fn table() -> Vec<Variable<HydraulicServo>> {
    use rows::{input, output, param};
    type M = HydraulicServo;
    let mut v = vec![
        input(
            "u",
            "Valve command u (before saturation) [M2]",
            Some("V"),
            |s: &M| s.inputs.u,
            |s, v| s.inputs.u = v,
        ),
        input(
            "F_load",
            "External load force d on the rod, from a load model [M1]",
            Some("N"),
            |s: &M| s.inputs.d,
            |s, v| s.inputs.d = v,
        ),
        input(
            "Q_error",
            "Flow modelling error w [M4], [M5]",
            Some("m3/s"),
            |s: &M| s.inputs.w,
            |s, v| s.inputs.w = v,
        )
        .display("L/min"),
        output("x", "Piston position x [M1]", Some("m"), NO, |s: &M| {
            s.out.x
        })
        .display("mm"),
        output(
            "v",
            "Piston velocity v = x' [M1]",
            Some("m/s"),
            NO,
            |s: &M| s.out.v,
        )
        .display("mm/s"),
        output(
            "a",
            "Piston acceleration a = (A PL - b v - d)/m [M1]",
            Some("m/s2"),
            NO,
            |s: &M| s.out.a,
        ),
        output(
            "P1",
            "Chamber 1 pressure P1 [M5] (lumped: (Ps + Pr + PL)/2)",
            Some("Pa"),
            NO,
            |s: &M| s.out.p1,
        )
        .display("bar"),
        output(
            "P2",
            "Chamber 2 pressure P2 [M5] (lumped: (Ps + Pr - PL)/2)",
            Some("Pa"),
            NO,
            |s: &M| s.out.p2,
        )
        .display("bar"),
        output(
            "PL",
            "Load pressure PL = P1 - P2 [M1], [M4]",
            Some("Pa"),
            NO,
            |s: &M| s.out.pl,
        )
        .display("bar"),
        output(
            "Q1",
            "Valve flow into chamber 1 [M2] (lumped: load flow Q [M3])",
            Some("m3/s"),
            NO,
            |s: &M| s.out.q1,
        )
        .display("L/min"),
        output(
            "Q2",
            "Valve flow out of chamber 2 [M2] (lumped: load flow Q [M3])",
            Some("m3/s"),
            NO,
            |s: &M| s.out.q2,
        )
        .display("L/min"),
    ];
    v.extend(rows::plant_rows::<M>());
    v.push(
        param("solver.step", "Internal fixed RK4 step; communication steps are cut into steps of this size plus a shorter last one", Some("s"), |s: &M| s.step, |s, v| s.step = v)
            .min(0.0),
    );
    v
}

static TABLE: OnceLock<Vec<Variable<HydraulicServo>>> = OnceLock::new();

impl Model for HydraulicServo {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "HydraulicServo",
        model_name: "HydraulicServo",
        description: "Valve-controlled double-rod hydraulic cylinder driving a load mass \
                      (two-chamber [M5] or lumped load-pressure [M4] model, model.md section 1)",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 50.0,
            step_size: 1e-4,
            tolerance: None,
        },
        documentation_html: super::docs::HYDRAULIC_SERVO,
    };

    fn variables() -> &'static [Variable<Self>] {
        TABLE.get_or_init(table)
    }

    fn validate(&self) -> Result<(), ModelError> {
        self.plant.validate()?;
        if self.plant.variant == crate::plant::PlantVariant::StateSpace {
            return Err(ModelError::InvalidParameter {
                name: "plant.variant",
                value: 2.0,
                requirement: "two-chamber or lumped",
            });
        }
        require(
            self.step > 0.0 && self.step.is_finite(),
            "solver.step",
            self.step,
            "0 < solver.step < inf",
        )?;
        let names = ["x_start", "v_start", "P1_start", "P2_start"];
        for (n, v) in names.iter().zip(self.start) {
            require(v.is_finite(), n, v, "a finite value")?;
        }
        require(
            self.start[0].abs() < self.plant.stroke,
            "x_start",
            self.start[0],
            "|x_start| < cylinder.stroke",
        )?;
        for i in 0..3 {
            let v = [self.inputs.u, self.inputs.d, self.inputs.w][i];
            require(
                v.is_finite(),
                ["u", "F_load", "Q_error"][i],
                v,
                "a finite value",
            )?;
        }
        Ok(())
    }

    fn exit_initialization(&mut self, t0: f64) -> StepResult {
        Model::validate(self)?;
        self.t = t0;
        self.load_start_state();
        Ok(self.plant.check_state(t0, &self.state, &mut self.latch))
    }

    fn do_step(&mut self, t: f64, h: f64) -> StepResult {
        let result = self.integrate(t, h);
        // outputs always describe the last consistent state, also after a failure
        self.out = self.plant.outputs(&self.state, &self.inputs);
        result
    }

    fn solver_step(&self) -> Option<f64> {
        Some(self.step)
    }

    fn last_consistent_time(&self) -> f64 {
        self.t
    }
}
