//! The contract between a model and whatever drives it (the FMI layer, `servo-sim`, the tests).
//!
//! Nothing here knows about FMI's C types: a model is plain safe Rust that can be
//! initialised, stepped, read and written through its variable table, and cloned or
//! serialised for snapshots. The FMI layer (`crate::fmi2`) adapts any [`Model`] to the C ABI.

use crate::arrays::ArrayLayout;
use crate::variables::Variable;
use serde::{de::DeserializeOwned, Serialize};
use std::fmt;

pub mod error;
pub use error::*;

/// The log categories of every FMU of this library (name, description): the exporter
/// declares exactly these in `<LogCategories>`, and the FMI layer's logger files every
/// message under one of them (`crate::fmi2::logger::Category`, same order).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logEvents",
        "Informational messages: experiment setup, mode changes, state handling",
    ),
    (
        "logStatusWarning",
        "Calls that returned fmi2Warning, with the reason",
    ),
    (
        "logStatusDiscard",
        "Calls that returned fmi2Discard (a step the model could not complete)",
    ),
    (
        "logStatusError",
        "Calls that returned fmi2Error (always logged)",
    ),
    (
        "logStatusFatal",
        "Calls that returned fmi2Fatal (always logged)",
    ),
    ("logAll", "All of the above"),
];

/// Everything the FMI 2.0 `modelDescription.xml` header, `DefaultExperiment` and the
/// FMU's documentation need to know about one model.
#[derive(Debug, Clone, Copy)]
pub struct ModelInfo {
    /// `modelIdentifier`: a C identifier, the binary's file stem.
    pub model_identifier: &'static str,
    /// `modelName`.
    pub model_name: &'static str,
    /// One-paragraph description (plain text).
    pub description: &'static str,
    /// `DefaultExperiment`.
    pub default_experiment: DefaultExperiment,
    /// The model's documentation as an HTML fragment (equations by model.md number).
    pub documentation_html: &'static str,
}

/// `DefaultExperiment` of the model description.
#[derive(Debug, Clone, Copy)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    /// Preferred communication step size [s].
    pub step_size: f64,
    pub tolerance: Option<f64>,
}

/// Result of an initialisation or a step: `Ok(None)` all well, `Ok(Some(w))` done but
/// something deserves the user's attention, `Err(e)` the request could not be carried out.
pub type StepResult = Result<Option<ModelWarning>, ModelError>;

/// A model that the FMI layer can expose. Implementors know nothing of FMI's C ABI.
///
/// Life cycle: `Default::default()` gives the instance right after instantiation (all start
/// values); the variable table's setters change parameters and inputs;
/// [`Model::exit_initialization`] validates the parameters and prepares the states;
/// [`Model::do_step`] advances the model; getters read outputs at any time.
pub trait Model: Clone + Default + Send + Serialize + DeserializeOwned + 'static {
    /// Static metadata.
    const INFO: ModelInfo;

    /// The variable table: drives Get/Set, the XML and the tests. Value references are the
    /// row indices (dense, unique across all types).
    fn variables() -> &'static [Variable<Self>];

    /// Checks every parameter against its physical bounds. Called at
    /// `exit_initialization` and after a serialized state has been loaded.
    fn validate(&self) -> Result<(), ModelError>;

    /// Leave initialization at time `t0`: validate, set the states from their start
    /// parameters, check feasibility, compute the outputs.
    fn exit_initialization(&mut self, t0: f64) -> StepResult;

    /// Advance from `t` by `h > 0` (internally: an integer number of solver steps plus a
    /// shorter last one). On `Err` the model is left at the last consistent point it
    /// reached; [`Model::last_consistent_time`] tells where.
    fn do_step(&mut self, t: f64, h: f64) -> StepResult;

    /// Recompute outputs that depend directly on inputs (direct feedthrough) after a Set.
    /// Called by the driver before any Get that follows a Set.
    fn calculate_values(&mut self) -> StepResult {
        Ok(None)
    }

    /// The fixed internal solver step of [`Model::do_step`] [s], if it has one: the driver
    /// refuses a communication step that would take too many of them (e.g. a legal but
    /// tiny step such as 1e-300) instead of hanging.
    fn solver_step(&self) -> Option<f64> {
        None
    }

    /// Time of the last consistent state (after a failed `do_step`: the last successful
    /// internal step).
    fn last_consistent_time(&self) -> f64;

    /// The highest order of input time derivatives the model applies over a step (0: it
    /// holds its inputs). The exporter declares `canInterpolateInputs` from it.
    const INPUT_DERIVATIVE_ORDER: u32 = 0;
    /// The highest order of output time derivatives [`Model::output_derivative`] gives
    /// (the exporter's `maxOutputDerivativeOrder`).
    const OUTPUT_DERIVATIVE_ORDER: u32 = 0;

    /// Sets the `order`-th time derivative (1 ..= [`Model::INPUT_DERIVATIVE_ORDER`]) of the
    /// input in variable-table row `row` at the model's current time: the next
    /// [`Model::do_step`] from t_k applies the input as the polynomial
    /// u(t) = u + u' (t - t_k) + u'' (t - t_k)^2 / 2, and at its end the value and the
    /// derivatives move on along the polynomial (so that they describe time t_k + h).
    /// Setting 0 for every order holds the input again. The caller has checked that `row`
    /// is an input, `order` is in range and `value` is finite.
    ///
    /// The default keeps them in [`Model::input_polynomials`] for the first
    /// [`Model::INTERPOLATED_INPUTS`] rows of the table (the inputs, in table order).
    fn set_input_derivative(
        &mut self,
        row: usize,
        order: u32,
        value: f64,
    ) -> Result<(), DerivativeError> {
        let n = Self::INTERPOLATED_INPUTS;
        let Some(p) = self.input_polynomials() else {
            return Err(DerivativeError::NotSupported);
        };
        if row < n && p.set(row, order, value) {
            Ok(())
        } else {
            Err(DerivativeError::NotAvailable("no such input derivative"))
        }
    }

    /// How many leading rows of the variable table are inputs that
    /// [`Model::input_polynomials`] interpolates (row i is polynomial i).
    const INTERPOLATED_INPUTS: usize = 0;

    /// The polynomials of the interpolated inputs (None: the model holds its inputs).
    fn input_polynomials(&mut self) -> Option<&mut InputPolynomials> {
        None
    }

    /// The `order`-th time derivative (1 ..= [`Model::OUTPUT_DERIVATIVE_ORDER`]) of the
    /// output in variable-table row `row` at the current time, from the model's own
    /// equations, with the inputs as they apply over the next step (their values and
    /// derivatives as currently set): the right-hand derivative at the communication point.
    fn output_derivative(&self, _row: usize, _order: u32) -> Result<f64, DerivativeError> {
        Err(DerivativeError::NotSupported)
    }
}

/// Why a model could not set an input derivative or give an output derivative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DerivativeError {
    /// The model has no derivatives of this kind at all.
    NotSupported,
    /// This variable has no derivative of this order (with the reason).
    NotAvailable(&'static str),
    /// The derivative cannot be evaluated at the current state.
    Model(ModelError),
}

impl fmt::Display for DerivativeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DerivativeError::NotSupported => f.write_str("not supported by this model"),
            DerivativeError::NotAvailable(why) => f.write_str(why),
            DerivativeError::Model(e) => write!(f, "{e}"),
        }
    }
}

impl From<ModelError> for DerivativeError {
    fn from(e: ModelError) -> Self {
        DerivativeError::Model(e)
    }
}

/// The time derivatives of up to [`InputPolynomials::MAX_INPUTS`] inputs (orders 1 and 2)
/// that a model applies over a step: input i follows
/// u_i(t) = u_i + d1_i (t - t_k) + d2_i (t - t_k)^2 / 2 from the step's start t_k.
/// All zero (the default): every input is held. Serialized with the model, so an FMU
/// state carries them.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, serde::Deserialize)]
pub struct InputPolynomials {
    /// [order 1, order 2] for input i (its index among the model's inputs).
    pub d: [[f64; 2]; InputPolynomials::MAX_INPUTS],
}

impl InputPolynomials {
    /// The most inputs a model may have polynomials for.
    pub const MAX_INPUTS: usize = 8;
    /// The highest derivative order stored.
    pub const MAX_ORDER: u32 = 2;

    /// Whether every derivative is 0 (the inputs are held).
    #[inline]
    pub fn is_zero(&self) -> bool {
        self.d.iter().all(|d| d[0] == 0.0 && d[1] == 0.0)
    }

    /// Sets derivative `order` (1 or 2) of input `i`; false if out of range (nothing set).
    pub fn set(&mut self, i: usize, order: u32, value: f64) -> bool {
        match (self.d.get_mut(i), order) {
            (Some(d), 1 | 2) => {
                d[order as usize - 1] = value;
                true
            }
            _ => false,
        }
    }

    /// Input i's value at `s = t - t_k` from its value `u` at t_k.
    #[inline]
    pub fn value(&self, i: usize, u: f64, s: f64) -> f64 {
        let [d1, d2] = self.d[i];
        u + s * (d1 + 0.5 * s * d2)
    }

    /// Input i's first derivative at `s = t - t_k`.
    #[inline]
    pub fn slope(&self, i: usize, s: f64) -> f64 {
        let [d1, d2] = self.d[i];
        d1 + s * d2
    }

    /// Moves input i along its polynomial by `h`: its new value, with d1 <- d1 + d2 h (d2
    /// stays), so that the polynomial now starts at t_k + h.
    pub fn advance(&mut self, i: usize, u: f64, h: f64) -> f64 {
        let v = self.value(i, u, h);
        self.d[i][0] = self.slope(i, h);
        v
    }
}

/// One Model Exchange variable: a continuous state or the derivative of one. These rows
/// follow the model's variable table (value reference = table length + row index), so the
/// Co-Simulation value references do not move.
#[derive(Debug, Clone, Copy)]
pub struct MeVariable {
    pub meta: crate::variables::VarMeta,
    pub kind: MeKind,
}

/// What a [`MeVariable`] is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MeKind {
    /// Continuous state number `index` (0-based, the order of `fmi2GetContinuousStates`),
    /// with the nominal value the solver's error control scales it by.
    State { index: usize, nominal: f64 },
    /// The time derivative of state number `index`.
    Derivative { index: usize },
}

/// Something a state derivative may depend on directly (ModelStructure/Derivatives).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Known {
    /// Continuous state number k.
    State(usize),
    /// An input variable, by name.
    Input(&'static str),
}

/// The layout of a model without arrays.
pub static NO_ARRAYS: ArrayLayout = ArrayLayout {
    structural: Vec::new(),
    arrays: Vec::new(),
};

/// The outputs' time derivatives along a model's trajectory, for
/// [`Model::output_derivative`] (fmi2GetRealOutputDerivatives): a copy of the model whose
/// outputs are d/dt of its outputs, the states moving with their right-hand side and the
/// inputs with their set derivatives. A model's Model Exchange side implements it with the
/// same dual-number pass as its directional derivatives, so the model itself depends only
/// on this trait.
pub trait OutputRates: Sized {
    fn output_rates(&self) -> Result<Box<Self>, ModelError>;
}

/// The FMI 2.0 Model Exchange side of a model (a companion of [`Model`]; every method has
/// a default meaning "no states, no event indicators", so a model without ME hooks still
/// compiles and simply has zero states).
///
/// The hooks are the model's own right-hand side: [`ModelExchange::me_derivatives`] calls
/// the same functions the Co-Simulation step integrates (plant `rhs`, controller
/// `weight_rhs`), at the current time, states and inputs, with the command u following the
/// states continuously (no zero-order hold). They are pure: nothing is cached, so Get and
/// Set may come in any order.
pub trait ModelExchange: Model {
    /// Number of continuous states (fixed by the XML, whatever the parameters select).
    const STATES: usize = 0;
    /// Number of event indicators.
    const EVENT_INDICATORS: usize = 0;

    /// The ME variables: for each state its state row and its derivative row.
    fn me_variables() -> &'static [MeVariable] {
        &[]
    }

    /// How an interface with arrays (FMI 3.0) groups the rows into array variables, and
    /// the structural parameters that size them ([`crate::arrays`]; default: none).
    fn arrays() -> &'static ArrayLayout {
        &NO_ARRAYS
    }

    /// The direct dependencies of the derivative of state `k` (`None`: on every state and
    /// input, the attribute is then omitted).
    fn me_derivative_dependencies(_k: usize) -> Option<Vec<Known>> {
        None
    }

    /// The Model Exchange view of output `name`'s direct dependencies, beyond the inputs the
    /// variable table declares: the states it depends on (`None`: all of them) and inputs
    /// it follows in Model Exchange only (Co-Simulation holds them over a step).
    fn me_output_dependencies(_name: &str) -> (Option<Vec<usize>>, &'static [&'static str]) {
        (None, &[])
    }

    /// What event indicator `k` is (for the documentation).
    fn me_event_indicator_description(_k: usize) -> &'static str {
        ""
    }

    /// The network grid of an FMI 2.0 archive sized for it ([`crate::fmus::sized`]): its
    /// Model Exchange state vector lists, after the plant's states, the first
    /// grid1 grid2 grid3 weights of each network (`None`: every slot, 256 per network).
    fn me_grid(&self) -> Option<[u32; 3]> {
        None
    }
    /// Makes this instance the sized archive's: the grid's start values (the Gaussian
    /// basis for more than one node) and [`ModelExchange::me_grid`].
    fn set_me_grid(&mut self, _grid: [u32; 3]) {}
    /// Sets only [`ModelExchange::me_grid`] (an FMU state loaded into an instance keeps the
    /// instance's archive).
    fn keep_me_grid(&mut self, _grid: Option<[u32; 3]>) {}
    /// The node count per network the current configuration integrates (0: no networks).
    fn me_nodes_needed(&self) -> usize {
        0
    }

    /// Current continuous states (`x.len() == STATES`).
    fn me_get_states(&self, _x: &mut [f64]) {}
    /// Replaces the continuous states (values are finite: the FMI layer checks).
    fn me_set_states(&mut self, _x: &[f64]) {}
    /// Sets the model time.
    fn me_set_time(&mut self, _t: f64) {}
    /// State derivatives at the current time, states and inputs.
    fn me_derivatives(&self, _dx: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }
    /// Event indicators at the current time, states and inputs (`z.len() == EVENT_INDICATORS`).
    fn me_event_indicators(&self, _z: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }
    /// Recomputes the outputs from the current time, states and inputs.
    fn me_update_outputs(&mut self) -> StepResult {
        Ok(None)
    }
    /// Event mode (`fmi2NewDiscreteStates`): applies the discrete rules (e.g. clamps) and
    /// says whether the continuous states changed; `Err` ends the simulation with its
    /// message as the reason (`terminateSimulation = true`).
    fn me_event_update(&mut self) -> Result<bool, ModelError> {
        Ok(false)
    }

    /// Whether [`ModelExchange::directional`] is implemented (`providesDirectionalDerivative`).
    const DIRECTIONAL_DERIVATIVES: bool = false;

    /// The exact directional derivative (`fmi2GetDirectionalDerivative`) at the current
    /// point (time, states, inputs) along the seeds `ds` (one per continuous state; all 0
    /// in Co-Simulation, whose states are not knowns) and `du` (one per variable-table row;
    /// only the entries of Real inputs are read), from the model's own equations by
    /// forward-mode dual numbers ([`crate::dual`]). Writes the tangents of the state
    /// derivatives into `d_der` (`STATES` values) and returns a copy of the model whose
    /// output fields hold the tangents of the outputs, so that the variable table's getters
    /// read them. `cs`: the Co-Simulation view, in which an output the table declares
    /// without direct feedthrough does not follow the inputs (tangent 0 for the input seeds).
    fn directional(
        &self,
        _cs: bool,
        _ds: &[f64],
        _du: &[f64],
        _d_der: &mut [f64],
    ) -> Result<Box<Self>, ModelError> {
        Err(ModelError::InvalidParameter {
            name: "providesDirectionalDerivative",
            value: 0.0,
            requirement: "true (this model has no directional derivatives)",
        })
    }
}
