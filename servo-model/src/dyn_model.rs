//! Type erasure of [`Model`]: an object-safe trait so that one FMI layer can host any of
//! the FMU models behind a `Box<dyn DynModel>`. Safe code; no FMI types.

use crate::arrays::ArrayLayout;
use crate::model::{
    DerivativeError, MeKind, MeVariable, Model, ModelError, ModelExchange, ModelInfo, StepResult,
};
use crate::variables::{check_parameter_ranges, Access, BaseType, VarMeta, VarType};

/// Why a Get or Set by value reference was refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AccessError {
    /// No variable has this value reference.
    UnknownReference,
    /// The variable exists but has another base type.
    WrongType { actual: VarType },
    /// The variable has no setter (outputs, calculated values).
    ReadOnly,
}

/// Object-safe view of a [`Model`]. Implemented for every `M: Model`.
pub trait DynModel: Send {
    fn info(&self) -> &'static ModelInfo;
    /// Number of variables (value references are 0..n).
    fn variable_count(&self) -> usize;
    /// Metadata and base type of a variable.
    fn variable(&self, vr: u32) -> Option<(&'static VarMeta, VarType)>;
    /// Whether the variable has a setter (the FMI layer checks a whole Set array before
    /// applying any of it).
    fn has_setter(&self, vr: u32) -> bool;

    fn get_real(&self, vr: u32) -> Result<f64, AccessError>;
    /// Reads several Reals at once (one table lookup for the whole array): on failure the
    /// index into `vr` and the reason.
    fn get_reals(&self, vr: &[u32], out: &mut [f64]) -> Result<(), (usize, AccessError)>;
    /// The first of these Real variables whose value is NaN or infinite (one table pass;
    /// value references that are not Reals are skipped).
    fn first_non_finite(&self, vr: &[u32]) -> Option<u32>;
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), AccessError>;
    fn get_integer(&self, vr: u32) -> Result<i32, AccessError>;
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), AccessError>;
    fn get_boolean(&self, vr: u32) -> Result<bool, AccessError>;
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), AccessError>;

    /// The declared ranges of the parameters ([`check_parameter_ranges`]), then
    /// [`Model::validate`].
    fn validate(&self) -> Result<(), ModelError>;
    /// The declared ranges, then [`Model::exit_initialization`].
    fn exit_initialization(&mut self, t0: f64) -> StepResult;
    fn do_step(&mut self, t: f64, h: f64) -> StepResult;
    fn calculate_values(&mut self) -> StepResult;
    fn last_consistent_time(&self) -> f64;
    /// See [`Model::solver_step`].
    fn solver_step(&self) -> Option<f64>;

    /// [`Model::INPUT_DERIVATIVE_ORDER`] and [`Model::OUTPUT_DERIVATIVE_ORDER`].
    fn derivative_orders(&self) -> (u32, u32);
    /// [`Model::set_input_derivative`] of the variable with value reference `vr`.
    fn set_input_derivative(
        &mut self,
        vr: u32,
        order: u32,
        value: f64,
    ) -> Result<(), DerivativeError>;
    /// [`Model::output_derivative`] of the variable with value reference `vr`.
    fn output_derivative(&self, vr: u32, order: u32) -> Result<f64, DerivativeError>;

    /// Back to the state right after instantiation (all start values).
    fn reset(&mut self);
    fn clone_box(&self) -> Box<dyn DynModel>;
    /// Appends a pointer-free image of the complete model state (postcard encoding).
    fn serialize_into(&self, out: &mut Vec<u8>) -> Result<(), String>;
    /// Replaces the model state by a decoded image; on error the model is unchanged.
    fn deserialize_from(&mut self, bytes: &[u8]) -> Result<(), String>;

    // ----- Model Exchange ([`ModelExchange`]) -------------------------------------------
    /// Number of continuous states and of event indicators.
    fn me_sizes(&self) -> (usize, usize);
    /// The ME variables (value references `table length + k`).
    fn me_variables(&self) -> &'static [MeVariable];
    /// [`ModelExchange::arrays`]: the array view of the rows (FMI 3.0).
    fn arrays(&self) -> &'static ArrayLayout;
    fn me_get_states(&self, x: &mut [f64]);
    fn me_set_states(&mut self, x: &[f64]);
    fn me_set_time(&mut self, t: f64);
    fn me_derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError>;
    fn me_event_indicators(&self, z: &mut [f64]) -> Result<(), ModelError>;
    fn me_update_outputs(&mut self) -> StepResult;
    fn me_event_update(&mut self) -> Result<bool, ModelError>;
    /// [`ModelExchange::me_grid`].
    fn me_grid(&self) -> Option<[u32; 3]>;
    /// [`ModelExchange::me_nodes_needed`].
    fn me_nodes_needed(&self) -> usize;
    /// The continuous states the FMI 2.0 face lists: those of the archive's grid
    /// ([`ModelExchange::me_grid`]), else all of them.
    fn sized_state_segments(&self) -> crate::arrays::StateSegments;

    /// [`ModelExchange::DIRECTIONAL_DERIVATIVES`].
    fn provides_directional_derivative(&self) -> bool;
    /// [`ModelExchange::directional`] for the unknowns `unknown` (value references of Real
    /// outputs or of ME derivative rows; the caller has classified them) into `out`;
    /// `d_der` is scratch for the `STATES` derivative tangents.
    fn directional(
        &self,
        cs: bool,
        ds: &[f64],
        du: &[f64],
        d_der: &mut [f64],
        unknown: &[u32],
        out: &mut [f64],
    ) -> Result<(), ModelError>;
}

/// The value references after a model's [`DynModel::variable_count`] variables (table rows
/// and Model Exchange rows), for interfaces that list the independent variable and the
/// event indicators as variables (FMI 3.0 does; FMI 2.0 lists neither): `time` first, then
/// event indicator i (0-based) at `first_event_indicator + i`. The FMI 3.0 face and the
/// exporter both take them from here.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TrailingVrs {
    pub time: u32,
    pub first_event_indicator: u32,
    pub event_indicators: u32,
}

impl TrailingVrs {
    pub const fn of(variable_count: usize, event_indicators: usize) -> TrailingVrs {
        TrailingVrs {
            time: variable_count as u32,
            first_event_indicator: variable_count as u32 + 1,
            event_indicators: event_indicators as u32,
        }
    }
    /// The event indicator (0-based) that `vr` designates, if it is one.
    pub fn event_indicator(&self, vr: u32) -> Option<usize> {
        vr.checked_sub(self.first_event_indicator)
            .filter(|&i| i < self.event_indicators)
            .map(|i| i as usize)
    }
    /// The variable name of event indicator i (0-based): `eventIndicator[<i + 1>]`, the
    /// form the FMI 3.0 standard uses for such variables (section 2.4.8), legal under
    /// `variableNamingConvention="structured"`.
    pub fn event_indicator_name(i: usize) -> String {
        format!("eventIndicator[{}]", i + 1)
    }
    /// The variable name of the independent variable.
    pub const TIME_NAME: &'static str = "time";
}

/// Upper bound on the number of continuous states of any model (stack buffers of the
/// Get of state and derivative variables).
pub const MAX_ME_STATES: usize = 1024;

/// Values of ME rows for Get: states and derivatives, each computed at most once per call.
struct MeValues {
    states: Option<[f64; MAX_ME_STATES]>,
    derivatives: Option<Result<[f64; MAX_ME_STATES], ModelError>>,
}

impl MeValues {
    fn new() -> Self {
        MeValues {
            states: None,
            derivatives: None,
        }
    }
    fn value<M: ModelExchange>(&mut self, m: &M, kind: MeKind) -> f64 {
        let n = M::STATES.min(MAX_ME_STATES);
        match kind {
            MeKind::State { index, .. } => {
                let x = self.states.get_or_insert_with(|| {
                    let mut x = [0.0; MAX_ME_STATES];
                    m.me_get_states(&mut x[..n]);
                    x
                });
                x.get(index).copied().unwrap_or(f64::NAN)
            }
            MeKind::Derivative { index } => {
                let d = self.derivatives.get_or_insert_with(|| {
                    let mut dx = [0.0; MAX_ME_STATES];
                    m.me_derivatives(&mut dx[..n]).map(|()| dx)
                });
                match d {
                    Ok(dx) => dx.get(index).copied().unwrap_or(f64::NAN),
                    // a derivative that cannot be computed reads as NaN (the Get warns)
                    Err(_) => f64::NAN,
                }
            }
        }
    }
}

/// The ME row of value reference `vr`, if it is one.
fn me_row<M: ModelExchange>(vr: u32) -> Option<&'static MeVariable> {
    (vr as usize)
        .checked_sub(M::variables().len())
        .and_then(|k| M::me_variables().get(k))
}

fn row<M: Model>(vr: u32) -> Result<&'static crate::variables::Variable<M>, AccessError> {
    M::variables()
        .get(vr as usize)
        .ok_or(AccessError::UnknownReference)
}

/// Refuses the value references of the ME rows (all Real) for the other types.
fn not_me_row<M: ModelExchange>(vr: u32) -> Result<(), AccessError> {
    match me_row::<M>(vr) {
        Some(_) => Err(AccessError::WrongType {
            actual: VarType::Real,
        }),
        None => Ok(()),
    }
}

/// [`table_get`] of a type other than Real (the ME rows, all Real, refused first).
fn table_get_not_me<M: Model + ModelExchange, T: BaseType>(
    m: &M,
    vr: u32,
) -> Result<T, AccessError> {
    not_me_row::<M>(vr)?;
    table_get(m, vr)
}

/// [`table_set`] of a type other than Real (the ME rows, all Real, refused first).
fn table_set_not_me<M: Model + ModelExchange, T: BaseType>(
    m: &mut M,
    vr: u32,
    value: T,
) -> Result<(), AccessError> {
    not_me_row::<M>(vr)?;
    table_set(m, vr, value)
}

/// Gets a variable of the table as a `T` (one body for every base type).
fn table_get<M: Model, T: BaseType>(m: &M, vr: u32) -> Result<T, AccessError> {
    let a = &row::<M>(vr)?.access;
    match T::accessors(a) {
        Some((get, _)) => Ok(get(m)),
        None => Err(AccessError::WrongType {
            actual: a.var_type(),
        }),
    }
}

/// Sets a variable of the table from a `T` (one body for every base type).
fn table_set<M: Model, T: BaseType>(m: &mut M, vr: u32, value: T) -> Result<(), AccessError> {
    let a = &row::<M>(vr)?.access;
    match T::accessors(a) {
        Some((_, Some(set))) => {
            set(m, value);
            Ok(())
        }
        Some((_, None)) => Err(AccessError::ReadOnly),
        None => Err(AccessError::WrongType {
            actual: a.var_type(),
        }),
    }
}

impl<M: Model + ModelExchange> DynModel for M {
    fn info(&self) -> &'static ModelInfo {
        &M::INFO
    }
    fn variable_count(&self) -> usize {
        M::variables().len() + M::me_variables().len()
    }
    fn variable(&self, vr: u32) -> Option<(&'static VarMeta, VarType)> {
        M::variables()
            .get(vr as usize)
            .map(|v| (&v.meta, v.access.var_type()))
            .or_else(|| me_row::<M>(vr).map(|v| (&v.meta, VarType::Real)))
    }
    fn has_setter(&self, vr: u32) -> bool {
        matches!(
            M::variables().get(vr as usize).map(|v| &v.access),
            Some(Access::Real { set: Some(_), .. })
                | Some(Access::Integer { set: Some(_), .. })
                | Some(Access::Boolean { set: Some(_), .. })
        ) || me_row::<M>(vr).is_some_and(|r| matches!(r.kind, MeKind::State { .. }))
    }

    fn get_real(&self, vr: u32) -> Result<f64, AccessError> {
        if let Some(me) = me_row::<M>(vr) {
            return Ok(MeValues::new().value(self, me.kind));
        }
        table_get(self, vr)
    }
    fn get_reals(&self, vr: &[u32], out: &mut [f64]) -> Result<(), (usize, AccessError)> {
        let table = M::variables();
        let mut me = MeValues::new();
        for (i, (&r, o)) in vr.iter().zip(out.iter_mut()).enumerate() {
            match table.get(r as usize).map(|v| &v.access) {
                Some(Access::Real { get, .. }) => *o = get(self),
                None if me_row::<M>(r).is_some() => {
                    *o = me.value(
                        self,
                        me_row::<M>(r).map_or(MeKind::Derivative { index: usize::MAX }, |v| v.kind),
                    )
                }
                Some(a) => {
                    return Err((
                        i,
                        AccessError::WrongType {
                            actual: a.var_type(),
                        },
                    ))
                }
                None => return Err((i, AccessError::UnknownReference)),
            }
        }
        Ok(())
    }
    fn first_non_finite(&self, vr: &[u32]) -> Option<u32> {
        let table = M::variables();
        vr.iter()
            .copied()
            .find(|&r| match table.get(r as usize).map(|v| &v.access) {
                Some(Access::Real { get, .. }) => !get(self).is_finite(),
                _ => false,
            })
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), AccessError> {
        if let Some(me) = me_row::<M>(vr) {
            // a state row (FMI 3.0 sets continuous-time states by value reference in
            // Continuous-Time Mode; the FMI layer decides when); derivatives are computed
            let MeKind::State { index, .. } = me.kind else {
                return Err(AccessError::ReadOnly);
            };
            let n = M::STATES.min(MAX_ME_STATES);
            let mut x = [0.0; MAX_ME_STATES];
            self.me_get_states(&mut x[..n]);
            if let Some(slot) = x.get_mut(index) {
                *slot = value;
            }
            self.me_set_states(&x[..n]);
            return Ok(());
        }
        table_set(self, vr, value)
    }
    fn get_integer(&self, vr: u32) -> Result<i32, AccessError> {
        table_get_not_me(self, vr)
    }
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), AccessError> {
        table_set_not_me(self, vr, value)
    }
    fn get_boolean(&self, vr: u32) -> Result<bool, AccessError> {
        table_get_not_me(self, vr)
    }
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), AccessError> {
        table_set_not_me(self, vr, value)
    }

    fn validate(&self) -> Result<(), ModelError> {
        check_parameter_ranges(M::variables(), self)?;
        Model::validate(self)
    }
    fn exit_initialization(&mut self, t0: f64) -> StepResult {
        check_parameter_ranges(M::variables(), self)?;
        Model::exit_initialization(self, t0)
    }
    fn do_step(&mut self, t: f64, h: f64) -> StepResult {
        Model::do_step(self, t, h)
    }
    fn calculate_values(&mut self) -> StepResult {
        Model::calculate_values(self)
    }
    fn last_consistent_time(&self) -> f64 {
        Model::last_consistent_time(self)
    }
    fn solver_step(&self) -> Option<f64> {
        Model::solver_step(self)
    }

    fn derivative_orders(&self) -> (u32, u32) {
        (M::INPUT_DERIVATIVE_ORDER, M::OUTPUT_DERIVATIVE_ORDER)
    }
    fn set_input_derivative(
        &mut self,
        vr: u32,
        order: u32,
        value: f64,
    ) -> Result<(), DerivativeError> {
        Model::set_input_derivative(self, vr as usize, order, value)
    }
    fn output_derivative(&self, vr: u32, order: u32) -> Result<f64, DerivativeError> {
        Model::output_derivative(self, vr as usize, order)
    }

    fn reset(&mut self) {
        // a sized archive's instance stays that archive's (its start values)
        let grid = ModelExchange::me_grid(self);
        *self = M::default();
        if let Some(g) = grid {
            self.set_me_grid(g);
        }
    }
    fn clone_box(&self) -> Box<dyn DynModel> {
        Box::new(self.clone())
    }
    fn serialize_into(&self, out: &mut Vec<u8>) -> Result<(), String> {
        let bytes = postcard::to_stdvec(self).map_err(|e| e.to_string())?;
        out.extend_from_slice(&bytes);
        Ok(())
    }
    fn deserialize_from(&mut self, bytes: &[u8]) -> Result<(), String> {
        let mut m: M = postcard::from_bytes(bytes).map_err(|e| e.to_string())?;
        DynModel::validate(&m).map_err(|e| e.to_string())?;
        // the instance's archive (its state vector) stays (Model Exchange checks that the
        // configuration fits it before it evaluates)
        m.keep_me_grid(ModelExchange::me_grid(self));
        *self = m;
        Ok(())
    }

    fn me_sizes(&self) -> (usize, usize) {
        (M::STATES, M::EVENT_INDICATORS)
    }
    fn me_variables(&self) -> &'static [MeVariable] {
        M::me_variables()
    }
    fn arrays(&self) -> &'static ArrayLayout {
        M::arrays()
    }
    fn me_get_states(&self, x: &mut [f64]) {
        ModelExchange::me_get_states(self, x)
    }
    fn me_set_states(&mut self, x: &[f64]) {
        ModelExchange::me_set_states(self, x)
    }
    fn me_set_time(&mut self, t: f64) {
        ModelExchange::me_set_time(self, t)
    }
    fn me_derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
        ModelExchange::me_derivatives(self, dx)
    }
    fn me_event_indicators(&self, z: &mut [f64]) -> Result<(), ModelError> {
        ModelExchange::me_event_indicators(self, z)
    }
    fn me_update_outputs(&mut self) -> StepResult {
        ModelExchange::me_update_outputs(self)
    }
    fn me_event_update(&mut self) -> Result<bool, ModelError> {
        ModelExchange::me_event_update(self)
    }
    fn me_grid(&self) -> Option<[u32; 3]> {
        ModelExchange::me_grid(self)
    }
    fn me_nodes_needed(&self) -> usize {
        ModelExchange::me_nodes_needed(self)
    }
    fn sized_state_segments(&self) -> crate::arrays::StateSegments {
        match ModelExchange::me_grid(self) {
            Some(g) => M::arrays().sized_state_segments(
                self,
                M::variables().len(),
                g.iter().product::<u32>(),
            ),
            None => crate::arrays::StateSegments::all(M::STATES),
        }
    }

    fn provides_directional_derivative(&self) -> bool {
        M::DIRECTIONAL_DERIVATIVES
    }
    fn directional(
        &self,
        cs: bool,
        ds: &[f64],
        du: &[f64],
        d_der: &mut [f64],
        unknown: &[u32],
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        let tangent = ModelExchange::directional(self, cs, ds, du, d_der)?;
        let table = M::variables();
        for (o, &vr) in out.iter_mut().zip(unknown) {
            let r = vr as usize;
            *o = if r < table.len() {
                match table[r].access {
                    Access::Real { get, .. } => get(&tangent),
                    _ => 0.0,
                }
            } else {
                match M::me_variables().get(r - table.len()).map(|v| v.kind) {
                    Some(MeKind::Derivative { index }) => d_der.get(index).copied().unwrap_or(0.0),
                    _ => 0.0,
                }
            };
        }
        Ok(())
    }
}
